// Shared set-up of the browser end-to-end tests: a loopback static server of the repository root
// (the page as `./build.sh serve` gives it) and Debian's Chromium, headless, WebGL2 in SwiftShader,
// driven by playwright-core. The page must have been built (`./build.sh`).

import { spawn } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import net from 'node:net';
import { chromium } from 'playwright-core';

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
export const ARTIFACTS = join(ROOT, 'test-results');
mkdirSync(ARTIFACTS, { recursive: true });

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const FLAGS = [
  '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--no-first-run', '--disable-dev-shm-usage',
];

function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => resolve(port)); });
    s.on('error', reject);
  });
}

async function waitForServer(url, ms = 15000) {
  const end = Date.now() + ms;
  while (Date.now() < end) {
    try { const r = await fetch(url); if (r.ok) return; } catch { /* not yet */ }
    await new Promise(r => setTimeout(r, 100));
  }
  throw new Error(`server at ${url} did not start`);
}

/** Waits until `check()` (sync or async) returns something truthy, asking again every `every`
 * ms, and returns it; after `timeout` ms throws an error that names `what` (a text, or a function
 * giving one then: what was last seen) and the last value. For a condition the page offers no
 * event or attribute for (a server coming up, two frames' heights agreeing), instead of a sleep. */
export async function until(check, { timeout = 15000, every = 50, what = 'a condition' } = {}) {
  const end = Date.now() + timeout;
  let last;
  for (;;) {
    last = await check();
    if (last) return last;
    if (Date.now() > end) throw new Error(`timed out after ${timeout} ms waiting for ${typeof what === 'function' ? what() : what} (last: ${JSON.stringify(last)})`);
    await new Promise(r => setTimeout(r, every));
  }
}

/** Starts the server and the browser; `extraFlags` e.g. ['--disable-webgl']. */
export async function start({ extraFlags = [] } = {}) {
  const port = await freePort();
  const server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1'], {
    cwd: ROOT, stdio: 'ignore',
  });
  const base = `http://127.0.0.1:${port}/`;
  await waitForServer(base);
  // Playwright gives the browser a fresh temporary profile of its own.
  const browser = await chromium.launch({
    executablePath: CHROMIUM, headless: true, args: [...FLAGS, ...extraFlags],
  });
  return {
    base,
    browser,
    async stop() {
      await browser.close();
      server.kill();
    },
  };
}

/** Opens the page and waits until the simulation says it is ready; collects console errors. */
export async function open(env, query = '', { viewport = { width: 1280, height: 900 }, context } = {}) {
  const ctx = context || await env.browser.newContext({ viewport });
  const page = await ctx.newPage();
  const errors = [];
  page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', e => errors.push(String(e)));
  await page.goto(`${env.base}index.html${query}`);
  await page.waitForFunction(() => document.body.dataset.ready === '1' || !document.getElementById('fatal').hidden, null, { timeout: 30000 });
  // The first frame is drawn on the next animation frame.
  await page.waitForFunction(() => Number(document.getElementById('view').dataset.frames || 0) > 0 || document.getElementById('view').hidden, null, { timeout: 30000 });
  // The batch panel's module loads with the first state it applies to (state.ui.batch_panel, a
  // round tablet in the diametral test; www/teach.js): its button.
  await page.waitForFunction(() => {
    try { return !window.tabletSim.getState().ui.batch_panel || Boolean(document.getElementById('batch-run')); } catch { return true; }
  }, null, { timeout: 30000 });
  return { page, errors, context: ctx };
}

/** Waits until the page shows its current state: the views show at most once per displayed
 * frame, and a change that came in a frame already shown waits for the next (www/app.js). */
export async function shown(page) {
  await page.waitForFunction(() => !document.body.dataset.viewsPending, null, { timeout: 5000 });
}

/** The readout value shown on the page (data-value) of an output key. */
export async function readout(page, key) {
  await shown(page);
  return page.$eval(`#out-${key}`, e => e.dataset.value);
}

/** In the page: statistics of a PNG (base64): how many pixels differ from the background, and a
 * hash. A function to pass to `evaluate` (tests/e2e/engines.mjs uses it in every engine). */
