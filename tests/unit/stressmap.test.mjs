// The stress map's rules (www/teach/stressmap.js): which field a state has, what a hidden value
// leaves of it, the link's stress=, the colour scales and the legend's ticks.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { fieldOf, readStressKey, colour, ticks, level, componentOf, COMPONENT_IDS } from '../../www/teach/stressmap.js';

const disc = (outputs = {}, params = {}) => ({
  params: { shape: 'cylinder', test: 'diametral', r: 5, nu: 0.3, ...params },
  outputs: { contact_radius_mm: 0.2, centre_tension_mpa: 1.2, tensile_stress_mpa: 1.21, tablet_strength_mpa: 2, broken: false, ...outputs },
});
const sphere = (outputs = {}, params = {}) => ({
  params: { shape: 'sphere', test: 'axial', r: 5, nu: 0.3, ...params },
  outputs: { branch: 'loading', peak_pressure_mpa: 100, max_shear_mpa: 31, max_shear_depth_mm: 0.05, force_n: 10, yield_force_n: 2, ...outputs },
});

test('a flat round tablet in the breaking test has the disc; a sphere loaded axially the Hertz field', () => {
  assert.equal(fieldOf(disc()).kind, 'disc');
  assert.deepEqual([fieldOf(disc()).halfWidthMm, fieldOf(disc()).radiusMm, fieldOf(disc()).centreMpa], [0.2, 5, 1.2]);
  assert.equal(fieldOf(sphere()).kind, 'hertz');
  assert.equal(fieldOf(sphere()).p0Mpa, 100);
});

test('other shapes, a flat cylinder squeezed axially and the unloading branch say why there is no map', () => {
  assert.equal(fieldOf(disc({}, { shape: 'biconvex' })).why, 'stress.none_shape');
  assert.equal(fieldOf(disc({}, { shape: 'capsule' })).why, 'stress.none_shape');
  assert.equal(fieldOf(disc({}, { test: 'axial' })).why, 'stress.none_flat');
  assert.equal(fieldOf(sphere({ branch: 'unloading' })).why, 'stress.none_unloading');
  assert.equal(fieldOf({ params: { shape: 'imported', test: 'axial' }, outputs: {} }).kind, null);
});

test('a hidden figure (null in the state) leaves the field without its MPa; a hidden size or ν without a map', () => {
  const hidden = fieldOf(disc({ centre_tension_mpa: null, tensile_stress_mpa: null, tablet_strength_mpa: null }));
  assert.equal(hidden.kind, 'disc');
  assert.deepEqual([hidden.centreMpa, hidden.fellNewtonMpa, hidden.strengthMpa], [null, null, null]);
  assert.equal(fieldOf(sphere({ peak_pressure_mpa: null })).p0Mpa, null);
  assert.equal(fieldOf(disc({ contact_radius_mm: null })).why, 'stress.none_hidden');
  assert.equal(fieldOf(sphere({}, { nu: null })).why, 'stress.none_hidden');
});

test("the link's stress= opens the map with a component, a toggle's value, or says what it did not know", () => {
  assert.deepEqual(readStressKey(null), { on: false, component: null, unknown: null });
  assert.deepEqual(readStressKey('sy'), { on: true, component: 'sy', unknown: null });
  assert.deepEqual(readStressKey(' 1 '), { on: true, component: null, unknown: null });
  assert.deepEqual(readStressKey('off'), { on: false, component: null, unknown: null });
  assert.deepEqual(readStressKey('x'.repeat(100)), { on: true, component: null, unknown: 'x'.repeat(40) });
  assert.equal(componentOf('disc', 'sz').id, 'sx', "a component of the other field: the field's first");
  assert.equal(componentOf('hertz', 'sz').id, 'sz');
  assert.deepEqual(COMPONENT_IDS, ['sx', 'sy', 'shear', 'sz', 'sr', 'st']);
});

test('the diverging scale is white at zero, orange for tension, purple for compression, clamped; the shear scale runs dark to yellow', () => {
  assert.deepEqual(colour(0, 1, true), [247, 247, 247]);
  const [r, , b] = colour(0.8, 1, true);
  assert.ok(r > 150 && b < 60, 'tension is orange');
  const [r2, , b2] = colour(-0.8, 1, true);
  assert.ok(b2 > r2, 'compression is purple');
  assert.deepEqual(colour(5, 1, true), colour(1, 1, true));
  assert.deepEqual(colour(-5, 1, true), [45, 0, 75]);
  assert.deepEqual(colour(0, 1, false), [0, 32, 77]);
  assert.deepEqual(colour(1, 1, false), [255, 234, 70]);
  assert.equal(colour(NaN, 1, true), null);
  assert.equal(colour(1, 0, true), null);
  // Lightness rises with the shear (readable in grey too).
  const light = v => colour(v, 1, false).reduce((a, c) => a + c, 0);
  for (let v = 0.1; v <= 1; v += 0.1) assert.ok(light(v) > light(v - 0.1));
});

test("the legend's ticks span the scale; the levels of the iso-lines step at each quarter", () => {
  assert.deepEqual(ticks(2, true), [-2, -1, 0, 1, 2]);
  assert.deepEqual(ticks(2, false), [0, 0.5, 1, 1.5, 2]);
  assert.equal(level(0.49, 0.25), 1);
  assert.equal(level(0.5, 0.25), 2);
  assert.equal(level(-0.1, 0.25), -1);
  assert.equal(level(NaN, 0.25), null);
});
