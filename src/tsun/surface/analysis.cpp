#include "tsun/surface/analysis.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "tsun/core/random.h"
#include "tsun/scene/camera.h"
#include "tsun/surface/topology.h"

namespace tsun {

const std::vector<ParamDecl>& surface_param_decls() {
  static const std::vector<ParamDecl> decls{
      ParamDecl::real("alpha", 0.5, 0, 1,
                      "weight of gravity in the face field t(F) against the curvature directions"),
      ParamDecl::integer("smoothing", -1, -1, 1000,
                         "passes of the vertex direction averaging (-1: AVG(S), the thesis's)"),
      ParamDecl::integer("max_segments", 400, 1, 100000, "faces a streamline crosses at most"),
      ParamDecl::integer("ridge_threshold", 3, 0, 1000000,
                         "S_threshold: a face is a ridge face when at most this many streamlines "
                         "cross it (1: the thesis's peak face; on a DEM a crest is a few faces "
                         "wide)"),
  };
  return decls;
}

SurfaceParams surface_params_from(const ParamSet& p) {
  SurfaceParams s;
  s.alpha = float(p.real("alpha"));
  s.smoothing = int(p.integer("smoothing"));
  s.max_segments = int(p.integer("max_segments"));
  s.ridge_threshold = int(p.integer("ridge_threshold"));
  return s;
}

namespace {

const V3f kGravity(0, -1, 0);

V3f on_plane(const V3f& v, const V3f& n) {
  return v - n * v.dot(n);
}
V3f unit_or_zero(const V3f& v) {
  const float l = v.length();
  return l > 1e-12f ? v / l : V3f(0, 0, 0);
}

// A symmetric 3x3 matrix, the six entries xx, xy, xz, yy, yz, zz.
using Sym3 = std::array<float, 6>;

// Per face, the second fundamental form from how the vertex normals turn along its edges
// (least squares over the three edges, in the face's own frame), as a 3D tensor.
Sym3 face_tensor(const TriangleMesh& m, size_t f) {
  const auto& t = m.triangles[f];
  const V3f p[3] = {m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]};
  const V3f n[3] = {m.vertex_normals[t[0]], m.vertex_normals[t[1]], m.vertex_normals[t[2]]};
  const V3f N = m.face_normals[f];
  const V3f u = unit_or_zero(p[1] - p[0]), v = N.cross(u);
  double A[3][3] = {}, b[3] = {};
  for (int k = 0; k < 3; ++k) {
    const V3f e = p[(k + 1) % 3] - p[k], dn = n[(k + 1) % 3] - n[k];
    const double eu = e.dot(u), ev = e.dot(v), du = dn.dot(u), dv = dn.dot(v);
    // [eu ev 0; 0 eu ev] [a b c]' = [du dv]'
    const double r0[3] = {eu, ev, 0}, r1[3] = {0, eu, ev};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) A[i][j] += r0[i] * r0[j] + r1[i] * r1[j];
      b[i] += r0[i] * du + r1[i] * dv;
    }
  }
  // Solve the 3x3 normal equations (Cramer's rule; a singular face gives no tensor).
  auto det3 = [](double M[3][3]) {
    return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
           M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
           M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  };
  const double D = det3(A);
  if (std::abs(D) < 1e-20) return {};
  double x[3];
  for (int c = 0; c < 3; ++c) {
    double M[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M[i][j] = j == c ? b[i] : A[i][j];
    x[c] = det3(M) / D;
  }
  const float a = float(x[0]), bb = float(x[1]), c = float(x[2]);
  auto entry = [&](int i, int j) {
    return a * u[i] * u[j] + bb * (u[i] * v[j] + v[i] * u[j]) + c * v[i] * v[j];
  };
  return {entry(0, 0), entry(0, 1), entry(0, 2), entry(1, 1), entry(1, 2), entry(2, 2)};
}

