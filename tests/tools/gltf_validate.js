// Runs the Khronos glTF validator (npm gltf-validator) on one file and prints its report's
// counts and first messages as one JSON line: {"errors": N, "warnings": N, "infos": N,
// "messages": ["CODE at POINTER: message", ...]}.
// Usage: node gltf_validate.js NODE_MODULES_DIR FILE
const path = require('path');
const fs = require('fs');
const validator = require(path.join(process.argv[2], 'gltf-validator'));
const file = process.argv[3];
const bytes = new Uint8Array(fs.readFileSync(file));
validator.validateBytes(bytes, {
  uri: path.basename(file),
  maxIssues: 200,
  externalResourceFunction: (uri) => new Promise((resolve, reject) => {
    fs.readFile(path.join(path.dirname(file), decodeURIComponent(uri)), (err, data) => {
      if (err) reject(err.toString()); else resolve(new Uint8Array(data));
    });
  }),
}).then((report) => {
  const issues = report.issues;
  const messages = issues.messages.filter((m) => m.severity <= 1).slice(0, 20)
      .map((m) => `${m.code} at ${m.pointer}: ${m.message}`);
  console.log(JSON.stringify({errors: issues.numErrors, warnings: issues.numWarnings,
                              infos: issues.numInfos, messages}));
}, (error) => {
  console.log(JSON.stringify({errors: -1, warnings: 0, infos: 0, messages: [String(error)]}));
});
