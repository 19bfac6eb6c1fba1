// `./build.sh bench`: one table of performance figures, all measured in this run, against the
// budgets of the performance issue. The page and the floor must have been built (build.sh does).
//
//   core, native   criterion (benches/core.rs); its JSON estimates under target/criterion
//   core, wasm     the same workloads (src/web/bench.rs) in headless Chromium, timed from JS
//   page           gzipped bytes of every file the page loads, per language, and of a whole
//                  session; the page's own wasm (built here without the bench's exports);
//                  navigation → first tablet frame, against the floor (bench/floor: one three-d
//                  mesh, same build steps), on loopback and over an emulated slow link
//   interaction    a scripted 2 s drag of the force slider: pointer event → next painted frame
//   memory         wasm linear memory after warm-up and after 10 000 setParams calls
//
// Progress goes to stderr, the table to stdout; the figures also go to bench-results/bench.json.
// It ends with one table of the budgets (issue 35's restatement, tests/bench/bytes.mjs), each
// figure beside its budget, PASS or OVER. Timings are printed, never asserted: the bench exits 0
// whatever they are; the bytes are asserted by tests/e2e/size.test.mjs.

import { spawnSync } from 'node:child_process';
import { readFileSync, rmSync, mkdirSync, writeFileSync, existsSync, renameSync } from 'node:fs';
import { join } from 'node:path';
import os from 'node:os';
import { start, ROOT } from '../e2e/harness.mjs';
import { BUDGETS, SLOW_LINK, LANGS, languageBytes, sessionFiles, gz, kb } from './bytes.mjs';
import { gzipServer } from './serve.mjs';

const log = (...a) => console.error('[bench]', ...a);
const median = xs => { const s = [...xs].sort((a, b) => a - b); const n = s.length; return n ? (n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2) : NaN; };
const mad = xs => { const m = median(xs); return median(xs.map(x => Math.abs(x - m))); };

const RESOLUTIONS = [10, 22, 46]; // benches/core.rs: cells = res · res · 2 res
const HIGH_RES = 32;
const CHANGES = 10000;
const FIRST_FRAME_RUNS = 15;

// ---------------------------------------------------------------- core, native (criterion)
function nativeCore() {
  const dir = join(ROOT, 'target', 'criterion');
  rmSync(dir, { recursive: true, force: true }); // only this run's estimates
  log('cargo bench --bench core (criterion, about a minute)');
  const r = spawnSync('cargo', ['bench', '--bench', 'core', '--', '--noplot'], { cwd: ROOT, stdio: ['ignore', 2, 2] });
  if (r.status !== 0) throw new Error(`cargo bench failed (${r.status})`);
  const est = rel => {
    const e = JSON.parse(readFileSync(join(dir, rel, 'new', 'estimates.json'), 'utf8'));
    return { median_ms: e.median.point_estimate / 1e6, mad_ms: e.median_abs_dev.point_estimate / 1e6, mean_ms: e.mean.point_estimate / 1e6 };
  };
  const compute = RESOLUTIONS.map(res => {
    const cells = res * res * 2 * res;
    return { res, cells, ...est(join('compute', 'res', `${res}-${cells}`)) };
  });
  const update = Object.fromEntries(['state+mesh', 'state', 'mesh'].map(k => [k, est(join('update', k))]));
  return { compute, update };
}

// ---------------------------------------------------------------- browser helpers
async function newPage(env, viewport = { width: 1280, height: 900 }) {
  const context = await env.browser.newContext({ viewport });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', e => errors.push(String(e)));
  page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
  return { context, page, errors };
}

async function openLab(env, query = '') {
  const p = await newPage(env);
  await p.page.goto(`${env.base}index.html${query}`);
  await p.page.waitForFunction(() => document.body.dataset.ready === '1' || !document.getElementById('fatal').hidden, null, { timeout: 60000 });
  if (!env.noWebgl) await p.page.waitForFunction(() => performance.getEntriesByName('tablet-first-frame').length > 0, null, { timeout: 60000 });
  if (p.errors.length) throw new Error(`page errors: ${p.errors.join('; ')}`);
  return p;
}

// ---------------------------------------------------------------- core, in wasm
async function wasmCore(env) {
  const { page, context } = await openLab(env);
  const out = await page.evaluate(async ({ resolutions }) => {
    const m = await import('/www/pkg/tablet_crushing_lab.js');
    // Same shape of harness as criterion: calibrate a batch to ≥ 25 ms, warm up, 20 samples.
    function time(fn) {
      let n = 1;
      for (;;) {
        const t0 = performance.now(); fn(n); const dt = performance.now() - t0;
        if (dt >= 25 || n >= 1 << 20) break;
        n *= 2;
      }
      fn(n); // warm-up
      const per = [];
      for (let s = 0; s < 20; s++) {
        const t0 = performance.now(); fn(n); per.push((performance.now() - t0) / n);
      }
      per.sort((a, b) => a - b);
      const med = per[per.length >> 1];
      const dev = per.map(x => Math.abs(x - med)).sort((a, b) => a - b)[per.length >> 1];
      return { median_ms: med, mad_ms: dev, iterations: n };
    }
    const compute = resolutions.map(res => ({ res, ...time(n => m.benchCompute(`res=${res}`, n)) }));
    const update = time(n => m.benchUpdate('', n));
    return { compute, update };
  }, { resolutions: RESOLUTIONS });
  await context.close();
  return out;
}

// ---------------------------------------------------------------- page: bytes and first frame
/** The page opened in each language (tests/bench/bytes.mjs, as tests/e2e/size.test.mjs does):
 * its files, what loaded before the first frame, and the whole session's files; the English
 * page's files and canvas box as the figures of the page. */
async function pageBytes(env) {
  const langs = [];
  for (const lang of LANGS) {
    const b = await languageBytes(env.browser, env.base, lang);
    if (b.errors.length) throw new Error(`the page in ${lang}: ${b.errors.join('; ')}`);
    langs.push({ ...b, session: sessionFiles(ROOT, lang) });
  }
  const en = langs.find(l => l.lang === 'en');
  return {
    files: en.files, total_gzip: en.loaded_gzip, total_raw: en.loaded_raw, canvas: en.canvas,
    first_frame_gzip: en.first_frame_gzip, wasm_raw: en.wasm_raw, langs,
  };
}

