// OBJ, PLY, OFF and STL through OpenMesh and tsun's own checks.
#include <OpenMesh/Core/System/omstream.hh>

#include "fuzz_input.h"
#include "tsun/scene/scene.h"
#include "tsun/terrain/readers.h"

// OpenMesh's readers print to stderr as they go; a slow input then held stderr's lock when
// libFuzzer's timeout handler printed its report, and the fuzzer hung instead of reporting.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  omerr().disable();
  omlog().disable();
  omout().disable();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* kExt[] = {".obj", ".ply", ".off", ".stl"};
  const size_t k = tsun::fuzz::pick(data, size, 4);
  tsun::TerrainSettings t;
  t.source = tsun::fuzz::as_file(data, size, kExt[k]);
  tsun::fuzz::expect_only_input_errors([&] { tsun::read_mesh_file(t, tsun::Log()); });
  return 0;
}
