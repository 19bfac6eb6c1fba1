// The breaking-force test of a batch (Ph. Eur. 2.9.8's 10 tablets; diametral as in USP <1217>): "Test 10 tablets" crushes
// tablets 1 … n in turn, each by the core's ramp (app.testTablet: Rust's Session::test_tablet
// sets the tablet and the force, so a hidden breaking force never reaches the page) from 0 N up to its
// breaking force, animated (about 5 s for 10 at 1×); under prefers-reduced-motion each press
// crushes the next tablet in one step. "Test all" crushes the whole batch in one step. A result
// table (all n rows from the start, so that it never grows), the pharmacopoeia summary and a
// strip chart of the forces, all from the core's outputs.batch (the same link, with its seed,
// gives the same batch). "Keep this batch" holds the finished batch beside the next (issue 23):
// the core recomputes it from its parameters (Lab.kept, the link's keep=). Shown for diametral
// tests. The panel's words are in TEXT, in one place (their English in www/i18n/en-batch.js); labels and units of the quantities are the
// core's output rows (lab.schema().outputs).
import '../locale.js';
import uPlot from '../vendor/uPlot.esm.js';
import { $, el, setText, setProp } from '../dom.js';
import { formatNumber, formatValue as fmt } from '../format.js';
import { COLOR } from '../palette.js';
import { t as translate, textOf, language } from '../i18n.js';
import { tickValues } from '../charts.js';
import { readLot, lotArgs } from './lot.js';
import { showNotices } from '../notices.js';

/** The panel's English sentences (www/i18n/en-batch.js): given by an English page, or where the
 * language's did not come (www/teach.js lazyBatch); another language's page does not load them. */
let english = {};
export function useEnglish(texts) { english = texts || {}; }
/** A sentence of the panel in the page's language (its texts come with the explanation's), else
 * its English. */
const t = (id, args) => translate(id, args, english[id]);

/** The panel's words, in the page's language (ids `ui.batch_*` of www/i18n/en-batch.js). Counts and
 * the seed are passed as text: they are whole numbers, never written with a decimal mark. */
const TEXT = {
  get title() { return t('ui.batch_title'); },
  get standard() { return t('ui.batch_standard'); },
  run: n => t('ui.batch_run', { n: String(n) }),
  next: (i, n) => t('ui.batch_next', { i: String(i), n: String(n) }),
  get stop() { return t('ui.batch_stop'); },
  ready: n => t('ui.batch_ready', { n: String(n) }),
  crushing: (i, n) => t('ui.batch_crushing', { i: String(i), n: String(n) }),
  broke: (i, n, force) => t('ui.batch_broke', { i: String(i), n: String(n), force }),
  done: n => t('ui.batch_done', { n: String(n) }),
  stopped: (i, n) => t('ui.batch_stopped', { i: String(i), n: String(n) }),
  fromLink: (n, seed) => t('ui.batch_from_link', { n: String(n), seed: String(seed) }),
  get reduced() { return t('ui.batch_reduced'); },
  caption: n => t('ui.batch_caption', { n: String(n) }),
  get tablet() { return t('ui.batch_tablet'); },
  // Column and axis words: the strength at which each tablet broke (σ_t at F_b).
  get tensileColumn() { return t('ui.batch_tensile_column'); },
  get forceAxis() { return t('ui.batch_force_axis'); },
  summary: (n, mean, min, max) => t('ui.batch_summary', { n: String(n), mean, min, max }),
  tensile: (mean, sd) => t('ui.batch_tensile', { mean, sd }),
  get chart() { return t('ui.batch_chart'); },
  get mean() { return t('ui.batch_mean'); },
  get locked() { return t('ui.batch_locked', { note: t('ui.lock_note') }); },
  get testAll() { return t('ui.batch_test_all'); },
  allDone: n => t('ui.batch_all_done', { n: String(n) }),
  get keep() { return t('ui.batch_keep'); },
  get clearKept() { return t('ui.batch_clear_kept'); },
  kept: (material, n, seed) => t('ui.batch_kept', { material, n: String(n), seed: String(seed) }),
  get cleared() { return t('ui.batch_kept_cleared'); },
  keptCaption: (material, n, seed) => t('ui.batch_kept_caption', { material, n: String(n), seed: String(seed) }),
  materialCaption: (material, n) => t('ui.batch_material_caption', { material, n: String(n) }),
  chartOf: material => t('ui.batch_chart_of', { material }),
  get untested() { return t('ui.batch_untested'); },
  spread: (sd, rsd) => t('ui.batch_spread', { sd, rsd }),
  // The specification (issue 33): its limits, the verdict by its rule, and the count the
  // pharmacopoeias ask for.
  limits: (lo, hi) => t(lo && hi ? 'ui.batch_limits_both' : lo ? 'ui.batch_limits_lower' : 'ui.batch_limits_upper', { lo, hi }),
  nominal: nom => t('ui.batch_nominal', { nom }),
  meets: n => t('ui.batch_meets', { n: String(n) }),
  fails: (out, n, below, above) => t('ui.batch_fails', { out: String(out), n: String(n), below: String(below), above: String(above) }),
  get rule() { return t('ui.batch_rule'); },
  tooFew: n => t('ui.batch_too_few', { n: String(n) }),
  get standingColumn() { return t('ui.batch_standing_column'); },
  standing: id => t(`ui.batch_standing_${id}`),
  get chartLimits() { return t('ui.batch_chart_limits'); },
  // The Weibull plot (issue 33 §7).
  get weibull() { return t('ui.batch_weibull'); },
  weibullX: unit => t('ui.batch_weibull_x', { unit }),
  weibullModulus: (n, fit, set) => t('ui.batch_weibull_modulus', { n: String(n), fit, set }),
  weibullScale: (fit, set) => t('ui.batch_weibull_scale', { fit, set }),
  get weibullRough() { return t('ui.batch_weibull_rough'); },
  get weibullSlope() { return t('ui.batch_weibull_slope'); },
  // The printed report (issue 33 §5).
  get print() { return t('ui.batch_print'); },
  get reportTitle() { return t('ui.batch_report_title'); },
  reportWhen: when => t('ui.batch_report_when', { when }),
  get lot() { return t('ui.batch_lot'); },
  lotCleaned: args => t('ui.batch_lot_cleaned', args),
  reportLot: lot => t('ui.batch_report_lot', { lot }),
  reportSample: (material, n, seed) => t('ui.batch_report_sample', { material, n: String(n), seed: String(seed) }),
  reportSize: (d, h) => t('ui.batch_report_size', { d, h }),
  reportSizeLong: (d, l, h) => t('ui.batch_report_size_long', { d, l, h }),
  get reportMethod() { return t('ui.batch_report_method'); },
  reportOrientation: orientation => t('ui.batch_report_orientation', { orientation }),
  get reportDiameter() { return t('ui.batch_report_diameter'); },
  reportLink: url => t('ui.batch_report_link', { url }),
};

