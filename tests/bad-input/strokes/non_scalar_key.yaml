strokes:
  - {[points]: 1}
