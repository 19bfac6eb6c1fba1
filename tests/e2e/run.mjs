// The browser end-to-end suite in its three engines (./build.sh test runs this under xvfb-run):
// every tests/e2e/*.test.mjs file, one at a time, then the count passed per engine. Tests named
// "firefox: …" or "webkit: …" (engines.test.mjs, fuzz.test.mjs) count for that engine, all others
// for Chromium (the rest of the suite is Chromium's). Files may be given as arguments.
//   xvfb-run -a -s '-screen 0 1920x1080x24' node tests/e2e/run.mjs [FILE…]
import { run } from 'node:test';
import { spec } from 'node:test/reporters';
import { readdirSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const DIR = dirname(fileURLToPath(import.meta.url));
const ENGINES = ['chromium', 'firefox', 'webkit'];
// Asked for by name, a missing engine fails instead of skipping.
process.env.E2E_ENGINES ||= ENGINES.join(',');

const files = process.argv.length > 2
  ? process.argv.slice(2)
  : readdirSync(DIR).filter(f => f.endsWith('.test.mjs')).sort().map(f => join(DIR, f));

const counts = Object.fromEntries(ENGINES.map(e => [e, { passed: 0, failed: 0, skipped: 0, todo: 0 }]));
const engineOf = name => ENGINES.find(e => name.startsWith(`${e}:`)) || 'chromium';
const started = Date.now();

const stream = run({ files, concurrency: 1 });
// Leaf tests only: a suite reports its own pass or failure too.
const leaf = d => d.details?.type !== 'suite';
stream.on('test:pass', d => { if (leaf(d)) counts[engineOf(d.name)][d.skip || d.todo ? 'skipped' : 'passed']++; });
// A todo test that fails is a known miss, reported (a budget not met yet: tests/e2e/size.test.mjs),
// not a failure of the suite; one that passes says its todo can go.
stream.on('test:fail', d => { if (leaf(d)) counts[engineOf(d.name)][d.todo ? 'todo' : 'failed']++; });
const out = stream.compose(spec);
out.pipe(process.stdout);
out.on('end', () => {
  const line = ENGINES.map(e => `${e}: ${counts[e].passed} passed`).join(', ');
  const bad = ENGINES.filter(e => counts[e].failed).map(e => `${e}: ${counts[e].failed} failed`);
  const skipped = ENGINES.filter(e => counts[e].skipped).map(e => `${e}: ${counts[e].skipped} skipped`);
  const todo = ENGINES.filter(e => counts[e].todo).map(e => `${e}: ${counts[e].todo} known misses (todo)`);
  console.log(`\n${line}${bad.length ? `; ${bad.join(', ')}` : ''}${skipped.length ? ` (${skipped.join(', ')})` : ''}${todo.length ? `; ${todo.join(', ')}` : ''}`);
  console.log(`${files.length} files in ${((Date.now() - started) / 60000).toFixed(1)} min`);
  if (bad.length) process.exitCode = 1;
});