/** Ph. Eur. 2.9.8's count: the verdict says when a batch has fewer (USP <1217>: at least 6). */
const PHARMACOPOEIA_COUNT = 10;

/** Seconds of one tablet's ramp at 1×, and the pause on the broken tablet: a batch of 10 in
 * 4.7 s (issue 23 asks for at most ~6 s; it took 22 s with 1.6 s and 0.5 s). */
const RAMP_SECONDS = 0.35;
const HOLD_SECONDS = 0.12;

/** The Weibull plot's figures of `batch` (the core's, issue 33 §7). Pure. */
const weibullOf = b => ({ ln_strength: b.weibull_ln_strength, ln_ln: b.weibull_ln_ln, modulus: b.weibull_modulus, scale_mpa: b.weibull_scale_mpa, set_modulus: b.set_modulus, set_scale_mpa: b.set_scale_mpa });

/** Tablets in `batch` (its columns may be null: hidden by the link). Pure. */
export const batchSize = batch => (batch ? batch.count ?? batch.forces_n?.length ?? 0 : 0);

/** Rows of the result table: [{ tablet, force_n, tensile_mpa, standing }] for the first
 * `count`, a hidden column's values null; `standing` (below, within, above) against the
 * specification's limits, null without them. Pure. */
export function batchRows(batch, count = Infinity) {
  if (!batch) return [];
  const n = Math.min(batchSize(batch), count);
  return Array.from({ length: n }, (_, i) => ({ tablet: i + 1, force_n: batch.forces_n?.[i] ?? null, tensile_mpa: batch.tensile_mpa?.[i] ?? null, standing: batch.standing?.[i] ?? null }));
}

/** The pharmacopoeia summary, numbers with their units: the forces' mean, minimum and maximum,
 * their SD and RSD, the tensile strength's mean ± SD; a figure the link hides (`hidden.force`,
 * `hidden.tensile`: hide=, or the core's null) left out. Pure. */
export function summaryText(batch, units = { force: 'N', stress: 'MPa' }, hidden = {}) {
  const n = batchSize(batch);
  if (!n) return '';
  const shown = v => v !== null && v !== undefined;
  return [
    hidden.force || !shown(batch.mean_n) ? '' : TEXT.summary(n, fmt(batch.mean_n, units.force), fmt(batch.min_n, units.force), fmt(batch.max_n, units.force)),
    hidden.force || !shown(batch.sd_n) || n < 2 ? '' : TEXT.spread(fmt(batch.sd_n, units.force), fmt(batch.rsd_pct, '%')),
    hidden.tensile ? '' : TEXT.tensile(fmt(batch.tensile_mean_mpa, units.stress), fmt(batch.tensile_sd_mpa, units.stress)),
  ].filter(Boolean).join(' ');
}

