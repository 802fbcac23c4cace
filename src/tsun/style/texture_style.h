// The parameters and stroke-making every streamline texture style shares: stroke width by depth,
// ink by luminance, density thinning where the rock is lit, the perturbation of Fig 7.5.
#pragma once
#include <vector>

#include "tsun/core/random.h"
#include "tsun/style/streamline_strokes.h"

namespace tsun {

struct TextureParams {
  double width, far_width, ink, light_ink, lit_density, tension, lod_spacing, perturb;
  int point_step;
  double min_length;
  Region region;
};

// The shared declarations, with this style's defaults for width and spacing.
std::vector<ParamDecl> texture_params(double width, double lod_spacing, double tension);
TextureParams texture_params_from(const ParamSet& p);

// Whether a run is drawn at all: always on black rock, with chance lit_density on white.
bool keep_run(const FrameView& f, const TextureParams& p, const ScreenRun& run);

// A stroke through a run's points (perturbed), `b` the half width at each point.
Stroke run_stroke(const FrameView& f, const TextureParams& p, const ScreenRun& run,
                  Technique technique, const DepthRange& depths);

}  // namespace tsun
