// The teaching layer: play a crush (load → F_max → unload), explanations, validity marks,
// compare (pin), exports, keyboard help, a spoken state, chart data tables, high contrast, reset.
// It drives the simulation only through the shell's own paths (apply / setQuery): input →
// Rust params → state → views. Nothing from the URL or the state is inserted as HTML.

import { formatNumber, setText, setProp } from './controls.js';
import { resample, drawMarker } from './charts.js';

// The link as opened, before the shell rewrites it: Reset returns here.
const INITIAL_QUERY = location.search;
const $ = id => document.getElementById(id);
const reducedMotion = window.matchMedia('(prefers-reduced-motion: reduce)');

// Okabe–Ito, as the charts.
const COLOR = { unloading: '#CC79A7', pinned: '#56B4E9', pinnedHc: '#000000' };
// Positions of the load–unload cycle: 0 … HALF loads to F_max, HALF … STEPS unloads to 0.
const STEPS = 80;
const HALF = STEPS / 2;
const CYCLE_SECONDS = 8; // at 1×
// Which readouts a core warning concerns (ids of contact/validity.rs).
const WARNING_READOUTS = {
  'sphere-large-strain': ['displacement_mm', 'contact_radius_mm'],
  'sphere-beyond-diameter': ['displacement_mm', 'height_mm'],
  'paper-yield-jump': ['yield_force_n', 'plastic_onset_force_n'],
  'cylinder-large-stroke': ['displacement_mm'],
  'cylinder-sign-change': ['displacement_mm'],
};
// What the mark beside a readout says: most warnings are a law used past its validity; the paper
// convention's is a discontinuity of the printed Eq. 5.
const FLAG_TEXT = { 'paper-yield-jump': '⚠ √2 jump at yield (Eq. 5 as printed)' };

const fmt = (v, unit) => (Number.isFinite(v) ? `${formatNumber(v)}${unit ? ' ' + unit : ''}` : '–');

function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

