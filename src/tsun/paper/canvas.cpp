#include "tsun/paper/canvas.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace tsun {

Canvas::Canvas(int width, int height, std::vector<std::string> layer_names)
    : width_(width), height_(height), names_(std::move(layer_names)), water_(width, height, 0.0f) {
  for (size_t i = 0; i < names_.size(); ++i) layers_.emplace_back(width, height, 0.0f);
}

void Canvas::deposit(const std::vector<Mark>& marks) {
  // Parallel over bands of rows; within a band marks go down in their given order.
  constexpr int kBand = 16;
  const int bands = (height_ + kBand - 1) / kBand;
  tbb::parallel_for(0, bands, [&](int b) {
    const int ya = b * kBand, yb = std::min(height_, ya + kBand);
    for (const Mark& m : marks) {
      int y0 = std::max(ya, m.y0), y1 = std::min(yb, m.y0 + m.height);
      if (y0 >= y1) continue;
      Grid<float>& layer = layers_[m.layer];
      for (int y = y0; y < y1; ++y) {
        const float* src = m.ink.data() + size_t(y - m.y0) * m.width;
        float* dst = layer.row(y) + m.x0;
        for (int x = 0; x < m.width; ++x) dst[x] = 1 - (1 - dst[x]) * (1 - src[x]);
      }
    }
  });
}

Grid<float> Canvas::total_ink() const {
  Grid<float> total(width_, height_, 0.0f);
  for (const Grid<float>& layer : layers_)
    for (size_t i = 0; i < total.size(); ++i) total.data()[i] += layer.data()[i];
  return total;
}

}  // namespace tsun
