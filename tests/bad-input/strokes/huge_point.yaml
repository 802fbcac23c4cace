strokes:
  - points: [[1, 2], [1e300, 4]]
