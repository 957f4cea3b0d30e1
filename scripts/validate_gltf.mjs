// Validates glTF files with Khronos' glTF-Validator (the npm package gltf-validator, which
// scripts/setup.sh installs into tools/npm): prints each file's errors, warnings and infos,
// and exits 1 when a file has an error, 2 when the validator is not installed.
//   node scripts/validate_gltf.mjs FILE.glb [FILE ...]
import { readFile } from "node:fs/promises";
import { createRequire } from "node:module";
import path from "node:path";
import { fileURLToPath } from "node:url";

const root = path.dirname(path.dirname(fileURLToPath(import.meta.url)));
let validator;
try {
  validator = createRequire(path.join(root, "tools/npm/"))("gltf-validator");
} catch {
  console.error("validate_gltf: gltf-validator is not installed (scripts/setup.sh puts it in tools/npm)");
  process.exit(2);
}
let failed = false;
for (const file of process.argv.slice(2)) {
  const report = await validator.validateBytes(new Uint8Array(await readFile(file)));
  const { numErrors, numWarnings, numInfos, messages } = report.issues;
  console.log(`${file}: glTF-Validator ${report.validatorVersion}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos`);
  for (const m of messages) console.log(`  ${["error", "warning", "info", "hint"][m.severity]} ${m.code} at ${m.pointer ?? ""}: ${m.message}`);
  if (numErrors > 0) failed = true;
}
process.exit(failed ? 1 : 0);
