// Prepared exercises (issue 12, item 5; issue 23, item 7): lock= disables the locked controls
// ("set by the course author") and every input of the page itself respects it (slider keys, [ ],
// chart clicks, window.tabletSim.setParams), a refusal said in the key's note, not in a box over
// the lab; a played crush with F locked is the author's (0 → the locked force → 0, ending at the
// locked force); disabled controls look disabled; lock= and show= stay in the page's links; the Embed
// dialog builds such links (panels, locks, size, live preview, snippet, link); axe finds nothing
// in embed mode with the builder open. (That the host page can still set a locked key, through
// app.apply(…, { source: 'host' }), is tests/unit/lock.test.mjs; the message API will call it.)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, getState, notices, query, href, ARTIFACTS } from './harness.mjs';
import { axeViolations } from './axe.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

const F = async page => (await getState(page)).params.F;
const settle = page => page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));

test('lock=F: the force controls are disabled and say so; keys, chart clicks, play and setParams leave F', async () => {
  const { page, errors, context } = await open(env, '?F=2&lock=F');
  for (const s of ['#param-F', '#param-F-field']) {
    assert.equal(await page.$eval(s, e => e.disabled), true, `${s} disabled`);
    assert.match(await page.$eval(s, e => e.getAttribute('aria-describedby')), /\bparam-F-locked\b/);
  }
  assert.equal(await page.locator('#param-F-locked').textContent(), 'set by the course author');
  assert.equal(await page.locator('#param-F-locked').isVisible(), true);
  // Other controls are not locked.
  assert.equal(await page.$eval('#param-E', e => e.disabled), false);

  await page.locator('#param-F').focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('PageUp');
  await page.locator('#param-F-field').press('Enter');
  await page.locator('#copy-link').focus();
  await page.keyboard.press(']');
  await page.keyboard.press('}');
  await settle(page);
  assert.equal(await F(page), 2, 'slider keys and ] } leave F');
  // Said in the force's own note (highlighted), not in the notice box.
  assert.deepEqual(await notices(page), []);
  assert.equal(await page.locator('#param-F-locked').textContent(), 'F is set by the course author');
  assert.equal(await page.$eval('#param-F-locked', e => e.classList.contains('refused') && e.getAttribute('role')), 'status');

  const over = await page.locator('#chart-displacement .u-over').boundingBox();
  await page.mouse.click(over.x + over.width * 0.7, over.y + over.height / 2);
  await page.mouse.move(over.x + over.width * 0.2, over.y + over.height / 2);
  await settle(page);
  assert.equal(await F(page), 2, 'a chart click leaves F');
  assert.equal(await page.$eval('#chart-displacement', c => c.dataset.pointX), '2');

  // A played crush with F locked is the author's: to the locked force and back, ending there.
  assert.equal(await page.$eval('#play-toggle', b => b.disabled), false);
  assert.equal(await page.$eval('#play-max', b => [b.disabled, b.value].join()), 'true,2');
  assert.match(await page.locator('#play-locked').textContent(), /set by the course author: Play crushes the tablet to 2 N and back/);
  await page.evaluate(() => {
    window.seen = [];
    window.addEventListener('tablet-sim:change', e => window.seen.push([e.detail.params.F, e.detail.params.unload]));
  });
  await page.keyboard.press('.');
  assert.ok((await F(page)) > 0 && (await F(page)) < 2, 'one step of the crush loads it');
  // To the maximum, then to the end (a step stops at the maximum).
  await page.evaluate(() => { window.tabletSim.crush.step(200); window.tabletSim.crush.step(200); });
  await settle(page);
  const seen = await page.evaluate(() => window.seen);
  assert.equal(Math.max(...seen.map(([f]) => f)), 2, 'the crush reaches the locked force');
  assert.ok(seen.some(([f, u]) => f === 0 && u === 2), 'and unloads to 0');
  assert.deepEqual(seen.at(-1), [2, 0], 'it ends at the locked force');
  assert.equal(await F(page), 2);
  assert.match(await page.locator('#play-status').textContent(), /Back at the force set: 2 N\.$/);
  assert.deepEqual(await notices(page), [], 'no refusal: the crush may set the force');

  // The page's own scripting API: the locked key is dropped with a notice, the rest applies.
  const r = await page.evaluate(() => window.tabletSim.setParams({ F: 1, az: 12 }));
  assert.equal(r.params.F, 2);
  assert.equal(r.params.az, 12);
  assert.deepEqual(r.notices, [{ key: 'F', message: 'F is set by the course author', code: 'locked', args: { key: 'F' } }]);
  assert.deepEqual(await notices(page), []);
  assert.equal(await page.locator('#param-F-locked').textContent(), 'F is set by the course author');
  // A material choice keeps the locked force (a preset sets its own force otherwise).
  const p = await page.evaluate(() => window.tabletSim.setParams({ preset: 'lactose-sphere' }));
  assert.equal(p.params.preset, 'lactose-sphere');
  assert.equal(p.params.F, 2);
  assert.deepEqual(errors, []);
  await context.close();
});

