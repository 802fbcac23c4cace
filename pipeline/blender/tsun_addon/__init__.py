# tsun for Blender: paint the scene's terrain in ink with tsun, from the Render properties, and
# regrade the ts'un layers live in the compositor. Install: docs/cameras.md, "The Blender add-on".
bl_info = {
    "name": "tsun ink painting",
    "author": "tsun",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Properties > Render > tsun",
    "description": "Chinese landscape ink painting of a terrain (outline and ts'un strokes) with "
                   "tsun, and a compositor tree that regrades each ts'un layer",
    "category": "Render",
}

import json
import math
import os
import queue
import re
import shutil
import subprocess
import threading

import bpy
from mathutils import Matrix

from . import catalogue

ADDON = __name__


def tsun_binary(context=None):
    """The tsun command: the add-on's preference, else $TSUN_BINARY, else tsun on the PATH."""
    prefs = bpy.context.preferences.addons.get(ADDON) if bpy.context else None
    path = prefs.preferences.tsun_path if prefs and prefs.preferences.tsun_path else ""
    return bpy.path.abspath(path) if path else os.environ.get("TSUN_BINARY") or shutil.which("tsun") or "tsun"


# --- what tsun offers: styles with their parameters, paper and brush presets -------------------

def style_class_name(style):
    return "TSUN_PG_style_" + style["name"]


def make_style_group(style):
    """A PropertyGroup for one style: on or off, and each of its declared parameters."""
    notes = {"enabled": bpy.props.BoolProperty(name=style["name"], description=style["summary"],
                                               default=style["name"] == "outline")}
    for p in style["params"]:
        kind, doc, name = p["type"], p["doc"], p["name"]
        if kind == "float":
            notes[name] = bpy.props.FloatProperty(name=name, description=doc, default=p["default"],
                                                  min=p["min"], max=p["max"])
        elif kind == "int":
            notes[name] = bpy.props.IntProperty(name=name, description=doc, default=int(p["default"]),
                                                min=int(max(p["min"], -2**31)), max=int(min(p["max"], 2**31 - 1)))
        elif kind == "bool":
            notes[name] = bpy.props.BoolProperty(name=name, description=doc, default=p["default"])
        elif kind == "choice":
            notes[name] = bpy.props.EnumProperty(name=name, description=doc, default=p["default"],
                                                 items=[(c, c, "") for c in p["choices"]])
        elif kind == "color":
            notes[name] = bpy.props.FloatVectorProperty(name=name, description=doc, subtype='COLOR',
                                                        size=3, min=0, max=1, default=p["default"])
        elif kind == "path":
            notes[name] = bpy.props.StringProperty(name=name, description=doc, subtype='FILE_PATH')
    return type(style_class_name(style), (bpy.types.PropertyGroup,), {"__annotations__": notes})


def style_values(group, style):
    """The style's entry for the scene file: its name and the parameters set away from the
    default (tsun knows the defaults; Blender's floats are single precision)."""
    out = {"style": style["name"]}
    for p in style["params"]:
        value = getattr(group, p["name"])
        default = p["default"]
        if p["type"] == "color":
            value = [round(float(c), 6) for c in value]
            if all(abs(a - b) < 1e-6 for a, b in zip(value, default)):
                continue
        elif p["type"] == "float":
            value = round(float(value), 6)
            if abs(value - default) < 1e-6:
                continue
        elif p["type"] == "path":
            if not value:
                continue
            value = bpy.path.abspath(value)
        elif value == default:
            continue
        out[p["name"]] = value
    return out


# --- exporting the shot --------------------------------------------------------------------------

Y_UP = Matrix.Rotation(math.radians(-90.0), 4, 'X')  # Blender's Z-up world to tsun's Y-up


def export_terrain(obj, depsgraph, path):
    """The evaluated mesh (modifiers applied) in world space, as OBJ with Y up."""
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    try:
        m = Y_UP @ obj.matrix_world
        with open(path, "w") as f:
            f.write("# exported by the tsun add-on from %s\n" % obj.name)
            for v in mesh.vertices:
                p = m @ v.co
                f.write("v %.6f %.6f %.6f\n" % (p.x, p.y, p.z))
            for poly in mesh.polygons:
                f.write("f " + " ".join(str(i + 1) for i in poly.vertices) + "\n")
    finally:
        evaluated.to_mesh_clear()


