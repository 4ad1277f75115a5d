// Validates a glTF 2.0 file (.glb or .gltf) with the Khronos glTF validator (npm package
// `gltf-validator`) and prints every issue it reports.
//
// usage: node validate_gltf.mjs [--allow-warnings] [--validator DIR] FILE
//   --validator DIR   the installed package's folder (.../node_modules/gltf-validator); default: the
//                     environment's GLTF_VALIDATOR_DIR, else node's own module resolution
//   --allow-warnings  exit 0 on warnings (errors still fail)
// exit status: 0 valid, 1 errors (or warnings without --allow-warnings), 2 usage or unreadable
// file, 77 the validator is not installed (CTest's SKIP_RETURN_CODE: the test is skipped, not passed).

import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';

const args = process.argv.slice(2);
let allowWarnings = false;
let validatorDir = process.env.GLTF_VALIDATOR_DIR || '';
const files = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--allow-warnings') allowWarnings = true;
  else if (args[i] === '--validator' && i + 1 < args.length) validatorDir = args[++i];
  else files.push(args[i]);
}
if (files.length !== 1) {
  console.error('usage: node validate_gltf.mjs [--allow-warnings] [--validator DIR] FILE');
  process.exit(2);
}

const require = createRequire(import.meta.url);
let validator;
try {
  validator = validatorDir ? require(path.resolve(validatorDir)) : require('gltf-validator');
} catch (error) {
  console.error(`SKIPPED: the Khronos glTF validator is not installed (${validatorDir || 'gltf-validator'}: ${error.code || error.message}).`);
  console.error('Install it with scripts/install_dependencies.sh, or: npm install --prefix build/node gltf-validator');
  process.exit(77);
}

let bytes;
try {
  bytes = new Uint8Array(fs.readFileSync(files[0]));
} catch (error) {
  console.error(`cannot read ${files[0]}: ${error.message}`);
  process.exit(2);
}

const report = await validator.validateBytes(bytes, { uri: path.basename(files[0]), maxIssues: 0, writeTimestamp: false });
const severities = ['error', 'warning', 'info', 'hint'];
for (const message of report.issues.messages) {
  console.log(`${severities[message.severity] || message.severity}: ${message.code} at ${message.pointer || message.offset || '-'}: ${message.message}`);
}
const { numErrors, numWarnings, numInfos, numHints } = report.issues;
console.log(`${files[0]}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos, ${numHints} hints (validator ${report.validatorVersion})`);
process.exit(numErrors > 0 || (numWarnings > 0 && !allowWarnings) ? 1 : 0);
