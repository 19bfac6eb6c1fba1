// The embed layout (issue 12, item 4): in an 800 × 600 frame the 3D view, the force control and
// the displacement–force chart are inside the viewport without scrolling, from 1000 px wide all
// three charts, at 640 × 480 at least the view and the force control; never horizontal scroll.
// The fullscreen button, shown where the page may go fullscreen. show= picks the panels.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, notices, ARTIFACTS } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

/** Each selector's box lies inside the viewport (measured with getBoundingClientRect). */
async function assertInViewport(page, selectors, width, height, label) {
  const boxes = await page.evaluate(sels => sels.map(s => {
    const r = document.querySelector(s).getBoundingClientRect();
    return { s, left: r.left, top: r.top, right: r.right, bottom: r.bottom, w: r.width, h: r.height };
  }), selectors);
  for (const b of boxes) {
    assert.ok(b.w > 0 && b.h > 0 && b.left >= 0 && b.top >= 0 && b.right <= width + 0.5 && b.bottom <= height + 0.5,
      `${label}: ${b.s} inside ${width} × ${height}: ${JSON.stringify(b)}`);
  }
  const m = await page.evaluate(() => ({ sx: scrollX, sy: scrollY, sw: document.documentElement.scrollWidth, cw: document.documentElement.clientWidth, bw: document.body.scrollWidth }));
  assert.equal(m.sx + m.sy, 0, `${label}: not scrolled`);
  assert.ok(m.sw <= m.cw && m.bw <= m.cw, `${label}: no horizontal overflow ${JSON.stringify(m)}`);
}

