// Runs the Khronos glTF validator over the files given and fails (exit 1) on any error, or on any
// warning with --no-warnings. Prints one summary line per file, then each issue as path: severity: ...
import { readFile, readdir, stat } from 'node:fs/promises';
import { join } from 'node:path';
import { validateBytes } from 'gltf-validator';

const args = process.argv.slice(2);
const noWarnings = args.includes('--no-warnings');
// Arguments are files, or folders searched recursively for .glb/.gltf files.
async function collect(path, out) {
  if ((await stat(path)).isDirectory()) {
    for (const name of (await readdir(path)).sort()) await collect(join(path, name), out);
  } else if (/\.(glb|gltf)$/i.test(path)) {
    out.push(path);
  }
}
const files = [];
for (const a of args.filter((x) => !x.startsWith('--'))) await collect(a, files);
if (files.length === 0) {
  console.error('usage: node validate.mjs [--no-warnings] FILE.glb|FOLDER... (no glTF files found)');
  process.exit(2);
}
const severities = ['error', 'warning', 'info', 'hint'];
let failed = false;
for (const file of files) {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validateBytes(bytes, { maxIssues: 200 });
  const { numErrors, numWarnings, numInfos, numHints } = report.issues;
  console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos, ${numHints} hints`);
  for (const m of report.issues.messages) {
    console.log(`${file}: ${severities[m.severity]}: ${m.code}: ${m.message} (${m.pointer ?? ''})`);
  }
  if (numErrors > 0 || (noWarnings && numWarnings > 0)) failed = true;
}
process.exit(failed ? 1 : 0);
