// The parameters and stroke-making every streamline texture style shares: stroke width by depth,
// ink by luminance, density thinning where the rock is lit, the perturbation of Fig 7.5.
#pragma once
#include <vector>

#include "tsun/core/random.h"
#include "tsun/style/streamline_strokes.h"

namespace tsun {

struct TextureParams {
  double width, far_width, ink, light_ink, lit_density, tension, lod_spacing, dark_detail, perturb;
  double fog_limit, dark_width;
  double wetness;  // the brush's wetness for this style; negative: the scene's brush as it is
  int point_step;
  double min_length;
  double min_gap;  // pixels at 1080 lines (min_gap_param); 0 for a style that does not declare it
  Region region;
};

// The shared declarations, with this style's defaults for width and spacing.
std::vector<ParamDecl> texture_params(double width, double lod_spacing, double tension);
TextureParams texture_params_from(const ParamSet& p);
// A style's own default for one of the shared numbers.
void set_default(std::vector<ParamDecl>& decls, const std::string& name, double value);
// Leaves out a shared parameter the style has no use for (a declared parameter must change the
// output); texture_params_from() then takes its default.
void leave_out(std::vector<ParamDecl>& decls, const std::string& name);

// Whether a run is drawn at all: always on black rock, with chance lit_density on white; and
// fewer with distance, none where the fog takes fog_limit of the tone ("distant mountains have
// no wrinkles").
bool keep_run(const FrameView& f, const TextureParams& p, const ScreenRun& run);

// The ink a texture mark carries at a point: its tone from the luminance (6.2, 7.1), paler with
// the fog at that distance, so a stroke fades as it runs into the distance.
float mark_ink(const FrameView& f, const TextureParams& p, float luminance, double depth);

// How much wider the brush presses on this run's rock: 1 + dark_width on black, 1 on white, by
// the luminance at the streamline's seed (so it does not change as the visible stretch does).
double pressed(const FrameView& f, const TextureParams& p, const ScreenRun& run);

// A stroke through a run's points (perturbed), `b` the half width at each point, pressed down at
// its start and lifted to a point at its end along its own length parameter.
Stroke run_stroke(const FrameView& f, const TextureParams& p, const ScreenRun& run,
                  Technique technique, const DepthRange& depths);

// The run options the parameters give (level of detail, point step, shortest run).
RunOptions run_options(const TextureParams& p);

// One stroke along each kept run (hemp-fiber, lotus-leaf); a run ends where it joins another,
// by the style's min_gap.
std::vector<Stroke> strokes_along_runs(const FrameView& f, const TextureParams& p,
                                       const RunOptions& options, Technique technique);

// Where a dot style puts its dots: at streamline points of each kept run about `spacing_pixels`
// apart on screen (at 1080 lines), chosen by their index along the streamline, so a dot stays
// put as the visible stretch changes and coming closer only adds dots.
struct DotSite {
  const ScreenRun* run;
  size_t point;  // index into run->points
  uint64_t id;   // streamline and point: the same on every frame
};
std::vector<DotSite> dot_sites(const FrameView& f, const TextureParams& p,
                               const std::vector<ScreenRun>& runs, double spacing_pixels);

// A dot's stroke before its points: its id, the style's layer, the brush at `wetness`.
Stroke dot_stroke(const FrameView& f, uint64_t id, double wetness);

}  // namespace tsun
