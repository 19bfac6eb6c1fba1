// The breaking-force test end to end (issue 14): a diametral crush breaks at F_b (the 3D view
// splits, the charts end with a marker, the readout and the spoken sentence say so), a batch of 10
// gives the same table from the same link, the three sphere laws agree below yield and differ
// above, the exports carry the new columns, and axe-core finds nothing. Screenshots go to
// test-results/ (breaking-*.png).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { start, open, href, canvasStats, getState, waitForFrameAfter, frames, shown, ARTIFACTS } from './harness.mjs';
import { audit } from './axe.mjs';

// A flat-faced lactose tablet on its edge, viewed along its axis for the pixel checks.
const DIAMETRAL = '?preset=lactose-cylinder-4mm&test=diametral';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

const setParams = (page, partial) => page.evaluate(p => window.tabletSim.setParams(p), partial);

/** Sets `partial` and waits for the frame that shows it. */
async function setAndDraw(page, partial) {
  const n = await frames(page);
  const s = await setParams(page, partial);
  await waitForFrameAfter(page, n);
  return s;
}

async function downloadOf(page, selector) {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  return { name: dl.suggestedFilename(), text: readFileSync(await dl.path(), 'utf8') };
}

/** CSV text → { comments, header, rows } (comment lines start with #). */
function parseCsv(text) {
  const lines = text.split('\n').filter(l => l.length);
  const comments = lines.filter(l => l.startsWith('#'));
  const [header, ...rows] = lines.filter(l => !l.startsWith('#')).map(l => l.split(','));
  return { comments, header, rows };
}

/** Background pixels along the middle row of the view, inside the tablet's extent: the gap
 * between the halves (the view looks along the tablet's axis, the split is vertical). */
async function gapAcrossTheMiddle(page) {
  const shot = await page.locator('#view').screenshot();
  return page.evaluate(async b64 => {
    // A bitmap from the bytes, not an <img> of a data: address: the page's Content-Security-Policy
    // allows images from its own origin only (tools/csp.mjs).
    const img = await createImageBitmap(new Blob([Uint8Array.from(atob(b64), ch => ch.charCodeAt(0))], { type: 'image/png' }));
    const c = new OffscreenCanvas(img.width, img.height);
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, Math.round(img.height / 2), img.width, 1).data;
    // The background: the row's commonest colour (its ends may be the box's border).
    const counts = new Map();
    for (let i = 0; i < d.length; i += 4) { const k = d[i] << 16 | d[i + 1] << 8 | d[i + 2]; counts.set(k, (counts.get(k) || 0) + 1); }
    const bgKey = [...counts].sort((a, b) => b[1] - a[1])[0][0];
    const bg = [bgKey >> 16 & 255, bgKey >> 8 & 255, bgKey & 255];
    const isBg = x => Math.abs(d[4 * x] - bg[0]) + Math.abs(d[4 * x + 1] - bg[1]) + Math.abs(d[4 * x + 2] - bg[2]) <= 24;
    // The tablet's extent: from the first to the last non-background pixel off the border.
    let first = -1; let last = -1;
    for (let x = 2; x < img.width - 2; x++) if (!isBg(x)) { if (first < 0) first = x; last = x; }
    let gap = 0;
    for (let x = first; x <= last; x++) if (isBg(x)) gap++;
    return { first, last, gap };
  }, shot.toString('base64'));
}

