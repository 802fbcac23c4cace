# Mixed hair (jian hao): a wolf-hair core wrapped in sheep hair, the everyday brush. The
# parameters tsun uses when a scene names no preset.
summary: "mixed wolf and sheep hair (jian hao): the everyday brush, tsun's default"
base_angle: 36
bristles_per_radius: 4
ink_decreasing: 0.3
soaking: 0.3
material: 8
dry_out: 30
wetness: 150
gap_length: 0.2
coarseness: 0.1
