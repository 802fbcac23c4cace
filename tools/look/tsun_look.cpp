// tsun_look FRAME.exr [LAYER]: how a frame reads as a painting, in the numbers of issue 14's goals
// (see tests/support/look_metrics.h), as one JSON object. With LAYER, distance and range are
// judged on that layer alone (a style rendered by itself).
#include <fmt/format.h>

#include <cstdio>

#include "look_metrics.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: tsun_look FRAME.exr [LAYER]\n");
    return 2;
  }
  try {
    const tsun::look::Frame f = tsun::look::read_frame(argv[1]);
    const std::vector<float>* ink = nullptr;
    if (argc == 3) {
      auto it = f.layers.find(argv[2]);
      if (it == f.layers.end()) {
        std::fprintf(stderr, "tsun_look: error: %s has no layer %s\n", argv[1], argv[2]);
        return 2;
      }
      ink = &it->second;
    }
    const tsun::look::Metrics m = tsun::look::measure(f, ink);
    fmt::print(
        "{{\"file\": \"{}\", \"terrain_fill\": {:.3f}, \"far_to_near\": {:.3f}, \"far_dark\": {:.4f}, "
        "\"ink_p99\": {:.3f}, \"luminance_p5\": {:.3f}, \"texture_dark_cover\": {:.3f}, "
        "\"texture_dark_to_lit\": {:.2f}, \"texture_cover\": {:.3f}}}\n",
        argv[1], m.terrain_fill, m.far_to_near, m.far_dark, m.ink_p99, m.luminance_p5,
        m.texture_dark_cover, m.texture_dark_to_lit, m.texture_cover);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tsun_look: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
