# Cycles bakes tests/bench/bake.sh's sine marble into an OBJ's UV atlas, the
# peer of meshtex-bake. Run as
#   blender -b --factory-startup --python blender_bake.py -- IN.obj OUT.exr SIZE SAMPLES THREADS [MARGIN]
# The texture is the same function as bake.sh's meshtex expression, built
# from Math nodes on the object-space position (Texture Coordinate: Object;
# the OBJ is imported with its axes unchanged and an identity transform):
#   0.5 + 0.5 sin(6x + 2 (|sin(3y + 1.7z)| + |sin(6y + 3.4z + 1)| / 2
#                        + |sin(12y + 6.8z + 2)| / 4 + |sin(24y + 13.6z + 3)| / 8))
# into an Emission shader, baked with type EMIT, SAMPLES samples per texel,
# no denoising, a MARGIN-texel extend margin (default 16, meshtex-bake's
# default --padding; 0 gives the covered texels alone), THREADS render threads, into a
# SIZE-square float image saved as EXR (linear). Prints one line,
# "seconds S": the bake operator alone.
import sys
import time

import bpy

arguments = sys.argv[sys.argv.index("--") + 1:]
source, target, size, samples, threads = arguments[:5]
size, samples, threads = int(size), int(samples), int(threads)
margin = int(arguments[5]) if len(arguments) > 5 else 16

bpy.ops.object.select_all(action="SELECT")
bpy.ops.object.delete()
bpy.ops.wm.obj_import(filepath=source, forward_axis="Y", up_axis="Z")
obj = bpy.context.selected_objects[0]
bpy.context.view_layer.objects.active = obj

material = bpy.data.materials.new("marble")
material.use_nodes = True
nodes, links = material.node_tree.nodes, material.node_tree.links
nodes.clear()
coordinates = nodes.new("ShaderNodeTexCoord")
xyz = nodes.new("ShaderNodeSeparateXYZ")
links.new(coordinates.outputs["Object"], xyz.inputs[0])
x, y, z = xyz.outputs["X"], xyz.outputs["Y"], xyz.outputs["Z"]


def math(operation, a, b=None):
    """A Math node; a and b are sockets or numbers. Returns its output socket."""
    node = nodes.new("ShaderNodeMath")
    node.operation = operation
    for socket, value in zip(node.inputs, (a, b)):
        if value is None:
            continue
        if isinstance(value, (int, float)):
            socket.default_value = value
        else:
            links.new(value, socket)
    return node.outputs[0]


def octave(k, phase):
    """|sin(3k y + 1.7k z + phase)| / k."""
    argument = math("ADD", math("ADD", math("MULTIPLY", y, 3 * k), math("MULTIPLY", z, 1.7 * k)), phase)
    return math("DIVIDE", math("ABSOLUTE", math("SINE", argument)), k)


turbulence = octave(1, 0)
for k, phase in ((2, 1), (4, 2), (8, 3)):
    turbulence = math("ADD", turbulence, octave(k, phase))
value = math("ADD", math("MULTIPLY", math("SINE", math("ADD", math("MULTIPLY", x, 6), math("MULTIPLY", turbulence, 2))),
                         0.5), 0.5)
emission = nodes.new("ShaderNodeEmission")
emission.inputs["Strength"].default_value = 1
links.new(value, emission.inputs["Color"])
output = nodes.new("ShaderNodeOutputMaterial")
links.new(emission.outputs[0], output.inputs["Surface"])
image = bpy.data.images.new("bake", size, size, float_buffer=True)
# Data, not colour: otherwise the bake is stored sRGB-encoded (measured).
image.colorspace_settings.name = "Non-Color"
texture = nodes.new("ShaderNodeTexImage")
texture.image = image
nodes.active = texture
obj.data.materials.clear()
obj.data.materials.append(material)

scene = bpy.context.scene
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = samples
scene.cycles.use_adaptive_sampling = False
scene.cycles.use_denoising = False
scene.render.threads_mode = "FIXED"
scene.render.threads = threads
scene.render.bake.margin = margin
scene.render.bake.margin_type = "EXTEND"
obj.select_set(True)
start = time.perf_counter()
bpy.ops.object.bake(type="EMIT", margin=margin, use_clear=True)
seconds = time.perf_counter() - start
image.filepath_raw = target
image.file_format = "OPEN_EXR"
image.save()
print(f"seconds {seconds:.6f}")
