// A finished painting: the canvas's layers on the paper by the design's recombination rule,
// RGB = paper * (1 - min(ink, 1)) + ink_rgb * min(ink, 1), and its EXR layers.
#pragma once
#include <string>
#include <vector>

#include "tsun/core/grid.h"
#include "tsun/core/math.h"
#include "tsun/output/exr_writer.h"
#include "tsun/paper/canvas.h"

namespace tsun {

struct Painting {
  Canvas canvas;
  Grid<float> ink;  // sum of the layers
  Grid<float> r, g, b;
  int width() const { return canvas.width(); }
  int height() const { return canvas.height(); }
};

// Colours in the working space.
Painting compose(Canvas canvas, V3f paper_rgb, V3f ink_rgb);

// Writes R G B A ink.Y <layer>.Y... water.Y, then `extra` channels and `groups`, and the preview
// when preview_path is not empty. Both atomically.
void write_painting(const Painting& painting, const std::vector<ExrChannel>& extra,
                    const ExrHeader& header, const std::string& path,
                    const std::string& preview_path, const ColourManager& colour,
                    const std::vector<ExrChannelGroup>& groups = {});

// The header of a painting on a sheet with no camera (the playgrounds): colours in the
// working space, `source` and the hash of what it was made from.
ExrHeader sheet_header(const ColourManager& colour, V3f paper_rgb, V3f ink_rgb,
                       const std::string& source, const std::string& source_text);

}  // namespace tsun
