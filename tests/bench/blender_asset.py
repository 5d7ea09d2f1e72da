# What Blender makes of a finished asset, for tests/bench/interop_blender.sh.
# Run as
#   blender -b --factory-startup --python blender_asset.py -- IN.glb|IN.gltf|IN.obj
# Prints one JSON line: the mesh objects' polygons and UV layers, and for
# every material which Principled BSDF inputs an image texture reaches
# (directly, or through a Normal Map node for "Normal"), with the image's
# size as Blender decoded it (0 x 0: the image did not load) and the UV
# layer the texture samples (the UV Map node's, or "" for the default).
import json
import os
import sys

import bpy

try:   # Blender 3.4's glTF importer uses numpy.bool, gone since NumPy 1.24 (Debian 12 has 1.24.2)
    import numpy
    if "bool" not in numpy.__dict__:
        numpy.bool = bool
except ImportError:
    pass   # the glTF importer then fails to load: Debian's python3-numpy is needed


def import_file(path):
    ext = os.path.splitext(path)[1].lower()
    if ext in (".glb", ".gltf"):
        bpy.ops.import_scene.gltf(filepath=path)
    elif ext == ".obj":
        if hasattr(bpy.ops.wm, "obj_import"):
            bpy.ops.wm.obj_import(filepath=path)
        else:
            bpy.ops.import_scene.obj(filepath=path)
    else:
        raise SystemExit(f"not an asset: {path}")


def image_behind(socket, seen=None):
    """The Image Texture node feeding `socket`, through any chain of nodes."""
    seen = seen or set()
    for link in socket.links:
        node = link.from_node
        if node.name in seen:
            continue
        seen.add(node.name)
        if node.type == "TEX_IMAGE":
            return node
        for inp in node.inputs:
            found = image_behind(inp, seen)
            if found:
                return found
    return None


def uv_layer_of(texture):
    vector = texture.inputs.get("Vector")
    if vector is None or not vector.links:
        return ""
    node = vector.links[0].from_node
    while node.type != "UVMAP" and node.inputs and node.inputs[0].links:
        node = node.inputs[0].links[0].from_node   # a mapping node (KHR_texture_transform) between
    return node.uv_map if node.type == "UVMAP" else ""


def material_report(material):
    out = {}
    if not material.use_nodes:
        return out
    for node in material.node_tree.nodes:
        if node.type != "BSDF_PRINCIPLED":
            continue
        for name in ("Base Color", "Normal", "Roughness", "Metallic", "Emission", "Alpha"):
            socket = node.inputs.get(name)
            texture = image_behind(socket) if socket else None
            if texture and texture.image:
                out[name] = {"image": texture.image.name, "size": list(texture.image.size),
                             "colorspace": texture.image.colorspace_settings.name, "uv": uv_layer_of(texture)}
    # glTF occlusion goes to the importer's "glTF Settings" / "glTF Material Output" group.
    for node in material.node_tree.nodes:
        if node.type == "GROUP" and node.node_tree and node.node_tree.name.startswith("glTF"):
            socket = node.inputs.get("Occlusion")
            texture = image_behind(socket) if socket else None
            if texture and texture.image:
                out["Occlusion"] = {"image": texture.image.name, "size": list(texture.image.size),
                                    "colorspace": texture.image.colorspace_settings.name, "uv": uv_layer_of(texture)}
    return out


args = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.object.select_all(action="SELECT")
bpy.ops.object.delete()
import_file(args[0])
meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
report = {
    "polygons": sum(len(o.data.polygons) for o in meshes),
    "uv_layers": sorted({layer.name for o in meshes for layer in o.data.uv_layers}),
    "materials": {m.name: material_report(m) for o in meshes for m in o.data.materials if m},
}
print("ASSET " + json.dumps(report, sort_keys=True))