/** The specification and its verdict, in sentences: the limits (and the nominal value), then
 * whether the batch meets them by the rule it states, and the count Ph. Eur. 2.9.8 asks for
 * when the batch has fewer; '' without a specification or where the link hides the verdict
 * (the core's `meets` null). Pure. */
export function verdictText(batch, unit = 'N') {
  const n = batchSize(batch);
  const has = v => v !== null && v !== undefined;
  if (!n || !(has(batch.lower_n) || has(batch.upper_n) || has(batch.nominal_n))) return '';
  const f = v => (has(v) ? fmt(v, unit) : null);
  const parts = [];
  if (has(batch.lower_n) || has(batch.upper_n)) parts.push(TEXT.limits(f(batch.lower_n), f(batch.upper_n)));
  if (has(batch.nominal_n)) parts.push(TEXT.nominal(f(batch.nominal_n)));
  if (typeof batch.meets === 'boolean') {
    const count = id => (batch.standing || []).filter(s => s === id).length;
    const below = count('below');
    const above = count('above');
    parts.push(batch.meets ? TEXT.meets(n) : TEXT.fails(below + above, n, below, above), TEXT.rule);
  }
  if (n < PHARMACOPOEIA_COUNT) parts.push(TEXT.tooFew(n));
  return parts.join(' ');
}

// The output row of an API key: its label (the cylinder's, the diametral test's tablet) and unit.
function rowOf(schema, key) {
  const row = schema.outputs.find(o => o.key === key);
  return { label: row?.label_cylinder || key, unit: row?.unit || '', digits: row?.digits || 4 };
}

// One batch's results: its table (caption, a row per tablet), summary and strip chart. `id` is
// the prefix of the element ids (batch: the current batch's, batch-kept: the kept one's).
function buildColumn(id, cols) {
  const table = el('table', { id: `${id}-table`, class: 'batch-table' });
  const caption = el('caption');
  const head = el('tr');
  for (const c of [TEXT.tablet, ...cols]) head.append(el('th', { scope: 'col' }, c));
  const thead = el('thead');
  thead.append(head);
  const tbody = el('tbody');
  table.append(caption, thead, tbody);
  const summary = el('p', { class: 'batch-summary', id: `${id}-summary` });
  const verdict = el('p', { class: 'batch-verdict', id: `${id}-verdict` });
  const chart = el('figure', { class: 'batch-chart' });
  const chartCaption = el('figcaption', {}, TEXT.chart);
  const plot = el('div', { id: `${id}-chart`, role: 'img', 'aria-label': TEXT.chart });
  chart.append(chartCaption, plot);
  // The Weibull plot of the strengths (issue 33 §7), once the whole batch is tested.
  const weibull = el('figure', { class: 'batch-chart batch-weibull', hidden: '' });
  const weibullPlot = el('div', { id: `${id}-weibull`, role: 'img', 'aria-label': TEXT.weibull });
  const weibullFit = el('p', { class: 'batch-weibull-fit', id: `${id}-weibull-fit` });
  weibull.append(el('figcaption', {}, TEXT.weibull), weibullPlot, weibullFit);
  const box = el('div', { class: 'batch-column', id: `${id}-column` });
  box.append(table, summary, verdict, chart, weibull);
  return { box, caption, head, tbody, summary, verdict, plot, figure: chart, chartCaption, chart: null, chartKey: '', weibull, weibullPlot, weibullFit, weibullChart: null, weibullKey: '' };
}

