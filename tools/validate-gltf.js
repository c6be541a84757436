#!/usr/bin/env node
// Runs the Khronos glTF validator on a .glb/.gltf file. Prints the report's summary as JSON and
// exits 0 when there are no errors, 1 when there are, 2 when the file cannot be read.
const fs = require('fs');
const path = require('path');
const validator = require(path.join(__dirname, 'node_modules', 'gltf-validator'));
const file = process.argv[2];
if (!file) { console.error('usage: validate-gltf.js FILE.glb'); process.exit(2); }
let bytes;
try { bytes = new Uint8Array(fs.readFileSync(file)); } catch (e) { console.error(String(e)); process.exit(2); }
validator.validateBytes(bytes, { uri: path.basename(file), maxIssues: 100 }).then((report) => {
  const i = report.issues;
  console.log(JSON.stringify({ file, errors: i.numErrors, warnings: i.numWarnings,
                               infos: i.numInfos, messages: i.messages.filter(m => m.severity <= 1) }));
  process.exit(i.numErrors === 0 ? 0 : 1);
}, (err) => { console.error(String(err)); process.exit(2); });
