// The benchmark shot: the Li River sample, frame 1, at 1920x1080.
#pragma once
#include "tsun/output/colour.h"
#include "tsun/render/frame.h"
#include "tsun/terrain/registry.h"

namespace tsun::bench {

struct BenchShot {
  StyleRegistry styles = builtin_styles();
  TerrainReaderRegistry readers = builtin_terrain_readers();
  Scene scene = load_scene(std::string(TSUN_SOURCE_DIR) + "/samples/li_river/li_river.yaml",
                           {{"render.width", "1920"}, {"render.height", "1080"}}, styles, readers);
  Terrain terrain = load_terrain(readers, scene.terrain, Log());
  ColourManager colour{find_ocio_config("")};
  Shot shot{scene, terrain, styles, colour};
};

}  // namespace tsun::bench
