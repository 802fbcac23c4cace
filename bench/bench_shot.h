// The benchmark shot: the Li River sample, frame 1, at 1920x1080.
#pragma once
#include "tsun/output/colour.h"
#include "tsun/render/frame.h"
#include "tsun/terrain/registry.h"

namespace tsun::bench {

struct BenchShot {
  // `extra` overrides the sample's scene (the outline benchmark turns the diffusion off, to
  // time what Freestyle does: outlines on paper).
  explicit BenchShot(std::vector<Override> extra = {})
      : scene(load_scene(std::string(TSUN_SOURCE_DIR) + "/samples/li_river/li_river.yaml",
                         with_size(std::move(extra)), styles, readers)) {}
  static std::vector<Override> with_size(std::vector<Override> o) {
    o.insert(o.begin(), {{"render.width", "1920"}, {"render.height", "1080"}});
    return o;
  }
  StyleRegistry styles = builtin_styles();
  TerrainReaderRegistry readers = builtin_terrain_readers();
  Scene scene;
  Terrain terrain = load_terrain(readers, scene.terrain, Log());
  ColourManager colour{find_ocio_config("")};
  Shot shot{scene, terrain, styles, colour};
};

}  // namespace tsun::bench
