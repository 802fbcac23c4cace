#pragma once
#include <string>

namespace tsun {

struct StrokeOptions {
  std::string file;
  std::string output;
  std::string preview;
  std::string ocio;
  std::string stats;
};

// `tsun stroke STROKES.yaml -o FILE.exr`: the brush playground (thesis chapter 5).
int run_stroke(const StrokeOptions& options);

}  // namespace tsun
