// A regular grid of heights, as height maps and DEMs hold them; NaN marks no data.
#pragma once
#include <string>
#include <vector>

#include "tsun/core/error.h"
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

// Bytes a grid sample costs from reading to the triangulated, normalled mesh (measured on the
// samples, rounded up): the prediction a budget is checked against.
constexpr double kBytesPerGridSample = 160;

// Throws InputError at `file` if a columns x rows grid would take more than `limit_mb` as a
// mesh, naming terrain.max_memory_mb and how to raise it. Called before the samples are read.
void check_grid_budget(const SourceLocation& file, long columns, long rows, double limit_mb);

}  // namespace tsun
