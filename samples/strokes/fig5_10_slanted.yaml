# Thesis Fig 5.10: ten slanted strokes with the parameters of Table 5.1, and their blending.
# Row R1 (top) shares one pressure function, row R2 (bottom) another, as in the figure; the
# columns are (a) to (e). lambda1 = ink_decreasing, lambda2 = soaking, rho = material,
# delta-d = dry_out, mu = wetness. Each stroke overlaps its neighbour so the ink blending of
# eq. 5.5 shows where they cross.
#   build/bin/tsun stroke samples/strokes/fig5_10_slanted.yaml -o out/fig5_10.exr --preview out/fig5_10.png
paper: {width: 1420, height: 600, preset: hsuan}
diffusion: {enabled: false}   # the brush alone (chapter 5); true lets the ink diffuse (chapter 4)
seed: 510
layers: [r1, r2]
brush:
  preset: wolf
  gap_length: 0.25
strokes:
  # R1 (a)
  - technique: slanted
    layer: r1
    id: 0
    tension: 0.2
    points: [[60, 130], [170, 100], [290, 150], [390, 240]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.6, soaking: 0.3, material: 7, dry_out: 46, wetness: 80,
            k1: 1, k2: 0, k3: 0, a1: 0, b1: 6, c1: 0.5}
  # R1 (b)
  - technique: slanted
    layer: r1
    id: 1
    tension: 0.2
    points: [[310, 130], [420, 100], [540, 150], [640, 240]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.23, soaking: 0.4, material: 6, dry_out: 36, wetness: 130,
            k1: 1, k2: 0, k3: 0, a1: 0, b1: 6, c1: 0.5}
  # R1 (c)
  - technique: slanted
    layer: r1
    id: 2
    tension: 0.2
    points: [[560, 130], [670, 100], [790, 150], [890, 240]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.6, soaking: 0.6, material: 12, dry_out: 61, wetness: 130,
            k1: 1, k2: 0, k3: 0, a1: 0, b1: 6, c1: 0.5}
  # R1 (d)
  - technique: slanted
    layer: r1
    id: 3
    tension: 0.2
    points: [[810, 130], [920, 100], [1040, 150], [1140, 240]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.8, soaking: 0.8, material: 10, dry_out: 65, wetness: 100,
            k1: 1, k2: 0, k3: 0, a1: 0, b1: 6, c1: 0.5}
  # R1 (e)
  - technique: slanted
    layer: r1
    id: 4
    tension: 0.2
    points: [[1060, 130], [1170, 100], [1290, 150], [1390, 240]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.6, soaking: 0.4, material: 6, dry_out: 25, wetness: 150,
            k1: 1, k2: 0, k3: 0, a1: 0, b1: 6, c1: 0.5}
  # R2 (a)
  - technique: slanted
    layer: r2
    id: 5
    tension: 0.2
    points: [[60, 380], [170, 350], [290, 400], [390, 490]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.6, soaking: 0.3, material: 12, dry_out: 47, wetness: 170,
            k1: 0.6, k2: 1.2, k3: 0.6, a1: 0, b1: 6, c1: 0.5, a3: 0, b3: 6, c3: 0.5}
  # R2 (b)
  - technique: slanted
    layer: r2
    id: 6
    tension: 0.2
    points: [[310, 380], [420, 350], [540, 400], [640, 490]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.5, soaking: 0.5, material: 6, dry_out: 47, wetness: 170,
            k1: 0.6, k2: 1.2, k3: 0.6, a1: 0, b1: 6, c1: 0.5, a3: 0, b3: 6, c3: 0.5}
  # R2 (c)
  - technique: slanted
    layer: r2
    id: 7
    tension: 0.2
    points: [[560, 380], [670, 350], [790, 400], [890, 490]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.5, soaking: 0.3, material: 14, dry_out: 76, wetness: 100,
            k1: 0.6, k2: 1.2, k3: 0.6, a1: 0, b1: 6, c1: 0.5, a3: 0, b3: 6, c3: 0.5}
  # R2 (d)
  - technique: slanted
    layer: r2
    id: 8
    tension: 0.2
    points: [[810, 380], [920, 350], [1040, 400], [1140, 490]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.5, soaking: 0.5, material: 18, dry_out: 36, wetness: 100,
            k1: 0.6, k2: 1.2, k3: 0.6, a1: 0, b1: 6, c1: 0.5, a3: 0, b3: 6, c3: 0.5}
  # R2 (e)
  - technique: slanted
    layer: r2
    id: 9
    tension: 0.2
    points: [[1060, 380], [1170, 350], [1290, 400], [1390, 490]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.36, soaking: 0.34, material: 30, dry_out: 100, wetness: 124,
            k1: 0.6, k2: 1.2, k3: 0.6, a1: 0, b1: 6, c1: 0.5, a3: 0, b3: 6, c3: 0.5}
