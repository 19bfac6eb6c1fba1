// High contrast (projector): the link's contrast=1 / 0, else the system's prefers-contrast.
import { $ } from '../dom.js';

/** Returns { get on(), set(on) }; the button toggles it and shows the state again. */
export function createContrast(app) {
  const button = $('contrast-button');
  let on = false;
  function set(value) {
    on = value;
    document.body.classList.toggle('contrast', on);
    button.setAttribute('aria-pressed', on ? 'true' : 'false');
    app.charts.contrast = on;
    app.keys.set('contrast', on ? '1' : null);
  }
  button.addEventListener('click', () => { set(!on); app.refresh(); });
  const fromLink = app.keys.initial.contrast;
  if (fromLink === true || (fromLink === null && window.matchMedia('(prefers-contrast: more)').matches)) set(true);
  return { get on() { return on; }, set };
}
