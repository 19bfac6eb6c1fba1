// The Embed dialog as a link builder: the panels shown (show=), the keys locked (lock=), the
// frame's size; a live preview, the iframe snippet and the link, each with a Copy button.
import { $, el } from './dom.js';
import { PANELS, CHARTS, DEFAULT_PANELS, showList, embedPanels } from './panels.js';
import { t, LANGUAGES } from './i18n.js';
import { resolveLock } from './lock.js';
import { formatValue } from './format.js';

const PREVIEW_DELAY_MS = 400;
const DEFAULT_SIZE = { width: 800, height: 600 };
const SIZE_LIMITS = { width: [200, 4000], height: [150, 4000] };

/** The embed link: the page at `base` with the state's `query`, embed=1, origin=, show=, lock=,
 * hide= and lang= (each only when given: `origin` null lets any parent script it, `show` null keeps the
 * default panels, an empty `lock` locks nothing, `hide` the link's hide= as opened, no `lang` lets
 * the reader's browser choose). Pure. */
export function embedLink(base, query, { origin = null, show = null, lock = [], hide = null, lang = null, screen = null } = {}) {
  let link = `${base}?${query}&embed=1`;
  // The task screen (www/screens.js): in a frame it shows only what that screen shows.
  if (screen) link += `&screen=${encodeURIComponent(screen)}`;
  if (lang) link += `&lang=${encodeURIComponent(lang)}`;
  if (origin) link += `&origin=${origin.map(encodeURIComponent).join(',')}`;
  if (show) link += `&show=${show.map(encodeURIComponent).join(',')}`;
  if (lock.length) link += `&lock=${lock.map(encodeURIComponent).join(',')}`;
  if (hide?.length) link += `&hide=${hide.map(encodeURIComponent).join(',')}`;
  return link;
}

/** The screen= an embed link needs: none where the state opens on that screen anyway. Pure. */
export const screenKey = (screen, state) => (screen && screen !== state.ui.screens.home ? screen : null);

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

/** What the builder says about Play in the link it builds: nothing when Play is not shown or
 * the force is not locked; else the page's rule (state.ui.play.locked_max_force_n, www/teach/play.js):
 * a crush to the locked force and back, or Play off at a locked force of 0.
 * `{ id, args } | null`. Pure. */
export function playNote(show, lock, play) {
  if (!embedPanels({ show, explain: false }).shown.includes('play') || !lock.forceLocked) return null;
  const fmax = play.locked_max_force_n;
  return fmax == null ? { id: 'ui.builder_play_off', args: {} } : { id: 'ui.builder_play_locked', args: { fmax } };
}

// The preview measures the content in the author's browser; the other engines lay the same
// content out taller (their fonts): show=play,charts at 800 px wide is 736 px in Chromium, 752 in
// Firefox ESR, 754 in WebKitGTK (tests/e2e/engines.test.mjs). The builder asks 4 % more.
const ENGINE_MARGIN = 1.04;

/** The frame height the content needs, in whole tens of px with the other engines' margin, when
 * the frame is less (it would scroll somewhere), else null. Pure. */
export function neededHeight(contentPx, framePx) {
  if (!(contentPx > 0)) return null;
  const need = Math.min(SIZE_LIMITS.height[1], Math.ceil(contentPx * ENGINE_MARGIN / 10) * 10);
  return need > framePx ? need : null;
}

/** The content height the preview's lab reports (www/autoheight.js: lti.frameResize, a JSON
 * string), or null for any other message. Pure. */
export function frameResizeHeight(data) {
  try {
    const m = typeof data === 'string' ? JSON.parse(data) : data;
    return m && m.subject === 'lti.frameResize' && Number.isFinite(m.height) ? m.height : null;
  } catch {
    return null;
  }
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
  // A chart alone by its caption, as the page shows it (the chart tables' text, in its language).
  const caption = p => document.getElementById(p)?.closest('figure')?.querySelector('figcaption')?.textContent.trim();
  const label = p => (CHARTS.includes(p) ? t('ui.panel.one_chart', { caption: caption(p) || p }) : t(`ui.panel.${p}`));
  for (const p of PANELS) $('builder-panels').append(checkbox('panel', p, `${label(p)} (${p})`, shown.includes(p)));
  // The language: the page's when its link or menu chose one, else the reader's browser's.
  const select = $('embed-lang');
  select.append(el('option', { value: '' }, t('ui.builder_lang_page')));
  for (const [code, name] of Object.entries(LANGUAGES)) select.append(el('option', { value: code, lang: code }, `${name} (${code})`));
  select.value = app.keys.get('lang') ?? '';
  const groups = new Set(app.schema.groups.filter(g => g.controls).map(g => g.id));
  const locked = new Set(initial.lock || []);
  const hidden = new Set(initial.hide || []);
  const settings = app.schema.params.filter(s => groups.has(s.group));
  for (const spec of settings) {
    $('builder-locks').append(checkbox('lock', spec.key, `${spec.label} (${spec.key})`, locked.has(spec.key)));
  }
  // What hide= may name (src/views/hide.rs): the settings, then the readouts by their API keys.
  const readouts = app.schema.outputs.filter(o => o.section === 'readouts' || o.section === 'coefficients');
  for (const { key, label } of [...settings, ...readouts.map(o => ({ key: o.key, label: o.label_sphere }))]) {
    $('builder-hides').append(checkbox('hide', key, `${label} (${key})`, hidden.has(key)));
  }
  $('builder-hides').append(el('p', { class: 'builder-hides-note', id: 'builder-hides-note', role: 'status', hidden: '' }));
}

