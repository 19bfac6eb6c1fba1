// The shell: boots the wasm core, passes inputs to it and shows what it returns. Data flows one
// way: input → lab.update() (Rust validates) → state → views (3D, charts, readouts, URL).
// Nothing from the URL or from Rust is ever inserted as HTML: only textContent and attributes.

import init, { Lab } from './pkg/tablet_crushing_lab.js';
import { Controls, formatNumber, setText, setProp } from './controls.js';
// uPlot and the teaching layer are imported after the first 3D frame: parsing them before it
// competed with the context creation on a two-core machine (tests/bench: ~40 ms).
let chartsModule, teachModule;

const $ = id => document.getElementById(id);
const embed = new URLSearchParams(location.search).get('embed') === '1';

function fatal(message) {
  const box = $('fatal');
  box.textContent = message;
  box.hidden = false;
  $('app').setAttribute('aria-busy', 'false');
}

let resolveReady, rejectReady;
const ready = new Promise((res, rej) => { resolveReady = res; rejectReady = rej; });
ready.catch(() => {});

// A panic in Rust is reported here before the module traps: the page says so instead of freezing.
window.__tabletSimPanic = message => {
  fatal(`Internal error in the simulation: ${message}. The last values stay on screen; reload the page to continue.`);
};

const READOUTS = [
  ['displacement_mm', 'Displacement', 'mm', o => o.shape === 'sphere' ? 'Displacement ω (both platens)' : 'Platen stroke (shortening)'],
  ['contact_radius_mm', 'Contact radius', 'mm', o => o.shape === 'sphere' ? 'Contact radius r_c (Eq. 6)' : 'Top-face radius (Eq. 26)'],
  ['pde_contact_radius_mm', 'Contact radius, PDE (Eq. 26)', 'mm'],
  ['mechanical_contact_radius_mm', 'Mechanical contact radius √(r_s ω/2)', 'mm'],
  ['height_mm', 'Height (PDE spine, Eq. 25)', 'mm'],
  ['yield_force_n', 'Yield force F_y', 'N'],
  ['yield_displacement_mm', 'Yield displacement ω′', 'mm'],
  ['plastic_onset_force_n', 'Eq. 3 starts at', 'N'],
  ['regime', 'Regime', ''],
  ['branch', 'Branch (loading / unloading)', ''],
  ['volume_mm3', 'Volume (PDE solid)', 'mm³'],
  ['residual_displacement_mm', 'Residual ω after unloading', 'mm'],
  ['energy_absorbed_nmm', 'Energy absorbed', 'N·mm'],
  ['cells', 'Cells (u × w × v)', ''],
];
const COEFFICIENTS = [
  ['a_00z_mm', 'a₀₀z'], ['a_01z_mm', 'a₀₁z'], ['a_02z_mm', 'a₀₂z'], ['a_03z_mm', 'a₀₃z'],
  ['a_1x_at_1_mm', 'A₁x(1)'], ['a_1y_at_1_mm', 'A₁y(1)'], ['b_1x_at_1_mm', 'B₁x(1)'], ['b_1y_at_1_mm', 'B₁y(1)'],
  ['max_higher_mode_mm', 'max |n ≥ 2 coefficient|'], ['max_remainder_mm', 'max |R|'],
];

// The readouts embed mode keeps (the rest stay in the full page).
const ESSENTIAL_READOUTS = new Set(['displacement_mm', 'contact_radius_mm', 'height_mm', 'yield_force_n', 'regime']);

function buildDl(dl, rows, prefix) {
  const cells = new Map();
  for (const [key, label] of rows) {
    const dt = document.createElement('dt');
    dt.textContent = label;
    const dd = document.createElement('dd');
    if (ESSENTIAL_READOUTS.has(key)) dt.className = dd.className = 'essential';
    dd.id = `${prefix}-${key}`;
    dd.dataset.key = key;
    dl.append(dt, dd);
    cells.set(key, { dt, dd });
  }
  return cells;
}

