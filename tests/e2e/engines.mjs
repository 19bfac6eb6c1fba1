// One end-to-end adapter over three browser engines, so a cross-engine test is written once
// (tests/e2e/engines.test.mjs, fuzz.test.mjs) and runs in each:
//   chromium  Debian's Chromium through playwright-core, headless (harness.mjs's `start`);
//   firefox   Firefox ESR through puppeteer-core over WebDriver BiDi, headed: headless Firefox
//             gets no WebGL here (Mozilla bug 1375585), so it needs a display (xvfb-run);
//   webkit    WebKitGTK's MiniBrowser through WebKitWebDriver and selenium-webdriver, under a
//             display too. WebDriver classic has no console events: the test server injects a
//             hook (/__e2e/hook.js) into the page that records errors for the adapter to read.
// Which engines run: E2E_ENGINES (comma list); by default Chromium, and Firefox and WebKit when
// there is a display. tests/e2e/run.mjs (./build.sh test) sets it to all three.

import { spawn } from 'node:child_process';
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, normalize, extname } from 'node:path';
import net from 'node:net';
import { start as startChromium, ROOT, PIXEL_STATS } from './harness.mjs';

export const FIREFOX = process.env.FIREFOX || '/usr/bin/firefox-esr';
export const WEBKIT_DRIVER = process.env.WEBKIT_DRIVER || '/usr/bin/WebKitWebDriver';
export const MINIBROWSER = process.env.MINIBROWSER || '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';

/** The engines this run tests, each with a reason when it cannot run. */
export function engines() {
  const asked = process.env.E2E_ENGINES?.split(',').map(s => s.trim()).filter(Boolean);
  const display = !!process.env.DISPLAY;
  const all = [
    { name: 'chromium', missing: null },
    { name: 'firefox', missing: !existsSync(FIREFOX) ? `${FIREFOX} not installed` : !display ? 'needs a display (xvfb-run; ./build.sh test does)' : null },
    { name: 'webkit', missing: !existsSync(WEBKIT_DRIVER) ? `${WEBKIT_DRIVER} not installed` : !display ? 'needs a display (xvfb-run; ./build.sh test does)' : null },
  ];
  // Asked for explicitly, a missing engine fails its tests rather than skipping them.
  return asked ? all.filter(e => asked.includes(e.name)).map(e => ({ ...e, missing: null })) : all;
}

function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => resolve(port)); });
    s.on('error', reject);
  });
}

/** The content types the test servers send (this one, tests/e2e/csp.test.mjs's). */
export const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.mjs': 'text/javascript',
  '.css': 'text/css', '.wasm': 'application/wasm', '.json': 'application/json', '.png': 'image/png',
  '.svg': 'image/svg+xml', '.woff2': 'font/woff2', '.woff': 'font/woff', '.otf': 'font/otf', '.ttf': 'font/ttf',
};

// Recorded in the page, read by the adapter (WebKit has no console events over WebDriver).
const HOOK = `(() => {
  const errors = window.__e2eErrors = [];
  const text = a => a.map(x => x instanceof Error ? String(x) : typeof x === 'object' ? (() => { try { return JSON.stringify(x); } catch { return String(x); } })() : String(x)).join(' ');
  const error = console.error.bind(console);
  console.error = (...a) => { errors.push(text(a)); error(...a); };
  addEventListener('error', e => errors.push(e.target === window || !e.target ? String(e.error || e.message) : 'failed to load ' + (e.target.src || e.target.href)), true);
  addEventListener('unhandledrejection', e => errors.push('unhandled rejection: ' + String(e.reason)));
  // A refusal by the page's Content-Security-Policy (Chromium and Firefox log it as an error).
  addEventListener('securitypolicyviolation', e => errors.push('Content-Security-Policy: ' + e.effectiveDirective + ' refused ' + (e.blockedURI || 'inline')), true);
})();`;

// A page of the given size in a frame (?w=&h=&src=), for a viewport narrower than a window can be.
const FRAME = `<!doctype html><meta charset="utf-8"><title>frame</title><style>body { margin: 0 } iframe { border: 0; display: block }</style>
<iframe title="the page"></iframe><script>
  const q = new URLSearchParams(location.search), f = document.querySelector('iframe');
  f.style.width = q.get('w') + 'px'; f.style.height = q.get('h') + 'px'; f.src = q.get('src');
</script>`;

/** A static server of the repository root (as `./build.sh serve`), which with `hook` puts the
 * error hook first in every HTML page's head. */
