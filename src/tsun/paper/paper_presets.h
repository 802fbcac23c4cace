// The paper presets' base colours, as an artist would pick them (sRGB-encoded).
#pragma once
#include <array>
#include <string>
#include <vector>

namespace tsun {

const std::vector<std::string>& paper_preset_names();
std::array<double, 3> paper_preset_color(const std::string& preset);

}  // namespace tsun
