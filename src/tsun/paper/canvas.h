// The paper a frame is painted on: ink density per layer (the outline and each style keep
// their own, so a compositor can separate them) and water.
#pragma once
#include <string>
#include <vector>

#include "tsun/brush/round_brush.h"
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

  // Lays marks on the paper in the order given (callers sort by stroke id, so the result does
  // not depend on which thread made which mark). Ink over ink: d = 1 - (1 - d)(1 - a).
  void deposit(const std::vector<Mark>& marks);

  // Total ink density: the sum of the layers, the rule compositors rely on.
  Grid<float> total_ink() const;

 private:
  int width_, height_;
  std::vector<std::string> names_;
  std::vector<Grid<float>> layers_;
  Grid<float> water_;
};

}  // namespace tsun
