# Silk: a regular weave. Even absorbency; water runs along the threads, more along the
# horizontal weft than the vertical warp, so a drop spreads into an ellipse.
summary: "silk: woven, even; flow follows the weave, drops spread into ellipses"
color: [0.86, 0.80, 0.66]
absorbency_base: 0.55
absorbency_var: 0.1
grain: 0
fibres: woven
fibre_strength: 1
weave_period: 6
weave_aspect: 6
hole_base: 1.2
hole_var: 0.5
flow_base: 0.2
flow_diff: 0.7
retention: 0.3
gradient_weight: 0.2
absorbency_weight: 0.1
texture_weight: 2.5
inertia_weight: 0.1
mass_filter: 5000
stickiness: 0.1
evaporation: 0.04
