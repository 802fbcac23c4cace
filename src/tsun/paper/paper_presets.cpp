#include "tsun/paper/paper_presets.h"

namespace tsun {

const std::vector<std::string>& paper_preset_names() {
  static const std::vector<std::string> names{"hsuan", "silk", "sized"};
  return names;
}

std::array<double, 3> paper_preset_color(const std::string& preset) {
  if (preset == "silk") return {0.86, 0.80, 0.66};
  if (preset == "sized") return {0.96, 0.95, 0.91};
  return {0.93, 0.89, 0.80};  // hsuan: warm, unbleached rice paper
}

}  // namespace tsun
