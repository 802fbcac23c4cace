# Flying white (fei bai, thesis 5.3.2): bristle tracks running dry in streaks along the stroke.
# Left, top to bottom: wolf-hair strokes with more dry-out (delta-d 20, 45, 80); right: wetter
# (mu 100, 140, 190). Bottom: a long stroke that runs its brush dry (along 0 to 1, the
# default), and below it one lifted when its brush was at 0.6 of its ink, so it breaks less.
#   build/bin/tsun stroke samples/strokes/flying_white.yaml -o out/flying_white.exr --preview out/flying_white.png
paper: {width: 1200, height: 560, preset: hsuan}
diffusion: {enabled: false}   # the brush alone
seed: 53
brush: {preset: wolf, wetness: 100, ink_decreasing: 0.5}
strokes:
  - {id: 1, a: 4, b: 14, tension: 0.2, points: [[40, 60], [200, 45], [380, 70], [560, 55]],
     brush: {dry_out: 20}}
  - {id: 2, a: 4, b: 14, tension: 0.2, points: [[40, 140], [200, 125], [380, 150], [560, 135]],
     brush: {dry_out: 45}}
  - {id: 3, a: 4, b: 14, tension: 0.2, points: [[40, 220], [200, 205], [380, 230], [560, 215]],
     brush: {dry_out: 80}}
  - {id: 4, a: 4, b: 14, tension: 0.2, points: [[640, 60], [800, 45], [980, 70], [1160, 55]],
     brush: {dry_out: 80, wetness: 100}}
  - {id: 5, a: 4, b: 14, tension: 0.2, points: [[640, 140], [800, 125], [980, 150], [1160, 135]],
     brush: {dry_out: 80, wetness: 140}}
  - {id: 6, a: 4, b: 14, tension: 0.2, points: [[640, 220], [800, 205], [980, 230], [1160, 215]],
     brush: {dry_out: 80, wetness: 190}}
  - {id: 7, a: 5, b: 18, tension: 0.2, brush: {dry_out: 60},
     points: [[40, 340], [320, 320], [600, 345], [880, 325], [1160, 340]]}
  - {id: 8, a: 5, b: 18, tension: 0.2, brush: {dry_out: 60},
     points: [[40, 460], [320, 440], [600, 465], [880, 445], [1160, 460]],
     along: [0, 0.15, 0.3, 0.45, 0.6]}
