# The Li River shot with the outline and one ts'un: mi_dot (thesis 7.4.2). Every other key comes
# from ../li_river.yaml's values, repeated here so the file stands alone.
#   build/bin/tsun render samples/li_river/styles/mi_dot.yaml
terrain:
  source: ../yangshuo_li_river_648x648_u16_feet.png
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
diffusion: {humidity: 0.4}
styles:
  - {style: outline, width: 2.5, brush: {preset: wolf, wetness: 70}}
  - {style: mi_dot}
render: {width: 960, height: 540, frames: "1"}
output: {path: out/mi_dot.####.exr, preview: out/mi_dot.####.jpg}
seed: 1
