# Blender 3.4, headless: renders the tsun benchmark mesh and camera with Cycles (CPU, 1 sample,
# no denoising) twice, with Freestyle (silhouette, border, crease) and without, and prints both
# times. Run by compare.sh:
#   blender -b --factory-startup -P render_freestyle.py -- MESH.obj CAMERA.json OUT_DIR
import json
import math
import sys
import time

import bpy
from mathutils import Vector

mesh_path, camera_path, out_dir = sys.argv[sys.argv.index("--") + 1:]
cam_spec = json.load(open(camera_path))

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
# tsun is Y up; the OBJ importer's defaults (forward -Z, up Y) turn it into Blender's Z up.
bpy.ops.wm.obj_import(filepath=mesh_path)


def to_blender(v):  # tsun (x, y, z), Y up -> Blender (x, -z, y), Z up
    return Vector((v[0], -v[2], v[1]))


cam_data = bpy.data.cameras.new("cam")
cam_data.sensor_fit = "VERTICAL"
cam_data.angle_y = math.radians(cam_spec["fov"])
cam_data.clip_start = 1.0
cam_data.clip_end = 1e6
cam = bpy.data.objects.new("cam", cam_data)
scene.collection.objects.link(cam)
cam.location = to_blender(cam_spec["position"])
direction = to_blender(cam_spec["look_at"]) - cam.location
cam.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()
scene.camera = cam

light = bpy.data.objects.new("sun", bpy.data.lights.new("sun", type="SUN"))
scene.collection.objects.link(light)

scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 1
scene.cycles.use_denoising = False
scene.render.resolution_x = cam_spec["width"]
scene.render.resolution_y = cam_spec["height"]
scene.render.resolution_percentage = 100
scene.render.threads_mode = "AUTO"
scene.render.image_settings.file_format = "PNG"

view_layer = scene.view_layers[0]
view_layer.use_freestyle = True
lineset = view_layer.freestyle_settings.linesets.new("outline")
lineset.linestyle = bpy.data.linestyles.new("outline")  # a script-made lineset has none
lineset.select_by_visibility = True
lineset.select_by_edge_types = True
lineset.select_silhouette = True
lineset.select_border = True
lineset.select_crease = True
# An empty factory scene has no line style at all: give every lineset one.
for ls in view_layer.freestyle_settings.linesets:
    if ls.linestyle is None:
        ls.linestyle = bpy.data.linestyles.new(ls.name)


def timed_render(freestyle, name):
    scene.render.use_freestyle = freestyle
    scene.render.filepath = f"{out_dir}/{name}.png"
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    return time.perf_counter() - start


without = timed_render(False, "cycles_only")
with_fs = timed_render(True, "cycles_freestyle")
print(f"FREESTYLE_RESULT without={without:.3f} with={with_fs:.3f} freestyle_only={with_fs - without:.3f}")
