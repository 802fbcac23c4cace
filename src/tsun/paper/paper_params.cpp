#include "tsun/paper/paper_params.h"

#include <algorithm>

namespace tsun {

const std::vector<ParamDecl>& paper_param_decls() {
  static const std::vector<ParamDecl> decls{
      ParamDecl::color("color", {0.93, 0.89, 0.80}, "the paper's colour as picked (sRGB)"),
      ParamDecl::real("absorbency_base", 0.5, 0, 1, "eq. 4.1: Base of every papel's absorbency"),
      ParamDecl::real("absorbency_var", 0.4, 0, 1, "eq. 4.1: Var, the random part"),
      ParamDecl::real("grain", 5, 0, 256,
                      "papels across the blotches of absorbency (0: papel by papel)"),
      ParamDecl::choice("fibres", "random", {"random", "woven"},
                        "fibre mesh: random (Hsuan paper) or woven (silk)"),
      ParamDecl::real("fibre_strength", 1, 0, 1,
                      "how strongly water follows the fibres (texture mask, 4.3.3)"),
      ParamDecl::real("fibre_length", 8, 1, 1000,
                      "random fibres: their length in papels (and the direction field's scale)"),
      ParamDecl::real("fibre_density", 1.5, 0, 100, "random fibres per 100 papels"),
      ParamDecl::real("fibre_absorbency", 0.4, 0, 1, "absorbency added along a fibre"),
      ParamDecl::real("weave_period", 6, 1, 1000, "woven: papels per thread crossing"),
      ParamDecl::real("weave_aspect", 1.8, 0.1, 10,
                      "woven: weight of the horizontal threads over the vertical"),
      ParamDecl::real("hole_base", 1.5, 0, 100,
                      "hole diameter between fibres, in fine carbon particle diameters"),
      ParamDecl::real("hole_var", 2.5, 0, 100, "random part of the hole diameter"),
      ParamDecl::real("flow_base", 0.2, 0, 1, "eq. 4.2: F_base, the basic out-flow rate"),
      ParamDecl::real("flow_diff", 0.8, 0, 1, "eq. 4.2: F_diff, the out-flow from absorbency"),
      ParamDecl::real("retention", 0.017, 0, 10,
                      "water a papel holds (times its absorbency, eq. 4.1) before passing any on"),
      ParamDecl::real("gradient_weight", 0.2, 0, 10, "alpha1: flow down the water gradient"),
      ParamDecl::real("absorbency_weight", 1.0, 0, 10, "alpha2: flow towards absorbent neighbours"),
      ParamDecl::real("texture_weight", 1.5, 0, 10, "alpha3: flow along the fibres"),
      ParamDecl::real("inertia_weight", 0.1, 0, 10, "alpha4: flow keeps its direction"),
      ParamDecl::real("mass_filter", 600, 0, 1e6,
                      "eq. 4.3: carbon lighter than this x out-flow / hole^2 moves"),
      ParamDecl::real("stickiness", 0.3, 0, 1,
                      "share of the moving carbon the fibres catch on the way (x absorbency)"),
      ParamDecl::real("capacity", 1, 1e-6, 1e6, "carbon a papel holds at full black"),
      ParamDecl::real("evaporation", 0.02, 0, 1,
                      "h: share of the water evaporating per step at humidity 0"),
      ParamDecl::real("uptake", 0.5, 0, 1, "share of a deposit the paper takes at once"),
      ParamDecl::real("refill", 0.3, 0, 1,
                      "share of the ink left on the surface the paper takes each step"),
  };
  return decls;
}

PaperParams paper_params_from(const ParamSet& p) {
  PaperParams out;
  out.color = p.color("color");
  const std::pair<const char*, float PaperParams::*> reals[] = {
      {"absorbency_base", &PaperParams::absorbency_base},
      {"absorbency_var", &PaperParams::absorbency_var},
      {"grain", &PaperParams::grain},
      {"fibre_strength", &PaperParams::fibre_strength},
      {"fibre_length", &PaperParams::fibre_length},
      {"fibre_density", &PaperParams::fibre_density},
      {"fibre_absorbency", &PaperParams::fibre_absorbency},
      {"weave_period", &PaperParams::weave_period},
      {"weave_aspect", &PaperParams::weave_aspect},
      {"hole_base", &PaperParams::hole_base},
      {"hole_var", &PaperParams::hole_var},
      {"flow_base", &PaperParams::flow_base},
      {"flow_diff", &PaperParams::flow_diff},
      {"retention", &PaperParams::retention},
      {"gradient_weight", &PaperParams::gradient_weight},
      {"absorbency_weight", &PaperParams::absorbency_weight},
      {"texture_weight", &PaperParams::texture_weight},
      {"inertia_weight", &PaperParams::inertia_weight},
      {"mass_filter", &PaperParams::mass_filter},
      {"stickiness", &PaperParams::stickiness},
      {"capacity", &PaperParams::capacity},
      {"evaporation", &PaperParams::evaporation},
      {"uptake", &PaperParams::uptake},
      {"refill", &PaperParams::refill},
  };
  for (const auto& [name, member] : reals) out.*member = float(p.real(name));
  out.fibres = p.choice("fibres") == "woven" ? FibreLayout::Woven : FibreLayout::Random;
  return out;
}

PresetKind paper_presets() {
  return {"papers", "paper preset", paper_param_decls(), "hsuan"};
}

double diffusion_time_step(double scale) {
  if (!(scale > 0) || scale >= 1) return 1;
  return std::min(kMaxDiffusionTimeStep, 1 / (scale * scale));
}

PaperParams paper_at_scale(PaperParams p, double scale) {
  if (scale == 1 || !(scale > 0)) return p;
  const float s = float(scale);
  p.grain *= s, p.fibre_length *= s, p.weave_period *= s;
  p.fibre_density /= s * s;  // per 100 papels: the same fibres over the picture
  // Each papel is 1/s of a 1080-line frame's across, and each step stands for
  // diffusion_time_step of its steps: to run as far in the picture, the water moves
  // s^2 * time step as fast (at most all the free water). Below 1080 lines down to half size
  // that is the rate as given: the coarser papels take longer steps, not slower flows.
  const float rate = s * s * float(diffusion_time_step(scale));
  if (rate != 1) {
    p.flow_base *= rate, p.flow_diff *= rate;
    p.mass_filter /= rate;  // the same carbon moves at that flow
  }
  return p;
}

}  // namespace tsun
