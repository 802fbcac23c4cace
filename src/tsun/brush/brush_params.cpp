#include "tsun/brush/brush_params.h"

#include <cmath>

namespace tsun {

int BrushParams::bristle_count() const {
  return int(std::floor(360.0f / base_angle + 1e-4f)) * bristles_per_radius;
}

const std::vector<ParamDecl>& brush_param_decls() {
  static const std::vector<ParamDecl> decls{
      ParamDecl::real("base_angle", 36, 2, 180,
                      "degrees between the radii bristles sit on (eq. 5.1); smaller = more"),
      ParamDecl::integer("bristles_per_radius", 4, 1, 64,
                         "bristles along each radius of the contact ellipse (eq. 5.1)"),
      ParamDecl::real("ink_decreasing", 0.3, 0, 1,
                      "lambda1: fraction of the brush's ink used up from start to end of a stroke"),
      ParamDecl::real("soaking", 0.3, 0, 1,
                      "lambda2: ink concentration falls by this fraction across the contact "
                      "region, away from the tip"),
      ParamDecl::real("material", 8, 0, 128,
                      "rho: spread of each bristle's random ink offset, grey levels (soft sheep "
                      "hair low, hard wolf hair high)"),
      ParamDecl::real(
          "dry_out", 30, 0, 255,
          "delta-d: dryness, grey levels: how readily bristles run out of ink and leave gaps"),
      ParamDecl::real("wetness", 150, 0, 255,
                      "mu: water in the brush, grey levels; dry strokes are rough, wet smooth"),
      ParamDecl::real("gap_length", 0.2, 0.01, 10,
                      "flying white: the length of a bristle's dry streaks (the scale of its "
                      "dry-out noise), as a share of the stroke from first touch to running dry"),
      ParamDecl::real("coarseness", 0.1, 0, 1,
                      "share of coarse carbon particles in the ink (0: finely ground, 4.2.2)"),
      ParamDecl::choice("tip", "left", {"left", "right"},
                        "slanted strokes: the side the brush point lies on, along the motion"),
      ParamDecl::real("k1", 1, 0, 10, "slanted pressure weight K1 of P1 (eq. 5.8)"),
      ParamDecl::real("k2", 0, 0, 10, "slanted pressure weight K2 of P2 = u(1-u) (eq. 5.8)"),
      ParamDecl::real("k3", 0, 0, 10, "slanted pressure weight K3 of P3 (eq. 5.8)"),
      ParamDecl::real("a1", 0, -100, 100, "P1 = u(1-u)(a1(1-u)^2 + b1(1-u) + c1) (eq. 5.7)"),
      ParamDecl::real("b1", 6, -100, 100, "b1 of P1 (eq. 5.7)"),
      ParamDecl::real("c1", 0.5, -100, 100, "c1 of P1 (eq. 5.7)"),
      ParamDecl::real("a3", 0, -100, 100, "P3 = u(1-u)(a3 u^2 + b3 u + c3) (eq. 5.8)"),
      ParamDecl::real("b3", 6, -100, 100, "b3 of P3 (eq. 5.8)"),
      ParamDecl::real("c3", 0.5, -100, 100, "c3 of P3 (eq. 5.8)"),
  };
  return decls;
}

PresetKind brush_presets() {
  return {"brushes", "brush preset", brush_param_decls(), "mixed"};
}

BrushParams brush_params_from(const ParamSet& p) {
  BrushParams b;
  // The real-valued parameters, by their names in the declaration.
  const std::pair<const char*, float BrushParams::*> reals[] = {
      {"base_angle", &BrushParams::base_angle},
      {"ink_decreasing", &BrushParams::ink_decreasing},
      {"soaking", &BrushParams::soaking},
      {"material", &BrushParams::material},
      {"dry_out", &BrushParams::dry_out},
      {"wetness", &BrushParams::wetness},
      {"gap_length", &BrushParams::gap_length},
      {"coarseness", &BrushParams::coarseness},
      {"k1", &BrushParams::k1},
      {"k2", &BrushParams::k2},
      {"k3", &BrushParams::k3},
      {"a1", &BrushParams::a1},
      {"b1", &BrushParams::b1},
      {"c1", &BrushParams::c1},
      {"a3", &BrushParams::a3},
      {"b3", &BrushParams::b3},
      {"c3", &BrushParams::c3},
  };
  for (const auto& [name, member] : reals) b.*member = float(p.real(name));
  b.bristles_per_radius = int(p.integer("bristles_per_radius"));
  b.tip = p.choice("tip") == "right" ? TipSide::Right : TipSide::Left;
  return b;
}

}  // namespace tsun
