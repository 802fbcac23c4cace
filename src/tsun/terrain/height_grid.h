// A regular grid of heights, as height maps and DEMs hold them; NaN marks no data.
#pragma once
#include <vector>

#include "tsun/terrain/mesh.h"

namespace tsun {

struct HeightGrid {
  int columns = 0;
  int rows = 0;
  std::vector<float> heights;  // metres, row-major, row 0 = north
};

// One vertex per sample at (column * cell, height, row * cell) and one quad per cell whose four
// corners all have data: a no-data sample makes a hole, never a cliff.
PolygonMesh grid_to_mesh(const HeightGrid& grid, double cell_size, size_t* nodata_samples);

}  // namespace tsun
