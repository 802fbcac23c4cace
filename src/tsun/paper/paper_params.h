// The paper and the ink moving through it (thesis chapter 4), declared once: scene files,
// strokes files, `tsun drop`, the presets in config/papers/ and `tsun papers` read this table.
#pragma once
#include <vector>

#include "tsun/core/params.h"
#include "tsun/core/presets.h"

namespace tsun {

enum class FibreLayout { Random, Woven };  // Hsuan paper's random mesh, silk's weave

struct PaperParams {
  Rgb color{0.93, 0.89, 0.80};  // the paper's own intensity, sRGB-encoded
  // Absorbency per papel, eq. 4.1: base + var * rand, rand mixing white noise with blotches
  // `grain` papels across.
  float absorbency_base = 0.5f, absorbency_var = 0.4f, grain = 5;
  // Fibre texture (4.3.3): the 3x3 mask's weights along the fibres.
  FibreLayout fibres = FibreLayout::Random;
  float fibre_strength = 1;       // 0: no preferred direction; 1: only along the fibres
  float fibre_length = 8;         // papels: a random fibre's length, and how far it steers flow
  float fibre_density = 1.5f;     // random fibres per 100 papels
  float fibre_absorbency = 0.4f;  // added to the absorbency along a fibre
  float weave_period = 6;         // silk: papels per thread crossing
  float weave_aspect = 1.8f;      // silk: weight of the horizontal threads over the vertical
  // Holes between fibres (4.2.2), in units of a fine carbon particle's diameter.
  float hole_base = 1.5f, hole_var = 2.5f;
  // Out-flow, eq. 4.2: K = flow_base + flow_diff * absorbency^2 of the water a papel does not
  // hold; a papel holds retention * absorbency before it passes water on (eq. 4.1: what a
  // papel keeps of the water passing through grows with its absorbency).
  float flow_base = 0.2f, flow_diff = 0.8f, retention = 0.017f;
  // Direction weights alpha1..alpha4 of R_k (gradient, absorbency, texture, inertia).
  float gradient_weight = 0.2f, absorbency_weight = 1.0f, texture_weight = 1.5f;
  float inertia_weight = 0.1f;
  float mass_filter = 600;    // eq. 4.3: T_p = mass_filter * out-flow / hole^2
  float stickiness = 0.3f;    // share of the moving carbon the fibres catch (times absorbency)
  float capacity = 1;         // carbon a papel holds at full black (4.4.4)
  float evaporation = 0.02f;  // h: evaporated = evaporation * (1 - humidity) * water, per step
  float uptake = 0.5f;        // share of a deposit the papel takes at once (4.4.3)
  float refill = 0.3f;        // share of the ink left on the surface it takes each step
};

const std::vector<ParamDecl>& paper_param_decls();
PaperParams paper_params_from(const ParamSet& set);

// How many steps of a 1080-line frame one diffusion step of a frame `scale` times its size
// stands for. A frame under 1080 lines has coarser papels, so its ink crosses a papel in fewer
// steps at the same flow: a half-size frame takes 4x longer steps, a quarter of the steps
// (the diffusion is the largest part of a frame, and a proxy is rendered to be quick). At
// most kMaxDiffusionTimeStep, so ink laid a few steps before the end still flows about as
// long; 1 at and above 1080 lines.
constexpr double kMaxDiffusionTimeStep = 4;
double diffusion_time_step(double scale);

// The paper as a frame `scale` times a 1080-line frame's size paints it (the scene gives paper
// for 1080 lines): its grain, fibres and weave measured in the picture, not in papels, and the
// flow rates times scale^2 * diffusion_time_step(scale), so a spread covers the same share of
// the picture in the same time (the mass filter over them, so the same carbon moves). A papel
// cannot send more than all its free water in a step, so on an absorbent paper above 1080 lines
// the spread falls short where the rate reaches 1. 1: the paper as given (`tsun stroke`,
// paint2d, `tsun drop`).
PaperParams paper_at_scale(PaperParams params, double scale);

// Paper presets live in config/papers/.
PresetKind paper_presets();

}  // namespace tsun
