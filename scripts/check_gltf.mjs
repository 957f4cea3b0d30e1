// Checks exported glTF binaries with two outside readers, both from the npm registry and
// pinned (scripts/setup.sh installs them into tools/npm): Khronos' glTF-Validator (no
// errors allowed), and three.js's GLTFLoader (it must load the file, with the strokes as
// unlit vertex-coloured blended meshes and each proxy's userData.hidden set).
// Exits 1 on a failed check, 2 when the readers are not installed.
//   node scripts/check_gltf.mjs FILE.glb [FILE ...]
import { readFile } from "node:fs/promises";
import { createRequire } from "node:module";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const root = path.dirname(path.dirname(fileURLToPath(import.meta.url)));
const modules = path.join(root, "tools/npm/node_modules");
let validator, GLTFLoader;
try {
  validator = createRequire(path.join(root, "tools/npm/"))("gltf-validator");
  ({ GLTFLoader } = await import(pathToFileURL(path.join(modules, "three/examples/jsm/loaders/GLTFLoader.js")).href));
} catch (e) {
  console.error(`check_gltf: gltf-validator or three is not installed in tools/npm (scripts/setup.sh): ${e.message}`);
  process.exit(2);
}

let failed = false;
const fail = (file, why) => {
  console.log(`${file}: ${why}`);
  failed = true;
};
for (const file of process.argv.slice(2)) {
  const bytes = await readFile(file);
  const report = await validator.validateBytes(new Uint8Array(bytes));
  const { numErrors, numWarnings, numInfos, messages } = report.issues;
  console.log(`${file}: glTF-Validator ${report.validatorVersion}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos`);
  for (const m of messages) console.log(`  ${["error", "warning", "info", "hint"][m.severity]} ${m.code} at ${m.pointer ?? ""}: ${m.message}`);
  if (numErrors > 0) failed = true;

  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, "", resolve, reject)).catch((e) => {
    fail(file, `three.js GLTFLoader: ${e.message ?? e}`);
    return null;
  });
  if (!gltf) continue;
  let strokes = 0, proxies = 0;
  gltf.scene.traverse((o) => {
    if (!o.isMesh) return;
    const kind = o.userData.hidden ? "proxy" : "strokes";
    console.log(`  three.js: ${o.name}: ${o.geometry.attributes.position.count} vertices, ${o.material.type}` +
                `${o.material.vertexColors ? ", vertex colours" : ""}${o.material.transparent ? ", blended" : ""}`);
    if (kind === "proxy") {
      ++proxies;
    } else {
      ++strokes;
      if (o.material.type !== "MeshBasicMaterial" || !o.material.vertexColors || !o.material.transparent)
        fail(file, `three.js: ${o.name} is not an unlit, vertex-coloured, blended mesh`);
    }
  });
  if (strokes === 0) fail(file, "three.js: no stroke mesh");
  console.log(`  three.js GLTFLoader ${(await import(pathToFileURL(path.join(modules, "three/build/three.module.js")).href)).REVISION}: ${strokes} stroke meshes, ${proxies} hidden proxies`);
}
process.exit(failed ? 1 : 0);
