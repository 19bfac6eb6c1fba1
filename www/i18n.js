// The page's language: which one (the link's lang=, else the browser's preferred languages, else
// English), its catalogue (www/i18n/<lang>.json, fetched only for that language; English needs
// none), texts by id with {name} arguments, numbers with the language's decimal mark, and the
// static page's text (elements marked data-i18n in index.html, whose English is their own text).
//
// English is stated once: the Rust tables (src/i18n.rs, `english()`), the shell's own
// sentences (www/i18n/en.js, www/i18n/en-notices.js; the later panels' en-batch.js, en-stress.js,
// en-explain.js) and index.html. A language is one JSON file with every id of the
// three (tests/e2e/i18n.test.mjs and tests/i18n.rs fail on a missing one). The URL, the scripting
// API and the message API stay canonical: English ids, dot decimals.
import { EN_NOTICES } from './i18n/en-notices.js';
import { setDecimalMark, formatNumber, formatFixed } from './format.js';

/** The languages offered, by their own names. */
export const LANGUAGES = { en: 'English', de: 'Deutsch', es: 'Español', fr: 'Français' };

/** The language subtag of a BCP 47 tag Intl accepts ('de-AT' → 'de'), or null for an invalid
 * tag ('C', 'xx-???'). Pure. */
export function baseLanguage(tag) {
  if (typeof tag !== 'string' || !tag) return null;
  try {
    const [canonical] = Intl.getCanonicalLocales(tag);
    return canonical ? canonical.split('-')[0].toLowerCase() : null;
  } catch {
    return null;
  }
}

/** The page's language: `{ lang, fromLink, refused }`. `link`: the link's lang= (null when
 * absent); `preferred`: the browser's languages in order. A link's unknown or invalid tag gives
 * English and `refused` (its text, for a notice); the browser's are skipped silently. Pure. */
export function pickLanguage(link, preferred = []) {
  if (link !== null && link !== undefined) {
    const base = baseLanguage(link);
    if (base && base in LANGUAGES) return { lang: base, fromLink: true, refused: null };
    return { lang: 'en', fromLink: true, refused: String(link).slice(0, 40) };
  }
  for (const tag of preferred || []) {
    const base = baseLanguage(tag);
    if (base && base in LANGUAGES) return { lang: base, fromLink: false, refused: null };
  }
  return { lang: 'en', fromLink: false, refused: null };
}

/** The browser's preferred languages, or [] where it has none. */
export const browserLanguages = () => {
  if (typeof navigator !== 'object' || !navigator) return [];
  const list = Array.isArray(navigator.languages) && navigator.languages.length ? navigator.languages : [navigator.language];
  return list.filter(l => typeof l === 'string');
};

let current = { lang: 'en', texts: {} };
// The shell's English (www/i18n/en.js) once an English page has loaded it; {} in another language.
let shellTexts = {};

/** The decimal mark Intl writes for `lang` ('.' or ','). */
export function decimalMarkOf(lang) {
  try {
    return new Intl.NumberFormat(lang).formatToParts(1.5).find(p => p.type === 'decimal')?.value || '.';
  } catch {
    return '.';
  }
}

/** Fetches the catalogue of `lang` ({} for English: no request), the page's or that of folder
 * `dir` of www/i18n/ (the exercise player's: 'exercise/'). A failed fetch gives {} and the
 * error, so the page opens in English and says why. */
export async function loadCatalogue(lang, dir = '') {
  // The page's English shell texts are a module of their own (the player's come from its wasm).
  const english = () => (dir === '' ? loadShellEnglish() : null);
  if (lang === 'en') return { texts: {}, error: await english() };
  try {
    const r = await fetch(new URL(`./i18n/${dir}${lang}.json`, import.meta.url));
    if (!r.ok) throw new Error(`HTTP ${r.status}`);
    return { texts: await r.json(), error: null };
  } catch (e) {
    // The page falls back to English: it needs the shell's English after all.
    await english();
    return { texts: {}, error: errorText(e) };
  }
}

