# Sized (shu) paper: rice paper treated with alum and glue. Little absorbency: ink stays nearly
# where the brush put it, with crisp edges, and dries slowly on the surface.
summary: "sized (alum) paper: low absorbency, crisp edges, little spread"
color: [0.96, 0.95, 0.91]
absorbency_base: 0.15
absorbency_var: 0.1
grain: 3
fibres: random
fibre_strength: 0.3
fibre_length: 8
hole_base: 0.8
hole_var: 0.6
flow_base: 0.05
flow_diff: 0.2
retention: 2.6
mass_filter: 2000
stickiness: 0.3
evaporation: 0.04
uptake: 0.2
refill: 0.1
