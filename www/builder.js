// The Embed dialog as a link builder: the panels shown (show=), the keys locked (lock=), the
// frame's size; a live preview, the iframe snippet and the link, each with a Copy button.
import { $, el } from './dom.js';
import { PANELS, DEFAULT_PANELS, showList } from './panels.js';
import { t, LANGUAGES } from './i18n.js';

const PREVIEW_DELAY_MS = 400;
const DEFAULT_SIZE = { width: 800, height: 600 };
const SIZE_LIMITS = { width: [200, 4000], height: [150, 4000] };

/** The embed link: the page at `base` with the state's `query`, embed=1, origin=, show=, lock=
 * and lang= (each only when given: `origin` null lets any parent script it, `show` null keeps the
 * default panels, an empty `lock` locks nothing, no `lang` lets the reader's browser choose).
 * Pure. */
export function embedLink(base, query, { origin = null, show = null, lock = [], lang = null } = {}) {
  let link = `${base}?${query}&embed=1`;
  if (lang) link += `&lang=${encodeURIComponent(lang)}`;
  if (origin) link += `&origin=${origin.map(encodeURIComponent).join(',')}`;
  if (show) link += `&show=${show.map(encodeURIComponent).join(',')}`;
  if (lock.length) link += `&lock=${lock.map(encodeURIComponent).join(',')}`;
  return link;
}

/** The page's address without its query and fragment: also right for a file:// page, whose
 * location.origin is "null". Pure. */
export const pageBase = href => href.split(/[?#]/)[0];

const attr = s => String(s).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** The iframe snippet for `src` (attribute values escaped). Pure. */
export function embedSnippet(src, { width, height } = DEFAULT_SIZE) {
  return `<iframe src="${attr(src)}" width="${attr(width)}" height="${attr(height)}" style="border:0;max-width:100%" title="Tablet Crushing Lab" allow="fullscreen" allowfullscreen loading="lazy"></iframe>`;
}

/** A typed size: a whole number within the limits, or the default. Pure. */
export function frameSize(text, which) {
  const v = Math.round(Number(text));
  const [lo, hi] = SIZE_LIMITS[which];
  return Number.isFinite(v) && String(text).trim() !== '' ? Math.min(hi, Math.max(lo, v)) : DEFAULT_SIZE[which];
}

function checkbox(name, value, text, checked) {
  const id = `builder-${name}-${value}`;
  const box = el('input', { type: 'checkbox', id, name, value });
  box.checked = checked;
  const label = el('label', { for: id }, text);
  const choice = el('span', { class: 'builder-choice' });
  choice.append(box, label);
  return choice;
}

/** Fills the dialog's checkboxes from the page's link and the parameter rows that have controls. */
function buildChoices(app) {
  const { initial } = app.keys;
  const shown = initial.show ?? DEFAULT_PANELS;
  for (const p of PANELS) $('builder-panels').append(checkbox('panel', p, `${t(`ui.panel.${p}`)} (${p})`, shown.includes(p)));
  // The language: the page's when its link or menu chose one, else the reader's browser's.
  const select = $('embed-lang');
  select.append(el('option', { value: '' }, t('ui.builder_lang_page')));
  for (const [code, name] of Object.entries(LANGUAGES)) select.append(el('option', { value: code, lang: code }, `${name} (${code})`));
  select.value = app.keys.get('lang') ?? '';
  const groups = new Set(app.schema.groups.filter(g => g.controls).map(g => g.id));
  const locked = new Set(initial.lock || []);
  for (const spec of app.schema.params.filter(s => groups.has(s.group))) {
    $('builder-locks').append(checkbox('lock', spec.key, `${spec.label} (${spec.key})`, locked.has(spec.key)));
  }
}

const checked = name => [...document.querySelectorAll(`#embed-dialog input[name="${name}"]:checked`)].map(b => b.value);

async function copy(text, field, done) {
  try {
    await navigator.clipboard.writeText(text);
    $('embed-status').textContent = done;
  } catch {
    field.select();
    $('embed-status').textContent = t('ui.press_ctrl_c');
  }
}

/** The preview: the link in an iframe of the chosen size, scaled down to the dialog's box. */
function showPreview({ link, width, height }) {
  const box = $('embed-preview-box');
  // Made on first use: the page holds no iframe until the builder previews a link.
  const frame = $('embed-preview') || box.appendChild(el('iframe', { id: 'embed-preview', title: t('ui.preview_title'), allow: 'fullscreen' }));
  const scale = Math.min(1, (box.clientWidth || 360) / width);
  Object.assign(frame.style, { width: `${width}px`, height: `${height}px`, transform: `scale(${scale})` });
  box.style.height = `${Math.ceil(height * scale)}px`;
  if (frame.getAttribute('src') !== link) frame.setAttribute('src', link);
}

/** Wires the Embed button and its dialog; `getQuery()` gives the state's query. */
export function attachBuilder(app, getQuery) {
  const dialog = $('embed-dialog');
  buildChoices(app);
  let timer = null;
  let built = null;
  const update = () => {
    const width = frameSize($('embed-width').value, 'width');
    const height = frameSize($('embed-height').value, 'height');
    // The origins allowed to script this page (origin=) stay allowed in the frame.
    const link = embedLink(pageBase(location.href), getQuery(),
      { origin: app.keys.initial.origin, show: showList(checked('panel')), lock: checked('lock'), lang: $('embed-lang').value || null });
    built = { link, width, height };
    $('embed-link').value = link;
    $('embed-snippet').value = embedSnippet(link, { width, height });
    clearTimeout(timer);
    timer = setTimeout(() => { if (dialog.open) showPreview(built); }, PREVIEW_DELAY_MS);
  };
  dialog.addEventListener('input', e => { if (e.target.matches('input:not([readonly]), select')) update(); });
  $('embed-button').addEventListener('click', () => {
    $('embed-status').textContent = '';
    update();
    dialog.showModal();
  });
  // A closed dialog runs no lab in its preview.
  dialog.addEventListener('close', () => { clearTimeout(timer); $('embed-preview')?.setAttribute('src', 'about:blank'); });
  $('embed-close').addEventListener('click', () => dialog.close());
  $('embed-copy').addEventListener('click', () => copy($('embed-snippet').value, $('embed-snippet'), t('ui.snippet_copied')));
  $('embed-link-copy').addEventListener('click', () => copy($('embed-link').value, $('embed-link'), t('ui.link_copied')));
}