/** The shell's English sentences (www/i18n/en.js): t()'s fallback, loaded by an English page
 * only (another language's catalogue has every id; tests/e2e/i18n.test.mjs checks it).
 * Returns an error message, or null. */
async function loadShellEnglish() {
  try {
    shellTexts = (await import('./i18n/en.js')).EN;
    return null;
  } catch (e) {
    return errorText(e);
  }
}

/** Adds the later panels' texts in the page's language (www/i18n/<lang>.explain.json: the
 * explanation's prose, the stress map's and the batch panel's sentences), fetched when the first
 * of them opens, once, not with the page's catalogue. A failed fetch leaves those texts English,
 * gives the error and is tried again by the next panel. */
let explainTexts = null;
export function loadExplainTexts() {
  if (current.lang === 'en') return Promise.resolve(null);
  const lang = current.lang;
  explainTexts ||= fetch(new URL(`./i18n/${lang}.explain.json`, import.meta.url))
    .then(r => {
      if (!r.ok) throw new Error(`HTTP ${r.status}`);
      return r.json();
    })
    .then(texts => {
      if (current.lang === lang) current = { ...current, texts: { ...current.texts, ...texts } };
      return null;
    }, e => {
      explainTexts = null;
      return errorText(e);
    });
  return explainTexts;
}

/** Makes `lang` with `texts` the page's language: numbers, the document's lang attribute. */
export function setLanguage(lang, texts) {
  current = { lang, texts: texts || {} };
  explainTexts = null;
  setDecimalMark(lang === 'en' ? '.' : decimalMarkOf(lang));
  if (typeof document === 'object') {
    document.documentElement.lang = lang;
    // Texts CSS shows (teach.css: a control that does not apply to the shape, or to the test).
    document.documentElement.style.setProperty('--not-applicable', JSON.stringify(` · ${t('ui.not_applicable')}`));
    document.documentElement.style.setProperty('--not-applicable-test', JSON.stringify(` · ${t('ui.not_applicable_test')}`));
  }
}

export const language = () => current.lang;
/** The loaded catalogue (the core's handles get it too: lab.setCatalogue). */
export const catalogue = () => current.texts;

/** An argument as the sentence shows it, by the core's number rule (www/format.js) as its
 * English (src/text.rs Arg::english): numbers to 4 significant digits; a number the user gave
 * ({ typed, unit }) as given, to 6. Pure but for the mark. */
export function formatArg(a) {
  if (typeof a === 'number') return formatNumber(a, 4);
  const withUnit = (n, unit) => (unit ? `${n} ${unit}` : n);
  if (a && typeof a === 'object' && Number.isFinite(a.typed)) return withUnit(formatNumber(a.typed, 6), a.unit);
  if (a && typeof a === 'object' && Number.isFinite(a.number)) {
    if (Number.isInteger(a.decimals)) return formatFixed(a.number, a.decimals);
    return withUnit(formatNumber(a.number, 4), a.unit);
  }
  return a === null || a === undefined ? '' : String(a);
}

/** Fills {name} in `template` from `args` (an object or [[name, value]] pairs). Pure. */
export function fill(template, args) {
  const map = Array.isArray(args) ? Object.fromEntries(args) : (args || {});
  return template.replace(/\{([A-Za-z0-9_]+)\}/g, (m, name) => (name in map ? formatArg(map[name]) : m));
}

/** The text of `id` in the page's language, its {name}s filled from `args`; `english` (or the
 * shell's English, or the id) where the catalogue has none. */
export function t(id, args, english) {
  const template = current.texts[id] ?? shellTexts[id] ?? english ?? id;
  return args ? fill(template, args) : template;
}

/** What a caught value says in a message's {error}: an Error's message, or the value as text; a
 * value with no text (a falsy throw) says so, rather than leave the message a bare "()". */
export const errorText = e => (e && e.message) || String(e ?? '') || t('ui.error_no_details');

