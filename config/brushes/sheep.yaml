# Sheep hair (yang hao): soft, holds much water. Many fine bristles of even ink, so strokes are
# smooth and wet and seldom break: boneless washes, raindrop and Mi dots.
summary: "soft sheep hair (yang hao): smooth, wet, even"
base_angle: 20
bristles_per_radius: 5
ink_decreasing: 0.2
soaking: 0.4
material: 5
dry_out: 15
wetness: 200
gap_length: 0.15
coarseness: 0.05
