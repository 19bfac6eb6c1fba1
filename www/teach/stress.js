// The stress map (issue 34): the field inside the tablet on its cut face, switched on in the view
// (the panel #stress; the link's stress=). Loaded with the panel's first opening, with its wasm
// (www/stressfield.js). The diametral test of a flat round tablet shows Hondros' disc on the face
// in the plane of the loads; a sphere loaded axially the Hertz field on the meridian section below
// a contact. Values in MPa come from the state's own figures (centre tension, p0) and in units of
// the contact pressure; where the link hides those, only the units of p or p0 are said.
// Pointing at the map, or moving its cross with the arrow keys, reads the stresses there.
import { $, el, setText, setHidden } from '../dom.js';
import { t as translate, loadExplainTexts, language } from '../i18n.js';
import { formatNumber } from '../format.js';
import { loadField } from '../stressfield.js';
import { COMPONENTS, fieldOf, componentOf, colour, ticks, level } from './stressmap.js';

/** Cells a side of the disc's map, and of the Hertz map (r across, z down). */
const DISC_N = 200;
const HERTZ = { cols: 240, rows: 120, rMax: 2.5, zMax: 2.5 };
/** The probe's step with an arrow key, in units of the map's extent (R or a); Shift: ×5. */
const STEP = 0.05;

// The readouts' rule (4 significant digits), so the map's figures read as the readouts do.
const num = (v, digits = 4) => formatNumber(v, digits);
/** The map's English sentences: fetched only by an English page, or where the language's did not
 * come (another language's page does not load them, as the shell's en.js: www/i18n.js). */
let english = {};
/** A sentence of the map: the page's language (its texts come with the explanation's), else English. */
const t = (id, args) => translate(id, args, english[id]);

/** Builds the panel's body in `body` and returns { show(state) }. `initial` is the link's
 * component (or null); `onComponent(id)` records a choice (the link's stress=). */
