# The Li River shot painted with four ts'un together, as in thesis Fig 7.11b: hemp-fiber,
# lotus-leaf, axe-cut and boneless, with the outline; each style writes its own layer.
# `make demo` renders frame 1 of it. The styles draw on the surface analysis, which
# `tsun prepare` caches (the first render makes the cache if there is none).
#   build/bin/tsun render samples/li_river/li_river_tsun.yaml
terrain:
  source: yangshuo_li_river_648x648_u16_feet.png
  cell_size: 90
  height_scale: 0.3048
camera:
  keys:
    - {frame: 1,   position: [27300, 800, 21800], look_at: [27668, 129, 23964], fov: 48}
    - {frame: 241, position: [27800, 800, 23200], look_at: [28168, 129, 25364], fov: 48}
    - {frame: 481, position: [28300, 800, 24600], look_at: [28668, 129, 26764], fov: 48}
# light: the default, a painter's light from the camera (low, upper left, behind the towers)
fog: {start: 500}   # the mist spans the view: near banks clear, far towers pale
paper: {preset: hsuan}
diffusion: {humidity: 0.3, style_delay: 15, max_steps: 100}   # the wash first; each later style 15 steps on
# `region:` names where a style paints in the CryptoRegion matte (output.cryptomatte), so a
# compositor can key the cliffs' lotus-leaf and axe-cut together.
styles:
  - {style: boneless, ink: 0.3, wetness: 200, region: wash}
  - {style: outline, width: 2.5, brush: {preset: wolf, wetness: 70}}
  - {style: hemp_fiber, lit_density: 0.25, region: slopes}
  - {style: lotus_leaf, min_slope: 20, region: cliffs}
  - {style: axe_cut, min_slope: 35, lod_spacing: 44, region: cliffs}
render: {width: 960, height: 540, frames: "1-481x240"}
output: {path: out/li_river_tsun.####.exr, preview: out/li_river_tsun.####.jpg}
seed: 1
