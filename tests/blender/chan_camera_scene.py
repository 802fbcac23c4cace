# Run by tests/e2e/dcc_test.cpp: blender -b --factory-startup -P chan_camera_scene.py -- OUT
# Makes a terrain and an animated camera (moving, turning, rolling, zooming) in Blender, exports
# the terrain as OBJ (Y up) and the camera with Blender's own Nuke .chan exporter, and writes
# Blender's projection (world_to_camera_view) of known points on every frame to points.json.
import json
import math
import os
import sys

import bpy
from bpy_extras.object_utils import world_to_camera_view
from mathutils import Vector

out = sys.argv[sys.argv.index("--") + 1]
scene = bpy.context.scene
for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj)

# A terrain: a 40 x 40 grid, 200 m across, with two hills.
size, n = 200.0, 40
verts, faces = [], []
for j in range(n + 1):
    for i in range(n + 1):
        x, y = -size / 2 + size * i / n, -size / 2 + size * j / n
        z = 30 * math.exp(-((x - 30) ** 2 + (y - 20) ** 2) / 1500) + \
            18 * math.exp(-((x + 40) ** 2 + (y + 30) ** 2) / 900)
        verts.append((x, y, z))
for j in range(n):
    for i in range(n):
        a = j * (n + 1) + i
        faces.append((a, a + 1, a + n + 2, a + n + 1))
mesh = bpy.data.meshes.new("terrain")
mesh.from_pydata(verts, [], faces)
terrain = bpy.data.objects.new("terrain", mesh)
scene.collection.objects.link(terrain)

# The camera: six frames of a move with a turn, a roll and a zoom. Sensor fit vertical, so the
# exporter's camera.angle_y is the picture's vertical field of view.
cam_data = bpy.data.cameras.new("camera")
cam_data.sensor_fit = 'VERTICAL'
camera = bpy.data.objects.new("camera", cam_data)
scene.collection.objects.link(camera)
scene.camera = camera
scene.render.resolution_x, scene.render.resolution_y = 320, 180
scene.render.resolution_percentage = 100
scene.frame_start, scene.frame_end = 1, 6
for f in range(1, 7):
    t = (f - 1) / 5
    camera.location = (-20 + 60 * t, -160 + 30 * t, 70 - 15 * t)
    camera.rotation_euler = (math.radians(62 + 6 * t), math.radians(8 * t - 4),
                             math.radians(-10 + 25 * t))
    cam_data.lens = 35 + 15 * t
    camera.keyframe_insert("location", frame=f)
    camera.keyframe_insert("rotation_euler", frame=f)
    cam_data.keyframe_insert("lens", frame=f)

# Exports: the terrain as OBJ with +Y up (tsun's world), the camera as .chan (y_up, XYZ).
bpy.ops.object.select_all(action='DESELECT')
terrain.select_set(True)
bpy.context.view_layer.objects.active = terrain
bpy.ops.wm.obj_export(filepath=os.path.join(out, "terrain.obj"), export_selected_objects=True,
                      export_materials=False, export_uv=False, forward_axis='NEGATIVE_Z',
                      up_axis='Y')
bpy.context.view_layer.objects.active = camera
from io_anim_nuke_chan import export_nuke_chan
export_nuke_chan.save_chan(bpy.context, os.path.join(out, "camera.chan"), True, 'XYZ')

# Known points (Blender's Z-up world) and where Blender projects them, in pixels (y down).
points = [(0, 0, 0), (30, 20, 25), (-40, -30, 15), (60, 60, 5), (-70, 40, 0), (10, -50, 8)]
frames = []
for f in range(1, 7):
    scene.frame_set(f)
    seen = []
    for p in points:
        v = world_to_camera_view(scene, camera, Vector(p))
        seen.append({"blender": list(p), "tsun": [p[0], p[2], -p[1]],
                     "pixel": [v.x * 320, (1 - v.y) * 180], "depth": v.z})
    frames.append({"frame": f, "points": seen})
with open(os.path.join(out, "points.json"), "w") as fh:
    json.dump(frames, fh, indent=1)
print("TSUN_BLENDER_DONE")
