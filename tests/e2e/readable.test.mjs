// Numbers a student can read, Play following the state and charts scaled to the task (issue 23,
// points 4–6): no float noise in the readouts, MCC diametral Play breaks the tablet after a
// switch from a sphere, the Kostrolith sphere's charts span a few times its yield, and the
// markers carry their values.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, getState, ARTIFACTS } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

/** Every readout and coefficient as it reads. */
const shownTexts = page => page.$$eval('#readouts dd:not([hidden]), #coefficients dd:not([hidden])', dds => dds.map(d => `${d.dataset.key}: ${d.textContent}`));

test('no float noise in the readouts at F = 0 and after a crush unloads', async () => {
  const { page, errors, context } = await open(env, '?preset=kostrolith-sphere&F=0');
  const noise = texts => texts.filter(t => /\de-\d/.test(t));
  const atZero = await shownTexts(page);
  assert.ok(atZero.length > 5, JSON.stringify(atZero));
  assert.deepEqual(noise(atZero), [], 'at F = 0');
  assert.match(atZero.find(t => t.startsWith('pde_contact_radius_mm')), /: 0 mm$/);
  // The API keeps the exact value (the round-off is there, the readout says 0).
  const o = (await getState(page)).outputs;
  assert.ok(Math.abs(o.pde_contact_radius_mm) < 1e-12, String(o.pde_contact_radius_mm));
  // A crush to 3 N and back to 0.
  await page.fill('#play-max', '3');
  await page.dispatchEvent('#play-max', 'change');
  await page.evaluate(() => { window.tabletSim.crush.step(40); window.tabletSim.crush.step(40); });
  const s = await getState(page);
  assert.equal(s.params.F, 0);
  assert.equal(s.params.unload, 3);
  const unloaded = await shownTexts(page);
  assert.deepEqual(noise(unloaded), [], 'after unloading');
  assert.deepEqual(errors, []);
  await context.close();
});

test('after switching from a sphere to MCC diametral, Play\'s maximum is past F_b and Play breaks the tablet', async () => {
  // The Lab screen offers both tests (issue 23).
  const { page, errors, context } = await open(env, '?preset=kostrolith-sphere&screen=lab');
  const before = await page.inputValue('#play-max');
  assert.equal(Number(before), (await getState(page)).ui.play.default_max_force_n);
  await page.selectOption('#param-preset', 'mcc-typical');
  await page.selectOption('#param-test', 'diametral');
  const s = await getState(page);
  const fb = s.outputs.breaking_force_n;
  assert.equal(s.params.test, 'diametral');
  const max = Number(await page.inputValue('#play-max'));
  assert.ok(max >= fb && max < fb * 1.001, `Play's maximum ${max} N (was ${before} N) vs F_b ${fb} N`);
  await page.selectOption('#play-speed', '16');
  await page.click('#play-toggle');
  await page.waitForFunction(() => document.getElementById('play-status').dataset.phase === 'max'
    && document.getElementById('play-toggle').getAttribute('aria-pressed') === 'false', null, { timeout: 30000 });
  assert.equal((await getState(page)).outputs.broken, true);
  assert.match(await page.textContent('#play-status'), /^Broken at /);
  // A maximum typed for this material and test stays while they do.
  await page.fill('#play-max', '5');
  await page.dispatchEvent('#play-max', 'change');
  await page.evaluate(() => window.tabletSim.setParams({ F: 1 }));
  assert.equal(await page.inputValue('#play-max'), '5');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the Kostrolith sphere\'s charts span a few times its yield, the yield marker says its force', async () => {
  const { page, errors, context } = await open(env, '?preset=kostrolith-sphere');
  const s = await getState(page);
  const fy = s.outputs.yield_force_n;
  const xmax = await page.evaluate(() => Math.max(...window.tabletSim.getCurves().force_n));
  assert.ok(xmax >= 3 * fy && xmax <= 6 * fy, `x range 0–${xmax} N for a ${fy} N yield`);
  assert.equal(xmax, s.outputs.force_max_n, 'the slider spans the charts\' range');
  assert.ok(s.params.F <= xmax);
  assert.equal(await page.$eval('#chart-displacement', c => c.dataset.yieldLabel), `yield ${Number(fy.toPrecision(4))} N`);
  await page.locator('.charts').screenshot({ path: join(ARTIFACTS, 'readable-kostrolith-charts.png') });
  // In German, with a decimal comma.
  const de = await open(env, '?preset=kostrolith-sphere&lang=de', { context });
  await de.page.waitForFunction(() => /,/.test(document.getElementById('chart-displacement').dataset.yieldLabel ?? ''), null, { timeout: 10000 });
  assert.match(await de.page.$eval('#chart-displacement', c => c.dataset.yieldLabel), /^Fließbeginn \d,\d+ N$/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the breaking test\'s charts end at F_b, its line labelled with its value', async () => {
  const { page, errors, context } = await open(env, '?preset=mcc-typical&test=diametral');
  const s = await getState(page);
  const fb = s.outputs.breaking_force_n;
  const xmax = await page.evaluate(() => Math.max(...window.tabletSim.getCurves().force_n));
  assert.ok(Math.abs(xmax / fb - 1) < 1e-9, `${xmax} vs ${fb}`);
  assert.ok(s.outputs.force_max_n > fb && s.outputs.force_max_n <= 1.9 * fb, `slider to ${s.outputs.force_max_n} N`);
  assert.equal(s.outputs.regime, s.outputs.warnings.some(w => w.id === 'diametral-plastic-contact') ? 'elastic-plastic' : 'elastic');
  await page.locator('.charts').screenshot({ path: join(ARTIFACTS, 'readable-mcc-diametral-charts.png') });
  // Its largest force is twice F_b rounded up to a readable number (issue 31: no more of F_b's
  // digits than the slider says).
  assert.ok(s.outputs.force_limit_n >= 2 * fb && s.outputs.force_limit_n < 3 * fb, `limit ${s.outputs.force_limit_n}`);
  assert.ok(String(s.outputs.force_limit_n).length <= 4, String(s.outputs.force_limit_n));
  assert.deepEqual(errors, []);
  await context.close();
});

test('a force typed past a limit of many digits: the field and its notice show rounded numbers, the link the exact one', async () => {
  const { page, errors, context } = await open(env, '?preset=kostrolith-sphere');
  const s = await getState(page);
  assert.ok(String(s.outputs.force_limit_n).length > 8, 'the limit has more digits than the field shows');
  await page.fill('#param-F-field', '500');
  await page.press('#param-F-field', 'Enter');
  await page.waitForFunction(l => window.tabletSim.getState().params.F === l, s.outputs.force_limit_n);
  assert.equal(await page.inputValue('#param-F-field'), String(Number(s.outputs.force_limit_n.toPrecision(6))));
  // Said under the field it was typed into (issue 31).
  const notice = await page.textContent('#param-F-understood');
  assert.match(notice, /outside/, notice);
  assert.doesNotMatch(notice, /\d\.\d{7,}/, notice);
  await page.waitForFunction(() => !document.body.dataset.urlPending);
  assert.match(await page.evaluate(() => location.search), new RegExp(`F=${String(s.outputs.force_limit_n).replace('.', '\\.')}`));
  assert.deepEqual(errors, []);
  await context.close();
});
