// Each of the four Table 1 presets loads from the Material select: the right shape and material
// in the controls, sensible readouts, a drawn tablet, no console errors.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, readouts, chartPoints, getState, query, frames, waitForFrameAfter, canvasStats } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

// Table 1 of the paper (the core's presets).
const PRESETS = [
  { id: 'lactose-sphere', shape: 'sphere', r: 0.1, E: 2080, nu: 0.30 },
  { id: 'lactose-cylinder-4mm', shape: 'cylinder', r: 4, E: 3570, nu: 0.12 },
  { id: 'lactose-cylinder-5mm', shape: 'cylinder', r: 5, E: 2640, nu: 0.21 },
  { id: 'kostrolith-sphere', shape: 'sphere', r: 0.7, E: 820, nu: 0.28 },
];

test('each preset loads with its shape, material and sensible readouts', async () => {
  const { page, errors, context } = await open(env);
  for (const p of PRESETS) {
    const since = await frames(page);
    await page.selectOption('#param-preset', p.id);
    await page.waitForFunction(id => window.tabletSim.getState().params.preset === id, p.id);
    await waitForFrameAfter(page, since);
    const { params, outputs: o } = await getState(page);
    const label = p.id;

    // The controls and the URL show the preset's material.
    assert.equal(params.shape, p.shape, `${label}: shape`);
    assert.equal(await page.$eval('#param-shape', e => e.value), p.shape, `${label}: shape select`);
    assert.equal(await page.$eval('#param-preset', e => e.value), p.id, `${label}: preset select`);
    for (const k of ['r', 'E', 'nu']) {
      assert.equal(params[k], p[k], `${label}: ${k}`);
      assert.equal(Number(await page.$eval(`#param-${k}-field`, e => e.value)), p[k], `${label}: ${k} field`);
    }
    const q = await query(page);
    assert.equal(q.preset, p.id, `${label}: URL preset`);
    assert.equal(q.shape, p.shape, `${label}: URL shape`);

    // Sensible numbers: a positive force below the maximum, a squashed but not flattened tablet.
    assert.ok(params.F > 0 && params.F <= o.force_max_n, `${label}: F = ${params.F} of ${o.force_max_n} N`);
    const h0 = p.shape === 'sphere' ? 2 * p.r : params.h;
    assert.ok(o.displacement_mm > 0 && o.displacement_mm < 0.5 * h0, `${label}: displacement ${o.displacement_mm} mm`);
    assert.ok(o.height_mm < h0 && o.height_mm > 0.5 * h0, `${label}: height ${o.height_mm} mm of ${h0}`);
    assert.ok(o.contact_radius_mm > 0 && o.contact_radius_mm <= 1.5 * p.r, `${label}: contact radius ${o.contact_radius_mm} mm`);
    assert.ok(Math.abs(o.volume_mm3 / o.initial_volume_mm3 - 1) < 0.05,
      `${label}: volume ${o.volume_mm3} of ${o.initial_volume_mm3} mm³ conserved within 5 %`);
    assert.ok(o.cells > 0 && Number.isInteger(o.cells), `${label}: cells ${o.cells}`);
    if (p.shape === 'cylinder') {
      assert.equal(o.regime, 'linear', `${label}: the Ahmat law is linear`);
      assert.equal(o.yield_force_n, null, `${label}: no yield force`);
      assert.equal(await page.locator('#out-yield_force_n').isHidden(), true, `${label}: yield readout hidden`);
      assert.match(await page.textContent('#convention'), /Ahmat/);
      assert.equal(await page.locator('#param-h').evaluate(e => e.closest('.param').classList.contains('not-applicable')), false);
    } else {
      assert.ok(['elastic', 'elastic-plastic'].includes(o.regime), `${label}: regime ${o.regime}`);
      assert.equal(o.regime, params.F > o.yield_force_n ? 'elastic-plastic' : 'elastic', `${label}: regime matches F vs F_y`);
      assert.ok(o.yield_force_n > 0 && o.yield_displacement_mm > 0, `${label}: yield point`);
      assert.match(await page.textContent('#convention'), /^Yield point: /);
    }

    // What is shown is what the state says; the charts mark the current force.
    const shown = await readouts(page);
    for (const k of ['displacement_mm', 'contact_radius_mm', 'height_mm', 'regime', 'volume_mm3', 'cells']) {
      assert.equal(shown[k], String(o[k]), `${label}: readout ${k}`);
    }
    for (const c of await chartPoints(page)) assert.equal(Number(c.x), params.F, `${label}: ${c.id} point`);
    assert.equal(await page.$eval('#notices', e => e.hidden), true, `${label}: no notices`);
    const canvas = await canvasStats(page);
    assert.ok(canvas.fraction > 0.05, `${label}: tablet drawn (${(canvas.fraction * 100).toFixed(1)} %)`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});
