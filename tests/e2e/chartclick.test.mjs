// Clicking or dragging on a chart sets the force; the other charts, the readouts, the URL and the
// 3D view follow.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, readouts, chartPoints, getState, query, frames, waitForFrameAfter, canvasStats } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

/** The force at a fraction of the plot width, and the force one CSS pixel spans. */
async function forceAt(page, selector, frac) {
  await page.locator(selector).scrollIntoViewIfNeeded();
  const box = await page.locator(selector).boundingBox();
  const f = await page.evaluate(() => Array.from(window.tabletSim.getCurves().force_n));
  const [lo, hi] = [Math.min(...f), Math.max(...f)];
  return { x: box.x + frac * box.width, y: box.y + box.height / 2, F: lo + frac * (hi - lo), perPx: (hi - lo) / box.width };
}

async function assertFollows(page, expected, tol, label) {
  const s = await getState(page);
  assert.ok(Math.abs(s.params.F - expected) <= tol, `${label}: F = ${s.params.F}, expected ${expected} ± ${tol}`);
  for (const c of await chartPoints(page)) assert.equal(Number(c.x), s.params.F, `${label}: ${c.id} data-point-x`);
  const shown = await readouts(page);
  for (const k of ['displacement_mm', 'contact_radius_mm', 'height_mm', 'regime']) assert.equal(shown[k], String(s.outputs[k]), `${label}: ${k}`);
  assert.equal((await query(page)).F, String(s.params.F), `${label}: URL`);
  // The field shows F to 6 significant digits (www/format.js fieldNumber); the link keeps it exact.
  assert.equal(await page.$eval('#param-F-field', e => Number(e.value)), Number(s.params.F.toPrecision(6)), `${label}: typed field`);
  return s;
}

test('a click on the displacement chart sets the force; everything follows', async () => {
  const { page, errors, context } = await open(env);
  const s0 = await getState(page);
  const c0 = await canvasStats(page);
  const at = await forceAt(page, '#chart-displacement .u-over', 0.95);
  assert.ok(Math.abs(at.F - s0.params.F) > 20 * at.perPx, 'the click is far from the current force');
  const n = await frames(page);
  await page.mouse.click(at.x, at.y);
  await waitForFrameAfter(page, n);
  const s1 = await assertFollows(page, at.F, 1.5 * at.perPx, 'click');
  assert.ok(s1.outputs.displacement_mm > s0.outputs.displacement_mm);
  const c1 = await canvasStats(page);
  assert.notEqual(c1.hash, c0.hash, 'the 3D view follows');

  // A drag along the height chart: the force follows the pointer to where it is released.
  const a = await forceAt(page, '#chart-height .u-over', 0.2);
  const b = await forceAt(page, '#chart-height .u-over', 0.45);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.waitForFunction(f => Math.abs(window.tabletSim.getState().params.F - f) < window.tabletSim.getState().outputs.force_max_n / 100, a.F);
  await page.mouse.move(b.x, b.y, { steps: 6 });
  await page.mouse.up();
  await assertFollows(page, b.F, 1.5 * b.perPx, 'drag');
  assert.deepEqual(errors, []);
  await context.close();
});
