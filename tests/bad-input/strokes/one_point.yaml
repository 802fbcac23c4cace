strokes:
  - points: [[1, 2]]