// The panel's elements, made once into #batch (index.html holds the empty section); `n` the
// tablets of a batch when the link sets none.
function buildPanel(box, cols, n) {
  const title = el('h2', { id: 'batch-title' }, TEXT.title);
  const standard = el('p', { class: 'batch-standard' }, TEXT.standard);
  const button = el('button', { type: 'button', id: 'batch-run' }, TEXT.run(n));
  const all = el('button', { type: 'button', id: 'batch-all' }, TEXT.testAll);
  const keep = el('button', { type: 'button', id: 'batch-keep', disabled: '' }, TEXT.keep);
  const clear = el('button', { type: 'button', id: 'batch-clear-kept', hidden: '' }, TEXT.clearKept);
  const print = el('button', { type: 'button', id: 'batch-print', disabled: '' }, TEXT.print);
  // What a printed report says above the results; shown in print only (www/teach.css).
  const report = el('div', { class: 'batch-report-head', id: 'batch-report-head' });
  const status = el('p', { class: 'play-status', id: 'batch-status', role: 'status' });
  // The batch (lot) number the report and the CSV print, beside Print report (above the buttons
  // it would push them down the page); what was not kept is said under it (www/teach/lot.js).
  const lot = el('input', { type: 'text', id: 'batch-lot', autocomplete: 'off', spellcheck: 'false', 'aria-describedby': 'batch-lot-note' });
  const lotNote = el('span', { class: 'understood', id: 'batch-lot-note', role: 'status' });
  const lotRow = el('div', { class: 'batch-lot' });
  lotRow.append(el('label', { for: lot.id }, TEXT.lot), lot, lotNote);
  const row = el('div', { class: 'play-row' });
  row.append(button, all, keep, clear, print, lotRow);
  const current = buildColumn('batch', cols);
  const kept = buildColumn('batch-kept', cols);
  kept.box.hidden = true;
  // Side by side where there is room, the kept batch below the current one on a phone.
  const results = el('div', { id: 'batch-results', class: 'batch-results' });
  results.append(current.box, kept.box);
  box.setAttribute('aria-labelledby', title.id);
  box.replaceChildren(report, title, standard, row, status, results);
  return { button, all, keep, clear, print, report, lot, lotNote, status, results, current, kept };
}

