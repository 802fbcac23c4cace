#include "tsun/style/streamline_strokes.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "tsun/core/error.h"
#include "tsun/core/image_io.h"
#include "tsun/core/random.h"

namespace tsun {

std::vector<ParamDecl> region_params() {
  return {
      ParamDecl::real("min_height", -1e9, -1e9, 1e9,
                      "region: paint where the terrain is at least this high (m)"),
      ParamDecl::real("max_height", 1e9, -1e9, 1e9,
                      "region: paint where the terrain is at most this high (m)"),
      ParamDecl::real("min_slope", 0, 0, 90,
                      "region: paint where the slope is at least this (degrees)"),
      ParamDecl::real("max_slope", 90, 0, 90,
                      "region: paint where the slope is at most this (degrees)"),
      ParamDecl::boolean("ridges_only", false, "region: paint on ridge faces only (7.3.2)"),
      ParamDecl::path("mask", "region: a grey image over the terrain's (u, v); paint where >= 0.5"),
  };
}

ParamDecl reach_param(double metres) {
  return ParamDecl::real("reach", metres, 0, 1e6,
                         "metres along the streamline from the ridge a stroke runs (0: all of it)");
}

ParamDecl min_gap_param(double pixels) {
  return ParamDecl::real("min_gap", pixels, 0, 1000,
                         "pixels at 1080 lines kept between strokes that run side by side (fall "
                         "lines gather in the gullies): a stroke ends where it joins one painted "
                         "before it; crossings stay; 0: no limit");
}

Region region_from(const ParamSet& p) {
  Region r;
  r.min_height = p.real("min_height"), r.max_height = p.real("max_height");
  r.min_slope = p.real("min_slope"), r.max_slope = p.real("max_slope");
  r.ridges_only = p.has("ridges_only") && p.boolean("ridges_only");
  if (const std::string& file = p.path("mask"); !file.empty()) {
    r.mask = image_io().read_mask(file);
  }
  return r;
}

bool Region::contains(const SurfaceAnalysis& a, const TriangleMesh& mesh, size_t face) const {
  if (ridges_only && !a.ridge[face]) return false;
  const auto& t = mesh.triangles[face];
  const double h = (mesh.positions[t[0]].y + mesh.positions[t[1]].y + mesh.positions[t[2]].y) / 3;
  if (h < min_height || h > max_height) return false;
  const double slope =
      std::acos(std::clamp(double(mesh.face_normals[face].y), -1.0, 1.0)) * 180 / M_PI;
  if (slope < min_slope || slope > max_slope) return false;
  if (mask) {
    const V3f c = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0f;
    const Box3f& b = mesh.bounds;
    const float u = (c.x - b.min.x) / std::max(1e-9f, b.max.x - b.min.x);
    const float v = (c.z - b.min.z) / std::max(1e-9f, b.max.z - b.min.z);
    const int x = std::clamp(int(u * float(mask->width())), 0, mask->width() - 1);
    const int y = std::clamp(int(v * float(mask->height())), 0, mask->height() - 1);
    if (mask->at(x, y) < 0.5f) return false;
  }
  return true;
}

DepthRange depth_range(const Terrain& terrain) {
  const Box3f& b = terrain.mesh.bounds;
  const double diagonal = std::hypot(double(b.max.x - b.min.x), double(b.max.z - b.min.z));
  if (!(diagonal > 0)) return {1, 2};
  return {float(diagonal / 50), float(diagonal)};
}

double seed_luminance(const FrameView& f, size_t s) {
  if (!f.shading || !f.surface) return 0.5;
  const V3d seed = to_d(streamline_seed(f.terrain.mesh, s));
  return shaded_luminance(*f.shading, seed, to_d(f.terrain.mesh.face_normals[s]),
                          (seed - f.camera.position()).length());
}

namespace {

// Pixels along a run's points.
double screen_length(const std::vector<V2f>& points) {
  double length = 0;
  for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).length();
  return length;
}

// A stretch of a run ends: it is kept when it is long enough on screen, with its luminance the
// mean over its points (`lum` their sum).
bool keep_stretch(ScreenRun& run, double lum, double min_length, std::vector<ScreenRun>& out) {
  if (run.points.size() < 2 || screen_length(run.points) < min_length) return false;
  run.luminance = float(lum / double(run.points.size()));
  out.push_back(run);
  return true;
}

// A stroke of a streamline's bundle: its run moved `offset` pixels sideways on screen, kept
// where it still lies on the same rock (terrain at about the run's depth), cut where it does not.
void add_companion(const FrameView& f, const ScreenRun& run, uint32_t j, double offset,
                   const RunOptions& o, std::vector<ScreenRun>& out) {
  const ViewBuffers& v = f.view;
  ScreenRun c{companion_id(run.id, j), run.streamline, {}, {}, {}, 0, j, run.length};
  double lum = 0;
  auto flush = [&] {
    keep_stretch(c, lum, o.min_length, out);
    c.points.clear(), c.depth.clear(), c.index.clear(), lum = 0;
  };
  const size_t n = run.points.size();
  constexpr double kDriftPeriod = 24;  // streamline points
  const double phase = 2 * M_PI * random_uniform({f.seed, run.streamline, j, 0x6472696674});
  for (size_t i = 0; i < n; ++i) {
    V2f t = run.points[std::min(i + 1, n - 1)] - run.points[i > 0 ? i - 1 : 0];
    if (t.length() <= 0) continue;
    t.normalize();
    // A bundle is loose: each stroke drifts towards and away from its streamline, now and then
    // crossing it, by its index along the streamline (the same on every frame).
    const double drift =
        0.35 + 0.9 * std::sin(phase + 2 * M_PI * double(run.index[i]) / kDriftPeriod);
    const V2f q = run.points[i] + V2f(-t.y, t.x) * float(offset * drift);
    const int x = int(std::floor(q.x)), y = int(std::floor(q.y));
    const bool on = v.depth.contains(x, y) && std::isfinite(v.depth.at(x, y)) &&
                    std::abs(v.depth.at(x, y) - run.depth[i]) <= 0.05f * run.depth[i];
    if (!on) {
      flush();
      continue;
    }
    c.points.push_back(q);
    c.depth.push_back(run.depth[i]);
    c.index.push_back(run.index[i]);
    lum += v.luminance.at(x, y);
  }
  flush();
}

// The strokes placed so far on screen, as segments bucketed in square cells of `gap` pixels:
// how near a point is to any of them, up to `gap`. A true distance, not a cell's, so a stroke's
// end moves smoothly as the camera moves.
class PlacedSegments {
 public:
  PlacedSegments(int width, int height, double gap)
      : gap_(gap),
        cw_(std::max(1, int(std::ceil(width / gap)))),
        ch_(std::max(1, int(std::ceil(height / gap)))),
        cells_(size_t(cw_) * size_t(ch_)) {}
  void add(V2f p, V2f q) {
    const uint32_t k = uint32_t(segments_.size());
    segments_.push_back({p, q});
    const int x0 = cell(std::min(p.x, q.x), cw_), x1 = cell(std::max(p.x, q.x), cw_);
    const int y0 = cell(std::min(p.y, q.y), ch_), y1 = cell(std::max(p.y, q.y), ch_);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) cells_[size_t(y) * size_t(cw_) + size_t(x)].push_back(k);
  }
  // Whether a placed segment lies within `gap` of q.
  bool near(V2f q) const {
    const int cx = cell(q.x, cw_), cy = cell(q.y, ch_);
    const float g2 = float(gap_ * gap_);
    for (int y = std::max(0, cy - 1); y <= std::min(ch_ - 1, cy + 1); ++y)
      for (int x = std::max(0, cx - 1); x <= std::min(cw_ - 1, cx + 1); ++x)
        for (uint32_t k : cells_[size_t(y) * size_t(cw_) + size_t(x)]) {
          const auto& [p, r] = segments_[k];
          const V2f d = r - p;
          const float l2 = d.dot(d);
          const float t = l2 > 0 ? std::clamp((q - p).dot(d) / l2, 0.0f, 1.0f) : 0.0f;
          const V2f e = q - (p + d * t);
          if (e.dot(e) < g2) return true;
        }
    return false;
  }

