strokes:
  - points: [[1, 2], [30, 4]]
    b: -3
