#include "drop.h"

#include <yaml-cpp/yaml.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "output_paths.h"
#include "stats_json.h"
#include "tsun/core/error.h"
#include "tsun/core/hash.h"
#include "tsun/output/atomic_file.h"
#include "tsun/output/colour.h"
#include "tsun/output/painting.h"
#include "tsun/paper/blot.h"
#include "tsun/paper/paper_setup.h"
#include "tsun/version.h"

namespace fs = std::filesystem;

namespace tsun {

int run_drop(const DropOptions& o) {
  check_image_outputs(o.output, o.preview, o.stats, {find_ocio_config(o.ocio), o.paper});
  if (o.ink != "fine" && o.ink != "coarse")
    throw InputError(fmt::format("--ink '{}' must be fine or coarse", o.ink));

  // The same reader as a scene's paper: and diffusion:, with --set on top.
  YAML::Node root(YAML::NodeType::Map);
  root["paper"]["preset"] = o.paper;
  root["diffusion"]["max_steps"] = o.steps;
  root["diffusion"]["stop_water"] = 0;
  root["diffusion"]["humidity"] = o.humidity;
  std::vector<Override> overrides;
  for (const std::string& s : o.sets) {
    size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(
          fmt::format("--set '{}': expected paper.key=value or diffusion.key=value", s));
    overrides.push_back({s.substr(0, eq), s.substr(eq + 1)});
    if (overrides.back().path.rfind("paper.", 0) != 0 &&
        overrides.back().path.rfind("diffusion.", 0) != 0)
      throw InputError(fmt::format("--set '{}': only paper.* and diffusion.* can be set here", s));
    apply_override(root, overrides.back());
  }
  // Values from the command line are named as such in errors.
  for (const char* key : {"paper.preset", "diffusion.max_steps", "diffusion.humidity"})
    overrides.insert(overrides.begin(), {key, "(command line)"});
  const PaperSetup setup = read_paper_setup(YamlReader("tsun drop", overrides), root, ".", {});
  const ColourManager colour(find_ocio_config(o.ocio));

  // The drop: a disc of ink and water, its edge anti-aliased over a papel.
  const int n = o.size;
  const PaperSheet sheet = make_paper(setup.params(), n, n, setup.seed);
  std::vector<InkDeposit> drop;
  const float coarse = o.ink == "coarse" ? 0.7f : 0.0f;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double d = std::hypot(x + 0.5 - n / 2.0, y + 0.5 - n / 2.0);
      const float cover = float(std::clamp(o.radius + 0.5 - d, 0.0, 1.0));
      if (cover <= 0) continue;
      const float carbon = 1.5f * cover;
      drop.push_back({uint32_t(y * n + x), 0, 0, float(o.water) * cover, carbon * (1 - coarse),
                      carbon * coarse});
    }
  Canvas canvas(n, n, {"drop"});
  DiffusionSettings settings = setup.diffusion_settings();
  settings.enabled = true;
  auto t0 = std::chrono::steady_clock::now();
  const DiffusionStats stats = diffuse(sheet, setup.params(), settings, drop, canvas);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Blot ink = measure_blot(canvas.layer(0), 0.02f);
  const Blot water = measure_blot(canvas.water(), 1e-4f);

  const V3f paper = colour.picked_to_working(setup.params().color);
  const V3f ink_rgb = colour.picked_to_working({0.06, 0.055, 0.05});
  Painting painting = compose(std::move(canvas), paper, ink_rgb);
  const ExrHeader h = sheet_header(colour, paper, ink_rgb, "tsun drop",
                                   fmt::format("{} {}", o.paper, fmt::join(o.sets, " ")));
  write_painting(painting, {}, h, o.output, o.preview, colour);
  fmt::print("wrote {}: {} steps in {:.3f} s, spread radius {:.1f} papels, aspect {:.2f}\n",
             o.output, stats.steps, seconds, ink.radius, ink.aspect);
  if (!o.preview.empty()) fmt::print("wrote {}\n", o.preview);
  if (!o.stats.empty()) {
    nlohmann::json j;
    j["tsun_version"] = TSUN_VERSION;
    j["paper"] = o.paper;
    j["ink"] = o.ink;
    j["steps"] = stats.steps;
    j["seconds"] = seconds;
    j["spread_radius"] = ink.radius;
    j["water_radius"] = water.radius;
    j["aspect"] = ink.aspect;
    j["roughness"] = ink.roughness;
    j["carbon_in"] = stats.carbon_in;
    j["carbon_out"] = stats.carbon_out;
    j["diffusion"] = diffusion_json(stats);
    write_stats(o.stats, j);
  }
  return 0;
}

}  // namespace tsun