def vertical_fov(camera, scene):
    """The picture's vertical field of view in degrees, whatever the sensor fit."""
    r = scene.render
    w = r.resolution_x * r.pixel_aspect_x
    h = r.resolution_y * r.pixel_aspect_y
    fit = camera.sensor_fit
    if fit == 'AUTO':
        fit = 'HORIZONTAL' if w >= h else 'VERTICAL'
        sensor = camera.sensor_width
    else:
        sensor = camera.sensor_width if fit == 'HORIZONTAL' else camera.sensor_height
    half = sensor / 2 * (h / w if fit == 'HORIZONTAL' else 1)
    return math.degrees(2 * math.atan(half / camera.lens))


def export_camera(scene, camera, frames, path):
    """Nuke .chan, Y up, XYZ Euler, with the true vertical field of view of each frame."""
    if camera.data.type != 'PERSP':
        raise RuntimeError("tsun renders perspective cameras; %s is %s" % (camera.name, camera.data.type.lower()))
    current = scene.frame_current
    previous = None
    with open(path, "w") as f:
        for frame in frames:
            scene.frame_set(frame)
            m = Y_UP @ camera.matrix_world
            t = m.to_translation()
            e = m.to_euler('XYZ', previous) if previous else m.to_euler('XYZ')
            previous = e
            f.write("%d\t%f\t%f\t%f\t%f\t%f\t%f\t%f\n" % (
                frame, t.x, t.y, t.z, math.degrees(e.x), math.degrees(e.y), math.degrees(e.z),
                vertical_fov(camera.data, scene)))
    scene.frame_set(current)


def write_scene(context, work, frames):
    """Exports the terrain and camera into `work` and writes the tsun scene file there."""
    scene = context.scene
    s = scene.tsun
    if s.terrain is None or s.terrain.type != 'MESH':
        raise RuntimeError("choose the terrain (a mesh object) in Render properties > tsun")
    if scene.camera is None:
        raise RuntimeError("the scene has no camera")
    os.makedirs(work, exist_ok=True)
    export_terrain(s.terrain, context.evaluated_depsgraph_get(), os.path.join(work, "terrain.obj"))
    export_camera(scene, scene.camera, frames, os.path.join(work, "camera.chan"))
    styles = [style_values(getattr(s, "style_" + st["name"]), st)
              for st in catalogue.styles() if getattr(s, "style_" + st["name"]).enabled]
    if not styles:
        raise RuntimeError("turn on at least one style in Render properties > tsun")
    r = scene.render
    doc = {
        "terrain": {"source": "terrain.obj"},
        "camera": {"file": "camera.chan"},
        "paper": {"preset": s.paper},
        "brush": {"preset": s.brush},
        "styles": styles,
        "render": {"width": int(r.resolution_x * r.resolution_percentage / 100),
                   "height": int(r.resolution_y * r.resolution_percentage / 100)},
    }
    path = os.path.join(work, "scene.yaml")
    with open(path, "w") as f:
        f.write("# written by the tsun Blender add-on; YAML (this is its JSON subset)\n")
        json.dump(doc, f, indent=1)
    return path


def frame_path(pattern, frame):
    """tsun's frame token (a run of #) filled in, as tsun does."""
    m = re.search(r"#+", pattern)
    return pattern if not m else pattern[:m.start()] + str(frame).zfill(len(m.group())) + pattern[m.end():]


def tsun_error(stderr_text):
    """tsun's one-line error, without its prefix, or the last line it printed."""
    lines = [l for l in stderr_text.splitlines() if l.strip()]
    for l in lines:
        if l.startswith("tsun: error: "):
            return l[len("tsun: error: "):]
    return lines[-1] if lines else "tsun failed"


# --- operators -------------------------------------------------------------------------------

