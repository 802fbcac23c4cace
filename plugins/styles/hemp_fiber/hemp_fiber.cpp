// hemp-fiber (pi-ma ts'un): long, soft, roughly parallel strokes down the rock, the visible
// streamlines the level of detail chooses, painted with the vertical brush (thesis 7.4.2,
// Fig 7.4e). Parameters: `tsun styles hemp_fiber`.
#include "tsun/style/registry.h"
#include "tsun/style/texture_style.h"

namespace tsun {
namespace {

class HempFiber : public Style {
 public:
  explicit HempFiber(const ParamSet& p) : p_(texture_params_from(p)) {}
  std::vector<Stroke> strokes(const FrameView& f) const override {
    return strokes_along_runs(f, p_, run_options(p_), Technique::Vertical);
  }

 private:
  TextureParams p_;
};

}  // namespace

StyleInfo tsun_style_hemp_fiber() {
  std::vector<ParamDecl> params = texture_params(2.2, 12, 0);
  // Pale lines on lit rock stay unbroken lines; fewer extra levels in shade, where long lines
  // soon merge into a mass.
  set_default(params, "light_ink", 0.6);
  set_default(params, "dark_detail", 0.5);
  // A painter leaves the flats (valley floors, ice, water) as bare paper: level lines there
  // read as water, not rock.
  set_default(params, "min_slope", 8);
  set_default(params, "min_length", 14);  // a hemp fibre is a long line: no stubs
  params.push_back(min_gap_param(3));
  params.push_back(ParamDecl::real(
      "wetness", 90, 0, 255,
      "the brush's wetness (mu, grey levels): a dry brush, so the lines stay thin (3.2)"));
  StyleInfo info{
      "hemp_fiber", "hemp_fiber",
      "hemp-fiber ts'un: long soft strokes along the streamlines, vertical brush (7.4.2)", params,
      [](const ParamSet& p) { return std::make_unique<HempFiber>(p); }};
  info.needs_surface = true;
  return info;
}

}  // namespace tsun
