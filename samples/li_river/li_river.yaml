# The Li River between Guilin and Yangshuo: tower karst on both banks, seen from a camera that
# drifts slowly downstream (south) above the water: about 6 m a frame, 2.8 km in 480 frames
# (20 s at 24 fps). `make demo` renders frames 1, 241 and 481.
#
# Terrain: yangshuo_li_river_648x648_u16_feet.png, 648 x 648 samples about 90 m apart, heights
# in feet (see CREDITS.md).
terrain:
  source: yangshuo_li_river_648x648_u16_feet.png
  cell_size: 90          # metres between samples
  height_scale: 0.3048   # the file stores feet

camera:
  # 800 m up, some 670 m over the water, looking 17 degrees down the valley: the towers of both
  # banks fill the frame and the sky is a strip at the top.
  keys:
    - {frame: 1,   position: [27300, 800, 21800], look_at: [27668, 129, 23964], fov: 48}
    - {frame: 241, position: [27800, 800, 23200], look_at: [28168, 129, 25364], fov: 48}
    - {frame: 481, position: [28300, 800, 24600], look_at: [28668, 129, 26764], fov: 48}

# light: the default, a painter's light from the camera: low, from the upper left of the
# picture and a little behind the towers, so the faces turned to us are half in shade.

fog:
  start: 500            # metres: the near banks stay clear; without half_distance the mist
                        # spans the towers in view, so the far ones are pale silhouettes

paper:
  preset: hsuan         # the ink diffuses through Hsuan rice paper (thesis chapter 4)

diffusion:
  humidity: 0.4

styles:
  - style: outline
    width: 2.5
    brush: {preset: wolf, wetness: 70}   # contours with a drier, springier brush

render:
  width: 960
  height: 540
  frames: "1-481x240"

output:
  path: out/li_river.####.exr
  preview: out/li_river.####.jpg

seed: 1
