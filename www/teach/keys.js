// Keyboard help and the page's global keys (not in text fields, not while a dialog is open).
import { $ } from '../dom.js';

/** Whether a key event's target takes typed text (the global keys leave it alone). */
function isTyping(t) {
  return t instanceof HTMLElement && (t.isContentEditable || t.tagName === 'TEXTAREA' || t.tagName === 'SELECT'
    || (t.tagName === 'INPUT' && !['range', 'checkbox', 'button'].includes(t.type)));
}

/** The force after nudging `F` by `frac` of the range [0, max]. Pure. */
export const nudgedForce = (F, max, frac) => Number(Math.max(0, Math.min(max, F + frac * max)).toPrecision(6));

export function attachKeys(app, play) {
  const help = $('help-dialog');
  const openHelp = () => { if (!help.open) help.showModal(); };
  $('help-button').addEventListener('click', openHelp);
  $('help-close').addEventListener('click', () => help.close());
  const nudge = frac => {
    const s = app.getState();
    app.apply({ F: nudgedForce(s.params.F, s.outputs.force_max_n, frac) });
  };
  const keys = {
    '?': openHelp,
    ']': () => nudge(0.01), '[': () => nudge(-0.01), '}': () => nudge(0.1), '{': () => nudge(-0.1),
    p: play.play, '.': () => play.step(1), ',': () => play.step(-1),
  };
  document.addEventListener('keydown', e => {
    if (e.ctrlKey || e.metaKey || e.altKey || e.defaultPrevented) return;
    if (isTyping(e.target) || document.querySelector('dialog[open]')) return;
    const f = keys[e.key];
    if (!f) return;
    e.preventDefault();
    f();
  });
}
