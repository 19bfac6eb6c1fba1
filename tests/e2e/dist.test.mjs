// `./build.sh dist` (tools/dist.mjs): the single self-contained file works opened from disk, the
// static site works served from a sub-path, and both stay within the size budget the README states
// ("Publishing as files"). The test writes its own copy of dist/ from the page as built now, into a
// temporary directory, so it never checks a stale dist/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { gzipSync, constants } from 'node:zlib';
import net from 'node:net';
import { start, open, canvasStats, getState, href, until, ARTIFACTS } from './harness.mjs';
import { writeDist, SINGLE } from '../../tools/dist.mjs';

// README, "Publishing as files": each of the two, gzipped (level 9), within the served page's
// budget for a whole session as issue 35 restated it (360 KB, math font included; it was 300 KB
// before): the single file holds everything a session can load, and the site from a sub-path is
// measured once its first screen has loaded all it asks for.
const BUDGET = 360 * 1024;
const SUB = 'courses/pharm/lab';
const QUERY = '?F=2&shape=sphere';

let env, tmp, server, subBase, reference;
const gz = b => gzipSync(b, { level: constants.Z_BEST_COMPRESSION }).length;

function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => resolve(port)); });
    s.on('error', reject);
  });
}

before(async () => {
  tmp = mkdtempSync(join(tmpdir(), 'tcl-dist-'));
  await writeDist({ out: join(tmp, SUB), quiet: true });
  const port = await freePort();
  server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1'], { cwd: tmp, stdio: 'ignore' });
  subBase = `http://127.0.0.1:${port}/${SUB}/`;
  // Up once it serves the site's page (not after a time: python starts slowly on a loaded machine).
  await until(async () => { try { return (await fetch(subBase)).ok; } catch { return false; } }, { timeout: 30000, every: 100, what: `the sub-path server at ${subBase}` });
  env = await start();
  // What the page served from the repository root says for the same link.
  const { page, errors, context } = await open(env, QUERY);
  assert.deepEqual(errors, []);
  reference = await getState(page);
  await context.close();
});

