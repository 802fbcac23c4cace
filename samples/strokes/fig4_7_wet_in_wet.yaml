# Thesis 4.5, Fig 4.7: "dense brush following dilute brush". On the left, a dense stroke laid
# into a dilute one while it is still wet runs out into it with a feathered boundary; on the
# right, the same dense stroke laid after the dilute one has dried stays where it was put.
# The dilute and dense strokes keep their own layers (dilute.Y, dense.Y).
#   build/bin/tsun stroke samples/strokes/fig4_7_wet_in_wet.yaml -o out/fig4_7.exr --preview out/fig4_7.png
paper: {width: 900, height: 360, preset: hsuan}
diffusion: {max_steps: 400, humidity: 0.6}
seed: 47
layers: [dilute, dense]
strokes:
  # Wet in wet: the dense stroke starts 4 steps after the dilute one.
  - {layer: dilute, id: 1, points: [[60, 180], [200, 150], [380, 190]], a: 14, b: 34, ink: 0.22,
     brush: {preset: sheep, wetness: 240, dry_out: 0}}
  - {layer: dense, id: 2, start: 4, points: [[90, 175], [220, 160], [360, 185]], a: 4, b: 7,
     ink: 1, brush: {preset: wolf, wetness: 50}}
  # Dry on dry: the dense stroke waits until the dilute one has dried.
  - {layer: dilute, id: 3, points: [[500, 180], [640, 150], [820, 190]], a: 14, b: 34, ink: 0.22,
     brush: {preset: sheep, wetness: 240, dry_out: 0}}
  - {layer: dense, id: 4, start: 300, points: [[530, 175], [660, 160], [800, 185]], a: 4, b: 7,
     ink: 1, brush: {preset: wolf, wetness: 50}}
