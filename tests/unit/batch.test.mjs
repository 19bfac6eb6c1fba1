// The batch panel's pure helpers: the result rows and the pharmacopoeia summary (the ramp to a
// tablet's breaking force is the core's: src/session/drive.rs).
import './core.mjs';
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { batchRows, batchSize, summaryText, verdictText, useEnglish } from '../../www/teach/batch.js';
import { EN_BATCH } from '../../www/i18n/en-batch.js';
import { loadCatalogue } from '../../www/i18n.js';

useEnglish(EN_BATCH);

// The English page's texts, as an English page loads them (www/i18n/en.js is loaded on demand).
await loadCatalogue('en');

const BATCH = {
  forces_n: [101.5, 98.25, 110], tensile_mpa: [2.03, 1.965, 2.2],
  mean_n: 103.25, min_n: 98.25, max_n: 110, tensile_mean_mpa: 2.065, tensile_sd_mpa: 0.1216,
};

test('rows list tablet number, force and tensile strength, the first `count` only', () => {
  assert.deepEqual(batchRows(BATCH), [
    { tablet: 1, force_n: 101.5, tensile_mpa: 2.03, standing: null },
    { tablet: 2, force_n: 98.25, tensile_mpa: 1.965, standing: null },
    { tablet: 3, force_n: 110, tensile_mpa: 2.2, standing: null },
  ]);
  assert.equal(batchRows(BATCH, 2).length, 2);
  assert.deepEqual(batchRows(null), []);
  // A column the link hides comes empty from the core: its cells are null, the rows still there.
  const hidden = { ...BATCH, forces_n: [], mean_n: null, min_n: null, max_n: null, count: 3 };
  assert.equal(batchSize(hidden), 3);
  assert.deepEqual(batchRows(hidden, 2), [
    { tablet: 1, force_n: null, tensile_mpa: 2.03, standing: null },
    { tablet: 2, force_n: null, tensile_mpa: 1.965, standing: null },
  ]);
});

test('the summary says breaking force (mean, minimum, maximum) and tensile strength mean ± SD', () => {
  const s = summaryText(BATCH);
  assert.match(s, /Breaking force \(n = 3\): mean 103\.3 N, minimum 98\.25 N, maximum 110 N\./);
  assert.match(s, /Tensile strength: 2\.065 MPa ± 0\.1216 MPa \(mean ± SD\)\./);
  assert.doesNotMatch(s, /hardness/i);
  assert.equal(summaryText({ ...BATCH, forces_n: [] }), '');
});

test('the summary leaves out the sentence of a quantity the link hides (hide=)', () => {
  const units = { force: 'N', stress: 'MPa' };
  const noForce = summaryText(BATCH, units, { force: true });
  assert.doesNotMatch(noForce, /103\.3|98\.25|Breaking force/);
  assert.match(noForce, /^Tensile strength: 2\.065 MPa/);
  const noTensile = summaryText(BATCH, units, { tensile: true });
  assert.doesNotMatch(noTensile, /2\.065|Tensile/);
  assert.match(noTensile, /mean 103\.3 N/);
});

test('the summary gives the force\'s SD and RSD; none for one tablet or where the core hides them', () => {
  // The sample SD (n − 1) of 101.5, 98.25, 110 N, worked by hand: 6.068 N; 100 · 6.068 / 103.25.
  const b = { ...BATCH, sd_n: 6.0677, rsd_pct: 5.8767 };
  assert.match(summaryText(b), /Standard deviation 6\.068 N, relative standard deviation 5\.877 %\./);
  assert.doesNotMatch(summaryText({ ...b, sd_n: null, rsd_pct: null }), /Standard deviation/);
  const one = { forces_n: [100], tensile_mpa: [2], mean_n: 100, min_n: 100, max_n: 100, sd_n: 0, rsd_pct: 0, tensile_mean_mpa: 2, tensile_sd_mpa: 0 };
  assert.doesNotMatch(summaryText(one), /Standard deviation/);
});

