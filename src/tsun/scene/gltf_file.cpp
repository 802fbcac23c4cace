#include "tsun/scene/gltf_file.h"

#include <Imath/ImathQuat.h>
#include <fmt/format.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include "tsun/core/error.h"

namespace tsun {
namespace {

// tsun reads no texture: images are left undecoded (a crafted PNG inside a glTF is never
// parsed).
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

tinygltf::Model load(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  std::string err, warn;
  const bool binary = std::filesystem::path(path).extension() == ".glb";
  bool ok = false;
  try {
    ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  } catch (const std::exception& e) {  // nlohmann::json and bad_alloc from crafted files
    err = e.what();
  }
  if (!ok) throw InputError({path, 0, 0}, fmt::format("cannot read the glTF file: {}", err));
  return model;
}

// tinygltf 2.7 checks no count, offset or stride against its buffer: every accessor is checked
// here before a byte is read. Returns the address of element 0 and the stride.
struct AccessorBytes {
  const unsigned char* first = nullptr;
  size_t stride = 0, count = 0;
};

AccessorBytes accessor_bytes(const tinygltf::Model& m, int index, size_t element,
                             const std::string& path) {
  auto bad = [&](const std::string& why) {
    return InputError({path, 0, 0}, fmt::format("accessor {}: {}", index, why));
  };
  if (index < 0 || size_t(index) >= m.accessors.size())
    throw InputError({path, 0, 0}, fmt::format("accessor {} does not exist (the file has {})",
                                               index, m.accessors.size()));
  const tinygltf::Accessor& a = m.accessors[size_t(index)];
  if (a.sparse.isSparse) throw bad("sparse accessors are not read by tsun");
  if (a.bufferView < 0 || size_t(a.bufferView) >= m.bufferViews.size())
    throw bad(fmt::format("its bufferView {} does not exist", a.bufferView));
  const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
  if (v.buffer < 0 || size_t(v.buffer) >= m.buffers.size())
    throw bad(
        fmt::format("bufferView {} names buffer {}, which does not exist", a.bufferView, v.buffer));
  const size_t buffer = m.buffers[size_t(v.buffer)].data.size();
  if (v.byteOffset > buffer || v.byteLength > buffer - v.byteOffset)
    throw bad(fmt::format("bufferView {} (offset {}, length {}) runs past its buffer of {} bytes",
                          a.bufferView, v.byteOffset, v.byteLength, buffer));
  const size_t stride = v.byteStride ? v.byteStride : element;
  if (stride < element || stride > 252)
    throw bad(fmt::format("byteStride {} does not fit elements of {} bytes", stride, element));
  AccessorBytes out;
  out.stride = stride;
  out.count = a.count;
  if (a.count == 0) return out;
  // count is bounded by the view's length before any product, so nothing overflows.
  if (a.byteOffset > v.byteLength || a.count > v.byteLength ||
      (a.count - 1) * stride + element > v.byteLength - a.byteOffset)
    throw bad(
        fmt::format("{} elements of {} bytes (stride {}) from offset {} run past its "
                    "bufferView of {} bytes",
                    a.count, element, stride, a.byteOffset, v.byteLength));
  out.first = m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
  return out;
}

// The floats of an accessor (FLOAT components only), `width` per element, every one finite.
std::vector<float> floats(const tinygltf::Model& m, int index, int width, const std::string& path) {
  if (index >= 0 && size_t(index) < m.accessors.size()) {
    const tinygltf::Accessor& a = m.accessors[size_t(index)];
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
      throw InputError({path, 0, 0},
                       fmt::format("accessor {} is not float; tsun reads float ones", index));
    if (tinygltf::GetNumComponentsInType(uint32_t(a.type)) != width)
      throw InputError({path, 0, 0},
                       fmt::format("accessor {} has {} components, {} expected", index,
                                   tinygltf::GetNumComponentsInType(uint32_t(a.type)), width));
  }
  const AccessorBytes b = accessor_bytes(m, index, sizeof(float) * size_t(width), path);
  std::vector<float> out(b.count * size_t(width));
  for (size_t i = 0; i < b.count; ++i)
    std::memcpy(&out[i * size_t(width)], b.first + i * b.stride, sizeof(float) * size_t(width));
  for (float x : out)
    if (!std::isfinite(x))
      throw InputError({path, 0, 0}, fmt::format("accessor {} holds a non-finite number", index));
  return out;
}

std::vector<uint32_t> indices(const tinygltf::Model& m, int index, const std::string& path) {
  if (index < 0 || size_t(index) >= m.accessors.size())
    throw InputError({path, 0, 0}, fmt::format("index accessor {} does not exist", index));
  const tinygltf::Accessor& a = m.accessors[size_t(index)];
  const size_t size = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                      : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                      : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                                  : 0;
  if (size == 0)
    throw InputError({path, 0, 0},
                     fmt::format("index accessor {} is not of unsigned integers", index));
  const AccessorBytes b = accessor_bytes(m, index, size, path);
  std::vector<uint32_t> out(b.count);
  for (size_t i = 0; i < b.count; ++i) {
    const unsigned char* q = b.first + i * b.stride;
    out[i] = size == 1   ? q[0]
             : size == 2 ? uint32_t(q[0] | q[1] << 8)
                         : uint32_t(q[0] | q[1] << 8 | q[2] << 16 | uint32_t(q[3]) << 24);
  }
  return out;
}

// A node's local transform from translation, rotation (x, y, z, w) and scale, as a matrix for
// row vectors (p' = p M, Imath's convention, as Imath's quaternion gives its rotation).
M44d trs(const std::array<double, 3>& t, const std::array<double, 4>& q,
         const std::array<double, 3>& s) {
  const M33d r = Imath::Quatd(q[3], q[0], q[1], q[2]).toMatrix33();
  return M44d(r[0][0] * s[0], r[0][1] * s[0], r[0][2] * s[0], 0, r[1][0] * s[1], r[1][1] * s[1],
              r[1][2] * s[1], 0, r[2][0] * s[2], r[2][1] * s[2], r[2][2] * s[2], 0, t[0], t[1],
              t[2], 1);
}

struct NodeRest {
  std::array<double, 3> t{0, 0, 0}, s{1, 1, 1};
  std::array<double, 4> q{0, 0, 0, 1};
  bool has_matrix = false;
  M44d matrix;
};

NodeRest rest_of(const tinygltf::Node& n) {
  NodeRest r;
  if (n.matrix.size() == 16) {
    r.has_matrix = true;
    r.matrix = M44d(n.matrix[0], n.matrix[1], n.matrix[2], n.matrix[3], n.matrix[4], n.matrix[5],
                    n.matrix[6], n.matrix[7], n.matrix[8], n.matrix[9], n.matrix[10], n.matrix[11],
                    n.matrix[12], n.matrix[13], n.matrix[14], n.matrix[15]);
    return r;
  }
  for (size_t i = 0; i < n.translation.size() && i < 3; ++i) r.t[i] = n.translation[i];
  for (size_t i = 0; i < n.rotation.size() && i < 4; ++i) r.q[i] = n.rotation[i];
  for (size_t i = 0; i < n.scale.size() && i < 3; ++i) r.s[i] = n.scale[i];
  return r;
}

// Nodes of the default scene, parents before children, with each node's parent. A node index
// out of range, or a node reached twice (a cycle, or a child shared by two parents, which glTF
// forbids), is refused; the walk keeps its own stack, so depth cannot overflow the call stack.
std::vector<int> scene_nodes(const tinygltf::Model& m, std::vector<int>& parent,
                             const std::string& path) {
  parent.assign(m.nodes.size(), -1);
  std::vector<char> seen(m.nodes.size(), 0);
  std::vector<int> order;
  const int s = m.defaultScene >= 0 ? m.defaultScene : 0;
  if (size_t(s) >= m.scenes.size()) {
    if (m.defaultScene >= 0)
      throw InputError({path, 0, 0}, fmt::format("the default scene {} does not exist", s));
    return order;
  }
  std::vector<std::pair<int, int>> todo;  // node, parent
  const std::vector<int>& roots = m.scenes[size_t(s)].nodes;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) todo.emplace_back(*it, -1);
  while (!todo.empty()) {
    const auto [n, p] = todo.back();
    todo.pop_back();
    if (n < 0 || size_t(n) >= m.nodes.size())
      throw InputError({path, 0, 0},
                       fmt::format("node {} does not exist (the file has {})", n, m.nodes.size()));
    if (seen[size_t(n)])
      throw InputError(
          {path, 0, 0},
          fmt::format("node {} is reached twice (a cycle, or a child of two parents)", n));
    seen[size_t(n)] = 1;
    parent[size_t(n)] = p;
    order.push_back(n);
    const std::vector<int>& children = m.nodes[size_t(n)].children;
    for (auto it = children.rbegin(); it != children.rend(); ++it) todo.emplace_back(*it, n);
  }
  return order;
}

}  // namespace

