// All the strokes of a painting on a picture: each region's knots and texture strokes in its
// style's layer, and each contour as an outline stroke.
#pragma once
#include <string>
#include <vector>

#include "tsun/picture/painting_file.h"

namespace tsun {

struct RegionStrokes {
  std::vector<Knot> knots;
  std::vector<TextureStroke> texture;
};

struct PictureStrokes {
  std::vector<std::string> layers;  // "outline", then "hemp_fiber" and/or "axe_cut"
  std::vector<Stroke> strokes;      // everything the brush paints
  std::vector<RegionStrokes> regions;
};

PictureStrokes picture_strokes(const PaintingFile& file);

}  // namespace tsun
