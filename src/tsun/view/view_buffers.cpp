#include "tsun/view/view_buffers.h"
#include "tsun/core/lanes.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace tsun {
namespace {

constexpr int kBandRows = 8;

// A triangle on screen: pixel positions and 1/w (reciprocal of the distance along -Z), which
// is linear in screen space and grows towards the camera.
struct ScreenTriangle {
  float x[3], y[3], inv_w[3];
  int32_t face;
};

// Clips a camera-space triangle against the near plane (z <= -near) and projects what is left:
// 0, 1 or 2 screen triangles.
int project_triangle(const ViewCamera& cam, const V3d c[3], int32_t face, ScreenTriangle out[2]) {
  const double zn = -cam.near_clip();
  V3d poly[4];
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const V3d& a = c[i];
    const V3d& b = c[(i + 1) % 3];
    bool a_in = a.z <= zn, b_in = b.z <= zn;
    if (a_in) poly[n++] = a;
    if (a_in != b_in) {
      double t = (zn - a.z) / (b.z - a.z);
      poly[n++] = a + (b - a) * t;
    }
  }
  if (n < 3) return 0;
  auto put = [&](ScreenTriangle& s, int i, const V3d& p) {
    V2d px = cam.camera_to_pixel(p);
    s.x[i] = float(px.x);
    s.y[i] = float(px.y);
    s.inv_w[i] = float(1.0 / -p.z);
  };
  int count = 0;
  for (int k = 1; k + 1 < n; ++k) {
    ScreenTriangle& s = out[count++];
    s.face = face;
    put(s, 0, poly[0]);
    put(s, 1, poly[k]);
    put(s, 2, poly[k + 1]);
  }
  return count;
}

struct Raster {
  Grid<int32_t> face;
  Grid<float> inv_w;
};

// Top-left fill rule on edge functions, so a pixel on an edge shared by two triangles belongs
// to exactly one of them.
TSUN_INLINE bool inside(float e, float ex, float ey) {
  return e > 0 || (e == 0 && (ey > 0 || (ey == 0 && ex < 0)));
}

TSUN_AVX2_CLONES void rasterise_band(const std::vector<ScreenTriangle>& tris,
                                     const std::vector<uint32_t>& list, int y0, int y1, Raster& r) {
  const int W = r.face.width();
  for (uint32_t index : list) {
    const ScreenTriangle& t = tris[index];
    float area = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.y[1] - t.y[0]) * (t.x[2] - t.x[0]);
    if (area == 0) continue;
    // Orient counter-clockwise in pixel space (y down) so edge functions are positive inside.
    int i0 = 0, i1 = 1, i2 = 2;
    if (area < 0) {
      std::swap(i1, i2);
      area = -area;
    }
    const float X[3] = {t.x[i0], t.x[i1], t.x[i2]}, Y[3] = {t.y[i0], t.y[i1], t.y[i2]};
    const float IW[3] = {t.inv_w[i0], t.inv_w[i1], t.inv_w[i2]};
    int xmin = std::max(0, int(std::floor(std::min({X[0], X[1], X[2]}) - 0.5f)));
    int xmax = std::min(W - 1, int(std::ceil(std::max({X[0], X[1], X[2]}) - 0.5f)));
    int ymin = std::max(y0, int(std::floor(std::min({Y[0], Y[1], Y[2]}) - 0.5f)));
    int ymax = std::min(y1 - 1, int(std::ceil(std::max({Y[0], Y[1], Y[2]}) - 0.5f)));
    if (xmin > xmax || ymin > ymax) continue;
    const float inv_area = 1.0f / area;
    for (int y = ymin; y <= ymax; ++y) {
      const float py = y + 0.5f;
      int32_t* frow = r.face.row(y);
      float* wrow = r.inv_w.row(y);
      for (int x = xmin; x <= xmax; ++x) {
        const float px = x + 0.5f;
        float e[3];
        bool in = true;
        for (int k = 0; k < 3 && in; ++k) {
          int a = (k + 1) % 3, b = (k + 2) % 3;
          float ex = X[b] - X[a], ey = Y[b] - Y[a];
          // Negative edge function inside for y-down counter-clockwise order: flip sign.
          e[k] = -((px - X[a]) * ey - (py - Y[a]) * ex);
          in = inside(e[k], -ey, ex);
        }
        if (!in) continue;
        float w = (e[0] * IW[0] + e[1] * IW[1] + e[2] * IW[2]) * inv_area;
        if (w > wrow[x] || (w == wrow[x] && t.face < frow[x])) {
          wrow[x] = w;
          frow[x] = t.face;
        }
      }
    }
  }
}

