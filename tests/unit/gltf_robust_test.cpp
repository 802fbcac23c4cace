// Crafted glTF files: tinygltf 2.7 checks no accessor against its buffer, no node index and no
// cycle, so the reader does. Each case is refused as bad input (InputError naming the file),
// never read out of bounds (run under ASan, these would be heap overflows or stack overflows).
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "test_files.h"
#include "tsun/core/error.h"
#include "tsun/scene/gltf_file.h"

namespace tsun {
namespace {

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = uint32_t(uint8_t(bytes[i])) << 16 | uint32_t(uint8_t(bytes[i + 1])) << 8 |
                       uint8_t(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string floats_bytes(const std::vector<float>& v) {
  std::string s(v.size() * 4, '\0');
  std::memcpy(s.data(), v.data(), s.size());
  return s;
}

// One triangle (36 bytes of positions) as a terrain; `accessor`, `view` and `nodes` are the
// JSON of those arrays, with defaults that make a good file.
struct MeshGltf {
  std::string accessor = R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})";
  std::string view = R"({"buffer":0,"byteOffset":0,"byteLength":36})";
  std::string nodes = R"([{"mesh":0}])";
  std::string text() const {
    const std::string data = base64(floats_bytes({0, 0, 0, 1, 0, 0, 0, 0, 1}));
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":)" + nodes +
           R"(,"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"accessors":[)" +
           accessor + R"(],"bufferViews":[)" + view +
           R"(],"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" + data +
           R"("}]})";
  }
};

void expect_refused_mesh(const MeshGltf& g, const std::string& name) {
  auto dir = testing::temp_folder();
  const std::string file = testing::write_text(dir / (name + ".gltf"), g.text());
  try {
    read_gltf_mesh(file);
    ADD_FAILURE() << name << ": read without complaint";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(name + ".gltf"), std::string::npos) << e.what();
  }
}

TEST(GltfRobust, TheGoodTriangleReads) {
  auto dir = testing::temp_folder();
  const PolygonMesh m = read_gltf_mesh(testing::write_text(dir / "good.gltf", MeshGltf{}.text()));
  EXPECT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.face_sizes.size(), 1u);
}

TEST(GltfRobust, AccessorPastItsBuffer) {
  MeshGltf g;
  g.accessor = R"({"bufferView":0,"componentType":5126,"count":1000000,"type":"VEC3"})";
  expect_refused_mesh(g, "count_past_buffer");
  g.accessor = R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","byteOffset":8})";
  expect_refused_mesh(g, "offset_past_buffer");
  g = MeshGltf{};
  g.view = R"({"buffer":0,"byteOffset":0,"byteLength":36,"byteStride":16})";
  expect_refused_mesh(g, "stride_past_buffer");
  g.view = R"({"buffer":0,"byteOffset":0,"byteLength":36,"byteStride":4})";
  expect_refused_mesh(g, "stride_below_element");
  g.view = R"({"buffer":0,"byteOffset":30,"byteLength":36})";
  expect_refused_mesh(g, "view_past_buffer");
}

TEST(GltfRobust, CountTimesWidthOverflows) {
  MeshGltf g;
  // 2^62 elements of 12 bytes: the product wraps to a small size.
  g.accessor = R"({"bufferView":0,"componentType":5126,"count":4611686018427387904,"type":"VEC3"})";
  expect_refused_mesh(g, "count_overflows");
}

TEST(GltfRobust, MissingBufferViewAndWrongType) {
  MeshGltf g;
  g.accessor = R"({"componentType":5126,"count":3,"type":"VEC3"})";
  expect_refused_mesh(g, "no_buffer_view");
  g.accessor = R"({"bufferView":7,"componentType":5126,"count":3,"type":"VEC3"})";
  expect_refused_mesh(g, "buffer_view_out_of_range");
  g.accessor = R"({"bufferView":0,"componentType":5126,"count":3,"type":"SCALAR"})";
  expect_refused_mesh(g, "scalar_positions");
}

TEST(GltfRobust, NodeIndicesAndCycles) {
  MeshGltf g;
  g.nodes = R"([{"mesh":0,"children":[5]}])";
  expect_refused_mesh(g, "child_out_of_range");
  g.nodes = R"([{"mesh":0,"children":[0]}])";
  expect_refused_mesh(g, "own_child");
  g.nodes = R"([{"mesh":0,"children":[1]},{"children":[0]}])";
  expect_refused_mesh(g, "two_node_cycle");
  g.nodes = R"([{"mesh":0,"children":[1,1]},{}])";
  expect_refused_mesh(g, "shared_child");
}

std::string fmt_accessor(int view, size_t count, const std::string& type) {
  return R"({"bufferView":)" + std::to_string(view) + R"(,"componentType":5126,"count":)" +
         std::to_string(count) + R"(,"type":")" + type + R"("})";
}

// A camera whose node is animated: `times` key times and `values` translations.
std::string camera_gltf(const std::vector<float>& times, const std::vector<float>& values,
                        const std::string& yfov = "0.8") {
  const std::string bytes = floats_bytes(times) + floats_bytes(values);
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
         R"("nodes":[{"camera":0}],"cameras":[{"type":"perspective","perspective":{"yfov":)" +
         yfov +
         R"(,"znear":0.1}}],)"
         R"("animations":[{"channels":[{"sampler":0,"target":{"node":0,"path":"translation"}}],)"
         R"("samplers":[{"input":0,"output":1}]}],"accessors":[)" +
         fmt_accessor(0, times.size(), "SCALAR") + "," +
         fmt_accessor(1, values.size() / 3, "VEC3") +
         R"(],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" +
         std::to_string(times.size() * 4) + R"(},{"buffer":0,"byteOffset":)" +
         std::to_string(times.size() * 4) + R"(,"byteLength":)" +
         std::to_string(values.size() * 4) + R"(}],"buffers":[{"byteLength":)" +
         std::to_string(bytes.size()) + R"(,"uri":"data:application/octet-stream;base64,)" +
         base64(bytes) + R"("}]})";
}

TEST(GltfRobust, CameraAnimationAndFov) {
  auto dir = testing::temp_folder();
  // Good: three keys, three translations.
  const CameraTrack good = read_gltf_camera(
      testing::write_text(dir / "good.gltf", camera_gltf({0, 1, 2}, {0, 0, 0, 1, 0, 0, 2, 0, 0})),
      1);
  EXPECT_EQ(good.samples.size(), 3u);
  auto refused = [&](const std::string& name, const std::string& text) {
    const std::string file = testing::write_text(dir / (name + ".gltf"), text);
    try {
      read_gltf_camera(file, 24);
      ADD_FAILURE() << name << ": read without complaint";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name + ".gltf"), std::string::npos) << e.what();
    }
  };
  // Three key times, one value: the interpolation would read past the output.
  refused("short_output", camera_gltf({0, 1, 2}, {0, 0, 0}));
  // A time whose frame no int holds (lround of 2.4e31 is undefined).
  refused("huge_time", camera_gltf({0, 1e30f}, {0, 0, 0, 1, 0, 0}));
  refused("backwards_time", camera_gltf({1, 0}, {0, 0, 0, 1, 0, 0}));
  refused("zero_fov", camera_gltf({0, 1}, {0, 0, 0, 1, 0, 0}, "0"));
  refused("wide_fov", camera_gltf({0, 1}, {0, 0, 0, 1, 0, 0}, "3.5"));
}

}  // namespace
}  // namespace tsun
