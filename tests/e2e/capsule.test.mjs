// Capsule and oval tablets end to end (issue 22 §3): a link opens a capsule on the breaking
// test, its readouts give Pitt & Heasley's (2013) σ_t and F_b, the approach and contact width
// are not shown (no law), the test menu does not apply (no axial law) and the explanation
// shows the formula and its source; the tablet breaks at F_b into two halves; a link with
// L < 1.7·D says why it was raised; the oval opens too. Screenshots go to test-results/
// (capsule-*.png, oval-*.png).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, canvasStats, getState, waitForFrameAfter, frames, notices, ARTIFACTS } from './harness.mjs';

// The capsule: D = 8, L = 16, t = 5, W = 3; a strong tablet so that 100 N holds.
const CAPSULE = '?shape=capsule&r=4&L=16&h=5&band=3&ts=2&test=diametral&F=100';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

/** σ_t per newton, Pitt & Heasley (2013), written here from the paper: D the short axis. */
const perNewton = (d, t, w) => (2 / 3) * 10 / (Math.PI * d * d) / (2.84 * t / d - 0.126 * t / w + 3.15 * w / d + 0.01);

async function setAndDraw(page, partial) {
  const n = await frames(page);
  const s = await page.evaluate(p => window.tabletSim.setParams(p), partial);
  await waitForFrameAfter(page, n);
  return s;
}