// ---------------------------------------------------------------- the page's own wasm
// `./build.sh bench` builds the page with the bench's exports (src/web/bench.rs: the in-page
// timings need them), which the page does not ship; the wasm budget is the page's build. It is
// built here as build.sh builds it, without them: cargo in a target directory of its own
// (target/bench-page, so that no output is shared with a ./build.sh running beside it; the first
// time a few minutes, then only the crate), wasm-bindgen, and wasm-opt with build.sh's own flags
// (read from build.sh, so that the two cannot drift) into bench-results/page-pkg.
function wasmOpt() {
  const sh = readFileSync(join(ROOT, 'build.sh'), 'utf8');
  const m = sh.match(/"\$opt" (-Oz[^"]*?)"\$out\/\$\{name\}_bg\.wasm" -o/);
  if (!m) throw new Error("build.sh's wasm-opt call no longer matches tests/bench/run.mjs (wasmOpt): read its flags again");
  const flags = m[1].replace(/\\\n/g, ' ').trim().split(/\s+/);
  const local = join(ROOT, 'node_modules', '.bin', 'wasm-opt');
  const found = spawnSync('sh', ['-c', 'command -v wasm-opt'], { encoding: 'utf8' }).stdout.trim();
  const bin = existsSync(local) ? local : found || null;
  return bin ? { bin, flags } : null;
}

function pageWasmBuild() {
  const target = join(ROOT, 'target', 'bench-page');
  const out = join(ROOT, 'bench-results', 'page-pkg');
  const run = (cmd, args) => {
    const r = spawnSync(cmd, args, { cwd: ROOT, stdio: ['ignore', 2, 2] });
    if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} failed (${r.status ?? r.error})`);
  };
  log("the page's own wasm, without the bench's exports (target/bench-page)");
  run('cargo', ['build', '--lib', '--release', '--target', 'wasm32-unknown-unknown', '--target-dir', target]);
  rmSync(out, { recursive: true, force: true });
  run('wasm-bindgen', ['--target', 'web', '--no-typescript', '--out-dir', out, join(target, 'wasm32-unknown-unknown', 'release', 'tablet_crushing_lab.wasm')]);
  const wasm = join(out, 'tablet_crushing_lab_bg.wasm');
  const opt = wasmOpt();
  if (opt) {
    run(opt.bin, [...opt.flags, wasm, '-o', `${wasm}.opt`]);
    renameSync(`${wasm}.opt`, wasm);
  }
  // The glue minified as build.sh minifies it.
  const glue = join(out, 'tablet_crushing_lab.js');
  run(join(ROOT, 'node_modules', '.bin', 'esbuild'), [glue, '--minify', '--format=esm', '--log-level=warning', `--outfile=${glue}.min.js`]);
  renameSync(`${glue}.min.js`, glue);
  const b = readFileSync(wasm);
  const g = readFileSync(glue);
  return { raw: b.length, gzip: gz(b), wasm_opt: Boolean(opt), glue: { raw: g.length, gzip: gz(g) } };
}

/** `bytes` (pageBytes: measured on the page the bench runs, with the bench's build in www/pkg)
 * with the page's own wasm and glue (`pageWasm`) in place of the bench's, in every language's
 * files before the first frame, loaded and in a session: the page's bytes, as
 * tests/e2e/size.test.mjs counts them on ./build.sh's build. */
function pageBuildBytes(bytes, pageWasm) {
  const own = path => (/(?:^|\/)www\/pkg\/tablet_crushing_lab_bg\.wasm$/.test(path) ? pageWasm
    : /(?:^|\/)www\/pkg\/tablet_crushing_lab\.js$/.test(path) ? pageWasm.glue : null);
  const swap = files => files.map(f => { const o = own(f.path); return o ? { ...f, raw: o.raw, gzip: o.gzip } : f; });
  const sum = (list, k = 'gzip') => list.reduce((a, f) => a + f[k], 0);
  const langs = bytes.langs.map(l => {
    const files = swap(l.files);
    const session = swap(l.session.files);
    return {
      ...l, files, first_frame_gzip: sum(files.filter(f => f.early)), loaded_gzip: sum(files), loaded_raw: sum(files, 'raw'),
      wasm_raw: pageWasm.raw, session: { ...l.session, files: session, gzip: sum(session) },
    };
  });
  const en = langs.find(l => l.lang === 'en');
  return {
    files: [...en.files].sort((a, b) => b.gzip - a.gzip), total_gzip: en.loaded_gzip, total_raw: en.loaded_raw,
    first_frame_gzip: en.first_frame_gzip, langs, bench_wasm_raw: bytes.wasm_raw,
  };
}

// A new window's first compositor frames cost SwiftShader up to ~350 ms and land at random inside
// the measured interval (page and floor alike), so each run first opens about:blank and lets the
// window settle: what is timed is a navigation, with a cold cache (a fresh context each run).
const SETTLE_MS = 500;

/** `runs` first frames of `url` (navigation → the performance mark `mark`); over `link` (a
 * SLOW_LINK, emulated by Chromium's network conditions) when given, which then also gives the
 * bytes that crossed the link before the mark (resource timing's transferSize: headers and the
 * encoded bodies). */
async function firstFrame(env, url, mark, runs, link = null) {
  const times = [];
  const transfer = [];
  for (let i = 0; i < runs; i++) {
    const { page, context, errors } = await newPage(env); // fresh context: cold cache each time
    await page.goto('about:blank');
    await page.waitForTimeout(SETTLE_MS);
    if (link) {
      const cdp = await context.newCDPSession(page);
      await cdp.send('Network.enable');
      await cdp.send('Network.emulateNetworkConditions', {
        offline: false, latency: link.latency_ms,
        downloadThroughput: link.down_kbit * 1000 / 8, uploadThroughput: link.up_kbit * 1000 / 8,
      });
    }
    await page.goto(url);
    await page.waitForFunction(m => performance.getEntriesByName(m).length > 0, mark, { timeout: link ? 120000 : 60000 })
      .catch(e => { throw new Error(`${url}: no ${mark} (${errors.join('; ') || e.message})`); });
    const t = await page.evaluate(m => {
      const at = performance.getEntriesByName(m)[0].startTime;
      const entries = [...performance.getEntriesByType('navigation'), ...performance.getEntriesByType('resource').filter(e => e.responseEnd <= at)];
      return { at, bytes: entries.reduce((a, e) => a + e.transferSize, 0) };
    }, mark);
    times.push(t.at);
    transfer.push(t.bytes);
    if (errors.length) throw new Error(`${url}: ${errors.join('; ')}`);
    await context.close();
  }
  return { median_ms: median(times), mad_ms: mad(times), runs: times, transfer_bytes: median(transfer) };
}

// The slow link (issue 35): the page and the floor, alternating, each load in a fresh context
// over SLOW_LINK, from a server that sends gzip as a host would (tests/bench/serve.mjs; the
// harness's python server sends every file raw). A load takes seconds: fewer runs than above.
const SLOW_RUNS = 5;

async function slowFirstFrames(env, box) {
  const size = `w=${Math.round(box.width)}&h=${Math.round(box.height)}`;
  const server = await gzipServer(ROOT);
  const variants = {
    page: ['index.html', 'tablet-first-frame'],
    floor: [`bench/floor/index.html?${size}`, 'floor-first-frame'],
  };
  const runs = { page: [], floor: [] };
  try {
    for (let i = 0; i < SLOW_RUNS; i++) {
      for (const [k, [url, mark]] of Object.entries(variants)) runs[k].push(await firstFrame(env, `${server.base}${url}`, mark, 1, SLOW_LINK));
    }
  } finally {
    await server.close();
  }
  return Object.fromEntries(Object.entries(runs).map(([k, v]) => {
    const times = v.flatMap(x => x.runs);
    return [k, { median_ms: median(times), mad_ms: mad(times), runs: times, transfer_bytes: median(v.map(x => x.transfer_bytes)) }];
  }));
}

/** The slow link, as the bench says it. */
const linkText = l => `${l.down_kbit / 1000} Mbit/s down, ${l.up_kbit} kbit/s up, ${l.latency_ms} ms`;

// Decomposition of the first-frame ratio, three pages generated at each run from the page and
// the floor, so they follow them: the floor's code inside the page's HTML and CSS (what the
// page's document costs a one-mesh page), the floor with one heading of text (what the first text
// costs), and the page's wasm set up exactly as the floor sets up its mesh, on the floor's bare
// page (what our module and Lab cost).

/** Writes bench/floor/<name>: `source` with each [pattern, replacement] applied. Every pattern
 * must match, so a changed source stops the bench instead of measuring something else. */
function variant(source, name, steps) {
  let out = readFileSync(join(ROOT, source), 'utf8');
  for (const [re, by] of steps) {
    if (!re.test(out)) throw new Error(`${name}: ${source} no longer matches ${re}`);
    out = out.replace(re, by);
  }
  writeFileSync(join(ROOT, 'bench', 'floor', name), out);
  return { path: `bench/floor/${name}`, html: out };
}

function floorInPage() {
  // A module file beside the floor's build, not an inline script: the page's own
  // Content-Security-Policy (kept: it is part of its document) allows only its site's scripts.
  writeFileSync(join(ROOT, 'bench', 'floor', 'pkg', 'in-page.js'), `import init, { draw } from './floor.js';
await init();
const box = document.getElementById('canvas-box'), canvas = document.getElementById('view');
const b = box.getBoundingClientRect(), cs = getComputedStyle(box);
canvas.width = Math.round((b.width - parseFloat(cs.borderLeftWidth) - parseFloat(cs.borderRightWidth)) * devicePixelRatio);
canvas.height = Math.round((b.height - parseFloat(cs.borderTopWidth) - parseFloat(cs.borderBottomWidth)) * devicePixelRatio);
requestAnimationFrame(() => { draw(canvas); performance.mark('floor-first-frame'); });
`);
  const floorScript = '<script type="module" src="/bench/floor/pkg/in-page.js"></script>';
  // None of the page's own scripts (inline or not) stay: only its markup and styles.
  const { path, html } = variant('index.html', 'in-page.html', [
    [/<head>/, '<head>\n<base href="/">'],
    [/<script\b[^>]*>[\s\S]*?<\/script>\n?/g, ''],
    [/<link rel="modulepreload"[^>]*>\n/g, ''],
    [/<\/head>/, `${floorScript}\n</head>`],
  ]);
  if ((html.match(/<script\b/g) || []).length !== 1) throw new Error('in-page.html: a script of the page was left in');
  return path;
}

function floorWithHeading() {
  return variant('bench/floor/index.html', 'heading.html', [
    [/<body><div id="box">/, '<body><h1>Tablet Crushing Lab</h1><div id="box">'],
  ]).path;
}

/** No shell, no pre-compile, no early context: the Lab where the floor's draw() stands. */
function pageWasmAsFloor() {
  return variant('bench/floor/index.html', 'page-wasm.html', [
    [/import init, \{ draw, redraw \} from '\.\/pkg\/floor\.js';/, "import init, { Lab } from '../../www/pkg/tablet_crushing_lab.js';"],
    [/ *window\.floorRedraw = redraw;\n/, ''],
    [/draw\(canvas\);\n(\s*)performance\.mark\('floor-first-frame'\);/,
      "const lab = new Lab(canvas, '');\n$1lab.resize(r.width, r.height, devicePixelRatio);\n$1if (lab.render()) performance.mark('tablet-first-frame');"],
  ]).path;
}

// ---------------------------------------------------------------- frame cost: page vs floor
// Median interval between animation frames when every frame redraws: the page turned by 1° per
// frame (its view-only path, no recompute; fast changes, so at its interactive scale) and the
// floor redrawn. And the GPU time of one full-resolution frame (render + readPixels, which
// waits for the GPU): the page's own calibration (www/resolution.js) and the same timing of the floor.
async function frameCost(page, which) {
  return page.evaluate(async which => {
    // No `new Function`: the page's Content-Security-Policy has no 'unsafe-eval'.
    const step = which === 'page' ? i => window.tabletSim.setParams({ az: 30 + (i % 60) }) : () => window.floorRedraw();
    const ts = [];
    await new Promise(done => {
      let i = 0;
      const f = t => { ts.push(t); step(i); if (++i < 30) requestAnimationFrame(f); else done(); };
      requestAnimationFrame(f);
    });
    const iv = ts.slice(2).map((t, i) => t - ts[i + 1]).sort((a, b) => a - b);
    return iv[iv.length >> 1];
  }, which);
}

async function floorGpuFrame(page) {
  return page.evaluate(() => {
    const gl = document.getElementById('view').getContext('webgl2');
    const px = new Uint8Array(4);
    const once = () => { const t0 = performance.now(); window.floorRedraw(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px); return performance.now() - t0; };
    once();
    return Math.min(once(), once(), once());
  });
}

/** The page's calibration of its frame cost (www/resolution.js, "Interactive resolution"). */
async function calibration(page) {
  await page.waitForFunction(() => document.getElementById('view').dataset.interactiveScale !== undefined, null, { timeout: 30000 });
  return page.$eval('#view', c => ({ full_ms: Number(c.dataset.fullFrameMs), fixed_ms: Number(c.dataset.fixedFrameMs), scale: Number(c.dataset.interactiveScale) }));
}

// ---------------------------------------------------------------- interaction: drag the force
async function drag(env, query) {
  const { page, context } = await openLab(env, query);
  const cal = env.noWebgl ? { scale: NaN } : await calibration(page);
  const slider = page.locator('#param-F');
  await slider.scrollIntoViewIfNeeded();
  const box = await slider.boundingBox();
  await page.evaluate(() => {
    // rAF timestamps for frame intervals; pointer events' timeStamp → the time after the next
    // frame's rendering step (a message posted from the rAF callback runs after it).
    const b = window.__bench = { frames: [], lat: [], pending: [], on: true };
    const channel = new MessageChannel();
    channel.port1.onmessage = e => { const now = performance.now(); for (const t of e.data) b.lat.push(now - t); };
    const loop = ts => {
      if (!b.on) return;
      b.frames.push(ts);
      if (b.pending.length) { channel.port2.postMessage(b.pending); b.pending = []; }
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
    addEventListener('pointermove', e => { if (e.buttons) b.pending.push(e.timeStamp); }, { capture: true, passive: true });
  });
  await page.waitForTimeout(1000); // idle frames: the display's frame interval
  const y = box.y + box.height / 2;
  const [x0, x1] = [box.x + 0.1 * box.width, box.x + 0.9 * box.width];
  await page.mouse.move(x0, y);
  await page.mouse.down();
  const tDrag0 = await page.evaluate(() => performance.now());
  const t0 = Date.now();
  for (;;) {
    const t = (Date.now() - t0) / 2000;
    if (t >= 1) break;
    await page.mouse.move(x0 + (x1 - x0) * t, y);
    const next = t0 + Math.ceil((Date.now() - t0 + 1) / 16) * 16;
    await new Promise(r => setTimeout(r, Math.max(0, next - Date.now())));
  }
  await page.mouse.up();
  await page.waitForTimeout(200);
  const r = await page.evaluate(t0 => {
    const b = window.__bench; b.on = false;
    return { frames: b.frames, lat: b.lat, t0, force: window.tabletSim.getState().params.F };
  }, tDrag0);
  await context.close();
  const idle = r.frames.filter(t => t < r.t0);
  const idleIv = idle.slice(1).map((t, i) => t - idle[i]);
  const base = median(idleIv);
  const during = r.frames.filter(t => t >= r.t0 && t <= r.t0 + 2000);
  const iv = during.slice(1).map((t, i) => t - during[i]);
  const long = iv.filter(x => x > 1.5 * base);
  const dropped = long.reduce((a, x) => a + Math.max(1, Math.round(x / base) - 1), 0);
  return {
    query, events: r.lat.length, median_ms: median(r.lat), worst_ms: Math.max(...r.lat), scale: cal.scale,
    frame_interval_ms: base, frames: during.length, long_intervals: long.length, dropped,
    worst_interval_ms: Math.max(...iv),
  };
}

// ---------------------------------------------------------------- the cost of a change
// One setParams({ F }) end to end, split by stage: the page's own functions are wrapped from here
// (the app is the one www/app.js module instance the page runs), so the split needs nothing in
// the page. `changes` isolated changes (one per displayed frame: each shows at once) give the
// split; `loop` changes in a tight loop (a frame every 500, as the memory run) give the cost per
// change and its p95; a scripted drag of the force slider gives the state conversions and the
// views' passes per displayed frame.
const LOOP_CHANGES = 5000;
const ISOLATED_CHANGES = 300;

async function changeCost(env) {
  const { page, context } = await openLab(env);
  await page.waitForTimeout(1500); // the idle calibration of the 3D view runs first
  const out = await page.evaluate(async ({ isolated, loop }) => {
    const m = await import('/www/pkg/tablet_crushing_lab.js');
    const sim = window.tabletSim;
    // The page's app (it runs the shell's bundle: www/api.js exposes it for tests and this);
    // a page from before the bundle is found through its module's prototype.
    let app = window.__tabletSimApp;
    if (!app) {
      const { App } = await import('/www/app.js');
      const apply = App.prototype.apply;
      App.prototype.apply = function (...a) { app = this; return apply.apply(this, a); };
      sim.setParams({ F: sim.getState().params.F });
      App.prototype.apply = apply;
    }
    // Each stage's time in the current change (`rec`), and how often the state is converted
    // and the views shown (`count`).
    let rec = {};
    const count = { conversions: 0, passes: 0 };
    const wrap = (stage, obj, key, counter) => {
      const f = obj[key];
      obj[key] = function (...a) {
        if (counter) count[counter]++;
        const t0 = performance.now();
        try { return f.apply(this, a); } finally { rec[stage] = (rec[stage] || 0) + performance.now() - t0; }
      };
    };
    wrap('wasm: lab.update (params, laws, mesh, state conversion)', app.lab, 'update', 'conversions');
    wrap('controls', app.views.controls, 'show');
    wrap('readouts', app.views, 'readouts');
    wrap('charts', app.charts, 'show');
    wrap('charts', app.charts, 'setOverlays');
    app.overlayProviders = app.overlayProviders.map(f => { const o = { f }; wrap('charts', o, 'f'); return o.f; });
    app.shownListeners = app.shownListeners.map(f => { const o = { f }; wrap('teaching layer (flags, tables, aria text, screens)', o, 'f'); return o.f; });
    wrap('link (URL write, rate-limited)', app.views.url, 'sync');
    wrap('resolution, 3D frame request', app.views.resolution, 'noteChange');
    wrap('resolution, 3D frame request', app.views, 'requestFrame');
    wrap('views pass', app, 'show', 'passes');
    window.__costCount = () => ({ ...count });
    const frame = () => new Promise(r => requestAnimationFrame(r));
    const fmax = sim.getState().outputs.force_max_n;
    const force = i => Number((fmax * (0.05 + 0.9 * ((i * 0.618034) % 1))).toPrecision(4));
    const median = xs => { const s = [...xs].sort((a, b) => a - b); return s.length ? s[s.length >> 1] : NaN; };
    // performance.now() is coarsened to 0.1 ms here (no cross-origin isolation): a stage's
    // figure is the mean of its lower 90 % of samples (the top 10 %: other processes, GC).
    const trimmed = xs => { const s = [...xs].sort((a, b) => a - b).slice(0, Math.max(1, Math.floor(xs.length * 0.9))); return s.reduce((a, b) => a + b, 0) / s.length; };
    const pct = (xs, q) => { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.floor(q * s.length))]; };

    // Isolated changes: setParams, then the frame (which also draws the 3D view).
    const stages = {};
    const totals = [];
    for (let i = 0; i < 50; i++) { sim.setParams({ F: force(i) }); await frame(); }
    for (let i = 0; i < isolated; i++) {
      rec = {};
      const t0 = performance.now();
      sim.setParams({ F: force(i + 50) });
      const total = performance.now() - t0;
      await frame();
      totals.push(total);
      for (const k of Object.keys(stages)) if (!(k in rec)) stages[k].push(0);
      for (const [k, v] of Object.entries(rec)) (stages[k] ||= Array(i).fill(0)).push(v);
    }
    const split = Object.fromEntries(Object.entries(stages).map(([k, v]) => [k, trimmed(v)]));
    split['setParams, whole'] = trimmed(totals);

    // The core's own update (compute_state + mesh), in this page, as the wasm core section times it.
    const time = fn => {
      let n = 1;
      for (;;) { const t0 = performance.now(); fn(n); if (performance.now() - t0 >= 25 || n >= 1 << 20) break; n *= 2; }
      fn(n);
      const per = [];
      for (let s = 0; s < 20; s++) { const t0 = performance.now(); fn(n); per.push((performance.now() - t0) / n); }
      return median(per);
    };
    const core = time(n => m.benchUpdate('', n));
    const view = m.benchStateView ? time(n => m.benchStateView('', n)) : NaN;
    // A whole state converted (a handle of its own: the page's keeps what it sent).
    const side = new m.Lab(undefined, '');
    const whole = time(n => { for (let i = 0; i < n; i++) side.state(); });
    side.free();

    // Tight loop: the time of each call (its p95), of each block of 50 calls (the median cost
    // per change, at a resolution the coarse clock allows), and the passes the loop caused (in
    // the calls or in their frames).
    const calls = [];
    const blocks = [];
    const coreBlocks = [];
    count.passes = 0;
    let passMs = 0;
    let block = performance.now();
    for (let i = 0; i < loop; i++) {
      rec = {};
      const t0 = performance.now();
      sim.setParams({ F: force(i) });
      const t1 = performance.now();
      calls.push(t1 - t0);
      passMs += rec['views pass'] || 0;
      if (i % 50 === 49) {
        blocks.push((t1 - block) / 50);
        // The core's update for as many changes, right after: the ratio in the same conditions
        // (on a shared machine the load changes within a run).
        const c0 = performance.now();
        m.benchUpdate('', 50);
        coreBlocks.push((performance.now() - c0) / 50);
        block = performance.now();
      }
      if (i % 500 === 499) { rec = {}; await frame(); passMs += rec['views pass'] || 0; block = performance.now(); }
    }
    rec = {};
    await frame();
    passMs += rec['views pass'] || 0;
    return {
      split, core_ms: core, view_ms: view, whole_state_ms: whole,
      loop: {
        changes: loop, median_ms: median(blocks), p95_ms: pct(calls, 0.95), mean_ms: calls.reduce((a, b) => a + b, 0) / loop, passes: count.passes, pass_ms: passMs,
        core_ms: median(coreBlocks), ratio: median(blocks.map((b, k) => b / coreBlocks[k])),
      },
      count,
    };
  }, { isolated: ISOLATED_CHANGES, loop: LOOP_CHANGES });

  // A drag of the force slider (120 pointer moves, as fast as they come): per displayed frame,
  // the state conversions and the views' passes.
  const slider = page.locator('#param-F');
  await slider.scrollIntoViewIfNeeded();
  const box = await slider.boundingBox();
  await page.evaluate(() => {
    const b = window.__cost = { per: [], last: null, on: true };
    const tick = () => {
      if (!b.on) return;
      const c = window.__costCount();
      if (b.last) b.per.push({ conversions: c.conversions - b.last.conversions, passes: c.passes - b.last.passes });
      b.last = c;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  const y = box.y + box.height / 2;
  const [x0, x1] = [box.x + 0.1 * box.width, box.x + 0.9 * box.width];
  await page.mouse.move(x0, y);
  await page.mouse.down();
  for (let i = 1; i <= 120; i++) await page.mouse.move(x0 + (x1 - x0) * i / 120, y);
  await page.mouse.up();
  await page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));
  const per = await page.evaluate(() => { window.__cost.on = false; return window.__cost.per; });
  const moving = per.filter(f => f.conversions > 0 || f.passes > 0);
  // The pointer moves above come about one a frame here; a fast pointer gives several in a frame:
  // 20 input events of the slider in one animation frame, counted in that frame.
  const burst = await page.evaluate(() => new Promise(resolve => requestAnimationFrame(() => {
    const c0 = window.__costCount();
    const slider = document.getElementById('param-F');
    for (let i = 0; i < 20; i++) {
      slider.value = String(200 + 30 * i);
      slider.dispatchEvent(new Event('input', { bubbles: true }));
    }
    const c1 = window.__costCount();
    resolve({ conversions: c1.conversions - c0.conversions, passes: c1.passes - c0.passes });
  })));
  out.drag = {
    frames: moving.length,
    max_conversions: Math.max(0, burst.conversions, ...moving.map(f => f.conversions)),
    max_passes: Math.max(0, burst.passes, ...moving.map(f => f.passes)),
    conversions: moving.reduce((a, f) => a + f.conversions, 0),
    passes: moving.reduce((a, f) => a + f.passes, 0),
    burst,
  };
  await context.close();
  return out;
}

// ---------------------------------------------------------------- memory over 10 000 changes
async function memory(env) {
  const { page, context } = await openLab(env);
  const out = await page.evaluate(async changes => {
    const m = await import('/www/pkg/tablet_crushing_lab.js');
    const sim = await window.tabletSim.ready;
    const fmax = sim.getState().outputs.force_max_n;
    const frame = () => new Promise(r => requestAnimationFrame(r));
    const run = async (n, offset) => {
      for (let i = 0; i < n; i++) {
        sim.setParams({ F: Number((fmax * (((i + offset) * 0.618034) % 1)).toPrecision(4)) });
        if (i % 500 === 499) await frame(); // let frames be drawn as in use
      }
      await frame();
    };
    await run(500, 0); // warm-up
    const warm = m.wasmMemoryBytes();
    const t0 = performance.now();
    await run(changes, 500);
    const ms = performance.now() - t0;
    return { warm, after: m.wasmMemoryBytes(), ms_per_change: ms / changes };
  }, CHANGES);
  await context.close();
  return out;
}

// ---------------------------------------------------------------- table
// Three significant digits; a figure of more digits (a slow link's 3 270 ms) whole, not as 3.27e+3.
const fmt = (x, d = 3) => {
  if (x === undefined || Number.isNaN(x)) return '–';
  const p = Number(x).toPrecision(d);
  return p.includes('e+') ? String(Math.round(x)) : p;
};
const ms = (x, dev) => `${fmt(x)} ms${dev !== undefined ? ` ± ${fmt(dev, 2)}` : ''}`;

function table(r) {
  const rows = [];
  const sec = t => rows.push(['', ''], [`## ${t}`, '']);
  const row = (k, v) => rows.push([k, v]);
  sec('Core, native (criterion: median ± median abs. deviation)');
  for (const c of r.native.compute) row(`compute, res=${c.res} (${c.cells} cells)`, ms(c.median_ms, c.mad_ms));
  row('update: compute_state + mesh, res=10', ms(r.native.update['state+mesh'].median_ms, r.native.update['state+mesh'].mad_ms));
  row('  of which compute_state', ms(r.native.update.state.median_ms, r.native.update.state.mad_ms));
  row('  of which mesh', ms(r.native.update.mesh.median_ms, r.native.update.mesh.mad_ms));
  sec('Core, wasm in Chromium (20 samples: median ± median abs. deviation; ratio to native)');
  r.native.compute.forEach((c, i) => {
    const w = r.wasm.compute[i];
    row(`compute, res=${c.res} (${c.cells} cells)`, `${ms(w.median_ms, w.mad_ms)}   ×${fmt(w.median_ms / c.median_ms)}`);
  });
  row('update: compute_state + mesh, res=10', `${ms(r.wasm.update.median_ms, r.wasm.update.mad_ms)}   ×${fmt(r.wasm.update.median_ms / r.native.update['state+mesh'].median_ms)}`);
  const bytes = pageBuildBytes(r.bytes, r.page_wasm);
  sec('Page (gzip -9 of each file the English page loads; the wasm and its glue the page\'s own build)');
  for (const f of bytes.files) row(`${f.path}${f.early ? ' (before the first frame)' : ''}`, `${kb(f.gzip)} (raw ${kb(f.raw)})`);
  row('total', `${kb(bytes.total_gzip)} (raw ${kb(bytes.total_raw)})`);
  row('  of which before the first frame', kb(bytes.first_frame_gzip));
  languageRows(row, bytes.langs);
  row('the page\'s own wasm (its build, without the bench\'s exports)', `${kb(r.page_wasm.raw)} raw, ${kb(r.page_wasm.gzip)} gzipped${r.page_wasm.wasm_opt ? '' : ' (no wasm-opt found: unoptimised)'}`);
  row('  the bench\'s build, which the timings here run', `${kb(bytes.bench_wasm_raw)} raw`);
  row(`first tablet frame (median of ${r.first.page.runs.length}, cold cache, settled window)`, ms(r.first.page.median_ms, r.first.page.mad_ms));
  row(`floor: one three-d mesh (median of ${r.first.floor.runs.length}, same)`, ms(r.first.floor.median_ms, r.first.floor.mad_ms));
  row('ratio page / floor', `×${fmt(r.first.page.median_ms / r.first.floor.median_ms)}`);
  row('  the floor with one heading of text above it', `${ms(r.first.floor_heading.median_ms, r.first.floor_heading.mad_ms)}   ×${fmt(r.first.floor_heading.median_ms / r.first.floor.median_ms)} of the floor`);
  row('  the floor inside the page\'s HTML and CSS', `${ms(r.first.floor_in_page.median_ms, r.first.floor_in_page.mad_ms)}   ×${fmt(r.first.floor_in_page.median_ms / r.first.floor.median_ms)} of the floor`);
  row('  the page\'s wasm (Lab) set up as the floor, on a bare page', `${ms(r.first.page_code.median_ms, r.first.page_code.mad_ms)}   ×${fmt(r.first.page_code.median_ms / r.first.floor.median_ms)} of the floor`);
  row('  control, the compositor in software (WebGL still SwiftShader)', `floor ${ms(r.first_sw.floor.median_ms, r.first_sw.floor.mad_ms)}; ${ratiosToFloor(r.first_sw)}`);
  slowRows(row, r.slow);
  row(`full frame GPU time, page (canvas ${r.frame.canvas.join(' × ')})`, `${ms(r.frame.calibration.full_ms)} (of which fixed ${ms(r.frame.calibration.fixed_ms)}) → interactive scale ${fmt(r.frame.calibration.scale)}`);
  row('full frame GPU time, floor', `${ms(r.frame.floor_gpu_ms)}   ratio ×${fmt(r.frame.calibration.full_ms / r.frame.floor_gpu_ms)}`);
  row('frame interval, page turned 1° a frame (interactive scale)', ms(r.frame.page_ms));
  row('frame interval, floor redrawn each frame (full)', ms(r.frame.floor_ms));
  sec('Interaction: 2 s drag of the force, pointer event → next painted frame');
  for (const d of r.drag) {
    row(`${d.query || 'default (res=10)'}: median / worst`, `${ms(d.median_ms)} / ${ms(d.worst_ms)} (${d.events} events, interactive scale ${fmt(d.scale)})`);
    row(`${d.query || 'default (res=10)'}: frames dropped`, `${d.dropped} (${d.long_intervals} of ${d.frames - 1} intervals > 1.5 × ${fmt(d.frame_interval_ms)} ms; worst ${ms(d.worst_interval_ms)})`);
  }
  const c = r.drag_without_webgl;
  row('control, WebGL off (no 3D view): median / worst', `${ms(c.median_ms)} / ${ms(c.worst_ms)} (${c.events} events)`);
  row('control, WebGL off: frames dropped', `${c.dropped} (worst interval ${ms(c.worst_interval_ms)})`);
  changeSection(sec, row, r.change);
  sec(`Memory: wasm linear memory`);
  row('after warm-up (500 changes)', kb(r.memory.warm));
  row(`after ${CHANGES} more setParams({F})`, `${kb(r.memory.after)} (${fmt(r.memory.ms_per_change)} ms per change)`);

  const w = Math.max(...rows.filter(([k]) => !k.startsWith('## ')).map(([k]) => k.length));
  const figures = rows.map(([k, v]) => (k.startsWith('## ') || !k ? k : `${k.padEnd(w)}  ${v}`)).join('\n').trim();
  return `${figures}\n\n${budgetTable(r.budgets)}`;
}

/** The bytes per language: before the first frame, what the page loaded, a whole session. */
function languageRows(row, langs) {
  for (const l of langs) {
    row(`${l.lang}: before the first frame / loaded with the page (${l.files.length} files)`, `${kb(l.first_frame_gzip)} / ${kb(l.loaded_gzip)}`);
    row(`${l.lang}: everything a session can load (${l.session.files.length} files: every chunk, the ${l.lang} texts, the math font)`, `${kb(l.session.gzip)} (of which the math font ${kb(l.session.font)})`);
  }
}

/** The first frames over the slow link. */
function slowRows(row, slow) {
  row(`slow link (${linkText(SLOW_LINK)}; gzip; median of ${slow.page.runs.length}): page`, `${ms(slow.page.median_ms, slow.page.mad_ms)} (${kb(slow.page.transfer_bytes)} over the link before it)`);
  row('  the floor, over the same link', `${ms(slow.floor.median_ms, slow.floor.mad_ms)} (${kb(slow.floor.transfer_bytes)})   page ×${fmt(slow.page.median_ms / slow.floor.median_ms)} of the floor`);
}

/** The budgets as one table: what, the figure, the budget, PASS or OVER (– where a figure is
 * printed without a budget). */
function budgetTable(budgets) {
  const head = ['measure (the budgets as issue 35 restates them; timings printed, never asserted)', 'figure', 'budget', 'mark'];
  const lines = [head, ...budgets.map(x => [x.name, x.value, x.budget, x.ok === null ? '–' : x.ok ? 'PASS' : 'OVER'])];
  const w = head.map((_, i) => Math.max(...lines.map(l => l[i].length)));
  const line = l => l.map((c, i) => c.padEnd(w[i])).join('  ').trimEnd();
  return ['## Budgets', line(head), w.map(n => '-'.repeat(n)).join('  '), ...lines.slice(1).map(line)].join('\n');
}

/** The cost of a change (changeCost): the split of one change by stage, the loop, the drag. */
function changeSection(sec, row, c) {
  sec(`The cost of a change: setParams({ F }) by stage, ${ISOLATED_CHANGES} isolated changes (one per frame; mean of the lower 90 %)`);
  for (const [k, v] of Object.entries(c.split).sort(([a], [b]) => (a === 'setParams, whole') - (b === 'setParams, whole'))) row(k, ms(v));
  row('  the core\'s update in wasm (compute_state + mesh), same page', ms(c.core_ms));
  row('  the state\'s view built in Rust (readouts, spoken, what applies; no conversion)', ms(c.view_ms));
  row('  a whole state converted (Lab.state)', ms(c.whole_state_ms));
  row(`tight loop of ${c.loop.changes} setParams: median of 50-call blocks / p95 / mean per call`, `${ms(c.loop.median_ms)} / ${ms(c.loop.p95_ms)} / ${ms(c.loop.mean_ms)}`);
  row('  views\' passes it caused (in the calls or their frames)', `${c.loop.passes} (${ms(c.loop.pass_ms)} in all)`);
  row('  the core\'s update, 50 after each block of 50 changes: median', ms(c.loop.core_ms));
  row('  page / core per change (median over the blocks of block / core after it)', `×${fmt(c.loop.ratio)}`);
  row(`drag of the force slider (${c.drag.frames} frames with a change)`, `${c.drag.conversions} conversions, ${c.drag.passes} views' passes`);
  row('  20 input events of the slider in one frame', `${c.drag.burst.conversions} conversions, ${c.drag.burst.passes} views' passes in that frame`);
  row('  per displayed frame, at most (drag and burst)', `${c.drag.max_conversions} conversions, ${c.drag.max_passes} views' passes`);
}

/** The budgets of the cost of a change: the drag's (issue 35 keeps them) and issue 20's two
 * others, which stand. */
function changeBudgets(c) {
  const ratio = c.loop.ratio;
  return [
    { name: 'a drag: state conversions per displayed frame', ok: c.drag.max_conversions <= BUDGETS.drag_conversions, value: `at most ${c.drag.max_conversions}`, budget: `≤ ${BUDGETS.drag_conversions}` },
    { name: 'a drag: views\' passes (DOM writes) per displayed frame', ok: c.drag.max_passes <= BUDGETS.drag_passes, value: `at most ${c.drag.max_passes}`, budget: `≤ ${BUDGETS.drag_passes}` },
    { name: 'median page cost per change / the core\'s update in wasm (issue 20)', ok: ratio <= 2.5, value: `×${fmt(ratio)} (${ms(c.loop.median_ms)} / ${ms(c.loop.core_ms)})`, budget: '≤ ×2.5' },
    { name: 'p95 of setParams in a tight loop (issue 20)', ok: c.loop.p95_ms <= 2, value: ms(c.loop.p95_ms), budget: '≤ 2 ms' },
  ];
}

/** The bytes' budgets, per language, and the page's own wasm. */
function byteBudgets(langs, pageWasm) {
  return [
    ...langs.flatMap(l => [
      { name: `${l.lang}: gzipped before the first frame`, ok: l.first_frame_gzip <= BUDGETS.first_frame_gzip, value: kb(l.first_frame_gzip), budget: `≤ ${BUDGETS.first_frame_gzip / 1024} KB` },
      { name: `${l.lang}: a whole session, the math font included`, ok: l.session.gzip <= BUDGETS.session_gzip, value: kb(l.session.gzip), budget: `≤ ${BUDGETS.session_gzip / 1024} KB` },
    ]),
    { name: 'the page\'s wasm, raw (its own build, not the bench\'s)', ok: pageWasm.raw <= BUDGETS.wasm_raw, value: `${kb(pageWasm.raw)} (${pageWasm.raw} bytes)`, budget: `≤ ${BUDGETS.wasm_raw / 1024} KB` },
  ];
}

function budgets(r) {
  const upd = r.native.update['state+mesh'].median_ms;
  const ratios = [...r.native.compute.map((c, i) => r.wasm.compute[i].median_ms / c.median_ms), r.wasm.update.median_ms / upd];
  const dflt = r.drag[0];
  return [
    ...firstFrameBudgets(r.first),
    ...slowBudgets(r.slow),
    ...byteBudgets(pageBuildBytes(r.bytes, r.page_wasm).langs, r.page_wasm),
    ...changeBudgets(r.change),
    { name: 'frames dropped in the default drag (a GPU figure: SwiftShader here)', ok: null, value: `${dflt.dropped} (WebGL off: ${r.drag_without_webgl.dropped})`, budget: 'printed' },
    { name: 'default-resolution update, native (issue 6)', ok: upd < 0.2, value: ms(upd), budget: '< 0.2 ms' },
    { name: 'wasm / native, worst of the four workloads (issue 6)', ok: Math.max(...ratios) <= 1.5, value: `×${fmt(Math.max(...ratios))}`, budget: '≤ ×1.5' },
    { name: `memory over ${CHANGES} changes (issue 6)`, ok: r.memory.after <= r.memory.warm, value: `${kb(r.memory.warm)} → ${kb(r.memory.after)}`, budget: 'no growth' },
  ];
}

/** The first frame of the page, the floor and the three pages between them (or those of
 * `only`), alternating: `box` the page's canvas box (the floor draws at its size). */
async function firstFrames(env, box, only = null) {
  const size = `w=${Math.round(box.width)}&h=${Math.round(box.height)}`;
  const variants = {
    page: ['index.html', 'tablet-first-frame'],
    floor: [`bench/floor/index.html?${size}`, 'floor-first-frame'],
    floor_heading: [`${floorWithHeading()}?${size}`, 'floor-first-frame'],
    floor_in_page: [floorInPage(), 'floor-first-frame'],
    page_code: [`${pageWasmAsFloor()}?${size}`, 'tablet-first-frame'],
  };
  if (only) for (const k of Object.keys(variants)) if (!only.includes(k)) delete variants[k];
  const runs = Object.fromEntries(Object.keys(variants).map(k => [k, []]));
  // Alternating, many runs: a cold context's first frame in SwiftShader varies by ±30 %.
  for (let i = 0; i < FIRST_FRAME_RUNS; i++) {
    for (const [k, [url, mark]] of Object.entries(variants)) runs[k].push(...(await firstFrame(env, `${env.base}${url}`, mark, 1)).runs);
  }
  return Object.fromEntries(Object.entries(runs).map(([k, v]) => [k, { median_ms: median(v), mad_ms: mad(v), runs: v }]));
}

/** The control of the first frames: the same pages in a browser whose compositor draws in
 * software (`--disable-gpu-compositing`; WebGL stays in SwiftShader). What the ratios lose there
 * is SwiftShader compositing the page's text and boxes, which a GPU does in well under a
 * millisecond; what they keep is the CPU's work (parsing, layout, modules, the wasm's set-up). */
async function firstFramesSoftwareCompositing(box) {
  const control = await start({ extraFlags: ['--disable-gpu-compositing'] });
  try {
    return await firstFrames(control, box, ['page', 'floor', 'floor_heading', 'floor_in_page']);
  } finally {
    await control.stop();
  }
}

/** `first`'s ratios to its floor, as the bench prints them. */
const ratiosToFloor = first => Object.entries(first).filter(([k]) => k !== 'floor').map(([k, v]) => `${k} ×${fmt(v.median_ms / first.floor.median_ms)}`).join(', ');

/** The first frame's budget (issue 35: the page within ×1.25 of the floor inside the page's
 * own HTML and CSS, same run), and the other ratios, printed. */
function firstFrameBudgets(first) {
  const r = k => first[k].median_ms / first.floor.median_ms;
  const ff = first.page.median_ms / first.floor_in_page.median_ms;
  const printed = (name, k) => ({ name, ok: null, value: `×${fmt(r(k))}`, budget: 'printed' });
  return [
    { name: 'first frame: the page / the floor inside the page\'s HTML and CSS', ok: ff <= BUDGETS.first_frame_ratio, value: `×${fmt(ff)} (${ms(first.page.median_ms)} / ${ms(first.floor_in_page.median_ms)})`, budget: `≤ ×${BUDGETS.first_frame_ratio}` },
    printed('  the page / the floor', 'page'),
    printed('  the floor inside the page\'s HTML and CSS / the floor', 'floor_in_page'),
    printed('  the floor with one heading / the floor', 'floor_heading'),
    printed('  the page\'s wasm set up as the floor / the floor', 'page_code'),
  ];
}

/** The slow link's first frames: printed, beside the link. */
function slowBudgets(slow) {
  return [
    { name: 'slow link: first frame, the page', ok: null, value: ms(slow.page.median_ms), budget: `printed (${linkText(SLOW_LINK)})` },
    { name: 'slow link: first frame, the floor', ok: null, value: `${ms(slow.floor.median_ms)} (page ×${fmt(slow.page.median_ms / slow.floor.median_ms)})`, budget: 'printed' },
  ];
}

// ---------------------------------------------------------------- main
// BENCH_ONLY=first|slow|bytes|change: one part alone, in a browser of its own, then exit. A part
// may return what is left to run after that browser has closed. BENCH_ONLY=table prints the
// table of the last whole run again, from bench-results/bench.json, measuring nothing.
const machine = () => `${new Date().toISOString()}, ${os.cpus()[0]?.model} (${os.cpus().length} cores), load ${os.loadavg().map(x => x.toFixed(1)).join(' ')}`;
const floorBuilt = () => {
  if (!existsSync(join(ROOT, 'bench', 'floor', 'pkg', 'floor.js'))) throw new Error('bench/floor is not built: run ./build.sh bench');
};
/** The English page's canvas box, which the floor draws at. */
const canvasBox = async env => (await languageBytes(env.browser, env.base, 'en')).canvas;
const PARTS = {
  // The first frames (page, floor and the pages between; a few minutes).
  async first(env) {
    floorBuilt();
    const canvas = await canvasBox(env);
    const first = await firstFrames(env, canvas);
    console.log(`Tablet Crushing Lab: first frames, ${machine()}`);
    for (const [k, v] of Object.entries(first)) console.log(`${k.padEnd(16)} ${ms(v.median_ms, v.mad_ms)}  ×${fmt(v.median_ms / first.floor.median_ms)} of the floor`);
    console.log(budgetTable(firstFrameBudgets(first)));
    // The control's browser once this one has closed, so that an idle browser does not share the CPU with it.
    return async () => {
      const sw = await firstFramesSoftwareCompositing(canvas);
      console.log(`control, the compositor in software: floor ${ms(sw.floor.median_ms, sw.floor.mad_ms)}; ${ratiosToFloor(sw)}`);
    };
  },
  // The first frames of the page and the floor over the slow link (a minute).
  async slow(env) {
    floorBuilt();
    const slow = await slowFirstFrames(env, await canvasBox(env));
    const rows = [];
    slowRows((k, v) => rows.push([k, v]), slow);
    console.log(`Tablet Crushing Lab: the slow link, ${machine()}`);
    console.log(rows.map(([k, v]) => `${k}  ${v}`).join('\n'));
  },
  // The page's bytes in each language, and the page's own wasm (built: a few minutes the first time).
  async bytes(env) {
    const pageWasm = pageWasmBuild();
    const b = pageBuildBytes(await pageBytes(env), pageWasm);
    console.log(`Tablet Crushing Lab: bytes (the page's own wasm and glue), ${new Date().toISOString()}`);
    for (const f of b.files) console.log(`${f.path.padEnd(44)} ${kb(f.gzip).padStart(9)}${f.early ? '  before the first frame' : ''}`);
    const rows = [];
    languageRows((k, v) => rows.push([k, v]), b.langs);
    console.log(rows.map(([k, v]) => `${k}  ${v}`).join('\n'));
    console.log(budgetTable(byteBudgets(b.langs, pageWasm)));
  },
  // The cost of a change (a minute, not the whole run's ten).
  async change(env) {
    log('the cost of a change');
    const c = await changeCost(env);
    const rows = [];
    changeSection(() => {}, (k, v) => rows.push([k, v]), c);
    const w = Math.max(...rows.map(([k]) => k.length));
    console.log(`Tablet Crushing Lab: the cost of a change, ${machine()}`);
    console.log(rows.map(([k, v]) => `${k.padEnd(w)}  ${v}`).join('\n'));
    console.log(budgetTable(changeBudgets(c)));
  },
};
const only = process.env.BENCH_ONLY;
if (only === 'table') {
  const last = JSON.parse(readFileSync(join(ROOT, 'bench-results', 'bench.json'), 'utf8'));
  last.budgets = budgets(last);
  console.log(`Tablet Crushing Lab: performance, ${last.machine.date}, ${last.machine.cpu} (${last.machine.cores} cores), Chromium ${last.machine.chromium}, load average at start ${last.load_start}, at end ${last.machine.load}`);
  console.log(table(last));
  process.exit(0);
}
if (only) {
  if (!PARTS[only]) throw new Error(`BENCH_ONLY=${only}: one of ${[...Object.keys(PARTS), 'table'].join(', ')}`);
  const env = await start();
  let after;
  try {
    after = await PARTS[only](env);
  } finally {
    await env.stop();
  }
  if (after) await after();
  process.exit(0);
}
const r = { load_start: os.loadavg()[0].toFixed(1) };
floorBuilt();
r.native = nativeCore();
r.page_wasm = pageWasmBuild();
const env = await start();
try {
  r.browser = env.browser.version();
  log('wasm core'); r.wasm = await wasmCore(env);
  log('page bytes'); r.bytes = await pageBytes(env);
  const c = r.bytes.canvas;
  log('first frame: page and floor, alternating');
  r.first = await firstFrames(env, c);
  log(`first frame over a slow link (${linkText(SLOW_LINK)}): page and floor, alternating`);
  r.slow = await slowFirstFrames(env, c);
  log('frame cost: page and floor');
  {
    const { page: p1, context: c1 } = await openLab(env);
    const cal = await calibration(p1);
    const pageFrame = await frameCost(p1, 'page');
    await c1.close();
    const { page: p2, context: c2 } = await newPage(env);
    await p2.goto(`${env.base}bench/floor/index.html?w=${Math.round(c.width)}&h=${Math.round(c.height)}`);
    await p2.waitForFunction(() => performance.getEntriesByName('floor-first-frame').length > 0, null, { timeout: 60000 });
    const floorFrame = await frameCost(p2, 'floor');
    const floorGpu = await floorGpuFrame(p2);
    await c2.close();
    r.frame = { page_ms: pageFrame, floor_ms: floorFrame, calibration: cal, floor_gpu_ms: floorGpu, canvas: [Math.round(c.width), Math.round(c.height)] };
  }
  log('drag, default resolution'); const d0 = await drag(env, '');
  log(`drag, res=${HIGH_RES}`); const d1 = await drag(env, `?res=${HIGH_RES}`);
  r.drag = [d0, d1];
  log('the cost of a change'); r.change = await changeCost(env);
  log(`memory over ${CHANGES} changes`); r.memory = await memory(env);
} finally {
  await env.stop();
}
log('first frame: control, the compositor in software');
r.first_sw = await firstFramesSoftwareCompositing(r.bytes.canvas);
// The same drag with WebGL off: the page's DOM, charts and URL work and this machine's jitter,
// without the 3D view: what the dropped frames above would be if drawing were free.
{
  const control = await start({ extraFlags: ['--disable-webgl'] });
  control.noWebgl = true;
  try {
    log('drag, default resolution, WebGL off (control)');
    r.drag_without_webgl = await drag(control, '');
  } finally {
    await control.stop();
  }
}
r.budgets = budgets(r);
r.machine = { load: os.loadavg().map(x => x.toFixed(1)).join(' '), cpu: os.cpus()[0]?.model, cores: os.cpus().length, os: `${os.type()} ${os.release()}`, node: process.version, chromium: r.browser, date: new Date().toISOString() };
mkdirSync(join(ROOT, 'bench-results'), { recursive: true });
writeFileSync(join(ROOT, 'bench-results', 'bench.json'), JSON.stringify(r, null, 2));
console.log(`Tablet Crushing Lab: performance, ${r.machine.date.slice(0, 10)}, ${r.machine.cpu} (${r.machine.cores} cores), Chromium ${r.machine.chromium}, load average at start ${r.load_start}, at end ${r.machine.load}`);
console.log(table(r));
