// What the texture styles share (thesis 7.4.2): the streamlines a camera shows (LOD, region,
// visibility), projected to the image as runs of points, and the ink tone the luminance map
// gives them (dark rock, dense dark strokes; lit rock, sparse light ones: 6.2, 7.1).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "tsun/core/grid.h"
#include "tsun/core/math.h"
#include "tsun/core/params.h"
#include "tsun/style/style.h"

namespace tsun {

// A visible stretch of one streamline, in pixels.
struct ScreenRun {
  uint64_t id;  // streamline * 2^20: the same on every frame it is seen
  size_t streamline;
  std::vector<V2f> points;
  std::vector<uint32_t> index;  // each point's index along its streamline
  std::vector<float> depth;     // camera distance at each point
  float luminance = 1;          // mean over the run
  // 0 for the streamline's own run; 1, 2, ... for the strokes beside it in its bundle, where the
  // camera wants more streamlines than the surface has (see RunOptions::bundle).
  uint32_t companion = 0;
  // How many points of its streamline the style draws (all, or those within its reach): a
  // point's index over this is the stroke's own length parameter (StrokePoint::along).
  uint32_t length = 0;
  float along(size_t i) const { return length > 1 ? float(index[i]) / float(length - 1) : 0; }
};

// The id of a bundle stroke made from a streamline's own id (its run's or a dot's).
inline uint64_t companion_id(uint64_t id, uint32_t companion) {
  return id | (uint64_t(companion) << 56);
}

// The region a style paints (every style has these parameters, declared by region_params()).
struct Region {
  double min_height = -1e9, max_height = 1e9;  // metres
  double min_slope = 0, max_slope = 90;        // degrees
  bool ridges_only = false;
  // A grey image over the terrain's ground, u along x and v along z (row 0 at the smallest z,
  // like a height map's north): the style paints where it is at least one half.
  std::shared_ptr<const Grid<float>> mask;
  bool contains(const SurfaceAnalysis& a, const TriangleMesh& mesh, size_t face) const;
};
std::vector<ParamDecl> region_params();
// The ridge styles' `reach`: how far down its streamline from the ridge a stroke runs.
ParamDecl reach_param(double metres);
// `min_gap` (RunOptions::min_gap), in pixels at 1080 lines, for the styles of long lines.
ParamDecl min_gap_param(double pixels);
Region region_from(const ParamSet& p);

// Its lengths on screen are pixels at 1080 lines: visible_runs scales them to the frame's size.
struct RunOptions {
  double lod_spacing = 14;             // pixels between streamlines on screen
  double dark_levels = 0;              // finer levels of detail where the seed is black
  int point_step = 1;                  // keep every n-th streamline point
  double min_length = 6;               // pixels; shorter runs are dropped
  double visibility_tolerance = 0.03;  // relative depth slack: streamlines lie on the surface
  bool ridges_only = false;            // seeds on ridge faces only (lotus-leaf, Mi-dot)
  double reach = 0;                    // metres along the streamline from its seed; 0: all
  // Where the camera wants finer levels than the surface has (its faces are wider on screen
  // than the strokes' spacing), a streamline stands for a bundle: up to this many strokes
  // beside it, parallel on screen, filling its cell. 0: none.
  int bundle = 2;
  // Strokes kept at least this many pixels apart on screen; 0: no limit.
  // Streamlines down the fall line gather in every gully, so near ground would otherwise stack
  // them into one black band. A run is cut where it runs beside a stroke placed before it (coarser
  // levels of detail first) for longer than a crossing would; crossings stay.
  double min_gap = 0;
};

std::vector<ScreenRun> visible_runs(const FrameView& f, const Region& region,
                                    const RunOptions& options);

// The luminance map's value at a streamline's seed, from its face and distance rather than a
// pixel: it changes smoothly as the camera moves, so decisions made from it against a fixed
// random threshold per streamline (how dense, whether kept) flip for few streamlines.
double seed_luminance(const FrameView& f, size_t streamline);

// Widths are given for a 1080-line frame: this scales them to the camera's.
inline double width_scale(const FrameView& f) {
  return picture_scale(f.camera.height());
}

// The width at a depth: `near` up to the nearest distance, falling to near * far_fraction at the
// farthest, evenly in the logarithm of the distance, as sizes shrink in perspective (thesis
// 7.3.3: depth sets the stroke's width). The range is the terrain's, in metres, not the frame's:
// a stroke's width follows its own distance alone, so it does not jump when the camera brings
// nearer or farther ground into view.
struct DepthRange {
  float nearest = 1, farthest = 2;
};
// A fiftieth of the terrain's horizontal diagonal to all of it.
DepthRange depth_range(const Terrain& terrain);
inline double depth_width(const DepthRange& r, double depth, double near, double far_fraction) {
  const double t = std::clamp(std::log(std::max(depth, 1e-9) / r.nearest) /
                                  std::log(std::max(1.0 + 1e-9, double(r.farthest / r.nearest))),
                              0.0, 1.0);
  return near * (1 + (far_fraction - 1) * t);
}

}  // namespace tsun
