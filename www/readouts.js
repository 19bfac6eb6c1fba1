// The readouts: a <dl> of outputs, one of PDE coefficients, the yield convention and the core's
// warnings. The rows are the Rust output table's (Lab.schema().outputs, sections `readouts` and
// `coefficients`: unit, digits, embed flag); each state brings its readouts (state.readouts: the
// label for its shape, the value), so nothing about an output is restated here.
import { $, setText } from './dom.js';
import { formatNumber } from './format.js';
import { t, warningText } from './i18n.js';

function buildDl(dl, rows, prefix) {
  const cells = new Map();
  for (const row of rows) {
    const { key, label_sphere: label, essential } = row;
    const dt = document.createElement('dt');
    dt.textContent = label;
    const dd = document.createElement('dd');
    // Embed mode keeps the essential rows (the rest stay in the full page).
    if (essential) dt.className = dd.className = 'essential';
    dd.id = `${prefix}-${key}`;
    dd.dataset.key = key;
    dl.append(dt, dd);
    cells.set(key, { dt, dd, row });
  }
  return cells;
}

/** A readout's text: a number with its row's unit and digits, a text value as it reads, '–'
 * for none. Pure. */
export const readoutText = (r, row) =>
  typeof r.value === 'number' ? `${formatNumber(r.value, row.digits)}${row.unit ? ' ' + row.unit : ''}` : (r.text ?? r.value ?? '–');

function showValue(cell, r) {
  const na = !r || r.value === null || r.value === undefined;
  if (!na) {
    setText(cell.dt, r.label);
    setText(cell.dd, readoutText(r, cell.row));
  }
  const data = na ? '' : String(r.value);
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
    li.textContent = warningText(w);
    li.dataset.id = w.id;
    list.append(li);
  }
}

/** The line under the readouts: which law gives these numbers (a sphere law: its yield point).
 * Pure but for the page's language. */
function modelLine(o) {
  if (o.breaking_force_n !== null && o.breaking_force_n !== undefined) {
    return t(o.shape === 'biconvex' ? 'ui.model_diametral_biconvex' : 'ui.model_diametral_cylinder');
  }
  if (o.shape === 'cylinder') return t('ui.cylinder_law');
  // The API's convention_description is English; the page says its catalogue's.
  const description = t(`output.convention_description.value.${o.convention}`, null, o.convention_description);
  return t('ui.yield_point', { description });
}

/** Builds the readout lists from the output rows of `schema`; returns `show(state)`. */
export function createReadouts(schema) {
  const lists = { readouts: [], coefficients: [] };
  for (const row of schema.outputs) lists[row.section]?.push(row);
  const cells = new Map([
    ...buildDl($('readouts'), lists.readouts, 'out'),
    ...buildDl($('coefficients'), lists.coefficients, 'coef'),
  ]);
  return function show(state) {
    const shown = new Map(state.readouts.map(r => [r.key, r]));
    for (const [key, cell] of cells) showValue(cell, shown.get(key));
    const o = state.outputs;
    setText($('convention'), modelLine(o));
    showWarnings($('warnings'), o.warnings);
    if ($('app').dataset.regime !== o.regime) $('app').dataset.regime = o.regime;
  };
}
