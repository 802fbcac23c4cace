#include "tsun/terrain/height_grid.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "tsun/core/huge_pages.h"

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
  // Row by row in parallel: each row's samples with data and its cells with four corners are
  // counted, their places follow by a running sum, and each row writes its own, so the lists
  // are those of one pass in row order (a 4000x4000 DEM is 16 M samples).
  const int R = g.rows, C = g.columns;
  std::vector<size_t> first_vertex(size_t(R) + 1, 0), first_quad(size_t(R) + 1, 0);
  tbb::parallel_for(0, R, [&](int r) {
    const float* h = g.heights.data() + size_t(r) * C;
    first_vertex[size_t(r) + 1] =
        size_t(std::count_if(h, h + C, [](float v) { return std::isfinite(v); }));
  });
  for (int r = 0; r < R; ++r) first_vertex[size_t(r) + 1] += first_vertex[size_t(r)];
  PolygonMesh m;
  m.positions.resize(first_vertex[size_t(R)]);
  ZeroPagesVector<int> index(g.heights.size());  // each row writes all of its own
  tbb::parallel_for(0, R, [&](int r) {
    size_t v = first_vertex[size_t(r)];
    for (int c = 0; c < C; ++c) {
      const float h = g.heights[size_t(r) * C + c];
      if (!std::isfinite(h)) {
        index[size_t(r) * C + c] = -1;
        continue;
      }
      index[size_t(r) * C + c] = int(v);
      m.positions[v++] = V3f(float(c * cell), h, float(r * cell));
    }
  });
  // The quads of the cells below row r, counter-clockwise seen from above (+Y), so normals
  // point up; `each` is called with the quad's corners.
  auto quads_of_row = [&](int r, auto&& each) {
    const int* top = index.data() + size_t(r) * C;
    const int* bottom = top + C;
    for (int c = 0; c + 1 < C; ++c)
      if (top[c] >= 0 && bottom[c] >= 0 && bottom[c + 1] >= 0 && top[c + 1] >= 0)
        each(top[c], bottom[c], bottom[c + 1], top[c + 1]);
  };
  tbb::parallel_for(0, std::max(0, R - 1), [&](int r) {
    size_t n = 0;
    quads_of_row(r, [&](int, int, int, int) { ++n; });
    first_quad[size_t(r) + 1] = n;
  });
  for (int r = 0; r < R; ++r) first_quad[size_t(r) + 1] += first_quad[size_t(r)];
  m.face_sizes.assign(first_quad[size_t(R)], 4);
  m.face_indices.resize(4 * first_quad[size_t(R)]);
  tbb::parallel_for(0, std::max(0, R - 1), [&](int r) {
    int* out = m.face_indices.data() + 4 * first_quad[size_t(r)];
    quads_of_row(r, [&](int a, int b, int d, int e) {
      out[0] = a, out[1] = b, out[2] = d, out[3] = e;
      out += 4;
    });
  });
  if (nodata_samples) *nodata_samples = g.heights.size() - m.positions.size();
  return m;
}

}  // namespace tsun
