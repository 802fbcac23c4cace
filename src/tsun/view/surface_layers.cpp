#include "tsun/view/surface_layers.h"

#include <tbb/parallel_for.h>

#include <cmath>

namespace tsun {

Grid<float> draw_streamlines(const SurfaceAnalysis& a, const TriangleMesh& mesh,
                             const ViewCamera& camera, const ViewBuffers& view) {
  const int W = camera.width(), H = camera.height();
  Grid<float> out(W, H, 0.0f);
  // Marks are all 1, so the order they land in cannot change the result.
  auto visible = [&](const V3d& world, int x, int y) {
    const float d = view.depth.at(x, y);
    return std::isfinite(d) && (world - camera.position()).length() <= d * 1.01 + 1e-6;
  };
  std::vector<V3f> points;
  for (size_t s = 0; s < a.streamline_count(); ++s) {
    trace_streamline(a, mesh, s, points);
    for (size_t i = 0; i + 1 < points.size(); ++i) {
      const V3d p0 = to_d(points[i]), p1 = to_d(points[i + 1]);
      const V3d c0 = camera.to_camera(p0), c1 = camera.to_camera(p1);
      if (c0.z > -camera.near_clip() || c1.z > -camera.near_clip()) continue;
      const V2d q0 = camera.camera_to_pixel(c0), q1 = camera.camera_to_pixel(c1);
      const int steps = std::max(1, int(std::ceil(2 * (q1 - q0).length())));
      if (steps > 4 * (W + H)) continue;
      for (int k = 0; k <= steps; ++k) {
        const double t = double(k) / steps;
        const V2d q = q0 + (q1 - q0) * t;
        const int x = int(std::floor(q.x)), y = int(std::floor(q.y));
        if (x < 0 || y < 0 || x >= W || y >= H) continue;
        if (visible(p0 + (p1 - p0) * t, x, y)) out.at(x, y) = 1;
      }
    }
  }
  return out;
}

Grid<float> ridge_map(const SurfaceAnalysis& a, const ViewBuffers& view) {
  Grid<float> out(view.face.width(), view.face.height(), 0.0f);
  tbb::parallel_for(0, out.height(), [&](int y) {
    for (int x = 0; x < out.width(); ++x) {
      const int32_t f = view.face.at(x, y);
      if (f >= 0 && size_t(f) < a.ridge.size()) out.at(x, y) = a.ridge[f];
    }
  });
  return out;
}

}  // namespace tsun
