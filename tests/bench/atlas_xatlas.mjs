// xatlas beside meshtex-atlas, for tests/bench/atlas.sh: reads an OBJ,
// charts, parameterises and packs it with xatlas' Generate, writes an OBJ
// with the new UVs (face-varying: the original positions, one vt per xatlas
// vertex) and prints "seconds S" (AddMesh + Generate, the unwrap alone).
//
// This is xatlas-web 0.1.0 (npm), a WebAssembly build of xatlas compiled
// for browsers with emscripten: slower than native xatlas (no SIMD, no
// threads), so quote its times as an upper bound. It exposes Generate with
// xatlas' default ChartOptions and PackOptions only: padding 0 with
// bilinear-safe borders, resolution and texels per unit chosen by xatlas
// (an atlas of about 1024 texels square); its UVs come normalised by the
// atlas size. Indices are 16-bit: meshes of at most 65535 vertices.
// Usage: node atlas_xatlas.mjs NODE_MODULES IN.obj OUT.obj
import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";

const [modules, input, output] = process.argv.slice(2);
if (!output) {
    console.error("usage: node atlas_xatlas.mjs NODE_MODULES IN.obj OUT.obj");
    process.exit(2);
}

// Positions and triangles (polygons as fans, as meshtex triangulates them).
function readObj(file) {
    const positions = [];
    const triangles = [];
    for (const line of fs.readFileSync(file, "utf8").split("\n")) {
        const fields = line.trim().split(/\s+/);
        if (fields[0] === "v") {
            positions.push(Number(fields[1]), Number(fields[2]), Number(fields[3]));
        } else if (fields[0] === "f") {
            const corners = fields.slice(1).map((c) => {
                const v = parseInt(c.split("/")[0], 10);
                return v < 0 ? positions.length / 3 + v : v - 1;
            });
            for (let k = 1; k + 1 < corners.length; ++k) triangles.push(corners[0], corners[k], corners[k + 1]);
        }
    }
    return { positions, triangles };
}

// The emscripten module was built for the web only: give it the window and
// document it probes for, and the wasm bytes, so that it never fetches.
async function loadXatlas() {
    globalThis.window = globalThis.window ?? {};
    globalThis.document = globalThis.document ?? { currentScript: null };
    const dist = path.resolve(modules, "xatlas-web", "dist");
    const require = createRequire(import.meta.url);
    const factory = require(path.join(dist, "xatlas-web.js"));
    const module = factory({ wasmBinary: fs.readFileSync(path.join(dist, "xatlas-web.wasm")) });
    await new Promise((resolve) => { module.onRuntimeInitialized = resolve; });
    return module;
}

const mesh = readObj(input);
const vertexCount = mesh.positions.length / 3;
if (vertexCount > 65535) {
    console.error(`${input}: ${vertexCount} vertices, over xatlas-web's 16-bit indices`);
    process.exit(3);
}
const xatlas = await loadXatlas();
const start = process.hrtime.bigint();
xatlas.createAtlas();
const buffers = xatlas.createMesh(vertexCount, mesh.triangles.length, false, false);
new Float32Array(xatlas.HEAPF32.buffer, buffers.positionOffset, mesh.positions.length).set(mesh.positions);
new Uint16Array(xatlas.HEAPU16.buffer, buffers.indexOffset, mesh.triangles.length).set(mesh.triangles);
const added = xatlas.addMesh();
if (added !== 0 && added?.value !== 0) {
    console.error(`${input}: xatlas AddMesh failed (${JSON.stringify(added)})`);
    process.exit(4);
}
xatlas.generateAtlas();
const result = xatlas.getMeshData(buffers.meshId);
const seconds = Number(process.hrtime.bigint() - start) / 1e9;

const indices = new Uint32Array(xatlas.HEAPU32.buffer, result.indexOffset, result.newIndexCount);
const xref = new Uint32Array(xatlas.HEAPU32.buffer, result.originalIndexOffset, result.newVertexCount);
const uv = new Float32Array(xatlas.HEAPF32.buffer, result.uvOffset, result.newVertexCount * 2);
const lines = [];
for (let v = 0; v < vertexCount; ++v)
    lines.push(`v ${mesh.positions[3 * v]} ${mesh.positions[3 * v + 1]} ${mesh.positions[3 * v + 2]}`);
for (let v = 0; v < result.newVertexCount; ++v) lines.push(`vt ${uv[2 * v]} ${uv[2 * v + 1]}`);
for (let t = 0; t < indices.length; t += 3) {
    const corner = (k) => `${xref[indices[t + k]] + 1}/${indices[t + k] + 1}`;
    lines.push(`f ${corner(0)} ${corner(1)} ${corner(2)}`);
}
fs.writeFileSync(output, lines.join("\n") + "\n");
console.log(`seconds ${seconds.toFixed(6)}`);
