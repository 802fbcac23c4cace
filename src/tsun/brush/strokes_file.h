// The brush playground's input (`tsun stroke STROKES.yaml`): a sheet of paper and a list of
// strokes with their control points, axes, pressures, technique and ink effects.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tsun/brush/stroke.h"
#include "tsun/paper/paper_setup.h"

namespace tsun {

struct StrokeSheet {
  std::string file;
  int width = 800, height = 400;  // pixels
  PaperSetup paper;               // paper: (preset, seed, parameters) and diffusion:
  std::array<double, 3> ink_color{0.06, 0.055, 0.05};  // sRGB-encoded
  uint64_t seed = 0;
  std::vector<std::string> layers{"strokes"};  // EXR layers, <name>.Y
  std::vector<Stroke> strokes;
  std::string canonical_text;  // the file as read, for the header's hash
};

// Reads and checks a strokes file: unknown keys, fewer than two control points, negative axes,
// pressures outside [0, 1] and the like throw InputError at their line and column.
StrokeSheet load_strokes_file(const std::string& path);

}  // namespace tsun
