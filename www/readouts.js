// The readouts: a <dl> of outputs, one of PDE coefficients, the yield convention and the core's
// warnings. Rows from the readout tables (www/tables.js); values from state.outputs.
import { $, setText } from './dom.js';
import { formatNumber } from './format.js';
import { READOUTS, COEFFICIENTS } from './tables.js';

function buildDl(dl, rows, prefix) {
  const cells = new Map();
  for (const { key, label, essential } of rows) {
    const dt = document.createElement('dt');
    dt.textContent = label;
    const dd = document.createElement('dd');
    // Embed mode keeps the essential rows (the rest stay in the full page).
    if (essential) dt.className = dd.className = 'essential';
    dd.id = `${prefix}-${key}`;
    dd.dataset.key = key;
    dl.append(dt, dd);
    cells.set(key, { dt, dd });
  }
  return cells;
}

/** A readout's text: the number with its unit, a text value as it is, '–' for none. Pure. */
export const readoutText = (value, unit) =>
  typeof value === 'number' ? `${formatNumber(value)}${unit ? ' ' + unit : ''}` : (value ?? '–');

function showValue(cell, value, unit) {
  setText(cell.dd, readoutText(value, unit));
  const na = value === null || value === undefined;
  const data = na ? '' : String(value);
  if (cell.dd.dataset.value !== data) cell.dd.dataset.value = data;
  if (cell.dt.hidden !== na) cell.dt.hidden = na;
  if (cell.dd.hidden !== na) cell.dd.hidden = na;
}

function showWarnings(list, warnings) {
  const key = JSON.stringify(warnings);
  if (list.dataset.key === key) return;
  list.dataset.key = key;
  list.replaceChildren();
  for (const w of warnings) {
    const li = document.createElement('li');
    li.textContent = w.message;
    li.dataset.id = w.id;
    list.append(li);
  }
}

/** Builds the readout lists; returns `show(state)`. */
export function createReadouts() {
  const readoutCells = buildDl($('readouts'), READOUTS, 'out');
  const coefficientCells = buildDl($('coefficients'), COEFFICIENTS, 'coef');
  return function show(state) {
    const o = state.outputs;
    for (const { key, unit, labels, only } of READOUTS) {
      const cell = readoutCells.get(key);
      if (labels) setText(cell.dt, labels[o.shape] ?? labels.cylinder);
      showValue(cell, only && only !== o.shape ? null : o[key], unit);
    }
    for (const { key, unit } of COEFFICIENTS) showValue(coefficientCells.get(key), o.coefficients[key], unit);
    setText($('convention'), o.shape === 'sphere' ? `Yield point: ${o.convention_description}` : 'Cylinder: Ahmat law, Eq. 1 (linear, no yield).');
    showWarnings($('warnings'), o.warnings);
    if ($('app').dataset.regime !== o.regime) $('app').dataset.regime = o.regime;
  };
}
