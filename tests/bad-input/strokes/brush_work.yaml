brush: {bristles_per_radius: 64, dry_out: 255}
strokes:
  - {points: [[0, 0], [1000000, 0], [1000000, 1000000]], a: 50, b: 90}
