// Runs the Khronos glTF Validator (npm package gltf-validator) on each file
// given: prints every issue with its severity and a summary line per file;
// exits 1 when any file has an error, 0 otherwise (warnings are reported).
// With --issues: prints every issue of the files, one "severity code pointer
// message" line each, sorted and without the file's name (so that two files'
// lists compare with cmp), and exits 0.
//   node gltf_validate.js NODE_MODULES_DIR [--issues] FILE...
'use strict';
const fs = require('fs');
const path = require('path');

const [modules, ...rest] = process.argv.slice(2);
const listIssues = rest[0] === '--issues';
const files = listIssues ? rest.slice(1) : rest;
const validator = require(path.join(path.resolve(modules), 'gltf-validator'));
const severities = ['error', 'warning', 'info', 'hint'];

async function main() {
  let failed = false;
  const all = [];
  if (!listIssues) console.log(`glTF Validator ${validator.version()}`);
  for (const file of files) {
    const bytes = new Uint8Array(fs.readFileSync(file));
    const report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      maxIssues: 0,
      writeTimestamp: false,
      externalResourceFunction: (uri) =>
        new Promise((resolve, reject) => {
          fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, data) =>
            err ? reject(err.toString()) : resolve(new Uint8Array(data)));
        }),
    });
    const issues = report.issues;
    if (listIssues) {
      for (const m of issues.messages)
        all.push(`${severities[m.severity] || m.severity}: ${m.code} ${m.pointer || ''} ${m.message}`);
      continue;
    }
    const shown = 30;
    issues.messages.slice(0, shown).forEach((m) =>
      console.log(`${file}: ${severities[m.severity] || m.severity}: ${m.code} ${m.pointer || ''} ${m.message}`));
    if (issues.messages.length > shown) console.log(`${file}: … ${issues.messages.length - shown} more issues`);
    const info = report.info || {};
    console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ${issues.numInfos} infos, ` +
                `${issues.numHints} hints (${info.totalVertexCount} vertices, ${info.totalTriangleCount} triangles, ` +
                `morph targets: ${info.hasMorphTargets}, animations: ${info.animationCount})`);
    if (issues.numErrors > 0) failed = true;
  }
  if (listIssues) all.sort().forEach((line) => console.log(line));
  process.exit(failed ? 1 : 0);
}

main().catch((e) => {
  console.error(`gltf_validate.js: ${e}`);
  process.exit(2);
});
