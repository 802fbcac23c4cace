# K2 from the south, painted with all six ts'un and the outline: the camera hangs over the
# glacier that runs north to the mountain (the Godwin-Austen) and drifts up it towards the peak,
# about 6 m a frame, 2.9 km in 480 frames (20 s at 24 fps). K2 towers at the top of the frame,
# the ridges on both sides of the glacier and the ice fill the rest ("high distance": the eye at
# the mountain's foot, looking up at it); the sky is a strip around the summit.
#   build/bin/tsun render samples/karakoram/karakoram.yaml
# renders frames 1, 241 and 481; `-f 1` renders one.
#
# Terrain: karakoram_648x648_u16_feet.png, 648 x 648 samples about 90 m apart, heights in feet
# (3352..8578 m; see CREDITS.md). K2's summit is the highest sample, at (33660, 8578, 23400).
terrain:
  source: karakoram_648x648_u16_feet.png
  cell_size: 90          # metres between samples
  height_scale: 0.3048   # the file stores feet

camera:
  # Up the glacier at 5100 m, 300..400 m over the ice (no rock within 180 m of the path is above
  # 4805 m), 11.6 km from K2 at frame 1 and 8.7 km at frame 481. All three keys look at the same
  # point 3 km under the summit, so the peak sits high in the frame, 10..20% from the top, and
  # grows slowly as the camera nears it.
  keys:
    - {frame: 1,   position: [34000, 5100, 35000], look_at: [33660, 5500, 23400], fov: 36}
    - {frame: 241, position: [34000, 5100, 33550], look_at: [33660, 5500, 23400], fov: 36}
    - {frame: 481, position: [34000, 5100, 32100], look_at: [33660, 5500, 23400], fov: 36}

# No light key: the default light and its cast shadows (docs/scene.md), so the rock has dark
# faces for the texture to gather on.

fog:
  start: 1500   # metres: the glacier and the near ridges stay clear; without half_distance the
                # mist spans the terrain in view, so the far ranges are pale silhouettes

paper:
  preset: hsuan   # the ink diffuses through Hsuan rice paper (thesis chapter 4)

diffusion:
  humidity: 0.3
  style_delay: 15   # the wash first; each later style 15 steps on
  max_steps: 100

# All six ts'un, each on the rock a painter would give it (by slope: all six at their defaults
# on the same rock pile up into one black mass), the outline with the wolf brush as in the Li
# River samples; each writes its own layer of the EXR (outline.Y, hemp_fiber.Y, ...), which add
# up to ink.Y. The slopes are in degrees; see docs/styles.md for every parameter.
styles:
  - {style: boneless}                                    # the wash under everything
  - {style: outline, width: 2.5, brush: {preset: wolf, wetness: 70}}
  - {style: hemp_fiber, min_slope: 26, max_slope: 55}    # the mountains' long flanks
  - {style: lotus_leaf, min_height: 6000}                # veins down from the high crests
  - {style: axe_cut, min_slope: 55}                      # the steepest granite faces
  - {style: raindrop, min_slope: 18, max_slope: 26}      # the lower slopes
  - {style: mi_dot, min_slope: 10, max_slope: 18}        # the moraine, not the flat ice

render:
  width: 960
  height: 540
  frames: "1-481x240"

output:
  path: out/karakoram.####.exr
  preview: out/karakoram.####.jpg

seed: 1