class TSUN_OT_render(bpy.types.Operator):
    """Paint the current frame (or the frame range) with tsun"""
    bl_idname = "tsun.render"
    bl_label = "Render with tsun"
    animation: bpy.props.BoolProperty(name="Animation", default=False)

    _process = None
    _timer = None
    _lines = None

    def prepare(self, context):
        scene = context.scene
        frames = list(range(scene.frame_start, scene.frame_end + 1)) if self.animation else [scene.frame_current]
        output = bpy.path.abspath(scene.tsun.output)
        work = os.path.join(os.path.dirname(output) or ".", "tsun_work")
        os.makedirs(os.path.dirname(output) or ".", exist_ok=True)
        path = write_scene(context, work, frames)
        spec = "%d-%d" % (frames[0], frames[-1]) if len(frames) > 1 else str(frames[0])
        self._output, self._frames = output, frames
        return [tsun_binary(), "render", path, "-f", spec, "-o", output, "--progress", "percent"]

    def finish(self, context, code, stderr):
        s = context.scene.tsun
        if code != 0:
            s.last_message = tsun_error(stderr)
            self.report({'ERROR'}, "tsun: " + s.last_message)
            return {'CANCELLED'}
        s.last_output = frame_path(self._output, self._frames[0])
        s.last_frames = (self._frames[0], self._frames[-1])
        s.last_message = "tsun painted %d frame(s) to %s" % (len(self._frames), self._output)
        self.report({'INFO'}, s.last_message)
        return {'FINISHED'}

    def execute(self, context):
        # Blocking: what a headless Blender (blender -b) and scripts get.
        try:
            cmd = self.prepare(context)
            done = subprocess.run(cmd, capture_output=True, text=True)
        except Exception as e:  # the artist sees a message, never a traceback
            context.scene.tsun.last_message = str(e)
            self.report({'ERROR'}, "tsun: %s" % e)
            return {'CANCELLED'}
        return self.finish(context, done.returncode, done.stderr)

    def invoke(self, context, event):
        if bpy.app.background:
            return self.execute(context)
        try:
            cmd = self.prepare(context)
            self._process = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                             text=True)
        except Exception as e:
            context.scene.tsun.last_message = str(e)
            self.report({'ERROR'}, "tsun: %s" % e)
            return {'CANCELLED'}
        self._lines = queue.Queue()
        self._stderr = []
        threading.Thread(target=lambda: [self._lines.put(l) for l in self._process.stdout],
                         daemon=True).start()
        threading.Thread(target=lambda: self._stderr.extend(self._process.stderr), daemon=True).start()
        wm = context.window_manager
        wm.progress_begin(0, 100)
        self._timer = wm.event_timer_add(0.2, window=context.window)
        wm.modal_handler_add(self)
        return {'RUNNING_MODAL'}

    def modal(self, context, event):
        if event.type == 'ESC':
            self._process.terminate()
        if event.type != 'TIMER':
            return {'PASS_THROUGH'}
        wm = context.window_manager
        while not self._lines.empty():
            line = self._lines.get()
            if line.strip().endswith("% done"):
                try:
                    wm.progress_update(float(line.split("%")[0]))
                except ValueError:
                    pass
        if self._process.poll() is None:
            return {'RUNNING_MODAL'}
        wm.event_timer_remove(self._timer)
        wm.progress_end()
        return self.finish(context, self._process.returncode, "".join(self._stderr))


class TSUN_OT_build_compositor(bpy.types.Operator):
    """Load tsun's last frame into the compositor and recombine its layers, one weight each"""
    bl_idname = "tsun.build_compositor"
    bl_label = "Build tsun compositor"
    path: bpy.props.StringProperty(name="EXR", subtype='FILE_PATH', default="")

    def execute(self, context):
        try:
            s = context.scene.tsun
            frames = None if self.path else tuple(s.last_frames)
            build_compositor(context.scene, bpy.path.abspath(self.path or s.last_output), frames)
        except Exception as e:
            self.report({'ERROR'}, "tsun: %s" % e)
            return {'CANCELLED'}
        return {'FINISHED'}


