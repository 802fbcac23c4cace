# Thesis Fig 5.10: ten slanted strokes with the parameters of Table 5.1, and their blending.
# Row R1 (top) shares one pressure function, row R2 (bottom) another, as in the figure; the
# columns are (a) to (e). lambda1 = ink_decreasing, lambda2 = soaking, rho = material,
# delta-d = dry_out, mu = wetness. Each stroke overlaps its neighbour so the ink blending of
# eq. 5.5 shows where they cross.
#   build/bin/tsun stroke samples/strokes/fig5_10_slanted.yaml -o out/fig5_10.exr --preview out/fig5_10.png
paper: {width: 1400, height: 760, preset: hsuan}
seed: 510
layers: [r1, r2]
brush:
  preset: wolf
  max_gap: 14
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
    points: [[322, 130], [432, 100], [552, 150], [652, 240]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.23, soaking: 0.4, material: 6, dry_out: 36, wetness: 130,
            k1: 1, k2: 0, k3: 0, a1: 0, b1: 6, c1: 0.5}
  # R1 (c)
  - technique: slanted
    layer: r1
    id: 2
    tension: 0.2
    points: [[584, 130], [694, 100], [814, 150], [914, 240]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.6, soaking: 0.6, material: 12, dry_out: 61, wetness: 130,
            k1: 1, k2: 0, k3: 0, a1: 0, b1: 6, c1: 0.5}
  # R1 (d)
  - technique: slanted
    layer: r1
    id: 3
    tension: 0.2
    points: [[846, 130], [956, 100], [1076, 150], [1176, 240]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.8, soaking: 0.8, material: 10, dry_out: 65, wetness: 100,
            k1: 1, k2: 0, k3: 0, a1: 0, b1: 6, c1: 0.5}
  # R1 (e)
  - technique: slanted
    layer: r1
    id: 4
    tension: 0.2
    points: [[1108, 130], [1218, 100], [1338, 150], [1438, 240]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.6, soaking: 0.4, material: 6, dry_out: 25, wetness: 150,
            k1: 1, k2: 0, k3: 0, a1: 0, b1: 6, c1: 0.5}
  # R2 (a)
  - technique: slanted
    layer: r2
    id: 5
    tension: 0.2
    points: [[60, 490], [170, 460], [290, 510], [390, 600]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.6, soaking: 0.3, material: 12, dry_out: 47, wetness: 170,
            k1: 0.6, k2: 1.2, k3: 0.6, a1: 0, b1: 6, c1: 0.5, a3: 0, b3: 6, c3: 0.5}
  # R2 (b)
  - technique: slanted
    layer: r2
    id: 6
    tension: 0.2
    points: [[322, 490], [432, 460], [552, 510], [652, 600]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.5, soaking: 0.5, material: 6, dry_out: 47, wetness: 170,
            k1: 0.6, k2: 1.2, k3: 0.6, a1: 0, b1: 6, c1: 0.5, a3: 0, b3: 6, c3: 0.5}
  # R2 (c)
  - technique: slanted
    layer: r2
    id: 7
    tension: 0.2
    points: [[584, 490], [694, 460], [814, 510], [914, 600]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.5, soaking: 0.3, material: 14, dry_out: 76, wetness: 100,
            k1: 0.6, k2: 1.2, k3: 0.6, a1: 0, b1: 6, c1: 0.5, a3: 0, b3: 6, c3: 0.5}
  # R2 (d)
  - technique: slanted
    layer: r2
    id: 8
    tension: 0.2
    points: [[846, 490], [956, 460], [1076, 510], [1176, 600]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.5, soaking: 0.5, material: 18, dry_out: 36, wetness: 100,
            k1: 0.6, k2: 1.2, k3: 0.6, a1: 0, b1: 6, c1: 0.5, a3: 0, b3: 6, c3: 0.5}
  # R2 (e)
  - technique: slanted
    layer: r2
    id: 9
    tension: 0.2
    points: [[1108, 490], [1218, 460], [1338, 510], [1438, 600]]
    a: 10
    b: [34, 40, 38, 30]
    brush: {ink_decreasing: 0.36, soaking: 0.34, material: 30, dry_out: 100, wetness: 124,
            k1: 0.6, k2: 1.2, k3: 0.6, a1: 0, b1: 6, c1: 0.5, a3: 0, b3: 6, c3: 0.5}