CameraTrack read_gltf_camera(const std::string& path, double fps) {
  const tinygltf::Model m = load(path);
  std::vector<int> parent;
  const std::vector<int> order = scene_nodes(m, parent, path);
  int node = -1;
  for (int n : order) {
    const int c = m.nodes[size_t(n)].camera;
    if (c >= 0 && size_t(c) < m.cameras.size() && m.cameras[size_t(c)].type == "perspective") {
      node = n;
      break;
    }
  }
  if (node < 0) throw InputError({path, 0, 0}, "the glTF file has no perspective camera");
  const double yfov = m.cameras[size_t(m.nodes[size_t(node)].camera)].perspective.yfov;
  if (!(yfov > 0 && yfov < M_PI))
    throw InputError({path, 0, 0}, fmt::format("the camera's yfov {} is not between 0 and pi "
                                               "radians",
                                               yfov));
  const double fov = yfov * 180 / M_PI;
  std::vector<int> chain;  // the camera's node and its parents
  for (int n = node; n >= 0; n = parent[size_t(n)]) chain.push_back(n);

  // The animation channels on the chain, and every key time they have.
  struct Channel {
    int node;
    std::string path;
    std::vector<float> times, values;
    std::string interpolation;
  };
  std::vector<Channel> channels;
  std::set<int> frames;
  for (const tinygltf::Animation& a : m.animations)
    for (const tinygltf::AnimationChannel& c : a.channels) {
      if (std::find(chain.begin(), chain.end(), c.target_node) == chain.end()) continue;
      if (c.target_path != "translation" && c.target_path != "rotation" && c.target_path != "scale")
        continue;
      if (c.sampler < 0 || size_t(c.sampler) >= a.samplers.size())
        throw InputError({path, 0, 0}, fmt::format("animation '{}': sampler {} does not exist",
                                                   a.name, c.sampler));
      const tinygltf::AnimationSampler& s = a.samplers[size_t(c.sampler)];
      Channel ch{c.target_node, c.target_path, floats(m, s.input, 1, path), {}, s.interpolation};
      const int width = c.target_path == "rotation" ? 4 : 3;
      ch.values = floats(m, s.output, width, path);
      // The output holds one value (three for CUBICSPLINE) per key time; fewer would be read
      // past its end.
      const size_t per_key = ch.interpolation == "CUBICSPLINE" ? 3 : 1;
      if (ch.values.size() < ch.times.size() * per_key * size_t(width))
        throw InputError(
            {path, 0, 0},
            fmt::format("animation '{}': sampler {} has {} key times but {} values", a.name,
                        c.sampler, ch.times.size(), ch.values.size() / (per_key * size_t(width))));
      // Key times ascend (binary search relies on it) and map to frames an int holds.
      for (size_t k = 0; k < ch.times.size(); ++k) {
        if (std::fabs(double(ch.times[k]) * fps) > 1e9)
          throw InputError(
              {path, 0, 0},
              fmt::format("animation '{}': key time {} is beyond frame 1e9", a.name, ch.times[k]));
        if (k > 0 && ch.times[k] < ch.times[k - 1])
          throw InputError({path, 0, 0},
                           fmt::format("animation '{}': key times go backwards ({} after {})",
                                       a.name, ch.times[k], ch.times[k - 1]));
      }
      if (ch.interpolation == "CUBICSPLINE") {  // in-tangent, value, out-tangent: keep values
        std::vector<float> v;
        for (size_t k = 0; k < ch.times.size(); ++k)
          v.insert(v.end(), ch.values.begin() + long((3 * k + 1) * width),
                   ch.values.begin() + long((3 * k + 2) * width));
        ch.values = v;
      }
      for (float t : ch.times) frames.insert(int(std::lround(double(t) * fps)));
      channels.push_back(std::move(ch));
    }

  auto pose_at = [&](double time) {
    M44d world;  // identity
    for (int n : chain) {
      NodeRest r = rest_of(m.nodes[size_t(n)]);
      for (const Channel& c : channels) {
        if (c.node != n || c.times.empty()) continue;
        const int width = c.path == "rotation" ? 4 : 3;
        // The keys around `time`, linear (rotations normalised) or held for STEP.
        size_t k =
            size_t(std::upper_bound(c.times.begin(), c.times.end(), float(time)) - c.times.begin());
        const size_t a = k == 0 ? 0 : k - 1, b = std::min(k, c.times.size() - 1);
        double f = 0;
        if (a != b && c.interpolation != "STEP")
          f = (time - c.times[a]) / std::max(1e-12, double(c.times[b] - c.times[a]));
        double v[4];
        for (int i = 0; i < width; ++i)
          v[i] = c.values[a * width + size_t(i)] * (1 - f) + c.values[b * width + size_t(i)] * f;
        if (width == 4) {
          const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
          for (double& x : v) x /= l > 0 ? l : 1;
          r.q = {v[0], v[1], v[2], v[3]};
        } else if (c.path == "translation") {
          r.t = {v[0], v[1], v[2]};
        } else {
          r.s = {v[0], v[1], v[2]};
        }
        r.has_matrix = false;
      }
      world = world * (r.has_matrix ? r.matrix : trs(r.t, r.q, r.s));  // child first, then parents
    }
    CameraSample s;
    V3d origin, ahead, above;
    world.multVecMatrix(V3d(0, 0, 0), origin);
    world.multVecMatrix(V3d(0, 0, -1), ahead);
    world.multVecMatrix(V3d(0, 1, 0), above);
    s.position = origin, s.forward = (ahead - origin).normalized(),
    s.up = (above - origin).normalized();
    s.fov = fov;
    for (const V3d& v : {s.position, s.forward, s.up})
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw InputError({path, 0, 0}, "the camera's node transforms give a non-finite pose");
    return s;
  };

  CameraTrack track;
  track.file = path;
  if (frames.empty()) {
    track.still = true;
    track.samples.push_back(pose_at(0));
    return track;
  }
  for (int f : frames) {
    CameraSample s = pose_at(double(f) / fps);
    s.frame = f;
    track.samples.push_back(s);
  }
  return track;
}