/** What the preview's lab hides, by the labels it shows them with: the names hide= gave and
 * what hides with them (one number said twice, src/views/hide.rs), as the student will find it. */
function previewHides(frame) {
  let doc;
  try { doc = frame.contentDocument; } catch { return null; }
  if (!doc?.body || doc.body.dataset.ready !== '1') return null;
  const settings = [...doc.querySelectorAll('.param.value-hidden > label')].map(l => l.textContent.trim());
  const readouts = [...doc.querySelectorAll('dd.value-hidden')].map(dd => dd.previousElementSibling?.textContent.trim()).filter(Boolean);
  return [...settings, ...readouts];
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
  if (frame.getAttribute('src') !== link) {
    // The new link's lab reports its own height (attachBuilder).
    delete frame.dataset.contentHeight;
    frame.setAttribute('src', link);
  }
}

// The builder's notes under the size: what Play does with the chosen locks, and the height the
// content needs when it does not fit the frame (measured in the preview), with a button to use it.
function buildNotes() {
  const notes = el('div', { class: 'builder-notes', id: 'builder-notes' });
  const play = el('p', { id: 'builder-play-note', role: 'status', hidden: '' });
  const height = el('p', { id: 'builder-height-note', role: 'status', hidden: '' });
  const text = el('span', { id: 'builder-height-text' });
  const use = el('button', { type: 'button', id: 'builder-use-height' });
  height.append(text, ' ', use);
  notes.append(play, height);
  document.querySelector('#embed-dialog .builder-size').after(notes);
}

function say(node, text) {
  node.hidden = !text;
  if (node.firstChild?.nodeType === 1) node.firstChild.textContent = text || '';
  else node.textContent = text || '';
}

/** Wires the Embed button and its dialog; `getQuery()` gives the state's query. */
export function attachBuilder(app, getQuery) {
  const dialog = $('embed-dialog');
  buildChoices(app);
  buildNotes();
  const screenSelect = $('embed-screen');
  for (const s of app.schema.screens) screenSelect.append(el('option', { value: s.id }, s.title));
  screenSelect.addEventListener('change', () => { screenSelect.dataset.chosen = '1'; });
  let timer = null;
  let built = null;
  // The content height of the preview's lab at the built link (null until it reports one).
  let content = null;
  const showHeight = () => {
    const need = built && content && content.link === built.link ? neededHeight(content.height, built.height) : null;
    say($('builder-height-note'), need ? t('ui.builder_needs_height', { height: need, frame: built.height }) : '');
    $('builder-use-height').textContent = need ? t('ui.builder_use_height', { height: need }) : '';
    $('builder-use-height').dataset.height = need ?? '';
  };
  window.addEventListener('message', e => {
    const frame = $('embed-preview');
    const h = frameResizeHeight(e.data);
    if (!frame || e.source !== frame.contentWindow || h === null || !built) return;
    content = { link: frame.getAttribute('src'), height: h };
    frame.dataset.contentHeight = String(h);
    showHeight();
    // The preview's lab has started (it reports its height once ready): what it hides.
    const hides = previewHides(frame);
    if (hides) say($('builder-hides-note'), hides.length ? t('ui.builder_hides_note', { names: hides.join(', ') }) : '');
  });
  $('builder-use-height').addEventListener('click', e => {
    const h = Number(e.currentTarget.dataset.height);
    if (!(h > 0)) return;
    $('embed-height').value = String(h);
    update();
    $('embed-height').focus();
  });
  const update = () => {
    const width = frameSize($('embed-width').value, 'width');
    const height = frameSize($('embed-height').value, 'height');
    // The origins allowed to script this page (origin=) stay allowed in the frame.
    const link = embedLink(pageBase(location.href), getQuery(),
      { origin: app.keys.initial.origin, show: showList(checked('panel')), lock: checked('lock'), hide: checked('hide'), lang: $('embed-lang').value || null, screen: screenKey($('embed-screen').value, app.getState()) });
    built = { link, width, height };
    const note = playNote(showList(checked('panel')), resolveLock(checked('lock'), app.schema.params), app.getState().ui.play);
    say($('builder-play-note'), note && t(note.id, { ...note.args, ...(note.args.fmax ? { fmax: formatValue(note.args.fmax, 'N') } : {}) }));
    showHeight();
    $('embed-link').value = link;
    $('embed-snippet').value = embedSnippet(link, { width, height });
    clearTimeout(timer);
    timer = setTimeout(() => { if (dialog.open) showPreview(built); }, PREVIEW_DELAY_MS);
  };
  dialog.addEventListener('input', e => { if (e.target.matches('input:not([readonly]), select')) update(); });
  $('embed-button').addEventListener('click', () => {
    $('embed-status').textContent = '';
    // The screen the author is on, unless they chose another.
    if (!$('embed-screen').dataset.chosen) $('embed-screen').value = app.screens?.current ?? '';
    update();
    dialog.showModal();
  });
  // A closed dialog runs no lab in its preview.
  dialog.addEventListener('close', () => { clearTimeout(timer); $('embed-preview')?.setAttribute('src', 'about:blank'); });
  $('embed-close').addEventListener('click', () => dialog.close());
  $('embed-copy').addEventListener('click', () => copy($('embed-snippet').value, $('embed-snippet'), t('ui.snippet_copied')));
  $('embed-link-copy').addEventListener('click', () => copy($('embed-link').value, $('embed-link'), t('ui.link_copied')));
}