test('a capsule link opens on the breaking test with Pitt & Heasley\'s stress and breaks at F_b', async () => {
  const { page, errors, context } = await open(env, `${CAPSULE}&explain=1`);
  let s = await getState(page);
  assert.deepEqual(await notices(page), []);
  assert.equal(s.params.shape, 'capsule');
  assert.equal(s.params.L, 16);
  assert.equal(await page.evaluate(() => document.body.dataset.screen), 'breaking');
  const k = perNewton(8, 5, 3);
  assert.ok(Math.abs(s.outputs.tensile_stress_mpa / (100 * k) - 1) < 1e-9, `σ_t ${s.outputs.tensile_stress_mpa}`);
  assert.ok(Math.abs(s.outputs.breaking_force_n / (2 / k) - 1) < 1e-9, `F_b ${s.outputs.breaking_force_n}`);
  // The readouts the user sees: the stress and the breaking force; no approach, no contact width.
  const shown = await page.evaluate(() => Object.fromEntries(['tensile_stress_mpa', 'breaking_force_n', 'displacement_mm', 'contact_radius_mm']
    .map(key => { const dd = document.getElementById(`out-${key}`); return [key, dd && !dd.hidden && !dd.closest('[hidden]') ? dd.textContent : null]; })));
  assert.match(shown.tensile_stress_mpa, /MPa/, JSON.stringify(shown));
  assert.match(shown.breaking_force_n, /N/, JSON.stringify(shown));
  assert.equal(shown.displacement_mm, null, JSON.stringify(shown));
  assert.equal(shown.contact_radius_mm, null, JSON.stringify(shown));
  assert.equal(s.outputs.displacement_mm, null);
  // The warning says why, the test menu does not apply, the explanation has the formula.
  assert.ok(s.outputs.warnings.some(w => w.id === 'elongated-no-contact-law'), JSON.stringify(s.outputs.warnings));
  assert.equal(s.ui.not_used.test, 'shape');
  // No law gives its curves: no empty axes, and nothing that only draws on them (Compare, the
  // charts' PNG); a cylinder of the same width has them all again.
  const chartsShown = () => page.evaluate(() => ['.charts', '.tool-compare', '[data-export="png-charts"]']
    .map(sel => { const el = document.querySelector(sel); return !!el && !el.closest('[hidden]') && el.getBoundingClientRect().height > 0; }));
  assert.equal(s.ui.charts, false);
  assert.deepEqual(await chartsShown(), [false, false, false]);
  await setAndDraw(page, { shape: 'cylinder' });
  assert.deepEqual(await chartsShown(), [true, true, true]);
  assert.ok(await page.evaluate(() => document.getElementById('chart-displacement').getBoundingClientRect().width > 300),
    'the plots take their box again, not the least width they were built with while hidden');
  s = await setAndDraw(page, { shape: 'capsule', L: 16 });
  assert.deepEqual(await chartsShown(), [false, false, false]);
  // No test menu for it, and the line under the readouts says why.
  assert.equal(await page.evaluate(() => document.querySelector('.param[data-key="test"]').hidden), true);
  assert.match(await page.textContent('#convention'), /tested this way only: no exact or published law covers their axial contact/);
  assert.ok(s.ui.topics.includes('elongated') && !s.ui.topics.includes('line'), s.ui.topics.join());
  await page.waitForFunction(() => {
    const sec = document.querySelector('#explain-body [data-topic="elongated"]');
    return sec && !sec.hidden && sec.getBoundingClientRect().height > 0;
  }, null, { timeout: 15000 });
  const explained = await page.$eval('#explain-body [data-topic="elongated"]', e => e.textContent);
  await page.locator('#explain-body [data-topic="elongated"]').screenshot({ path: join(ARTIFACTS, 'capsule-explanation.png') });
  assert.match(explained, /Pitt & Heasley \(2013\)/);
  assert.match(explained, /1\.7/);
  // The breaking test's shape menu offers both elongated shapes.
  const offered = await page.evaluate(() => [...document.querySelectorAll('#param-shape option')].filter(o => !o.disabled).map(o => o.value));
  assert.ok(offered.includes('capsule') && offered.includes('oval'), offered.join());

  s = await setAndDraw(page, { az: 35, el: 25, cut: true });
  assert.equal(s.outputs.broken, false);
  const intact = await canvasStats(page);
  assert.ok(intact.fraction > 0.02, `the tablet is drawn: ${intact.fraction}`);
  await page.screenshot({ path: join(ARTIFACTS, 'capsule-diametral-intact.png') });

  s = await setAndDraw(page, { F: s.outputs.breaking_force_n });
  assert.equal(s.outputs.broken, true, 'broken at exactly F_b');
  const broken = await canvasStats(page);
  assert.notEqual(broken.hash, intact.hash);
  await page.waitForFunction(() => /broken/i.test(document.getElementById('live').textContent), null, { timeout: 5000 });
  await page.screenshot({ path: join(ARTIFACTS, 'capsule-diametral-broken.png') });
  // The crush (axial) offers no elongated shape: entering it takes the round tablet of its width.
  await page.click('#screen-tab-crush');
  await page.waitForFunction(() => document.body.dataset.screen === 'crush' && window.tabletSim.getState().params.test === 'axial');
  s = await getState(page);
  assert.equal(s.params.shape, 'cylinder');
  const crushMenu = await page.evaluate(() => [...document.querySelectorAll('#param-shape option')].filter(o => !o.disabled).map(o => o.value));
  assert.deepEqual(crushMenu, ['sphere', 'cylinder', 'biconvex']);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a capsule shorter than 1.7 widths is lengthened with a notice that says why; the oval opens and breaks', async () => {
  const short = await open(env, '?shape=capsule&r=4&L=10&test=diametral');
  const shown = await notices(short.page);
  assert.equal((await getState(short.page)).params.L, 13.6);
  assert.ok(shown.some(n => n.key === 'L' && /1\.7/.test(n.text) && /Pitt/.test(n.text)), JSON.stringify(shown));
  assert.deepEqual(short.errors, []);
  await short.context.close();

  const { page, errors, context } = await open(env, '?shape=oval&r=4&L=16&h=5&band=3&ts=2&F=50&az=35&el=25');
  let s = await getState(page);
  assert.equal(s.params.test, 'diametral');
  assert.ok(Math.abs(s.outputs.tensile_stress_mpa / (50 * perNewton(8, 5, 3)) - 1) < 1e-9);
  await page.screenshot({ path: join(ARTIFACTS, 'oval-diametral-intact.png') });
  s = await setAndDraw(page, { F: s.outputs.breaking_force_n });
  assert.equal(s.outputs.broken, true);
  await page.screenshot({ path: join(ARTIFACTS, 'oval-diametral-broken.png') });
  assert.deepEqual(errors, []);
  await context.close();
});
