#!/usr/bin/env node
// The Khronos glTF validator (npm's gltf-validator) over .glb files: prints
// each file's report summary and every message, and exits 1 unless every file
// has 0 errors and 0 warnings (infos and hints are printed, not failures).
// usage: node tools/validate_glb.mjs FILE.glb... [--json REPORT.json]
import { readFile, writeFile } from 'node:fs/promises';
import { basename } from 'node:path';
import validator from 'gltf-validator';

const args = process.argv.slice(2);
const jsonAt = args.indexOf('--json');
const reportPath = jsonAt >= 0 ? args[jsonAt + 1] : null;
const files = args.filter((a, i) => a !== '--json' && (jsonAt < 0 || i !== jsonAt + 1));
if (files.length === 0) {
  console.error('usage: node tools/validate_glb.mjs FILE.glb... [--json REPORT.json]');
  process.exit(2);
}

let failed = false;
const reports = [];
for (const file of files) {
  let bytes;
  try {
    bytes = new Uint8Array(await readFile(file));
  } catch (e) {
    console.error(`validate_glb: ${file}: ${e.message}`);
    process.exit(1);
  }
  const report = await validator.validateBytes(bytes, { uri: basename(file), maxIssues: 1000 });
  const i = report.issues;
  console.log(`${file}: ${report.validatorVersion}: ${i.numErrors} errors, ${i.numWarnings} ` +
              `warnings, ${i.numInfos} infos, ${i.numHints} hints`);
  for (const m of i.messages) {
    const severity = ['error', 'warning', 'info', 'hint'][m.severity] ?? m.severity;
    console.log(`  ${severity} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  }
  const info = report.info ?? {};
  console.log(`  ${info.drawCallCount} draw calls, ${info.totalVertexCount} vertices, ` +
              `${info.totalTriangleCount} triangles, generator "${info.generator}"`);
  failed ||= i.numErrors > 0 || i.numWarnings > 0;
  reports.push(report);
}
if (reportPath) await writeFile(reportPath, JSON.stringify(reports, null, 2));
process.exit(failed ? 1 : 0);
