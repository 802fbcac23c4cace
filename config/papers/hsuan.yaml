# Hsuan (xuan) paper: unsized rice paper of randomly laid fibres. Very absorbent and uneven, so
# ink runs along the fibres into irregular, feathered edges, and the carbon stops in specks and
# rims where the water slows. tsun's default paper.
summary: "Hsuan rice paper: absorbent, random fibres, irregular feathered edges (the default)"
color: [0.93, 0.89, 0.80]
absorbency_base: 0.1
absorbency_var: 0.2
grain: 5
fibres: random
fibre_strength: 1
fibre_length: 10
fibre_density: 2
fibre_absorbency: 0.2
# (fibre_length and fibre_absorbency: a fibre 20 papels long that holds much more than the paper
# around it draws a straight dark scratch through every stroke and wash; short fibres that hold
# a little more still steer the water, so edges feather.)
hole_base: 1.5
hole_var: 2.5
flow_base: 0.2
flow_diff: 0.8
retention: 0.18
gradient_weight: 0.2
absorbency_weight: 4
texture_weight: 1.5
inertia_weight: 0.1
mass_filter: 600
stickiness: 0.7   # the fibres catch the carbon near where it was laid: with 0.3 the water carried
                  # it to the stroke's edge, and every line was a pale tube with dark rims
evaporation: 0.03
