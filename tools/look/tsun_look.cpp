// tsun_look FRAME.exr [LAYER]: how a frame reads as a painting, in the numbers of issue 14's goals
// (see tests/support/look_metrics.h), as one JSON object. With LAYER, distance and range are
// judged on that layer alone (a style rendered by itself).
// tsun_look FRAME.exr --marks LAYER: the marks of one style's layer, in the numbers of issue 15's
// goals (widths, lengths, directions, cover, a wash's smoothness, its tone at the silhouette; see
// tests/support/mark_metrics.h), as one JSON object.
// tsun_look --scale SMALL.exr LARGE.exr: whether SMALL is LARGE's painting at half its size, in
// the numbers of issue 19's goals (tests/support/scale_metrics.h), as one JSON object. Render
// both with --set "output.cryptomatte=[stroke]" for the stroke ids.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "look_metrics.h"
#include "mark_metrics.h"
#include "scale_metrics.h"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: tsun_look FRAME.exr [LAYER]\n       tsun_look FRAME.exr --marks LAYER\n"
               "       tsun_look --scale SMALL.exr LARGE.exr\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] == "--scale") {
    if (args.size() != 3) return usage();
    try {
      const tsun::look::ScaleComparison c = tsun::look::compare_scales(
          tsun::look::read_frame(args[1]), tsun::look::read_frame(args[2]),
          tsun::look::stroke_names(args[1]), tsun::look::stroke_names(args[2]));
      // JSON has no NaN: null where there is nothing to measure (no ink, no manifest).
      auto num = [](double v) {
        return std::isnan(v) ? std::string("null") : fmt::format("{:.3f}", v);
      };
      std::string layers;
      for (const auto& [name, ratio] : c.layer_mean_ratio)
        layers += fmt::format("{}\"{}\": {}", layers.empty() ? "" : ", ", name, num(ratio));
      fmt::print(
          "{{\"small\": \"{}\", \"large\": \"{}\", \"layer_mean_ratio\": {{{}}}, "
          "\"ink_mean\": {:.5f}, \"blurred_ink_mad\": {}, \"ids_small_in_large\": {}, "
          "\"ids_large_in_small\": {}}}\n",
          args[1], args[2], layers, c.ink_mean, num(c.blurred_ink_mad), num(c.ids_small_in_large),
          num(c.ids_large_in_small));
      return 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tsun_look: error: %s\n", e.what());
      return 2;
    }
  }
  std::string marks;
  for (size_t i = 0; i < args.size(); ++i)
    if (args[i] == "--marks") {
      if (i + 1 >= args.size() || !marks.empty()) return usage();
      marks = args[i + 1];
      args.erase(args.begin() + long(i), args.begin() + long(i) + 2);
      break;
    }
  if (args.empty() || args.size() > 2 || (!marks.empty() && args.size() != 1)) return usage();
  const std::string& file = args[0];
  try {
    const tsun::look::Frame f = tsun::look::read_frame(file);
    const std::string layer = marks.empty() ? (args.size() == 2 ? args[1] : "") : marks;
    const std::vector<float>* ink = nullptr;
    if (!layer.empty()) {
      auto it = f.layers.find(layer);
      if (it == f.layers.end()) {
        std::fprintf(stderr, "tsun_look: error: %s has no layer %s\n", file.c_str(), layer.c_str());
        return 2;
      }
      ink = &it->second;
    }
    if (!marks.empty()) {
      const std::string j = tsun::look::marks_json(tsun::look::measure_marks(f, marks));
      fmt::print("{{\"file\": \"{}\", \"layer\": \"{}\", \"width\": {}, \"height\": {}, {}\n", file,
                 marks, f.width, f.height, j.substr(1));
      return 0;
    }
    const tsun::look::Metrics m = tsun::look::measure(f, ink);
    fmt::print(
        "{{\"file\": \"{}\", \"terrain_fill\": {:.3f}, \"far_to_near\": {:.3f}, \"far_dark\": "
        "{:.4f}, "
        "\"ink_p99\": {:.3f}, \"luminance_p5\": {:.3f}, \"texture_dark_cover\": {:.3f}, "
        "\"texture_dark_to_lit\": {:.2f}, \"texture_cover\": {:.3f}}}\n",
        file, m.terrain_fill, m.far_to_near, m.far_dark, m.ink_p99, m.luminance_p5,
        m.texture_dark_cover, m.texture_dark_to_lit, m.texture_cover);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tsun_look: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
