strokes:
  - points: [[1, 2], [30, 4]]
    layer: sky
