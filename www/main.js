// The entry point: boots the wasm core, draws the first tablet frame, then sets up the shell
// (www/shell.js around the controller www/app.js) and the teaching layer (www/teach.js).
// Data flows one way: input → lab.update() (Rust validates) → state → views (3D, charts,
// readouts, URL). Nothing from the URL or from Rust is ever inserted as HTML.

import init, { Lab, formatNumber, formatFixed } from './pkg/tablet_crushing_lab.js';
import { setNumberRule } from './format.js';
import { $ } from './dom.js';
import { fatal, showNotices } from './notices.js';
import { startApi, apiReady, apiFailed } from './api.js';
import { ShellKeys } from './shellkeys.js';
import { Surface } from './surface.js';
import { applyPanels } from './panels.js';
import { pickLanguage, browserLanguages, loadCatalogue, setLanguage, translateDom, t, errorText, shellNotice, LANGUAGES } from './i18n.js';

startApi();
const keys = new ShellKeys(location.search);
// The page's language (www/i18n.js): its catalogue is fetched while the wasm compiles.
const chosen = pickLanguage(keys.initial.lang, browserLanguages());
const texts = loadCatalogue(chosen.lang);
let firstFrameMarked = false;
// The benchmark's "first drawn tablet frame" (tests/bench/run.mjs).
const markFirstFrame = () => {
  if (firstFrameMarked) return;
  performance.mark('tablet-first-frame');
  firstFrameMarked = true;
};

// A panic in Rust is reported here before the module traps: the page says so instead of freezing.
window.__tabletSimPanic = message => {
  // Said at once when the language is in place (after the start), so that the message of the
  // call the trap breaks (drawing, the state) still replaces it; before that, once it is.
  if (languageReady) fatal(t('ui.fatal_panic', { message }));
  else languageSettled().then(() => fatal(t('ui.fatal_panic', { message })));
};

/** The wasm module set up: { ok: true }, or { ok: false, error } with what stopped it (which
 * may be any thrown value, even a falsy one). */
async function loadWasm() {
  try {
    const compiled = await window.__tabletSimWasm;
    await init(compiled ? { module_or_path: compiled } : undefined);
    setNumberRule({ number: formatNumber, fixed: formatFixed });
    return { ok: true };
  } catch (error) {
    return { ok: false, error };
  }
}

/** The page's language put in place once (its catalogue, the document's texts, the link's lang=):
 * the catalogue as loaded. */
let language = null;
let languageReady = false;
function useLanguage() {
  language ??= texts.then(loaded => {
    setLanguage(loaded.error ? 'en' : chosen.lang, loaded.texts);
    translateDom();
    // A link's invalid lang= is not kept in the page's links; a valid one is (www/shellkeys.js).
    if (chosen.refused !== null || loaded.error) keys.set('lang', null);
    languageReady = true;
    return loaded;
  });
  return language;
}
/** Before an error is said: the language in place, or given up on (a failure there must not
 * hide the error itself). */
const languageSettled = () => useLanguage().catch(() => null);

/** The language's notices (a link's unknown tag, a catalogue that did not load), in English
 * templates like the core's notices: { key, code, args, message }. */
function languageNotices(loaded) {
  const notice = (code, args) => shellNotice('lang', code, args);
  if (chosen.refused !== null) return [notice('lang_unknown', { given: chosen.refused, languages: Object.keys(LANGUAGES).join(', ') })];
  if (loaded.error) return [notice('lang_failed', { language: LANGUAGES[chosen.lang], error: loaded.error })];
  return [];
}

async function main() {
  // Another language's texts go into the document before the view is measured, so that the
  // first frame is drawn in the page's final layout. An English document is already in its
  // language: its catalogue (the shell's sentences) is not waited for before the first frame,
  // which it would delay by a module's round trip (tests/bench: ~20 ms).
  if (chosen.lang !== 'en') await useLanguage();
  if (keys.embed) {
    document.body.classList.add('embed');
    applyPanels(document.body, keys.initial);
  }
  const wasm = await loadWasm();
  if (!wasm.ok) {
    await languageSettled();
    fatal(t('ui.fatal_wasm', { error: errorText(wasm.error) }));
    apiFailed(wasm.error);
    return;
  }
  const canvas = $('view');
  const surface = new Surface(canvas, $('canvas-box'));
  // The drawing buffer gets its size before the WebGL context exists: allocated once, not at
  // 300 × 150 and again (a reallocation costs SwiftShader tens of ms). The inline script at the
  // end of index.html has usually created both already; then this changes nothing.
  surface.measure();
  surface.setCanvasSize();
  const lab = new Lab(canvas, location.search);
  // Draw the tablet at once, before the state crosses to JS and controls and charts are built.
  surface.fit(lab);
  if (lab.render()) markFirstFrame();
  const loaded = await useLanguage();
  // The handle's labels (schema, readouts, warnings, spoken parts, charts) in the page's language.
  lab.setCatalogue(loaded.error ? {} : loaded.texts);
  const state = lab.state();
  // The shell (controller, views, message API), uPlot and the teaching layer are imported after
  // the first 3D frame: loading them before it competed with the context creation on a two-core
  // machine (tests/bench: uPlot and teach ~40 ms; the shell's ~20 modules more).
  const shellModules = Promise.all([import('./app.js'), import('./shell.js')]);
  const chartsModule = import('./charts.js');
  const teachModule = import('./teach.js');
  const [{ App }, { startShell }] = await shellModules;
  const app = new App({ lab, Lab, canvas, keys, state, notices: languageNotices(loaded) });
  const { Charts } = await chartsModule;
  const calibrateWhenIdle = startShell({ app, surface, Charts, markFirstFrame });
  const { initTeach } = await teachModule;
  const teachReady = initTeach(app);

  showNotices(app.getState().notices);
  app.refresh();
  await teachReady;
  $('app').setAttribute('aria-busy', 'false');
  document.body.dataset.ready = '1';
  apiReady();
  calibrateWhenIdle();
}

main().catch(async e => {
  await languageSettled();
  fatal(t('ui.fatal_start', { error: errorText(e) }));
  apiFailed(e);
});
