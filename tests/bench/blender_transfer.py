# Cycles bakes a detailed mesh's normals or ambient occlusion into a low
# mesh's UV atlas (selected to active), the peer of meshtex-bake's transfer
# mode (meshtex-bake LOW --from HIGH, tests/bench/transfer.sh). Run as
#   blender -b --factory-startup --python blender_transfer.py -- \
#       LOW.obj HIGH.obj MAP OUT.exr SIZE SAMPLES THREADS MARGIN DISTANCE [AO_DISTANCE]
# MAP is normal (tangent space in LOW's MikkTSpace frame from its first UV
# map, swizzle +X +Y +Z: OpenGL's Y+, as meshtex writes) or ao (1 = open).
# Both OBJs are imported with their axes unchanged and an identity
# transform, HIGH selected and LOW active; rays reach DISTANCE both ways
# along LOW's interpolated normal (below). SAMPLES is Cycles' sample count:
# for normal the anti-aliasing samples per texel, for ao also the AO rays
# (Cycles shoots one AO ray per sample), which reach AO_DISTANCE (the
# world's AO distance; default 10, Blender's). Blender casts one ray per
# texel, from its centre; Cycles' first sample shades that hit and the
# others points jittered about it within the same HIGH triangle (measured:
# a crease a quarter texel from a texel's centre is not blended at 16
# samples), so samples do not anti-alias across HIGH's triangles. A texel
# whose ray misses is left out of the bake and filled by the margin like a
# gutter texel, with no sign of it in the image. No denoising, a
# MARGIN-texel extend margin, THREADS render threads, into a SIZE-square
# float image (non-colour data) saved as EXR (linear). Prints one line,
# "seconds S": the bake operator alone.
import sys
import time

import bpy

arguments = sys.argv[sys.argv.index("--") + 1:]
low_path, high_path, kind, target, size, samples, threads, margin, distance = arguments[:9]
size, samples, threads, margin, distance = int(size), int(samples), int(threads), int(margin), float(distance)
ao_distance = float(arguments[9]) if len(arguments) > 9 else 10.0
if kind not in ("normal", "ao"):
    sys.exit(f"blender_transfer.py: MAP must be normal or ao, not {kind}")

bpy.ops.object.select_all(action="SELECT")
bpy.ops.object.delete()


def import_obj(path):
    """The OBJ at path as one object (its parts joined), axes unchanged."""
    bpy.ops.object.select_all(action="DESELECT")
    bpy.ops.wm.obj_import(filepath=path, forward_axis="Y", up_axis="Z")
    parts = bpy.context.selected_objects
    bpy.context.view_layer.objects.active = parts[0]
    if len(parts) > 1:
        bpy.ops.object.join()
    mesh = bpy.context.view_layer.objects.active.data
    # The importer marks faces of an OBJ without smoothing groups flat and
    # keeps the file's normals as custom split normals; Cycles' bake then
    # casts LOW's rays along face normals. Faces are marked smooth, and since
    # Blender stores custom normals relative to each corner fan's own normal
    # (which marking faces smooth changes), the file's normals are read
    # before and set again after (without that, LOW baked from itself is a
    # median 5 degrees off its own normals).
    mesh.calc_normals_split()
    normals = [tuple(loop.normal) for loop in mesh.loops]
    mesh.polygons.foreach_set("use_smooth", [True] * len(mesh.polygons))
    mesh.normals_split_custom_set(normals)
    return bpy.context.view_layer.objects.active


low = import_obj(low_path)
high = import_obj(high_path)

material = bpy.data.materials.new("bake")
material.use_nodes = True
nodes = material.node_tree.nodes
image = bpy.data.images.new("bake", size, size, float_buffer=True)
# Data, not colour: otherwise the bake is stored sRGB-encoded (measured).
image.colorspace_settings.name = "Non-Color"
texture = nodes.new("ShaderNodeTexImage")
texture.image = image
nodes.active = texture
low.data.materials.clear()
low.data.materials.append(material)

scene = bpy.context.scene
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = samples
scene.cycles.use_adaptive_sampling = False
scene.cycles.use_denoising = False
scene.render.threads_mode = "FIXED"
scene.render.threads = threads
scene.world.light_settings.distance = ao_distance
bake = scene.render.bake
bake.margin = margin
bake.margin_type = "EXTEND"
bake.use_selected_to_active = True
bake.use_cage = False
# Blender starts each texel's ray on LOW pushed out along its interpolated
# normal by cage_extrusion, points it inward (-normal) and keeps the first
# hit (either side of HIGH's triangles) no farther than max_ray_distance from
# that start. So with extrusion D and max distance 2D the ray covers the
# segment from +D to -D along the normal, meshtex's --max-distance D reach;
# where HIGH crosses that segment twice Blender takes the outermost crossing.
bake.cage_extrusion = distance
bake.max_ray_distance = 2 * distance
bake.normal_space = "TANGENT"
bake.normal_r, bake.normal_g, bake.normal_b = "POS_X", "POS_Y", "POS_Z"
bpy.ops.object.select_all(action="DESELECT")
high.select_set(True)
low.select_set(True)
bpy.context.view_layer.objects.active = low
start = time.perf_counter()
bpy.ops.object.bake(type="NORMAL" if kind == "normal" else "AO", margin=margin, margin_type="EXTEND",
                    use_selected_to_active=True, cage_extrusion=distance, max_ray_distance=2 * distance,
                    normal_space="TANGENT", normal_r="POS_X", normal_g="POS_Y", normal_b="POS_Z", use_clear=True)
seconds = time.perf_counter() - start
image.filepath_raw = target
image.file_format = "OPEN_EXR"
image.save()
print(f"seconds {seconds:.6f}")
