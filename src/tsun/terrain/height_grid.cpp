#include "tsun/terrain/height_grid.h"

#include <fmt/format.h>

#include <cmath>

namespace tsun {

void check_grid_budget(const SourceLocation& file, long columns, long rows, double limit_mb) {
  const double mb = double(columns) * double(rows) * kBytesPerGridSample / (1024.0 * 1024.0);
  if (mb > limit_mb)
    throw InputError(file, fmt::format("a {}x{} grid makes a mesh of about {:.0f} MB, more than "
                                       "terrain.max_memory_mb = {:.0f}; raise it (--set "
                                       "terrain.max_memory_mb={:.0f}) or use a smaller grid",
                                       columns, rows, mb, limit_mb, std::ceil(mb)));
}

PolygonMesh grid_to_mesh(const HeightGrid& g, double cell, size_t* nodata_samples) {
  PolygonMesh m;
  std::vector<int> index(g.heights.size(), -1);
  size_t missing = 0;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.columns; ++c) {
      float h = g.heights[size_t(r) * g.columns + c];
      if (!std::isfinite(h)) {
        ++missing;
        continue;
      }
      index[size_t(r) * g.columns + c] = int(m.positions.size());
      m.positions.emplace_back(float(c * cell), h, float(r * cell));
    }
  for (int r = 0; r + 1 < g.rows; ++r)
    for (int c = 0; c + 1 < g.columns; ++c) {
      // Counter-clockwise seen from above (+Y), so normals point up.
      int a = index[size_t(r) * g.columns + c];
      int b = index[size_t(r + 1) * g.columns + c];
      int d = index[size_t(r + 1) * g.columns + c + 1];
      int e = index[size_t(r) * g.columns + c + 1];
      if (a < 0 || b < 0 || d < 0 || e < 0) continue;
      m.face_sizes.push_back(4);
      m.face_indices.insert(m.face_indices.end(), {a, b, d, e});
    }
  if (nodata_samples) *nodata_samples = missing;
  return m;
}

}  // namespace tsun
