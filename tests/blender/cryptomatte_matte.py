# Run by tests/e2e/cryptomatte_test.cpp:
#   blender -b --factory-startup -P cryptomatte_matte.py -- OUT EXR LAYER=NAME...
# Blender's own Cryptomatte node (CompositorNodeCryptomatteV2, source Image) keys each NAME in
# the matte type LAYER of tsun's frame EXR; the compositor writes each matte to
# OUT/matte<i>_0001.exr. The image is read as data: colour space Non-Color (ids and coverages
# are numbers, not colours) and alpha Channel Packed (each rank's .A is a coverage, not an
# alpha to divide by).
import os
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
out, exr, specs = args[0], args[1], args[2:]
image = bpy.data.images.load(exr)
image.colorspace_settings.name = 'Non-Color'
image.alpha_mode = 'CHANNEL_PACKED'
scene = bpy.context.scene
scene.render.resolution_x, scene.render.resolution_y = image.size[0], image.size[1]
scene.render.resolution_percentage = 100
# The compositor runs after a render of the (empty) scene: Cycles on the CPU with one sample,
# which needs no OpenGL.
scene.render.engine = 'CYCLES'
scene.cycles.device = 'CPU'
scene.cycles.samples = 1
scene.cycles.use_denoising = False
scene.render.use_compositing = True
scene.use_nodes = True
tree = scene.node_tree
files = tree.nodes.new("CompositorNodeOutputFile")
files.base_path = out
files.format.file_format = 'OPEN_EXR'
files.format.color_depth = '32'
files.format.color_mode = 'RGB'
files.file_slots.clear()
scene.frame_set(1)
for i, spec in enumerate(specs):
    layer, name = spec.split("=", 1)
    node = tree.nodes.new("CompositorNodeCryptomatteV2")
    node.source = 'IMAGE'
    node.image = image
    node.layer_name = layer
    node.matte_id = name
    files.file_slots.new(f"matte{i}_")
    tree.links.new(node.outputs["Matte"], files.inputs[i])
bpy.ops.render.render()
print("TSUN_BLENDER_DONE")
