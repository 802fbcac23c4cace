// A picture for placing regions (`tsun paint2d --mesh FILE.png`): the picture's lightness in
// grey, and over it each region's contour (red), its painting mesh (green), the corner points
// as given (blue) and as moved onto the contour (yellow), and the knots (black).
#pragma once
#include <string>

#include "tsun/picture/picture_strokes.h"

namespace tsun {

void write_mesh_guide(const std::string& path, const PaintingFile& file,
                      const PictureStrokes& strokes);

}  // namespace tsun
