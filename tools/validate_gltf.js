// Validates a glTF file with the Khronos glTF validator (npm: gltf-validator) and prints one line:
// "errors=E warnings=W", then the first messages. Exits 0 when the file has no error, 1 otherwise,
// 77 (ctest's skip) when the validator is not installed (npm install in tools/, as scripts/test.sh does).
'use strict';
const fs = require('fs');
let validator;
try {
  validator = require('gltf-validator');
} catch (error) {
  console.log('gltf-validator is not installed: run npm install in tools/ (scripts/test.sh does)');
  process.exit(77);
}
const file = process.argv[2];
validator.validateBytes(new Uint8Array(fs.readFileSync(file)))
  .then((report) => {
    const issues = report.issues;
    console.log(`errors=${issues.numErrors} warnings=${issues.numWarnings} infos=${issues.numInfos} hints=${issues.numHints}`);
    for (const message of issues.messages.slice(0, 10)) console.log(`${message.code} ${message.pointer || ''} ${message.message}`);
    process.exit(issues.numErrors === 0 ? 0 : 1);
  })
  .catch((error) => {
    console.log(`validator failed: ${error}`);
    process.exit(1);
  });
