// Bad URL values: clamped or defaulted, listed in a visible, non-blocking notice that names each
// parameter and the value used; unknown keys listed; nothing from the URL ever becomes HTML.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, notices, getState, query, readouts, canvasStats } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

const finiteOutputs = o => ['displacement_mm', 'contact_radius_mm', 'pde_contact_radius_mm', 'height_mm', 'volume_mm3',
  'yield_force_n', 'yield_displacement_mm', 'force_max_n'].filter(k => !Number.isFinite(o[k]));

test('bad values and unknown keys are listed in a notice and replaced by safe values', async () => {
  const { page, errors, context } = await open(env, '?E=-5&nu=abc&F=1e12&shape=cube&bogus=1');
  const box = page.locator('#notices');
  assert.equal(await box.isVisible(), true, 'the notice is visible');
  assert.equal(await box.getAttribute('role'), 'status', 'announced, not blocking');
  assert.equal(await page.locator('#fatal').isHidden(), true);
  const list = await notices(page);
  const byKey = Object.fromEntries(list.map(n => [n.key, n.text]));
  assert.deepEqual(Object.keys(byKey).sort(), ['E', 'F', 'bogus', 'nu', 'shape'], JSON.stringify(list));

  const { params, outputs } = await getState(page);
  // Each line names the parameter, what was given and what was used instead, and says so on screen.
  assert.equal(params.E, 1, 'E clamped to its minimum');
  assert.match(byKey.E, /^E = -5 MPa .*used 1 MPa$/);
  assert.equal(params.nu, 0.28, 'nu falls back to the preset value');
  assert.match(byKey.nu, /^nu = "abc" .*used 0\.28$/);
  assert.equal(params.F, outputs.force_max_n, 'F clamped to the material maximum');
  // What was typed as typed (1e12, not 13 digits); the limit to 4 significant digits, while the
  // params keep it exact.
  const limit = Number(outputs.force_max_n.toPrecision(4));
  assert.ok(byKey.F.startsWith('F = 1e12 N') && byKey.F.endsWith(`used ${limit} N`), byKey.F);
  assert.equal(params.shape, 'sphere');
  assert.match(byKey.shape, /^shape = "cube" .*sphere, cylinder, biconvex, capsule, oval; used sphere$/);
  assert.match(byKey.bogus, /bogus/);

  // The page runs on the safe values: controls show them, the outputs are finite, the tablet drawn.
  assert.equal(Number(await page.$eval('#param-E-field', e => e.value)), 1);
  assert.equal(Number(await page.$eval('#param-nu-field', e => e.value)), 0.28);
  assert.equal(await page.$eval('#param-shape', e => e.value), 'sphere');
  assert.deepEqual(finiteOutputs(outputs), [], 'every output finite');
  const shown = await readouts(page);
  assert.equal(shown.displacement_mm, String(outputs.displacement_mm));
  assert.ok((await canvasStats(page)).fraction > 0.05, 'tablet drawn');
  // The URL is rewritten to the safe state; the unknown key is gone.
  const q = await query(page);
  assert.equal(q.E, '1'); assert.equal(q.nu, '0.28'); assert.equal(q.shape, 'sphere');
  assert.equal(q.F, String(outputs.force_max_n));
  assert.equal('bogus' in q, false);

  // Non-blocking: the notice can be dismissed, and the controls work with or without it.
  await page.click('#notices button');
  assert.equal(await box.isHidden(), true, 'dismissed');
  await page.fill('#param-F-field', String(outputs.force_max_n / 2));
  await page.press('#param-F-field', 'Enter');
  await page.waitForFunction(f => window.tabletSim.getState().params.F === f, outputs.force_max_n / 2);
  assert.equal(await readouts(page).then(r => Number(r.displacement_mm) < outputs.displacement_mm), true, 'less force, less displacement');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a notice shows its numbers to 4 significant digits in the page\'s language; the state keeps them exact', async () => {
  // The Kostrolith sphere's largest force, where it is flattened by its radius: 48.904… N.
  for (const [lang, limit] of [['en', '48.9'], ['de', '48,9']]) {
    const { page, errors, context } = await open(env, `?preset=kostrolith-sphere&F=150&lang=${lang}`);
    const byKey = Object.fromEntries((await notices(page)).map(n => [n.key, n.text]));
    assert.ok(byKey.F.startsWith('F = 150 N') && byKey.F.includes(`${limit} N`) && byKey.F.endsWith(`${limit} N`), `${lang}: ${byKey.F}`);
    const { params } = await getState(page);
    assert.ok(Math.abs(params.F - 48.90421562502642) < 1e-9, `the state keeps the exact limit: ${params.F}`);
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test('markup in URL values and keys is shown as text, never inserted as HTML', async () => {
  const { page, errors, context } = await open(env);
  const dialogs = [];
  page.on('dialog', d => { dialogs.push(d.message()); d.dismiss(); });
  const evil = '<img src=x onerror="window.__xss=1;alert(1)">';
  const q = new URLSearchParams({ E: evil, preset: '<script>window.__xss=2</script>', shape: '<svg onload=alert(3)>' });
  q.append('<b onmouseover=alert(4)>k</b>', '1');
  await page.goto(`${env.base}index.html?${q}`);
  await page.waitForFunction(() => document.body.dataset.ready === '1');
  const list = await notices(page);
  const byKey = Object.fromEntries(list.map(n => [n.key, n.text]));
  assert.ok(byKey.E.includes('"<img src=x onerror="window.__xss=1;alert'), `E notice shows the markup as text: ${byKey.E}`);
  assert.ok(byKey.preset.includes('<script>'), byKey.preset);
  assert.ok(byKey.shape.includes('<svg onload=alert(3)>'), byKey.shape);
  assert.ok(byKey['<b onmouseover=alert(4)>k</b>'].includes('<b onmouseover'), 'the unknown key is shown as text');
  assert.equal(await page.$$eval('#notices *', es => es.filter(e => !['STRONG', 'UL', 'LI', 'BUTTON'].includes(e.tagName)).length), 0,
    'the notice holds only its own elements');
  assert.equal(await page.locator('img, svg, b, iframe').count(), 0, 'no element created from the URL');
  // Only the page's own scripts, each a file (its policy allows no inline one, tools/csp.mjs): the
  // wasm's early compile, the module and the WebGL set-up.
  assert.deepEqual(await page.evaluate(() => [...document.scripts].map(s => s.src ? new URL(s.src).pathname : `inline: ${s.textContent.slice(0, 60)}`)),
    ['/www/boot-wasm.js', '/www/main.bundle.js', '/www/boot-gl.js'], 'only the page\'s own scripts');
  await page.hover('#notices');
  assert.equal(await page.evaluate(() => window.__xss), undefined, 'no script ran');
  assert.deepEqual(dialogs, [], 'no dialog opened');
  const { params, outputs } = await getState(page);
  assert.equal(params.E, 820, 'E falls back to the preset value');
  assert.equal(params.shape, 'sphere');
  assert.deepEqual(finiteOutputs(outputs), []);

  // The scripting API goes through the same path: markup comes back as a notice's text.
  // (Which fallback it uses is params::update's business; see api.test.mjs.)
  const r = await page.evaluate(v => window.tabletSim.setParams({ nu: v }), evil);
  assert.ok(r.params.nu >= 0 && r.params.nu <= 0.49, `nu ${r.params.nu} in range`);
  assert.ok(r.notices.some(n => n.key === 'nu' && n.message.includes('<img') && n.message.endsWith(`kept ${r.params.nu}`)), JSON.stringify(r.notices));
  assert.ok((await page.textContent('#notices')).includes('<img src=x'));
  assert.equal(await page.locator('img').count(), 0);
  assert.equal(await page.evaluate(() => window.__xss), undefined);
  assert.deepEqual(dialogs, []);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a malformed typed value keeps what was there and says so, at its field and looking refused', async () => {
  // E is under Advanced (issue 23): the link opens it, as a student would.
  const { page, errors, context } = await open(env, '?E=900&adv=1');
  const note = () => page.$eval('#param-E-understood', e => ({ text: e.textContent, refused: e.classList.contains('refused') }));
  const top = await page.evaluate(() => document.getElementById('app').getBoundingClientRect().top);
  for (const text of ['abc', '', '1e400']) {
    await page.fill('#param-E-field', text);
    await page.press('#param-E-field', 'Enter');
    const list = await notices(page);
    assert.equal(list.length, 1, `${JSON.stringify(text)}: ${JSON.stringify(list)}`);
    assert.deepEqual([list[0].key, list[0].at], ['E', 'field'], 'said at the field, not in the box');
    assert.match(list[0].text, /kept 900$/);
    assert.equal((await note()).refused, true, 'it looks refused');
    assert.equal((await getState(page)).params.E, 900);
    assert.equal(await page.$eval('#param-E-field', e => e.value), '900', 'the field shows the kept value');
  }
  // A decimal comma that can mean nothing else is read in English too; one that could be a
  // thousands separator is said, and the value kept.
  await page.fill('#param-E-field', '12,5');
  await page.press('#param-E-field', 'Enter');
  assert.equal((await getState(page)).params.E, 12.5);
  assert.deepEqual(await note(), { text: '12,5 → 12.5 MPa', refused: false }, 'an accepted value looks accepted');
  await page.fill('#param-E-field', '1,500');
  await page.press('#param-E-field', 'Enter');
  assert.equal((await getState(page)).params.E, 12.5);
  assert.match((await note()).text, /could be 1\.5 or 1500.*kept 12\.5$/);
  // The notices move nothing: the lab stays where it was.
  assert.equal(await page.evaluate(() => document.getElementById('app').getBoundingClientRect().top), top);
  assert.deepEqual(errors, []);
  await context.close();
});