async function serve({ hook = false } = {}) {
  const server = createServer(async (req, res) => {
    const path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    if (path === '/__e2e/hook.js') { res.writeHead(200, { 'content-type': TYPES['.js'] }); res.end(HOOK); return; }
    if (path === '/__e2e/frame.html') { res.writeHead(200, { 'content-type': TYPES['.html'] }); res.end(FRAME); return; }
    let file = normalize(join(ROOT, path));
    if (!file.startsWith(ROOT)) { res.writeHead(403); res.end(); return; }
    if (path.endsWith('/')) file = join(file, 'index.html');
    try {
      let body = await readFile(file);
      const type = TYPES[extname(file)] || 'application/octet-stream';
      if (hook && type.startsWith('text/html')) body = Buffer.from(String(body).replace(/<head>/i, '<head><script src="/__e2e/hook.js"></script>'));
      res.writeHead(200, { 'content-type': type, 'cache-control': 'no-store' });
      res.end(body);
    } catch { res.writeHead(404); res.end('not found'); }
  });
  const port = await freePort();
  await new Promise(r => server.listen(port, '127.0.0.1', r));
  return { base: `http://127.0.0.1:${port}/`, close: () => new Promise(r => { server.close(r); server.closeAllConnections(); }) };
}

const settle = ms => new Promise(r => setTimeout(r, ms).unref());
const call = fn => `return (${fn}).apply(null, arguments)`;

/** Polls `check` (async, truthy when done) every 50 ms up to `timeout` ms. */
async function poll(check, timeout, what) {
  const end = Date.now() + timeout;
  for (;;) {
    const v = await check();
    if (v) return v;
    if (Date.now() > end) throw new Error(`timed out after ${timeout} ms waiting for ${what}`);
    await new Promise(r => setTimeout(r, 50));
  }
}

/** A drag through `points` with playwright's or puppeteer's mouse (the same calls in both). */
async function dragWith(mouse, points) {
  await mouse.move(points[0].x, points[0].y);
  await mouse.down();
  for (const p of points.slice(1)) await mouse.move(p.x, p.y, { steps: 4 });
  await mouse.up();
}

// ---- Chromium: playwright-core --------------------------------------------------------------

async function launchChromium({ webgl, flags = [] }) {
  const env = await startChromium({ extraFlags: [...flags, ...(webgl ? [] : ['--disable-webgl', '--disable-3d-apis'])] });
  return {
    base: env.base,
    async newPage({ width, height, touch }) {
      const context = await env.browser.newContext({ viewport: { width, height }, hasTouch: !!touch, isMobile: !!touch });
      const page = await context.newPage();
      const errors = [];
      page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
      page.on('pageerror', e => errors.push(String(e)));
      return {
        errors: async () => errors.slice(),
        goto: url => page.goto(url),
        evaluate: (fn, arg) => page.evaluate(fn, arg),
        waitForFunction: (fn, arg, timeout = 15000) => page.waitForFunction(fn, arg, { timeout }),
        press: key => page.keyboard.press(key),
        type: text => page.keyboard.type(text),
        drag: points => dragWith(page.mouse, points),
        click: (x, y) => page.mouse.click(x, y),
        screenshot: () => page.screenshot(),
        elementScreenshot: selector => page.locator(selector).screenshot(),
        close: () => context.close(),
      };
    },
    close: () => env.stop(),
  };
}

// ---- Firefox: puppeteer-core over WebDriver BiDi ---------------------------------------------

/** `fn(arg)` in the page every 50 ms until it is truthy (its value), or an error after `timeout`
 * ms. Puppeteer's own waitForFunction builds its predicate with Function(), which Firefox ESR
 * 140.10 refuses under the page's Content-Security-Policy (no 'unsafe-eval'); an evaluate is a
 * BiDi script call, which the policy does not govern. */
async function pollIn(page, fn, arg, timeout) {
  const end = Date.now() + timeout;
  for (;;) {
    const value = await page.evaluate(fn, arg);
    if (value) return value;
    if (Date.now() > end) throw new Error(`not true within ${timeout} ms: ${String(fn).slice(0, 160)}`);
    await new Promise(r => setTimeout(r, 50));
  }
}

