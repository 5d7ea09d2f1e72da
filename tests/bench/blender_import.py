# What Blender makes of a mesh file, for tests/bench/interop_blender.sh. Run as
#   blender -b --factory-startup --python blender_import.py -- IN.ply|IN.obj|IN.stl OUT.obj
# Prints one line, "vertices V polygons F uv_layers N", and writes OUT.obj
# with one v (and vt, from the active UV layer) per loop, polygons in
# Blender's order, for a corner-by-corner comparison with what meshtex
# wrote. Works with the Python importers of Blender up to 3.5 and the C++
# ones (wm.*_import) of later versions; axes are kept as in the file.
import os
import sys

import bpy


def import_file(path):
    ext = os.path.splitext(path)[1].lower()
    # (newer operator, its arguments), (older operator, its arguments)
    choices = {
        ".ply": [("wm.ply_import", dict(forward_axis="Y", up_axis="Z")), ("import_mesh.ply", {})],
        ".obj": [("wm.obj_import", dict(forward_axis="Y", up_axis="Z")),
                 ("import_scene.obj", dict(axis_forward="Y", axis_up="Z", split_mode="OFF"))],
        ".stl": [("wm.stl_import", dict(forward_axis="Y", up_axis="Z")),
                 ("import_mesh.stl", dict(axis_forward="Y", axis_up="Z"))],
    }[ext]
    for name, options in choices:
        module, operator = name.split(".")
        try:
            getattr(getattr(bpy.ops, module), operator)(filepath=path, **options)
            return
        except (AttributeError, TypeError):
            continue   # not in this Blender version
    raise SystemExit(f"no importer for {path}")


args = sys.argv[sys.argv.index("--") + 1:]
source, target = args[:2]
bpy.ops.object.select_all(action="SELECT")
bpy.ops.object.delete()
import_file(source)
obj = bpy.context.selected_objects[0]
mesh = obj.data
uv = mesh.uv_layers.active
print(f"vertices {len(mesh.vertices)} polygons {len(mesh.polygons)} uv_layers {len(mesh.uv_layers)}")
with open(target, "w") as out:
    n = 0
    for polygon in mesh.polygons:
        corners = []
        for loop in polygon.loop_indices:
            n += 1
            p = obj.matrix_world @ mesh.vertices[mesh.loops[loop].vertex_index].co
            out.write(f"v {p.x!r} {p.y!r} {p.z!r}\n")
            if uv:
                t = uv.data[loop].uv
                out.write(f"vt {t.x!r} {t.y!r}\n")
            corners.append(f"{n}/{n}" if uv else f"{n}")
        out.write("f " + " ".join(corners) + "\n")