test('lock=E also locks the material choice; unknown lock names get a notice', async () => {
  const { page, errors, context } = await open(env, '?lock=E,Fx');
  for (const s of ['#param-E', '#param-E-field', '#param-preset', '#param-shape']) assert.equal(await page.$eval(s, e => e.disabled), true, `${s}`);
  assert.equal(await page.$eval('#param-F', e => e.disabled), false);
  assert.deepEqual(await notices(page), [{ key: 'lock', text: 'lock: unknown parameter "Fx" ignored' }]);
  const before = await getState(page);
  const r = await page.evaluate(() => window.tabletSim.setParams({ shape: 'cylinder', E: 5 }));
  assert.deepEqual(r.params, before.params);
  assert.deepEqual(r.notices.map(n => n.message), ['shape is set by the course author (it would change E)', 'E is set by the course author']);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a share link from a locked, embedded page keeps lock= and show=', async () => {
  const { page, errors, context } = await open(env, '?embed=1&lock=F,yield&show=play,export,charts', { viewport: { width: 800, height: 600 } });
  await page.evaluate(() => window.tabletSim.setParams({ az: 20 }));
  const q = await query(page);
  assert.equal(q.az, '20');
  assert.equal(q.lock, 'F,yield');
  assert.equal(q.show, 'play,export,charts');
  assert.equal(q.embed, '1');
  // The link reopens locked.
  const again = await open(env, `?${new URLSearchParams(q)}`.replace(/%2C/g, ','), { context, viewport: { width: 800, height: 600 } });
  assert.equal(await again.page.$eval('#param-F', e => e.disabled), true);
  assert.equal(await again.page.locator('#play').isVisible(), true);
  assert.deepEqual([...errors, ...again.errors], []);
  await context.close();
});

/** Opens the Embed dialog and waits for its preview to show the built link. */
async function openBuilder(page) {
  await page.click('#embed-button');
  await page.locator('#embed-dialog').waitFor({ state: 'visible' });
  return previewOf(page);
}
async function previewOf(page) {
  // The preview follows the dialog after a delay, link and size at once: wait for both, since a
  // size alone does not change the link (an earlier preview may already show the final link).
  await page.waitForFunction(() => {
    const f = document.getElementById('embed-preview');
    const [, w, h] = document.getElementById('embed-snippet').value.match(/width="(\d+)" height="(\d+)"/) || [];
    return f?.getAttribute('src') === document.getElementById('embed-link').value && f.style.width === `${w}px` && f.style.height === `${h}px`;
  }, null, { timeout: 5000 });
  const frame = await (await page.$('#embed-preview')).contentFrame();
  await frame.waitForFunction(() => document.body?.dataset.ready === '1', null, { timeout: 30000 });
  return frame;
}

