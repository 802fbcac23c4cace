# Run by tests/e2e/dcc_test.cpp: blender -b --factory-startup -P gltf_camera_scene.py -- OUT
# The shot of chan_camera_scene.py (the same terrain and camera move, without the zoom: glTF
# animates a node, not its camera's lens) exported with Blender's glTF 2.0 exporter as one
# .glb holding both, and Blender's projection of known points on every frame in points.json.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shot  # noqa: E402

out = sys.argv[sys.argv.index("--") + 1]
scene, terrain, camera = shot.make(zoom=False)
import bpy  # noqa: E402
bpy.ops.export_scene.gltf(filepath=os.path.join(out, "shot.glb"), export_format='GLB',
                          export_cameras=True, export_animations=True, export_yup=True,
                          export_apply=True)
shot.write_points(scene, camera, os.path.join(out, "points.json"))
print("TSUN_BLENDER_DONE")
