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

tinygltf::Model load(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool binary = std::filesystem::path(path).extension() == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) throw InputError({path, 0, 0}, fmt::format("cannot read the glTF file: {}", err));
  return model;
}

// The floats of an accessor (FLOAT components only), `width` per element.
std::vector<float> floats(const tinygltf::Model& m, int index, int width, const std::string& path) {
  const tinygltf::Accessor& a = m.accessors.at(size_t(index));
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw InputError({path, 0, 0},
                     fmt::format("accessor {} is not float; tsun reads float ones", index));
  const tinygltf::BufferView& v = m.bufferViews.at(size_t(a.bufferView));
  const tinygltf::Buffer& b = m.buffers.at(size_t(v.buffer));
  const size_t stride = v.byteStride ? v.byteStride : sizeof(float) * width;
  std::vector<float> out(a.count * size_t(width));
  for (size_t i = 0; i < a.count; ++i)
    std::memcpy(&out[i * width], b.data.data() + v.byteOffset + a.byteOffset + i * stride,
                sizeof(float) * width);
  return out;
}

std::vector<uint32_t> indices(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors.at(size_t(index));
  const tinygltf::BufferView& v = m.bufferViews.at(size_t(a.bufferView));
  const unsigned char* p = m.buffers.at(size_t(v.buffer)).data.data() + v.byteOffset + a.byteOffset;
  const size_t size = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                      : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                                                                                  : 4;
  const size_t stride = v.byteStride ? v.byteStride : size;
  std::vector<uint32_t> out(a.count);
  for (size_t i = 0; i < a.count; ++i) {
    const unsigned char* q = p + i * stride;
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

// Nodes of the default scene, parents before children, with each node's parent.
std::vector<int> scene_nodes(const tinygltf::Model& m, std::vector<int>& parent) {
  parent.assign(m.nodes.size(), -1);
  std::vector<int> order;
  const int s = m.defaultScene >= 0 ? m.defaultScene : 0;
  std::function<void(int, int)> visit = [&](int n, int p) {
    parent[size_t(n)] = p;
    order.push_back(n);
    for (int c : m.nodes[size_t(n)].children) visit(c, n);
  };
  if (size_t(s) < m.scenes.size())
    for (int n : m.scenes[size_t(s)].nodes) visit(n, -1);
  return order;
}

}  // namespace

CameraTrack read_gltf_camera(const std::string& path, double fps) {
  const tinygltf::Model m = load(path);
  std::vector<int> parent;
  const std::vector<int> order = scene_nodes(m, parent);
  int node = -1;
  for (int n : order) {
    const int c = m.nodes[size_t(n)].camera;
    if (c >= 0 && size_t(c) < m.cameras.size() && m.cameras[size_t(c)].type == "perspective") {
      node = n;
      break;
    }
  }
  if (node < 0) throw InputError({path, 0, 0}, "the glTF file has no perspective camera");
  const double fov = m.cameras[size_t(m.nodes[size_t(node)].camera)].perspective.yfov * 180 / M_PI;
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
      const tinygltf::AnimationSampler& s = a.samplers.at(size_t(c.sampler));
      Channel ch{c.target_node, c.target_path, floats(m, s.input, 1, path), {}, s.interpolation};
      const int width = c.target_path == "rotation" ? 4 : 3;
      ch.values = floats(m, s.output, width, path);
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
  const std::vector<int> order = scene_nodes(m, parent);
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
        auto [it, added] =
            welded.try_emplace(std::array<float, 3>{p.x, p.y, p.z}, int(out.positions.size()));
        if (added) out.positions.push_back(p);
        index_of[i / 3] = it->second;
      }
      std::vector<uint32_t> idx;
      if (p.indices >= 0) {
        idx = indices(m, p.indices);
      } else {
        for (uint32_t i = 0; i < xyz.size() / 3; ++i) idx.push_back(i);
      }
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
