// Curve resampling (www/resample.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { resample } from '../../www/resample.js';

test('samples are returned exactly, values between them interpolated linearly', () => {
  const fs = [0, 1, 2, 4];
  const ys = [0, 10, 20, 0];
  assert.deepEqual(resample([0, 1, 2, 4], fs, ys), [0, 10, 20, 0]);
  assert.deepEqual(resample([0.5, 1.5, 3], fs, ys), [5, 15, 10]);
});

test('outside the sampled forces: null (a gap in the chart)', () => {
  assert.deepEqual(resample([-1, 5], [0, 1], [1, 2]), [null, null]);
  assert.deepEqual(resample([0, 1], [], []), [null, null]);
});

test('typed arrays, as Rust sends them', () => {
  const r = resample([0.25], new Float64Array([0, 1]), new Float64Array([4, 8]));
  assert.deepEqual(r, [5]);
});

test('repeated forces (a vertical step) take a sample, never NaN', () => {
  const r = resample([1, 1.5], [0, 1, 1, 2], [0, 1, 3, 4]);
  assert.ok([1, 3].includes(r[0]), `at the step: ${r[0]}`);
  assert.equal(r[1], 3.5);
});

test('a non-finite interpolation is null', () => {
  assert.deepEqual(resample([0.5], [0, 1], [0, Infinity]), [null]);
  assert.deepEqual(resample([0.5], [0, 1], [NaN, 1]), [null]);
});