test('a diametral crush breaks at F_b: the view splits, the charts end with a marker, readout and sentence say so', async () => {
  // Without the cut-away for the pixel checks: the middle row crosses the whole tablet.
  const { page, errors, context } = await open(env, `${DIAMETRAL}&F=1&cut=0`);
  let s = await getState(page);
  const p = s.params;
  const fb = s.outputs.breaking_force_n;
  // F_b = πDt·σ_ts/2 (Fell & Newton), D = 2r.
  assert.ok(Math.abs(fb / (Math.PI * 2 * p.r * p.h * p.ts / 2) - 1) < 1e-9, `F_b ${fb}`);
  assert.equal(s.outputs.broken, false);

  s = await setAndDraw(page, { F: fb * 0.98, cut: true });
  await page.screenshot({ path: join(ARTIFACTS, 'breaking-diametral-intact.png') });
  s = await setAndDraw(page, { cut: false, az: 0, el: 0 });
  assert.equal(s.outputs.broken, false);
  const intact = await canvasStats(page);
  const intactGap = await gapAcrossTheMiddle(page);
  assert.equal(intactGap.gap, 0, `an intact tablet has no gap: ${JSON.stringify(intactGap)}`);

  s = await setAndDraw(page, { F: fb });
  assert.equal(s.outputs.broken, true, 'broken at exactly F_b');
  const broken = await canvasStats(page);
  const brokenGap = await gapAcrossTheMiddle(page);
  assert.notEqual(broken.hash, intact.hash);
  assert.ok(brokenGap.gap > 5, `the halves part: ${JSON.stringify(brokenGap)}`);
  // Moved apart, the halves span more of the row than the whole did.
  assert.ok(brokenGap.last - brokenGap.first > intactGap.last - intactGap.first);

  // The charts end at F_b, marked.
  const curves = await page.evaluate(() => { const c = window.tabletSim.getCurves(); return { f: Array.from(c.force_n), fb: c.breaking_force_n }; });
  assert.ok(Math.abs(curves.f[curves.f.length - 1] / fb - 1) < 1e-9, 'the curves end at F_b');
  const marks = await page.$$eval('#chart-displacement, #chart-radius, #chart-height', cs => cs.map(c => Number(c.dataset.breakingForce)));
  for (const m of marks) assert.ok(Math.abs(m / fb - 1) < 1e-9, `marker at ${m}`);

  // The readout and the spoken sentence.
  const shown = await page.$eval('#out-broken_at_n', dd => ({ label: dd.previousElementSibling.textContent, text: dd.textContent, value: Number(dd.dataset.value), hidden: dd.hidden }));
  assert.match(`${shown.label} ${shown.text}`, /^broken at [\d.]+ N$/i, JSON.stringify(shown));
  assert.equal(shown.value, fb);
  assert.equal(shown.hidden, false);
  await page.waitForFunction(() => /broken/i.test(document.getElementById('live').textContent), null, { timeout: 5000 });

  await setAndDraw(page, { az: 35, el: 20, cut: true });
  await page.screenshot({ path: join(ARTIFACTS, 'breaking-diametral-broken.png') });
  await page.locator('.charts').screenshot({ path: join(ARTIFACTS, 'breaking-charts.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('Play a crush in a diametral test loads to the breaking force and stops there, broken', async () => {
  const { page, errors, context } = await open(env, `${DIAMETRAL}&F=5`);
  const fb = (await getState(page)).outputs.breaking_force_n;
  // The maximum defaults to F_b, rounded up.
  const max = Number(await page.inputValue('#play-max'));
  assert.ok(max >= fb && max < fb * 1.001, `${max} vs ${fb}`);
  await page.selectOption('#play-speed', '16');
  await page.click('#play-toggle');
  await page.waitForFunction(() => document.getElementById('play-status').dataset.phase === 'max'
    && document.getElementById('play-toggle').getAttribute('aria-pressed') === 'false', null, { timeout: 30000 });
  const s = await getState(page);
  assert.equal(s.params.F, max);
  assert.equal(s.outputs.broken, true);
  assert.equal(await page.evaluate(() => window.tabletSim.crush.position), 40, 'no unloading half');
  assert.match(await page.textContent('#play-status'), /^Broken at [\d.]+ N: the tablet split/);
  // A step after the end starts a new crush from 0: the tablet is whole again.
  await page.click('#play-step');
  const again = await getState(page);
  assert.equal(await page.evaluate(() => window.tabletSim.crush.position), 1);
  assert.ok(again.params.F < max / 10 && again.outputs.broken === false, JSON.stringify(again.params));
  assert.deepEqual(errors, []);
  await context.close();
});

test('a biconvex tablet on its edge and along its axis', async () => {
  const { page, errors, context } = await open(env, '?preset=lactose-cylinder-4mm&shape=biconvex&test=diametral&explain=1');
  const s = await getState(page);
  assert.ok(s.outputs.breaking_force_n > 0);
  const stats = await canvasStats(page);
  assert.ok(stats.fraction > 0.02, `the tablet is drawn: ${stats.fraction}`);
  await page.screenshot({ path: join(ARTIFACTS, 'breaking-biconvex.png'), fullPage: true });
  await setAndDraw(page, { test: 'axial', F: 1 });
  await page.screenshot({ path: join(ARTIFACTS, 'breaking-biconvex-axial.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('the page shows what the state says applies: no batch for a sphere, no batch CSV axially, a biconvex law', async () => {
  // A sphere is loaded axially whatever test= says: no batch panel, no batch CSV.
  const sphere = await open(env, '?shape=sphere&test=diametral&batch=10');
  const batchShown = page => page.evaluate(() => !document.getElementById('batch').hidden || Boolean(document.getElementById('batch-run')));
  const csvShown = page => page.$eval('[data-export="batch-csv"]', b => !b.hidden);
  let s = await getState(sphere.page);
  assert.equal(s.ui.batch_panel, false);
  assert.equal(await batchShown(sphere.page), false, 'no batch control in an axial state');
  assert.equal(await csvShown(sphere.page), false);
  assert.equal(await sphere.page.$eval('.param[data-key="batch"]', e => e.dataset.why), 'shape');
  // The same link for a cylinder: the batch applies, its panel and CSV are there.
  await setAndDraw(sphere.page, { shape: 'cylinder', test: 'diametral', batch: 10 });
  await sphere.page.waitForSelector('#batch-run', { state: 'visible', timeout: 30000 });
  assert.equal(await csvShown(sphere.page), true);
  assert.deepEqual(sphere.errors, []);
  await sphere.context.close();

  // An axial cylinder with batch=3: no batch computed, no CSV of it.
  const axial = await open(env, '?shape=cylinder&batch=3');
  s = await getState(axial.page);
  assert.equal(s.outputs.batch, null);
  assert.equal(await csvShown(axial.page), false);
  assert.equal(await batchShown(axial.page), false);
  assert.equal(await axial.page.$eval('.param[data-key="batch"]', e => e.dataset.why), 'test');
  await axial.context.close();

  // A biconvex tablet's pinned law is its crown's, and Play does not end on the cylinder law.
  const bi = await open(env, '?preset=lactose-cylinder-4mm&shape=biconvex&F=1');
  await bi.page.click('#pin-button');
  const label = await bi.page.textContent('#pin-label');
  assert.match(label, /crown as a sphere/);
  assert.doesNotMatch(label, /Eq\. 1/);
  assert.match(await bi.page.textContent('#convention'), /^Yield point: /);
  await bi.page.selectOption('#play-speed', '16');
  await bi.page.click('#play-toggle');
  await bi.page.waitForFunction(() => document.getElementById('play-status').dataset.phase === 'done', null, { timeout: 30000 });
  const end = await bi.page.textContent('#play-status');
  assert.doesNotMatch(end, /cylinder law/);
  assert.equal(end, (await getState(bi.page)).ui.play.end.template);
  assert.deepEqual(bi.errors, []);
  await bi.context.close();
});

async function batchTable(page) {
  // The views show a change that came in a frame already shown with the next frame.
  await shown(page);
  return page.$$eval('#batch-table tbody tr:not([data-untested])', trs => trs.map(tr => [...tr.cells].map(c => c.dataset.value ?? c.textContent)));
}

test('Test 10 tablets crushes each one to its breaking force; the same link gives the same table', async () => {
  const { page, errors, context } = await open(env, `${DIAMETRAL}&seed=7`);
  assert.equal(await page.isVisible('#batch-run'), true);
  await page.selectOption('#play-speed', '16');
  // Every state the run passes through: each tablet ends broken at its own breaking force.
  await page.evaluate(() => {
    window.__seen = [];
    window.addEventListener('tablet-sim:change', e => {
      const o = e.detail.outputs;
      window.__seen.push({ tablet: e.detail.params.tablet, F: o.force_n, fb: o.breaking_force_n, broken: o.broken });
    });
  });
  await page.click('#batch-run');
  await page.waitForFunction(() => !window.tabletSim.batch.running && window.tabletSim.batch.tested === 10, null, { timeout: 120000 });
  const s = await getState(page);
  const batch = s.outputs.batch;
  assert.equal(batch.forces_n.length, 10);
  const seen = await page.evaluate(() => window.__seen);
  for (let i = 1; i <= 10; i++) {
    const mine = seen.filter(x => x.tablet === i);
    assert.ok(mine.length >= 2, `tablet ${i} ramped (${mine.length} states)`);
    assert.equal(mine[0].F, 0);
    const last = mine[mine.length - 1];
    assert.equal(last.F, batch.forces_n[i - 1]);
    assert.equal(last.broken, true);
    assert.ok(mine.slice(0, -1).every(x => !x.broken), `tablet ${i} intact below its F_b`);
  }
  const table = await batchTable(page);
  assert.equal(table.length, 10);
  table.forEach((row, i) => {
    assert.equal(Number(row[1]), batch.forces_n[i]);
    assert.equal(Number(row[2]), batch.tensile_mpa[i]);
  });
  const summary = await page.$eval('#batch-summary', e => e.textContent);
  assert.match(summary, /Breaking force \(n = 10\): mean [\d.]+ N, minimum [\d.]+ N, maximum [\d.]+ N\./);
  assert.match(summary, /Tensile strength: [\d.]+ MPa ± [\d.]+ MPa/);
  assert.doesNotMatch(await page.$eval('#batch', e => e.textContent), /hardness/i);
  // Mean, min and max as the forces give them.
  const mean = batch.forces_n.reduce((a, b) => a + b, 0) / 10;
  assert.ok(Math.abs(batch.mean_n / mean - 1) < 1e-12);
  assert.equal(batch.min_n, Math.min(...batch.forces_n));
  assert.equal(batch.max_n, Math.max(...batch.forces_n));
  await page.locator('#batch').screenshot({ path: join(ARTIFACTS, 'breaking-batch-table.png') });

  // The link has the batch and its seed: reopened, the same table, and a second run agrees.
  const link = await href(page);
  assert.match(link, /batch=10/);
  assert.match(link, /seed=7/);
  const again = await open(env, new URL(link).search);
  assert.deepEqual(await batchTable(again.page), table);
  await again.page.selectOption('#play-speed', '16');
  await again.page.evaluate(() => window.tabletSim.batch.run());
  assert.deepEqual(await batchTable(again.page), table);
  // Another seed, another batch.
  await setParams(again.page, { seed: 8 });
  assert.notDeepEqual(await batchTable(again.page), table);
  assert.deepEqual(again.errors, []);
  await again.context.close();
  assert.deepEqual(errors, []);
  await context.close();
});

test('under reduced motion each press crushes the next tablet in one step', async () => {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 900 }, reducedMotion: 'reduce' });
  const { page, errors } = await open(env, `${DIAMETRAL}&seed=3`, { context });
  await page.click('#batch-run');
  let s = await getState(page);
  assert.equal(s.params.tablet, 1);
  assert.equal(s.outputs.broken, true);
  assert.match(await page.textContent('#batch-run'), /tablet 2 of 10/);
  await page.click('#batch-run');
  s = await getState(page);
  assert.equal(s.params.tablet, 2);
  assert.equal(s.params.F, s.outputs.batch.forces_n[1]);
  assert.equal((await batchTable(page)).length, 2);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the three sphere laws agree below yield and differ above it', async () => {
  const { page, errors, context } = await open(env, '?preset=lactose-sphere');
  const first = (await getState(page)).outputs;
  const fy = first.yield_force_n;
  const at = async F => {
    const out = {};
    for (const law of ['antonyuk', 'thornton-ning', 'hertz']) {
      const s = await setParams(page, { law, F });
      assert.deepEqual(s.notices, [], `${law} at ${F} N`);
      assert.equal(s.params.F, F);
      assert.equal(s.outputs.law, law);
      out[law] = s.outputs.displacement_mm;
    }
    return out;
  };
  const below = await at(0.5 * fy);
  assert.ok(Math.abs(below['thornton-ning'] / below.hertz - 1) < 1e-9, JSON.stringify(below));
  assert.ok(Math.abs(below.antonyuk / below.hertz - 1) < 1e-9, JSON.stringify(below));
  // Twice the yield force: past yield, below every law's limit (a clamped force gives a notice).
  assert.ok(2 * fy < first.force_limit_n);
  const above = await at(2 * fy);
  const rel = (a, b) => Math.abs(a / b - 1);
  assert.ok(rel(above.antonyuk, above.hertz) > 1e-3, JSON.stringify(above));
  assert.ok(rel(above['thornton-ning'], above.hertz) > 1e-3, JSON.stringify(above));
  assert.ok(rel(above.antonyuk, above['thornton-ning']) > 1e-3, JSON.stringify(above));
  // Plastic flow makes the contact softer than Hertz: more displacement at the same force.
  assert.ok(above.antonyuk > above.hertz && above['thornton-ning'] > above.hertz);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the exports carry the new columns: state CSV and the batch CSV', async () => {
  const { page, errors, context } = await open(env, `${DIAMETRAL}&batch=10&seed=5&tablet=0`);
  let s = await setParams(page, { F: 0 });
  s = await setParams(page, { F: s.outputs.breaking_force_n });
  const csv = parseCsv((await downloadOf(page, '[data-export="csv"]')).text);
  const all = [...csv.comments, csv.header.join(',')].join('\n');
  for (const name of ['tensile_stress', 'breaking_force', 'broken', 'contact_radius', 'law']) {
    assert.match(all, new RegExp(name), `${name} in the CSV`);
  }
  assert.ok(all.includes(String(s.outputs.breaking_force_n)) || all.includes(s.outputs.breaking_force_n.toPrecision(6)), 'F_b in the CSV');

  assert.equal(await page.isVisible('[data-export="batch-csv"]'), true);
  const file = await downloadOf(page, '[data-export="batch-csv"]');
  assert.match(file.name, /batch.*\.csv$/);
  const b = parseCsv(file.text);
  assert.equal(b.rows.length, 10, file.text);
  const fcol = b.header.findIndex(h => /breaking_force/.test(h));
  const tcol = b.header.findIndex(h => /tensile/.test(h));
  assert.ok(fcol >= 0 && tcol >= 0, b.header.join(','));
  b.rows.forEach((r, i) => {
    assert.ok(Math.abs(Number(r[fcol]) / s.outputs.batch.forces_n[i] - 1) < 1e-6, `row ${i}`);
    assert.ok(Math.abs(Number(r[tcol]) / s.outputs.batch.tensile_mpa[i] - 1) < 1e-6, `row ${i}`);
  });
  assert.deepEqual(errors, []);
  await context.close();
});


test('axe-core finds no violations: a broken tablet, its batch, the explanation open', async () => {
  const { page, errors, context } = await open(env, `${DIAMETRAL}&batch=10&seed=2&explain=1`);
  const s = await getState(page);
  await setParams(page, { F: s.outputs.breaking_force_n });
  const violations = await audit(page);
  assert.deepEqual(violations, [], JSON.stringify(violations, null, 2));
  // High contrast too.
  await page.click('#contrast-button');
  const hc = await audit(page);
  assert.deepEqual(hc, [], JSON.stringify(hc, null, 2));
  assert.deepEqual(errors, []);
  await context.close();
});
