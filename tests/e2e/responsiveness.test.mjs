// What keeps a drag fluid on a slow GPU (tests/bench measures it): the view drops to fewer pixels
// while the force is dragged and comes back sharp when the drag stops, and the URL is written a
// few times a second during a burst of changes, never left behind. Timings are not asserted here,
// only what a user would see: the right picture, the right link.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import {
  start, open, canvasStats, getState, frames, waitForFrameAfter, sliderPoint, query, href,
} from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

/** The canvas's drawing-buffer size, the part drawn into, the box's content size ×
 * devicePixelRatio, the CSS scaling of the canvas and the quality of the last frame. */
async function canvasSize(page) {
  return page.$eval('#view', c => {
    const box = c.parentElement;
    return {
      width: c.width, height: c.height,
      renderWidth: Number(c.dataset.renderWidth), renderHeight: Number(c.dataset.renderHeight),
      fullWidth: Math.round(box.clientWidth * devicePixelRatio), fullHeight: Math.round(box.clientHeight * devicePixelRatio),
      transform: c.style.transform,
      quality: c.dataset.quality, scale: Number(c.dataset.interactiveScale), fullFrameMs: Number(c.dataset.fullFrameMs),
    };
  });
}

test('a force drag draws with fewer pixels only while it lasts, then the full picture', async () => {
  const { page, errors, context } = await open(env);
  // The page times a full frame once it is idle and picks the scale for fast changes from it.
  await page.waitForFunction(() => document.getElementById('view').dataset.interactiveScale !== undefined, null, { timeout: 15000 });
  const idle = await canvasSize(page);
  assert.ok(idle.fullFrameMs > 0, `a full frame was timed (${idle.fullFrameMs} ms)`);
  assert.ok(idle.scale >= 0.3 && idle.scale <= 1, `interactive scale ${idle.scale} in [0.3, 1]`);
  assert.equal(idle.width, idle.fullWidth, 'idle: full resolution');
  assert.equal(idle.height, idle.fullHeight);
  assert.deepEqual([idle.renderWidth, idle.renderHeight, idle.transform], [idle.width, idle.height, ''], 'idle: the whole canvas drawn, unscaled');
  await waitForFrameAfter(page, (await frames(page)) - 1);
  const before = await canvasStats(page);

  const F0 = (await getState(page)).params.F;
  const from = await sliderPoint(page, '#param-F', Number(await page.$eval('#param-F', e => e.value)));
  const to = await sliderPoint(page, '#param-F', Number(await page.$eval('#param-F', e => e.max)) * 0.8);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  let during;
  for (let i = 1; i <= 10; i++) {
    await page.mouse.move(from.x + (to.x - from.x) * i / 10, to.y);
    // Read right after a move: well within the settle time of the last change.
    if (i === 6) during = await canvasSize(page);
  }
  assert.notEqual((await getState(page)).params.F, F0, 'the drag moved the force');
  if (idle.scale < 1) {
    // This machine's GPU cannot draw a full frame in a display frame (SwiftShader can't).
    assert.equal(during.quality, 'interactive', 'drawn at the interactive scale while held');
    assert.equal(during.width, during.fullWidth, 'the drawing buffer keeps its size (no reallocation)');
    assert.ok(Math.abs(during.renderWidth - during.width * idle.scale) <= 1, `drawn ${during.renderWidth} ≈ ${during.width} × ${idle.scale}`);
    assert.ok(Math.abs(during.renderHeight - during.height * idle.scale) <= 1, `drawn ${during.renderHeight} ≈ ${during.height} × ${idle.scale}`);
    const [sx, sy] = (during.transform.match(/^scale\(([\d.]+), ([\d.]+)\)$/) || []).slice(1).map(Number);
    assert.ok(Math.abs(sx - during.width / during.renderWidth) < 1e-4 && Math.abs(sy - during.height / during.renderHeight) < 1e-4,
      `CSS scales the drawn part to the box (${during.transform})`);
  } else {
    assert.equal(during.renderWidth, during.width, 'a fast GPU keeps full resolution throughout');
  }
  await page.mouse.up();

  // Within the settle time the full picture is back, and it is the picture of the new state:
  // the same as a page opened on this state's link.
  await waitForFrameAfter(page, (await frames(page)) - 1);
  const settled = await canvasSize(page);
  assert.equal(settled.quality, 'full');
  assert.equal(settled.width, settled.fullWidth, 'full resolution again');
  assert.equal(settled.height, settled.fullHeight);
  assert.deepEqual([settled.renderWidth, settled.renderHeight, settled.transform], [settled.width, settled.height, '']);
  const after = await canvasStats(page);
  assert.notEqual(after.hash, before.hash, 'the tablet changed');
  const other = await open(env, new URL(await href(page)).search, { context });
  await waitForFrameAfter(other.page, (await frames(other.page)) - 1);
  const fresh = await canvasStats(other.page);
  // Pixel for pixel: the GPU buffers refilled during the drag hold what a new mesh would.
  assert.equal(after.hash, fresh.hash,
    `settled frame = a fresh full frame (${after.differing} vs ${fresh.differing} pixels off the background)`);
  assert.deepEqual([...errors, ...other.errors], []);
  await context.close();
});

