// What one source of truth fixed, as users see it (issue #11): the Custom material choice, a
// typed force past the slider's range, a change while the WebGL context is lost, notices that
// name each unknown key once and write numbers short, a failed export, and the shell's views
// built from the core's tables.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, getState, query, notices, canvasStats, frames, waitForFrameAfter } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

test('choosing "Custom material" keeps the values and says custom', async () => {
  const { page, errors, context } = await open(env);
  const before = await getState(page);
  await page.selectOption('#param-preset', 'custom');
  await page.waitForFunction(() => window.tabletSim.getState().params.preset === 'custom');
  const s = await getState(page);
  assert.equal(await page.$eval('#param-preset', e => e.value), 'custom');
  assert.equal(s.params.E, before.params.E);
  assert.equal(s.params.F, before.params.F);
  assert.equal((await query(page)).preset, 'custom');
  // It stays custom while the force moves, and a preset chosen again loads.
  await page.evaluate(() => window.tabletSim.setParams({ F: 1 }));
  assert.equal((await getState(page)).params.preset, 'custom');
  await page.selectOption('#param-preset', 'lactose-sphere');
  await page.waitForFunction(() => window.tabletSim.getState().params.preset === 'lactose-sphere');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a force typed past the slider is used, and the slider and charts grow to it', async () => {
  const { page, errors, context } = await open(env, '?E=500&nu=0.25&sy=30&r=0.5');
  const range = (await getState(page)).outputs.force_max_n;
  assert.ok(range < 3, `the slider's own range is ${range} N`);
  await page.fill('#param-F-field', '3');
  await page.press('#param-F-field', 'Enter');
  await page.waitForFunction(() => window.tabletSim.getState().params.F === 3);
  const s = await getState(page);
  assert.deepEqual(await notices(page), []);
  assert.ok(s.outputs.force_max_n >= 3, `slider range ${s.outputs.force_max_n}`);
  assert.equal(await page.$eval('#param-F-field', e => e.value), '3');
  // The slider's thumb is inside its track, not pinned at the end, and the chart's x range holds 3 N.
  const thumb = await page.$eval('#param-F', e => Number(e.value) / Number(e.max));
  assert.ok(thumb > 0 && thumb < 1, `thumb at ${thumb}`);
  const xmax = await page.evaluate(() => { const c = window.tabletSim.getCurves(); return c.force_n[c.force_n.length - 1]; });
  assert.ok(xmax >= 3, `curves up to ${xmax} N`);
  assert.ok(s.outputs.warnings.some(w => w.concerns.includes('displacement_mm')), 'flagged past small strain');
  assert.match(await page.$eval('#out-displacement_mm', e => e.textContent), /outside validity/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a change while the WebGL context is lost does no GPU work; the view comes back on restore', async () => {
  const { page, errors, context } = await open(env);
  const drawn = await canvasStats(page);
  // Lose the context and change resolution and shape in the same task, before the page has seen
  // the webglcontextlost event (isContextLost() is already true). The WebGL spec has a lost
  // context's create* calls return null; Chromium returns dead objects instead, so the spec's
  // answer is put in place here (three-d panics on it: `create_buffer().expect`).
  const during = await page.evaluate(() => {
    const gl = document.getElementById('view').getContext('webgl2');
    const proto = WebGL2RenderingContext.prototype;
    for (const name of ['createBuffer', 'createVertexArray', 'createTexture', 'createProgram', 'createShader', 'createFramebuffer', 'createRenderbuffer']) {
      const create = proto[name];
      proto[name] = function (...a) { return this.isContextLost() ? null : create.apply(this, a); };
    }
    const ext = gl.getExtension('WEBGL_lose_context');
    window.__ext = ext;
    ext.loseContext();
    const s = window.tabletSim.setParams({ res: 20, shape: 'cylinder' });
    return { lost: gl.isContextLost(), shape: s.params.shape, d: s.outputs.displacement_mm };
  });
  assert.equal(during.lost, true);
  assert.equal(during.shape, 'cylinder');
  assert.ok(during.d > 0);
  // More changes while lost: readouts and charts go on.
  await page.evaluate(() => window.tabletSim.setParams({ F: 50 }));
  assert.equal((await getState(page)).params.F, 50);
  assert.equal(await page.$eval('#fatal', e => e.hidden), true, 'no fatal error');
  const n = await frames(page);
  await page.evaluate(() => new Promise(r => {
    document.getElementById('view').addEventListener('webglcontextrestored', () => r(), { once: true });
    window.__ext.restoreContext();
  }));
  await waitForFrameAfter(page, n);
  const after = await canvasStats(page);
  assert.ok(after.fraction > 0.05, `the cylinder is drawn again (${after.differing} pixels)`);
  assert.notEqual(after.hash, drawn.hash, 'the new shape, not the old frame');
  assert.deepEqual(errors, []);
  await context.close();
});

test('notices name each unknown key once and write huge numbers short', async () => {
  const { page, errors, context } = await open(env, '?a=1&b=2&a=3&F=1e308');
  const shown = await notices(page);
  const unknown = shown.filter(n => n.text.startsWith('ignored unknown'));
  assert.equal(unknown.length, 1);
  assert.equal(unknown[0].text, 'ignored unknown parameter(s): a, b');
  const force = shown.find(n => n.key === 'F');
  assert.ok(force && force.text.includes('1e308') && force.text.length < 120, force?.text);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a failed export says so and downloads nothing', async () => {
  const { page, errors, context } = await open(env);
  let downloads = 0;
  page.on('download', () => { downloads++; });
  // An export that comes back empty (as a failure in the core would) is not downloaded.
  await page.evaluate(() => { HTMLCanvasElement.prototype.toBlob = function (cb) { cb(null); }; });
  await page.click('[data-export="png-view"]');
  await page.waitForFunction(() => [...document.querySelectorAll('#notices li')].some(l => l.dataset.key === 'export'));
  const n = (await notices(page)).find(x => x.key === 'export');
  assert.match(n.text, /png-view export failed.*nothing was downloaded/);
  // A download that does happen next, after the failed one: the browser reports downloads in
  // order, so once it is here, one from the failed export would have been counted before it.
  await page.evaluate(() => { delete HTMLCanvasElement.prototype.toBlob; });
  const next = page.waitForEvent('download');
  await page.click('[data-export="csv"]');
  assert.match((await next).suggestedFilename(), /\.csv$/);
  assert.equal(downloads, 1, 'only the export that worked downloaded');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the shell reads its tables from the core', async () => {
  const { page, errors, context } = await open(env, '?preset=lactose-cylinder-4mm');
  const r = await page.evaluate(async () => {
    const { Lab } = await import('./www/pkg/tablet_crushing_lab.js');
    const { parseShellKeys } = await import('./www/shellkeys.js');
    // The keys parseShellKeys reads from a link, recorded as it reads them (not a list restated).
    const read = new Set();
    const { get, has } = URLSearchParams.prototype;
    URLSearchParams.prototype.get = function (k) { read.add(k); return get.call(this, k); };
    URLSearchParams.prototype.has = function (k) { read.add(k); return has.call(this, k); };
    try { parseShellKeys('?embed=1&origin=a&show=b&lock=F'); } finally { Object.assign(URLSearchParams.prototype, { get, has }); }
    const probe = new Lab(undefined, '');
    const schema = probe.schema();
    probe.free();
    const legends = [...document.querySelectorAll('#control-form legend')].map(l => l.textContent);
    const dimmed = [...document.querySelectorAll('#control-form .param.not-applicable')].map(e => e.dataset.key);
    return {
      shell: [...read], rustShell: schema.shell_keys.map(k => k.key),
      legends, titles: schema.groups.filter(g => g.controls).map(g => g.title),
      // Not for a cylinder, or not for its axial test (the rows' `tests`).
      dimmed, notUsed: schema.params.filter(s => (!s.shapes.includes('cylinder') || (s.tests && !s.tests.includes('axial'))) && schema.groups.find(g => g.id === s.group).controls).map(s => s.key),
      dt: document.querySelector('#out-displacement_mm').previousElementSibling.textContent,
      label: window.tabletSim.getState && document.querySelector('#out-regime').textContent,
    };
  });
  // Both ways: a key only the page read would reach the parser as unknown; a key only Rust lists
  // would be passed over and then read by nothing.
  assert.deepEqual([...r.shell].sort(), [...r.rustShell].sort(), 'the shell keys the page reads from a link are the ones Rust passes over');
  assert.deepEqual(r.legends, r.titles);
  assert.deepEqual(r.dimmed.sort(), r.notUsed.sort(), 'the rows a cylinder in its axial test does not use are dimmed');
  assert.equal(r.dt, 'Platen stroke (shortening)');
  assert.equal(r.label, 'linear');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a crush to a maximum force past the slider plays to that force, and the charts hold its loop', async () => {
  const { page, errors, context } = await open(env, '?E=500&nu=0.25&sy=30&r=0.5&F=1&unload=3');
  const curves = await page.evaluate(() => { const c = window.tabletSim.getCurves(); return { top: c.force_n[c.force_n.length - 1] }; });
  assert.ok(curves.top >= 3, `the loading curves reach the loop's F_max: ${curves.top} N`);
  await page.fill('#play-max', '3');
  await page.dispatchEvent('#play-max', 'change');
  // Step through the whole crush: the maximum field keeps 3 N, the crush unloads from 3 N.
  const steps = await page.evaluate(() => window.tabletSim.crush.steps);
  for (let i = 0; i < steps; i++) await page.evaluate(() => window.tabletSim.crush.step(1));
  const s = await getState(page);
  assert.equal(await page.$eval('#play-max', e => e.value), '3');
  assert.equal(s.params.unload, 3);
  assert.equal(s.params.F, 0);
  assert.deepEqual(errors, []);
  await context.close();
});