function showValue(cell, value, unit) {
  const text = typeof value === 'number' ? `${formatNumber(value)}${unit ? ' ' + unit : ''}` : (value ?? '–');
  setText(cell.dd, text);
  const data = value === null || value === undefined ? '' : String(value);
  if (cell.dd.dataset.value !== data) cell.dd.dataset.value = data;
  const na = value === null || value === undefined;
  if (cell.dt.hidden !== na) cell.dt.hidden = na;
  if (cell.dd.hidden !== na) cell.dd.hidden = na;
}

async function main() {
  if (embed) document.body.classList.add('embed');
  try {
    const compiled = await window.__tabletSimWasm;
    await init(compiled ? { module_or_path: compiled } : undefined);
  } catch (e) {
    fatal(`The simulation could not be loaded (${e && e.message ? e.message : e}). It needs a browser with WebAssembly.`);
    rejectReady(e);
    return;
  }
  const canvas = $('view');
  const box = $('canvas-box');
  // The canvas fills the box's content area (CSS decides the box) in device pixels.
  let cssSize = null;
  const measureBox = () => {
    const b = box.getBoundingClientRect();
    const cs = getComputedStyle(box);
    cssSize = {
      width: Math.max(0, b.width - parseFloat(cs.borderLeftWidth) - parseFloat(cs.borderRightWidth)),
      height: Math.max(0, b.height - parseFloat(cs.borderTopWidth) - parseFloat(cs.borderBottomWidth)),
    };
  };
  // Setting a canvas dimension, even to its value, resets the drawing buffer: only on change.
  const setCanvasSize = () => {
    const dpr = window.devicePixelRatio || 1;
    const [w, h] = [Math.max(1, Math.round(cssSize.width * dpr)), Math.max(1, Math.round(cssSize.height * dpr))];
    if (canvas.width !== w) canvas.width = w;
    if (canvas.height !== h) canvas.height = h;
  };
  const sizeCanvas = () => {
    if (!cssSize) measureBox();
    setCanvasSize();
    const dpr = window.devicePixelRatio || 1;
    lab.resize(cssSize.width, cssSize.height, dpr);
    applyPixelScale();
  };
  // Below 1 only while changes come fast (see "Interactive resolution"): frames are drawn into
  // the lower-left part of the canvas and CSS scales that part up to the box (which clips the
  // rest), so the drawing buffer is never reallocated (a canvas resize costs SwiftShader ~40 ms).
  let pixelScale = 1;
  function applyPixelScale() {
    const [w, h] = [canvas.width, canvas.height];
    const [rw, rh] = pixelScale === 1 ? [w, h] : [Math.max(1, Math.round(w * pixelScale)), Math.max(1, Math.round(h * pixelScale))];
    lab.setRenderSize(rw, rh);
    canvas.style.transform = pixelScale === 1 ? '' : `scale(${w / rw}, ${h / rh})`;
    canvas.dataset.renderWidth = String(rw);
    canvas.dataset.renderHeight = String(rh);
  }
  // The drawing buffer gets its size before the WebGL context exists: allocated once, not at
  // 300 × 150 and again (a reallocation costs SwiftShader tens of ms). The inline script at the
  // end of index.html has usually created both already; then this changes nothing.
  measureBox();
  setCanvasSize();
  const lab = new Lab(canvas, location.search);
  // Draw the tablet at once, before the state crosses to JS and controls and charts are built.
  let firstFrameMarked = false;
  let state = null;
  sizeCanvas();
  if (lab.render()) {
    // The benchmark's "first drawn tablet frame" (tests/bench/run.mjs).
    performance.mark('tablet-first-frame');
    firstFrameMarked = true;
  }
  state = lab.state();
  chartsModule = import('./charts.js');
  teachModule = import('./teach.js');
  let curves = lab.curves();
  const { Charts } = await chartsModule;

  const readoutCells = buildDl($('readouts'), READOUTS, 'out');
  const coefficientCells = buildDl($('coefficients'), COEFFICIENTS, 'coef');
  const controls = new Controls($('control-form'), Lab.paramTable(), partial => apply(partial));
  const charts = new Charts(
    [$('chart-displacement'), $('chart-radius'), $('chart-height')],
    force => apply({ F: force }),
  );

  if (lab.webglError) {
    canvas.hidden = true;
    $('scale').hidden = true;
    const msg = $('webgl-message');
    msg.textContent = `The 3D view needs WebGL2 (${lab.webglError}). The readouts and charts below still work.`;
    msg.hidden = false;
  }

  function showNotices(notices) {
    const box = $('notices');
    if (!notices.length && box.hidden) return;
    box.replaceChildren();
    if (!notices.length) { box.hidden = true; return; }
    const title = document.createElement('strong');
    title.textContent = 'Some values were adjusted: ';
    const list = document.createElement('ul');
    for (const n of notices) {
      const li = document.createElement('li');
      li.textContent = n.message;
      li.dataset.key = n.key;
      list.append(li);
    }
    const close = document.createElement('button');
    close.type = 'button';
    close.textContent = 'Dismiss';
    close.addEventListener('click', () => { box.hidden = true; });
    box.append(title, list, close);
    box.hidden = false;
  }

  function showReadouts() {
    const o = state.outputs;
    for (const [key, label, unit, labelFor] of READOUTS) {
      const cell = readoutCells.get(key);
      if (labelFor) setText(cell.dt, labelFor(o));
      // A cylinder's contact radius is the PDE's (Eq. 26) already: one row, not two.
      const same = key === 'pde_contact_radius_mm' && o.shape !== 'sphere';
      showValue(cell, same ? null : o[key], unit);
    }
    for (const [key] of COEFFICIENTS) showValue(coefficientCells.get(key), o.coefficients[key], 'mm');
    setText($('convention'), o.shape === 'sphere' ? `Yield point: ${o.convention_description}` : 'Cylinder: Ahmat law, Eq. 1 (linear, no yield).');
    const warnings = $('warnings');
    const warningsKey = JSON.stringify(o.warnings);
    if (warnings.dataset.key !== warningsKey) {
      warnings.dataset.key = warningsKey;
      warnings.replaceChildren();
      for (const w of o.warnings) {
        const li = document.createElement('li');
        li.textContent = w.message;
        li.dataset.id = w.id;
        warnings.append(li);
      }
    }
    if ($('app').dataset.regime !== o.regime) $('app').dataset.regime = o.regime;
  }

  function showScale() {
    const ppm = lab.pixelsPerMm();
    if (!(ppm > 0)) return;
    const target = 90 / ppm;
    const p = Math.pow(10, Math.floor(Math.log10(target)));
    const len = [1, 2, 5, 10].map(m => m * p).find(l => l * ppm >= 60) || target;
    $('scale-bar').style.width = `${len * ppm}px`;
    $('scale-label').textContent = `${formatNumber(len, 3)} mm`;
    setProp($('scale'), 'hidden', false); // hidden while there was no scale to show
  }

  // Page keys that are not simulation state (teach.js: pin, explain, contrast), after the state's.
  const shellParams = new Map();
  // The URL follows the state, at most every URL_INTERVAL_MS while changes come fast (a drag):
  // each replaceState is a round trip to the browser process, and one per frame cost the drag
  // about a fifth of its frames (tests/bench). The first change of a burst is written at once,
  // the last when the burst ends, and a pointer or key release writes what is pending.
  // Browsers also rate-limit replaceState (Safari throws after 100 calls in 30 s): a refused
  // update is retried once the limit has passed, and never breaks the update that asked for it.
  const URL_INTERVAL_MS = 300;
  let urlWrittenAt = -Infinity;
  let urlTimer = null;
  function writeUrl() {
    clearTimeout(urlTimer);
    urlTimer = null;
    delete document.body.dataset.urlPending;
    urlWrittenAt = performance.now();
    let q = state.query + (embed ? '&embed=1' : '');
    for (const [k, v] of shellParams) q += `&${encodeURIComponent(k)}=${encodeURIComponent(v)}`;
    try {
      history.replaceState(null, '', `${location.pathname}?${q}`);
    } catch {
      urlTimer = setTimeout(writeUrl, 1000);
    }
  }
  function syncUrl() {
    if (urlTimer) return; // the pending write will read the state then
    const wait = urlWrittenAt + URL_INTERVAL_MS - performance.now();
    if (wait <= 0) writeUrl();
    else {
      urlTimer = setTimeout(writeUrl, wait);
      document.body.dataset.urlPending = '1'; // tests wait for it to go
    }
  }
  const flushUrl = () => { if (urlTimer) writeUrl(); };
  for (const type of ['pointerup', 'pointercancel', 'keyup']) addEventListener(type, flushUrl, { passive: true });

  // Interactive resolution. While a slider, a chart or the view is dragged, keys repeat or a
  // crush plays, each frame must fit in a display frame. Where a full-resolution frame does not
  // (software WebGL, a weak GPU) those frames are drawn with fewer pixels, and the full picture
  // follows SETTLE_MS after the last change: dynamic resolution, as game engines and map viewers
  // do. The scale comes from timing frames when the page is idle: 1 on a real GPU.
  const GPU_BUDGET_MS = 6; // of a 16.7 ms display frame; the rest is the page's and the compositor's
  const MIN_SCALE = 0.3;
  const RAPID_MS = 250;
  const SETTLE_MS = 200;
  let interactiveScale = 1;
  let calibratedFor = null;
  let pointerHeld = false;
  let lastChangeAt = -Infinity;
  let settleTimer = null;
  const setPixelScale = s => {
    if (s === pixelScale) return;
    pixelScale = s;
    applyPixelScale();
  };
  const whenIdle = f => (window.requestIdleCallback || (g => setTimeout(g, 300)))(f);
  function settle() {
    setPixelScale(1);
    requestFrame();
    if (calibratedFor !== meshKey()) whenIdle(() => { calibrate(); requestFrame(); });
  }
  function noteChange() {
    const now = performance.now();
    const rapid = pointerHeld || now - lastChangeAt < RAPID_MS;
    lastChangeAt = now;
    if (rapid && interactiveScale < 1) setPixelScale(interactiveScale);
    clearTimeout(settleTimer);
    if (pixelScale !== 1 || calibratedFor !== meshKey()) settleTimer = setTimeout(settle, SETTLE_MS);
  }
  const dragsTheView = t => t instanceof Element && (t === canvas || t.matches('input[type="range"]') || !!t.closest('.u-over'));
  addEventListener('pointerdown', e => { if (dragsTheView(e.target)) pointerHeld = true; }, { capture: true, passive: true });
  for (const type of ['pointerup', 'pointercancel']) addEventListener(type, () => { pointerHeld = false; }, { capture: true, passive: true });
  // What a frame's cost depends on besides pixels: the mesh (resolution, cut-away, shape).
  const meshKey = () => `${state.params.shape}|${state.params.res}|${state.params.cut}|${canvas.width}x${canvas.height}`;
  // A frame costs a + b·s² at pixel scale s (a: per-vertex and fixed work, b: per pixel): timed
  // at s = 1 and s = 1/2, readPixels waiting for the GPU, so the resolve is included.
  function calibrate() {
    const gl = lab.webglError ? null : canvas.getContext('webgl2');
    if (!gl || pixelScale !== 1 || performance.now() - lastChangeAt < SETTLE_MS) return;
    const pixel = new Uint8Array(4);
    const frameMs = size => {
      lab.setRenderSize(...size);
      const once = () => {
        const t0 = performance.now();
        lab.render();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        return performance.now() - t0;
      };
      once(); // the first draw of a state also builds the driver's routines for it
      return Math.min(once(), once(), once());
    };
    const [w, h] = [canvas.width, canvas.height];
    const full = frameMs([w, h]);
    const half = frameMs([Math.max(1, Math.round(w / 2)), Math.max(1, Math.round(h / 2))]);
    // The half-size frame must not stay on screen (the drawing buffer is preserved).
    lab.setRenderSize(w, h);
    lab.render();
    // A noisy pair (the half frame not cheaper) falls back to cost ∝ pixels.
    const perPixel = full - half > 0.05 * full ? (full - half) / 0.75 : full;
    const fixed = Math.max(0, full - perPixel);
    interactiveScale = full <= GPU_BUDGET_MS ? 1
      : Math.min(1, Math.max(MIN_SCALE, Math.sqrt(Math.max(0, GPU_BUDGET_MS - fixed) / perPixel)));
    calibratedFor = meshKey();
    canvas.dataset.fullFrameMs = full.toFixed(1);
    canvas.dataset.fixedFrameMs = fixed.toFixed(1);
    canvas.dataset.interactiveScale = String(interactiveScale);
  }

  let framePending = false;
  function requestFrame() {
    if (framePending) return;
    framePending = true;
    requestAnimationFrame(() => {
      framePending = false;
      try {
        canvas.dataset.quality = pixelScale === 1 ? 'full' : 'interactive';
        if (lab.render()) {
          showScale();
          // The benchmark's "first drawn tablet frame" (tests/bench/run.mjs).
          if (!firstFrameMarked) { performance.mark('tablet-first-frame'); firstFrameMarked = true; }
        }
        canvas.dataset.frames = String(Number(canvas.dataset.frames || 0) + 1);
      } catch (e) {
        fatal(`Drawing failed: ${e.message || e}`);
      }
    });
  }

  const VIEW_KEYS = ['az', 'el', 'zoom'];
  // Views added by teach.js: `before` may set chart overlays, `after` reads the shown state.
  const hooks = { before: [], after: [] };
  function refresh(viewOnly) {
    controls.show(state);
    if (!viewOnly) {
      if (curves.key !== lab.curvesKey) curves = lab.curves();
      showReadouts();
      for (const h of hooks.before) h(state, curves);
      charts.show(state, curves);
      for (const h of hooks.after) h(state, curves);
    }
    syncUrl();
    noteChange();
    requestFrame();
  }

  function apply(partial) {
    state = lab.update(partial);
    showNotices(state.notices);
    const keys = partial && typeof partial === 'object' ? Object.keys(partial) : [];
    refresh(keys.length > 0 && keys.every(k => VIEW_KEYS.includes(k)));
    window.dispatchEvent(new CustomEvent('tablet-sim:change', { detail: state }));
    return state;
  }

  const resize = () => {
    measureBox();
    sizeCanvas();
    charts.resize();
    requestFrame();
  };
  new ResizeObserver(resize).observe(box);

  // Orbit and zoom: pointer (mouse, pen, touch), wheel when focused, keyboard.
  let drag = null;
  const pointers = new Map();
  canvas.addEventListener('pointerdown', e => {
    canvas.focus();
    canvas.setPointerCapture(e.pointerId);
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    drag = { x: e.clientX, y: e.clientY };
  });
  canvas.addEventListener('pointermove', e => {
    if (!pointers.has(e.pointerId)) return;
    const prev = pointers.get(e.pointerId);
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      const others = [...pointers.entries()].find(([id]) => id !== e.pointerId)[1];
      const d0 = Math.hypot(prev.x - others.x, prev.y - others.y);
      const d1 = Math.hypot(a.x - b.x, a.y - b.y);
      if (d0 > 0) orbitBy(0, 0, d1 / d0);
      return;
    }
    if (!drag) return;
    orbitBy(-(e.clientX - drag.x) * 0.5, (e.clientY - drag.y) * 0.5, 1);
    drag = { x: e.clientX, y: e.clientY };
  });
  // When one finger of a pinch lifts, the other carries on orbiting from where it is.
  const endPointer = e => {
    pointers.delete(e.pointerId);
    const rest = [...pointers.values()][0];
    drag = rest ? { ...rest } : null;
  };
  canvas.addEventListener('pointerup', endPointer);
  canvas.addEventListener('pointercancel', endPointer);
  canvas.addEventListener('wheel', e => {
    if (document.activeElement !== canvas) return; // the page scrolls unless the view has focus
    e.preventDefault();
    orbitBy(0, 0, Math.exp(-e.deltaY * 0.001));
  }, { passive: false });
  canvas.addEventListener('keydown', e => {
    const step = e.shiftKey ? 15 : 5;
    const moves = { ArrowLeft: [-step, 0, 1], ArrowRight: [step, 0, 1], ArrowUp: [0, step, 1], ArrowDown: [0, -step, 1], '+': [0, 0, 1.1], '=': [0, 0, 1.1], '-': [0, 0, 1 / 1.1] };
    const m = moves[e.key];
    if (!m) return;
    e.preventDefault();
    orbitBy(...m);
  });
  function orbitBy(dAz, dEl, zoomFactor) {
    const p = state.params;
    let az = p.az + dAz;
    az = ((az + 180) % 360 + 360) % 360 - 180;
    const el = Math.max(-85, Math.min(85, p.el + dEl));
    const zoom = Math.max(0.25, Math.min(8, p.zoom * zoomFactor));
    apply({ az: Number(az.toFixed(1)), el: Number(el.toFixed(1)), zoom: Number(zoom.toPrecision(3)) });
  }

  // A lost context is restored; until then the last frame stays.
  canvas.addEventListener('webglcontextlost', e => { e.preventDefault(); });
  canvas.addEventListener('webglcontextrestored', () => {
    if (lab.restoreContext(canvas)) resize();
  });

  // Share and embed.
  $('copy-link').addEventListener('click', async () => {
    flushUrl();
    const url = location.href;
    try {
      await navigator.clipboard.writeText(url);
      $('copy-status').textContent = 'Link copied.';
    } catch {
      $('copy-status').textContent = `Copy this link: ${url}`;
    }
  });
  const dialog = $('embed-dialog');
  $('embed-button').addEventListener('click', () => {
    const src = `${location.origin}${location.pathname}?${state.query}&embed=1`;
    $('embed-snippet').value = `<iframe src="${src.replace(/&/g, '&amp;').replace(/"/g, '&quot;')}" width="800" height="600" style="border:0;max-width:100%" title="Tablet Crushing Lab" loading="lazy"></iframe>`;
    dialog.showModal();
  });
  $('embed-close').addEventListener('click', () => dialog.close());
  $('embed-copy').addEventListener('click', async () => {
    try { await navigator.clipboard.writeText($('embed-snippet').value); } catch { $('embed-snippet').select(); }
  });

  // Scripting API for course authors (README: "Scripting API").
  window.tabletSim.getState = () => ({ params: { ...state.params }, outputs: structuredClone(state.outputs) });
  window.tabletSim.setParams = partial => {
    // Rust checks the argument: anything but an object gives a notice and changes nothing.
    const s = apply(partial);
    return { params: { ...s.params }, outputs: structuredClone(s.outputs), warnings: s.outputs.warnings, notices: s.notices };
  };
  window.tabletSim.getCurves = () => lab.curves();

  // Replaces the whole state from a query (Reset).
  function setQuery(query) {
    state = lab.setQuery(query);
    showNotices(state.notices);
    refresh(false);
    window.dispatchEvent(new CustomEvent('tablet-sim:change', { detail: state }));
    return state;
  }
  const { initTeach } = await teachModule;
  initTeach({
    lab, Lab, charts, canvas, embed, shellParams, hooks, apply, setQuery, requestFrame,
    getState: () => state, getCurves: () => curves, refresh: () => refresh(false), syncUrl, flushUrl,
  });

  showNotices(state.notices);
  refresh(false);
  $('app').setAttribute('aria-busy', 'false');
  document.body.dataset.ready = '1';
  resolveReady(window.tabletSim);
  whenIdle(() => { calibrate(); requestFrame(); });
}

window.tabletSim = { ready };
main().catch(e => {
  fatal(`The page failed to start: ${e && e.message ? e.message : e}`);
  rejectReady(e);
});