export const PIXEL_STATS = async b64 => {
  // A bitmap from the bytes, not an <img> of a data: address: the page's Content-Security-Policy
  // allows images from its own origin only (tools/csp.mjs).
  const img = await createImageBitmap(new Blob([Uint8Array.from(atob(b64), ch => ch.charCodeAt(0))], { type: 'image/png' }));
  const c = new OffscreenCanvas(img.width, img.height);
  const g = c.getContext('2d');
  g.drawImage(img, 0, 0);
  const d = g.getImageData(0, 0, img.width, img.height).data;
  // The background is the clear colour: the commonest exact colour (the shaded tablet has
  // gradients). Not a corner pixel: a sub-pixel box position can put the border there.
  const counts = new Map();
  for (let i = 0; i < d.length; i += 4) { const k = d[i] << 16 | d[i + 1] << 8 | d[i + 2]; counts.set(k, (counts.get(k) || 0) + 1); }
  let bgKey = 0, most = -1;
  for (const [k, n] of counts) if (n > most) { most = n; bgKey = k; }
  const bg = [bgKey >> 16 & 255, bgKey >> 8 & 255, bgKey & 255];
  // `middle`: the share of differing pixels in the middle third (where the tablet stands).
  let differing = 0; let hash = 0; let mid = 0; let midN = 0;
  for (let i = 0; i < d.length; i += 4) {
    const off = Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 24;
    if (off) differing++;
    hash = (hash * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2]) >>> 0;
    const x = (i / 4) % img.width, y = Math.floor(i / 4 / img.width);
    if (x > img.width / 3 && x < 2 * img.width / 3 && y > img.height / 3 && y < 2 * img.height / 3) { midN++; if (off) mid++; }
  }
  const colors = new Set();
  for (let i = 0; i < d.length; i += 4 * 97) colors.add((d[i] >> 4) << 8 | (d[i + 1] >> 4) << 4 | (d[i + 2] >> 4));
  return { width: img.width, height: img.height, background: bg, differing, fraction: differing / (img.width * img.height), middle: mid / midN, hash, distinctColors: colors.size };
};

/** Statistics of the canvas pixels: how many differ from the background, and a hash. */
export async function canvasStats(page) {
  const shot = await page.locator('#view').screenshot();
  return { png: shot, ...(await page.evaluate(PIXEL_STATS, shot.toString('base64'))) };
}

/** `window.tabletSim.getState()` of the page. */
export async function getState(page) {
  return page.evaluate(() => window.tabletSim.getState());
}

/** The page's current URL, read in the page (page.url() learns of history.replaceState late),
 * once the page has written the last change (it throttles URL writes during fast changes). */
export async function href(page) {
  await page.waitForFunction(() => !document.body.dataset.urlPending, null, { timeout: 5000 });
  return page.evaluate(() => location.href);
}

/** The query of the page's current URL as a plain object. */
export async function query(page) {
  return Object.fromEntries(new URL(await href(page)).searchParams);
}

/** Number of frames the page has drawn so far (`#view` data-frames). */
export async function frames(page) {
  return page.$eval('#view', c => Number(c.dataset.frames || 0));
}

/** Waits until the page has drawn a frame after `since` (a value of `frames()`) at full
 * resolution (during fast changes it may draw with fewer pixels, then settles). */
export async function waitForFrameAfter(page, since) {
  await page.waitForFunction(n => {
    const c = document.getElementById('view');
    return Number(c.dataset.frames || 0) > n && c.dataset.quality !== 'interactive';
  }, since, { timeout: 15000 });
  // The screenshot must see the frame that was just drawn, not an older composited one.
  await page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/** Waits until `getState().params.F` differs from `force`; returns the new state. */
export async function waitForForceChange(page, force) {
  await page.waitForFunction(f => window.tabletSim.getState().params.F !== f, force, { timeout: 15000 });
  return getState(page);
}

/** Where on screen a range input's thumb sits for slider position `s` in [0, max]. */
export async function sliderPoint(page, selector, s) {
  const box = await page.locator(selector).boundingBox();
  const max = Number(await page.$eval(selector, e => e.max));
  // Chromium's thumb is about 16 px wide: its centre runs from 8 px to width − 8 px.
  const thumb = 16;
  return { x: box.x + thumb / 2 + (box.width - thumb) * (s / max), y: box.y + box.height / 2 };
}

/** Every readout's `data-value`, keyed by output key. */
export async function readouts(page) {
  await shown(page);
  return page.$$eval('#readouts dd[data-key]', dds => Object.fromEntries(dds.map(d => [d.dataset.key, d.dataset.value])));
}

/** The notices shown, as [{ key, text }]: the box's, and those said under a typed field
 * (`at: 'field'`, www/notices.js). */
export async function notices(page) {
  await shown(page);
  return page.evaluate(() => [
    ...[...document.querySelectorAll('#notices li[data-key]')].map(l => ({ key: l.dataset.key, text: l.textContent })),
    ...[...document.querySelectorAll('.understood.refused')].filter(e => e.getClientRects().length)
      .map(e => ({ key: e.id.replace(/^param-/, '').replace(/-understood$/, ''), text: e.textContent, at: 'field' })),
  ]);
}

/** The current point of the three charts (data-point-x / data-point-y). */
export async function chartPoints(page) {
  await shown(page);
  return page.$$eval('#chart-displacement, #chart-radius, #chart-height',
    cs => cs.map(c => ({ id: c.id, x: c.dataset.pointX, y: c.dataset.pointY })));
}
