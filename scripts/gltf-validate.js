// Validates glTF/GLB files with the Khronos glTF-Validator (npm gltf-validator,
// installed into .oracle/ by scripts/install-deps) and prints one line per
// message: "FILE: SEVERITY CODE POINTER: message", then a summary line
// "FILE: N errors, N warnings, N infos, N hints". Exit 0 when every file has
// no errors and no warnings, 1 otherwise, 2 on a file that cannot be read.
// --forbid CODE (repeatable) also fails on any message with that code, of
// whatever severity (UNUSED_OBJECT, UNUSED_MESH_TANGENT are infos).
// Usage: node scripts/gltf-validate.js VALIDATOR_DIR [--forbid CODE]... FILE...
'use strict';
const fs = require('fs');
const path = require('path');

const args = process.argv.slice(2);
const validator = require(path.join(args.shift(), 'node_modules', 'gltf-validator'));
const forbidden = [];
const files = [];
while (args.length) {
    const a = args.shift();
    if (a === '--forbid') forbidden.push(args.shift());
    else files.push(a);
}
const severities = ['error', 'warning', 'info', 'hint'];

async function validate(file) {
    const bytes = new Uint8Array(fs.readFileSync(file));
    const report = await validator.validateBytes(bytes, {
        uri: path.basename(file),
        maxIssues: 0,
        externalResourceFunction: (uri) =>
            new Promise((resolve, reject) => {
                try {
                    resolve(new Uint8Array(fs.readFileSync(path.join(path.dirname(file), decodeURIComponent(uri)))));
                } catch (e) {
                    reject(e.toString());
                }
            }),
    });
    const issues = report.issues;
    let failed = issues.numErrors > 0 || issues.numWarnings > 0;
    for (const m of issues.messages) {
        const bad = forbidden.includes(m.code);
        failed = failed || bad;
        console.log(`${file}: ${severities[m.severity]}${bad ? ' (forbidden)' : ''} ${m.code} ${m.pointer || ''}: ${m.message}`);
    }
    console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ${issues.numInfos} infos, ${issues.numHints} hints`);
    return failed;
}

(async () => {
    let failed = false;
    for (const file of files) {
        try {
            failed = (await validate(file)) || failed;
        } catch (e) {
            console.log(`${file}: cannot validate: ${e}`);
            process.exit(2);
        }
    }
    process.exit(failed ? 1 : 0);
})();