// The bands of rows [b0, b1] a screen triangle may cover; false when it lies off the screen
// (or is degenerate: NaN corners), so it covers no pixel.
TSUN_INLINE bool band_span(const ScreenTriangle& t, int W, int H, int bands, int& b0, int& b1) {
  const float ylo = std::min({t.y[0], t.y[1], t.y[2]}), yhi = std::max({t.y[0], t.y[1], t.y[2]});
  const float xlo = std::min({t.x[0], t.x[1], t.x[2]}), xhi = std::max({t.x[0], t.x[1], t.x[2]});
  if (yhi < 0 || ylo > H || xhi < 0 || xlo > W || !(yhi >= ylo)) return false;
  b0 = std::max(0, int(std::floor(ylo - 0.5f)) / kBandRows);
  b1 = std::min(bands - 1, int(std::ceil(yhi)) / kBandRows);
  return true;
}

Raster rasterise(const TriangleMesh& mesh, const ViewCamera& cam) {
  const int W = cam.width(), H = cam.height();
  const int bands = (H + kBandRows - 1) / kBandRows;
  const size_t F = mesh.triangles.size();
  // Pass 1: how many screen triangles each face makes on the screen; pass 2: make them in face
  // order. One off the screen is never kept (most of a dense terrain's, for a camera low over
  // it), so it takes neither memory nor a look from the binning.
  std::vector<uint8_t> counts(F);
  auto camera_corners = [&](size_t f, V3d c[3]) {
    for (int k = 0; k < 3; ++k) c[k] = cam.to_camera(to_d(mesh.positions[mesh.triangles[f][k]]));
  };
  auto project_on_screen = [&](size_t f, ScreenTriangle out[2]) {
    V3d c[3];
    camera_corners(f, c);
    const int made = project_triangle(cam, c, int32_t(f), out);
    int kept = 0, b0, b1;
    for (int i = 0; i < made; ++i)
      if (band_span(out[i], W, H, bands, b0, b1)) out[kept++] = out[i];
    return kept;
  };
  tbb::parallel_for(tbb::blocked_range<size_t>(0, F, 4096), [&](const auto& range) {
    ScreenTriangle tmp[2];
    for (size_t f = range.begin(); f != range.end(); ++f)
      counts[f] = uint8_t(project_on_screen(f, tmp));
  });
  std::vector<uint32_t> offsets(F + 1, 0);
  for (size_t f = 0; f < F; ++f) offsets[f + 1] = offsets[f] + counts[f];
  std::vector<ScreenTriangle> tris(offsets[F]);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, F, 4096), [&](const auto& range) {
    ScreenTriangle tmp[2];
    for (size_t f = range.begin(); f != range.end(); ++f) {
      if (!counts[f]) continue;
      project_on_screen(f, tmp);
      std::copy(tmp, tmp + counts[f], &tris[offsets[f]]);
    }
  });

  // Bin by bands of rows, each band's list in triangle order (so it is deterministic): counted
  // by chunks of triangles, then each chunk writes its share of every band in parallel.
  constexpr size_t kChunk = size_t(1) << 14;
  const size_t chunks = (tris.size() + kChunk - 1) / kChunk;
  std::vector<uint32_t> at(chunks * size_t(bands), 0);  // [chunk][band]: count, then start
  auto for_bands = [&](size_t chunk, auto&& f) {
    const size_t end = std::min(tris.size(), (chunk + 1) * kChunk);
    int b0, b1;
    for (size_t i = chunk * kChunk; i < end; ++i)
      if (band_span(tris[i], W, H, bands, b0, b1))
        for (int b = b0; b <= b1; ++b) f(uint32_t(i), b);
  };
  tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
    for_bands(c, [&](uint32_t, int b) { ++at[c * bands + size_t(b)]; });
  });
  std::vector<std::vector<uint32_t>> band_lists(bands);
  for (int b = 0; b < bands; ++b) {
    uint32_t n = 0;
    for (size_t c = 0; c < chunks; ++c) n += std::exchange(at[c * bands + size_t(b)], n);
    band_lists[b].resize(n);
  }
  tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
    for_bands(c, [&](uint32_t i, int b) { band_lists[b][at[c * bands + size_t(b)]++] = i; });
  });
  Raster r{Grid<int32_t>(W, H, -1), Grid<float>(W, H, 0.0f)};
  tbb::parallel_for(0, bands, [&](int b) {
    rasterise_band(tris, band_lists[b], b * kBandRows, std::min(H, (b + 1) * kBandRows), r);
  });
  return r;
}

}  // namespace