/** A notice of the shell's own, like the core's: `{ key, code, args, message }`, the message in
 * English (the scripting API's) from the template `notice.<code>` of www/i18n/en.js. */
export const shellNotice = (key, code, args) => ({ key, code, args, message: fill(EN_NOTICES[`notice.${code}`], args) });

/** A notice from the core ({ code, args, message }) in the page's language. */
export const noticeText = n => (n.code ? t(`notice.${n.code}`, n.args, n.message) : n.message);
/** A text the state gives ({ template, args }: the template already in the page's language,
 * state.ui and state.outputs.warnings), its numbers in the page's format. Pure but for the mark. */
export const textOf = m => (m ? fill(m.template, m.args) : '');

/** An element's English as a template: its text, each child element a {1}, {2}, … Pure. */
function templateOf(element) {
  let n = 0;
  return [...element.childNodes].map(c => (c.nodeType === 1 ? `{${++n}}` : c.textContent)).join('').replace(/\s+/g, ' ').trim();
}

// Rebuilds an element's content from a template: text between the {n}s, and its own child
// elements (moved, so their ids and data-x spans stay) in the template's order. Never HTML.
function applyTemplate(element, template) {
  const children = [...element.children];
  const parts = template.split(/\{(\d+)\}/);
  const nodes = parts.map((p, i) => (i % 2 ? children[Number(p) - 1] : document.createTextNode(p))).filter(Boolean);
  element.replaceChildren(...nodes);
}

const ATTRS = ['title', 'aria-label'];

// The static page's English as it was before translateDom (so it can still be listed).
let domEnglishCache = null;

/** The static page's English: { id: template } of its data-i18n elements and attributes. */
function domEnglish(root = document) {
  if (domEnglishCache && root === document) return domEnglishCache;
  const out = {};
  for (const e of root.querySelectorAll('[data-i18n]')) out[e.dataset.i18n] = templateOf(e);
  for (const a of ATTRS) {
    for (const e of root.querySelectorAll(`[data-i18n-${a}]`)) out[e.getAttribute(`data-i18n-${a}`)] = e.getAttribute(a);
  }
  return out;
}

/** Puts the static page into the page's language (nothing to do in English), or a part whose
 * words are not in its markup (the explanation's structure) into the page's language with
 * `english` ({ id: template }) where the catalogue has no text. */
export function translateDom(root = document, english = null) {
  if (current.lang === 'en' && !english) return;
  if (root === document && !domEnglishCache) domEnglishCache = domEnglish();
  for (const e of root.querySelectorAll('[data-i18n]')) {
    const text = current.texts[e.dataset.i18n] ?? english?.[e.dataset.i18n];
    if (typeof text === 'string') applyTemplate(e, text);
  }
  for (const a of ATTRS) {
    for (const e of root.querySelectorAll(`[data-i18n-${a}]`)) {
      const text = current.texts[e.getAttribute(`data-i18n-${a}`)];
      if (typeof text === 'string') e.setAttribute(a, text);
    }
  }
}

/** The shell's English: its sentences, the static page and the explanation's prose, a promise
 * of { id: template } (the core's are src/i18n.rs `english()`, checked against each language
 * natively by tests/i18n.rs). */
export async function shellEnglish() {
  const [{ EN_EXPLAIN }, { EN }] = await Promise.all([import('./i18n/en-explain.js'), import('./i18n/en.js')]);
  return { ...EN, ...domEnglish(), ...EN_EXPLAIN };
}

/** A typed number as the core reads it: the language's decimal comma becomes a dot ('1,5' →
 * '1.5'); a dot is accepted too; anything else passes unchanged (the core says what it kept).
 * Pure. */
export function canonicalNumber(text, mark = decimalMarkOf(current.lang)) {
  const s = String(text).trim();
  if (mark === ',' && /^[+-]?(\d+,\d*|,\d+)([eE][+-]?\d+)?$/.test(s)) return s.replace(',', '.');
  return s;
}
