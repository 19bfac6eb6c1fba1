// Compare: pin the current curve (or a link's pin=<query>); it is drawn dotted on every chart.
import { $ } from '../dom.js';
import { COLOR } from '../palette.js';
import { t, noticeText, textOf } from '../i18n.js';

/** What the pinned curve of `state` is called: its preset or custom material (the state's
 * ui.pin) and its law (ui.law). Pure but for the language. */
export const pinLabel = state => t('ui.pin_label', { what: textOf(state.ui.pin), law: textOf(state.ui.law) });

/** Returns { pin(query), unpin(render = true), overlays() }; `contrast.on` picks the colour. */
export function createPin(app, contrast) {
  let pinned = null; // { query, curves, label }
  // The links the page offers (none where it hides values: app.guard.links_off) carry the pin.
  const inLink = query => { if (!app.guard.links_off) app.keys.set('pin', query); };
  function pin(query) {
    unpin(false);
    if (!query) return;
    // Only its curves are kept: the handle is freed at once.
    const plab = app.newLab(query);
    const s = plab.state();
    const curves = plab.curves();
    plab.free();
    const label = pinLabel(s);
    pinned = { query: s.query, curves, label };
    inLink(s.query);
    // A pin link with bad values says what was used, like the page's own link.
    $('pin-label').textContent = s.notices.length
      ? t('ui.pin_adjusted', { label, notices: s.notices.map(noticeText).join('; ') })
      : t('ui.pin_dotted', { label });
    $('unpin-button').hidden = false;
  }
  function unpin(render = true) {
    pinned = null;
    app.keys.set('pin', null);
    $('pin-label').textContent = '';
    $('unpin-button').hidden = true;
    if (render) app.refresh();
  }
  // The current curves, as they are: the state's own (its query may lack what the link hides).
  function pinCurrent() {
    unpin(false);
    const s = app.getState();
    const label = pinLabel(s);
    pinned = { query: s.query, curves: app.getCurves(), label };
    inLink(s.query);
    $('pin-label').textContent = t('ui.pin_dotted', { label });
    $('unpin-button').hidden = false;
  }
  $('pin-button').addEventListener('click', () => { pinCurrent(); app.refresh(); });
  $('unpin-button').addEventListener('click', () => { unpin(); $('pin-button').focus(); });
  app.addOverlays((state, curves) => {
    if (!pinned) return [];
    const c = pinned.curves;
    return [{
      key: `pin:${pinned.query}`, label: pinned.label, color: contrast.on ? COLOR.pinnedHc : COLOR.pinned, dash: [2, 3], width: 2,
      force_n: c.force_n, ys: curves.charts.map(chart => c[chart.overlay]),
    }];
  });
  return { pin, unpin };
}
