// Figures for --stats files.
#pragma once
#include <nlohmann/json.hpp>

#include <string>

#include "tsun/paper/diffusion.h"

namespace tsun {

inline nlohmann::json diffusion_json(const DiffusionStats& d) {
  return {{"steps", d.steps},
          {"carbon_in", d.carbon_in},
          {"carbon_out", d.carbon_out},
          {"water_in", d.water_in},
          {"water_left", d.water_left},
          {"water_evaporated", d.water_evaporated},
          {"papel_updates", d.papel_updates}};
}

// Writes a --stats file atomically.
void write_stats(const std::string& path, const nlohmann::json& stats);

}  // namespace tsun
