// Other pure helpers of the shell and the teaching layer: orbit, the crush's positions, file
// names, the explanation's topics, the embed snippet, the chart table.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { orbitRanges, orbitStep } from '../../www/orbit.js';
import { embedSnippet } from '../../www/share.js';
import { interactiveScaleFor } from '../../www/resolution.js';
import { CHARTS, chartSeries, READOUTS, unloadingCurvesMatch } from '../../www/tables.js';
import { paramsAt, phaseText, STEPS } from '../../www/teach/play.js';
import { topicsFor } from '../../www/teach/explain.js';
import { tableRows } from '../../www/teach/datatables.js';
import { nudgedForce } from '../../www/teach/keys.js';
import { pinLabel } from '../../www/teach/pin.js';
import { spokenState } from '../../www/teach/marks.js';

// The rows of Lab.paramTable() the orbit uses (as src/params.rs gives them).
const TABLE = [
  { key: 'az', kind: 'number', min: -180, max: 180 },
  { key: 'el', kind: 'number', min: -85, max: 85 },
  { key: 'zoom', kind: 'number', min: 0.25, max: 8, log: true },
];

test('orbit ranges come from the parameter table; a missing row is an error', () => {
  assert.deepEqual(orbitRanges(TABLE), { az: [-180, 180], el: [-85, 85], zoom: [0.25, 8] });
  assert.throws(() => orbitRanges(TABLE.slice(1)), /az/);
});

test('orbit: azimuth wraps, elevation and zoom are clamped, values rounded', () => {
  const r = orbitRanges(TABLE);
  const p = { az: 170, el: 80, zoom: 7 };
  assert.deepEqual(orbitStep(p, 20, 10, 2, r), { az: -170, el: 85, zoom: 8 });
  assert.deepEqual(orbitStep({ az: -175, el: -80, zoom: 0.3 }, -10, -10, 0.5, r), { az: 175, el: -85, zoom: 0.25 });
  assert.deepEqual(orbitStep({ az: 10, el: 0, zoom: 1 }, 0.123, 0.456, 1.23456, r), { az: 10.1, el: 0.5, zoom: 1.23 });
  assert.equal(orbitStep({ az: 0, el: 0, zoom: 1 }, 720, 0, 1, r).az, 0);
});

test('interactive scale: 1 within budget, at least the minimum, less for costlier frames', () => {
  assert.equal(interactiveScaleFor(5, 1, 4), 1);
  const a = interactiveScaleFor(12, 2, 10);
  const b = interactiveScaleFor(24, 2, 22);
  assert.ok(a < 1 && b < a, `${a} ${b}`);
  assert.equal(interactiveScaleFor(100, 10, 90), 0.3);
  assert.equal(interactiveScaleFor(100, 6, 94), 0.3);
});

test('embed snippet: the state in embed mode, attribute-escaped', () => {
  const s = embedSnippet('https://x.org', '/lab/', 'F=3&preset="a"');
  assert.ok(s.startsWith('<iframe src="https://x.org/lab/?F=3&amp;preset=&quot;a&quot;&amp;embed=1"'), s);
});

test('a crush: loads to F_max at the half, unloads to 0 at the end', () => {
  assert.deepEqual(paramsAt(0, 10), { F: 0, unload: 0 });
  assert.deepEqual(paramsAt(STEPS / 4, 10), { F: 5, unload: 0 });
  assert.deepEqual(paramsAt(STEPS / 2, 10), { F: 10, unload: 0 });
  assert.deepEqual(paramsAt(STEPS * 3 / 4, 10), { F: 5, unload: 10 });
  assert.deepEqual(paramsAt(STEPS, 10), { F: 0, unload: 10 });
  assert.match(phaseText(0, {}, 10), /^Ready/);
  assert.match(phaseText(STEPS, { shape: 'cylinder' }, 10), /returned to its initial height/);
});

test('chart series per shape and convention; every chart has a main point', () => {
  const sphere = { shape: 'sphere', yield: 'continuous' };
  assert.deepEqual(chartSeries(CHARTS[0], sphere).map(s => s.key), ['displacement_mm']);
  assert.deepEqual(chartSeries(CHARTS[0], { ...sphere, yield: 'paper' }).map(s => s.key), ['displacement_mm', 'hertz_displacement_mm']);
  assert.deepEqual(chartSeries(CHARTS[1], { shape: 'cylinder' }).map(s => s.key), ['pde_contact_radius_mm']);
  for (const params of [sphere, { shape: 'cylinder' }]) {
    for (const c of CHARTS) assert.equal(chartSeries(c, params).filter(s => s.point === 'main').length, 1);
  }
  assert.equal(new Set(READOUTS.map(r => r.key)).size, READOUTS.length, 'readout keys are unique');
});

test('unloading curves belong to the curves and the force they were made for', () => {
  assert.equal(unloadingCurvesMatch('k1|unload=sphere=12.5', 'k1', 12.5), true);
  assert.equal(unloadingCurvesMatch('k1|unload=sphere=12.5', 'k2', 12.5), false);
  assert.equal(unloadingCurvesMatch('k1|unload=sphere=12.5', 'k1', 2.5), false);
});

test('explanation topics, data table rows, nudges, pin labels, the spoken state', () => {
  const t = topicsFor({ shape: 'sphere', regime: 'elastic', branch: 'loading' });
  assert.equal(t.hertz && t.yield && !t.plastic && !t.cylinder && t.pde, true);
  assert.equal(topicsFor({ shape: 'cylinder', regime: 'elastic', branch: 'loading' }).cylinder, true);
  assert.deepEqual(tableRows([...Array(25).keys()]), [0, 10, 20, 24]);
  assert.equal(nudgedForce(9.5, 10, 0.1), 10);
  assert.equal(nudgedForce(0.5, 10, -0.1), 0);
  assert.equal(pinLabel({ preset: 'mcc', shape: 'sphere', yield: 'paper' }, id => id.toUpperCase()), 'pinned: MCC, paper');
  assert.equal(pinLabel({ preset: 'custom', shape: 'cylinder', E: 1200 }, id => id), 'pinned: custom cylinder, E 1200 MPa, Eq. 1');
  const o = { force_n: 5, shape: 'sphere', displacement_mm: 0.01, contact_radius_mm: 0.2, regime: 'elastic-plastic', branch: 'unloading',
    warnings: [{ id: 'sphere-large-strain' }] };
  assert.equal(spokenState(o), 'Force 5 N, displacement 0.01 mm, contact radius 0.2 mm, elastic–plastic, unloading, outside the small-strain range of the law.');
});
