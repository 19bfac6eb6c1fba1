// Linked charts with uPlot: every chart has the force on x, so one cursor sync links them, and a
// click or drag anywhere on a chart sets the force. The curves come from Rust as Float64Arrays.

// Before uPlot: it reads navigator.language as it loads (see www/locale.js).
import './locale.js';
import uPlot from './vendor/uPlot.esm.js';
import { COLOR } from './palette.js';
import { ROLE_COLOR, seriesStyle } from './series.js';

import { resample } from './resample.js';
import { t, textOf } from './i18n.js';
import { drawMarkers, drawBreaking, drawValidity, drawValidityLabel } from './chartmarks.js';
import { formatValue, formatNumber } from './format.js';
import { setProp } from './dom.js';

/** Tick labels in the page's decimal mark (uPlot's own follow navigator.language). Pure but for
 * the mark. */
export const tickValues = (u, splits) => splits.map(v => (Number.isFinite(v) ? formatNumber(v, 6) : ''));

/** The force axis: 0 to the core's range (curves.force_range_n), else the data's. Pure. */
export const forceAxis = (range, min, max) => (Number.isFinite(range) && range > 0 ? [0, range] : [min, max]);

/** The breaking force the curves end at (diametral tests), or null. Pure. */
export function breakingForce(curves) {
  const v = curves?.breaking_force_n;
  const f = typeof v === 'number' ? v : v?.length ? v[0] : NaN;
  return Number.isFinite(f) && f > 0 ? f : null;
}

/** The yield point's marks on the first chart, as the state says them (state.ui.yield_marks:
 * the yield force, and the plastic onset where it is another force; none where the link hides
 * them): the first labelled, 'yield 1.145 N' in the page's language. Pure but for the mark. */
export const yieldMarks = state => (state.ui.yield_marks ?? []).map(m => ({
  x: m.force_n, y: m.displacement_mm, fill: COLOR.yield, shape: 'diamond', ...(m.label ? { label: textOf(m.label) } : {}),
}));

// What the line at F_b is called: the readout's label (the core's output row), else its words.
const breakingLabel = state => state.readouts?.find(r => r.key === 'breaking_force_n')?.label || t('ui.breaking_force');

/** A plot's height for width `w`: 0.6 × w within 140 … 220 px, or at most the container's CSS
 * `--chart-max-height` (px; the embed layout sets it so the first chart fits an 800 × 600 frame). */
function chartHeight(container, w) {
  const cap = parseFloat(getComputedStyle(container).getPropertyValue('--chart-max-height'));
  const h = Math.max(140, Math.min(220, w * 0.6));
  return Number.isFinite(cap) && cap > 0 ? Math.min(h, cap) : h;
}

// Whether `v` lies on a plot scale's range (a relative 1e-9 of slack for rounding at its ends).
const inRange = (scale, v) => {
  const { min, max } = scale;
  if (!Number.isFinite(min) || !Number.isFinite(max)) return true;
  const slack = 1e-9 * Math.max(Math.abs(min), Math.abs(max), max - min);
  return v >= min - slack && v <= max + slack;
};

export class Charts {
  constructor(containers, onForce) {
    this.onForce = onForce;
    // Yield markers (canvas, redrawn with the curves) and current points (DOM elements over the
    // plot, moved per force change: three chart redraws a change cost 33 ms a frame in
    // SwiftShader, moving an element costs the compositor almost nothing).
    this.markers = [[], [], []];
    this.markersKey = '';
    this.points = [[], [], []];
    this.pointElements = [[], [], []];
    this.containers = containers;
    // Shown only where a law gives the curves (state.ui.charts, see show).
    this.section = containers[0]?.closest('.charts') ?? null;
    this.key = null;
    this.plots = [];
    this.sync = uPlot.sync('tablet-force');
    // Extra curves (pinned comparison, unloading branch): see setOverlays.
    this.overlays = [];
    this.overlayKey = '';
    this.contrast = false;
    this.validityLimit = null;
    // The breaking force's line and label ({ x, label }), diametral tests only.
    this.breaking = null;
  }

  /** Extra curves on every chart: [{ key, label, color, dash, band, force_n, ys: [ω, r_c, H] }]
   * (`band`: fill between it and the model curve of the first chart, e.g. the hysteresis loop). */
  setOverlays(list) {
    this.overlays = list;
    this.overlayKey = list.map(o => o.key).join(';');
  }

  /** Shade forces above `limit` (N) where the core warns; null for none. */
  setValidityLimit(limit) {
    this.validityLimit = Number.isFinite(limit) ? limit : null;
  }

  /** The charts' canvases with their captions, for a PNG export. */
  canvases() {
    return this.plots.map((p, i) => ({
      canvas: p.ctx.canvas,
      caption: this.containers[i].closest('figure')?.querySelector('figcaption')?.textContent || '',
      legend: p.series.slice(1).map((s, j) => ({ label: s.label, color: typeof s.stroke === 'function' ? s.stroke(p, j + 1) : s.stroke })),
      // The current points, in canvas pixels: they are elements over the canvas, not in it.
      points: this.points[i].filter(q => Number.isFinite(q.x) && Number.isFinite(q.y))
        .map(q => ({ ...q, px: p.valToPos(q.x, 'x', true), py: p.valToPos(q.y, 'y', true) })),
    }));
  }

