// glTF and GLB, as terrain and as camera (tinygltf 2.7 checks no bounds; tsun does).
#include "fuzz_input.h"
#include "tsun/scene/gltf_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const size_t k = tsun::fuzz::pick(data, size, 2);
  const std::string path = tsun::fuzz::as_file(data, size, k ? ".glb" : ".gltf");
  tsun::fuzz::expect_only_input_errors([&] { tsun::read_gltf_mesh(path); });
  tsun::fuzz::expect_only_input_errors([&] { tsun::read_gltf_camera(path, 24); });
  return 0;
}
