// Figures for --stats files.
#pragma once
#include <nlohmann/json.hpp>

#include <chrono>
#include <string>

#include "tsun/paper/diffusion.h"
#include "tsun/terrain/terrain.h"

namespace tsun {

inline nlohmann::json diffusion_json(const DiffusionStats& d) {
  return {{"steps", d.steps},
          {"carbon_in", d.carbon_in},
          {"carbon_out", d.carbon_out},
          {"water_in", d.water_in},
          {"water_left", d.water_left},
          {"water_evaporated", d.water_evaporated},
          {"papel_updates", d.papel_updates},
          {"still_papel_updates", d.still_papel_updates},
          {"carbon_plane_updates", d.carbon_plane_updates},
          {"refill_papel_updates", d.refill_papel_updates},
          {"refill_plane_updates", d.refill_plane_updates}};
}

// The terrain's size and where its loading went.
inline nlohmann::json terrain_json(const Terrain& t) {
  return {{"vertices", t.mesh.positions.size()},
          {"triangles", t.mesh.triangles.size()},
          {"seconds", t.seconds.read + t.seconds.subdivide + t.seconds.mesh},
          {"read_seconds", t.seconds.read},
          {"subdivide_seconds", t.seconds.subdivide},
          {"mesh_seconds", t.seconds.mesh},
          {"from_cache", t.from_cache}};
}

// Seconds since this process started (the kernel's start time, to its 10 ms tick): what the
// dynamic loader and static constructors cost before main, and the whole command as a farm
// pays for it. NaN where /proc does not say.
double seconds_since_process_start();

// Seconds between the checkpoints of a command's set-up (scene, terrain, surface, ...).
class SetupTimer {
 public:
  SetupTimer() : last_(std::chrono::steady_clock::now()) {}
  void done(const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    seconds_[stage] = std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  // Stages run side by side up to now, each with its own time.
  void done(std::initializer_list<std::pair<const char*, double>> stages) {
    for (const auto& [stage, seconds] : stages) seconds_[stage] = seconds;
    last_ = std::chrono::steady_clock::now();
  }
  const nlohmann::json& seconds() const { return seconds_; }

 private:
  std::chrono::steady_clock::time_point last_;
  nlohmann::json seconds_ = nlohmann::json::object();
};

// Writes a --stats file atomically.
void write_stats(const std::string& path, const nlohmann::json& stats);

}  // namespace tsun