/** Returns { show(state), stop(), reset() } and publishes tabletSim.batch. */
export function createBatch(app) {
  const box = $('batch');
  const reducedMotion = window.matchMedia('(prefers-reduced-motion: reduce)');
  const force = rowOf(app.schema, 'breaking_force_n');
  const tensile = rowOf(app.schema, 'tensile_stress_mpa');
  const colOf = r => (r.unit ? `${r.label} (${r.unit})` : r.label);
  // Tablets in a batch when the link has none: the core's (Ph. Eur. 2.9.8 tests 10).
  const DEFAULT_BATCH = app.schema.batch_default;
  const ui = buildPanel(box, [colOf(force), colOf({ ...tensile, label: TEXT.tensileColumn })], DEFAULT_BATCH);
  // What the link hides (hide=): a hidden quantity's cells say "hidden", its summary sentence
  // goes, and hidden forces take the strip chart (its points are the forces) with them.
  const hidden = { force: app.outputHidden('breaking_force_n'), tensile: app.outputHidden('tensile_stress_mpa') };
  const forceText = f => fmt(hidden.force ? null : f, force.unit);
  const cell = (value, row, isHidden) => (isHidden
    ? el('td', { class: 'value-hidden' }, t('ui.hidden'))
    : el('td', { 'data-value': String(value) }, formatNumber(value, row.digits, true)));
  for (const col of [ui.current, ui.kept]) setProp(col.figure, 'hidden', hidden.force);
  const locked = app.guard.batch_locked;
  if (locked) {
    ui.button.disabled = true;
    ui.all.disabled = true;
    setText(ui.status, TEXT.locked);
  }
  // Tablets revealed in the table: all of a link's batch; during a run, those crushed so far.
  let shown = Infinity;
  let running = null; // { token, n, i }
  let token = 0;
  let driving = false;
  // The kept batch: Rust's view of the link's keep= (app.kept, www/app.js) or of a kept state.
  let kept = app.kept || null;
  const initialKept = kept;

  // Tablet i of n at fraction t of its ramp (the core's): the state, or null without a breaking force.
  const drive = (n, i, t) => {
    driving = true;
    try { return app.testTablet(n, i, t); } finally { driving = false; }
  };
  const frame = () => new Promise(r => requestAnimationFrame(r));
  const sleep = s => new Promise(r => setTimeout(r, s * 1000));
  const speed = () => Number($('play-speed')?.value) || 1;
  const size = () => app.getState().params.batch || DEFAULT_BATCH;
  // The current batch is finished: every tablet of a batch in the state shown.
  const finished = () => !running && app.getState().params.batch > 0 && shown >= app.getState().params.batch && Boolean(app.getState().outputs.batch);

  function label() {
    const p = app.getState().params;
    if (running && !reducedMotion.matches) return TEXT.stop;
    const n = size();
    // Stepwise: the next tablet after the one shown, if the batch is under way.
    if (reducedMotion.matches && p.batch > 0 && shown < n) return TEXT.next(shown + 1, n);
    return TEXT.run(n);
  }

  // The run's clock: seconds at 1× since the run began (the speed may change during a run).
  // Tablet i ramps from (i − 1)·period on it, so a slow frame shortens the next ramp instead of
  // lengthening the batch: 10 tablets take 10 periods however fast the machine draws.
  let clock = () => 0;
  function startClock() {
    let v = 0;
    let prev = performance.now();
    clock = () => {
      const now = performance.now();
      v += (now - prev) / 1000 * speed();
      prev = now;
      return v;
    };
  }
  const PERIOD_SECONDS = RAMP_SECONDS + HOLD_SECONDS;

  // Crushes tablet i: F from 0 to its breaking force (one step under reduced motion).
  async function crush(i, n, my) {
    let s = drive(n, i, 0);
    if (!s) return false;
    if (reducedMotion.matches) {
      s = drive(n, i, 1);
    } else {
      // Said once per tablet (a live region): the force itself is in the readouts.
      setText(ui.status, TEXT.crushing(i, n));
      const begin = (i - 1) * PERIOD_SECONDS;
      for (let t = 0; t < 1;) {
        await frame();
        if (my !== token) return false;
        t = (clock() - begin) / RAMP_SECONDS;
        s = drive(n, i, t);
      }
    }
    shown = i;
    setText(ui.status, TEXT.broke(i, n, forceText(s.outputs.breaking_force_n)));
    showResults(s);
    return true;
  }

  async function run() {
    if (locked) return;
    const n = size();
    if (reducedMotion.matches) {
      // One tablet per press; a finished batch starts again.
      const next = app.getState().params.batch > 0 && shown < n ? shown + 1 : 1;
      if (next === 1) shown = 0;
      running = { n };
      await crush(next, n, token);
      running = null;
      if (shown >= n) setText(ui.status, `${TEXT.broke(n, n, forceText(app.getState().outputs.breaking_force_n))} ${TEXT.done(n)}`);
      update();
      return;
    }
    if (running) { stop(); return; }
    const my = ++token;
    running = { token: my, n };
    shown = 0;
    update();
    startClock();
    for (let i = 1; i <= n; i++) {
      if (!await crush(i, n, my)) break;
      update();
      // The pause on the broken tablet, until the next one's turn on the run's clock.
      if (i < n) await sleep(Math.max(0, i * PERIOD_SECONDS - clock()) / speed());
      if (my !== token) break;
    }
    // A run stopped and followed by a new one within the pause must not clear the new one's flag.
    if (my !== token) return;
    running = null;
    if (shown >= n) setText(ui.status, TEXT.done(n));
    update();
  }

  // "Test all": the whole batch in one step, the last tablet broken under the platens.
  function testAll() {
    if (locked) return;
    if (running) stop();
    const n = size();
    const s = drive(n, n, 1);
    if (!s) return;
    shown = n;
    showResults(s);
    setText(ui.status, TEXT.allDone(n));
    update();
  }

  function stop() {
    if (!running) return;
    token++;
    const n = running.n;
    running = null;
    setText(ui.status, TEXT.stopped(Math.min(shown, n), n));
    update();
  }

  // The strip charts share their force axis, so that two batches compare at a glance.
  function forceRange() {
    // The specification's lines are on the axis too.
    const limits = b => [b?.nominal_n, b?.lower_n, b?.upper_n].filter(v => typeof v === 'number');
    const current = app.getState().outputs.batch;
    const forces = [...(current?.forces_n ?? []), ...(kept?.batch?.forces_n ?? []), ...limits(current), ...limits(kept?.batch)];
    if (!forces.length) return [0, 1];
    const lo = Math.min(...forces);
    const hi = Math.max(...forces);
    const pad = Math.max(1e-9, 0.15 * (hi - lo || hi));
    return [Math.max(0, lo - pad), hi + pad];
  }

  // Fills one column: a row per tablet of `batch` (those past `count` untested, shown as such,
  // so the table has its full height from the start), the summary once all are, the chart.
  function fillColumn(col, batch, count, caption, material) {
    const rows = batchRows(batch, count);
    setText(col.caption, caption);
    // A batch judged against limits has a column of each tablet's standing.
    const judged = (batch.standing || []).length > 0;
    setText(col.chartCaption, judged ? `${TEXT.chartOf(material)} ${TEXT.chartLimits}` : TEXT.chartOf(material));
    const size = batchSize(batch);
    const key = JSON.stringify([rows, size, caption]);
    if (col.key !== key) {
      col.key = key;
      const heads = [...col.head.children];
      if (judged && heads.length === 3) col.head.append(el('th', { scope: 'col' }, TEXT.standingColumn));
      if (!judged && heads.length === 4) heads[3].remove();
      col.tbody.replaceChildren(...Array.from({ length: size }, (_, i) => {
        const r = rows[i];
        const tr = el('tr', { 'data-tablet': String(i + 1) });
        if (!r) {
          tr.dataset.untested = '';
          const untested = () => el('td', { 'aria-label': TEXT.untested }, '–');
          tr.append(el('th', { scope: 'row' }, String(i + 1)), untested(), untested(), ...(judged ? [untested()] : []));
          return tr;
        }
        tr.append(el('th', { scope: 'row' }, String(r.tablet)), cell(r.force_n, force, hidden.force), cell(r.tensile_mpa, tensile, hidden.tensile));
        if (judged) {
          // Said in words, not by colour alone: the row's class only adds the mark.
          tr.append(el('td', { class: `standing standing-${r.standing}` }, TEXT.standing(r.standing)));
          if (r.standing !== 'within') tr.classList.add('batch-outside');
        }
        return tr;
      }));
    }
    // The summary and the verdict are of the whole batch: shown once every tablet is.
    const complete = rows.length === size;
    setText(col.summary, complete ? summaryText(batch, { force: force.unit, stress: tensile.unit }, hidden) : '');
    setText(col.verdict, complete && !hidden.force ? verdictText(batch, force.unit) : '');
    // Its mark beside the words: the border says meets or fails at a glance.
    col.verdict.dataset.meets = complete && typeof batch.meets === 'boolean' ? String(batch.meets) : '';
    drawChart(col, rows.length, batch);
    drawWeibull(col, complete && batch.weibull_ln_strength?.length ? weibullOf(batch) : null, rows.length);
  }

  // The Weibull plot: each tablet's point, the fitted line and its m and σ_0 beside the ones the
  // batch was drawn from. A parameter the link hides takes its estimate and the line with it:
  // the points stay, for the slope to be read off.
  function drawWeibull(col, w, n) {
    setProp(col.weibull, 'hidden', !w);
    if (!w) { col.weibullChart?.destroy(); col.weibullChart = null; col.weibullKey = ''; return; }
    const fitted = typeof w.modulus === 'number' && typeof w.scale_mpa === 'number';
    const mpa = v => fmt(v, tensile.unit);
    const lines = [];
    if (typeof w.modulus === 'number') lines.push(TEXT.weibullModulus(n, formatNumber(w.modulus, 3), formatNumber(w.set_modulus, 3)));
    if (typeof w.scale_mpa === 'number') lines.push(TEXT.weibullScale(mpa(w.scale_mpa), mpa(w.set_scale_mpa)));
    lines.push(typeof w.modulus === 'number' ? TEXT.weibullRough : TEXT.weibullSlope);
    setText(col.weibullFit, lines.join(' '));
    const xs = w.ln_strength;
    const line = fitted ? xs.map(x => w.modulus * (x - Math.log(w.scale_mpa))) : xs.map(() => null);
    const data = [xs, w.ln_ln, line];
    // Its width too: keeping or clearing a batch halves or widens the column.
    const width = Math.max(220, col.weibullPlot.clientWidth || 320);
    const key = JSON.stringify([data, width, app.charts?.contrast]);
    if (key === col.weibullKey && col.weibullChart) return;
    col.weibullKey = key;
    col.weibullChart?.destroy();
    const pad = (lo, hi) => { const d = Math.max(1e-3, 0.1 * (hi - lo)); return [lo - d, hi + d]; };
    col.weibullChart = new uPlot({
      width, height: 200,
      scales: { x: { time: false, range: pad(xs[0], xs[xs.length - 1]) }, y: { range: pad(Math.min(...w.ln_ln, ...line.filter(Number.isFinite)), Math.max(...w.ln_ln, ...line.filter(Number.isFinite))) } },
      legend: { show: false },
      cursor: { show: false },
      axes: [
        { label: TEXT.weibullX(tensile.unit), size: 36, labelSize: 16, values: tickValues },
        { label: 'ln ln(1/(1 − P))', size: 56, labelSize: 16, values: tickValues },
      ],
      series: [{},
        { stroke: COLOR.point, paths: () => null, points: { show: true, size: 9, fill: COLOR.point } },
        { stroke: COLOR.yield, width: 2, points: { show: false } }],
    }, data, col.weibullPlot);
  }

  function showResults(state) {
    const batch = state.outputs.batch;
    setProp(ui.results, 'hidden', !batch);
    if (!batch) return;
    const material = textOf(state.ui.pin);
    fillColumn(ui.current, batch, shown, TEXT.materialCaption(material, batchSize(batch)), material);
    showKept();
  }

  function showKept() {
    setProp(ui.kept.box, 'hidden', !kept);
    setProp(ui.clear, 'hidden', !kept);
    ui.results.classList.toggle('batch-results-two', Boolean(kept));
    if (!kept) return;
    const material = textOf(kept.material);
    const n = batchSize(kept.batch);
    fillColumn(ui.kept, kept.batch, n, TEXT.keptCaption(material, n, kept.seed), material);
  }

  function drawChart(col, count, batch) {
    if (hidden.force) return;
    const range = forceRange();
    // Its width too: keeping or clearing a batch halves or widens the column.
    const w = Math.max(220, col.plot.clientWidth || 320);
    const key = JSON.stringify([batch.forces_n, range, w, app.charts?.contrast]);
    const n = batchSize(batch);
    const xs = batch.forces_n.map((_, i) => i + 1);
    const ys = xs.map((x, i) => (i < count ? batch.forces_n[i] : null));
    const mean = xs.map(() => (count === n ? batch.mean_n : null));
    // A tablet outside the limits: a larger ring round its point. The limits and the nominal
    // value: dotted and dashed lines across the strip.
    const outside = xs.map((x, i) => (i < count && batch.standing?.[i] && batch.standing[i] !== 'within' ? batch.forces_n[i] : null));
    const line = v => xs.map(() => (typeof v === 'number' ? v : null));
    const data = [xs, ys, mean, outside, line(batch.lower_n), line(batch.upper_n), line(batch.nominal_n)];
    // Made once per batch and axis; a crushed tablet only adds its point.
    if (key === col.chartKey && col.chart) { col.chart.setData(data); return; }
    col.chartKey = key;
    col.chart?.destroy();
    col.chart = new uPlot({
      width: w, height: 200,
      scales: { x: { time: false, range: [0.5, n + 0.5] }, y: { range } },
      legend: { show: false },
      cursor: { show: false },
      axes: [
        { label: TEXT.tablet, size: 36, labelSize: 16, incrs: [1, 2, 5, 10, 20, 50] },
        { label: colOf({ ...force, label: TEXT.forceAxis }), size: 56, labelSize: 16, values: tickValues },
      ],
      series: [{ label: TEXT.tablet },
        { label: force.label, stroke: COLOR.point, paths: () => null, points: { show: true, size: 9, fill: COLOR.point } },
        { label: TEXT.mean, stroke: COLOR.yield, width: 2, dash: [6, 4], points: { show: false } },
        { label: TEXT.standingColumn, stroke: COLOR.pde, paths: () => null, points: { show: true, size: 17, width: 2, stroke: COLOR.pde, fill: 'transparent' } },
        { label: TEXT.standingColumn, stroke: COLOR.validityLine, width: 2, dash: [2, 4], points: { show: false } },
        { label: TEXT.standingColumn, stroke: COLOR.validityLine, width: 2, dash: [2, 4], points: { show: false } },
        { label: TEXT.standingColumn, stroke: COLOR.model, width: 1, dash: [10, 4], points: { show: false } }],
    }, data, col.plot);
  }

  // Keeps the finished batch beside the next: Rust recomputes it from the state's parameters,
  // and the link keeps them (keep=).
  function keep() {
    if (!finished()) return;
    const view = app.lab.keepCurrent();
    if (!view.batch) return;
    kept = view;
    app.kept = kept;
    app.keys.set('keep', kept.query);
    setText(ui.status, TEXT.kept(textOf(kept.material), batchSize(kept.batch), kept.seed));
    showKept();
    redrawCurrent();
    update();
  }

  function clearKept() {
    kept = null;
    app.kept = null;
    app.keys.set('keep', null);
    setText(ui.status, TEXT.cleared);
    showKept();
    redrawCurrent();
    update();
    ui.keep.focus();
  }

  // The current batch's chart again: the shared axis follows the kept batch.
  function redrawCurrent() {
    const s = app.getState();
    if (s.params.batch > 0 && s.outputs.batch) showResults(s);
  }

  function update() {
    setText(ui.button, label());
    ui.button.setAttribute('aria-pressed', running && !reducedMotion.matches ? 'true' : 'false');
    setProp(ui.keep, 'disabled', !finished());
    setProp(ui.print, 'disabled', !finished());
  }

  // The report: what was tested, when and how, above the panel's results, and nothing else of
  // the page on paper (print-path marks the panel's ancestors for the print stylesheet). No
  // hidden value: the size goes where the link hides it, the link where links are off.
  function printReport() {
    const { params: p, ui: u } = app.getState();
    const mm = v => fmt(v, 'mm');
    const when = new Intl.DateTimeFormat(language(), { dateStyle: 'long', timeStyle: 'short' }).format(new Date());
    const lines = [TEXT.reportWhen(when), TEXT.reportSample(textOf(u.pin), p.batch, p.seed)];
    if (app.lot) lines.unshift(TEXT.reportLot(app.lot));
    // An elongated tablet's size has its length; its orientation is the core's one choice with a
    // law (the orient row's), a round tablet's across a diameter (Ph. Eur. 2.9.8 asks both).
    const orient = app.schema.params.find(s => s.key === 'orient');
    const elongated = orient.shapes.includes(p.shape);
    const size = elongated ? ['r', 'h', 'L'] : ['r', 'h'];
    if (!app.hidden.params.some(k => size.includes(k))) {
      lines.push(elongated ? TEXT.reportSizeLong(mm(2 * p.r), mm(p.L), mm(p.h)) : TEXT.reportSize(mm(2 * p.r), mm(p.h)));
    }
    lines.push(TEXT.reportMethod, TEXT.reportOrientation(elongated ? orient.choices.find(c => c.id === p.orient).label : TEXT.reportDiameter));
    if (!app.guard.links_off) lines.push(TEXT.reportLink(location.href));
    ui.report.replaceChildren(el('h2', {}, TEXT.reportTitle), ...lines.map(line => el('p', {}, line)));
    const path = [];
    for (let e = box.parentElement; e && e !== document.body; e = e.parentElement) path.push(e);
    path.forEach(e => e.classList.add('print-path'));
    document.body.classList.add('printing-batch');
    window.addEventListener('afterprint', () => {
      document.body.classList.remove('printing-batch');
      path.forEach(e => e.classList.remove('print-path'));
    }, { once: true });
    window.print();
  }

  function show(state) {
    // Shown where the state says the batch applies (a round tablet in the diametral test).
    const applies = state.ui.batch_panel;
    setProp(box, 'hidden', !applies);
    if (!applies) return;
    if (!running && state.params.batch > 0 && shown === Infinity) setText(ui.status, TEXT.fromLink(state.params.batch, state.params.seed));
    if (state.params.batch > 0) showResults(state);
    else showEmpty(state);
    if (!running && !(state.params.batch > 0) && !locked) setText(ui.status, reducedMotion.matches ? TEXT.reduced : TEXT.ready(DEFAULT_BATCH));
    update();
  }

  // Before a batch: the table of the batch to come, untested, at its full height (issue 23: the
  // results must not push the view when they come), and the kept batch beside it.
  function showEmpty(state) {
    const n = DEFAULT_BATCH;
    const material = textOf(state.ui.pin);
    const empty = { forces_n: Array(n).fill(0), tensile_mpa: Array(n).fill(0), mean_n: 0, count: n };
    setProp(ui.results, 'hidden', false);
    fillColumn(ui.current, empty, 0, TEXT.materialCaption(material, n), material);
    showKept();
  }

  ui.button.addEventListener('click', run);
  ui.all.addEventListener('click', testAll);
  ui.keep.addEventListener('click', keep);
  ui.clear.addEventListener('click', clearKept);
  ui.print.addEventListener('click', printReport);
  // The batch number as kept (www/teach/lot.js), in the field, the link, the report and the CSV
  // (app.lot, www/teach/export.js); what was not kept is said at the field.
  const setLot = given => {
    const { lot, cleaned } = readLot(given);
    app.lot = lot;
    ui.lot.value = lot;
    app.keys.set('lot', lot || null);
    const notice = cleaned ? { key: 'lot', message: TEXT.lotCleaned(lotArgs(given, lot)) } : null;
    setText(ui.lotNote, notice ? notice.message : '');
    ui.lotNote.classList.toggle('refused', Boolean(notice));
    return notice;
  };
  ui.lot.addEventListener('change', () => setLot(ui.lot.value));
  // A link's, said with the link's other notices too (the panel comes after they were shown).
  const linkLot = setLot(app.keys.initial.lot ?? '');
  if (linkLot) {
    app.addLinkNotices([linkLot]);
    showNotices(app.getState().notices);
  }
  reducedMotion.addEventListener?.('change', update);
  // Anything else that changes the state (the slider, a preset) stops the run.
  window.addEventListener('tablet-sim:change', () => { if (!driving && running && !reducedMotion.matches) stop(); });
  // Scripting hook for course authors and tests: run() resolves when the batch is done.
  window.tabletSim.batch = {
    run: () => (running ? Promise.resolve() : run()),
    testAll,
    keep,
    clearKept,
    stop,
    get running() { return Boolean(running); },
    get tested() { return Number.isFinite(shown) ? shown : size(); },
    get kept() { return kept; },
  };
  return {
    show,
    stop,
    // Reset: back to the link as opened, its kept batch too.
    reset: () => {
      stop();
      shown = Infinity;
      kept = initialKept;
      app.kept = kept;
      app.keys.set('keep', kept?.query ?? null);
      showKept();
      setLot(app.keys.initial.lot ?? '');
    },
  };
}
