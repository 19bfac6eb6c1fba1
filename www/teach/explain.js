// The explanation: sections for what is happening now (Hertz, yield, Eq. 3, unloading, the three
// sphere laws, the cylinder, the breaking-force test, tensile strength, Pitt's fit, the line
// contact, the PDE), with the current values in them. Open with the link's explain=1.
import { $, setText, setHidden } from '../dom.js';
import { formatNumber, formatValue as fmt } from '../format.js';
import { t, errorText, textOf, translateDom, loadExplainTexts } from '../i18n.js';

/** Which sections (data-topic) a state shows: the state's ui.topics. Pure. */
export const topicsFor = state => new Set(state.ui.topics);

/** The words of the explanation's values (the prose is in index.html's panel), in the page's
 * language: "intact" is the core's readout word. */
const WORDS = {
  get intact() { return t('output.broken.value.intact', null, 'intact'); },
  broken: force => t('ui.explain_broken_at', { force }),
};

/** The texts of the [data-x] spans of `state`; `lawLabel` names a sphere law (the core's choice
 * label). Pure but for the language. */
function explainValues(state, lawLabel = id => id) {
  const o = state.outputs;
  return {
    force: fmt(o.force_n, 'N'),
    omega: fmt(o.displacement_mm, 'mm'),
    'yield-share': o.yield_force_n ? `${formatNumber(100 * o.force_n / o.yield_force_n, 3)} %` : '–',
    convention: textOf(state.ui.convention),
    fy: `F_y = ${fmt(o.yield_force_n, 'N')}`,
    wy: `ω′ = ${fmt(o.yield_displacement_mm, 'mm')}`,
    residual: `ω_p = ${fmt(o.residual_displacement_mm, 'mm')}`,
    energy: fmt(o.energy_absorbed_nmm, 'N·mm'),
    fmax: fmt(o.unload_from_n, 'N'),
    height: `H = ${fmt(o.height_mm, 'mm')}`,
    'pde-rc': `r_c = ${fmt(o.pde_contact_radius_mm, 'mm')}`,
    fb: fmt(o.breaking_force_n, 'N'),
    broken: o.broken ? WORDS.broken(fmt(o.broken_at_n ?? o.breaking_force_n, 'N')) : WORDS.intact,
    sigma: fmt(o.tensile_stress_mpa, 'MPa'),
    ts: fmt(o.tablet_strength_mpa, 'MPa'),
    b: fmt(o.contact_radius_mm, 'mm'),
    law: o.law ? lawLabel(o.law) : '–',
  };
}

/** The open explanation (www/teach.js creates it at its first opening): returns { show(state),
 * loaded }, `loaded` a promise of the prose. */
export function createExplain(app) {
  const box = $('explain-box');
  const details = $('explain');
  const laws = app.schema.params.find(r => r.key === 'law')?.choices || [];
  const lawLabel = id => laws.find(c => c.id === id)?.label || id;
  // The math font's loader too waits for the explanation: nothing of it on the first load.
  const mathFont = () => import('../mathfont.js').then(m => m.loadMathFont(), () => {});
  // The prose (www/teach/explainbody.js) loads with the first opening, in the page's language,
  // and then shows the last state; a failed load says so in the panel.
  const body = $('explain-body');
  let last = null;
  let loading = null;
  // The prose's texts in another language come with it (www/i18n/<lang>.explain.json); failing,
  // the prose stays English and the panel says why.
  const load = () => (loading ||= Promise.all([import('./explainbody.js'), loadExplainTexts()]).then(([{ EXPLAIN_BODY }, textsError]) => {
    const template = document.createElement('template');
    template.innerHTML = EXPLAIN_BODY;
    translateDom(template.content);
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
    // A hidden output (hide=) reads '–' here too.
    const values = explainValues(state, lawLabel);
    for (const span of document.querySelectorAll('#explain-body [data-x]')) setText(span, values[span.dataset.x] ?? '–');
    const topics = state.ui.topics.join(' ');
    if (box.dataset.topics !== topics) box.dataset.topics = topics;
  }
  return { show, loaded };
}
