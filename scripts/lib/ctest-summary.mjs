// The compact end of a test run: counts per label, the slowest five, and how to rerun what failed.
// Usage: node ctest-summary.mjs TREE JUNIT_XML TESTS_JSON WALL_SECONDS
//   JUNIT_XML from `ctest --output-junit`, TESTS_JSON from `ctest --show-only=json-v1`.
import { readFileSync } from 'node:fs';

const [tree, junitPath, testsPath, wallArg] = process.argv.slice(2);
if (!tree || !junitPath || !testsPath) {
  console.error('usage: node ctest-summary.mjs TREE JUNIT_XML TESTS_JSON WALL_SECONDS');
  process.exit(2);
}
const unescape = (s) => s.replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&apos;/g, "'").replace(/&amp;/g, '&');
const junit = readFileSync(junitPath, 'utf8');
const results = [];
for (const m of junit.matchAll(/<testcase name="([^"]*)"[^>]*?time="([^"]*)"[^>]*?status="([^"]*)"/g))
  results.push({ name: unescape(m[1]), seconds: Number(m[2]), status: m[3] });

const labelsOf = new Map();
for (const t of JSON.parse(readFileSync(testsPath, 'utf8')).tests ?? []) {
  const labels = (t.properties ?? []).find((p) => p.name === 'LABELS')?.value ?? [];
  labelsOf.set(t.name, labels.length ? labels : ['(none)']);
}

const byLabel = new Map();
let passed = 0, failed = 0, skipped = 0;
for (const r of results) {
  const state = r.status === 'run' ? 'passed' : r.status === 'fail' ? 'failed' : 'skipped';
  if (state === 'passed') passed++; else if (state === 'failed') failed++; else skipped++;
  for (const l of labelsOf.get(r.name) ?? ['(none)']) {
    const e = byLabel.get(l) ?? { tests: 0, passed: 0, failed: 0, skipped: 0, seconds: 0 };
    e.tests++; e[state]++; e.seconds += r.seconds;
    byLabel.set(l, e);
  }
}

const wall = Number(wallArg ?? 0);
const clock = `${Math.floor(wall / 60)}m${String(Math.round(wall % 60)).padStart(2, '0')}s`;
const out = [];
out.push(`test (${tree}): ${results.length} tests in ${clock}: ${passed} passed, ${failed} failed` + (skipped ? `, ${skipped} skipped` : ''));
out.push('  label        tests  passed  failed  seconds (summed over tests)');
for (const [l, e] of [...byLabel].sort((a, b) => a[0].localeCompare(b[0])))
  out.push(`  ${l.padEnd(12)} ${String(e.tests).padStart(5)}  ${String(e.passed).padStart(6)}  ${String(e.failed).padStart(6)}  ${e.seconds.toFixed(1).padStart(7)}`);
const slowest = [...results].sort((a, b) => b.seconds - a.seconds).slice(0, 5);
out.push('  slowest: ' + slowest.map((r) => `${r.name} ${r.seconds.toFixed(1)} s`).join(', '));
for (const r of results.filter((r) => r.status === 'fail')) {
  const re = '^' + r.name.replace(/[.*+?^${}()|[\]\\]/g, '\\$&') + '$';
  out.push(`  FAILED: ${r.name}   rerun: (cd ${tree} && ctest -R '${re}' --output-on-failure)`);
}
console.log(out.join('\n'));
