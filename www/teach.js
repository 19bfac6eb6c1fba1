// The teaching layer: play a crush (load → F_max → unload), the breaking-force test of a batch,
// explanations, validity marks, compare (pin), exports, keyboard help, a spoken state, chart data
// tables, high contrast, reset.
// It drives the simulation only through the app's own paths (www/app.js: apply, crush, reset):
// input → Rust params → state → views. Nothing from the URL or the state is inserted as HTML.

import { $, setProp } from './dom.js';
import { t, errorText, shellNotice, loadExplainTexts, language } from './i18n.js';
import { showNotices } from './notices.js';
import { createContrast } from './teach/contrast.js';
import { createPin } from './teach/pin.js';
import { addUnloadingOverlay } from './teach/unloading.js';
import { createPlay } from './teach/play.js';
import { flagReadouts, showEnergyLine, createSpeaker } from './teach/marks.js';
import { embedPanels } from './panels.js';
import { createDataTables } from './teach/datatables.js';
import { attachKeys } from './teach/keys.js';
import { readStressKey, COMPONENT_IDS } from './teach/stressmap.js';

/** The explanation: its panel, opened by the link (explain=1) or the reader; its module and prose
 * (www/teach/explain.js) load with the first opening, not with the page (issue 20). Returns
 * { show(state), reset(), loaded }: `loaded` a promise of the prose where the link opens it. */
function lazyExplain(app) {
  const box = $('explain-box');
  const details = $('explain');
  const { embed, initial } = app.keys;
  // In embed mode: shown when the link asks (explain=1, or show= lists it).
  box.hidden = embed && !embedPanels(initial).shown.includes('explain');
  let explain = null;
  let last = null;
  let loading = null;
  const load = () => (loading ||= import('./teach/explain.js').then(m => {
    explain = m.createExplain(app);
    if (last) explain.show(last);
    return explain.loaded;
  }, error => {
    loading = null;
    $('explain-body').textContent = t('ui.module_failed', { error: errorText(error) });
  }));
  if (initial.explain) { details.open = true; app.keys.set('explain', '1'); }
  details.addEventListener('toggle', () => {
    app.keys.set('explain', details.open ? '1' : null);
    if (details.open) load();
  });
  return {
    show(state) { last = state; explain?.show(state); },
    reset() {
      details.open = initial.explain;
      app.keys.set('explain', details.open ? '1' : null);
    },
    loaded: details.open ? load() : null,
  };
}

/** The stress map (issue 34): its panel in the view, off until opened or the link's stress=
 * opens it; its module and wasm (www/teach/stress.js, www/pkg-stress) load with the first opening.
 * The link keeps it open, with the component chosen (stress=sx). Returns { show(state), reset() }. */
function lazyStress(app) {
  const details = $('stress');
  const body = $('stress-body');
  const fromLink = readStressKey(app.keys.initial.stress);
  if (fromLink.unknown !== null) {
    app.addLinkNotices([shellNotice('stress', 'stress_unknown', { given: fromLink.unknown, components: COMPONENT_IDS.join(', ') })]);
  }
  let map = null;
  let last = null;
  let loading = null;
  let component = fromLink.component;
  const keep = () => app.keys.set('stress', details.open ? component ?? '1' : null);
  const load = () => (loading ||= import('./teach/stress.js')
    .then(m => m.createStress(app, body, { initial: component, onComponent: id => { component = id; keep(); } }))
    .then(created => { map = created; if (last) map.show(last); }, error => {
      loading = null;
      body.textContent = t('ui.module_failed', { error: errorText(error) });
    }));
  details.addEventListener('toggle', () => {
    keep();
    if (details.open) load();
  });
  if (fromLink.on) { details.open = true; keep(); load(); }
  return {
    show(state) { last = state; if (details.open) map?.show(state); },
    reset() {
      component = fromLink.component;
      details.open = fromLink.on;
      keep();
    },
  };
}

/** The export buttons; the exporters (www/teach/export.js) load with the first click, not with
 * the page (issue 20: most visits export nothing). */