  options(i, title, yLabel, series) {
    const self = this;
    const c = this.containers[i];
    return {
      title: '',
      width: Math.max(200, c.clientWidth),
      height: chartHeight(c, Math.max(200, c.clientWidth)),
      // The force axis spans the core's range (curves.force_range_n: the slider's, scaled to the task).
      scales: { x: { time: false, range: (u, min, max) => forceAxis(self.forceRange, min, max) } },
      legend: { show: true, live: false },
      cursor: { sync: { key: this.sync.key }, drag: { x: false, y: false }, points: { show: false } },
      axes: [
        { label: this.xLabel, size: 40, labelSize: 18, values: tickValues },
        { label: yLabel, size: 60, labelSize: 18, values: tickValues },
      ],
      series: [{ label: this.xLabel }, ...series],
      hooks: {
        drawClear: [u => drawValidity(u, self.validityLimit)],
        // uPlot commits a new size or data in a microtask: the current points follow its draw.
        draw: [u => drawValidityLabel(u, self.validityLimit, self.markers[i]), u => drawBreaking(u, self.breaking, self.markers[i]), u => drawMarkers(u, self.markers[i]), () => { if (self.plots.length) self.placePoints(); }],
        ready: [u => self.attachPointer(u)],
      },
    };
  }

  // Click or drag on the plot area sets the force.
  attachPointer(u) {
    const over = u.over;
    let dragging = false;
    const setFrom = e => {
      const rect = over.getBoundingClientRect();
      const f = u.posToVal(e.clientX - rect.left, 'x');
      // A drag may leave the plot (pointer capture): stay on the chart's force range.
      if (Number.isFinite(f)) this.onForce(Math.min(Math.max(0, f), u.scales.x.max));
    };
    over.addEventListener('pointerdown', e => { dragging = true; over.setPointerCapture(e.pointerId); setFrom(e); });
    over.addEventListener('pointermove', e => { if (dragging) setFrom(e); });
    const stop = () => { dragging = false; };
    over.addEventListener('pointerup', stop);
    over.addEventListener('pointercancel', stop);
    over.style.cursor = 'crosshair';
  }

  build(state, curves) {
    for (const p of this.plots) p.destroy();
    for (const c of this.containers) c.replaceChildren();
    const f = Array.from(curves.force_n);
    this.forceRange = curves.force_range_n;
    // Per chart: [y label, uPlot series, data] from the core's chart table (curves.charts).
    const defs = curves.charts.map(chart => [chart.y_label,
      chart.series.map((s, k) => ({ label: s.label, ...seriesStyle(s, k) })),
      [f, ...chart.series.map(s => Array.from(curves[s.curve]))]]);
    this.xLabel = curves.charts[0]?.x_label ?? '';
    // A chart's caption is the core's chart row's (the diametral test renames them): the page
    // states none of its own.
    curves.charts.forEach((chart, i) => {
      const cap = this.containers[i]?.closest('figure')?.querySelector('figcaption');
      if (cap && cap.textContent !== chart.caption) cap.textContent = chart.caption;
    });
    const bands = this.addOverlays(defs, f);
    if (this.contrast) for (const [, s] of defs) for (const ser of s) ser.width = (ser.width || 1) * 1.8;
    this.plots = defs.map(([yl, s, d], i) => {
      const opts = this.options(i, '', yl, s);
      if (bands[i].length) opts.bands = bands[i];
      const u = new uPlot(opts, d, this.containers[i]);
      this.sync.sub(u);
      return u;
    });
    this.pointElements = [[], [], []];
    this.key = this.fullKey(curves);
  }

  // The overlays' series on every chart: one x for all series (the union of the forces), each
  // curve resampled onto it. Returns the uPlot bands per chart (the hysteresis loop).
  addOverlays(defs, f) {
    const bands = defs.map(() => []);
    if (!this.overlays.length) return bands;
    const xs = [...new Set([...f, ...this.overlays.flatMap(o => Array.from(o.force_n))])].sort((a, b) => a - b);
    defs.forEach(([, s, d], i) => {
      for (let j = 1; j < d.length; j++) d[j] = resample(xs, f, d[j]);
      d[0] = xs;
      for (const o of this.overlays) {
        if (!o.ys[i]) continue;
        s.push({ label: o.label, stroke: o.color, width: o.width || 2, dash: o.dash, spanGaps: false });
        d.push(resample(xs, Array.from(o.force_n), Array.from(o.ys[i])));
        if (o.band && i === 0) bands[0].push({ series: [d.length - 1, 1], fill: o.band });
      }
    });
    return bands;
  }