Grid<int32_t> rasterise_faces(const TriangleMesh& mesh, const ViewCamera& camera) {
  return rasterise(mesh, camera).face;
}

double fog_fraction(const Shading& s, double distance) {
  if (!s.fog || !(distance > s.fog_start)) return 0;
  return 1 - std::exp2(-(distance - s.fog_start) / s.fog_half_distance);
}

double direct_light(const Shading& s, const V3d& point, const V3d& n) {
  double direct = std::max(0.0, n.dot(s.light_direction.normalized()));
  if (direct > 0 && s.shadow) direct *= s.shadow->lit(point, n);
  return direct;
}

double shaded_luminance(const Shading& s, const V3d& point, const V3d& n, double distance) {
  double direct = direct_light(s, point, n);
  if (s.direct_high > s.direct_low)
    direct = std::clamp((direct - s.direct_low) / (s.direct_high - s.direct_low), 0.0, 1.0);
  double lum = std::clamp(s.ambient + s.intensity * direct, 0.0, 1.0);
  const double fog = fog_fraction(s, distance);
  return lum * (1 - fog) + s.fog_luminance * fog;
}

ViewBuffers render_view(const TriangleMesh& mesh, const ViewCamera& cam, const Shading& s) {
  ViewBuffers v = trace_view(mesh, cam);
  shade_view(v, cam, s);
  return v;
}

ViewBuffers trace_view(const TriangleMesh& mesh, const ViewCamera& cam) {
  const int W = cam.width(), H = cam.height();
  Raster raster = rasterise(mesh, cam);
  ViewBuffers v;
  v.face = std::move(raster.face);
  // The depth takes over the raster's 1/w plane, which every pixel below overwrites: fresh
  // pages cost more on this kind of machine than the loop's work on them.
  v.depth = std::move(raster.inv_w);
  v.normal = Grid<V3f>(W, H, V3f(0));
  v.luminance = Grid<float>(W, H, 1.0f);
  const V3d eye = cam.position();
  tbb::parallel_for(0, H, [&](int y) {
    for (int x = 0; x < W; ++x) {
      int32_t f = v.face.at(x, y);
      if (f < 0) {
        v.depth.at(x, y) = std::numeric_limits<float>::infinity();
        continue;
      }
      // The exact point: the pixel's ray meets the winning triangle's plane.
      const auto& t = mesh.triangles[f];
      V3d a = to_d(mesh.positions[t[0]]), b = to_d(mesh.positions[t[1]]),
          c = to_d(mesh.positions[t[2]]);
      V3d dir = cam.ray_direction(x + 0.5, y + 0.5);
      V3d n = (b - a).cross(c - a);
      double denom = n.dot(dir);
      double dist = std::abs(denom) > 1e-30 ? n.dot(a - eye) / denom : (a - eye).length();
      if (!(dist > 0)) dist = (a - eye).length();
      V3d p = eye + dir * dist;
      // Barycentric weights of p, clamped to the triangle, for the smooth normal.
      double area2 = n.length2();
      double wa = std::max(0.0, (c - b).cross(p - b).dot(n) / area2);
      double wb = std::max(0.0, (a - c).cross(p - c).dot(n) / area2);
      double wc = std::max(0.0, 1 - wa - wb);
      V3d nn = to_d(mesh.vertex_normals[t[0]]) * wa + to_d(mesh.vertex_normals[t[1]]) * wb +
               to_d(mesh.vertex_normals[t[2]]) * wc;
      nn = nn.length2() > 0 ? nn.normalized() : n.normalized();
      v.depth.at(x, y) = float(dist);
      v.normal.at(x, y) = V3f(float(nn.x), float(nn.y), float(nn.z));
    }
  });
  return v;
}

void shade_view(ViewBuffers& v, const ViewCamera& cam, const Shading& s) {
  const int W = v.depth.width(), H = v.depth.height();
  const V3d eye = cam.position();
  tbb::parallel_for(0, H, [&](int y) {
    for (int x = 0; x < W; ++x) {
      const float dist = v.depth.at(x, y);
      if (!std::isfinite(dist)) {
        v.luminance.at(x, y) = float(s.background_luminance);
        continue;
      }
      const V3d p = eye + cam.ray_direction(x + 0.5, y + 0.5) * double(dist);
      v.luminance.at(x, y) = float(shaded_luminance(s, p, to_d(v.normal.at(x, y)), dist));
    }
  });
}

}  // namespace tsun