function attachExports(app) {
  for (const b of document.querySelectorAll('[data-export]')) {
    b.addEventListener('click', () => import('./teach/export.js').then(m => m.runExport(app, b.dataset.export), e => {
      showNotices([{ key: 'export', message: t('ui.export_failed', { kind: b.dataset.export, error: errorText(e) }) }]);
    }));
  }
  if (!app.getState().webgl) document.querySelector('[data-export="png-view"]').disabled = true;
  // The batch CSV where the state offers it (state.ui.batch_csv: a diametral test with batch > 0).
  const batchButton = document.querySelector('[data-export="batch-csv"]');
  app.onShown(state => { const none = !state.ui.batch_csv; if (batchButton.hidden !== none) batchButton.hidden = none; });
  // The charts' PNG and Compare (a pinned curve is drawn on the charts) go with the charts.
  const chartsOnly = [document.querySelector('[data-export="png-charts"]'), document.querySelector('.tool-compare')];
  app.onShown(state => { for (const el of chartsOnly) if (el) setProp(el, 'hidden', state.ui.charts === false); });
  // The kept batch's CSV while a batch is kept (www/teach/batch.js sets keep=).
  const keptButton = document.querySelector('[data-export="kept-batch-csv"]');
  const showKept = () => { const none = !app.keys.get('keep'); if (keptButton.hidden !== none) keptButton.hidden = none; };
  app.keys.onChange(showKept);
  showKept();
}

/** Reset: back to the link as opened (state, pin, contrast, explanation; the crush rewound). A
 * page opened from a link also offers its start page, the lab without the link's settings (not
 * in a frame, whose link is the course author's). */
function attachReset(app, { play, batch, pin, contrast, explain, stress }) {
  const { initial } = app.keys;
  const start = $('start-page');
  start.href = location.pathname;
  start.hidden = !location.search || app.keys.embed;
  $('reset-button').addEventListener('click', () => {
    play.rewind();
    batch.reset();
    if (initial.pin) pin.pin(initial.pin); else pin.unpin(false);
    contrast.set(initial.contrast === true);
    explain.reset();
    stress.reset();
    app.reset();
    app.screens?.reset();
    $('play-status').textContent = t('ui.reset_done');
  });
}

/** The batch panel (www/teach/batch.js) loads with the first diametral test, the only one that
 * shows it: most visits never do. Until then `tabletSim.batch` loads it when called; a failed
 * load says so in the panel and is tried again on the next diametral state. */
function lazyBatch(app) {
  let batch = null;
  let last = null;
  let loading = null;
  // The panel's texts in the page's language come with the explanation's; its English
  // (www/i18n/en-batch.js) only for an English page or where those did not come.
  const english = () => loadExplainTexts().then(failed => (language() === 'en' || failed ? import('./i18n/en-batch.js') : {}));
  const load = () => (loading ||= Promise.all([import('./teach/batch.js'), english()]).then(([{ createBatch, useEnglish }, { EN_BATCH }]) => {
    useEnglish(EN_BATCH);
    batch = createBatch(app);
    if (last) batch.show(last);
    return window.tabletSim.batch;
  }, error => {
    loading = null;
    const box = $('batch');
    box.textContent = t('ui.module_failed', { error: errorText(error) });
    box.hidden = false;
    throw error;
  }));
  window.tabletSim.batch = {
    run: () => load().then(api => api.run()),
    stop() {},
    running: false,
    tested: 0,
  };
  return {
    show(state) {
      last = state;
      if (batch) batch.show(state);
      else if (state.ui.batch_panel) load().catch(() => {});
    },
    reset() { batch?.reset(); },
  };
}

/** Sets up the teaching layer on the shell's `app`. */
export function initTeach(app) {
  // Overlays in drawing order: the unloading branch, then the pinned curve.
  addUnloadingOverlay(app);
  const contrast = createContrast(app);
  const pin = createPin(app, contrast);
  const play = createPlay(app);
  const batch = lazyBatch(app);
  const explain = lazyExplain(app);
  const stress = lazyStress(app);
  const dataTables = createDataTables(app.charts);
  const speak = createSpeaker();
  app.onShown((state, curves) => {
    flagReadouts(state);
    showEnergyLine(state);
    explain.show(state);
    stress.show(state);
    dataTables(state, curves);
    play.syncMaxInput(state);
    batch.show(state);
    speak(state);
  });
  attachExports(app);
  attachKeys(app, play);
  attachReset(app, { play, batch, pin, contrast, explain, stress });
  // The pin from the link.
  if (app.keys.initial.pin) pin.pin(app.keys.initial.pin);
  // A link that opens the explanation: the page is ready once its prose is there.
  return explain.loaded;
}
