// The scripting API for course authors (README "Scripting API"): window.tabletSim.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, readouts, chartPoints, query } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

const OUTPUT_KEYS = ['displacement_mm', 'contact_radius_mm', 'height_mm', 'yield_force_n', 'yield_displacement_mm',
  'regime', 'volume_mm3', 'cells', 'warnings'];

test('tabletSim: ready, getState, setParams and the change event', async () => {
  const { page, errors, context } = await open(env);
  const s0 = await page.evaluate(async () => {
    const sim = await window.tabletSim.ready;
    return { same: sim === window.tabletSim, state: sim.getState() };
  });
  assert.equal(s0.same, true, 'ready resolves to the API');
  for (const k of OUTPUT_KEYS) assert.ok(k in s0.state.outputs, `outputs.${k}`);
  const o = s0.state.outputs;
  for (const k of ['displacement_mm', 'contact_radius_mm', 'height_mm', 'yield_force_n', 'yield_displacement_mm', 'volume_mm3']) {
    assert.equal(typeof o[k], 'number', k);
    assert.ok(Number.isFinite(o[k]) && o[k] > 0, `${k} = ${o[k]}`);
  }
  assert.ok(['elastic', 'elastic-plastic', 'linear'].includes(o.regime));
  assert.ok(Number.isInteger(o.cells) && o.cells > 0);
  assert.ok(Array.isArray(o.warnings) && o.warnings.every(w => typeof w.id === 'string' && typeof w.message === 'string'));
  assert.equal(s0.state.params.preset, 'kostrolith-sphere');
  // getState gives a copy: changing it changes nothing.
  assert.equal(await page.evaluate(() => { const s = window.tabletSim.getState(); s.outputs.displacement_mm = -1; s.params.F = -1; return window.tabletSim.getState().params.F; }), s0.state.params.F);

  // setParams returns the new state, fires the event once, and every view follows.
  const F = 7.5;
  const r = await page.evaluate(f => {
    const events = [];
    const on = e => events.push(e.detail);
    window.addEventListener('tablet-sim:change', on);
    const next = window.tabletSim.setParams({ F: f });
    window.removeEventListener('tablet-sim:change', on);
    return { next, events, state: window.tabletSim.getState() };
  }, F);
  assert.equal(r.next.params.F, F);
  assert.deepStrictEqual(r.next.outputs, r.state.outputs, 'the returned state is the current state');
  assert.deepEqual(r.next.notices, []);
  assert.deepStrictEqual(r.next.warnings, r.next.outputs.warnings);
  assert.equal(r.events.length, 1, 'one tablet-sim:change event');
  assert.equal(r.events[0].params.F, F);
  assert.equal(r.events[0].outputs.displacement_mm, r.next.outputs.displacement_mm);
  assert.ok(r.next.outputs.displacement_mm > o.displacement_mm, 'more force, more displacement');
  const shown = await readouts(page);
  for (const k of ['displacement_mm', 'contact_radius_mm', 'height_mm', 'yield_force_n', 'regime', 'volume_mm3', 'cells']) {
    assert.equal(shown[k], String(r.next.outputs[k]), `readout ${k}`);
  }
  assert.equal((await query(page)).F, String(F), 'URL follows');
  for (const c of await chartPoints(page)) assert.equal(Number(c.x), F, `${c.id} point`);
  assert.equal(await page.$eval('#param-F-field', e => Number(e.value)), F, 'the control follows');

  // Several keys at once, as in the README.
  const p = await page.evaluate(() => window.tabletSim.setParams({ F: 5, yield: 'paper' }));
  assert.equal(p.params.F, 5);
  assert.equal(p.params.yield, 'paper');
  assert.equal(p.outputs.convention, 'paper');
  assert.equal(await page.$eval('#param-yield', e => e.value), 'paper');

  // Bad values: notices naming each key, safe values, finite outputs, nothing thrown.
  const fmax = p.outputs.force_max_n;
  const bad = await page.evaluate(() => window.tabletSim.setParams({ F: 1e9, E: -5, yield: 'bogus', zzz: 1 }));
  const keys = bad.notices.map(n => n.key).sort();
  assert.deepEqual(keys, ['E', 'F', 'yield', 'zzz'], JSON.stringify(bad.notices));
  assert.equal(bad.params.E, 1, 'E clamped to its minimum');
  assert.equal(bad.params.yield, 'paper', 'an unknown convention keeps the current one');
  assert.ok(bad.notices.find(n => n.key === 'yield').message.endsWith('kept paper'));
  assert.equal(bad.params.F, bad.outputs.force_max_n, 'F clamped to the maximum');
  assert.ok(Number.isFinite(bad.outputs.displacement_mm) && Number.isFinite(bad.outputs.height_mm));
  for (const n of bad.notices) assert.match(n.message, /used|ignored|kept/, n.message);
  assert.equal(await page.locator('#notices').isVisible(), true, 'the notices are shown on the page too');
  assert.deepEqual((await page.$$eval('#notices li', l => l.map(e => e.dataset.key))).sort(), keys);
  const junk = await page.evaluate(() => [null, 'F=3'].map(arg => window.tabletSim.setParams(arg)));
  assert.deepEqual(junk.map(r => r.params.E), [1, 1], 'a non-object changes nothing');
  for (const r of junk) assert.match(r.notices.map(n => n.message).join(), /expects an object/, 'and says so');
  assert.ok(fmax > 0);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a malformed value in setParams keeps the current material value', async () => {
  const { page, context } = await open(env);
  const r = await page.evaluate(() => window.tabletSim.setParams({ E: 'abc' }));
  try {
    assert.equal(r.params.E, 820, `E: ${r.notices.map(n => n.message).join('; ')}`);
    assert.equal(r.params.nu, 0.28);
    const y = await page.evaluate(() => { window.tabletSim.setParams({ yield: 'paper' }); return window.tabletSim.setParams({ yield: 'bogus' }).params.yield; });
    assert.equal(y, 'paper', 'an unknown convention keeps the current one');
  } finally {
    await context.close();
  }
});

test('a call that throws leaves the lab working: a throwing getter, a proxy\'s trap, a view that throws (issue 31)', async () => {
  const { page, errors, context } = await open(env, '?preset=kostrolith-sphere&F=3');
  const r = await page.evaluate(() => {
    const sim = window.tabletSim;
    const getter = sim.setParams({ get F() { throw new Error('boom'); } });
    const trap = sim.setParams(new Proxy({}, { ownKeys() { throw new Error('trap'); } }));
    // A view of the teaching layer that throws on a change: the others and the next change go on.
    window.__tabletSimApp.onShown(() => { throw new Error('a broken view'); });
    const after = sim.setParams({ F: 2 });
    return {
      getter: getter.notices.map(n => n.code), trap: trap.notices.map(n => n.code),
      F: after.params.F, again: sim.setParams({ F: 2.5 }).params.F,
    };
  });
  assert.deepEqual(r.getter, ['update_unreadable']);
  assert.deepEqual(r.trap, ['update_unreadable']);
  assert.equal(r.F, 2);
  assert.equal(r.again, 2.5, 'the lab is not left borrowed');
  assert.equal(await page.evaluate(() => document.getElementById('out-force_n')?.dataset.value ?? window.tabletSim.getState().outputs.force_n), 2.5);
  // The broken view said so on the console; nothing else failed.
  assert.ok(errors.every(e => /a broken view/.test(e)), errors.join('\n'));
  await context.close();
});
