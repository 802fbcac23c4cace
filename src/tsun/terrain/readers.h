// The built-in terrain readers (private to the terrain module and its tests).
#pragma once
#include "tsun/terrain/registry.h"

namespace tsun {
TerrainData read_height_map(const TerrainSettings& settings, const Log& log);
TerrainData read_ascii_grid(const TerrainSettings& settings, const Log& log);
TerrainData read_mesh_file(const TerrainSettings& settings, const Log& log);
}  // namespace tsun
