# Blender's sphere or cylinder projection of an OBJ, timed around the
# operator call only, for tests/bench/uv.sh. Run as
#   blender -b --factory-startup --python blender_project.py -- IN.obj OUT.obj sphere|cylinder
# Axes are imported and exported unchanged (forward Y, up Z), so the mesh's
# z is Blender's z, the pole axis of ALIGN_TO_OBJECT with an identity object
# matrix; the centre is the bounding-box centre, as meshtex-uv's default.
# Prints one line: "seconds S", the median of RUNS (default 5) calls.
import sys
import time

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
source, target, projection = args[:3]
runs = int(args[3]) if len(args) > 3 else 5
bpy.ops.object.select_all(action="SELECT")
bpy.ops.object.delete()
bpy.ops.wm.obj_import(filepath=source, forward_axis="Y", up_axis="Z")
obj = bpy.context.selected_objects[0]
bpy.context.view_layer.objects.active = obj
bpy.ops.object.mode_set(mode="EDIT")
bpy.ops.mesh.select_all(action="SELECT")
# No clipping or rescaling, so u and v stay the plain angle and height.
options = dict(direction="ALIGN_TO_OBJECT", align="POLAR_ZX", correct_aspect=False, clip_to_bounds=False,
               scale_to_bounds=False)
operator = bpy.ops.uv.sphere_project if projection == "sphere" else bpy.ops.uv.cylinder_project
times = []
for _ in range(runs):
    start = time.perf_counter()
    operator(**options)
    times.append(time.perf_counter() - start)
seconds = sorted(times)[len(times) // 2]
bpy.ops.object.mode_set(mode="OBJECT")
bpy.ops.wm.obj_export(filepath=target, forward_axis="Y", up_axis="Z", export_uv=True, export_normals=False,
                      export_materials=False)
print(f"seconds {seconds:.6f}")