// The faces around each vertex: faces[first[v] .. first[v + 1]), in face order.
struct VertexFaces {
  std::vector<uint32_t> first, faces;
};
VertexFaces vertex_faces(const TriangleMesh& m) {
  const size_t V = m.positions.size(), F = m.triangles.size();
  VertexFaces out;
  out.first.assign(V + 1, 0);
  out.faces.resize(3 * F);
  for (const auto& t : m.triangles)
    for (int v : t) ++out.first[v + 1];
  for (size_t v = 0; v < V; ++v) out.first[v + 1] += out.first[v];
  std::vector<uint32_t> fill(out.first.begin(), out.first.end() - 1);
  for (size_t f = 0; f < F; ++f)
    for (int v : m.triangles[f]) out.faces[fill[v]++] = uint32_t(f);
  return out;
}

// Per vertex, the direction of least curvature: face tensors averaged by area over the faces
// around the vertex, projected on its tangent plane. Zero where the surface bends the same
// way in every direction (a plane, a sphere's cap): there is no direction to follow.
std::vector<V3f> principal_directions(const TriangleMesh& m, const VertexFaces& around) {
  const size_t V = m.positions.size(), F = m.triangles.size();
  // Curvatures below this (in 1 / the typical edge length) are rounding, not shape.
  const float edge =
      (m.bounds.max - m.bounds.min).length() / std::sqrt(float(std::max<size_t>(F, 1)));
  const float flat = 1e-4f / std::max(edge, 1e-12f);
  std::vector<Sym3> tensor(F);
  std::vector<float> area(F);
  tbb::parallel_for(size_t(0), F, [&](size_t f) {
    tensor[f] = face_tensor(m, f);
    const auto& t = m.triangles[f];
    area[f] = 0.5f * (m.positions[t[1]] - m.positions[t[0]])
                         .cross(m.positions[t[2]] - m.positions[t[0]])
                         .length();
  });
  const std::vector<uint32_t>& first = around.first;
  const std::vector<uint32_t>& faces = around.faces;

  std::vector<V3f> dir(V, V3f(0, 0, 0));
  tbb::parallel_for(size_t(0), V, [&](size_t v) {
    Sym3 T{};
    float w = 0;
    for (uint32_t i = first[v]; i < first[v + 1]; ++i) {
      const uint32_t f = faces[i];
      for (int k = 0; k < 6; ++k) T[k] += area[f] * tensor[f][k];
      w += area[f];
    }
    if (w <= 0) return;
    const V3f n = m.vertex_normals[v];
    // A tangent basis and the tensor's 2x2 form in it.
    const V3f t1 =
        unit_or_zero(std::abs(n.x) < 0.9f ? n.cross(V3f(1, 0, 0)) : n.cross(V3f(0, 1, 0)));
    const V3f t2 = n.cross(t1);
    auto apply = [&](const V3f& x) {
      return V3f(T[0] * x.x + T[1] * x.y + T[2] * x.z, T[1] * x.x + T[3] * x.y + T[4] * x.z,
                 T[2] * x.x + T[4] * x.y + T[5] * x.z) /
             w;
    };
    const float a = t1.dot(apply(t1)), b = t1.dot(apply(t2)), c = t2.dot(apply(t2));
    // Eigenvalues of [a b; b c].
    const float mean = 0.5f * (a + c), half = std::sqrt(0.25f * (a - c) * (a - c) + b * b);
    const float k1 = mean + half, k2 = mean - half;
    // No direction where the surface is flat, or bends about equally every way.
    if (std::max(std::abs(k1), std::abs(k2)) < flat ||
        half < 0.05f * std::max(std::abs(k1), std::abs(k2)))
      return;
    const float k = std::abs(k1) < std::abs(k2) ? k1 : k2;  // the least curvature
    // Eigenvector of [a b; b c] for k.
    V3f e = std::abs(b) > 1e-12f ? t1 * b + t2 * (k - a)
                                 : (std::abs(a - k) < std::abs(c - k) ? t1 : t2);
    dir[v] = unit_or_zero(e);
  });
  return dir;
}

// Face f's corners and normal, and how its barycentric coordinates change across it: one
// computation for face_rates() and the tracer's valley test, so the two agree to the bit.
struct FaceFrame {
  V3f p[3], N;
  float twice_area;
  FaceFrame(const TriangleMesh& m, int f) : N(m.face_normals[f]) {
    for (int i = 0; i < 3; ++i) p[i] = m.positions[m.triangles[f][i]];
    twice_area = (p[1] - p[0]).cross(p[2] - p[0]).dot(N);
  }
  V3f gradient(int i) const { return N.cross(p[(i + 2) % 3] - p[(i + 1) % 3]) / twice_area; }
  float coordinate(int i, const V3f& S, const V3f& grad) const {
    return std::max(0.0f, (S - p[(i + 1) % 3]).dot(grad));
  }
};

