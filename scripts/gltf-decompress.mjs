// An independent reader of the EXT_meshopt_compression + KHR_mesh_quantization
// files meshtex-convert --meshopt writes: glTF-Transform (npm @gltf-transform/*)
// with the meshoptimizer npm package's MeshoptDecoder, installed into .oracle/
// by scripts/install-deps. It reads IN (GLB or glTF), decodes the compressed
// buffer views, turns the quantised attributes into float ones and bakes each
// mesh node's world transform into its vertices (where KHR_mesh_quantization
// puts the position grid's offset and step), so that OUT is a plain glTF/GLB
// with no extension that any reader understands, with identity nodes.
// It prints one JSON line to standard output: the extensions IN used, the
// decoded vertex and index counts per primitive and in total, and the counts
// of distinct decoded POSITION, NORMAL and TEXCOORD_0 values over all
// primitives (what a reader that welds equal values, as meshtex's does, gets).
// Exit 0 on success; 1 with a message "gltf-decompress: error: IN: ..." on
// standard error when IN cannot be read or decoded (a corrupted compressed
// stream, a required extension glTF-Transform lacks, a truncated file).
// Usage: node scripts/gltf-decompress.mjs ORACLE_DIR IN OUT
import { createRequire } from 'node:module';
import path from 'node:path';

const [oracle, input, output] = process.argv.slice(2);
if (!output) {
    console.error('usage: node scripts/gltf-decompress.mjs ORACLE_DIR IN OUT');
    process.exit(2);
}
// The CommonJS builds throughout, resolved in ORACLE_DIR/node_modules, so
// that core, extensions and functions share one set of classes.
const require = createRequire(path.resolve(oracle, 'package.json'));
const { NodeIO } = require('@gltf-transform/core');
const { ALL_EXTENSIONS } = require('@gltf-transform/extensions');
const { dequantize, transformMesh } = require('@gltf-transform/functions');
const MeshoptDecoder = require('meshoptimizer/decoder.cjs');

const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

// Moves every node's world transform into the vertices of its mesh, then
// resets all nodes: the output's positions are then those a viewer draws.
function bakeNodeTransforms(document) {
    const nodes = document.getRoot().listNodes();
    const users = new Map();
    for (const node of nodes) {
        const mesh = node.getMesh();
        if (mesh) users.set(mesh, (users.get(mesh) || 0) + 1);
    }
    for (const [mesh, count] of users) {
        if (count > 1) throw new Error(`mesh "${mesh.getName()}" is instanced by ${count} nodes`);
    }
    const worlds = nodes.map((node) => node.getWorldMatrix());
    nodes.forEach((node, i) => {
        if (node.getMesh()) transformMesh(node.getMesh(), worlds[i]);
    });
    for (const node of nodes) node.setMatrix(IDENTITY);
}

// The number of distinct elements of the accessors, by exact value.
function distinct(accessors) {
    const seen = new Set();
    for (const accessor of accessors) {
        for (let i = 0; i < accessor.getCount(); ++i) seen.add(accessor.getElement(i, []).join(' '));
    }
    return seen.size;
}

function counts(document) {
    const primitives = [];
    const channels = { POSITION: [], NORMAL: [], TEXCOORD_0: [] };
    for (const mesh of document.getRoot().listMeshes()) {
        for (const primitive of mesh.listPrimitives()) {
            const position = primitive.getAttribute('POSITION');
            const indices = primitive.getIndices();
            for (const name of Object.keys(channels)) {
                if (primitive.getAttribute(name)) channels[name].push(primitive.getAttribute(name));
            }
            primitives.push({
                vertices: position ? position.getCount() : 0,
                indices: indices ? indices.getCount() : 0,
            });
        }
    }
    const sum = (key) => primitives.reduce((total, p) => total + p[key], 0);
    return {
        primitives,
        vertices: sum('vertices'),
        indices: sum('indices'),
        distinct_positions: distinct(channels.POSITION),
        distinct_normals: distinct(channels.NORMAL),
        distinct_uvs: distinct(channels.TEXCOORD_0),
    };
}

async function main() {
    await MeshoptDecoder.ready;
    const io = new NodeIO()
        .registerExtensions(ALL_EXTENSIONS)
        .registerDependencies({ 'meshopt.decoder': MeshoptDecoder });
    const document = await io.read(input);
    const root = document.getRoot();
    const used = root.listExtensionsUsed().map((e) => e.extensionName).sort();
    const decoded = counts(document);  // of the decoded integers, before any conversion
    // Reading decoded the buffer views; disposing the extension writes them
    // back uncompressed.
    for (const extension of root.listExtensionsUsed()) {
        if (extension.extensionName === 'EXT_meshopt_compression') extension.dispose();
    }
    await document.transform(dequantize());
    bakeNodeTransforms(document);
    const left = root.listExtensionsUsed().map((e) => e.extensionName);
    if (left.some((name) => name === 'EXT_meshopt_compression' || name === 'KHR_mesh_quantization')) {
        throw new Error(`still uses ${left.join(', ')} after decoding`);
    }
    await io.write(output, document);
    console.log(JSON.stringify({ extensions: used, ...decoded }));
}

main().catch((e) => {
    console.error(`gltf-decompress: error: ${input}: ${e && e.message ? e.message : e}`);
    process.exit(1);
});
