// Validates a .glb or .gltf with the Khronos glTF Validator (vendored beside this file, Apache-2.0)
// and prints its report as JSON: `node validate-gltf.js FILE`. Exits 0 when it ran, whatever it
// found; the caller reads `issues.numErrors`.
const fs = require('fs');
const validator = require('./gltf-validator/index.js');

const file = process.argv[2];
if (!file) {
  console.error('usage: node validate-gltf.js FILE');
  process.exit(2);
}
const bytes = new Uint8Array(fs.readFileSync(file));
validator
  .validateBytes(bytes, { uri: file, writeTimestamp: false, maxIssues: 0 })
  .then((report) => console.log(JSON.stringify(report, null, 1)))
  .catch((error) => {
    console.error('validator failed: ' + error);
    process.exit(3);
  });
