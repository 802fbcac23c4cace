strokes:
  - {id: 3, points: [[1, 2], [30, 4]]}
  - {id: 3, points: [[1, 2], [30, 4]]}
