#!/usr/bin/env python3
"""Writes the bad-input corpus (tests/bad-input/<reader>/...) and its list of cases, cases.txt.

Every case is a command tsun must refuse as bad input: exit status 2, one error line naming the
file (and its line where the reader knows it), nothing written, no temporary left, no crash,
within a time limit (tests/e2e/corpus_test.cpp runs them all). Inputs that would be large are
crafted headers, never big files: a PNG that declares 20000 x 20000 samples is a few hundred
bytes. Base images come from oiiotool, so run this where OpenImageIO's tools are installed:

    tests/bad-input/make_corpus.py        # rewrites the corpus and cases.txt in place

cases.txt: one case a line, tab-separated: command, input (relative to this folder), the text
the error line must contain, then any extra arguments ({corpus} is this folder). The command
render-own-outputs is render without -o, for scenes whose own output paths are the fault.
"""
import base64
import json
import os
import shutil
import struct
import subprocess
import tempfile
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
cases = []


def put(rel, data):
    path = os.path.join(HERE, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)
    return rel


def case(command, rel, mention, extra=""):
    cases.append("\t".join([command, rel, mention, extra]).rstrip("\t"))


def oiio(args, suffix):
    d = tempfile.mkdtemp()
    out = os.path.join(d, "base" + suffix)
    subprocess.run(["oiiotool"] + args + ["-o", out], check=True, capture_output=True)
    with open(out, "rb") as f:
        data = f.read()
    shutil.rmtree(d)
    return data


def png_chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))


def png(width, height, depth=16, idat=None, bad_crc=False):
    ihdr = struct.pack(">IIBBBBB", width, height, depth, 0, 0, 0, 0)
    chunk = png_chunk(b"IHDR", ihdr)
    if bad_crc:
        chunk = chunk[:-4] + b"\0\0\0\0"
    body = idat if idat is not None else zlib.compress(b"\0" * 64)
    return b"\x89PNG\r\n\x1a\n" + chunk + png_chunk(b"IDAT", body) + png_chunk(b"IEND", b"")


# ---------------------------------------------------------------- terrain: height maps
good_png = oiio(["--pattern", "checker:width=4:height=4", "16x16", "1", "-d", "uint16"], ".png")
good_tif = oiio(["--pattern", "checker:width=4:height=4", "64x64", "1", "-d", "uint16",
                 "--compression", "zip"], ".tif")
good_exr = oiio(["--pattern", "checker:width=4:height=4", "64x64", "1", "-d", "float"], ".exr")
put("scene/dem.png", good_png)