PolygonMesh read_gltf_mesh(const std::string& path) {
  const tinygltf::Model m = load(path);
  std::vector<int> parent;
  const std::vector<int> order = scene_nodes(m, parent, path);
  std::vector<M44d> world(m.nodes.size());
  PolygonMesh out;
  std::map<std::array<float, 3>, int> welded;
  for (int n : order) {
    const NodeRest r = rest_of(m.nodes[size_t(n)]);
    const M44d local = r.has_matrix ? r.matrix : trs(r.t, r.q, r.s);
    world[size_t(n)] = parent[size_t(n)] >= 0 ? local * world[size_t(parent[size_t(n)])] : local;
    const int mesh = m.nodes[size_t(n)].mesh;
    if (mesh < 0 || size_t(mesh) >= m.meshes.size()) continue;
    for (const tinygltf::Primitive& p : m.meshes[size_t(mesh)].primitives) {
      if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES) continue;
      auto pos = p.attributes.find("POSITION");
      if (pos == p.attributes.end()) continue;
      const std::vector<float> xyz = floats(m, pos->second, 3, path);
      // Exporters split a vertex wherever its normal or UV differs (Blender's does at every
      // flat-shaded face): weld vertices at the same place, so the terrain is one surface whose
      // edges, silhouettes and streamlines run across faces.
      std::vector<int> index_of(xyz.size() / 3);
      for (size_t i = 0; i + 2 < xyz.size(); i += 3) {
        V3d q;
        world[size_t(n)].multVecMatrix(V3d(xyz[i], xyz[i + 1], xyz[i + 2]), q);
        const V3f p(float(q.x), float(q.y), float(q.z));
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
          throw InputError({path, 0, 0},
                           fmt::format("node {} places a vertex at a non-finite position", n));
        auto [it, added] =
            welded.try_emplace(std::array<float, 3>{p.x, p.y, p.z}, int(out.positions.size()));
        if (added) out.positions.push_back(p);
        index_of[i / 3] = it->second;
      }
      std::vector<uint32_t> idx;
      if (p.indices >= 0) {
        idx = indices(m, p.indices, path);
      } else {
        for (uint32_t i = 0; i < xyz.size() / 3; ++i) idx.push_back(i);
      }
      for (const uint32_t i : idx)
        if (i >= index_of.size())
          throw InputError({path, 0, 0}, fmt::format("mesh {}: index {} is past its {} vertices",
                                                     mesh, i, index_of.size()));
      for (size_t i = 0; i + 2 < idx.size(); i += 3) {
        const int a = index_of.at(idx[i]), b = index_of.at(idx[i + 1]), c = index_of.at(idx[i + 2]);
        if (a == b || b == c || a == c) continue;  // welded away to nothing
        out.face_sizes.push_back(3);
        for (int v : {a, b, c}) out.face_indices.push_back(v);
      }
    }
  }
  if (out.face_sizes.empty())
    throw InputError({path, 0, 0}, "the glTF file has no triangle meshes");
  return out;
}

}  // namespace tsun