export async function createStress(app, body, { initial = null, onComponent = () => {} } = {}) {
  // The wasm and the texts (another language's come with the explanation's prose) together.
  const [fieldApi, failed] = await Promise.all([loadField(), loadExplainTexts()]);
  if (language() === 'en' || failed) english = (await import('../i18n/en-stress.js')).EN_STRESS;
  const what = el('p', { class: 'stress-what', id: 'stress-what' });
  const select = el('select', { id: 'stress-component' });
  const label = el('label', { for: 'stress-component' }, t('stress.component'));
  const canvas = el('canvas', { id: 'stress-map', class: 'stress-map', tabindex: '0', role: 'img' });
  const legend = el('canvas', { id: 'stress-legend', class: 'stress-legend', 'aria-hidden': 'true' });
  const legendText = el('p', { class: 'stress-legend-text', id: 'stress-legend-text' });
  const probe = el('p', { class: 'stress-probe', id: 'stress-probe', 'aria-live': 'polite' });
  const figures = el('p', { class: 'stress-figures', id: 'stress-figures' });
  const lesson = el('p', { class: 'stress-lesson', id: 'stress-lesson' });
  const none = el('p', { class: 'stress-none', id: 'stress-none', role: 'note' });
  const map = el('div', { class: 'stress-map-box' });
  map.append(canvas, legend, legendText);
  const row = el('div', { class: 'stress-row' });
  row.append(label, select);
  body.replaceChildren(what, row, map, probe, figures, lesson, none);

  let field = null;
  let kind = null;
  let component = null;
  let wanted = initial;
  let grid = null;
  let gridKey = null;
  let point = null; // the probe, in the map's units (x, y of R; or r, z of a)
  let last = null;

  const options = k => {
    select.replaceChildren(...COMPONENTS[k].map(c => el('option', { value: c.id }, t(`stress.${k}_${c.id}`))));
  };
  select.addEventListener('change', () => {
    wanted = select.value;
    onComponent(wanted);
    if (last) show(last);
  });

  /** MPa per unit of the field (p or p0), null where the state hides its figure. */
  function mpaPerUnit() {
    if (kind === 'disc') {
      const centre = fieldApi.discAt(0, 0, field.halfWidthMm, field.radiusMm, 0);
      return field.centreMpa !== null && centre > 0 ? field.centreMpa / centre : null;
    }
    return field.p0Mpa;
  }

  /** Full colour, in units of the field: the disc at the tablet's strength (where tension breaks
   * it), Hertz at the micro-yield strength s_y (p0 reaches it at the yield force, Eq. 5; the
   * shear at its value there), so the colours grow with the force and fill as it fails or
   * yields; without those (hidden), the field's own size now. */
  function fullScale(c, perUnit) {
    if (kind === 'disc') {
      if (field.strengthMpa !== null && perUnit !== null) return field.strengthMpa / perUnit;
      return 2 * Math.abs(fieldApi.discAt(0, 0, field.halfWidthMm, field.radiusMm, 0)) || 1;
    }
    const atYield = field.yieldMpa !== null && perUnit > 0 ? field.yieldMpa / perUnit : 1;
    return c.signed ? atYield : atYield * fieldApi.hertzMaxShear(field.nu);
  }

  function ensureGrid() {
    const key = kind === 'disc' ? `disc|${field.halfWidthMm}|${field.radiusMm}` : `hertz|${field.nu}`;
    if (key === gridKey) return;
    grid = kind === 'disc' ? fieldApi.discGrid(field.halfWidthMm, field.radiusMm, DISC_N)
      : fieldApi.hertzGrid(field.nu, HERTZ.cols, HERTZ.rows, HERTZ.rMax, HERTZ.zMax);
    gridKey = key;
  }

  const dims = () => (kind === 'disc' ? { cols: DISC_N, rows: DISC_N, values: 4 } : { cols: HERTZ.cols, rows: HERTZ.rows, values: 5 });

  /** The map's point of a cell's column and row, and back. */
  const toPoint = (col, row) => {
    const { cols, rows } = dims();
    return kind === 'disc'
      ? { x: -1 + (2 * col) / (cols - 1), y: 1 - (2 * row) / (rows - 1) }
      : { x: -HERTZ.rMax + (2 * HERTZ.rMax * col) / (cols - 1), y: (HERTZ.zMax * row) / (rows - 1) };
  };
  const toCell = p => {
    const { cols, rows } = dims();
    return kind === 'disc'
      ? { col: ((p.x + 1) / 2) * (cols - 1), row: ((1 - p.y) / 2) * (rows - 1) }
      : { col: ((p.x + HERTZ.rMax) / (2 * HERTZ.rMax)) * (cols - 1), row: (p.y / HERTZ.zMax) * (rows - 1) };
  };
  const inside = p => (kind === 'disc' ? p.x * p.x + p.y * p.y <= 1 : Math.abs(p.x) <= HERTZ.rMax && p.y >= 0 && p.y <= HERTZ.zMax);

  function draw(c, full, contrast) {
    const { cols, rows, values } = dims();
    canvas.width = cols;
    canvas.height = rows;
    const g = canvas.getContext('2d');
    const image = g.createImageData(cols, rows);
    const step = full / 4;
    // Clamped to the scale: past full colour (at the contacts' edges) no lines crowd together.
    const at = (col, row) => {
      const v = grid[(row * cols + col) * values + c.index];
      return Number.isFinite(v) ? Math.max(c.signed ? -full : 0, Math.min(full, v)) : v;
    };
    for (let row = 0; row < rows; row++) {
      for (let col = 0; col < cols; col++) {
        const v = at(col, row);
        const o = 4 * (row * cols + col);
        const rgbv = colour(v, full, c.signed);
        if (!rgbv) { image.data[o + 3] = 0; continue; }
        // Iso-lines where the level changes to the right or below: the map reads without colour.
        const lv = level(v, step);
        const edge = (col + 1 < cols && level(at(col + 1, row), step) !== lv && Number.isFinite(at(col + 1, row)))
          || (row + 1 < rows && level(at(col, row + 1), step) !== lv && Number.isFinite(at(col, row + 1)));
        const line = contrast ? [0, 0, 0] : [40, 40, 40];
        const [r, gg, b] = edge ? line : rgbv;
        image.data.set([r, gg, b, 255], o);
      }
    }
    g.putImageData(image, 0, 0);
    overlay(g, cols, rows, contrast);
  }

  function overlay(g, cols, rows, contrast) {
    g.lineWidth = contrast ? 2.5 : 1.5;
    g.strokeStyle = '#000';
    if (kind === 'disc') {
      const rad = (cols - 1) / 2;
      g.beginPath();
      g.arc(rad, rad, rad, 0, 2 * Math.PI);
      g.stroke();
      // The platens' arcs at the top and bottom, and the loaded diameter dashed.
      g.lineWidth = contrast ? 6 : 4;
      for (const mid of [-Math.PI / 2, Math.PI / 2]) {
        g.beginPath();
        g.arc(rad, rad, rad, mid - Math.max(field.alpha, 0.02), mid + Math.max(field.alpha, 0.02));
        g.stroke();
      }
      g.lineWidth = 1;
      g.setLineDash([4, 3]);
      g.beginPath();
      g.moveTo(rad, 0);
      g.lineTo(rad, rows - 1);
      g.stroke();
      g.setLineDash([]);
    } else {
      // The contact (|r| ≤ a) on the surface, the axis dashed, the largest shear's point.
      const cell = toCell({ x: -1, y: 0 });
      const cell2 = toCell({ x: 1, y: 0 });
      g.lineWidth = contrast ? 6 : 4;
      g.beginPath();
      g.moveTo(cell.col, 1);
      g.lineTo(cell2.col, 1);
      g.stroke();
      g.lineWidth = 1;
      g.setLineDash([4, 3]);
      const axis = toCell({ x: 0, y: 0 }).col;
      g.beginPath();
      g.moveTo(axis, 0);
      g.lineTo(axis, rows - 1);
      g.stroke();
      g.setLineDash([]);
      const m = toCell({ x: 0, y: field.depth });
      g.beginPath();
      g.arc(m.col, m.row, contrast ? 6 : 4, 0, 2 * Math.PI);
      g.lineWidth = 2;
      g.stroke();
    }
    if (point) {
      // The probe's cross: a light line under a dark one, seen on every colour.
      const p = toCell(point);
      for (const [style, width] of [[contrast ? '#000' : '#fff', 3], ['#000', 1]]) {
        g.strokeStyle = style;
        g.lineWidth = width;
        g.beginPath();
        g.moveTo(p.col - 6, p.row);
        g.lineTo(p.col + 6, p.row);
        g.moveTo(p.col, p.row - 6);
        g.lineTo(p.col, p.row + 6);
        g.stroke();
      }
    }
  }

  function drawLegend(c, full, perUnit) {
    const w = 240;
    legend.width = w;
    legend.height = 14;
    const g = legend.getContext('2d');
    const lo = c.signed ? -full : 0;
    for (let i = 0; i < w; i++) {
      const rgbv = colour(lo + ((full - lo) * i) / (w - 1), full, c.signed);
      g.fillStyle = `rgb(${rgbv.join(',')})`;
      g.fillRect(i, 0, 1, 14);
    }
    const unit = t(kind === 'disc' ? 'stress.unit_p' : 'stress.unit_p0');
    const values = ticks(full, c.signed);
    const mpa = perUnit !== null ? values.map(v => `${num(v * perUnit)}`).join(' · ') : null;
    const units = values.map(v => num(v)).join(' · ');
    setText(legendText, mpa !== null
      ? t('stress.legend', { mpa, units, unit })
      : t('stress.legend_units', { units, unit }));
    legendText.dataset.full = String(full);
    legendText.dataset.mpaPerUnit = perUnit === null ? '' : String(perUnit);
  }

  /** The probe's sentence at `point`. */
  function probeText(perUnit) {
    if (!point || !inside(point)) return t('stress.probe_hint');
    const at = kind === 'disc' ? i => fieldApi.discAt(point.x, point.y, field.halfWidthMm, field.radiusMm, i) : i => fieldApi.hertzAt(point.x, point.y, field.nu, i);
    const say = i => (perUnit !== null ? `${num(at(i) * perUnit)} MPa (${num(at(i))} ${t(kind === 'disc' ? 'stress.unit_p' : 'stress.unit_p0')})` : `${num(at(i))} ${t(kind === 'disc' ? 'stress.unit_p' : 'stress.unit_p0')}`);
    return kind === 'disc'
      ? t('stress.probe_disc', { x: num(point.x, 2), y: num(point.y, 2), sx: say(0), sy: say(1), txy: say(2), shear: say(3) })
      : t('stress.probe_hertz', { r: num(point.x, 2), z: num(point.y, 2), sr: say(0), st: say(1), sz: say(2), shear: say(4) });
  }

  function show(state) {
    last = state;
    const f = fieldOf(state);
    setHidden(none, f.kind !== null);
    for (const n of [what, row, map, probe, figures, lesson]) setHidden(n, f.kind === null);
    if (f.kind === null) {
      setText(none, t(f.why));
      body.dataset.field = '';
      return;
    }
    if (f.kind !== kind) { options(f.kind); point = null; }
    kind = f.kind;
    field = kind === 'disc' ? { ...f, alpha: fieldApi.arcHalfAngle(f.halfWidthMm, f.radiusMm) } : { ...f, depth: fieldApi.hertzMaxShearDepth(f.nu) };
    const c = componentOf(kind, wanted);
    component = c.id;
    if (select.value !== c.id) select.value = c.id;
    ensureGrid();
    const perUnit = mpaPerUnit();
    const full = fullScale(c, perUnit);
    const contrast = document.body.classList.contains('contrast');
    draw(c, full, contrast);
    drawLegend(c, full, perUnit);
    setText(what, t(kind === 'disc' ? 'stress.what_disc' : 'stress.what_hertz'));
    canvas.setAttribute('aria-label', t(kind === 'disc' ? 'stress.map_disc' : 'stress.map_hertz', { component: select.selectedOptions[0]?.textContent ?? '' }));
    setText(probe, probeText(perUnit));
    setText(figures, figuresText(perUnit));
    setText(lesson, lessonText());
    body.dataset.field = kind;
    body.dataset.component = component;
  }

  function figuresText(perUnit) {
    if (kind === 'disc') {
      const alpha = num((field.alpha * 180) / Math.PI, 3);
      return field.centreMpa !== null
        ? t('stress.figures_disc', { centre: num(field.centreMpa), fn: field.fellNewtonMpa === null ? '?' : num(field.fellNewtonMpa), alpha, p: num(perUnit) })
        : t('stress.figures_disc_hidden', { alpha });
    }
    const ratio = num(fieldApi.hertzMaxShear(field.nu), 3);
    const depth = num(field.depth, 3);
    return field.p0Mpa !== null
      ? t('stress.figures_hertz', { p0: num(field.p0Mpa), tau: num(field.maxShearMpa), ratio, depth, depth_mm: num(field.depthMm) })
      : t('stress.figures_hertz_hidden', { ratio, depth });
  }

  function lessonText() {
    if (kind === 'disc') return t(field.broken ? 'stress.lesson_disc_broken' : 'stress.lesson_disc');
    if (field.yieldForceN === null) return t('stress.lesson_hertz');
    return field.forceN < field.yieldForceN
      ? t('stress.lesson_hertz_below', { fy: num(field.yieldForceN) })
      : t('stress.lesson_hertz_above', { fy: num(field.yieldForceN) });
  }

  // The probe: a pointer over the map, or the arrow keys (Shift: larger steps) once it has focus.
  const pointAt = e => {
    const r = canvas.getBoundingClientRect();
    const { cols, rows } = dims();
    return toPoint(((e.clientX - r.left) / r.width) * (cols - 1), ((e.clientY - r.top) / r.height) * (rows - 1));
  };
  const moveTo = p => { point = p; if (last) show(last); };
  canvas.addEventListener('pointermove', e => moveTo(pointAt(e)));
  canvas.addEventListener('pointerdown', e => moveTo(pointAt(e)));
  canvas.addEventListener('keydown', e => {
    const d = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] }[e.key];
    if (!d || !kind) return;
    e.preventDefault();
    const extent = kind === 'disc' ? 1 : HERTZ.rMax;
    const k = STEP * extent * (e.shiftKey ? 5 : 1);
    // Up is up the picture: +y on the disc, towards the surface (−z) below a contact.
    const p = point ?? (kind === 'disc' ? { x: 0, y: 0 } : { x: 0, y: field.depth });
    const next = { x: p.x + d[0] * k, y: p.y + (kind === 'disc' ? d[1] : -d[1]) * k };
    moveTo(inside(next) ? next : p);
  });
  canvas.addEventListener('focus', () => { if (!point) moveTo(kind === 'disc' ? { x: 0, y: 0 } : { x: 0, y: field?.depth ?? 0.5 }); });

  return { show, get component() { return component; } };
}
