#include "tsun/render/mist.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "tsun/core/math.h"

namespace tsun {
namespace {

double smoothstep(double a, double b, double x) {
  if (b <= a) return x >= a ? 1 : 0;
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace

Grid<float> mist_factor(const std::vector<MistBand>& bands, const ViewBuffers& view,
                        const ViewCamera& camera) {
  const int W = view.depth.width(), H = view.depth.height();
  Grid<float> keep(W, H, 1.0f);
  if (bands.empty()) return keep;
  const V3d eye = camera.position();
  tbb::parallel_for(0, H, [&](int y) {
    for (int x = 0; x < W; ++x) {
      const float d = view.depth.at(x, y);
      if (!std::isfinite(d)) continue;
      const double height = (eye + camera.ray_direction(x + 0.5, y + 0.5) * double(d)).y;
      double k = 1;
      for (const MistBand& b : bands) {
        const double fd = std::max(b.soft, 0.1 * (b.to - b.from));
        const double in_distance =
            smoothstep(b.from - fd, b.from + fd, d) * (1 - smoothstep(b.to - fd, b.to + fd, d));
        const double in_height = 1 - smoothstep(b.below - b.soft, b.below + b.soft, height);
        k *= 1 - b.density * in_distance * in_height;
      }
      keep.at(x, y) = float(k);
    }
  });
  // Lines drawn over the sky belong to the terrain just below them: take its factor.
  for (int x = 0; x < W; ++x) {
    float below = 1;
    for (int y = H - 1; y >= 0; --y) {
      if (std::isfinite(view.depth.at(x, y)))
        below = keep.at(x, y);
      else
        keep.at(x, y) = below;
    }
  }
  // Soften the band's edge over a couple of pixels (at 1080 lines), rows then columns.
  const int r = std::max(1, int(std::lround(2.0 * picture_scale(H))));
  Grid<float> tmp(W, H);
  tbb::parallel_for(0, H, [&](int y) {
    for (int x = 0; x < W; ++x) {
      float s = 0;
      int n = 0;
      for (int i = std::max(0, x - r); i <= std::min(W - 1, x + r); ++i) s += keep.at(i, y), ++n;
      tmp.at(x, y) = s / float(n);
    }
  });
  tbb::parallel_for(0, W, [&](int x) {
    for (int y = 0; y < H; ++y) {
      float s = 0;
      int n = 0;
      for (int j = std::max(0, y - r); j <= std::min(H - 1, y + r); ++j) s += tmp.at(x, j), ++n;
      keep.at(x, y) = s / float(n);
    }
  });
  return keep;
}

void apply_mist(const std::vector<MistBand>& bands, const ViewBuffers& view,
                const ViewCamera& camera, Canvas& canvas) {
  if (bands.empty()) return;
  const Grid<float> keep = mist_factor(bands, view, camera);
  for (int i = 0; i < int(canvas.layer_names().size()); ++i) {
    Grid<float> layer = canvas.layer(i);
    for (size_t p = 0; p < layer.size(); ++p) layer.data()[p] *= keep.data()[p];
    canvas.set_layer(i, std::move(layer));
  }
}

}  // namespace tsun