async function launchFirefox({ webgl }) {
  const { default: puppeteer } = await import('puppeteer-core');
  const server = await serve();
  const browser = await puppeteer.launch({
    browser: 'firefox', executablePath: FIREFOX, headless: false,
    extraPrefsFirefox: { 'webgl.disabled': !webgl, 'browser.shell.checkDefaultBrowser': false },
  });
  return {
    base: server.base,
    async newPage({ width, height, touch }) {
      const context = await browser.createBrowserContext();
      const page = await context.newPage();
      // BiDi sets the viewport; touch emulation is not offered over BiDi by Firefox ESR. Firefox
      // ESR 140.10 refuses the screen-orientation override puppeteer sends beside the viewport
      // ("unknown command"), which rejects before the viewport command has answered: that
      // refusal alone is let pass, and the viewport awaited.
      const refused = await page.setViewport({ width, height }).then(() => false, e => {
        if (!/unknown command emulation\.setScreenOrientationOverride/.test(String(e?.message))) throw e;
        return true;
      });
      if (refused) await pollIn(page, ([w, h]) => innerWidth === w && innerHeight === h, [width, height], 10000);
      const errors = [];
      page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
      page.on('pageerror', e => errors.push(String(e)));
      void touch;
      return {
        errors: async () => errors.slice(),
        goto: url => page.goto(url),
        evaluate: (fn, arg) => page.evaluate(fn, arg),
        waitForFunction: (fn, arg, timeout = 15000) => pollIn(page, fn, arg, timeout),
        press: key => page.keyboard.press(key),
        type: text => page.keyboard.type(text),
        drag: points => dragWith(page.mouse, points),
        click: (x, y) => page.mouse.click(x, y),
        screenshot: async () => Buffer.from(await page.screenshot()),
        async elementScreenshot(selector) { const el = await page.$(selector); return Buffer.from(await el.screenshot()); },
        close: () => context.close(),
      };
    },
    async close() {
      await Promise.race([browser.close(), settle(10000)]);
      browser.process()?.kill('SIGKILL');
      await server.close();
    },
  };
}

// ---- WebKit: WebKitWebDriver + MiniBrowser through selenium-webdriver --------------------------

async function launchWebkit({ webgl, lang = 'en_US.UTF-8' }) {
  const { Builder, Key, Origin } = await import('selenium-webdriver');
  const server = await serve({ hook: true });
  const port = await freePort();
  // navigator.languages follow LANG: under C.UTF-8 (this machine's default) they are ["C"], not a
  // language tag (www/locale.js copes; engines.test.mjs checks it). Without DMABUF off, element
  // screenshots come back partly black.
  const profile = mkdtempSync(join(tmpdir(), 'e2e-webkit-'));
  const driverProc = spawn(WEBKIT_DRIVER, [`--port=${port}`], {
    stdio: 'ignore', env: { ...process.env, LANG: lang, LC_ALL: lang, WEBKIT_DISABLE_DMABUF_RENDERER: '1', XDG_DATA_HOME: profile, XDG_CACHE_HOME: profile },
  });
  const url = `http://127.0.0.1:${port}`;
  await poll(async () => { try { return (await fetch(`${url}/status`)).ok; } catch { return false; } }, 15000, 'WebKitWebDriver');
  const args = ['--automation'];
  if (!webgl) args.push('--enable-webgl=false');
  const driver = await new Builder().usingServer(url).withCapabilities({
    browserName: 'MiniBrowser', 'webkitgtk:browserOptions': { binary: MINIBROWSER, args },
  }).build();
  // A command that hangs fails instead (the W3C defaults: 300 s for a page load).
  await driver.manage().setTimeouts({ script: 30000, pageLoad: 60000 });
  const KEYS = { ArrowRight: Key.ARROW_RIGHT, ArrowLeft: Key.ARROW_LEFT, ArrowUp: Key.ARROW_UP, ArrowDown: Key.ARROW_DOWN, Enter: Key.ENTER, Escape: Key.ESCAPE, Tab: Key.TAB, Home: Key.HOME, End: Key.END, PageUp: Key.PAGE_UP, PageDown: Key.PAGE_DOWN, Backspace: Key.BACK_SPACE, Space: ' ' };
  const evaluate = (fn, arg) => driver.executeScript(call(fn), arg);
  // Errors of pages already left (read before each navigation).
  let earlier = [];
  const pageErrors = async () => { try { return (await evaluate(() => window.__e2eErrors || [])) || []; } catch { return []; } };
  const point = p => ({ x: Math.round(p.x), y: Math.round(p.y), origin: Origin.VIEWPORT });
  let open = false;
  return {
    base: server.base,
    // One window: a WebKit "page" is the session's window, at this size (one open at a time).
    async newPage({ width, height }) {
      if (open) throw new Error('webkit adapter: one page at a time');
      open = true;
      earlier = [];
      await driver.get('about:blank');
      // setRect is the outer size: add the window's own frame, measured.
      // GTK applies a new size asynchronously: measure once the viewport has settled (it once
      // read the old size, and the frame computed from it left the window at GTK's minimum).
      const settled = async want => {
        let last = null;
        for (let i = 0; i < 40; i++) {
          const now = await evaluate(() => [innerWidth, innerHeight]);
          if (want ? now[0] === want[0] && now[1] === want[1] : last && now[0] === last[0] && now[1] === last[1]) return now;
          last = now;
          await new Promise(r => setTimeout(r, 50));
        }
        return last;
      };
      await driver.manage().window().setRect({ width, height });
      const inner = await settled(null);
      await driver.manage().window().setRect({ width: 2 * width - inner[0], height: 2 * height - inner[1] });
      await settled([width, height]);
      return {
        // GTK keeps the window at least 447 px wide: the viewport it got.
        viewport: await evaluate(() => ({ width: innerWidth, height: innerHeight })),
        async errors() { return [...earlier, ...await pageErrors()]; },
        async goto(u) { earlier.push(...await pageErrors()); await driver.get(u); },
        evaluate,
        waitForFunction: (fn, arg, timeout = 15000) => poll(() => evaluate(fn, arg), timeout, String(fn).slice(0, 120)),
        press: key => driver.actions({ async: true }).sendKeys(KEYS[key] ?? key).perform(),
        type: text => driver.actions({ async: true }).sendKeys(text).perform(),
        async drag(points) {
          let a = driver.actions({ async: true }).move(point(points[0])).press();
          for (const p of points.slice(1)) a = a.move({ ...point(p), duration: 40 });
          await a.release().perform();
        },
        click: (x, y) => driver.actions({ async: true }).move(point({ x, y })).click().perform(),
        screenshot: async () => Buffer.from(await driver.takeScreenshot(), 'base64'),
        async elementScreenshot(selector) {
          const { By } = await import('selenium-webdriver');
          return Buffer.from(await driver.findElement(By.css(selector)).takeScreenshot(), 'base64');
        },
        async close() { open = false; await driver.get('about:blank'); },
      };
    },
    async close() {
      // A hung session must not hang the file: give up on it after 10 s.
      try { await Promise.race([driver.quit(), settle(10000)]); } finally { driverProc.kill(); await server.close(); rmSync(profile, { recursive: true, force: true }); }
    },
  };
}