 private:
  int cell(float v, int n) const { return std::clamp(int(std::floor(v / gap_)), 0, n - 1); }
  double gap_;
  int cw_, ch_;
  std::vector<std::vector<uint32_t>> cells_;
  std::vector<std::pair<V2f, V2f>> segments_;
};

// RunOptions::min_gap: the runs, each taken in turn (coarser levels of detail first, a bundle's
// own streamline before the strokes beside it, then by streamline: the same order on every
// frame), end where they join a stroke placed before them, i.e. where they first run within `gap`
// pixels of one for longer than `3 gap` (a crossing at more than about 40 degrees is shorter).
// Only the end moves: a stroke keeps its start, so it changes little from frame to frame.
std::vector<ScreenRun> thin_crowded(const FrameView& f, std::vector<ScreenRun> runs, double gap,
                                    double min_length) {
  PlacedSegments placed(f.camera.width(), f.camera.height(), gap);
  std::vector<size_t> order(runs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  const SurfaceAnalysis& a = *f.surface;
  auto rank = [&](const ScreenRun& r) {
    return std::tuple(a.level[r.streamline], r.companion > 0, r.streamline, r.companion);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t i, size_t j) { return rank(runs[i]) < rank(runs[j]); });
  std::vector<uint8_t> kept(runs.size(), 0);
  for (size_t r : order) {
    ScreenRun& run = runs[r];
    // Each segment in steps of at most half the gap; the run ends at the first point of the
    // stretch where it joins an earlier stroke.
    size_t end = run.points.size(), crowd_start = 0;
    double crowded = 0;
    for (size_t i = 0; i + 1 < run.points.size() && end == run.points.size(); ++i) {
      const V2f p = run.points[i], q = run.points[i + 1];
      const double length = (q - p).length();
      const int steps = 1 + int(2 * length / gap);
      for (int k = 0; k < steps && end == run.points.size(); ++k) {
        if (!placed.near(p + (q - p) * (float(k) / float(steps)))) {
          crowded = 0;
          continue;
        }
        if (crowded == 0) crowd_start = i;
        crowded += length / steps;
        if (crowded > 3 * gap) end = crowd_start + 1;
      }
    }
    run.points.resize(end), run.depth.resize(end), run.index.resize(end);
    if (end < 2 || screen_length(run.points) < min_length) continue;
    kept[r] = 1;
    for (size_t i = 0; i + 1 < end; ++i) placed.add(run.points[i], run.points[i + 1]);
  }
  // In the order they came, so the painting order is unchanged.
  std::vector<ScreenRun> out;
  for (size_t r = 0; r < runs.size(); ++r)
    if (kept[r]) out.push_back(std::move(runs[r]));
  return out;
}

}  // namespace

