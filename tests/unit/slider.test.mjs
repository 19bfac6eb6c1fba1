// Slider position <-> value (www/controls.js): linear, logarithmic, integer, degenerate ranges.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { toSlider, fromSlider, SLIDER_STEPS, notUsedBecause } from '../../www/controls.js';

test('linear: ends, middle, clamped outside the range', () => {
  const spec = { log: false };
  assert.equal(toSlider(spec, 0, 10, 0), 0);
  assert.equal(toSlider(spec, 0, 10, 10), SLIDER_STEPS);
  assert.equal(toSlider(spec, 0, 10, 5), SLIDER_STEPS / 2);
  assert.equal(toSlider(spec, 0, 10, -3), 0);
  assert.equal(toSlider(spec, 0, 10, 42), SLIDER_STEPS);
  assert.equal(fromSlider(spec, -180, 180, SLIDER_STEPS / 2), 0);
  assert.equal(fromSlider(spec, 0, 10, SLIDER_STEPS), 10);
});

test('logarithmic: the middle is the geometric mean', () => {
  const spec = { log: true };
  assert.equal(toSlider(spec, 0.25, 8, Math.sqrt(0.25 * 8)), SLIDER_STEPS / 2);
  assert.equal(fromSlider(spec, 0.25, 8, SLIDER_STEPS / 2), Number(Math.sqrt(2).toPrecision(4)));
  assert.equal(fromSlider(spec, 0.25, 8, 0), 0.25);
  assert.equal(fromSlider(spec, 0.25, 8, SLIDER_STEPS), 8);
  // A log slider whose range starts at 0 falls back to linear.
  assert.equal(toSlider(spec, 0, 10, 5), SLIDER_STEPS / 2);
});

test('values are rounded: four significant figures, or whole numbers', () => {
  assert.equal(fromSlider({}, 0, 1, 333), 0.333);
  assert.equal(fromSlider({}, 0, 1234.5678, 1000), 1235);
  assert.equal(fromSlider({ integer: true }, 1, 8, 500), 5);
  assert.ok(Number.isInteger(fromSlider({ integer: true, log: true }, 4, 64, 123)));
});

test('round trip: a slider position survives value and back', () => {
  for (const spec of [{}, { log: true }]) {
    for (let s = 0; s <= SLIDER_STEPS; s += 37) {
      assert.equal(toSlider(spec, 1, 1000, fromSlider(spec, 1, 1000, s)), s, `${JSON.stringify(spec)} at ${s}`);
    }
  }
});

test('an empty or inverted range puts the slider at 0', () => {
  assert.equal(toSlider({}, 5, 5, 5), 0);
  assert.equal(toSlider({}, 5, 1, 3), 0);
});

test('a row not used says why, as the state says (state.ui.not_used: tests/views_applies.rs)', () => {
  const state = { params: { shape: 'sphere', test: 'diametral' }, ui: { not_used: { batch: 'shape', fric: 'shape' } } };
  assert.equal(notUsedBecause({ key: 'batch', shapes: ['cylinder', 'biconvex'], tests: ['diametral'] }, state), 'shape');
  assert.equal(notUsedBecause({ key: 'law', shapes: ['sphere', 'biconvex'], tests: ['axial'] }, state), null);
  assert.equal(notUsedBecause({ key: 'ts' }, { ui: { not_used: { ts: 'test' } } }), 'test');
});
