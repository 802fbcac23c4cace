#pragma once
#include <string>

namespace tsun {

struct Paint2dOptions {
  std::string file;
  std::string output;
  std::string preview;
  std::string ocio;
  std::string stats;
  std::string mesh;  // the mesh guide picture
  bool reference = false;
};

// `tsun paint2d PAINTING.yaml -o FILE.exr`: hemp-fiber and axe-cut ts'un on a picture
// (thesis chapter 6).
int run_paint2d(const Paint2dOptions& options);

}  // namespace tsun