  fullKey(curves) {
    return `${curves.key}#${this.overlayKey}#${this.contrast ? 'hc' : ''}`;
  }

  // Current point and yield markers: the chart canvases are redrawn only when the yield markers
  // change; the current points move as elements.
  show(state, curves) {
    // Only where a law gives the curves (state.ui.charts): an elongated tablet's or a file's
    // shape would show empty axes. Inert too, as a pointer on a chart sets the force.
    const off = state.ui.charts === false;
    const shownAgain = !!this.section && !off && this.section.hidden;
    if (this.section) { setProp(this.section, 'hidden', off); setProp(this.section, 'inert', off); }
    const rebuilt = this.fullKey(curves) !== this.key;
    if (rebuilt) this.build(state, curves);
    // Plots built while hidden took the least width: their box's now.
    if (shownAgain) this.resize();
    const o = state.outputs;
    const F = o.force_n;
    const yieldMarkers = yieldMarks(state);
    this.markers = [yieldMarkers, [], []];
    // A diametral test's curves end at the breaking force: a cross on each chart's first curve
    // at its end, and the labelled line (the label is the core's output row's).
    const fb = breakingForce(curves);
    this.breaking = fb === null ? null : { x: fb, label: `${breakingLabel(state)} ${formatValue(fb, 'N')}` };
    this.markers.forEach((list, i) => {
      const chart = curves.charts[i];
      if (fb === null || !chart?.series.length) return;
      const ys = curves[chart.series[0].curve];
      list.push({ x: fb, y: ys?.length ? ys[ys.length - 1] : NaN, fill: COLOR.breaking, shape: 'cross', r: 6 });
    });
    // The marker labels, for tests and readers of the DOM: the first chart's yield label.
    const yl = yieldMarkers[0]?.label ?? '';
    if ((this.containers[0]?.dataset.yieldLabel ?? '') !== yl) this.containers[0].dataset.yieldLabel = yl;
    this.containers.forEach(c => { const v = fb === null ? '' : String(fb); if ((c.dataset.breakingForce ?? '') !== v) c.dataset.breakingForce = v; });
    const markersKey = JSON.stringify([this.markers, this.breaking]);
    if (rebuilt || markersKey !== this.markersKey) {
      this.markersKey = markersKey;
      for (const p of this.plots) p.redraw(false, false);
    }
    // The current point on each series marked `point` (at the output of the same key): the
    // first black; a second one (the PDE's, on the Eq. 6 point) smaller, in its colour, thin rim.
    this.points = curves.charts.map(chart => chart.series.filter(s => s.point).map((s, k) => (k === 0
      ? { x: F, y: o[s.curve], fill: COLOR.point, r: 6 }
      : { x: F, y: o[s.curve], fill: ROLE_COLOR[s.role], r: 4, rim: 1 })));
    this.placePoints();
    // Machine-readable current point, for tests and assistive tech.
    this.containers.forEach((c, i) => {
      // A chart whose series are all hidden (hide=) has no current point.
      const mk = this.points[i][0] ?? { x: '', y: '' };
      setProp(c.dataset, 'pointX', String(mk.x));
      setProp(c.dataset, 'pointY', String(mk.y));
    });
  }

  // Positions the current-point elements (CSS pixels of the plot area, as uPlot's cursor).
  placePoints() {
    this.plots.forEach((u, i) => {
      const els = this.pointElements[i];
      this.points[i].forEach((p, k) => {
        let el = els[k];
        if (!el) {
          el = els[k] = document.createElement('div');
          el.className = 'chart-point';
          el.setAttribute('aria-hidden', 'true');
          u.over.append(el);
        }
        // A point off the plotted range is not drawn: past a broken tablet's breaking force the
        // curves end (the ✕ there marks where it broke), and an element placed beyond the plot
        // would widen the page.
        const ok = Number.isFinite(p.x) && Number.isFinite(p.y) && inRange(u.scales.x, p.x) && inRange(u.scales.y, p.y);
        setProp(el, 'hidden', !ok);
        if (!ok) return;
        const r = p.r || 5;
        // Each style written only when it changes (a point's look stays during a drag): the
        // computed strings kept on the element, as the browser may normalise what it returns.
        const look = `${r}|${p.fill}|${p.rim ?? 2}`;
        if (el.look !== look) {
          el.look = look;
          el.style.width = el.style.height = `${2 * r}px`;
          el.style.background = p.fill;
          el.style.boxShadow = `0 0 0 ${p.rim ?? 2}px #fff`;
        }
        const at = `translate(${u.valToPos(p.x, 'x') - r}px, ${u.valToPos(p.y, 'y') - r}px)`;
        if (el.at !== at) { el.at = at; el.style.transform = at; }
      });
      for (const el of els.splice(this.points[i].length)) el.remove();
    });
  }

  resize() {
    this.plots.forEach((p, i) => {
      const w = Math.max(200, this.containers[i].clientWidth);
      p.setSize({ width: w, height: chartHeight(this.containers[i], w) });
    });
    this.placePoints();
  }
}
