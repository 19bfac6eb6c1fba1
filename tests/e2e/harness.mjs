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
  return { page, errors, context: ctx };
}

/** The readout value shown on the page (data-value) of an output key. */
export async function readout(page, key) {
  return page.$eval(`#out-${key}`, e => e.dataset.value);
}

/** Statistics of the canvas pixels: how many differ from the background, and a hash. */
export async function canvasStats(page) {
  const shot = await page.locator('#view').screenshot();
  return { png: shot, ...(await page.evaluate(async b64 => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = new OffscreenCanvas(img.width, img.height);
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, img.width, img.height).data;
    const bg = [d[0], d[1], d[2]];
    let differing = 0; let hash = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 24) differing++;
      hash = (hash * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2]) >>> 0;
    }
    const colors = new Set();
    for (let i = 0; i < d.length; i += 4 * 97) colors.add((d[i] >> 4) << 8 | (d[i + 1] >> 4) << 4 | (d[i + 2] >> 4));
    return { width: img.width, height: img.height, differing, fraction: differing / (img.width * img.height), hash, distinctColors: colors.size };
  }, shot.toString('base64'))) };
}
