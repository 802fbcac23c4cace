// The picture a painting is made on (thesis chapter 6): read through OpenImageIO, taken to CIE
// luminance through OpenColorIO, and to lightness (CIE L* / 100), which sets the strokes'
// density and tone as the luminance map does on terrain: dark, dense strokes where it is dark.
#pragma once
#include <string>

#include "tsun/core/grid.h"
#include "tsun/output/colour.h"

namespace tsun {

struct Picture {
  std::string file;
  std::string colour_space;  // the one it was read as
  Grid<float> lightness;     // [0, 1]
};

// `colour_space` empty: sRGB-encoded files (OpenImageIO says "sRGB", as for JPEG and 8-bit PNG)
// are read as the config's colour_picking role, linear ones (EXR) as scene_linear.
Picture load_picture(const std::string& path, const std::string& colour_space,
                     const ColourManager& colour);

}  // namespace tsun