after(async () => {
  await env?.stop();
  server?.kill();
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

/** Opens `url` like harness.open, recording console errors, failed requests and responses. */
async function openUrl(url) {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  const errors = [];
  const requests = [];
  const responses = [];
  page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', e => errors.push(String(e)));
  page.on('requestfailed', r => errors.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
  page.on('request', r => requests.push(r.url()));
  page.on('response', r => responses.push(r));
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.ready === '1' || !document.getElementById('fatal').hidden, null, { timeout: 30000 });
  assert.equal(await page.locator('#fatal').isHidden(), true, await page.locator('#fatal').textContent());
  await page.waitForFunction(() => Number(document.getElementById('view').dataset.frames || 0) > 0, null, { timeout: 30000 });
  return { page, context, errors, requests, responses };
}

function assertFiniteOutputs(state) {
  const numbers = Object.entries(state.outputs).filter(([, v]) => typeof v === 'number');
  assert.ok(numbers.length > 5, `numeric outputs: ${numbers.map(([k]) => k)}`);
  for (const [k, v] of numbers) assert.ok(Number.isFinite(v), `${k} = ${v}`);
}

async function assertDrawn(page, name) {
  const stats = await canvasStats(page);
  writeFileSync(join(ARTIFACTS, name), stats.png);
  assert.ok(stats.fraction > 0.05, `tablet and platens cover ${(stats.fraction * 100).toFixed(1)} % of the canvas`);
  assert.ok(stats.distinctColors > 8, 'shaded, not flat');
}

test('the single file opened from file:// draws the tablet and answers getState() as the served page does', async () => {
  const file = join(tmp, SUB, SINGLE);
  const url = pathToFileURL(file).href + QUERY;
  const { page, context, errors, requests } = await openUrl(url);
  await assertDrawn(page, 'dist-single-file.png');
  const state = await getState(page);
  assert.equal(state.params.F, 2, 'the query of a file:// URL is read');
  assertFiniteOutputs(state);
  assert.deepEqual(state, reference);
  // A change is written to the file:// URL's query as on a served page (history.replaceState).
  await page.evaluate(() => window.tabletSim.setParams({ F: 5 }));
  assert.equal(new URL(await href(page)).searchParams.get('F'), '5');
  // Self-contained: it asked for nothing but itself (data: URLs are inline too).
  const others = requests.filter(r => !r.startsWith('data:') && r.split('?')[0] !== url.split('?')[0]);
  assert.deepEqual(others, []);
  // The charts and teaching modules (dynamic imports in www/main.js) are in it and ran.
  assert.ok(await page.locator('#chart-displacement canvas').count() > 0, 'the charts are drawn');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the single file is within the size budget (gzipped)', () => {
  const bytes = readFileSync(join(tmp, SUB, SINGLE));
  const size = gz(bytes);
  console.log(`${SINGLE}: ${(bytes.length / 1024).toFixed(1)} KB, ${(size / 1024).toFixed(1)} KB gzipped (budget ${BUDGET / 1024} KB)`);
  assert.ok(size > 50 * 1024, 'the wasm is in it');
  assert.ok(size < BUDGET, `${(size / 1024).toFixed(1)} KB gzipped`);
});

test(`dist/ served from a sub-path (/${SUB}/) works, loads nothing from outside it, within the budget`, async () => {
  const { page, context, errors, responses } = await openUrl(`${subBase}index.html${QUERY}`);
  await page.waitForLoadState('networkidle');
  await assertDrawn(page, 'dist-subpath.png');
  const state = await getState(page);
  assertFiniteOutputs(state);
  assert.deepEqual(state, reference);
  let total = 0;
  const paths = [];
  for (const r of responses) {
    const u = new URL(r.url());
    if (u.protocol === 'data:') continue;
    paths.push(u.pathname);
    assert.equal(r.status(), 200, `${u.pathname}: HTTP ${r.status()}`);
    assert.ok(u.pathname.startsWith(`/${SUB}/`), `${u.pathname} is inside the sub-path`);
    total += gz(await r.body());
  }
  for (const f of ['index.html', 'www/main.bundle.js', 'www/page.bundle.css', 'www/pkg/tablet_crushing_lab_bg.wasm']) {
    assert.ok(paths.includes(`/${SUB}/${f}`), `${f} loaded (${paths.join(', ')})`);
  }
  console.log(`dist/ as loaded from /${SUB}/: ${paths.length} files, ${(total / 1024).toFixed(1)} KB gzipped (budget ${BUDGET / 1024} KB)`);
  assert.ok(total < BUDGET, `${(total / 1024).toFixed(1)} KB gzipped`);
  assert.deepEqual(errors, []);
  await context.close();
});

// README, "Publishing as files": what an LMS that serves uploaded files with a Content Security
// Policy must allow. Served here from a made-up LMS origin and path (Playwright answers for it).
const LMS_CSP = "default-src 'none'; script-src 'unsafe-inline' 'wasm-unsafe-eval'; style-src 'unsafe-inline'; img-src data: blob:";

test('the single file served by an LMS with a strict CSP (inline scripts and wasm allowed) works', async () => {
  const body = readFileSync(join(tmp, SUB, SINGLE));
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 900 } });
  await context.route('https://lms.example/**', r => r.fulfill({
    status: 200, contentType: 'text/html; charset=utf-8', headers: { 'content-security-policy': LMS_CSP }, body,
  }));
  const page = await context.newPage();
  const errors = [];
  page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', e => errors.push(String(e)));
  await page.goto(`https://lms.example/pluginfile.php/12/mod_resource/content/1/${SINGLE}${QUERY}`);
  await page.waitForFunction(() => document.body.dataset.ready === '1' || !document.getElementById('fatal').hidden, null, { timeout: 30000 });
  assert.equal(await page.locator('#fatal').isHidden(), true, await page.locator('#fatal').textContent());
  await page.waitForFunction(() => Number(document.getElementById('view').dataset.frames || 0) > 0, null, { timeout: 30000 });
  assert.deepEqual(await getState(page), reference);
  assert.deepEqual(errors, []);
  await context.close();
});
