// A style decides which lines of a frame to paint and with what width and ink; the brush
// paints them. Each style is one folder under plugins/styles/.
#pragma once
#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "tsun/brush/stroke.h"
#include "tsun/core/params.h"
#include "tsun/scene/camera.h"
#include "tsun/surface/analysis.h"
#include "tsun/terrain/terrain.h"
#include "tsun/view/view_buffers.h"

namespace tsun {

// What a style sees of one frame.
struct FrameView {
  const Terrain& terrain;
  const ViewCamera& camera;
  const ViewBuffers& view;
  uint64_t seed = 0;
  int frame = 0;
  int layer = 0;             // the canvas layer this style's strokes go to
  const BrushParams& brush;  // the brush the scene gives this style; strokes start from it
  const SurfaceAnalysis* surface = nullptr;  // streamlines and ridges, for styles that need them
  const Shading* shading = nullptr;          // the light and fog, for decisions made off-pixel
  // The diffusion steps from this style's first (its style_delay) to the last: how long its
  // ink can flow at most (0: the ink is not diffused).
  int diffusion_steps = 0;
};

// Lays stroke `s` all at once, `steps` diffusion steps before the frame's diffusion ends (at
// this style's first step when that is shorter): its ink flows that long and no longer.
inline void lay_before_end(Stroke& s, const FrameView& f, int steps) {
  s.start = uint32_t(std::max(0, f.diffusion_steps - steps));
  s.at_once = true;
}

// The mist's share of the tone at a distance in this frame (0 for a frame without shading).
inline double fog_at(const FrameView& f, double depth) {
  return f.shading ? fog_fraction(*f.shading, depth) : 0;
}

class Style {
 public:
  virtual ~Style() = default;
  // A frame's styles run side by side, each on its own object: a style reads the frame and its
  // own parameters and keeps no state that another style's call could touch.
  virtual std::vector<Stroke> strokes(const FrameView& frame) const = 0;
};

}  // namespace tsun
