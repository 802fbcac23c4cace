// One frame, start to finish: camera -> view buffers -> strokes per style -> brush -> paper ->
// layers. A Shot holds what stays fixed across frames.
#pragma once
#include <future>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tsun/brush/stroke.h"
#include "tsun/core/log.h"
#include "tsun/output/colour.h"
#include "tsun/output/cryptomatte.h"
#include "tsun/output/painting.h"
#include "tsun/paper/diffusion.h"
#include "tsun/paper/paper_sheet.h"
#include "tsun/render/ink.h"
#include "tsun/scene/camera.h"
#include "tsun/scene/scene.h"
#include "tsun/style/registry.h"
#include "tsun/surface/analysis.h"
#include "tsun/terrain/terrain.h"
#include "tsun/view/view_buffers.h"

namespace tsun {

struct ShotStyle {
  const StyleInfo* info;
  std::unique_ptr<Style> style;
  BrushParams brush;
};

class Shot {
 public:
  // With `shot_cache`, the paper sheet and the shadow map are read from there when a process
  // made them before (and written there when not).
  Shot(const Scene& scene, const Terrain& terrain, const StyleRegistry& styles,
       const ColourManager& colour, const ShotCache* shot_cache = nullptr);

  const Scene& scene() const { return scene_; }
  const Terrain& terrain() const { return terrain_; }
  const ColourManager& colour() const { return colour_; }
  const std::vector<ShotStyle>& styles() const { return styles_; }
  CameraPose camera_pose(int frame) const;
  // The camera of a frame, at the scene's resolution.
  ViewCamera camera(int frame) const;
  // The light and fog of the scene; a frame's own (the default fog reaches across the terrain
  // its view shows, the light's range spans the light on it) comes from its view buffers.
  const Shading& shading() const { return shading_; }
  Shading shading(const ViewBuffers& view, const ViewCamera& camera) const;
  V3f paper_rgb() const { return paper_rgb_; }  // working space
  V3f ink_rgb() const { return ink_rgb_; }
  const std::string& scene_hash() const { return scene_hash_; }
  const PaperSheet& sheet() const { return sheet_; }  // made once: the same on every frame
  // Whether the scene's styles or debug layers need the surface analysis; the caller makes it
  // (from the cache, while the shot and the first frame's view are made: none reads another)
  // and hands it over, made or on its way.
  static bool needs_surface(const Scene& scene, const StyleRegistry& styles);
  void set_surface(const SurfaceAnalysis* surface);
  void set_surface(std::shared_future<const SurfaceAnalysis*> surface) {
    surface_ = std::move(surface);
  }
  // The analysis handed over (null if none), waiting for it while it is made; its errors are
  // thrown here.
  const SurfaceAnalysis* surface() const { return surface_.valid() ? surface_.get() : nullptr; }

 private:
  const Scene& scene_;
  const Terrain& terrain_;
  const ColourManager& colour_;
  std::vector<ShotStyle> styles_;
  Shading shading_;
  double near_clip_;  // from the terrain's size, the same for every frame
  V3f paper_rgb_, ink_rgb_;
  std::string scene_hash_;
  PaperSheet sheet_;
  std::shared_future<const SurfaceAnalysis*> surface_;
};

// A style's strokes in pixels, as it asked the brush to paint them: how many, the median of their
// lengths (the arc length of each stroke's control polyline) and of their widths (each stroke's
// width: 2 x the median long semi-axis b of its points). Medians of an even count are the mean of
// the middle two; with no strokes they are NaN.
struct StrokeSizes {
  int strokes = 0;
  double median_length = 0, median_width = 0;
};
StrokeSizes stroke_sizes(const std::vector<Stroke>& strokes);

struct FrameStats {
  int frame = 0;
  std::string output;
  std::vector<std::pair<std::string, double>> seconds;  // per stage, in order
  std::map<std::string, int> strokes;                   // per style
  std::map<std::string, StrokeSizes> stroke_sizes;      // per style
  std::map<std::string, double> coverage;               // per layer: mean ink density
  uint64_t bristle_deposits = 0;
  DiffusionStats diffusion;
};

struct RenderedFrame {
  ViewBuffers view;
  Painting painting;
  std::vector<std::pair<std::string, Grid<float>>> debug;  // streamline.Y, ridge.Y
  std::vector<MatteImage> mattes;                          // output.cryptomatte
  M44d world_to_camera, world_to_ndc;
};

// Callback after each stage, with the fraction of the frame done, for progress reports.
using StageCallback = std::function<void(double fraction_done)>;

// Each style's strokes of a frame, in the scene's order of styles, as render_frame() paints
// them: each style given the light and fog, the surface analysis and the diffusion steps left
// after its style_delay, and its strokes starting that delay later. The styles run side by side.
std::vector<std::vector<Stroke>> style_strokes(const Shot& shot, const ViewCamera& camera,
                                               const ViewBuffers& view, const Shading& shading,
                                               const SurfaceAnalysis* surface, int frame);

// `ahead`: the diffusion's planes, made for the scene's frame size before (PlanesAhead).
RenderedFrame render_frame(const Shot& shot, int frame, FrameStats& stats,
                           const StageCallback& on_stage = {}, PlanesAhead* ahead = nullptr);

// Writes the EXR (and the preview when preview_path is not empty).
void write_frame(const Shot& shot, const RenderedFrame& image, int frame, const std::string& path,
                 const std::string& preview_path);

}  // namespace tsun
