# Blender's Smart UV Project of an OBJ, timed around the operator call only,
# for tests/bench/atlas.sh. Run as
#   blender -b --factory-startup --python blender_smart_uv.py -- IN.obj OUT.obj PADDING RESOLUTION
# Defaults otherwise (angle limit 66 degrees, no area weight, aspect
# corrected, no scale to bounds); the island margin is PADDING texels of a
# RESOLUTION-texel atlas as an exact fraction of the UV square
# (margin_method FRACTION), the meaning meshtex-atlas gives --padding.
# Axes are imported and exported unchanged (forward Y, up Z). Prints one
# line: "seconds S".
import math
import sys
import time

import bpy

source, target, padding, resolution = sys.argv[sys.argv.index("--") + 1:][:4]
bpy.ops.object.select_all(action="SELECT")
bpy.ops.object.delete()
bpy.ops.wm.obj_import(filepath=source, forward_axis="Y", up_axis="Z")
obj = bpy.context.selected_objects[0]
bpy.context.view_layer.objects.active = obj
bpy.ops.object.mode_set(mode="EDIT")
bpy.ops.mesh.select_all(action="SELECT")
start = time.perf_counter()
bpy.ops.uv.smart_project(angle_limit=math.radians(66), margin_method="FRACTION",
                         island_margin=float(padding) / float(resolution))
seconds = time.perf_counter() - start
bpy.ops.object.mode_set(mode="OBJECT")
bpy.ops.wm.obj_export(filepath=target, forward_axis="Y", up_axis="Z", export_uv=True, export_normals=False,
                      export_materials=False)
print(f"seconds {seconds:.6f}")
