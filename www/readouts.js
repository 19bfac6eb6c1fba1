// The readouts: a <dl> of outputs, one of PDE coefficients, the yield convention and the core's
// warnings. The rows are the Rust output table's (lab.schema().outputs, sections `readouts` and
// `coefficients`: unit, digits, embed flag); each state brings its readouts (state.readouts: the
// label for its shape, the value), so nothing about an output is restated here.
import { $, setText, setProp } from './dom.js';
import { formatNumber } from './format.js';
import { textOf, t } from './i18n.js';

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
  // A readout the link hides (hide=, the state's `hidden`) says so, with no value anywhere.
  const hidden = !!r?.hidden;
  const na = !hidden && (!r || r.value === null || r.value === undefined);
  if (hidden) {
    setText(cell.dt, r.label);
    setText(cell.dd, t('ui.hidden'));
  } else if (!na) {
    setText(cell.dt, r.label);
    setText(cell.dd, readoutText(r, cell.row));
  }
  cell.dd.classList.toggle('value-hidden', hidden);
  const data = na || hidden ? '' : String(r.value);
  if (cell.dd.dataset.value !== data) cell.dd.dataset.value = data;
  if (cell.dt.hidden !== na) cell.dt.hidden = na;
  if (cell.dd.hidden !== na) cell.dd.hidden = na;
}

function showWarnings(list, warnings) {
  const key = JSON.stringify(warnings);
  if (list.shownKey === key) return;
  list.shownKey = key;
  list.replaceChildren();
  for (const w of warnings) {
    const li = document.createElement('li');
    // The state gives the sentence in the page's language (its template and numbers).
    li.textContent = textOf(w);
    li.dataset.id = w.id;
    list.append(li);
  }
}

/** The page shows the key readouts (the rows embed mode keeps) until "All readouts" is pressed;
 * the rest stay in the list, for the data and for screen readers once shown. */
function attachAllToggle() {
  const button = $('readouts-all');
  if (!button) return;
  const box = button.closest('.readouts');
  button.addEventListener('click', () => {
    const all = !box.classList.contains('all');
    box.classList.toggle('all', all);
    button.setAttribute('aria-expanded', String(all));
    button.textContent = t(all ? 'ui.readouts_key' : 'ui.readouts_all');
  });
}

/** Builds the readout lists from the output rows of `schema`; returns `show(state)`. */
export function createReadouts(schema) {
  attachAllToggle();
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
    // The line under the readouts: which law gives these numbers (the state's ui.model_line).
    setText($('convention'), textOf(state.ui.model_line));
    // Which tablet of a batch is under the platens, and its strength: a break is at that tablet's
    // strength, not the slider's (issue 31: no input a result depends on out of sight).
    const tablet = $('batch-tablet-line');
    setText(tablet, textOf(state.ui.batch_tablet));
    setProp(tablet, 'hidden', !state.ui.batch_tablet);
    showWarnings($('warnings'), o.warnings);
    const regime = o.regime ?? '';
    if ($('app').dataset.regime !== regime) $('app').dataset.regime = regime;
  };
}
