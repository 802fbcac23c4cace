# Run by tests/e2e/dcc_test.cpp: TSUN_BINARY=... blender -b --factory-startup -P addon_test.py -- OUT
# The add-on on a generated terrain, headless: it renders a frame through tsun, builds the
# compositor, and the compositor's result is written with all weights 1 (comp_all_0001.exr) and
# with hemp_fiber's weight 0 (comp_nohemp_0001.exr); the test compares them with tsun's frame.
# Then a bad output path: the add-on must report tsun's message, not raise.
import json
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "..", "pipeline", "blender"))
out = sys.argv[sys.argv.index("--") + 1]

import bpy  # noqa: E402
import shot  # noqa: E402
import tsun_addon  # noqa: E402

tsun_addon.register()
scene, terrain, camera = shot.make(zoom=False)
scene.render.resolution_x, scene.render.resolution_y = 160, 90
s = scene.tsun
s.terrain = terrain
s.output = os.path.join(out, "frame.####.exr")
s.style_outline.enabled = True
s.style_hemp_fiber.enabled = True
s.style_boneless.enabled = True
s.style_hemp_fiber.lit_density = 0.8  # a value away from the default goes into the scene file
scene.frame_set(1)
result = {"render": list(bpy.ops.tsun.render(animation=False)), "message": s.last_message,
          "output": s.last_output}

bpy.ops.tsun.build_compositor()
tree = scene.node_tree
painting = tree.nodes["tsun painting"]
# The compositor runs after a render of the scene itself: Cycles on the CPU with one sample,
# which needs no OpenGL (headless machines may have none).
scene.render.engine = 'CYCLES'
scene.cycles.device = 'CPU'
scene.cycles.samples = 1
scene.cycles.use_denoising = False
scene.render.use_compositing = True
files = tree.nodes.new("CompositorNodeOutputFile")
files.base_path = out
files.format.file_format = 'OPEN_EXR'
files.format.color_depth = '32'
files.format.color_mode = 'RGB'
tree.links.new(painting.outputs[0], files.inputs[0])
files.file_slots[0].path = "comp_all_"
bpy.ops.render.render()
tree.nodes["tsun weight hemp_fiber"].outputs[0].default_value = 0.0
files.file_slots[0].path = "comp_nohemp_"
bpy.ops.render.render()

# An animation: two frames, and the compositor follows them as a sequence.
scene.frame_start, scene.frame_end = 1, 2
s.output = os.path.join(out, "anim.####.exr")
result["animation"] = list(bpy.ops.tsun.render(animation=True))
bpy.ops.tsun.build_compositor()
result["sequence"] = scene.node_tree.nodes["tsun frame"].image.source
result["anim_files"] = sorted(f for f in os.listdir(out) if f.startswith("anim."))

# tsun's own error, reported: an output that is not an EXR. (From a script, Blender turns an
# operator's error report into RuntimeError; in the UI it is a report in the status bar.)
s.output = os.path.join(out, "frame.####.png")
try:
    result["bad_render"] = list(bpy.ops.tsun.render(animation=False))
except RuntimeError as e:
    result["bad_render"] = ["CANCELLED"]
    result["bad_report"] = str(e)
result["bad_message"] = s.last_message
with open(os.path.join(out, "addon_result.json"), "w") as f:
    json.dump(result, f)
print("TSUN_BLENDER_DONE")