test('the Embed dialog builds a link: panels, locks and size; preview, snippet with allow="fullscreen", link that reopens so', async () => {
  const { page, errors, context } = await open(env, '?F=2.5', { viewport: { width: 1200, height: 900 } });
  let frame = await openBuilder(page);
  // Defaults: the default panels, nothing locked, 800 × 600: the link is today's embed link.
  assert.equal(await page.$eval('#embed-link', e => e.value), `${await href(page)}&embed=1`);
  await page.check('#builder-panel-play');
  await page.check('#builder-panel-export');
  await page.uncheck('#builder-panel-readouts');
  await page.check('#builder-lock-F');
  await page.fill('#embed-width', '640');
  await page.fill('#embed-height', '480');
  frame = await previewOf(page);
  const link = await page.$eval('#embed-link', e => e.value);
  const u = new URL(link);
  assert.equal(u.searchParams.get('embed'), '1');
  assert.equal(u.searchParams.get('show'), 'play,export,material,model,view,charts');
  assert.equal(u.searchParams.get('lock'), 'F');
  assert.equal(u.searchParams.get('F'), '2.5');
  const snippet = await page.$eval('#embed-snippet', e => e.value);
  assert.equal(snippet, `<iframe src="${link.replace(/&/g, '&amp;')}" width="640" height="480" style="border:0;max-width:100%" title="Tablet Crushing Lab" allow="fullscreen" allowfullscreen loading="lazy"></iframe>`);
  // The preview is the built link, at the chosen size (scaled into the dialog).
  assert.equal(await frame.evaluate(() => innerWidth), 640);
  assert.equal(await frame.$eval('#param-F', e => e.disabled), true);
  assert.equal(await frame.locator('#play').isVisible(), true);
  assert.equal(await frame.locator('.readouts').isVisible(), false);
  await page.screenshot({ path: join(ARTIFACTS, 'lock-builder.png') });
  // The snippet in a host page opens the lab so.
  const host = await context.newPage();
  await host.setContent(`<!doctype html><body style="margin:0">${snippet.replace(' loading="lazy"', '')}</body>`);
  const inner = await (await host.waitForSelector('iframe')).contentFrame();
  await inner.waitForFunction(() => document.body.dataset.ready === '1', null, { timeout: 30000 });
  assert.equal(await inner.$eval('#param-F', e => e.disabled), true);
  assert.equal(await inner.locator('#fullscreen-button').isVisible(), true, 'allow="fullscreen" lets it go fullscreen');
  assert.equal(await inner.evaluate(() => window.tabletSim.getState().params.F), 2.5);
  // Closing the dialog stops the preview's lab.
  await page.click('#embed-close');
  await page.waitForFunction(() => document.getElementById('embed-preview').getAttribute('src') === 'about:blank');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the builder hides settings and readouts (hide=): the link says so, the preview shows them hidden, and the note names what hides with them', async () => {
  const { page, errors, context } = await open(env, '?preset=kostrolith-sphere&F=0.5');
  await openBuilder(page);
  await page.check('#builder-hide-E');
  await page.check('#builder-hide-yield_force_n');
  await page.waitForFunction(() => /[?&]hide=E,yield_force_n(&|$)/.test(document.getElementById('embed-link').value));
  const frame = await previewOf(page);
  await frame.waitForFunction(() => document.body.dataset.ready === '1');
  // The student's view: E's value is not shown, its controls are gone, the yield force says hidden.
  assert.equal(await frame.evaluate(() => document.getElementById('param-E').hidden), true);
  assert.match(await frame.textContent('#out-yield_force_n'), /^hidden/);
  // The note reads the preview: the plastic onset is the same number, so it hides with the yield force.
  await page.waitForFunction(() => !document.getElementById('builder-hides-note').hidden);
  const note = await page.textContent('#builder-hides-note');
  assert.match(note, /^In the preview, the student does not see: .*Young's modulus E/);
  for (const label of [await frame.textContent('dt:has(+ #out-yield_force_n)'), await frame.textContent('dt:has(+ #out-plastic_onset_force_n)')]) {
    assert.ok(note.includes(label.trim()), `${label} in ${note}`);
  }
  // Unchecked again: nothing hidden, no note.
  await page.uncheck('#builder-hide-E');
  await page.uncheck('#builder-hide-yield_force_n');
  await page.waitForFunction(() => !/[?&]hide=/.test(document.getElementById('embed-link').value));
  await page.waitForFunction(() => document.getElementById('builder-hides-note').hidden);
  assert.deepEqual(errors, []);
  await context.close();
});

test('axe-core finds no violations in embed mode with the link builder open (the preview too)', async () => {
  const { page, errors, context } = await open(env, '?embed=1&lock=F', { viewport: { width: 800, height: 600 } });
  const frame = await openBuilder(page);
  await page.screenshot({ path: join(ARTIFACTS, 'lock-builder-embed-800x600.png') });
  // Each document on its own: the preview is this page again, and axe would count its landmarks
  // against the page's (landmark-unique), which the modal dialog makes inert meanwhile.
  const audit = f => axeViolations(f, { iframes: false });
  const violations = [...await audit(page), ...(await audit(frame)).map(v => ({ ...v, in: 'preview' }))];
  assert.deepEqual(violations, [], JSON.stringify(violations, null, 2));
  assert.deepEqual(errors, []);
  await context.close();
});

// Issue 23, item 7: exercises that work.

/** The box of `selector` in `page` (a page or frame). */
const boxOf = (page, selector) => page.$eval(selector, e => { const r = e.getBoundingClientRect(); return { left: r.left, top: r.top, right: r.right, bottom: r.bottom }; });
const intersect = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

test('embed, show=play,charts, lock=F at 800 × 600: ] and a chart click leave F and say so beside the force, over no panel; Play runs the locked crush', async () => {
  const { page, errors, context } = await open(env, '?embed=1&show=play,charts&lock=F&F=2', { viewport: { width: 800, height: 600 } });
  await page.locator('#copy-link').focus();
  await page.keyboard.press(']');
  await page.waitForFunction(() => document.getElementById('param-F-locked').classList.contains('refused'));
  const over = await page.locator('#chart-displacement .u-over').boundingBox();
  await page.mouse.click(over.x + over.width * 0.7, over.y + over.height / 2);
  await settle(page);
  assert.equal(await F(page), 2);
  assert.equal(await page.locator('#notices').isVisible(), false, 'no notice box');
  const play = await boxOf(page, '#play');
  const note = await boxOf(page, '#param-F-locked');
  assert.equal(intersect(play, note), false, `the note ${JSON.stringify(note)} is off the Play panel ${JSON.stringify(play)}`);
  for (const panel of ['#play', '#chart-displacement']) assert.equal(intersect(await boxOf(page, panel), note), false, panel);
  await page.screenshot({ path: join(ARTIFACTS, 'lock-embed-play-charts-800x600.png') });
  // Play: the author's crush, to 2 N and back, and it ends at 2 N.
  await page.click('#play-toggle');
  // F read in the frame that shows the maximum: it is held for one frame only.
  const atMax = await page.waitForFunction(() => document.getElementById('play-status').dataset.phase === 'max'
    && window.tabletSim.getState().params.F, null, { timeout: 30000, polling: 'raf' });
  assert.equal(await atMax.jsonValue(), 2);
  await page.waitForFunction(() => document.getElementById('play-status').dataset.phase === 'done', null, { timeout: 30000 });
  assert.deepEqual(await page.evaluate(() => [window.tabletSim.getState().params.F, window.tabletSim.getState().params.unload]), [2, 0]);
  assert.equal(await page.locator('#notices').isVisible(), false);
  assert.deepEqual(errors, []);
  await context.close();
});

/** What makes a control look disabled (or not): its computed colours, border and opacity. */
const looks = (page, selector) => page.$eval(selector, e => {
  const s = getComputedStyle(e);
  return { color: s.color, background: s.backgroundColor + ' ' + s.backgroundImage, border: s.borderTopStyle + ' ' + s.borderTopColor, opacity: s.opacity };
});

test('lock=F at F = 0: Play is off and looks it (also in high contrast); the builder says Play is off', async () => {
  const { page, errors, context } = await open(env, '?F=0&lock=F', { viewport: { width: 1200, height: 900 } });
  assert.match(await page.locator('#play-locked').textContent(), /at 0 N: there is no crush to play/);
  for (const s of ['#play-toggle', '#play-step', '#play-back', '#play-max']) assert.equal(await page.$eval(s, e => e.disabled), true, s);
  for (const contrast of [false, true]) {
    if (contrast) await page.click('#contrast-button');
    assert.equal(await page.evaluate(() => document.body.classList.contains('contrast')), contrast);
    // A disabled button against an enabled one of the same kind, and the disabled force field
    // against an enabled number field.
    const off = await looks(page, '#play-toggle');
    const on = await looks(page, '#copy-link');
    assert.notEqual(off.border, on.border, `border ${JSON.stringify({ off, on })}`);
    assert.notEqual(off.background, on.background, `background ${JSON.stringify({ off, on })}`);
    if (!contrast) assert.notEqual(off.color, on.color, 'colour');
    const field = await looks(page, '#param-F-field');
    const open_ = await looks(page, '#param-E-field');
    assert.notDeepEqual(field, open_, 'the locked field looks different');
  }
  await page.click('#contrast-button');
  await openBuilder(page);
  await page.check('#builder-panel-play');
  await page.check('#builder-lock-F');
  await page.waitForFunction(() => !document.getElementById('builder-play-note').hidden);
  assert.equal(await page.locator('#builder-play-note').textContent(),
    'Play is off: the force is locked at 0 N, so there is no crush to play. Set a force before embedding, or do not lock F.');
  // Without Play in the panels, or without the lock, nothing is said about Play.
  await page.uncheck('#builder-lock-F');
  await page.waitForFunction(() => document.getElementById('builder-play-note').hidden);
  assert.deepEqual(errors, []);
  await context.close();
});

// The builder's panels: each alone, the default, all, and the author's play + charts; each with
// F locked and not. Each is previewed at 800 × 600: it fits, or the builder proposes a height,
// and at that height it fits (the stated size: the snippet's).
const COMBINATIONS = [
  ...['play', 'compare', 'export', 'explain', 'material', 'model', 'view', 'readouts', 'charts', 'chart-displacement', 'chart-radius', 'chart-height'].map(p => [p]),
  ['material', 'model', 'view', 'readouts', 'charts'],
  ['play', 'compare', 'export', 'explain', 'material', 'model', 'view', 'readouts', 'charts'],
  ['play', 'charts'],
  // Issue 32, item 8: Play and one chart fit an 800 × 600 frame as they are (no height proposed).
  ['play', 'chart-displacement'],
];
const FITS_800_600 = ['play,chart-displacement'];
/** The chart whose plot the preview must have drawn before it is measured, if any. */
const chartOf = panels => (panels.includes('charts') ? 'chart-displacement' : panels.find(p => p.startsWith('chart-')) ?? null);

/** Checks exactly `panels` and (un)locks F in the open builder, in one input. */
async function choose(page, panels, lockF) {
  await page.evaluate(([panels, lockF]) => {
    for (const b of document.querySelectorAll('#embed-dialog input[name="panel"]')) b.checked = panels.includes(b.value);
    document.getElementById('builder-lock-F').checked = lockF;
    document.getElementById('embed-width').value = '800';
    document.getElementById('embed-height').value = '600';
    document.getElementById('builder-lock-F').dispatchEvent(new Event('input', { bubbles: true }));
  }, [panels, lockF]);
}

/** Waits for the preview of the built link to be drawn and measured by the builder. */
async function measured(page, chart) {
  await page.waitForFunction(chart => {
    const f = document.getElementById('embed-preview');
    const d = f?.getAttribute('src') === document.getElementById('embed-link').value && f.contentDocument;
    if (!d || d.body?.dataset.ready !== '1' || !(Number(d.getElementById('view').dataset.frames || 0) > 0)) return false;
    if (f.style.height !== `${document.getElementById('embed-height').value}px`) return false;
    if (chart && !(d.querySelector(`#${chart} canvas`)?.clientHeight > 50)) return false;
    return f.dataset.contentHeight === String(Math.ceil(d.documentElement.getBoundingClientRect().height));
  }, chart, { timeout: 30000 });
}

test('every panel combination the builder offers, F locked or not, fits the size the builder states', async () => {
  const { page, errors, context } = await open(env, '?F=2', { viewport: { width: 1200, height: 900 } });
  await openBuilder(page);
  const proposals = [];
  for (const panels of COMBINATIONS) {
    for (const lockF of [false, true]) {
      const label = `${panels.join(',')}${lockF ? ' lock=F' : ''}`;
      await choose(page, panels, lockF);
      await measured(page, chartOf(panels));
      if (FITS_800_600.includes(panels.join(','))) {
        assert.equal(await page.locator('#builder-height-note').isVisible(), false, `${label}: fits 800 × 600, no height proposed`);
        const f = await (await page.$('#embed-preview')).contentFrame();
        const shown = await f.evaluate(() => [...document.querySelectorAll('.chart')].filter(c => c.offsetParent !== null).map(c => c.querySelector('div[id]').id));
        assert.deepEqual(shown, [panels[1]], `${label}: that chart alone`);
      }
      for (let round = 0; round < 3 && await page.locator('#builder-height-note').isVisible(); round++) {
        const h = Number(await page.$eval('#builder-use-height', b => b.dataset.height));
        assert.match(await page.locator('#builder-height-note').textContent(), new RegExp(`needs about ${h} px`));
        proposals.push(`${label}: ${h}`);
        await page.click('#builder-use-height');
        assert.equal(await page.$eval('#embed-height', e => e.value), String(h));
        await measured(page, chartOf(panels));
      }
      const stated = Number(/height="(\d+)"/.exec(await page.$eval('#embed-snippet', e => e.value))[1]);
      const frame = await (await page.$('#embed-preview')).contentFrame();
      const m = await frame.evaluate(() => ({ inner: innerHeight, content: document.documentElement.scrollHeight, width: innerWidth }));
      assert.equal(m.inner, stated, `${label}: previewed at the stated height`);
      assert.ok(m.content <= m.inner, `${label}: the content (${m.content} px) fits the stated ${m.width} × ${stated}`);
      assert.equal(await page.locator('#builder-height-note').isVisible(), false, `${label}: no proposal left`);
      if (panels.includes('play')) {
        assert.equal(await frame.$eval('#play-toggle', b => b.disabled), false, `${label}: Play works`);
        assert.equal(await page.locator('#builder-play-note').isVisible(), lockF, `${label}: the builder says what Play does`);
      }
    }
  }
  console.log(`proposed heights: ${proposals.join('; ') || 'none'}`);
  assert.deepEqual(errors, []);
  await context.close();
});