const LAUNCH = { chromium: launchChromium, firefox: launchFirefox, webkit: launchWebkit };

/** Starts one browser of `engine` (one per test file): `{ name, base, newPage, close }`.
 * `webgl: false` starts it with WebGL off (Chromium flags, Firefox's webgl.disabled pref,
 * WebKit's enable-webgl setting); `lang`: WebKit's LANG; `flags`: Chromium's extra flags. */
export async function launch(engine, { webgl = true, lang, flags } = {}) {
  const b = await LAUNCH[engine]({ webgl, lang, flags });
  return { name: engine, ...b };
}

/** Opens the page with `query` in a new page of `browser` and waits until the simulation is
 * ready and has drawn (as harness.mjs's `open`). Returns the adapter page. */
export async function openPage(browser, query = '', { width = 1280, height = 900, touch = false } = {}) {
  const page = await browser.newPage({ width, height, touch });
  await gotoPage(browser, page, query);
  return page;
}

/** Navigates `page` to the page with `query` and waits as `openPage` does. */
export async function gotoPage(browser, page, query) {
  await page.goto(`${browser.base}index.html${query}`);
  await page.waitForFunction(() => document.body?.dataset.ready === '1' || document.getElementById('fatal')?.hidden === false, null, 30000);
  await page.waitForFunction(() => Number(document.getElementById('view').dataset.frames || 0) > 0 || document.getElementById('view').hidden, null, 30000);
  await installDownloadCapture(page);
  await watchBatchPanel(page);
}

/** Notes in the page whether a state shown since it opened asked for the batch panel, whose
 * module loads with the first such state (www/teach.js): see `batchPanel`. */
async function watchBatchPanel(page) {
  await page.evaluate(() => {
    const app = window.__tabletSimApp;
    if (!app) return;
    // The state shown now (its views' pass asked for the module if it applies), then each later
    // one: a listener added after the page's own runs after it, so the load has been asked for.
    window.__e2eBatchAsked = Boolean(app.getState().ui?.batch_panel);
    app.onShown(state => { if (state.ui?.batch_panel) window.__e2eBatchAsked = true; });
  });
}