// Where S lies in face f (barycentric, by vertex) and how each coordinate changes per unit of
// travel along d; false for a face of no area.
bool face_rates(const TriangleMesh& m, int f, const V3f& d, float lambda_of[3], const V3f& S,
                float rate[3]) {
  const FaceFrame face(m, f);
  if (face.twice_area <= 0) return false;
  for (int i = 0; i < 3; ++i) {
    const V3f grad = face.gradient(i);
    lambda_of[i] = face.coordinate(i, S, grad);
    rate[i] = d.dot(grad);
  }
  return true;
}

// How each barycentric coordinate changes per unit of travel along each face's field, worked
// out once for a field: a step across a face is then a few multiplications.
std::vector<std::array<float, 3>> field_rates_of(const TriangleMesh& m,
                                                 const std::vector<V3f>& field) {
  std::vector<std::array<float, 3>> out(m.triangles.size());
  tbb::parallel_for(size_t(0), out.size(), [&](size_t f) {
    float lambda[3];
    const V3f& p0 = m.positions[m.triangles[f][0]];
    if (!face_rates(m, int(f), field[f], lambda, p0, out[f].data())) out[f] = {0, 0, 0};
  });
  return out;
}

// Tracing (7.3.1): from the seed, straight across each face along t(F) to an edge, into the
// face beyond, until the next face's direction turns back against ours (a ravine), a border,
// a face without a direction, or max_segments. Where the fields of two faces both run into
// their shared edge (a valley line), the streamline follows the edge down to its lower end
// and goes on from that vertex into whichever face the field there leads.
struct Tracer {
  const TriangleMesh& m;
  const MeshTopology& topo;
  const std::vector<uint32_t>& around_first;  // the faces around each vertex
  const std::vector<uint32_t>& around_faces;
  const std::vector<V3f>& field;
  const std::vector<std::array<float, 3>>& face_rates;
  int max_segments;

