// The paper a frame is painted on: ink density per layer (the outline and each style keep
// their own, so a compositor can separate them) and the water the strokes brought.
#pragma once
#include <string>
#include <vector>

#include "tsun/core/grid.h"

namespace tsun {

class Canvas {
 public:
  Canvas(int width, int height, std::vector<std::string> layer_names);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::string>& layer_names() const { return names_; }
  const Grid<float>& layer(int i) const { return layers_[i]; }
  const Grid<float>& water() const { return water_; }

  // One stroke's ink and water at one papel. Ink over ink blends by thesis eq. 5.5 (in
  // density, d = 1 - (1 - d)(1 - a)); water adds. Callers keep a fixed order per papel.
  void deposit(int layer, int x, int y, float ink, float water) {
    float& d = layers_[layer].at(x, y);
    d = 1 - (1 - d) * (1 - ink);
    water_.at(x, y) += water;
  }

  // Replaces a layer's ink, or the water (the diffusion's result).
  void set_layer(int i, Grid<float> ink) { layers_[i] = std::move(ink); }
  void set_water(Grid<float> water) { water_ = std::move(water); }

  // Total ink density: the sum of the layers, the rule compositors rely on.
  Grid<float> total_ink() const;

 private:
  int width_, height_;
  std::vector<std::string> names_;
  std::vector<Grid<float>> layers_;
  Grid<float> water_;
};

}  // namespace tsun