t = "terrain/"
case("render", put(t + "cut.png", good_png[: len(good_png) // 2]), "cut.png")
case("render", put(t + "junk.png", "this is not a picture\n"), "junk.png")
case("render", put(t + "tiff_named_png.png", good_tif), "tiff_named_png.png: cannot read height map: the file is not a png")
case("render", put(t + "huge_20000x20000.png", png(20000, 20000)), "terrain.max_memory_mb")
case("render", put(t + "one_pixel.png", png(1, 1, 8, zlib.compress(b"\0\0"))), "one_pixel.png: a height map needs at least 2x2")
case("render", put(t + "zero_width.png", png(0, 16)), "zero_width.png")
case("render", put(t + "bad_crc.png", png(16, 16, bad_crc=True)), "bad_crc.png")
case("render", put(t + "no_pixels.png", png(16, 16, idat=b"garbage")), "no_pixels.png")
case("render", put(t + "cut.tif", good_tif[: len(good_tif) // 3]), "cut.tif")
case("render", put(t + "junk.tif", "II*\0 not really a tiff"), "junk.tif")
case("render", put(t + "png_named_tif.tif", good_png), "png_named_tif.tif: cannot read height map: the file is not a tiff")
# A TIFF whose one strip lies past the end of the file.
tif = bytearray(b"II*\0" + struct.pack("<I", 8))
entries = [(256, 3, 1, 64), (257, 3, 1, 64), (258, 3, 1, 16), (259, 3, 1, 1), (262, 3, 1, 1),
           (273, 4, 1, 100000), (277, 3, 1, 1), (278, 3, 1, 64), (279, 4, 1, 8192)]
tif += struct.pack("<H", len(entries))
for tag, kind, count, value in entries:
    tif += struct.pack("<HHII", tag, kind, count, value)
tif += struct.pack("<I", 0)
case("render", put(t + "strip_past_end.tif", bytes(tif)), "strip_past_end.tif")
huge_tif = bytearray(tif)
struct.pack_into("<I", huge_tif, 10 + 8, 200000)  # ImageWidth
struct.pack_into("<I", huge_tif, 10 + 12 + 8, 200000)  # ImageLength
case("render", put(t + "huge_200000x200000.tif", bytes(huge_tif)), "huge_200000x200000.tif")
case("render", put(t + "junk.exr", "not an exr, not at all"), "junk.exr")
case("render", put(t + "cut.exr", good_exr[: len(good_exr) // 2]), "cut.exr")
case("render", put(t + "png_named_exr.exr", good_png), "png_named_exr.exr: cannot read height map: the file is not a openexr")
exr = bytearray(good_exr)
at = exr.find(b"dataWindow\0box2i\0") + len(b"dataWindow\0box2i\0") + 4
struct.pack_into("<iiii", exr, at, 0, 0, 99999, 99999)
case("render", put(t + "huge_window.exr", bytes(exr)), "huge_window.exr")
exr = bytearray(good_exr)
struct.pack_into("<iiii", exr, at, 10, 10, 0, 0)  # max before min
case("render", put(t + "inverted_window.exr", bytes(exr)), "inverted_window.exr")
case("render", put(t + "unknown.xyz", "1 2 3\n"), "unknown.xyz")

# ---------------------------------------------------------------- terrain: ESRI ASCII grids
HDR = "ncols 3\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 10\n"
case("render", put(t + "asc_short.asc", HDR + "1 2 3\n4 5 6\n"), "asc_short.asc:7:")
case("render", put(t + "asc_long.asc", HDR + "1 2 3\n4 5 6\n7 8 9\n10\n"), "asc_long.asc:9:1:")
case("render", put(t + "asc_word.asc", HDR + "1 2 3\n4 five 6\n7 8 9\n"), "asc_word.asc:7:3:")
case("render", put(t + "asc_nan.asc", HDR + "1 2 3\n4 nan 6\n7 8 9\n"), "asc_nan.asc:7:3:")
case("render", put(t + "asc_huge_height.asc", HDR + "1 2 3\n4 1e300 6\n7 8 9\n"), "asc_huge_height.asc:7:3:")
case("render", put(t + "asc_cellsize_1e30.asc", HDR.replace("cellsize 10", "cellsize 1e30") + "1 2 3\n4 5 6\n7 8 9\n"), "asc_cellsize_1e30.asc: cellsize")
case("render", put(t + "asc_cellsize_zero.asc", HDR.replace("cellsize 10", "cellsize 0") + "1 2 3\n4 5 6\n7 8 9\n"), "asc_cellsize_zero.asc: cellsize")
case("render", put(t + "asc_no_cellsize.asc", "ncols 3\nnrows 3\n1 2 3\n4 5 6\n7 8 9\n"), "asc_no_cellsize.asc:1:1: the header has no 'cellsize'")
case("render", put(t + "asc_unknown_key.asc", "ncols 3\nnrows 3\ncolour red\ncellsize 1\n1 2 3\n4 5 6\n7 8 9\n"), "asc_unknown_key.asc:3:1:")
case("render", put(t + "asc_fraction.asc", "ncols 2.5\nnrows 3\ncellsize 1\n1 2 3\n"), "asc_fraction.asc:1:1:")
case("render", put(t + "asc_20000x20000.asc", "ncols 20000\nnrows 20000\ncellsize 1\n1 2 3\n"), "terrain.max_memory_mb")
case("render", put(t + "asc_promises_more.asc", "ncols 2000\nnrows 2000\ncellsize 1\n1 2 3\n"), "asc_promises_more.asc:1:1: the header promises")
case("render", put(t + "asc_no_value.asc", "ncols 3\nnrows"), "asc_no_value.asc:2:")

# ---------------------------------------------------------------- terrain: meshes
case("render", put(t + "obj_nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 1\nf 1 2 3\n"), "obj_nan.obj:3:5")
case("render", put(t + "obj_inf.obj", "v 0 0 0\nv 1 0 0\nv 0 0 inf\nf 1 2 3\n"), "obj_inf.obj:3:7")
case("render", put(t + "obj_no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 0 1\n"), "obj_no_faces.obj")
case("render", put(t + "obj_zero_area.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"), "obj_zero_area.obj: every face")
case("render", put(t + "obj_empty.obj", ""), "obj_empty.obj")
case("render", put(t + "obj_bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 99\n"), "obj_bad_index.obj")
PLY = "ply\nformat ascii 1.0\nelement vertex {v}\nproperty float x\nproperty float y\nproperty float z\nelement face {f}\nproperty list uchar int vertex_indices\nend_header\n"
case("render", put(t + "ply_4e9_vertices.ply", PLY.format(v=4000000000, f=1) + "0 0 0\n"), "ply_4e9_vertices.ply: the header declares 4000000000 vertex")
case("render", put(t + "ply_4e9_faces.ply", PLY.format(v=3, f=4000000000) + "0 0 0\n1 0 0\n0 0 1\n3 0 1 2\n"), "ply_4e9_faces.ply: the header declares 4000000000 face")
case("render", put(t + "ply_binary_huge.ply", PLY.format(v=100000000, f=1).replace("ascii", "binary_little_endian") + "\0" * 24), "ply_binary_huge.ply: the header declares")
case("render", put(t + "ply_truncated.ply", PLY.format(v=3, f=1) + "0 0 0\n1 0"), "ply_truncated.ply")
case("render", put(t + "ply_no_header_end.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), "ply_no_header_end.ply")
case("render", put(t + "ply_bad_element.ply", "ply\nformat ascii 1.0\nelement vertex lots\nend_header\n"), "ply_bad_element.ply")
case("render", put(t + "off_4e9.off", "OFF\n4000000000 1 0\n"), "off_4e9.off: the header declares 4000000000 vertices")
case("render", put(t + "off_4e9_next_line.off", "OFF\n3 4000000000 0\n0 0 0\n1 0 0\n0 0 1\n"), "off_4e9_next_line.off: the header declares 4000000000 faces")
case("render", put(t + "off_truncated.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"), "off_truncated.off")
case("render", put(t + "off_bad_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 0 1\n3 0 1 7\n"), "off_bad_index.off")
case("render", put(t + "off_counts_on_first_line.off", "OFF 4 2 0\n0 0 0\n1 0 0\n0 0 1\n1 0 1\n3 0 1 2\n3 1 3 2\n"), "off_counts_on_first_line.off:1:5: bad OFF header: OpenMesh reads the vertex, face and edge counts from the line after OFF")
case("render", put(t + "off_comment_in_vertices.off", "OFF\n3 1 0\n0 0 0\n# the second vertex\n1 0 0\n0 0 1\n3 0 1 2\n"), "off_comment_in_vertices.off:4:1: '#' is not a number")
case("render", put(t + "fuzz_off_face_count_minus_110.off", "OFF\n 1 -110&\n f\n"), "fuzz_off_face_count_minus_110.off:2:1: bad OFF header")
case("render", put(t + "stl_4e9.stl", b"\0" * 80 + struct.pack("<I", 4000000000)), "stl_4e9.stl: the header declares 4000000000 triangles")
case("render", put(t + "stl_no_triangles.stl", b"\0" * 80 + struct.pack("<I", 0)), "stl_no_triangles.stl")
case("render", put(t + "stl_ascii_garbage.stl", "solid x\n facet normal what\nendsolid\n"), "stl_ascii_garbage.stl")


# Found by the fuzzers (tools/run-fuzzers.sh): a PLY header whose "element" line is mangled,
# so a property comes before any element (OpenMesh's can_u_read crashed), and a PNG whose
# chunk lengths run past the file (libpng spun past a 20 s timeout).
case("render", put(t + "fuzz_ply_property_first.ply", base64.b64decode("cGx5CmZvcm1hdCBhc2NpaSAxLjAKZWwBAGVudCB2ZXJ0ZXggMwpwcm9wZXJ0eSBmbG9hdCB4CnByb3BlcnR5IGZsb2F0IHkKcHJvcGVydHkgZmxvYXQgegplbGVtZW50IGZhY2UgMQpwcm9wZXJ0eSBsaXN0IHVjaGFyIGludCB2ZXJ0ZXhfaW5kaWNlcwplbmRfaGVhZGVyCjAgMCAwCjEgMA==")), "fuzz_ply_property_first.ply:3:1: bad PLY header")
case("render", put(t + "fuzz_off_negative_count.off", base64.b64decode("T0ZGCjMtMSAwCjAgMCAwCjEgMCAwCg==")), "fuzz_off_negative_count.off:2:1: bad OFF header")
# Found by tsun_fuzz_mesh: a control character glued the magic to four billion vertices.
case("render", put(t + "fuzz_off_control_char_magic.off", base64.b64decode("T0ZGFDQwMDAwMDAwMDAgMSAwCg==")), "fuzz_off_control_char_magic.off:1:1: bad OFF header")
# Found by tsun_fuzz_mesh: OpenMesh reads a PLY version other than 1.0 for ever.
case("render", put(t + "fuzz_ply_bad_version.ply", base64.b64decode("cGx5CmZvcm1hdCBhc2NpaSAmLjAKZWxlbWVudCB2ZXJ0ZXggMwpwcm9wZXJ0eSBmbG9hdCB4CnByb3BlcnR5IGZsb2F0IHkKcHJvcGVydHkgZmxvYXQgegplbGVtZW50IGZhY2UgMQpwcm9wZXJ0eSBsaXN0IHVjaGFyIGludCB2ZXJ0ZXhfaW5kaWMqcwplbmRfaGVhZGVyCjAgMCAwCjEgMA==")), "fuzz_ply_bad_version.ply:2:1: bad PLY header")
# Found by tsun_fuzz_mesh: OpenMesh asserts on a face corner without its vertex.
case("render", put(t + "fuzz_obj_corner_without_vertex.obj", base64.b64decode("diMvIHYyCjAwICAgMCAwCmYgLzEyIDMKCg==")), "fuzz_obj_corner_without_vertex.obj:3:3: face corner")
case("render", put(t + "fuzz_obj_indented_corner.obj", base64.b64decode("diMvIHYxCjBGCjEgMTAKIGYgLzEyIDMKCg==")), "fuzz_obj_indented_corner.obj:4:4: face corner")
case("render", put(t + "fuzz_obj_corner_in_comment.obj", base64.b64decode("IAogZiAKMEYKMSAxMAogZiAKMEYKMSAxMAogZiAjIGYgLzEKCg==")), "fuzz_obj_corner_in_comment.obj:8:8: '/1' in the face line")
case("render", put(t + "fuzz_off_ends_before_its_vertices.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"), "fuzz_off_ends_before_its_vertices.off: the OFF file ends before")
case("render", put(t + "fuzz_off_vertical_tab_after_magic.off", "OFF\x0b0  0\n"), "fuzz_off_vertical_tab_after_magic.off:1:1: bad OFF header")
case("render", put(t + "fuzz_off_no_edge_count.off", "OFF\n0 0\n"), "fuzz_off_no_edge_count.off:2:1: bad OFF header")
case("render", put(t + "fuzz_off_no_vertices_no_faces.off", "OFF\n0 0 00 0"), "fuzz_off_no_vertices_no_faces.off: bad OFF header: 0 faces on 0 vertices")
case("render", put("scene/fuzz_preset_name_too_long.yaml", "terrain: {source: dem.png}\npaper: {preset: " + "x" * 300 + "}\n"), "fuzz_preset_name_too_long.yaml:2:17: no paper preset")
# Found by tsun_fuzz_mesh: a face's corner count too large for OpenMesh's unsigned int fails
# its stream, and the failed reads of four billion corners took 17 GB and 47 s.
case("render", put(t + "fuzz_off_face_corner_count_overflows.off", "OFF\n3 1 0 0 0\n1 0 0\n0440\n0 0 0\n1 0 0\n044444444444 0 1\n3 0 1 7\n"), "fuzz_off_face_corner_count_overflows.off:7:1: face 1 has '044444444444' corners")
# Found by tsun_fuzz_mesh: OpenMesh reads a property of an unknown type for ever.
case("render", put(t + "fuzz_ply_unknown_type.ply", base64.b64decode("cGx5CmZvcm1hdCBhc2NpaSAxLjAKZWxlbWVudCB2ZXJ0ZXggMwpwcm9wZXJ0eSBmbG9hdCB4CnByb3BlcnR5IGZjb2FlbGVtZW4/cGVydHn/cwplbmRfaGVhZGVyCjUgMCAwCjEgMCAwCjAgMCAxCjMgMCAxIDIK")), "fuzz_ply_unknown_type.ply:5:1: bad PLY header")
# Found by tsun_fuzz_mesh: OpenMesh sizes a face from past the end when there are no vertices.
case("render", put(t + "fuzz_off_faces_without_vertices.off", "OFF\n0 1 0\n3 0 0 0\n"), "fuzz_off_faces_without_vertices.off: bad OFF header: 1 faces on 0 vertices")
case("render", put(t + "ply_negative_count.ply", PLY.format(v=3, f=-1) + "0 0 0\n1 0 0\n0 0 1\n"), "ply_negative_count.ply:7:1: bad PLY header")
case("render", put(t + "fuzz_png_chunk_past_end.png", base64.b64decode("iVBORw0KGgoAAAANSUhEUgAAABAAAAAQEAAAAABqCHz+AAAACW9GRnMAAAAAAAAAAADaKnRpZmYAbHRFWHQpRXhpZjpJbWFnZUhpc3RvcnkAb2lpb3Rvb2wgLS1wYXR0ZXJuIGNoZWNrZXI6d2lkdGg9ODpoZWlnaHQ9NCAxNngxNiAxIC1kIHVpbnQxNiAtbyAvdG1wcC83dG1fcnlxaTI3L2Jhc2UucG5nbEu2HAAAAHl0RVh0U28=")), "fuzz_png_chunk_past_end.png: cannot read height map: PNG chunk")

# ---------------------------------------------------------------- terrain: glTF and GLB
def f32(values):
    return struct.pack("<%df" % len(values), *values)


def gltf(accessors, views, data, nodes=None, meshes=None, extra=None):
    g = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
         "nodes": nodes if nodes is not None else [{"mesh": 0}],
         "meshes": meshes if meshes is not None else [{"primitives": [{"attributes": {"POSITION": 0}}]}],
         "accessors": accessors, "bufferViews": views,
         "buffers": [{"byteLength": len(data),
                      "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}]}
    g.update(extra or {})
    return json.dumps(g)


TRI = f32([0, 0, 0, 1, 0, 0, 0, 0, 1])
POS = {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}
VIEW = {"buffer": 0, "byteOffset": 0, "byteLength": 36}
case("render", put(t + "gltf_count_past_buffer.gltf", gltf([dict(POS, count=1000000)], [VIEW], TRI)), "gltf_count_past_buffer.gltf: accessor 0")
case("render", put(t + "gltf_count_overflows.gltf", gltf([dict(POS, count=4611686018427387904)], [VIEW], TRI)), "gltf_count_overflows.gltf")
case("render", put(t + "gltf_offset_past_buffer.gltf", gltf([dict(POS, byteOffset=30)], [VIEW], TRI)), "gltf_offset_past_buffer.gltf: accessor 0")
case("render", put(t + "gltf_view_past_buffer.gltf", gltf([POS], [dict(VIEW, byteOffset=20)], TRI)), "gltf_view_past_buffer.gltf")
case("render", put(t + "gltf_stride_too_small.gltf", gltf([POS], [dict(VIEW, byteStride=4)], TRI)), "gltf_stride_too_small.gltf: accessor 0")
case("render", put(t + "gltf_no_buffer_view.gltf", gltf([{"componentType": 5126, "count": 3, "type": "VEC3"}], [VIEW], TRI)), "gltf_no_buffer_view.gltf: accessor 0")
case("render", put(t + "gltf_buffer_view_7.gltf", gltf([dict(POS, bufferView=7)], [VIEW], TRI)), "gltf_buffer_view_7.gltf: accessor 0")
case("render", put(t + "gltf_own_child.gltf", gltf([POS], [VIEW], TRI, nodes=[{"mesh": 0, "children": [0]}])), "gltf_own_child.gltf: node 0 is reached twice")
case("render", put(t + "gltf_cycle.gltf", gltf([POS], [VIEW], TRI, nodes=[{"mesh": 0, "children": [1]}, {"children": [0]}])), "gltf_cycle.gltf: node 0 is reached twice")
case("render", put(t + "gltf_child_out_of_range.gltf", gltf([POS], [VIEW], TRI, nodes=[{"mesh": 0, "children": [99]}])), "gltf_child_out_of_range.gltf: node 99 does not exist")
case("render", put(t + "gltf_index_past_vertices.gltf", gltf([POS, {"bufferView": 1, "componentType": 5125, "count": 3, "type": "SCALAR"}], [VIEW, {"buffer": 0, "byteOffset": 36, "byteLength": 12}], TRI + struct.pack("<3I", 0, 1, 9), meshes=[{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}])), "gltf_index_past_vertices.gltf: mesh 0: index 9")
case("render", put(t + "gltf_nan_vertex.gltf", gltf([POS], [VIEW], f32([0, 0, 0, float("nan"), 0, 0, 0, 0, 1]))), "gltf_nan_vertex.gltf: accessor 0 holds a non-finite number")
case("render", put(t + "gltf_not_json.gltf", "{ this is not json"), "gltf_not_json.gltf: cannot read the glTF file")
case("render", put(t + "gltf_no_meshes.gltf", json.dumps({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{}]})), "gltf_no_meshes.gltf: the glTF file has no triangle meshes")
glb_json = gltf([POS], [VIEW], TRI).encode()
glb_json += b" " * (-len(glb_json) % 4)
glb = b"glTF" + struct.pack("<II", 2, 12 + 8 + len(glb_json)) + struct.pack("<I", len(glb_json)) + b"JSON" + glb_json
case("render", put(t + "glb_truncated.glb", glb[: len(glb) // 2]), "glb_truncated.glb")
case("render", put(t + "glb_bad_magic.glb", b"glTX" + glb[4:]), "glb_bad_magic.glb")
case("render", put(t + "glb_chunk_length_huge.glb", glb[:12] + struct.pack("<I", 0x7FFFFFF0) + glb[16:]), "glb_chunk_length_huge.glb")

# ---------------------------------------------------------------- scene files
s = "scene/"
SCENE = "terrain: {source: dem.png}\n"
case("render", put(s + "unknown_key.yaml", SCENE + "rendr: {width: 10}\n"), "unknown_key.yaml:2:1: unknown key 'rendr'")
case("render", put(s + "wrong_type.yaml", SCENE + "render:\n  width: [1, 2]\n"), "wrong_type.yaml:3:10:")
case("render", put(s + "zero_width.yaml", SCENE + "render:\n  width: 0\n"), "zero_width.yaml:3:10:")
case("render", put(s + "nan_width.yaml", SCENE + "render:\n  width: .nan\n"), "nan_width.yaml:3:10:")
case("render", put(s + "huge_frame_buffer.yaml", SCENE + "render: {width: 65536, height: 65536}\n"), "render.max_memory_mb")
case("render", put(s + "cryptomatte_lossy.yaml", SCENE + "output:\n  cryptomatte: [stroke]\n  compression: b44\n"), "cryptomatte_lossy.yaml:4:16: output.compression 'b44' is lossy")
case("render", put(s + "cryptomatte_unknown.yaml", SCENE + "output: {cryptomatte: [style, object]}\n"), "cryptomatte_unknown.yaml:2:31:")
case("render", put(s + "cryptomatte_twice.yaml", SCENE + "output: {cryptomatte: [style, style]}\n"), "cryptomatte_twice.yaml:2:31: output.cryptomatte lists 'style' twice")
case("render", put(s + "frames_backwards.yaml", SCENE + "render:\n  frames: 24-1\n"), "frames_backwards.yaml:3:11:")
case("render", put(s + "frames_billion.yaml", SCENE + "render:\n  frames: 1-999999999\n"), "frames_billion.yaml:3:11:")
case("render", put(s + "non_scalar_key.yaml", SCENE + "{[1, 2]: 3}: 4\n"), "non_scalar_key.yaml:2:1: a key must be a plain name")
case("render", put(s + "list_key.yaml", SCENE + "render:\n  [width]: 3\n"), "list_key.yaml:3:3: a key must be a plain name")
case("render", put(s + "a_list.yaml", "- terrain\n- camera\n"), "a_list.yaml:1:1: a scene file must be a map")
case("render", put(s + "empty.yaml", ""), "empty.yaml: the scene file is empty")
case("render", put(s + "unclosed.yaml", "terrain: [dem.png\n"), "unclosed.yaml:")
case("render", put(s + "bad_indent.yaml", "terrain:\n  source: dem.png\n   cell_size: 3\n"), "bad_indent.yaml:3:")
deep = "terrain: {source: dem.png}\nseed: " + "[" * 20000 + "]" * 20000 + "\n"
case("render", put(s + "deep_nesting.yaml", deep), "deep_nesting.yaml")
bomb = "a: &a [x, x, x, x, x, x, x, x, x, x]\n"
prev = "a"
for level in "bcdefghi":
    bomb += "%s: &%s [%s]\n" % (level, level, ", ".join(["*" + prev] * 10))
    prev = level
case("render", put(s + "alias_bomb.yaml", SCENE + bomb), "alias_bomb.yaml: more than 1000000 YAML nodes")
# An alias inside its own anchor makes a cycle; a thousand of them in one list once queued a
# thousand nodes for each one looked at (the text fuzzer's timeout, grown from ten to a thousand).
cycle = "h: &h [%s]\n" % ", ".join(["*h"] * 1000)
case("render", put(s + "alias_cycle.yaml", SCENE + cycle), "alias_cycle.yaml: more than 1000000 YAML nodes")
case("render", put(s + "no_terrain.yaml", "render: {width: 10}\n"), "no_terrain.yaml:1:1: the scene has no terrain")
case("render", put(s + "missing_terrain.yaml", "terrain: {source: gone.png}\n"), "gone.png")
case("render", put(s + "terrain_is_folder.yaml", "terrain: {source: ../terrain}\n"), "no terrain reader")
case("render", put(s + "negative_cell.yaml", SCENE.replace("}", ", cell_size: -3}")), "negative_cell.yaml:1:")
case("render", put(s + "unknown_style.yaml", SCENE + "styles: [{style: hemp}]\n"), "unknown_style.yaml:2:")
case("render", put(s + "bad_style_param.yaml", SCENE + "styles: [{style: outline, widht: 3}]\n"), "bad_style_param.yaml:2:")
case("render", put(s + "camera_key_no_position.yaml", SCENE + "camera:\n  keys: [{frame: 1}]\n"), "camera_key_no_position.yaml:3:")
case("render", put(s + "camera_fov_zero.yaml", SCENE + "camera:\n  keys: [{frame: 1, position: [0, 10, 0], look_at: [5, 0, 5], fov: 0}]\n"), "camera_fov_zero.yaml:3:")
case("render-own-outputs", put(s + "output_not_exr.yaml", SCENE + "output: {path: out.png}\n"), "must end in .exr")
case("render-own-outputs", put(s + "padding_2e9.yaml", SCENE + "output: {path: f.$F2000000000.exr}\n"), "padded to more than 32 digits")
case("render", put(s + "paper_unknown.yaml", SCENE + "paper: {preset: papyrus}\n"), "papyrus")
case("render", put(s + "brush_preset_file_bad.yaml", SCENE + "brush: {preset: bad_brush.yaml}\n"), "bad_brush.yaml")
put(s + "bad_brush.yaml", "wetness: [not, a, number]\n")
# Found by the text fuzzer: a brush that is a scalar was indexed as a map (yaml-cpp's exception,
# status 1).
case("render", put(s + "brush_scalar.yaml", SCENE + "brush: just_a_word\n"), "brush_scalar.yaml:2:8: brush must be a map")
case("render", put(s + "mask_missing.yaml", SCENE + "styles: [{style: hemp_fiber, mask: nothing.png}]\n"), "nothing.png")
put(s + "junk_mask.png", "not a png\n")
case("render", put(s + "mask_junk.yaml", SCENE + "styles: [{style: hemp_fiber, mask: junk_mask.png}]\n"), "junk_mask.png: cannot read the mask")
put(s + "tiff_mask.png", good_tif)
case("render", put(s + "mask_tiff_named_png.yaml", SCENE + "styles: [{style: hemp_fiber, mask: tiff_mask.png}]\n"), "tiff_mask.png: cannot read the mask: the file is not a png")
case("render", put(s + "huge_set_index.yaml", SCENE + "styles: [{style: outline}]\n"), "99999999999999999999", "--set styles.99999999999999999999.width=1")
case("render", put(s + "set_not_yaml.yaml", SCENE), "--set render.width", "--set render.width=[1,")
case("render", put(s + "set_non_scalar_key.yaml", SCENE), "a key must be a plain name", "--set 'render={[1]: 2}'")

# ---------------------------------------------------------------- camera files
c = "camera/"
CAM = "terrain: {source: ../scene/dem.png}\ncamera: {file: %s}\n"
for name, text, mention in [
        ("chan_frame_1e300", "1e300 0 50 60 -20 0 0 40\n", "chan_frame_1e300.chan:1:1:"),
        ("chan_frame_2e9", "2000000000.0 0 50 60 -20 0 0 40\n", "chan_frame_2e9.chan:1:1:"),
        ("chan_columns", "1 0 50 60\n", "chan_columns.chan:1:1:"),
        ("chan_fov_zero", "1 0 50 60 -20 0 0 0\n", "chan_fov_zero.chan:1:"),
        ("chan_word", "1 0 fifty 60 -20 0 0 40\n", "chan_word.chan:1:5:"),
        ("chan_inf", "1 0 inf 60 -20 0 0 40\n", "chan_inf.chan:1:5:"),
        ("chan_empty", "# nothing\n", "chan_empty.chan: the camera file has no frames"),
        ("chan_twice", "1 0 50 60 -20 0 0 40\n1 0 50 60 -20 0 0 40\n", "chan_twice.chan:2:1:"),
        ("chan_fraction", "1.5 0 50 60 -20 0 0 40\n", "chan_fraction.chan:1:1:")]:
    put(c + name + ".chan", text)
    case("render", put(c + name + ".yaml", CAM % (name + ".chan")), mention)


def camera_gltf(times, values, yfov=0.8):
    data = f32(times) + f32(values)
    g = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
         "nodes": [{"camera": 0}],
         "cameras": [{"type": "perspective", "perspective": {"yfov": yfov, "znear": 0.1}}],
         "animations": [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
                         "samplers": [{"input": 0, "output": 1}]}],
         "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(times), "type": "SCALAR"},
                       {"bufferView": 1, "componentType": 5126, "count": len(values) // 3, "type": "VEC3"}],
         "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 4 * len(times)},
                         {"buffer": 0, "byteOffset": 4 * len(times), "byteLength": 4 * len(values)}],
         "buffers": [{"byteLength": len(data),
                      "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}]}
    return json.dumps(g)


for name, text, mention in [
        ("gltf_short_output", camera_gltf([0, 1, 2], [0, 50, 0]), "gltf_short_output.gltf: animation"),
        ("gltf_time_1e30", camera_gltf([0, 1e30], [0, 50, 0, 1, 50, 0]), "gltf_time_1e30.gltf: animation"),
        ("gltf_time_backwards", camera_gltf([1, 0], [0, 50, 0, 1, 50, 0]), "gltf_time_backwards.gltf: animation"),
        ("gltf_yfov_zero", camera_gltf([0], [0, 50, 0], 0), "gltf_yfov_zero.gltf: the camera's yfov"),
        ("gltf_yfov_4", camera_gltf([0], [0, 50, 0], 4.0), "gltf_yfov_4.gltf: the camera's yfov"),
        ("gltf_no_camera", json.dumps({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{}]}), "gltf_no_camera.gltf: the glTF file has no perspective camera")]:
    put(c + name + ".gltf", text)
    case("render", put(c + name + ".yaml", CAM % (name + ".gltf")), mention)

# ---------------------------------------------------------------- surface caches
case("info", put("cache/junk.tsurf", "not a cache at all, just words\n"), "junk.tsurf: not a usable surface cache")
case("info", put("cache/short.tsurf", b"TSUNSURF" + b"\1\0\0\0"), "short.tsurf: not a usable surface cache")
# Format 3's header (88 bytes): magic, version, lod levels, key, faces, vertices, ring entries,
# skipped faces, AVG(S), smoothing passes, max_segments, the lod grid (3 floats), padding.
case("info", put("cache/huge_counts.tsurf", b"TSUNSURF" + struct.pack("<II", 3, 0) + struct.pack("<QQQQQ", 1, 1 << 40, 1 << 40, 0, 0) + struct.pack("<dii", 1.0, 1, 400) + b"\0" * 16), "huge_counts.tsurf: not a usable surface cache: its header promises more than any terrain holds")

# ---------------------------------------------------------------- strokes files
k = "strokes/"
case("stroke", put(k + "sheet_16384_100_layers.yaml", "paper: {width: 16384, height: 16384}\nlayers: [%s]\nstrokes:\n  - {points: [[1, 2], [30, 4]], layer: l0}\n" % ", ".join("l%d" % i for i in range(100))), "sheet_16384_100_layers.yaml:1:8:")
case("stroke", put(k + "brush_work.yaml", "brush: {bristles_per_radius: 64, dry_out: 255}\nstrokes:\n  - {points: [[0, 0], [1000000, 0], [1000000, 1000000]], a: 50, b: 90}\n"), "brush_work.yaml:3:5:")
case("stroke", put(k + "one_point.yaml", "strokes:\n  - points: [[1, 2]]\n"), "one_point.yaml:2:13:")
case("stroke", put(k + "non_scalar_key.yaml", "strokes:\n  - {[points]: 1}\n"), "non_scalar_key.yaml:2:6:")
case("stroke", put(k + "no_layer.yaml", "strokes:\n  - points: [[1, 2], [30, 4]]\n    layer: sky\n"), "no_layer.yaml:3:12:")
case("stroke", put(k + "negative_axis.yaml", "strokes:\n  - points: [[1, 2], [30, 4]]\n    b: -3\n"), "negative_axis.yaml:3:8:")
case("stroke", put(k + "same_id.yaml", "strokes:\n  - {id: 3, points: [[1, 2], [30, 4]]}\n  - {id: 3, points: [[1, 2], [30, 4]]}\n"), "same_id.yaml:3:")
case("stroke", put(k + "not_yaml.yaml", "strokes: [[[\n"), "not_yaml.yaml:")
case("stroke", put(k + "huge_point.yaml", "strokes:\n  - points: [[1, 2], [1e300, 4]]\n"), "huge_point.yaml:2:")

# ---------------------------------------------------------------- painting files (paint2d)
p = "painting/"
put(p + "rock.png", oiio(["--pattern", "checker:width=16:height=16", "128x96", "3", "-d", "uint8"], ".png"))
REGION = ("  - style: hemp_fiber\n    contour: [[10, 10], [110, 10], [110, 80], [10, 80], [10, 10]]\n"
          "    corners: {lu: [10, 10], ru: [110, 10], rd: [110, 80], ld: [10, 80]}\n")
case("paint2d", put(p + "radii_1000.yaml", "picture: rock.png\nregions:\n" + REGION + "    exclusive_radius: 0.5\n    exclusive_radius_lit: 1000\n"), "radii_1000.yaml:3:5:")
case("paint2d", put(p + "picture_missing.yaml", "picture: nowhere.png\nregions:\n" + REGION), "picture_missing.yaml:1:10: no such picture")
put(p + "junk.png", "not a picture\n")
case("paint2d", put(p + "picture_junk.yaml", "picture: junk.png\nregions:\n" + REGION), "junk.png: cannot read the picture")
put(p + "png_named_jpg.jpg", good_png)
case("paint2d", put(p + "picture_png_named_jpg.yaml", "picture: png_named_jpg.jpg\nregions:\n" + REGION), "png_named_jpg.jpg: cannot read the picture: the file is not a jpeg")
put(p + "tiny.png", oiio(["--pattern", "constant:color=0.5", "4x4", "3", "-d", "uint8"], ".png"))
case("paint2d", put(p + "picture_tiny.yaml", "picture: tiny.png\nregions:\n" + REGION), "tiny.png: the picture is 4 x 4")
case("paint2d", put(p + "contour_open.yaml", "picture: rock.png\nregions:\n" + REGION.replace("[10, 80], [10, 10]]", "[10, 80], [12, 12]]")), "contour_open.yaml:4:")
case("paint2d", put(p + "contour_crossing.yaml", "picture: rock.png\nregions:\n" + REGION.replace("[[10, 10], [110, 10], [110, 80], [10, 80], [10, 10]]", "[[10, 10], [110, 80], [110, 10], [10, 80], [10, 10]]")), "contour_crossing.yaml:4:")
case("paint2d", put(p + "corner_outside.yaml", "picture: rock.png\nregions:\n" + REGION.replace("rd: [110, 80]", "rd: [900, 80]")), "corner_outside.yaml:5:")
case("paint2d", put(p + "no_regions.yaml", "picture: rock.png\n"), "no_regions.yaml:1:1:")
case("paint2d", put(p + "non_scalar_key.yaml", "picture: rock.png\n[regions]: []\n"), "non_scalar_key.yaml:2:1:")

# ---------------------------------------------------------------- plugins
put("plugins/junk/junk.so", "not a shared library\n")
case("render", put("plugins/uses_junk_style.yaml", "terrain: {source: ../scene/dem.png}\nstyles: [{style: junk_style}]\n"), "uses_junk_style.yaml:2:", "--plugin-path {corpus}/plugins/junk")
case("render", "plugins/uses_junk_style.yaml", "plugin folder does not exist", "--plugin-path {corpus}/plugins/no_such_folder")

with open(os.path.join(HERE, "cases.txt"), "w") as f:
    f.write("# Written by make_corpus.py: command, input, what the error line says, extra arguments.\n")
    f.write("\n".join(cases) + "\n")
print("%d cases" % len(cases))