def exr_header(path):
    """tsun:inkLayers, paper and ink colours, as `tsun info` prints them."""
    done = subprocess.run([tsun_binary(), "info", path], capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(tsun_error(done.stderr))
    fields = {}
    for line in done.stdout.splitlines():
        parts = line.split(None, 1)
        if len(parts) == 2 and parts[0].startswith("tsun:"):
            fields[parts[0]] = parts[1].strip().strip('"')
    if "tsun:inkLayers" not in fields:
        raise RuntimeError("%s is not a tsun frame (no tsun:inkLayers)" % path)
    colour = lambda key: [float(x) for x in fields[key].split(",")]
    return fields["tsun:inkLayers"].split(","), colour("tsun:paperColor"), colour("tsun:inkColor")


def build_compositor(scene, path, frames=None):
    """The recombination rule as nodes: ink = min(sum of weight x layer, 1), then
    RGB = paper x (1 - ink) + ink colour x ink. Weights are the "tsun weight LAYER" Value nodes;
    the colours the "tsun paper" and "tsun ink" RGB nodes (the frame's own, working space)."""
    if not path or not os.path.exists(path):
        raise RuntimeError("no tsun frame to load: render with tsun first (%s)" % (path or "none"))
    layers, paper, ink = exr_header(path)
    image = bpy.data.images.load(path, check_existing=True)
    image.reload()
    scene.use_nodes = True
    tree = scene.node_tree
    for node in [n for n in tree.nodes if n.name.startswith("tsun")]:
        tree.nodes.remove(node)
    def node(kind, name, x, y):
        n = tree.nodes.new(kind)
        n.name = n.label = name
        n.location = (x, y)
        return n
    source = node("CompositorNodeImage", "tsun frame", -900, 0)
    source.image = image
    if frames and frames[1] > frames[0]:  # an animation: the frames follow the timeline
        image.source = 'SEQUENCE'
        source.frame_start, source.frame_offset = frames[0], frames[0] - 1
        source.frame_duration = frames[1] - frames[0] + 1
    total = None
    for i, layer in enumerate(layers):
        socket = source.outputs.get(layer)
        if socket is None:
            raise RuntimeError("%s has no %s layer in Blender's reading of it" % (path, layer))
        weight = node("CompositorNodeValue", "tsun weight " + layer, -700, 300 - 120 * i)
        weight.outputs[0].default_value = 1.0
        product = node("CompositorNodeMath", "tsun scaled " + layer, -500, 300 - 120 * i)
        product.operation = 'MULTIPLY'
        tree.links.new(socket, product.inputs[0])
        tree.links.new(weight.outputs[0], product.inputs[1])
        if total is None:
            total = product
        else:
            add = node("CompositorNodeMath", "tsun sum " + layer, -300, 300 - 120 * i)
            add.operation = 'ADD'
            tree.links.new(total.outputs[0], add.inputs[0])
            tree.links.new(product.outputs[0], add.inputs[1])
            total = add
    clamp = node("CompositorNodeMath", "tsun ink", -100, 0)
    clamp.operation = 'MINIMUM'
    clamp.inputs[1].default_value = 1.0
    tree.links.new(total.outputs[0], clamp.inputs[0])
    paper_node = node("CompositorNodeRGB", "tsun paper", -100, -200)
    paper_node.outputs[0].default_value = (*paper, 1.0)
    ink_node = node("CompositorNodeRGB", "tsun ink colour", -100, -400)
    ink_node.outputs[0].default_value = (*ink, 1.0)
    mix = node("CompositorNodeMixRGB", "tsun painting", 150, 0)
    mix.blend_type = 'MIX'
    tree.links.new(clamp.outputs[0], mix.inputs[0])
    tree.links.new(paper_node.outputs[0], mix.inputs[1])
    tree.links.new(ink_node.outputs[0], mix.inputs[2])
    composite = next((n for n in tree.nodes if n.type == 'COMPOSITE'), None) or \
        tree.nodes.new("CompositorNodeComposite")
    composite.location = (400, 0)
    tree.links.new(mix.outputs[0], composite.inputs[0])
    return mix


# --- the panel and preferences ---------------------------------------------------------------

class TSUN_AP_preferences(bpy.types.AddonPreferences):
    bl_idname = ADDON
    tsun_path: bpy.props.StringProperty(name="tsun command", subtype='FILE_PATH',
                                        description="the tsun executable (empty: $TSUN_BINARY or tsun on the PATH)")

    def draw(self, context):
        self.layout.prop(self, "tsun_path")


class TSUN_PT_render(bpy.types.Panel):
    bl_label = "tsun"
    bl_space_type = 'PROPERTIES'
    bl_region_type = 'WINDOW'
    bl_context = "render"

    def draw(self, context):
        layout = self.layout
        scene = context.scene
        s = scene.tsun
        if catalogue.error():
            layout.label(text=catalogue.error(), icon='ERROR')
            layout.label(text="Set the tsun command in the add-on's preferences, then reload it.")
            return
        layout.prop(s, "terrain")
        row = layout.row()
        row.prop(s, "paper")
        row.prop(s, "brush")
        row = layout.row(align=True)
        row.prop(scene, "frame_start")
        row.prop(scene, "frame_end")
        layout.prop(s, "output")
        for style in catalogue.styles():
            group = getattr(s, "style_" + style["name"])
            box = layout.box()
            box.prop(group, "enabled", text=style["name"])
            if group.enabled:
                col = box.column(align=True)
                for p in style["params"]:
                    col.prop(group, p["name"])
        row = layout.row()
        row.operator("tsun.render", text="Render frame").animation = False
        row.operator("tsun.render", text="Render animation").animation = True
        layout.operator("tsun.build_compositor", text="Load into compositor")
        if s.last_message:
            layout.label(text=s.last_message)


def settings_class():
    notes = {
        "terrain": bpy.props.PointerProperty(type=bpy.types.Object, name="Terrain",
                                             poll=lambda self, o: o.type == 'MESH'),
        "paper": bpy.props.EnumProperty(name="Paper", items=catalogue.preset_items("papers"),
                                        default=catalogue.default_preset("papers", "hsuan")),
        "brush": bpy.props.EnumProperty(name="Brush", items=catalogue.preset_items("brushes"),
                                        default=catalogue.default_preset("brushes", "mixed")),
        "output": bpy.props.StringProperty(name="Output", subtype='FILE_PATH',
                                           default="//tsun/frame.####.exr"),
        "last_message": bpy.props.StringProperty(name="Last message"),
        "last_output": bpy.props.StringProperty(name="Last frame", subtype='FILE_PATH'),
        "last_frames": bpy.props.IntVectorProperty(name="Last frames", size=2, default=(1, 1)),
    }
    for style in catalogue.styles():
        notes["style_" + style["name"]] = bpy.props.PointerProperty(type=STYLE_GROUPS[style["name"]])
    return type("TSUN_PG_settings", (bpy.types.PropertyGroup,), {"__annotations__": notes})


STYLE_GROUPS = {}
CLASSES = [TSUN_AP_preferences, TSUN_OT_render, TSUN_OT_build_compositor, TSUN_PT_render]


def register():
    bpy.utils.register_class(TSUN_AP_preferences)
    catalogue.load(tsun_binary())
    for style in catalogue.styles():
        STYLE_GROUPS[style["name"]] = make_style_group(style)
        bpy.utils.register_class(STYLE_GROUPS[style["name"]])
    settings = settings_class()
    STYLE_GROUPS["__settings__"] = settings
    bpy.utils.register_class(settings)
    bpy.types.Scene.tsun = bpy.props.PointerProperty(type=settings)
    for cls in CLASSES[1:]:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES[1:]):
        bpy.utils.unregister_class(cls)
    del bpy.types.Scene.tsun
    for cls in reversed(list(STYLE_GROUPS.values())):
        bpy.utils.unregister_class(cls)
    STYLE_GROUPS.clear()
    bpy.utils.unregister_class(TSUN_AP_preferences)
