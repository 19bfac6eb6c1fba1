// The explanation: sections for what is happening now (Hertz, yield, Eq. 3, unloading, the three
// sphere laws, the cylinder, the breaking-force test, tensile strength, Pitt's fit, the line
// contact, the PDE), with the current values in them. Open with the link's explain=1.
import { $, setText, setHidden } from '../dom.js';
import { t, errorText, textOf, translateDom, loadExplainTexts, language } from '../i18n.js';

/** Which sections (data-topic) a state shows: the state's ui.topics. Pure. */
export const topicsFor = state => new Set(state.ui.topics);

/** The open explanation (www/teach.js creates it at its first opening): returns { show(state),
 * loaded }, `loaded` a promise of the prose. */
export function createExplain(app) {
  const box = $('explain-box');
  const details = $('explain');
  // The math font's loader too waits for the explanation: nothing of it on the first load.
  const mathFont = () => import('../mathfont.js').then(m => m.loadMathFont(), () => {});
  // The prose (www/teach/explainbody.js) loads with the first opening, in the page's language,
  // and then shows the last state; a failed load says so in the panel.
  const body = $('explain-body');
  let last = null;
  let loading = null;
  // The prose's words come apart from its structure: English (www/i18n/en-explain.js) for an
  // English page, another language's with it (www/i18n/<lang>.explain.json); failing, the prose
  // is English and the panel says why.
  const texts = async () => {
    const failed = await loadExplainTexts();
    const { EN_EXPLAIN } = language() === 'en' || failed ? await import('../i18n/en-explain.js') : {};
    return { english: EN_EXPLAIN || {}, failed };
  };
  const load = () => (loading ||= Promise.all([import('./explainbody.js'), texts()]).then(([{ EXPLAIN_BODY }, { english, failed: textsError }]) => {
    const template = document.createElement('template');
    template.innerHTML = EXPLAIN_BODY;
    translateDom(template.content, english);
    body.replaceChildren(template.content);
    if (textsError) body.prepend(Object.assign(document.createElement('p'), { className: 'help', textContent: t('ui.explain_texts_failed', { error: textsError }) }));
    body.dataset.loaded = '1';
    if (last) show(last);
  }, error => {
    loading = null;
    body.textContent = t('ui.module_failed', { error: errorText(error) });
  }));
  const opened = () => { mathFont(); return load(); };
  const loaded = opened();
  details.addEventListener('toggle', () => { if (details.open) opened(); });

  function show(state) {
    last = state;
    if (box.hidden || !body.dataset.loaded) return;
    const o = state.outputs;
    const shown = topicsFor(state);
    for (const sec of document.querySelectorAll('#explain-body section[data-topic]')) setHidden(sec, !shown.has(sec.dataset.topic));
    // The attribute, not a property: <math> (MathML) has no `hidden` property.
    for (const m of document.querySelectorAll('#explain-body [data-convention]')) setHidden(m, m.dataset.convention !== state.params.yield);
    // The core's values (each a text with its numbers and units; a hidden output reads '–'),
    // and the convention in use, the state's words.
    const values = Object.fromEntries(app.lab.explainValues().map(v => [v.x, textOf(v.text)]));
    values.convention = textOf(state.ui.convention);
    for (const span of document.querySelectorAll('#explain-body [data-x]')) setText(span, values[span.dataset.x] ?? '–');
    const topics = state.ui.topics.join(' ');
    if (box.dataset.topics !== topics) box.dataset.topics = topics;
  }
  return { show, loaded };
}
