#include "tsun/view/outline_paths.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tsun/core/math.h"
#include "tsun/core/random.h"

namespace tsun {

double OutlinePath::length() const {
  double l = 0;
  for (size_t i = 1; i < points.size(); ++i) l += (points[i] - points[i - 1]).length();
  return l;
}

OutlineEdges find_outline_edges(const TriangleMesh& mesh, const MeshEdges& edges, const V3d& eye,
                                double crease_angle) {
  const size_t F = mesh.triangles.size();
  // Front-facing: the normal points towards the eye, N . (P - C) < 0 (thesis 7.2).
  std::vector<uint8_t> front(F);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, F, 8192), [&](const auto& r) {
    for (size_t f = r.begin(); f != r.end(); ++f) {
      const V3f& p = mesh.positions[mesh.triangles[f][0]];
      front[f] = to_d(mesh.face_normals[f]).dot(to_d(p) - eye) < 0;
    }
  });
  std::vector<uint8_t> kind(edges.size());  // 0 none, 1 silhouette, 2 border, 3 crease
  const double crease_cos = std::cos(crease_angle * std::numbers::pi / 180);
  auto centroid = [&](int f) {
    const auto& t = mesh.triangles[size_t(f)];
    return (to_d(mesh.positions[t[0]]) + to_d(mesh.positions[t[1]]) + to_d(mesh.positions[t[2]])) /
           3.0;
  };
  tbb::parallel_for(tbb::blocked_range<size_t>(0, edges.size(), 8192), [&](const auto& r) {
    for (size_t e = r.begin(); e != r.end(); ++e) {
      const MeshEdge& m = edges[e];
      kind[e] = m.f1 < 0 ? 2 : (front[m.f0] != front[m.f1] ? 1 : 0);
      if (kind[e] == 0 && crease_angle > 0 && front[m.f0]) {
        const V3d n0 = to_d(mesh.face_normals[m.f0]).normalized();
        const V3d n1 = to_d(mesh.face_normals[m.f1]).normalized();
        // Convex: the other face falls away below this one's plane.
        if (n0.dot(n1) < crease_cos && (centroid(m.f1) - centroid(m.f0)).dot(n0) < 0) kind[e] = 3;
      }
    }
  });
  OutlineEdges out;
  for (size_t e = 0; e < edges.size(); ++e) {
    if (kind[e] == 1) out.silhouette.push_back(int(e));
    if (kind[e] == 2) out.border.push_back(int(e));
    if (kind[e] == 3) out.crease.push_back(int(e));
  }
  return out;
}

std::vector<EdgeChain> chain_edges(const TriangleMesh& mesh, const MeshEdges& edges,
                                   const std::vector<int>& selected) {
  // Vertex -> selected edges, as compressed rows.
  std::vector<int> start(mesh.positions.size() + 1, 0);
  for (int e : selected) {
    ++start[edges[e].v0 + 1];
    ++start[edges[e].v1 + 1];
  }
  for (size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  std::vector<int> incident(start.back());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int k = 0; k < int(selected.size()); ++k) {
    incident[fill[edges[selected[k]].v0]++] = k;
    incident[fill[edges[selected[k]].v1]++] = k;
  }
  std::vector<uint8_t> used(selected.size(), 0);
  auto other = [&](int k, int v) {
    return edges[selected[k]].v0 == v ? edges[selected[k]].v1 : edges[selected[k]].v0;
  };
  // From vertex v, having arrived from `prev`, the unused edge that turns least.
  auto next_edge = [&](int prev, int v) {
    V3d in = prev >= 0 ? (to_d(mesh.positions[v]) - to_d(mesh.positions[prev])) : V3d(0);
    double in_len = in.length();
    int best = -1;
    double best_cos = -2;
    for (int i = start[v]; i < start[v + 1]; ++i) {
      int k = incident[i];
      if (used[k]) continue;
      V3d out = to_d(mesh.positions[other(k, v)]) - to_d(mesh.positions[v]);
      double c = in_len > 0 ? in.dot(out) / (in_len * out.length()) : 0;
      if (c > best_cos) {
        best_cos = c;
        best = k;
      }
    }
    return best;
  };
  auto walk = [&](std::vector<int>& chain, std::vector<int>& chain_edges) {
    while (true) {
      int v = chain.back(), prev = chain.size() > 1 ? chain[chain.size() - 2] : -1;
      int k = next_edge(prev, v);
      if (k < 0) return;
      used[k] = 1;
      chain.push_back(other(k, v));
      chain_edges.push_back(selected[k]);
    }
  };
  std::vector<EdgeChain> chains;
  for (int k = 0; k < int(selected.size()); ++k) {
    if (used[k]) continue;
    used[k] = 1;
    std::vector<int> fwd{edges[selected[k]].v0, edges[selected[k]].v1}, fwd_e{selected[k]};
    walk(fwd, fwd_e);
    std::vector<int> back{fwd[1], fwd[0]}, back_e{selected[k]};
    walk(back, back_e);
    // back runs from the first edge backwards: reverse it and join it to fwd.
    EdgeChain chain;
    chain.vertices.assign(back.rbegin(), back.rend() - 2);
    chain.vertices.insert(chain.vertices.end(), fwd.begin(), fwd.end());
    chain.edges.assign(back_e.rbegin(), back_e.rend() - 1);
    chain.edges.insert(chain.edges.end(), fwd_e.begin(), fwd_e.end());
    chains.push_back(std::move(chain));
  }
  return chains;
}

