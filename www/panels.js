// The panels of embed mode (link key show=, read by www/shellkeys.js): which of the page's panels
// an embedded page shows. The 3D view and the force control are always shown. A control group
// (material, model, view) shows its essential controls, as in the default embed mode. Pure but
// for applyPanels: tests/unit/panels.test.mjs.
import { shellNotice } from './i18n.js';

/** The panels show= may name, in the order the link builder offers them: `charts` is the three
 * charts, `chart-<id>` one of them alone (the id of its plot's element in index.html), for a small
 * frame (issue 32: an 800 × 600 frame fits Play and one chart). */
export const CHARTS = ['chart-displacement', 'chart-radius', 'chart-height'];
export const PANELS = ['play', 'compare', 'export', 'explain', 'stress', 'material', 'model', 'view', 'readouts', 'charts', ...CHARTS];
/** What embed mode shows without show= (explain only with explain=1). */
export const DEFAULT_PANELS = ['material', 'model', 'view', 'readouts', 'charts'];

/** The panels an embedded page shows, from the link's `{ show, explain }` (ShellKeys.initial):
 * `{ shown, unknown, explicit }`; `explicit` when the link has show=. */
export function embedPanels({ show, explain }) {
  const list = show ?? DEFAULT_PANELS;
  const shown = PANELS.filter(p => list.includes(p) || (p === 'explain' && explain));
  const unknown = show ? [...new Set(show.filter(n => !PANELS.includes(n)))] : [];
  return { shown, unknown, explicit: show !== null && show !== undefined };
}

/** The notices of the names show= does not know. */
export const panelNotices = unknown => unknown.map(name => shellNotice('show', 'show_unknown', { name, panels: PANELS.join(', ') }));

/** The show= list for a set of checked panels: null when it is the default (no key needed). */
export function showList(checked) {
  const list = PANELS.filter(p => checked.includes(p));
  const same = list.length === DEFAULT_PANELS.length && DEFAULT_PANELS.every(p => list.includes(p));
  return same ? null : list;
}

/** Marks the body with the panels shown (CSS: body.embed[data-show~=…], end of teach.css);
 * without show= the body gets no mark and the default embed layout applies. */
export function applyPanels(body, initial) {
  const { shown, explicit } = embedPanels(initial);
  if (!explicit) return;
  body.dataset.show = shown.join(' ');
  // Which charts: all with `charts`, else those named alone (teach.css hides the others).
  const charts = shown.includes('charts') ? CHARTS : CHARTS.filter(c => shown.includes(c));
  if (charts.length) body.dataset.charts = charts.join(' ');
}