std::vector<ScreenRun> visible_runs(const FrameView& f, const Region& region,
                                    const RunOptions& options) {
  if (!f.surface) return {};
  const SurfaceAnalysis& a = *f.surface;
  const ViewCamera& cam = f.camera;
  const int W = cam.width(), H = cam.height();
  // The options' lengths are pixels at 1080 lines: in this frame's pixels, a proxy at half the
  // size picks the same streamlines and keeps the same runs as the final frame.
  RunOptions o = options;
  const double scale = width_scale(f);
  o.lod_spacing *= scale, o.min_length *= scale, o.min_gap *= scale;
  // The level of detail ranks all streamlines; a style on the ridges alone sees only their share
  // of each level, so it asks for finer levels until its strokes are as dense on screen (each
  // level quadruples the streamlines).
  double ridge_levels = 0;
  if (o.ridges_only) {
    size_t ridges = 0;
    for (uint8_t r : a.ridge) ridges += r;
    if (ridges > 0) ridge_levels = 0.5 * std::log2(double(a.ridge.size()) / double(ridges));
  }
  // Blocks of streamlines in parallel, joined in streamline order: the same runs in the same
  // order on any thread count. Each streamline is traced again here, so this is most of the work.
  constexpr size_t kBlock = 1024;
  const size_t count = a.streamline_count();
  std::vector<std::vector<ScreenRun>> blocks((count + kBlock - 1) / kBlock);
  tbb::parallel_for(size_t(0), blocks.size(), [&](size_t block) {
    std::vector<ScreenRun>& out = blocks[block];
    std::vector<V3f> points;  // of the streamline being projected
    for (size_t s = block * kBlock; s < std::min(count, (block + 1) * kBlock); ++s) {
      if (a.point_count[s] < 2) continue;
      if (o.ridges_only && !a.ridge[s]) continue;
      if (!region.contains(a, f.terrain.mesh, s)) continue;
      // Thesis 6.2: dense strokes where the rock is dark, so finer levels there.
      const double extra =
          ridge_levels + (o.dark_levels > 0 ? o.dark_levels * (1 - seed_luminance(f, s)) : 0);
      const double level = lod_camera_level(a, f.terrain.mesh, s, cam, o.lod_spacing);
      if (double(a.level[s]) > level + extra) continue;
      // Past the surface's finest level each level wanted doubles the strokes across a cell.
      const double deficit = level + extra - a.lod_levels;
      const int companions = o.bundle > 0 && deficit >= 1
                                 ? std::min(o.bundle, int(std::exp2(std::min(deficit, 8.0))) - 1)
                                 : 0;
      // The finest cell's width on screen, shared evenly by the bundle's strokes.
      const double gap =
          companions > 0 ? o.lod_spacing * std::exp2(level - a.lod_levels) / double(companions + 1)
                         : 0;
      // Project, keeping the visible stretches. Each is named by its streamline alone: however
      // much of it is seen, and from where, it is the same stroke on every frame (a streamline
      // seen in two stretches gives both the name; ties keep their order, so painting stays
      // deterministic).
      ScreenRun run{uint64_t(s) << 20, s, {}, {}, {}, 0, 0, 0};
      double lum = 0;
      auto flush = [&] {
        if (keep_stretch(run, lum, o.min_length, out))
          for (int j = 1; j <= companions; ++j)
            add_companion(f, run, uint32_t(j), (j % 2 ? 1 : -1) * ((j + 1) / 2) * gap, o, out);
        run.points.clear(), run.depth.clear(), run.index.clear(), lum = 0;
      };
      // A reach: only the stretch that far along the streamline from its seed, measured on the
      // surface, so it is the same from every camera.
      trace_streamline(a, f.terrain.mesh, s, points);
      uint32_t end = uint32_t(points.size());
      if (o.reach > 0) {
        double along = 0;
        for (uint32_t i = 1; i < end; ++i) {
          along += double((points[i] - points[i - 1]).length());
          if (along > o.reach) {
            end = i;
            break;
          }
        }
      }
      if (end < 2) continue;
      run.length = end;
      for (uint32_t i = 0; i < end; i += uint32_t(std::max(1, o.point_step))) {
        const uint32_t k = std::min(i, end - 1);
        const V3d p = to_d(points[k]);
        const V3d c = cam.to_camera(p);
        bool seen = c.z < -cam.near_clip();
        V2d q(0, 0);
        float depth = 0;
        if (seen) {
          q = cam.camera_to_pixel(c);
          const int x = int(std::floor(q.x)), y = int(std::floor(q.y));
          seen = x >= 0 && y >= 0 && x < W && y < H;
          if (seen) {
            depth = float((p - cam.position()).length());
            // Against the farthest surface around the pixel: a point on a slope seen edge-on
            // lies deeper than the pixel's centre, and one pixel's sample would make it flicker.
            // Around: the 3x3 pixels at 1080 lines, as much of the picture on a larger frame
            // (5x5 at 2160 lines); on a smaller frame, whose pixels are wider, the 2x2 whose
            // centres surround the point, about as much of the picture.
            float d = f.view.depth.at(x, y);
            const bool coarse = scale < 0.75;
            const int reach = coarse ? 0 : std::max(1, int(std::lround(scale)));
            const int bx = coarse ? int(std::floor(q.x - 0.5)) - x : -reach,
                      by = coarse ? int(std::floor(q.y - 0.5)) - y : -reach,
                      span = coarse ? 1 : 2 * reach;
            if (std::isfinite(d))
              for (int dy = by; dy <= by + span; ++dy)
                for (int dx = bx; dx <= bx + span; ++dx) {
                  const int nx = x + dx, ny = y + dy;
                  if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
                  const float n = f.view.depth.at(nx, ny);
                  if (std::isfinite(n)) d = std::max(d, n);
                }
            seen = std::isfinite(d) && depth <= d * (1 + o.visibility_tolerance) + 1e-6f;
            if (seen) lum += f.view.luminance.at(x, y);
          }
        }
        if (seen) {
          run.points.push_back(V2f(float(q.x), float(q.y)));
          run.depth.push_back(depth);
          run.index.push_back(k);
        } else {
          flush();
        }
        if (k == end - 1) break;
      }
      flush();
    }
  });
  std::vector<ScreenRun> out;
  size_t total = 0;
  for (const std::vector<ScreenRun>& runs : blocks) total += runs.size();
  out.reserve(total);
  for (std::vector<ScreenRun>& runs : blocks)
    for (ScreenRun& r : runs) out.push_back(std::move(r));
  if (o.min_gap > 0) return thin_crowded(f, std::move(out), o.min_gap, o.min_length);
  return out;
}

}  // namespace tsun