  // Appends the streamline's points to pts, and the faces it crosses to *through.
  void operator()(size_t seed, std::vector<V3f>& pts, std::vector<uint32_t>* through) const {
    V3f S = streamline_seed(m, seed);
    pts.push_back(S);
    if (!topo.face_ok[seed]) return;
    int f = int(seed);
    float lambda[3] = {1.0f / 3, 1.0f / 3, 1.0f / 3};  // S in f, by vertex
    for (int step = 0; step < max_segments; ++step) {
      if (through) through->push_back(uint32_t(f));
      const V3f d = field[f];
      if (d.length2() == 0) return;
      const float* rate = face_rates[f].data();
      float s = INFINITY;
      int exit = -1;
      for (int i = 0; i < 3; ++i)
        if (rate[i] < -1e-12f && -lambda[i] / rate[i] < s) s = -lambda[i] / rate[i], exit = i;
      if (exit < 0) return;
      const auto& tri = m.triangles[f];
      // Where it leaves: on edge (v_exit+1, v_exit+2), a share tau of the way along it.
      const int edge = (exit + 1) % 3;
      const float la = std::max(0.0f, lambda[edge] + s * rate[edge]);
      const float lb = std::max(0.0f, lambda[(edge + 1) % 3] + s * rate[(edge + 1) % 3]);
      const float tau = la + lb > 0 ? lb / (la + lb) : 0.5f;
      const int va = tri[edge], vb = tri[(edge + 1) % 3];
      S = m.positions[va] * (1 - tau) + m.positions[vb] * tau;
      pts.push_back(S);
      const int g = topo.across[f][edge];
      if (g < 0) return;
      if (field[g].length2() == 0 || field[g].dot(d) < 0) return;  // a ravine
      // The same point in g's coordinates: on g's edge between va and vb.
      const auto& tg = m.triangles[g];
      float lg[3];
      for (int i = 0; i < 3; ++i) lg[i] = tg[i] == va ? 1 - tau : tg[i] == vb ? tau : 0.0f;
      int opposite = 0;
      while (opposite < 3 && (tg[opposite] == va || tg[opposite] == vb)) ++opposite;
      // Does g's field lead into g from this edge, or straight back out of it?
      if (face_rates[g][opposite] >= 0 || opposite == 3) {
        f = g;
        for (int i = 0; i < 3; ++i) lambda[i] = lg[i];
        continue;
      }
      // A valley line: down the shared edge to its lower end...
      V3f along = unit_or_zero(d + field[g]);
      int vertex = (m.positions[vb] - m.positions[va]).dot(along) >= 0 ? vb : va;
      // ...and from vertex to vertex along it, until some face around the vertex has a field
      // that leads away into it (the valley opens out) or no lower neighbour lies ahead.
      int next = -1;
      for (; step < max_segments && next < 0; ++step) {
        S = m.positions[vertex];
        pts.push_back(S);
        float best_dot = 0;
        for (uint32_t i = around_first[vertex]; i < around_first[vertex + 1]; ++i) {
          const int h = int(around_faces[i]);
          if (!topo.face_ok[h] || field[h].length2() == 0) continue;
          // Only a face further ahead than the best so far can be chosen: the others need
          // not be tested.
          const float ahead = field[h].dot(along);
          if (ahead > best_dot && leads_into(h, S)) next = h, best_dot = ahead;
        }
        if (next >= 0) break;
        int lower = -1;
        float best = 0.5f;  // within 60 degrees of the valley's direction
        for (uint32_t i = topo.ring_start[vertex]; i < topo.ring_start[vertex + 1]; ++i) {
          const int q = topo.ring[i];
          if (!(m.positions[q].y < S.y)) continue;
          const float c = unit_or_zero(m.positions[q] - S).dot(along);
          if (c > best) lower = q, best = c;
        }
        if (lower < 0) return;  // the valley ends here: a pit
        along = unit_or_zero(m.positions[lower] - S);
        vertex = lower;
      }
      if (next < 0) return;
      f = next;
      for (int i = 0; i < 3; ++i) lambda[i] = m.triangles[f][i] == vertex ? 1.0f : 0.0f;
    }
  }

  // Whether face h's field leads from S (one of its vertices) into h: S lies in h, and no
  // coordinate that is (about) zero at S falls along the field. What face_rates() gives for S,
  // worked out only for the coordinates that fall (the rates are those of face_rates[h]), so
  // the same answer to the bit.
  bool leads_into(int h, const V3f& S) const {
    const FaceFrame face(m, h);
    if (face.twice_area <= 0) return false;
    for (int k = 0; k < 3; ++k)
      if (face_rates[h][k] < 0 && face.coordinate(k, S, face.gradient(k)) < 1e-5f) return false;
    return true;
  }
};

}  // namespace

V3f streamline_seed(const TriangleMesh& m, size_t s) {
  const auto& t0 = m.triangles[s];
  return (m.positions[t0[0]] + m.positions[t0[1]] + m.positions[t0[2]]) / 3.0f;
}