const VIEW_AND_FORCE = ['#view', '#param-F', '#param-F-field'];
for (const [width, height, also] of [
  [800, 600, ['#chart-displacement']],
  [1000, 700, ['#chart-displacement', '#chart-radius', '#chart-height']],
  [640, 480, []],
]) {
  test(`embed=1 at ${width} × ${height}: ${[...VIEW_AND_FORCE, ...also].join(', ')} without scrolling`, async () => {
    const { page, errors, context } = await open(env, '?embed=1', { viewport: { width, height } });
    // The charts draw their plots (the chart box holds a uPlot canvas of some height).
    await page.waitForFunction(() => document.querySelector('#chart-displacement canvas')?.clientHeight > 100);
    await assertInViewport(page, [...VIEW_AND_FORCE, ...also], width, height, `${width}×${height}`);
    // The force is usable where it is: its field sets the force.
    await page.fill('#param-F-field', '2.5');
    await page.press('#param-F-field', 'Enter');
    await page.waitForFunction(() => window.tabletSim.getState().params.F === 2.5);
    await page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));
    await page.screenshot({ path: join(ARTIFACTS, `embedlayout-${width}x${height}.png`) });
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test('the fullscreen button: shown at the top level and toggling; hidden in an iframe without allow="fullscreen"', async () => {
  const { page, errors, context } = await open(env, '?embed=1', { viewport: { width: 800, height: 600 } });
  const button = page.locator('#fullscreen-button');
  assert.equal(await button.isVisible(), true);
  assert.equal(await button.textContent(), 'Fullscreen');
  await button.click();
  await page.waitForFunction(() => document.fullscreenElement === document.documentElement);
  // The label follows the fullscreenchange event, which comes after fullscreenElement is set.
  await page.waitForFunction(() => document.getElementById('fullscreen-button').textContent === 'Exit fullscreen');
  assert.equal(await button.getAttribute('aria-pressed'), 'true');
  await button.click();
  await page.waitForFunction(() => document.fullscreenElement === null);
  await page.waitForFunction(() => document.getElementById('fullscreen-button').textContent === 'Fullscreen');

  // A host page's iframes: without allow="fullscreen" the button is hidden, with it shown.
  const host = await context.newPage();
  const src = `${env.base}index.html?embed=1`;
  await host.setContent(`<!doctype html><body style="margin:0">
    <iframe id="no" src="${src}" width="640" height="480" title="no fullscreen"></iframe>
    <iframe id="yes" src="${src}" width="640" height="480" title="fullscreen" allow="fullscreen"></iframe></body>`);
  for (const [id, shown] of [['no', false], ['yes', true]]) {
    const frame = await (await host.waitForSelector(`#${id}`)).contentFrame();
    await frame.waitForFunction(() => document.body.dataset.ready === '1', null, { timeout: 30000 });
    assert.equal(await frame.evaluate(() => document.fullscreenEnabled), shown, `${id}: fullscreenEnabled`);
    assert.equal(await frame.locator('#fullscreen-button').isVisible(), shown, `${id}: the button`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('show=play,export shows those panels in embed mode and hides the others; unknown names get a notice', async () => {
  const { page, errors, context } = await open(env, '?embed=1&show=play,export,sparkles', { viewport: { width: 800, height: 600 } });
  const visible = async s => page.locator(s).first().isVisible();
  for (const s of ['#play', '.tool-export', '#view', '#param-F', '#param-F-field']) assert.equal(await visible(s), true, `${s} shown`);
  for (const s of ['.tool-compare', '.group-material', '.group-model', '.group-view', '.readouts', '.charts', '#explain-box']) {
    assert.equal(await visible(s), false, `${s} hidden`);
  }
  assert.deepEqual((await notices(page)).map(n => n.key), ['show']);
  assert.match((await notices(page))[0].text, /"sparkles"/);
  await page.screenshot({ path: join(ARTIFACTS, 'embedlayout-show-play-export.png') });
  // The default embed mode: no play, compare or export; the essentials.
  const d = await open(env, '?embed=1', { context, viewport: { width: 800, height: 600 } });
  for (const s of ['#play', '.teach-tools', '#explain-box']) assert.equal(await d.page.locator(s).isVisible(), false, `default: ${s} hidden`);
  for (const s of ['.group-material', '.readouts', '.charts', '#param-cut']) assert.equal(await d.page.locator(s).isVisible(), true, `default: ${s} shown`);
  assert.deepEqual(await notices(d.page), []);
  // show=explain shows the explanation (closed, unless explain=1 opens it).
  const x = await open(env, '?embed=1&show=explain,charts', { context, viewport: { width: 800, height: 600 } });
  assert.equal(await x.page.locator('#explain-box').isVisible(), true);
  assert.equal(await x.page.$eval('#explain', e => e.open), false);
  assert.deepEqual([...errors, ...d.errors, ...x.errors], []);
  await context.close();
});

test('embed=1: every group box on screen shows a control; one whose rows all do not apply goes', async () => {
  // The breaking test's cylinder has none of the sphere's model rows (yield point, law past yield);
  // the sphere has them; a link can change the shape after the page opened.
  for (const [query, gone] of [['?embed=1&screen=breaking', 'model'], ['?embed=1&test=diametral&shape=cylinder', 'model'], ['?embed=1', null]]) {
    const { page, errors, context } = await open(env, query, { viewport: { width: 800, height: 600 } });
    const boxes = await page.evaluate(() => [...document.querySelectorAll('fieldset.group')].map(fs => ({
      group: [...fs.classList].find(c => c.startsWith('group-')).slice(6),
      shown: fs.getBoundingClientRect().height > 0,
      controls: [...fs.querySelectorAll('.param')].filter(r => r.getBoundingClientRect().height > 0).length,
    })));
    for (const b of boxes.filter(b => b.shown)) assert.ok(b.controls > 0, `${query}: the ${b.group} box is shown empty: ${JSON.stringify(boxes)}`);
    if (gone) assert.equal(boxes.find(b => b.group === gone)?.shown, false, `${query}: ${JSON.stringify(boxes)}`);
    else assert.equal(boxes.find(b => b.group === 'model')?.shown, true, `${query}: the sphere's model box: ${JSON.stringify(boxes)}`);
    assert.deepEqual(errors, []);
    await context.close();
  }
});
