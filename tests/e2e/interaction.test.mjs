// Dragging the force slider (mouse and keyboard) moves everything a student sees: the readouts,
// the charts' current point, the URL and the tablet on the canvas.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import {
  start, open, canvasStats, readouts, chartPoints, getState, query, frames, waitForFrameAfter,
  waitForForceChange, sliderPoint,
} from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

/** What a user sees, in one snapshot. */
async function seen(page) {
  const since = await frames(page);
  await waitForFrameAfter(page, since - 1);
  return {
    state: await getState(page),
    readouts: await readouts(page),
    points: await chartPoints(page),
    query: await query(page),
    canvas: await canvasStats(page),
    slider: Number(await page.$eval('#param-F', e => e.value)),
    field: await page.$eval('#param-F-field', e => e.value),
  };
}

/** Checks that every view shows the state's force and outputs. */
function assertConsistent(s, label) {
  const { params, outputs } = s.state;
  assert.equal(s.query.F, String(params.F), `${label}: URL F`);
  assert.equal(Number(s.field), Number(params.F.toPrecision(6)), `${label}: typed field shows F to 6 digits`);
  for (const p of s.points) assert.equal(Number(p.x), params.F, `${label}: ${p.id} data-point-x`);
  for (const k of ['displacement_mm', 'contact_radius_mm', 'height_mm', 'regime', 'volume_mm3']) {
    assert.equal(s.readouts[k], String(outputs[k]), `${label}: readout ${k}`);
  }
  assert.ok(s.canvas.fraction > 0.05, `${label}: tablet drawn (${(s.canvas.fraction * 100).toFixed(1)} % of the canvas)`);
}

test('a mouse drag of the force slider moves readouts, chart point, URL and canvas', async () => {
  const { page, errors, context } = await open(env);
  const before = await seen(page);
  assertConsistent(before, 'before');
  const fmax = before.state.outputs.force_max_n;
  assert.ok(fmax > before.state.params.F, 'default force below the maximum');

  // Grab the thumb where it is, drag it to 80 % of the track in small moves, release.
  const from = await sliderPoint(page, '#param-F', before.slider);
  const to = await sliderPoint(page, '#param-F', 800);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 12 });
  await page.mouse.up();
  await waitForForceChange(page, before.state.params.F);
  const after = await seen(page);
  assertConsistent(after, 'after the drag');

  // The thumb went where the mouse went (± 2 slider steps), and F is that slider position's force.
  assert.ok(Math.abs(after.slider - 800) <= 2, `slider at ${after.slider}, expected ≈ 800`);
  assert.equal(after.state.params.F, Number((after.slider / 1000 * fmax).toPrecision(4)));
  assert.ok(after.state.params.F > before.state.params.F * 1.1, `F ${before.state.params.F} → ${after.state.params.F} N`);

  // More force: more displacement, larger contact, lower tablet, all shown.
  const o0 = before.state.outputs; const o1 = after.state.outputs;
  assert.ok(o1.displacement_mm > o0.displacement_mm, `displacement ${o0.displacement_mm} → ${o1.displacement_mm}`);
  assert.ok(o1.contact_radius_mm > o0.contact_radius_mm, `contact radius ${o0.contact_radius_mm} → ${o1.contact_radius_mm}`);
  assert.ok(o1.height_mm < o0.height_mm, `height ${o0.height_mm} → ${o1.height_mm}`);
  assert.notEqual(after.readouts.displacement_mm, before.readouts.displacement_mm);
  assert.notEqual(await page.$eval('#out-displacement_mm', e => e.textContent), '', 'the readout shows text');

  // The tablet on the canvas changed (flatter, more contact), and stays drawn.
  assert.notEqual(after.canvas.hash, before.canvas.hash, 'canvas pixels changed');
  assert.notEqual(after.canvas.differing, before.canvas.differing, 'the drawn area changed');
  assert.deepEqual(errors, []);
  await context.close();
});

test('arrow keys on the force slider step the force and everything follows', async () => {
  const { page, errors, context } = await open(env);
  const before = await seen(page);
  const fmax = before.state.outputs.force_max_n;
  await page.focus('#param-F');
  for (let i = 0; i < 25; i++) await page.keyboard.press('ArrowRight');
  await page.waitForFunction(s => Number(document.getElementById('param-F').value) === s, before.slider + 25);
  const up = await seen(page);
  assertConsistent(up, 'after 25 × ArrowRight');
  assert.equal(up.slider, before.slider + 25);
  assert.equal(up.state.params.F, Number(((before.slider + 25) / 1000 * fmax).toPrecision(4)));
  assert.ok(up.state.outputs.displacement_mm > before.state.outputs.displacement_mm);
  assert.notEqual(up.canvas.hash, before.canvas.hash, 'canvas pixels changed');

  // Home goes to zero force: no displacement, the full undeformed height.
  await page.keyboard.press('Home');
  await waitForForceChange(page, up.state.params.F);
  const zero = await seen(page);
  assertConsistent(zero, 'after Home');
  assert.equal(zero.state.params.F, 0);
  assert.equal(zero.state.outputs.displacement_mm, 0);
  assert.ok(Math.abs(zero.state.outputs.height_mm - 2 * zero.state.params.r) < 1e-6 * zero.state.params.r,
    `undeformed sphere height ${zero.state.outputs.height_mm} = 2 r = ${2 * zero.state.params.r}`);
  assert.notEqual(zero.canvas.hash, up.canvas.hash, 'canvas pixels changed');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a mouse drag on the 3D view turns the tablet (the view is not covered)', async () => {
  const { page, errors, context } = await open(env);
  const before = await seen(page);
  const box = await page.locator('#view').boundingBox();
  const cx = box.x + box.width / 2; const cy = box.y + box.height / 2;
  assert.deepEqual(await page.evaluate(([x, y]) => document.elementFromPoint(x, y).id, [cx, cy]), 'view', 'the canvas receives the pointer');
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 60, cy + 20, { steps: 6 });
  await page.mouse.up();
  await page.waitForFunction(az => window.tabletSim.getState().params.az !== az, before.state.params.az);
  const after = await seen(page);
  // Half a degree per pixel (the mouse moves in whole pixels, so ± 0.5°).
  assert.ok(Math.abs(after.state.params.az - (before.state.params.az - 30)) <= 0.5, `azimuth ${after.state.params.az}`);
  assert.ok(Math.abs(after.state.params.el - (before.state.params.el + 10)) <= 0.5, `elevation ${after.state.params.el}`);
  assert.equal(after.query.az, String(after.state.params.az), 'URL follows the view');
  assert.notEqual(after.canvas.hash, before.canvas.hash, 'canvas pixels changed');
  assert.deepStrictEqual(after.state.outputs, before.state.outputs, 'turning the view changes no output');
  assert.deepEqual(errors, []);
  await context.close();
});
