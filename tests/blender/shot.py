# The shot the DCC tests make in Blender: a terrain of two hills and a six-frame camera move
# with a turn, a roll and (optionally) a zoom, rendered at 320 x 180; and Blender's own
# projection of known points on every frame.
import json
import math

import bpy
from bpy_extras.object_utils import world_to_camera_view
from mathutils import Vector

WIDTH, HEIGHT, FRAMES = 320, 180, 6


def make(zoom=True):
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
    # The camera. Sensor fit vertical, so camera.angle_y is the picture's vertical field of view.
    cam_data = bpy.data.cameras.new("camera")
    cam_data.sensor_fit = 'VERTICAL'
    camera = bpy.data.objects.new("camera", cam_data)
    scene.collection.objects.link(camera)
    scene.camera = camera
    scene.render.resolution_x, scene.render.resolution_y = WIDTH, HEIGHT
    scene.render.resolution_percentage = 100
    scene.frame_start, scene.frame_end = 1, FRAMES
    for f in range(1, FRAMES + 1):
        t = (f - 1) / (FRAMES - 1)
        camera.location = (-20 + 60 * t, -160 + 30 * t, 70 - 15 * t)
        camera.rotation_euler = (math.radians(62 + 6 * t), math.radians(8 * t - 4),
                                 math.radians(-10 + 25 * t))
        camera.keyframe_insert("location", frame=f)
        camera.keyframe_insert("rotation_euler", frame=f)
        if zoom:
            cam_data.lens = 35 + 15 * t
            cam_data.keyframe_insert("lens", frame=f)
    return scene, terrain, camera


def write_points(scene, camera, path):
    """Known points (Blender's Z-up world; "tsun" is the same point Y-up) and where Blender
    projects them, in pixels (y down), on every frame."""
    points = [(0, 0, 0), (30, 20, 25), (-40, -30, 15), (60, 60, 5), (-70, 40, 0), (10, -50, 8)]
    frames = []
    for f in range(1, FRAMES + 1):
        scene.frame_set(f)
        seen = []
        for p in points:
            v = world_to_camera_view(scene, camera, Vector(p))
            seen.append({"blender": list(p), "tsun": [p[0], p[2], -p[1]],
                         "pixel": [v.x * WIDTH, (1 - v.y) * HEIGHT], "depth": v.z})
        frames.append({"frame": f, "points": seen})
    with open(path, "w") as fh:
        json.dump(frames, fh, indent=1)
