// The text formats: scene, strokes and painting YAML (first byte picks), Nuke .chan cameras,
// frame lists and output patterns.
#include "fuzz_input.h"
#include "tsun/brush/strokes_file.h"
#include "tsun/scene/camera_file.h"
#include "tsun/scene/frames.h"
#include "tsun/scene/scene.h"
#include "tsun/style/registry.h"
#include "tsun/terrain/registry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const size_t k = tsun::fuzz::pick(data, size, 4);
  if (k == 0) {
    static const tsun::StyleRegistry styles = tsun::builtin_styles();
    static const tsun::TerrainReaderRegistry readers = tsun::builtin_terrain_readers();
    const std::string path = tsun::fuzz::as_file(data, size, ".yaml");
    tsun::fuzz::expect_only_input_errors([&] { tsun::load_scene(path, {}, styles, readers); });
  } else if (k == 1) {
    const std::string path = tsun::fuzz::as_file(data, size, ".yaml");
    tsun::fuzz::expect_only_input_errors([&] { tsun::load_strokes_file(path); });
  } else if (k == 2) {
    const std::string path = tsun::fuzz::as_file(data, size, ".chan");
    tsun::fuzz::expect_only_input_errors([&] { tsun::read_chan_file(path, {}); });
  } else {
    const std::string text(reinterpret_cast<const char*>(data), size);
    tsun::fuzz::expect_only_input_errors([&] { tsun::parse_frames(text); });
    tsun::fuzz::expect_only_input_errors([&] { tsun::expand_frame_pattern(text, 7); });
  }
  return 0;
}
