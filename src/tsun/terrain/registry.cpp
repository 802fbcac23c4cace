#include "tsun/terrain/registry.h"

#include "tsun/scene/gltf_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "tsun/core/error.h"
#include "tsun/core/image_io.h"
#include "tsun/core/path.h"
#include "tsun/scene/scene.h"
#include "tsun/terrain/readers.h"

namespace tsun {

void TerrainReaderRegistry::add(TerrainReader reader) {
  for (const std::string& ext : reader.extensions)
    if (const TerrainReader* other = find_extension(ext))
      throw Failure(fmt::format("terrain readers '{}' and '{}' both claim '{}'", other->name,
                                reader.name, ext));
  readers_.push_back(std::move(reader));
}

const TerrainReader* TerrainReaderRegistry::find_extension(const std::string& ext) const {
  for (const TerrainReader& r : readers_)
    if (std::find(r.extensions.begin(), r.extensions.end(), ext) != r.extensions.end()) return &r;
  return nullptr;
}

const TerrainReader* TerrainReaderRegistry::find(const std::string& path) const {
  return find_extension(lower_extension(path));
}

namespace {
// glTF's meshes, placed by their nodes; glTF is Y-up, so `up` does not apply.
TerrainData read_gltf_terrain(const TerrainSettings& settings, const Log&) {
  TerrainData d;
  d.mesh = read_gltf_mesh(settings.source);
  d.format = "glTF mesh";
  return d;
}
}  // namespace

TerrainReaderRegistry builtin_terrain_readers() {
  TerrainReaderRegistry registry;
  // Through the image module (core/image_io.h): it may still be loading.
  registry.add({"height map",
                {".png", ".tif", ".tiff", ".exr"},
                [](const TerrainSettings& s, const Log& log) {
                  return image_io().read_height_map(s, log);
                }});
  registry.add({"ESRI ASCII grid", {".asc"}, read_ascii_grid});
  registry.add({"mesh", {".obj", ".ply", ".off", ".stl"}, read_mesh_file});
  registry.add({"glTF", {".gltf", ".glb"}, read_gltf_terrain});
  return registry;
}

TerrainData read_terrain(const TerrainReaderRegistry& readers, const TerrainSettings& settings,
                         const Log& log) {
  const TerrainReader* reader = readers.find(settings.source);
  if (!reader) {
    std::string known;
    for (const TerrainReader& r : readers.readers())
      for (const std::string& e : r.extensions) known += (known.empty() ? "" : " ") + e;
    throw InputError(settings.source_location,
                     fmt::format("{}: no terrain reader for this extension (known: {})",
                                 settings.source, known));
  }
  if (!std::filesystem::exists(settings.source))
    throw InputError(settings.source_location,
                     fmt::format("terrain file '{}' does not exist", settings.source));
  TerrainData data = reader->read(settings, log);
  if (data.degenerate_faces_removed)
    log.warning(fmt::format("{}: removed {} degenerate faces", settings.source,
                            data.degenerate_faces_removed));
  return data;
}

}  // namespace tsun
