// The page's total transfer, gzipped (level 9), stays within the session budget, in English and in
// German (the browser's language: its catalogue is the one more file), and the page's wasm within its
// raw budget. Prints the per-file table. The budgets are those issue 35 restates for issue 20's
// question (a whole session ≤ 360 KB gzipped with the math font, the page's wasm ≤ 540 KB raw; issue
// 6's was 300 KB, issue 4's 500 KB); the bench prints the first frame's share beside its own (≤ 250 KB).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { gzipSync, constants } from 'node:zlib';
import { start, open } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

// Another language's page carries its catalogue (de.json, 11.4 KB gzipped) beside the English texts
// the wasm holds; it keeps the same budget. (It had a growth guard of 311 KB at 310.3 KB until the
// shell was bundled and minified, tools/bundle.mjs: English 298.9 → 266.8 KB, German 310.3 → 278.1.)
const LIMIT = 360 * 1024;
const WASM_RAW_LIMIT = 540 * 1024;

for (const lang of ['en', 'de']) test(`every file the page loads in ${lang}, gzipped, totals under 360 KB, its wasm under 540 KB raw; only its own language's texts are fetched`, async () => {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 900 }, locale: lang === 'en' ? 'en-US' : 'de-DE' });
  const responses = [];
  context.on('response', r => responses.push(r));
  const { page, errors } = await open(env, '', { context });
  await page.waitForLoadState('networkidle');
  const rows = [];
  for (const r of responses) {
    const url = new URL(r.url());
    if (url.protocol === 'data:') continue;
    assert.equal(r.status(), 200, `${url.pathname}: HTTP ${r.status()}`);
    const body = await r.body();
    rows.push({ file: url.pathname, bytes: body.length, gzip: gzipSync(body, { level: constants.Z_BEST_COMPRESSION }).length });
  }
  rows.sort((a, b) => b.gzip - a.gzip);
  const total = rows.reduce((s, r) => ({ bytes: s.bytes + r.bytes, gzip: s.gzip + r.gzip }), { bytes: 0, gzip: 0 });
  const kb = n => (n / 1024).toFixed(1).padStart(8);
  console.log(`\n${'file'.padEnd(44)}${'raw KB'.padStart(8)}${'gzip KB'.padStart(9)}`);
  for (const r of rows) console.log(`${r.file.padEnd(44)}${kb(r.bytes)} ${kb(r.gzip)}`);
  console.log(`${'total'.padEnd(44)}${kb(total.bytes)} ${kb(total.gzip)}   (limit ${LIMIT / 1024} KB gzipped)\n`);

  // The count is real: the page, the shell's bundle (tools/bundle.mjs), the stylesheet bundle, the
  // wasm and its glue were all seen, and not the shell's sources beside them.
  const files = rows.map(r => r.file);
  for (const f of ['/index.html', '/www/main.bundle.js', '/www/page.bundle.css',
    '/www/pkg/tablet_crushing_lab.js', '/www/pkg/tablet_crushing_lab_bg.wasm']) {
    assert.ok(files.includes(f), `${f} loaded (${files.join(', ')})`);
  }
  const sources = files.filter(f => /\.(?:js|css)$/.test(f) && !/\.bundle\.(?:js|css)$/.test(f) && !f.startsWith('/www/pkg/'));
  assert.deepEqual(sources, [], 'only bundles of the shell are loaded');
  // The charts' library came with it (its licence header is kept beside its code).
  const bodies = await Promise.all(responses.filter(r => new URL(r.url()).pathname.endsWith('.bundle.js')).map(r => r.text()));
  assert.ok(bodies.some(b => b.includes('uPlot') && /@license|MIT/.test(b)), 'uPlot (with its licence) is in the loaded bundles');
  // What a user opens later stays out of the first load: the batch, the builder, the explanation's body, the exporters.
  for (const lazy of ['batch', 'builder', 'explainbody', 'export']) {
    assert.ok(!files.some(f => f.startsWith(`/www/${lazy}-`)), `${lazy} is loaded only when opened (${files.join(', ')})`);
  }
  assert.ok(total.gzip > 50 * 1024, 'the wasm alone is more than 50 KB gzipped');
  // Languages load on demand: English needs no catalogue, another language only its own.
  assert.deepEqual(files.filter(f => f.endsWith('.json')), lang === 'en' ? [] : [`/www/i18n/${lang}.json`]);
  assert.equal(await page.$eval('html', e => e.lang), lang);
  assert.ok(total.gzip < LIMIT, `total ${(total.gzip / 1024).toFixed(1)} KB gzipped, limit ${LIMIT / 1024} KB`);
  const wasm = rows.find(r => r.file.endsWith('_bg.wasm'));
  assert.ok(wasm.bytes <= WASM_RAW_LIMIT, `the wasm is ${(wasm.bytes / 1024).toFixed(1)} KB raw, limit ${WASM_RAW_LIMIT / 1024} KB`);
  assert.deepEqual(errors, []);
  await context.close();
});
