# Wolf hair (lang hao): springy and hard. Few coarse bristles whose ink varies a lot from one
# to the next, little water, so strokes break into dry streaks: crisp outlines, axe-cut.
summary: "hard wolf hair (lang hao): crisp, rough, dry streaks"
base_angle: 30
bristles_per_radius: 4
ink_decreasing: 0.4
soaking: 0.3
material: 16
dry_out: 45
wetness: 100
gap_length: 0.25
coarseness: 0.25
