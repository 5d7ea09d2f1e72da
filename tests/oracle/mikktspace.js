// The MikkTSpace oracle for tests/normalmap/test_mikktspace.cpp: the npm
// package mikktspace (a WebAssembly build of the reference implementation).
// Usage: node mikktspace.js IN OUT
//   IN: uint32 corner count, then per corner 8 float32 (position, normal,
//   uv); OUT: per corner 4 float32 (tangent xyz, sign).
const fs = require('fs');
const { generateTangents } = require('mikktspace');
const input = fs.readFileSync(process.argv[2]);
const corners = input.readUInt32LE(0);
const data = new Float32Array(input.buffer.slice(input.byteOffset + 4, input.byteOffset + 4 + corners * 32));
const positions = new Float32Array(corners * 3), normals = new Float32Array(corners * 3), uvs = new Float32Array(corners * 2);
for (let c = 0; c < corners; ++c) {
  for (let k = 0; k < 3; ++k) positions[3 * c + k] = data[8 * c + k];
  for (let k = 0; k < 3; ++k) normals[3 * c + k] = data[8 * c + 3 + k];
  for (let k = 0; k < 2; ++k) uvs[2 * c + k] = data[8 * c + 6 + k];
}
const tangents = generateTangents(positions, normals, uvs);
fs.writeFileSync(process.argv[3], Buffer.from(tangents.buffer, tangents.byteOffset, tangents.byteLength));