export function initTeach(ctx) {
  const { lab, Lab, charts, canvas, embed, shellParams, hooks, apply, setQuery } = ctx;
  const initial = new URLSearchParams(INITIAL_QUERY);
  const table = Lab.paramTable();
  const presetLabel = id => table.find(s => s.key === 'preset')?.choices.find(c => c.id === id)?.label || id;

  // ---- Shell keys in the share link: pin, explain, contrast ----
  function setShell(key, value) {
    if (value === null || value === undefined || value === '') shellParams.delete(key);
    else shellParams.set(key, String(value));
    ctx.syncUrl();
  }

  // ---- Compare: pin the current curve ----
  let pinned = null; // { query, curves, label }
  function pin(query) {
    unpin(false);
    if (!query) return;
    // Only its curves are kept: the handle is freed at once.
    const plab = new Lab(undefined, query);
    const s = plab.state();
    const curves = plab.curves();
    plab.free();
    const p = s.params;
    const what = p.preset !== 'custom' ? presetLabel(p.preset) : `custom ${p.shape}, E ${formatNumber(p.E)} MPa`;
    const label = `pinned: ${what}, ${p.shape === 'sphere' ? p.yield : 'Eq. 1'}`;
    pinned = { query: s.query, curves, label };
    setShell('pin', s.query);
    // A pin link with bad values says what was used, like the page's own link.
    const adjusted = s.notices.length ? ` — adjusted: ${s.notices.map(n => n.message).join('; ')}` : '';
    $('pin-label').textContent = `${label} (dotted)${adjusted}`;
    $('unpin-button').hidden = false;
  }
  function unpin(render = true) {
    pinned = null;
    shellParams.delete('pin');
    $('pin-label').textContent = '';
    $('unpin-button').hidden = true;
    if (render) ctx.refresh();
  }
  $('pin-button').addEventListener('click', () => { pin(ctx.getState().query); ctx.refresh(); });
  $('unpin-button').addEventListener('click', () => { unpin(); $('pin-button').focus(); });

  // ---- Overlays (hysteresis branch, pinned curve) and validity shading, before the charts draw ----
  let unloadingCurves = null;
  let contrast = false;
  hooks.before.push((state, curves) => {
    const list = [];
    const p = state.params;
    if (p.shape === 'sphere' && p.unload > 0) {
      if (!unloadingCurves || !unloadingCurves.key.startsWith(curves.key + '|unload=') || !unloadingCurves.key.endsWith(`=${p.unload}`)) {
        unloadingCurves = lab.unloadingCurves();
      }
      const u = unloadingCurves;
      if (u) {
        list.push({
          key: u.key, label: `unloading from ${formatNumber(p.unload)} N`, color: COLOR.unloading, width: 2.5,
          band: 'rgba(204, 121, 167, 0.22)', force_n: u.force_n,
          ys: [u.displacement_mm, u.contact_radius_mm, u.height_mm],
        });
      }
    } else {
      unloadingCurves = null;
    }
    if (pinned) {
      const c = pinned.curves;
      list.push({
        key: `pin:${pinned.query}`, label: pinned.label, color: contrast ? COLOR.pinnedHc : COLOR.pinned, dash: [2, 3], width: 2,
        force_n: c.force_n, ys: [c.displacement_mm, c.contact_radius_mm, c.height_mm],
      });
    }
    charts.setOverlays(list);
    charts.setValidityLimit(curves.validity_limit_force_n);
  });

  // ---- Play a crush ----
  let pos = 0;
  let playing = false;
  let lastTime = 0;
  let fmax = 0;
  let driving = false;
  const maxInput = $('play-max');
  const progress = $('play-progress');
  progress.max = String(STEPS);
  const toggle = $('play-toggle');

  function forceMax() { return ctx.getState().outputs.force_max_n; }
  function readMax() {
    const v = Number(maxInput.value);
    const top = forceMax();
    fmax = Number.isFinite(v) && v > 0 ? Math.min(v, top) : top / 2;
    return fmax;
  }
  function syncMaxInput(state) {
    setProp(maxInput, 'max', String(state.outputs.force_max_n));
    if (!(Number(maxInput.value) > 0) || Number(maxInput.value) > state.outputs.force_max_n) {
      const f = state.params.F > 0 ? state.params.F : state.outputs.force_max_n / 2;
      maxInput.value = String(Number(Math.min(f, state.outputs.force_max_n).toPrecision(4)));
    }
  }
  function paramsAt(position) {
    const f = position <= HALF ? fmax * position / HALF : fmax * (STEPS - position) / HALF;
    const F = position >= STEPS ? 0 : Number(Math.max(0, Math.min(fmax, f)).toPrecision(8));
    return position <= HALF ? { F, unload: 0 } : { F, unload: fmax };
  }
  function phaseText(position, state) {
    const o = state.outputs;
    if (position <= 0) return 'Ready: loads from 0 to the maximum force, then unloads.';
    if (position < HALF) return `Loading: ${fmt(o.force_n, 'N')} of ${fmt(fmax, 'N')}.`;
    if (position === HALF) return `At the maximum force ${fmt(o.force_n, 'N')}: displacement ${fmt(o.displacement_mm, 'mm')}.`;
    if (position < STEPS) return `Unloading: ${fmt(o.force_n, 'N')}, the tablet springs back.`;
    return o.shape === 'sphere'
      ? `Unloaded: a residual displacement of ${fmt(o.displacement_mm, 'mm')} stays; the loop's area, ${fmt(o.energy_absorbed_nmm, 'N·mm')}, was absorbed.`
      : 'Unloaded: the cylinder law is linear, so the tablet returned to its initial height.';
  }
  function goTo(position) {
    pos = Math.max(0, Math.min(STEPS, position));
    if (pos === 0) readMax();
    driving = true;
    const state = apply(paramsAt(pos));
    driving = false;
    progress.value = String(Math.round(pos));
    progress.setAttribute('aria-valuetext', `${pos <= HALF ? 'loading' : 'unloading'}, ${fmt(state.outputs.force_n, 'N')}`);
    const status = $('play-status');
    status.textContent = phaseText(pos, state);
    status.dataset.phase = pos >= STEPS ? 'done' : pos === HALF ? 'max' : pos > HALF ? 'unloading' : pos > 0 ? 'loading' : 'ready';
    return state;
  }
  function setPlaying(on) {
    playing = on;
    toggle.textContent = on ? '❚❚ Pause' : '▶ Play';
    toggle.setAttribute('aria-pressed', on ? 'true' : 'false');
    if (on) { lastTime = performance.now(); requestAnimationFrame(tick); }
  }
  function tick(now) {
    if (!playing) return;
    const speed = Number($('play-speed').value) || 1;
    const dt = Math.min(0.1, Math.max(0, (now - lastTime) / 1000));
    lastTime = now;
    let next = pos + dt * speed * STEPS / CYCLE_SECONDS;
    // Stop exactly at the maximum for one frame, and at the end.
    if (pos < HALF && next > HALF) next = HALF;
    goTo(next);
    if (pos >= STEPS) { setPlaying(false); return; }
    requestAnimationFrame(tick);
  }
  function play() {
    if (pos >= STEPS || pos === 0) { readMax(); pos = 0; }
    if (reducedMotion.matches) {
      // No automatic animation: one step per press instead.
      step(STEPS / 8);
      return;
    }
    setPlaying(!playing);
  }
  function step(by) {
    setPlaying(false);
    if (pos >= STEPS && by > 0) pos = 0;
    if (pos === 0) readMax();
    // Whole steps, landing on the maximum.
    let next = Math.round(pos) + by;
    if (pos < HALF && next > HALF) next = HALF;
    if (pos > HALF && next < HALF) next = HALF;
    goTo(next);
  }
  toggle.addEventListener('click', play);
  $('play-step').addEventListener('click', () => step(1));
  $('play-back').addEventListener('click', () => step(-1));
  progress.addEventListener('input', () => { setPlaying(false); if (pos === 0) readMax(); goTo(Number(progress.value)); });
  maxInput.addEventListener('change', () => { setPlaying(false); pos = 0; progress.value = '0'; readMax(); });
  const motionNote = () => {
    toggle.title = reducedMotion.matches ? 'Reduced motion: each press moves one step' : '';
    if (reducedMotion.matches) $('play-status').textContent = 'Reduced motion is on: Play and Step move the crush one step at a time.';
  };
  reducedMotion.addEventListener?.('change', motionNote);
  motionNote();
  // Anything else that changes the state stops the animation.
  window.addEventListener('tablet-sim:change', () => { if (!driving && playing) setPlaying(false); });

  // ---- Readouts: validity flags, energy line; the spoken state; explanations; tables ----
  const live = $('live');
  let liveTimer = 0;
  function speak(state) {
    clearTimeout(liveTimer);
    liveTimer = setTimeout(() => {
      const o = state.outputs;
      const parts = [`Force ${fmt(o.force_n, 'N')}`,
        `${o.shape === 'sphere' ? 'displacement' : 'stroke'} ${fmt(o.displacement_mm, 'mm')}`,
        `contact radius ${fmt(o.contact_radius_mm, 'mm')}`,
        o.regime.replace('-', '–')];
      if (o.branch === 'unloading') parts.push('unloading');
      if (o.warnings.some(w => WARNING_READOUTS[w.id]?.includes('displacement_mm'))) parts.push('outside the small-strain range of the law');
      live.textContent = parts.join(', ') + '.';
    }, 700);
  }

  // Rebuilt only when the flags shown are not the ones wanted (a readout's new text drops its
  // flag, so a flagged readout is re-flagged whenever its value changes).
  function flagReadouts(state) {
    const want = new Set();
    for (const w of state.outputs.warnings) {
      for (const key of WARNING_READOUTS[w.id] || []) {
        const dd = $(`out-${key}`);
        if (dd && !dd.hidden) want.add(dd);
      }
    }
    const shown = new Set([...document.querySelectorAll('#readouts dd.flagged')].filter(dd => dd.querySelector('.flag')));
    if (shown.size !== want.size || [...want].some(dd => !shown.has(dd))) setFlags(state);
    showEnergyLine(state);
  }
  function setFlags(state) {
    for (const dd of document.querySelectorAll('#readouts dd.flagged')) {
      dd.classList.remove('flagged');
      dd.querySelector('.flag')?.remove();
    }
    for (const w of state.outputs.warnings) {
      for (const key of WARNING_READOUTS[w.id] || []) {
        const dd = $(`out-${key}`);
        if (!dd || dd.hidden || dd.classList.contains('flagged')) continue;
        dd.classList.add('flagged');
        dd.append(el('span', { class: 'flag', title: w.message }, FLAG_TEXT[w.id] || '⚠ outside validity'));
      }
    }
  }
  function showEnergyLine(state) {
    const line = $('energy-line');
    const o = state.outputs;
    if (o.shape === 'sphere' && o.energy_absorbed_nmm !== null) {
      setText(line, o.branch === 'unloading'
        ? `Hysteresis loop (shaded on the first chart): energy absorbed ${fmt(o.energy_absorbed_nmm, 'N·mm')}, residual displacement ${fmt(o.residual_displacement_mm, 'mm')}.`
        : `Unloading from here would leave ${fmt(o.residual_displacement_mm, 'mm')} and absorb ${fmt(o.energy_absorbed_nmm, 'N·mm')} (Play a crush draws the loop).`);
      line.dataset.value = String(o.energy_absorbed_nmm);
      setProp(line, 'hidden', false);
    } else {
      setProp(line, 'hidden', true);
    }
  }

  const explainBox = $('explain-box');
  const details = $('explain');
  const wantExplain = initial.get('explain') === '1';
  explainBox.hidden = embed && !wantExplain;
  if (wantExplain) { details.open = true; shellParams.set('explain', '1'); }
  details.addEventListener('toggle', () => setShell('explain', details.open ? '1' : null));
  function explain(state) {
    if (explainBox.hidden) return;
    const o = state.outputs;
    const p = state.params;
    const sphere = o.shape === 'sphere';
    const show = {
      hertz: sphere && o.regime === 'elastic' && o.branch === 'loading',
      yield: sphere,
      plastic: sphere && o.regime === 'elastic-plastic',
      unloading: sphere && o.branch === 'unloading',
      convention: sphere,
      cylinder: !sphere,
      pde: true,
    };
    for (const sec of document.querySelectorAll('#explain-body section[data-topic]')) setProp(sec, 'hidden', !show[sec.dataset.topic]);
    for (const m of document.querySelectorAll('#explain-body [data-convention]')) setProp(m, 'hidden', m.dataset.convention !== p.yield);
    const values = {
      force: fmt(o.force_n, 'N'),
      omega: fmt(o.displacement_mm, 'mm'),
      'yield-share': o.yield_force_n ? `${formatNumber(100 * o.force_n / o.yield_force_n, 3)} %` : '–',
      convention: p.yield === 'paper' ? 'paper: Eq. 5 as printed' : 'continuous: corrected Eq. 5',
      fy: `F_y = ${fmt(o.yield_force_n, 'N')}`,
      wy: `ω′ = ${fmt(o.yield_displacement_mm, 'mm')}`,
      residual: `ω_p = ${fmt(o.residual_displacement_mm, 'mm')}`,
      energy: fmt(o.energy_absorbed_nmm, 'N·mm'),
      fmax: fmt(o.unload_from_n, 'N'),
      height: `H = ${fmt(o.height_mm, 'mm')}`,
      'pde-rc': `r_c = ${fmt(o.pde_contact_radius_mm, 'mm')}`,
    };
    for (const span of document.querySelectorAll('#explain-body [data-x]')) setText(span, values[span.dataset.x] ?? '–');
    const topics = Object.keys(show).filter(k => show[k]).join(' ');
    if (explainBox.dataset.topics !== topics) explainBox.dataset.topics = topics;
  }

  // A data table under each chart: every tenth force sample and the exact current point.
  const figures = [...document.querySelectorAll('.charts figure.chart')];
  const tables = figures.map(fig => {
    const d = el('details', { class: 'chart-table' });
    const caption = fig.querySelector('figcaption').textContent;
    d.append(el('summary', {}, `Data table: ${caption.toLowerCase()}`));
    const box = el('div', { class: 'table-box', tabindex: '0', role: 'region', 'aria-label': `${caption}, data` });
    d.append(box);
    fig.append(d);
    return { box, caption, key: null };
  });
  function chartTables(state, curves) {
    const o = state.outputs;
    const sphere = o.shape === 'sphere';
    const key = `${curves.key}|${charts.overlayKey}`;
    const cols = [
      [[sphere ? 'ω, Eqs. 2–3 (mm)' : 'stroke, Eq. 1 (mm)', curves.force_n, curves.displacement_mm]],
      sphere ? [['r_c, Eq. 6 (mm)', curves.force_n, curves.contact_radius_mm], ['PDE, Eq. 26 (mm)', curves.force_n, curves.pde_contact_radius_mm]]
        : [['top radius, Eq. 26 (mm)', curves.force_n, curves.pde_contact_radius_mm]],
      [['height, Eq. 25 (mm)', curves.force_n, curves.height_mm]],
    ];
    for (const ov of charts.overlays) cols.forEach((c, i) => ov.ys[i] && c.push([`${ov.label} (mm)`, ov.force_n, ov.ys[i]]));
    tables.forEach((t, i) => {
      if (t.key === key) return;
      t.key = key;
      const f = Array.from(curves.force_n);
      const rows = f.filter((_, j) => j % 10 === 0 || j === f.length - 1);
      const tbl = el('table');
      tbl.append(el('caption', {}, `${t.caption}: samples of the model curves (current point: see the readouts)`));
      const head = el('tr');
      head.append(el('th', { scope: 'col' }, 'Force F (N)'));
      for (const [label] of cols[i]) head.append(el('th', { scope: 'col' }, label));
      const thead = el('thead');
      thead.append(head);
      tbl.append(thead);
      const body = el('tbody');
      const series = cols[i].map(([, fs, ys]) => resample(rows, Array.from(fs), Array.from(ys)));
      rows.forEach((x, r) => {
        const tr = el('tr');
        tr.append(el('th', { scope: 'row' }, formatNumber(x)));
        for (const s of series) tr.append(el('td', {}, s[r] === null ? '–' : formatNumber(s[r])));
        body.append(tr);
      });
      tbl.append(body);
      t.box.replaceChildren(tbl);
    });
  }

  hooks.after.push((state, curves) => {
    flagReadouts(state);
    explain(state);
    chartTables(state, curves);
    syncMaxInput(state);
    speak(state);
  });

  // ---- Exports ----
  const baseName = () => {
    const p = ctx.getState().params;
    return `tablet-${p.preset}-F${formatNumber(p.F).replace(/[^0-9a-z.+-]/gi, '_')}N${p.unload > 0 ? `-unloading-from-${formatNumber(p.unload)}N` : ''}`;
  };
  const exporters = {
    csv: () => download(`${baseName()}.csv`, new Blob([lab.exportCsv()], { type: 'text/csv' })),
    obj: () => download(`${baseName()}-solid.obj`, new Blob([lab.exportObj()], { type: 'model/obj' })),
    stl: () => download(`${baseName()}-solid.stl`, new Blob([lab.exportStl()], { type: 'model/stl' })),
    'curves-obj': () => download(`${baseName()}-curves.obj`, new Blob([lab.exportCurvesObj()], { type: 'model/obj' })),
    'png-view': () => new Promise(res => {
      // The context keeps its drawing buffer (preserveDrawingBuffer), so the last frame is there.
      canvas.toBlob(b => { if (b) download(`${baseName()}-3d.png`, b); res(); }, 'image/png');
    }),
    'png-charts': () => new Promise(res => {
      const parts = charts.canvases();
      const pad = 8 * devicePixelRatio;
      const titleH = 22 * devicePixelRatio;
      const w = parts.reduce((s, p) => s + p.canvas.width, 0) + pad * (parts.length + 1);
      const lineH = 16 * devicePixelRatio;
      const legendH = Math.max(...parts.map(p => p.legend.length)) * lineH;
      const h = Math.max(...parts.map(p => p.canvas.height)) + titleH + legendH + 2 * pad;
      const out = el('canvas');
      out.width = w; out.height = h;
      const g = out.getContext('2d');
      g.fillStyle = '#ffffff'; g.fillRect(0, 0, w, h);
      g.fillStyle = '#000000'; g.font = `600 ${14 * devicePixelRatio}px system-ui, sans-serif`;
      let x = pad;
      for (const p of parts) {
        g.fillText(p.caption, x, pad + 14 * devicePixelRatio);
        g.drawImage(p.canvas, x, pad + titleH);
        for (const q of p.points) drawMarker(g, x + q.px, pad + titleH + q.py, q);
        g.font = `${12 * devicePixelRatio}px system-ui, sans-serif`;
        p.legend.forEach((l, k) => {
          const y = pad + titleH + p.canvas.height + k * lineH;
          g.fillStyle = l.color || '#000000';
          g.fillRect(x, y + 4 * devicePixelRatio, 14 * devicePixelRatio, 4 * devicePixelRatio);
          g.fillStyle = '#000000';
          g.fillText(l.label, x + 20 * devicePixelRatio, y + 10 * devicePixelRatio);
        });
        g.font = `600 ${14 * devicePixelRatio}px system-ui, sans-serif`;
        x += p.canvas.width + pad;
      }
      out.toBlob(b => { if (b) download(`${baseName()}-charts.png`, b); res(); }, 'image/png');
    }),
  };
  for (const b of document.querySelectorAll('[data-export]')) {
    b.addEventListener('click', () => exporters[b.dataset.export]());
  }
  if (!ctx.getState().webgl) document.querySelector('[data-export="png-view"]').disabled = true;

  // ---- High contrast (projector) ----
  const contrastButton = $('contrast-button');
  function setContrast(on) {
    contrast = on;
    document.body.classList.toggle('contrast', on);
    contrastButton.setAttribute('aria-pressed', on ? 'true' : 'false');
    charts.contrast = on;
    setShell('contrast', on ? '1' : null);
  }
  contrastButton.addEventListener('click', () => { setContrast(!contrast); ctx.refresh(); });
  const contrastFromLink = initial.get('contrast');
  if (contrastFromLink === '1' || (contrastFromLink === null && window.matchMedia('(prefers-contrast: more)').matches)) setContrast(true);

  // ---- Keyboard help and global keys ----
  const help = $('help-dialog');
  const openHelp = () => { if (!help.open) help.showModal(); };
  $('help-button').addEventListener('click', openHelp);
  $('help-close').addEventListener('click', () => help.close());
  document.addEventListener('keydown', e => {
    if (e.ctrlKey || e.metaKey || e.altKey || e.defaultPrevented) return;
    const t = e.target;
    const typing = t instanceof HTMLElement && (t.isContentEditable || t.tagName === 'TEXTAREA' || t.tagName === 'SELECT'
      || (t.tagName === 'INPUT' && !['range', 'checkbox', 'button'].includes(t.type)));
    if (typing || document.querySelector('dialog[open]')) return;
    const s = ctx.getState();
    const nudge = frac => {
      const max = s.outputs.force_max_n;
      const F = Math.max(0, Math.min(max, s.params.F + frac * max));
      apply({ F: Number(F.toPrecision(6)) });
    };
    const keys = {
      '?': openHelp,
      ']': () => nudge(0.01), '[': () => nudge(-0.01), '}': () => nudge(0.1), '{': () => nudge(-0.1),
      p: play, '.': () => step(1), ',': () => step(-1),
    };
    const f = keys[e.key];
    if (!f) return;
    e.preventDefault();
    f();
  });

  // ---- Reset: back to the link as opened ----
  $('reset-button').addEventListener('click', () => {
    setPlaying(false);
    pos = 0;
    progress.value = '0';
    maxInput.value = '';
    const pinQuery = initial.get('pin');
    if (pinQuery) pin(pinQuery); else unpin(false);
    setContrast(initial.get('contrast') === '1');
    details.open = initial.get('explain') === '1';
    setShell('explain', details.open ? '1' : null);
    setQuery(INITIAL_QUERY);
    $('play-status').textContent = 'Reset to the state the link opened with.';
  });

  // The pin from the link.
  if (initial.get('pin')) pin(initial.get('pin'));

  // Scripting hook for course authors and tests: the crush's position.
  window.tabletSim.crush = {
    play: () => { if (!playing) play(); },
    pause: () => setPlaying(false),
    step,
    get position() { return pos; },
    steps: STEPS,
  };
}