namespace {

// Is a point of edge `e`, at camera distance d, visible at pixel (x, y)? It is when a pixel of
// the 3x3 neighbourhood shows one of the edge's own faces, or something no nearer than the
// point. (Comparing with the nearest depth around fails at ridges seen at a grazing angle:
// the slope in front of a ridge is nearer than the ridge itself.)
bool visible(const ViewBuffers& view, const MeshEdge& e, double px, double py, double d,
             double tolerance) {
  int x = int(std::floor(px)), y = int(std::floor(py));
  if (!view.depth.contains(x, y)) return false;
  const float limit = float(d * (1 - tolerance));
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (!view.depth.contains(x + dx, y + dy)) continue;
      int32_t f = view.face.at(x + dx, y + dy);
      if (f == e.f0 || (e.f1 >= 0 && f == e.f1) || view.depth.at(x + dx, y + dy) >= limit)
        return true;
    }
  return false;
}

// The part [t0, t1] of the camera-space segment a + (b - a) t, 0 <= t <= 1, that projects
// within the frame widened by `margin` pixels (empty when t0 > t1). Both ends are in front of
// the camera, so each frame edge is a plane through the eye and its test is linear in t.
void clip_to_frame(const ViewCamera& cam, const V3d& a, const V3d& b, double margin, double& t0,
                   double& t1) {
  const double kx =
      (1 + 2 * margin / cam.width()) * cam.tan_half_fov_y() * cam.width() / cam.height();  // tan_x
  const double ky = (1 + 2 * margin / cam.height()) * cam.tan_half_fov_y();
  // Inside where each of these is >= 0: x >= -kx (-z), x <= kx (-z), and the same for y.
  auto side = [&](const V3d& c, int k) {
    switch (k) {
      case 0:
        return c.x - kx * c.z;
      case 1:
        return -c.x - kx * c.z;
      case 2:
        return c.y - ky * c.z;
      default:
        return -c.y - ky * c.z;
    }
  };
  t0 = 0, t1 = 1;
  for (int k = 0; k < 4; ++k) {
    const double fa = side(a, k), fb = side(b, k);
    if (fa < 0 && fb < 0) {
      t0 = 1, t1 = 0;
      return;
    }
    if (fa < 0) t0 = std::max(t0, fa / (fa - fb));
    if (fb < 0) t1 = std::min(t1, fa / (fa - fb));
  }
}

}  // namespace

