// Other pure helpers of the shell and the teaching layer: orbit, the crush's positions, file
// names, the explanation's topics, the embed snippet, the chart table.
import './core.mjs';
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { orbitRanges, orbitStep } from '../../www/orbit.js';
import { embedSnippet, embedLink, screenKey, frameSize, pageBase } from '../../www/builder.js';
import { interactiveScaleFor } from '../../www/resolution.js';
import { seriesStyle } from '../../www/series.js';
import { phaseText, STEPS } from '../../www/teach/play.js';
import { topicsFor } from '../../www/teach/explain.js';
import { tableRows } from '../../www/teach/datatables.js';
import { nudgedForce } from '../../www/teach/keys.js';
import { pinLabel } from '../../www/teach/pin.js';
import { spokenState } from '../../www/teach/marks.js';
import { loadCatalogue } from '../../www/i18n.js';

// The English page's texts, as an English page loads them (www/i18n/en.js is loaded on demand).
await loadCatalogue('en');

// The parameter rows the orbit uses (lab.schema().params, as src/params.rs gives them).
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

test('embed snippet: the state in embed mode, attribute-escaped, fullscreen allowed', () => {
  // (embedSnippet moved from share.js to builder.js and takes the built link and the size.)
  const s = embedSnippet(embedLink('https://x.org/lab/', 'F=3&preset="a"'));
  assert.ok(s.startsWith('<iframe src="https://x.org/lab/?F=3&amp;preset=&quot;a&quot;&amp;embed=1"'), s);
  assert.match(s, / width="800" height="600" style="border:0;max-width:100%" title="Tablet Crushing Lab" allow="fullscreen" allowfullscreen loading="lazy"><\/iframe>$/);
  const t = embedSnippet('https://x.org/?a=<b>', { width: 640, height: 480 });
  assert.ok(t.startsWith('<iframe src="https://x.org/?a=&lt;b&gt;" width="640" height="480"'), t);
});

test('embed link: show= and lock= only when chosen; sizes clamped', () => {
  assert.equal(embedLink('https://x.org/', 'F=3'), 'https://x.org/?F=3&embed=1');
  assert.equal(embedLink('https://x.org/', 'F=3', { screen: 'lab' }), 'https://x.org/?F=3&embed=1&screen=lab');
  const axial = { ui: { screens: { home: 'crush' } } };
  assert.equal(screenKey('crush', axial), null, 'the state opens on its own screen: no key');
  assert.equal(screenKey('lab', axial), 'lab');
  assert.equal(embedLink('https://x.org/', 'F=3', { show: ['play', 'export'], lock: ['F', 'E'] }),
    'https://x.org/?F=3&embed=1&show=play,export&lock=F,E');
  assert.equal(embedLink('https://x.org/', 'F=3', { show: [], lock: [] }), 'https://x.org/?F=3&embed=1&show=');
  // The link's hide= (as opened) stays in the frame's link.
  assert.equal(embedLink('https://x.org/', 'F=3', { lock: ['E'], hide: ['E', 'sy'] }), 'https://x.org/?F=3&embed=1&lock=E&hide=E,sy');
  // The page's own origin= (who may script it by messages) is kept in the frame's link.
  assert.equal(embedLink('https://x.org/', 'F=3', { origin: ['https://lms.example.edu'] }),
    'https://x.org/?F=3&embed=1&origin=https%3A%2F%2Flms.example.edu');
  // A page opened from disk has no origin ("null"): the link is its file address.
  assert.equal(pageBase('file:///home/t/tablet-crushing-lab.html?F=2#x'), 'file:///home/t/tablet-crushing-lab.html');
  assert.equal(pageBase('https://x.org/courses/lab/index.html?F=2'), 'https://x.org/courses/lab/index.html');
  assert.equal(frameSize('640', 'width'), 640);
  assert.equal(frameSize('', 'width'), 800);
  assert.equal(frameSize('abc', 'height'), 600);
  assert.equal(frameSize('10', 'height'), 150);
  assert.equal(frameSize('99999', 'width'), 4000);
});

test('a crush says what it does at its start and its end (its forces are the core\'s: src/session/drive.rs)', () => {
  const play = { loads_only: false, ready: { template: 'Ready.', args: {} }, end: { template: 'Back at {h}.', args: { h: { number: 3, unit: 'mm' } } } };
  assert.equal(phaseText(0, { outputs: {}, ui: { play } }, 10), 'Ready.');
  assert.equal(phaseText(STEPS, { outputs: {}, ui: { play } }, 10), 'Back at 3 mm.');
});

test('series style: the first of a chart solid, later ones thinner and dashed, the reference grey', () => {
  assert.deepEqual(seriesStyle({ role: 'model' }, 0), { stroke: '#0072B2', width: 2 });
  assert.deepEqual(seriesStyle({ role: 'pde' }, 0), { stroke: '#D55E00', width: 2 });
  assert.deepEqual(seriesStyle({ role: 'pde' }, 1), { stroke: '#D55E00', width: 1.5, dash: [4, 3] });
  assert.deepEqual(seriesStyle({ role: 'reference' }, 1), { stroke: '#999999', width: 1.5, dash: [6, 4] });
});

test('explanation topics, data table rows, nudges, pin labels, the spoken state', () => {
  // The state's topics (src/views/applies.rs), as a set.
  const t = topicsFor({ ui: { topics: ['hertz', 'yield', 'pde'] } });
  assert.equal(t.has('hertz') && t.has('yield') && !t.has('plastic') && !t.has('cylinder') && t.has('pde'), true);
  assert.deepEqual(tableRows([...Array(25).keys()]), [0, 10, 20, 24]);
  assert.equal(nudgedForce(9.5, 10, 0.1), 10);
  assert.equal(nudgedForce(0.5, 10, -0.1), 0);
  // What and which law are the state's (ui.pin, ui.law: the core's texts, tests/views_applies.rs),
  // their numbers filled here.
  const pinned = (what, args, law) => ({ ui: { pin: { template: what, args }, law: { template: law, args: {} } } });
  assert.equal(pinLabel(pinned('{preset}', { preset: 'MCC' }, 'Eq. 5 as printed (paper)')), 'pinned: MCC, Eq. 5 as printed (paper)');
  assert.equal(pinLabel(pinned('custom {shape}, E {E} MPa', { shape: 'cylinder', E: 1234.5678 }, 'Eq. 1')), 'pinned: custom cylinder, E 1235 MPa, Eq. 1');
  // The parts as the core gives them (state.spoken), numbers formatted here.
  const state = {
    outputs: { force_n: 5, displacement_mm: 0.012345, contact_radius_mm: 0.2 },
    spoken: [{ phrase: 'Force', key: 'force_n', unit: 'N' }, { phrase: 'displacement', key: 'displacement_mm', unit: 'mm' },
      { phrase: 'contact radius', key: 'contact_radius_mm', unit: 'mm' }, { text: 'elastic–plastic' }, { text: 'unloading' }],
  };
  assert.equal(spokenState(state), 'Force 5 N, displacement 0.01235 mm, contact radius 0.2 mm, elastic–plastic, unloading.');
  // A number the readouts read as 0 (float noise, src/views/readable.rs) is said as 0 too.
  const noisy = { ...state, outputs: { ...state.outputs, contact_radius_mm: 9.861e-32 }, readouts: [{ key: 'contact_radius_mm', value: 0 }] };
  assert.equal(spokenState(noisy), 'Force 5 N, displacement 0.01235 mm, contact radius 0 mm, elastic–plastic, unloading.');
});
