# Ts'un on a picture (thesis chapter 6): three rocks of "Altai" (see CREDITS.md) textured in
# hemp-fiber and axe-cut strokes, each region's contour drawn as an outline.
#   build/bin/tsun paint2d samples/paint2d/altai.yaml -o out/altai.exr --preview out/altai.jpg
# Coordinates are pixels of the picture (1280 x 720, y down). A contour is a closed Cardinal
# path: its last point repeats the first. The corner points sit near the rock's corners; tsun
# moves them onto the contour along the diagonals (Fig 6.3).
picture: altai_1280x720.jpg
paper: {preset: hsuan}
diffusion: {humidity: 0.5, max_steps: 60}
seed: 7
outline: {size: 2.2, pressure: 0.8, brush: {preset: wolf, wetness: 90}}
regions:
  # The left massif in shadow: long hemp-fiber strokes running down its slopes.
  - style: hemp_fiber
    contour: [[7, 53], [100, 107], [200, 200], [287, 187], [353, 167], [440, 253], [533, 333],
              [600, 393], [533, 440], [400, 427], [267, 440], [133, 440], [7, 427], [7, 53]]
    corners: {lu: [30, 110], ru: [480, 280], rd: [500, 450], ld: [30, 430]}
    length: 5
    alpha: 65
    beta: 35
  # The lit peak: short broad axe-cut strokes.
  - style: axe_cut
    contour: [[707, 400], [773, 307], [880, 200], [960, 133], [1040, 73], [1093, 67],
              [1160, 133], [1093, 213], [1067, 253], [1107, 293], [1013, 347], [867, 387],
              [707, 400]]
    corners: {lu: [900, 170], ru: [1100, 80], rd: [1090, 290], ld: [730, 395]}
    length: 2
    alpha: 55
    beta: 25
  # The dark ridge on the right: dense hemp-fiber.
  - style: hemp_fiber
    contour: [[1067, 253], [1160, 147], [1240, 200], [1276, 233], [1276, 480], [1000, 487],
              [1067, 400], [1107, 307], [1067, 253]]
    corners: {lu: [1100, 230], ru: [1265, 220], rd: [1265, 475], ld: [1030, 480]}
    length: 4
    alpha: 70
    beta: 40