test('the verdict: the limits, meets or not by the rule it names, and the count the pharmacopoeias ask for', () => {
  const judged = (standing, spec) => ({ ...BATCH, count: 10, forces_n: Array(10).fill(100), ...spec, standing, meets: standing.every(s => s === 'within'), within: standing.filter(s => s === 'within').length });
  const all = Array(10).fill('within');
  const ok = verdictText(judged(all, { lower_n: 60, upper_n: 120, nominal_n: 90 }));
  assert.match(ok, /^Specification: each tablet from 60 N to 120 N\. Nominal 90 N\. Meets the specification: all 10 tablets are within the limits\./);
  assert.match(ok, /Ph\. Eur\. 2\.9\.8 \(10 tablets\) and USP <1217> \(at least 6\) say how to test, and set none\./);
  assert.doesNotMatch(ok, /this batch has/);
  const out = ['below', ...Array(7).fill('within'), 'above', 'above'];
  assert.match(verdictText(judged(out, { lower_n: 60, upper_n: 120 })), /Does not meet the specification: 3 of 10 tablets are outside the limits \(1 below, 2 above\)\./);
  assert.match(verdictText(judged(all, { lower_n: 60 })), /^Specification: each tablet at least 60 N\./);
  assert.match(verdictText(judged(all, { upper_n: 120 })), /^Specification: each tablet at most 120 N\./);
  // Six tablets: below Ph. Eur.'s 10, said; no specification, nothing said.
  const six = { ...judged(all.slice(0, 6), { lower_n: 60 }), count: 6, forces_n: Array(6).fill(100) };
  assert.match(verdictText(six), /Ph\. Eur\. 2\.9\.8 asks for 10 tablets and USP <1217> at least 6; this batch has 6\./);
  assert.equal(verdictText({ ...BATCH, count: 10 }), '');
  // A verdict the link hides (the core's meets null): the limits only.
  const hidden = verdictText({ ...judged([], { lower_n: 60, upper_n: 120 }), meets: null, within: null });
  assert.equal(hidden, 'Specification: each tablet from 60 N to 120 N.');
});

test('the breaking force of the curves: a number or a one-value column; none for axial curves', async () => {
  const { breakingForce } = await import('../../www/charts.js');
  assert.equal(breakingForce({ breaking_force_n: 123.5 }), 123.5);
  assert.equal(breakingForce({ breaking_force_n: new Float64Array([80]) }), 80);
  assert.equal(breakingForce({ force_n: [0, 1] }), null);
  assert.equal(breakingForce({ breaking_force_n: null }), null);
  assert.equal(breakingForce({ breaking_force_n: NaN }), null);
});

test('Play a crush in a diametral test: loads only, ends with the sentence the state gives', async () => {
  const { phaseText, STEPS } = await import('../../www/teach/play.js');
  // state.ui.play as the core gives it (src/views/applies.rs; its choices: tests/views_applies.rs).
  const text = (id, template, args = {}) => ({ id, template, args });
  const play = {
    loads_only: true, default_max_force_n: 50.48,
    ready: text('ui.play_ready_diametral', 'Ready: loads across the diameter.'),
    end: text('ui.play_broken', 'Broken at {force}: split.', { force: { number: 50.4721, unit: 'N' } }),
  };
  const intact = { outputs: { broken: false, force_n: 20 }, ui: { play } };
  const broken = { outputs: { broken: true, force_n: 50.48 }, ui: { play } };
  assert.equal(phaseText(0, intact, 50.48), 'Ready: loads across the diameter.');
  assert.match(phaseText(STEPS / 4, intact, 50.48), /^Loading: 20 N of 50\.48 N/);
  // Broken before the maximum: the end sentence at once; its number in the page's format (4 digits).
  assert.equal(phaseText(STEPS / 4, broken, 50.48), 'Broken at 50.47 N: split.');
  assert.equal(phaseText(STEPS / 2, broken, 50.48), 'Broken at 50.47 N: split.');
  // A crush that loads and unloads says the end sentence only at the end.
  const both = { outputs: { broken: false, force_n: 0, displacement_mm: 0.1 }, ui: { play: { ...play, loads_only: false, end: text('x', 'Unloaded.') } } };
  assert.match(phaseText(STEPS / 2, both, 10), /^At the maximum force/);
  assert.match(phaseText(STEPS * 3 / 4, both, 10), /^Unloading/);
  assert.equal(phaseText(STEPS, both, 10), 'Unloaded.');
});

test('Play\'s maximum follows the material and the test, and keeps a maximum typed for them', async () => {
  const { takesDefault } = await import('../../www/teach/play.js');
  const state = basis => ({ outputs: { force_limit_n: 100 }, ui: { play: { basis, default_max_force_n: 50.48 } } });
  const mcc = state('mcc|diametral');
  assert.equal(takesDefault(NaN, undefined, mcc), true, 'an empty field');
  assert.equal(takesDefault(3.44, 'kostrolith|axial', mcc), true, 'written for another material: re-derived');
  assert.equal(takesDefault(3.44, 'mcc|axial', mcc), true, 'written for another test: re-derived');
  assert.equal(takesDefault(30, 'mcc|diametral', mcc), false, 'typed for this material and test: kept');
  // A typed value the core took (lab.playMax validates it when typed) stays.
  assert.equal(takesDefault(130, 'mcc|diametral', mcc), false);
  assert.equal(takesDefault(0, 'mcc|diametral', mcc), true);
});

test('the charts\' force axis is the core\'s range (curves.force_range_n), else the data\'s', async () => {
  const { forceAxis } = await import('../../www/charts.js');
  assert.deepEqual(forceAxis(250, 0, 219.9), [0, 250]);
  assert.deepEqual(forceAxis(undefined, 0, 20), [0, 20]);
  assert.deepEqual(forceAxis(0, 0, 20), [0, 20]);
});
