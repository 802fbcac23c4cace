#include "tsun/paper/canvas.h"

namespace tsun {

Canvas::Canvas(int width, int height, std::vector<std::string> layer_names)
    : width_(width), height_(height), names_(std::move(layer_names)), water_(width, height, 0.0f) {
  for (size_t i = 0; i < names_.size(); ++i) layers_.emplace_back(width, height, 0.0f);
}

Grid<float> Canvas::total_ink() const {
  Grid<float> total(width_, height_, 0.0f);
  for (const Grid<float>& layer : layers_)
    for (size_t i = 0; i < total.size(); ++i) total.data()[i] += layer.data()[i];
  return total;
}

}  // namespace tsun
