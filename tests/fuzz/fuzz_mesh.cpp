// OBJ, PLY, OFF and STL through OpenMesh and tsun's own checks.
#include "fuzz_input.h"
#include "tsun/scene/scene.h"
#include "tsun/terrain/readers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* kExt[] = {".obj", ".ply", ".off", ".stl"};
  const size_t k = tsun::fuzz::pick(data, size, 4);
  tsun::TerrainSettings t;
  t.source = tsun::fuzz::as_file(data, size, kExt[k]);
  tsun::fuzz::expect_only_input_errors([&] { tsun::read_mesh_file(t, tsun::Log()); });
  return 0;
}