test('a burst of changes writes the URL a few times, and the last state always', async () => {
  const { page, errors, context } = await open(env);
  await page.evaluate(() => {
    window.__urlWrites = 0;
    const replace = history.replaceState.bind(history);
    history.replaceState = (...a) => { window.__urlWrites++; return replace(...a); };
  });
  // 60 changes within about a second, as a drag makes them.
  const { F: last, ms } = await page.evaluate(async () => {
    const sim = await window.tabletSim.ready;
    let F = 0;
    const t0 = performance.now();
    for (let i = 1; i <= 60; i++) {
      F = Number((0.5 + i * 0.25).toFixed(2));
      sim.setParams({ F });
      await new Promise(r => requestAnimationFrame(r));
    }
    return { F, ms: performance.now() - t0 };
  });
  assert.equal((await query(page)).F, String(last), 'the URL ends on the last force');
  const writes = await page.evaluate(() => window.__urlWrites);
  // At most one write per 300 ms of the burst (www/url.js), plus the first and the last: the
  // rate limit, whatever the machine's speed (a loaded machine takes longer for the 60 frames).
  const allowed = Math.ceil(ms / 300) + 2;
  assert.ok(writes >= 2 && writes <= Math.min(allowed, 60), `${writes} URL writes for 60 changes in ${Math.round(ms)} ms (at most ${allowed})`);

  // Copy link during a burst copies the state on screen, not the last written URL.
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: env.base });
  await page.evaluate(() => { window.tabletSim.setParams({ F: 3 }); window.tabletSim.setParams({ F: 4.25 }); });
  await page.click('#copy-link');
  await page.waitForFunction(() => document.getElementById('copy-status').textContent !== '');
  const copied = new URL(await page.evaluate(() => navigator.clipboard.readText()));
  assert.equal(copied.searchParams.get('F'), '4.25');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the drawing buffer is sized once, before the context, with the renderer\'s attributes', async () => {
  for (const [query, viewport] of [['', { width: 1280, height: 900 }], ['?embed=1', { width: 640, height: 480 }]]) {
    const context = await env.browser.newContext({ viewport });
    // Every change of the canvas's width or height attribute (each one reallocates the buffer).
    await context.addInitScript(() => {
      window.__canvasSizes = [];
      new MutationObserver(records => {
        for (const r of records) if (r.target.id === 'view') window.__canvasSizes.push(`${r.attributeName}=${r.target.getAttribute(r.attributeName)}`);
      }).observe(document, { subtree: true, attributes: true, attributeFilter: ['width', 'height'] });
    });
    const { page, errors } = await open(env, query, { context });
    const got = await page.$eval('#view', c => {
      const box = c.parentElement;
      const a = c.getContext('webgl2').getContextAttributes();
      return {
        sizes: window.__canvasSizes,
        setUp: c.dataset.context,
        buffer: [c.width, c.height],
        box: [Math.round(box.clientWidth * devicePixelRatio), Math.round(box.clientHeight * devicePixelRatio)],
        attributes: { antialias: a.antialias, depth: a.depth, alpha: a.alpha, preserveDrawingBuffer: a.preserveDrawingBuffer },
      };
    });
    assert.deepEqual(got.buffer, got.box, `${query || 'page'}: the buffer fills the box`);
    assert.deepEqual(got.sizes, [`width=${got.buffer[0]}`, `height=${got.buffer[1]}`], `${query || 'page'}: one allocation`);
    assert.equal(got.setUp, 'early', 'index.html created the context before the first paint');
    // src/web/renderer.rs asks for these; index.html creates the context first, so its must match.
    assert.deepEqual(got.attributes, { antialias: true, depth: true, alpha: false, preserveDrawingBuffer: true });
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test('while the simulation loads, the view shows its background, not a black box', async () => {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 900 } });
  let release;
  const held = new Promise(r => { release = r; });
  await context.route('**/*.wasm', async route => { await held; await route.continue(); });
  const page = await context.newPage();
  await page.goto(`${env.base}index.html`);
  await page.waitForFunction(() => document.getElementById('view').dataset.context === 'early');
  await page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));
  const loading = await canvasStats(page);
  assert.equal(await page.$eval('#view', c => c.dataset.frames), undefined, 'no tablet frame yet');
  // One colour (up to a line of the box's border, which a sub-pixel position puts in the shot).
  assert.ok(loading.fraction < 0.01, `one colour while loading (${loading.differing} pixels differ)`);
  const [r, g, b] = loading.background;
  assert.ok(Math.abs(r - 245) + Math.abs(g - 247) + Math.abs(b - 250) <= 6, `the view's background colour, got ${loading.background}`);
  assert.equal(await page.$eval('#scale', e => e.hidden), true, 'no empty scale bar');
  release();
  await page.waitForFunction(() => Number(document.getElementById('view').dataset.frames || 0) > 0, null, { timeout: 30000 });
  assert.ok((await canvasStats(page)).fraction > 0.05, 'then the tablet');
  await context.close();
});
