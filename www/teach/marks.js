// Marks on the readouts: a validity flag beside each readout a core warning concerns, the energy
// line of the hysteresis loop, and the spoken state (an aria-live sentence, after changes settle).
import { $, el, setText, setProp } from '../dom.js';
import { formatValue as fmt } from '../format.js';
import { textOf } from '../i18n.js';

// The readout cells the state's warnings concern, as shown (hidden readouts get no flag).
function flaggedCells(state) {
  const cells = new Map();
  for (const w of state.outputs.warnings) {
    for (const key of w.concerns) {
      const dd = $(`out-${key}`);
      if (dd && !dd.hidden && !cells.has(dd)) cells.set(dd, w);
    }
  }
  return cells;
}

// Rebuilt only when the flags shown are not the ones wanted (a readout's new text drops its
// flag, so a flagged readout is re-flagged whenever its value changes).
export function flagReadouts(state) {
  const want = flaggedCells(state);
  const shown = new Set([...document.querySelectorAll('#readouts dd.flagged')].filter(dd => dd.querySelector('.flag')));
  if (shown.size === want.size && [...want.keys()].every(dd => shown.has(dd))) return;
  for (const dd of document.querySelectorAll('#readouts dd.flagged')) {
    dd.classList.remove('flagged');
    dd.querySelector('.flag')?.remove();
  }
  for (const [dd, w] of want) {
    dd.classList.add('flagged');
    dd.append(el('span', { class: 'flag', title: textOf(w) }, w.page_flag));
  }
}

export function showEnergyLine(state) {
  const line = $('energy-line');
  // Where the unloading law applies, the state says the loop's energy (state.ui.energy_line).
  const energy = state.ui.energy_line;
  if (energy) {
    setText(line, textOf(energy));
    line.dataset.value = String(state.outputs.energy_absorbed_nmm);
    setProp(line, 'hidden', false);
  } else {
    setProp(line, 'hidden', true);
  }
}

/** The sentence the live region says: the core's parts (state.spoken), numbers formatted
 * here. Pure. */
export function spokenState(state) {
  const o = state.outputs;
  // A number as its readout reads it (float noise is 0 there, src/views/readable.rs).
  const shown = new Map(state.readouts?.map(r => [r.key, r.value]));
  return state.spoken.map(p => (p.text ?? `${p.phrase} ${fmt(shown.get(p.key) ?? o[p.key], p.unit)}`)).join(', ') + '.';
}

/** Returns speak(state): says the state 700 ms after the last change. */
export function createSpeaker() {
  const live = $('live');
  let timer = 0;
  return state => {
    clearTimeout(timer);
    timer = setTimeout(() => { live.textContent = spokenState(state); }, 700);
  };
}
