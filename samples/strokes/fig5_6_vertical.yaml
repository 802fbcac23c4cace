# Thesis Fig 5.6: vertical strokes along a rock's contour, with the pressure at the turning
# points 0.6 (a, left) and 0.8 (b, right), 0.3 between them. Eq. 5.6: under light pressure only
# the bristles near the brush's tip touch, so the line thins; pressed, it swells to its full
# width 2B. The contour is a Cardinal spline with t = 0.2 (Fig 5.5a, hard rock).
#   build/bin/tsun stroke samples/strokes/fig5_6_vertical.yaml -o out/fig5_6.exr --preview out/fig5_6.png
paper: {width: 1100, height: 400, preset: hsuan}
diffusion: {enabled: false}   # the brush alone (chapter 5); true lets the ink diffuse (chapter 4)
seed: 56
brush: {preset: mixed, ink_decreasing: 0.25, dry_out: 20}
strokes:
  - technique: vertical   # (a) turning points at 0.6
    tension: 0.2
    points: [[60, 330], [90, 220], [150, 150], [210, 90], [300, 70], [370, 130], [440, 160], [490, 250], [520, 330]]
    a: 5
    b: 9
    pressure: [0.3, 0.6, 0.3, 0.6, 0.3, 0.6, 0.3, 0.6, 0.3]
  - technique: vertical   # (b) turning points at 0.8
    tension: 0.2
    points: [[600, 330], [630, 220], [690, 150], [750, 90], [840, 70], [910, 130], [980, 160], [1030, 250], [1060, 330]]
    a: 5
    b: 9
    pressure: [0.3, 0.8, 0.3, 0.8, 0.3, 0.8, 0.3, 0.8, 0.3]