std::vector<OutlinePath> find_outline_paths(const TriangleMesh& mesh, const MeshEdges& edges,
                                            const ViewCamera& cam, const ViewBuffers& view,
                                            const OutlineOptions& options) {
  OutlineEdges found = find_outline_edges(mesh, edges, cam.position(), options.crease_angle);
  struct Chain {
    EdgeChain path;
    bool border, crease;
  };
  // The three kinds are chained side by side (each walk is serial, and they share nothing),
  // then joined in this order.
  std::vector<EdgeChain> silhouettes, borders, creases;
  tbb::parallel_invoke(
      [&] {
        if (options.silhouettes) silhouettes = chain_edges(mesh, edges, found.silhouette);
      },
      [&] {
        if (options.borders) borders = chain_edges(mesh, edges, found.border);
      },
      [&] { creases = chain_edges(mesh, edges, found.crease); });
  std::vector<Chain> chains;
  chains.reserve(silhouettes.size() + borders.size() + creases.size());
  for (auto& c : silhouettes) chains.push_back({std::move(c), false, false});
  for (auto& c : borders) chains.push_back({std::move(c), true, false});
  for (auto& c : creases) chains.push_back({std::move(c), false, true});

  // Each chain is sampled along its projection and cut where it is hidden or off screen.
  std::vector<std::vector<OutlinePath>> per_chain(chains.size());
  tbb::parallel_for(size_t(0), chains.size(), [&](size_t ci) {
    const Chain& chain = chains[ci];
    const std::vector<int>& vertices = chain.path.vertices;
    uint64_t chain_key = random_bits({uint64_t(vertices.front()), uint64_t(vertices.back()),
                                      uint64_t(chain.border) + 2 * uint64_t(chain.crease)});
    OutlinePath run;
    // The latest visible sample not yet in the run: added when the run ends between vertices.
    bool pending = false;
    V2f pending_point;
    float pending_depth = 0;
    // A run is named by its place among the chain's runs at least kNamedLength long (pixels at
    // 1080 lines): the slivers a hidden sample more or less makes, at another frame size or on
    // the next frame, do not rename the runs after them. Slivers count apart.
    constexpr double kNamedLength = 4;
    const double named_length = kNamedLength * picture_scale(cam.height());
    uint64_t named = 0, slivers = 0;
    auto close_run = [&]() {
      if (pending) run.points.push_back(pending_point), run.depth.push_back(pending_depth);
      pending = false;
      if (run.points.size() >= 2) {
        double length = 0;
        for (size_t k = 1; k < run.points.size(); ++k)
          length += double((run.points[k] - run.points[k - 1]).length());
        run.id = length >= named_length ? random_bits({chain_key, named++})
                                        : random_bits({chain_key, slivers++, 0x736c69766572});
        run.border = chain.border;
        run.crease = chain.crease;
        per_chain[ci].push_back(std::move(run));
        run = OutlinePath();
      } else {
        // Called for every hidden sample: an empty run stays as it is (a fresh OutlinePath
        // assigned here each time was a third of a render's time under ASan).
        run.points.clear(), run.depth.clear();
      }
    };
    for (size_t i = 0; i + 1 < vertices.size(); ++i) {
      const MeshEdge& edge = edges[chain.path.edges[i]];
      V3d a = cam.to_camera(to_d(mesh.positions[vertices[i]]));
      V3d b = cam.to_camera(to_d(mesh.positions[vertices[i + 1]]));
      const double zn = -cam.near_clip();
      if (a.z > zn || b.z > zn) {  // behind the near plane: the line breaks here
        close_run();
        continue;
      }
      V2d pa = cam.camera_to_pixel(a), pb = cam.camera_to_pixel(b);
      int steps = std::max(1, int(std::ceil((pb - pa).length() / options.sample_spacing)));
      steps = std::min(steps, 100000);
      // Only the samples near the frame are looked at: the others are off it, so hidden, and
      // one close_run() does what each of theirs would (an edge that starts off the frame
      // cannot continue a run, whose last point would be that same vertex).
      double t0, t1;
      clip_to_frame(cam, a, b, 2.0, t0, t1);
      if (t0 > t1) {
        close_run();
        continue;
      }
      const int first = std::max(0, int(std::floor(t0 * steps)) - 1);
      const int last = std::min(steps, int(std::ceil(t1 * steps)) + 1);
      if (first > 0) close_run();
      for (int s = first; s <= last; ++s) {
        if (s == 0 && !run.points.empty()) continue;  // the previous segment's end, already in
        double t = double(s) / steps;
        // Lerp in camera space, then project: the exact point of the 3D edge.
        V3d c = a + (b - a) * t;
        V2d p = cam.camera_to_pixel(c);
        float d = float(c.length());
        if (!visible(view, edge, p.x, p.y, d, options.visibility_tolerance)) {
          close_run();
          continue;
        }
        V2f q(float(p.x), float(p.y));
        // A run keeps its first sample, the mesh vertices it passes, and its last sample.
        if (run.points.empty() || s == steps) {
          run.points.push_back(q);
          run.depth.push_back(d);
          pending = false;
        } else {
          pending = true;
          pending_point = q;
          pending_depth = d;
        }
      }
      if (last < steps) close_run();
    }
    close_run();
  });
  std::vector<OutlinePath> paths;
  for (auto& v : per_chain)
    for (auto& p : v) paths.push_back(std::move(p));
  return paths;
}

}  // namespace tsun