/** Waits until the batch panel's module has come in where a state shown asked for it (its
 * panel built and shown with the last state: www/teach.js), or fails saying what #batch shows. */
export async function batchPanel(page, timeout = 15000) {
  const ready = () => !window.__e2eBatchAsked || Boolean(document.getElementById('batch-run'));
  try {
    await page.waitForFunction(ready, null, timeout);
  } catch (e) {
    const said = await page.evaluate(() => document.getElementById('batch')?.textContent.trim().slice(0, 200) ?? '(no #batch)');
    throw new Error(`the batch panel's module did not come in within ${timeout} ms of a state that shows it; #batch says: ${JSON.stringify(said)} (${e.message.split('\n')[0]})`);
  }
}

/** Every link download the page starts is kept in the page (name and bytes) instead of saved:
 * the same in the three engines (only Chromium's driver reports real downloads). */
async function installDownloadCapture(page) {
  await page.evaluate(() => {
    window.__e2eDownloads = [];
    // The bytes from the Blob the page made, or from its data: address: a fetch of either would
    // be refused by the page's Content-Security-Policy (connect-src 'self', tools/csp.mjs).
    const blobs = new Map();
    const createObjectURL = URL.createObjectURL;
    URL.createObjectURL = o => { const u = createObjectURL.call(URL, o); blobs.set(u, o); return u; };
    const bytesOf = href => {
      if (blobs.has(href)) return blobs.get(href).arrayBuffer();
      const m = href.match(/^data:[^,]*?(;base64)?,(.*)$/s);
      if (!m) return Promise.reject(new Error(`a download from ${href.slice(0, 40)}`));
      const text = m[1] ? atob(m[2]) : unescape(m[2]);
      return Promise.resolve(Uint8Array.from(text, ch => ch.charCodeAt(0)).buffer);
    };
    document.addEventListener('click', e => {
      const a = e.target.closest?.('a[download]');
      if (!a) return;
      e.preventDefault();
      const rec = { name: a.download, done: false };
      window.__e2eDownloads.push(rec);
      bytesOf(a.href).then(b => {
        const u8 = new Uint8Array(b);
        let s = '';
        for (let i = 0; i < u8.length; i += 0x8000) s += String.fromCharCode.apply(null, u8.subarray(i, i + 0x8000));
        rec.base64 = btoa(s);
        rec.done = true;
      }, err => { rec.error = String(err); rec.done = true; });
    }, true);
  });
}

/** Waits for the `n`-th download since the page opened; returns `{ name, bytes }`. */
export async function download(page, n) {
  await page.waitForFunction(k => window.__e2eDownloads.length > k && window.__e2eDownloads[k].done, n, 15000);
  const d = await page.evaluate(k => window.__e2eDownloads[k], n);
  if (d.error) throw new Error(`download ${d.name}: ${d.error}`);
  return { name: d.name, bytes: Buffer.from(d.base64, 'base64') };
}

/** Pixel statistics of the canvas (as harness.mjs's `canvasStats`), from an element screenshot. */
export async function canvasStats(page, selector = '#view') {
  const png = await page.elementScreenshot(selector);
  return { png, ...await page.evaluate(PIXEL_STATS, png.toString('base64')) };
}

/** The page's box of `selector` in viewport pixels (scrolled into view first). */
export function box(page, selector) {
  return page.evaluate(s => {
    const e = document.querySelector(s);
    e.scrollIntoView({ block: 'center', inline: 'nearest' });
    const r = e.getBoundingClientRect();
    return { x: r.x, y: r.y, width: r.width, height: r.height };
  }, selector);
}

export const getState = page => page.evaluate(() => window.tabletSim.getState());
export const readouts = page => page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#readouts dd[data-key]')].map(d => [d.dataset.key, d.dataset.value])));
export const notices = page => page.evaluate(() => [
  ...[...document.querySelectorAll('#notices li[data-key]')].map(l => ({ key: l.dataset.key, text: l.textContent })),
  // Those said under a typed field (www/notices.js).
  ...[...document.querySelectorAll('.understood.refused')].filter(e => e.getClientRects().length)
    .map(e => ({ key: e.id.replace(/^param-/, '').replace(/-understood$/, ''), text: e.textContent, at: 'field' })),
]);

/** The page's URL once its throttled URL write has happened. */
export async function href(page) {
  await page.waitForFunction(() => !document.body.dataset.urlPending, null, 5000);
  return page.evaluate(() => location.href);
}
