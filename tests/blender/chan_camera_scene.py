# Run by tests/e2e/dcc_test.cpp: blender -b --factory-startup -P chan_camera_scene.py -- OUT
# The shot of shot.py exported with Blender's own exporters: the terrain as OBJ (Y up) and the
# camera as Nuke .chan (io_anim_nuke_chan, y_up, XYZ); Blender's projection of known points on
# every frame in points.json.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shot  # noqa: E402
import bpy  # noqa: E402
from io_anim_nuke_chan import export_nuke_chan  # noqa: E402

out = sys.argv[sys.argv.index("--") + 1]
scene, terrain, camera = shot.make(zoom=True)
bpy.ops.object.select_all(action='DESELECT')
terrain.select_set(True)
bpy.context.view_layer.objects.active = terrain
bpy.ops.wm.obj_export(filepath=os.path.join(out, "terrain.obj"), export_selected_objects=True,
                      export_materials=False, export_uv=False, forward_axis='NEGATIVE_Z',
                      up_axis='Y')
bpy.context.view_layer.objects.active = camera
export_nuke_chan.save_chan(bpy.context, os.path.join(out, "camera.chan"), True, 'XYZ')
shot.write_points(scene, camera, os.path.join(out, "points.json"))
print("TSUN_BLENDER_DONE")