namespace {

// The share of the analysis done, for its progress: passed on rising and one call at a time.
// Each part's share is about its part of the time on a large terrain (a 4000x4000 DEM): the
// set-up and AVG(S) a sixth, the smoothing passes three tenths, the streamlines half.
class Done {
 public:
  explicit Done(const AnalysisProgress& to) : to_(to) {}
  void at(double done) {
    if (!to_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (done <= last_) return;
    last_ = done;
    to_(done);
  }

 private:
  const AnalysisProgress& to_;
  std::mutex mutex_;
  double last_ = 0;
};
constexpr double kSetUpShare = 0.15, kSmoothingShare = 0.3, kTracingShare = 0.5;

}  // namespace

SurfaceAnalysis analyse_surface(const TriangleMesh& m, const SurfaceParams& params,
                                const AnalysisProgress& progress) {
  SurfaceAnalysis out;
  const size_t V = m.positions.size(), F = m.triangles.size();
  Done done(progress);
  // OpenMesh's topology is built one face after another; what needs only the mesh is worked
  // out beside it, on the other threads.
  MeshTopology topo;
  VertexFaces around;
  std::vector<V3f> t, gref(F);
  auto directions = [&] {
    // Vertex directions, without sign: each turned to run with gravity on its tangent plane.
    around = vertex_faces(m);
    t = principal_directions(m, around);
    tbb::parallel_for(size_t(0), V, [&](size_t v) {
      const V3f g = on_plane(kGravity, m.vertex_normals[v]);
      if (t[v].dot(g) < 0) t[v] = -t[v];
    });
    // G_ref per face (Fig 7.1), unit.
    tbb::parallel_for(size_t(0), F, [&](size_t f) {
      gref[f] = unit_or_zero(on_plane(kGravity, m.face_normals[f]));
    });
  };
  tbb::parallel_invoke([&] { topo = build_topology(m); }, directions);
  out.skipped_faces = topo.skipped_faces;

  // The face field from the vertex directions.
  auto face_field = [&](const std::vector<V3f>& vertex_dir, std::vector<V3f>& field) {
    field.resize(F);
    tbb::parallel_for(size_t(0), F, [&](size_t f) {
      V3f sum(0, 0, 0);
      for (int v : m.triangles[f]) {
        V3f d = vertex_dir[v];
        if (d.dot(gref[f]) < 0) d = -d;  // no sign: run with gravity
        sum += d;
      }
      const V3f mix = gref[f] * params.alpha + unit_or_zero(sum) * (1 - params.alpha);
      field[f] = topo.face_ok[f] ? unit_or_zero(on_plane(mix, m.face_normals[f])) : V3f(0, 0, 0);
    });
  };

  // AVG(S), estimated with the unsmoothed field on every 61st face, sets the passes.
  std::vector<V3f> field;
  face_field(t, field);
  std::vector<std::array<float, 3>> rates = field_rates_of(m, field);
  int passes = params.smoothing;
  if (passes < 0) {
    const Tracer trace{m, topo, around.first, around.faces, field, rates, params.max_segments};
    const size_t n = (F + 60) / 61;  // faces 0, 61, 122, ...
    std::vector<uint32_t> crossed(n);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 256),
                      [&](const tbb::blocked_range<size_t>& r) {
                        std::vector<V3f> pts;
                        std::vector<uint32_t> through;
                        for (size_t i = r.begin(); i < r.end(); ++i) {
                          pts.clear(), through.clear();
                          trace(61 * i, pts, &through);
                          crossed[i] = uint32_t(through.size());
                        }
                      });
    double sum = 0;  // whole numbers: exact in any order
    for (uint32_t c : crossed) sum += c;
    passes = n ? std::clamp(int(std::lround(sum / double(n))), 1, 50) : 1;
  }
  out.smoothing_passes = passes;

  // Smoothing (7.3.1): t(P) = (t(P) + sum W_i t(Q_i)) / (1 + sum W_i), W_i = |PQ_i| / sum |PQ_j|.
  std::vector<float> weight(topo.ring.size());
  tbb::parallel_for(size_t(0), V, [&](size_t v) {
    const uint32_t a = topo.ring_start[v], b = topo.ring_start[v + 1];
    float total = 0;
    for (uint32_t i = a; i < b; ++i)
      total += weight[i] = (m.positions[topo.ring[i]] - m.positions[v]).length();
    for (uint32_t i = a; i < b; ++i) weight[i] = total > 0 ? weight[i] / total : 0;
  });
  done.at(kSetUpShare);
  std::vector<V3f> next(V);
  for (int pass = 0; pass < passes; ++pass) {
    tbb::parallel_for(size_t(0), V, [&](size_t v) {
      V3f sum = t[v];
      float total = 1;
      for (uint32_t i = topo.ring_start[v]; i < topo.ring_start[v + 1]; ++i) {
        V3f d = t[topo.ring[i]];
        if (d.dot(t[v]) < 0) d = -d;  // no sign: with ours
        sum += d * weight[i], total += weight[i];
      }
      next[v] = unit_or_zero(on_plane(sum / total, m.vertex_normals[v]));
    });
    std::swap(t, next);
    done.at(kSetUpShare + kSmoothingShare * double(pass + 1) / passes);
  }
  face_field(t, field);
  rates = field_rates_of(m, field);

  // One streamline per face, traced in parallel: only how many points and faces each has, and
  // how many streamlines cross each face, are kept.
  const Tracer trace{m, topo, around.first, around.faces, field, rates, params.max_segments};
  out.point_count.resize(F);
  out.crossed.resize(F);
  tbb::enumerable_thread_specific<std::vector<uint32_t>> crossings_per_thread(
      [&] { return std::vector<uint32_t>(F, 0); });
  std::atomic<size_t> traced{0};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, F, 4096),
                    [&](const tbb::blocked_range<size_t>& r) {
                      std::vector<V3f> pts;
                      std::vector<uint32_t> through;
                      // S_total counts a streamline once per face it passes; per thread, then
                      // summed (integer sums are exact in any order).
                      std::vector<uint32_t>& crossings = crossings_per_thread.local();
                      for (size_t f = r.begin(); f < r.end(); ++f) {
                        pts.clear(), through.clear();
                        trace(f, pts, &through);
                        out.point_count[f] = uint32_t(pts.size());
                        out.crossed[f] = uint32_t(through.size());
                        for (uint32_t g : through) ++crossings[g];
                      }
                      const size_t now = traced += r.size();
                      done.at(kSetUpShare + kSmoothingShare + kTracingShare * double(now) / F);
                    });
  double segments = 0;
  for (uint32_t c : out.crossed) segments += c;
  out.average_segments = F ? segments / double(F) : 0;

  // Ridge faces (7.3.2): crossed by at most S_threshold streamlines.
  out.crossings.resize(F);
  out.ridge.resize(F);
  tbb::parallel_for(size_t(0), F, [&](size_t g) {
    uint32_t crossings = 0;
    for (const std::vector<uint32_t>& c : crossings_per_thread) crossings += c[g];
    out.crossings[g] = crossings;
    // Not a border face (nothing flows in from beyond the edge, so its count says nothing),
    // nor one whose own streamline goes nowhere (a flat face: a lake, a plateau, counts only
    // itself).
    const auto& across = topo.across[g];
    const bool border = across[0] < 0 || across[1] < 0 || across[2] < 0;
    out.ridge[g] = topo.face_ok[g] && !border && out.crossed[g] >= 2 &&
                   crossings <= uint32_t(params.ridge_threshold);
  });

  done.at(kSetUpShare + kSmoothingShare + kTracingShare);
  // Level of detail (7.3.3): a quadtree over the ground plane. In each cell of each level the
  // streamline whose seed hashes lowest represents it; a streamline's level is the coarsest
  // level it represents. Representatives of a cell also represent its sub-cell, so the levels
  // nest: showing levels up to k shows everything levels up to k - 1 did.
  const Box3f& box = m.bounds;
  out.lod_min = V2f(box.min.x, box.min.z);
  out.lod_size = std::max({box.max.x - box.min.x, box.max.z - box.min.z, 1e-6f});
  int levels = 0;
  while (levels < 12 && (size_t(1) << (2 * levels)) < F) ++levels;
  out.lod_levels = levels;
  out.level.assign(F, uint8_t(levels));
  // A streamline's cell at the finest level; at level k it is that cell's index shifted down
  // (the scaling by a power of two is exact in floats, so this is floor(x 2^k) exactly).
  auto finest_cell = [&](size_t s) {
    const V3f p = streamline_seed(m, s);
    const int n = 1 << levels;
    const int cx = std::clamp(int((p.x - out.lod_min.x) / out.lod_size * float(n)), 0, n - 1);
    const int cz = std::clamp(int((p.z - out.lod_min.y) / out.lod_size * float(n)), 0, n - 1);
    return std::pair<size_t, size_t>(size_t(cx), size_t(cz));
  };
  auto cell = [&](const std::pair<size_t, size_t>& finest, int k) {
    const int shift = levels - k;
    return (finest.second >> shift) * (size_t(1) << k) + (finest.first >> shift);
  };
  // The lowest hash of each cell, on every thread: a minimum is the same in any order.
  std::vector<std::vector<uint64_t>> lowest(size_t(levels) + 1);
  for (int k = 0; k <= levels; ++k) lowest[k].resize(size_t(1) << (2 * k));
  tbb::parallel_for(tbb::blocked_range<size_t>(0, lowest[levels].size(), 1 << 16),
                    [&](const tbb::blocked_range<size_t>& r) {
                      std::fill(lowest[levels].begin() + long(r.begin()),
                                lowest[levels].begin() + long(r.end()), UINT64_MAX);
                    });
  tbb::parallel_for(size_t(0), F, [&](size_t s) {
    const uint64_t h = mix64(s);
    std::atomic_ref<uint64_t> slot(lowest[levels][cell(finest_cell(s), levels)]);
    uint64_t now = slot.load(std::memory_order_relaxed);
    while (h < now && !slot.compare_exchange_weak(now, h, std::memory_order_relaxed)) {
    }
  });
  for (int k = levels - 1; k >= 0; --k) {
    const int n = 1 << k;
    tbb::parallel_for(0, n, [&](int z) {
      for (int x = 0; x < n; ++x) {
        const auto& fine = lowest[k + 1];
        const size_t i = size_t(2 * z) * size_t(2 * n) + size_t(2 * x);
        lowest[k][size_t(z) * n + x] =
            std::min({fine[i], fine[i + 1], fine[i + 2 * n], fine[i + 2 * n + 1]});
      }
    });
  }
  tbb::parallel_for(size_t(0), F, [&](size_t s) {
    const uint64_t h = mix64(s);
    const std::pair<size_t, size_t> finest = finest_cell(s);
    for (int k = 0; k <= levels; ++k)
      if (lowest[k][cell(finest, k)] == h) {
        out.level[s] = uint8_t(k);
        return;
      }
  });
  out.field = std::move(field);
  out.field_rates = std::move(rates);
  out.topology = std::move(topo);
  out.vertex_face_start = std::move(around.first);
  out.vertex_faces = std::move(around.faces);
  out.max_segments = params.max_segments;
  done.at(1);
  return out;
}

void prepare_tracing(SurfaceAnalysis& a, const TriangleMesh& m) {
  VertexFaces around = vertex_faces(m);
  a.vertex_face_start = std::move(around.first);
  a.vertex_faces = std::move(around.faces);
  a.field_rates = field_rates_of(m, a.field);
}

void trace_streamline(const SurfaceAnalysis& a, const TriangleMesh& m, size_t s,
                      std::vector<V3f>& points) {
  if (a.field_rates.size() != m.triangles.size() || s >= m.triangles.size())
    throw std::logic_error("trace_streamline: the analysis is not prepared for this mesh");
  points.clear();
  const Tracer trace{m,       a.topology,    a.vertex_face_start, a.vertex_faces,
                     a.field, a.field_rates, a.max_segments};
  trace(s, points, nullptr);
}

std::vector<V3f> trace_streamline(const SurfaceAnalysis& a, const TriangleMesh& m, size_t s) {
  std::vector<V3f> points;
  trace_streamline(a, m, s, points);
  return points;
}

double lod_camera_level(const SurfaceAnalysis& a, const TriangleMesh& mesh, size_t s,
                        const ViewCamera& camera, double spacing_pixels) {
  const V3d seed = to_d(streamline_seed(mesh, s));
  const V3f& normal = mesh.face_normals[s];
  const V3d to_seed = seed - camera.position();
  const double distance = to_seed.length();
  // World size of `spacing_pixels` at that distance, and the level whose cells are that big.
  double world = spacing_pixels * distance * 2 * camera.tan_half_fov_y() / camera.height();
  if (world <= 0 || !(distance > 0)) return 1e9;
  // The quadtree's cells lie on the ground plane; a face shows a cell's worth of surface
  // (1 / cos slope of it) foreshortened by the angle it is seen at. Cells scaled by
  // sqrt(cos slope / |n . view|) give the same spacing on screen on a cliff facing the camera
  // as on flats seen at a grazing angle.
  const V3d n = to_d(normal);
  const double facing = std::max(0.05, std::abs(n.dot(to_seed)) / distance);
  const double level_ground = std::max(0.05, std::abs(n.y));
  world *= std::sqrt(level_ground / facing);
  return std::log2(double(a.lod_size) / world);
}

bool lod_selects(const SurfaceAnalysis& a, const TriangleMesh& mesh, size_t s,
                 const ViewCamera& camera, double spacing_pixels, double extra_levels) {
  return double(a.level[s]) <= lod_camera_level(a, mesh, s, camera, spacing_pixels) + extra_levels;
}

}  // namespace tsun
