// Controls built from the Rust parameter table: a slider and a typed field per number, a select
// per choice, a checkbox per toggle. Every change goes to `onChange({ key: value }, options)`
// (options: app.apply's; a slider's moves coalesce); the values
// shown always come back from Rust (`show(state)`), never from the control itself.

import { el, setProp, setAttr, setText } from './dom.js';
import { formatNumber, fieldNumber } from './format.js';
import { t, canonicalNumber, textOf } from './i18n.js';

export const SLIDER_STEPS = 1000;

// Slider position in [0, SLIDER_STEPS] <-> value, linear or logarithmic (spec.log), integer
// (spec.integer). Pure: tests/unit/slider.test.mjs.
export function toSlider(spec, min, max, v) {
  if (max <= min) return 0;
  const t = spec.log && min > 0
    ? Math.log(v / min) / Math.log(max / min)
    : (v - min) / (max - min);
  return Math.round(Math.min(1, Math.max(0, t)) * SLIDER_STEPS);
}
export function fromSlider(spec, min, max, s) {
  const t = s / SLIDER_STEPS;
  const v = spec.log && min > 0 ? min * Math.pow(max / min, t) : min + t * (max - min);
  if (spec.integer) return Math.round(v);
  // Four significant figures: a slider's resolution, not more.
  return Number(v.toPrecision(4));
}

/** Why a row does not apply to `state` (a control that does not is dimmed): 'shape', 'test'
 * (a sphere is always loaded axially), or null when it does; the state says (state.ui.not_used).
 * Pure. */
export const notUsedBecause = (spec, state) => state.ui.not_used[spec.key] ?? null;

/** A select's entry that is none of its table's choices (an imported shape), `text`, selected
 * and not choosable; `null` removes it. */
function showExtraChoice(entry, text) {
  if (text === null) {
    if (entry.extra) { entry.extra.remove(); entry.extra = null; }
    return;
  }
  if (!entry.extra) {
    entry.extra = el('option', { value: '', disabled: '' }, text);
    entry.select.prepend(entry.extra);
  }
  setText(entry.extra, text);
}

export class Controls {
  /** `schema`: lab.schema() (the parameter rows and their groups). `embed`: the embed layout
   * (its groups in a row, no Advanced); otherwise the task's rows up front (`#task-controls`)
   * and the rest in their groups under "Advanced" (`#advanced`), placed by `setScreen`. */
  constructor(form, schema, onChange, { embed = false } = {}) {
    this.form = form;
    // Enter in a field never submits (reloads) the page; here, not in an inline onsubmit,
    // which the page's Content-Security-Policy forbids.
    form.addEventListener('submit', e => e.preventDefault());
    this.onChange = onChange;
    this.rows = new Map();
    this.ranges = new Map();
    this.fieldsets = [];
    this.embed = embed;
    this.screen = null;
    // One fieldset per group that has controls (the play state has its own, teach/play.js).
    for (const group of schema.groups.filter(g => g.controls)) {
      const fs = el('fieldset', { class: `group group-${group.id}` });
      fs.append(el('legend', {}, group.title));
      for (const spec of schema.params.filter(s => s.group === group.id)) {
        fs.append(this.build(spec));
        this.rows.get(spec.key).home = fs;
      }
      this.fieldsets.push(fs);
    }
    if (embed) {
      form.append(...this.fieldsets);
      return;
    }
    this.task = el('div', { class: 'task-controls', id: 'task-controls' });
    this.advanced = el('details', { class: 'advanced', id: 'advanced' });
    this.advanced.append(el('summary', {}, t('ui.advanced')), el('p', { class: 'help advanced-intro' }, t('ui.advanced_intro')), ...this.fieldsets);
    form.append(this.task, this.advanced);
  }

  /** Places the rows for `screen` (schema.screens[index]): its basic rows up front in table
   * order, its advanced ones in their groups under Advanced, the rest hidden; its menus offer
   * the screen's choices. In embed mode the rows stay in their groups (only hidden ones go). */
  setScreen(screen, index) {
    this.screen = screen;
    for (const entry of this.rows.values()) {
      const place = entry.spec.places[index];
      entry.place = place;
      if (!this.embed) {
        if (place === 'basic') this.task.append(entry.row);
        else entry.home.append(entry.row);
      }
      const allowed = screen.choices[entry.spec.key];
      if (entry.select && allowed) {
        for (const option of entry.select.options) {
          const off = !allowed.includes(option.value);
          option.hidden = off;
          option.disabled = off;
        }
      }
    }
    if (this.state) this.show(this.state);
  }

  build(spec) {
    const id = `param-${spec.key}`;
    // param-force: the platen force, the lab's main control (on a phone it stays on screen).
    const row = el('div', { class: `param param-${spec.kind}${spec.essential ? ' essential' : ''}${spec.force ? ' param-force' : ''}`, 'data-key': spec.key });
    const unit = spec.unit ? ` (${spec.unit})` : '';
    const label = el('label', { for: id }, spec.label + unit);
    const help = el('small', { id: `${id}-help`, class: 'help' }, spec.help);
    const entry = { spec, row };
    if (spec.kind === 'number') {
      const slider = el('input', {
        type: 'range', id, min: 0, max: SLIDER_STEPS, step: 1,
        'aria-describedby': `${id}-help`,
      });
      const field = el('input', {
        // Text, not type=number: the browser would turn "abc" into "" silently; Rust parses what
        // was typed and says what it kept.
        type: 'text', id: `${id}-field`, 'aria-label': t('ui.typed_value', { label: spec.label + unit }),
        inputmode: 'decimal', autocomplete: 'off', spellcheck: 'false',
      });
      // The note under the field says what was understood: "1,5 → 1,5 MPa" (until the slider
      // moves), or, for a value the core did not take as typed, its notice (www/notices.js:
      // what was typed, why, what is kept), marked as refused.
      const understood = el('small', { id: `${id}-understood`, class: 'understood', 'aria-live': 'polite' });
      slider.addEventListener('blur', () => { if (this.state) this.show(this.state); });
      slider.addEventListener('input', () => {
        const [min, max] = this.range(spec);
        const v = fromSlider(spec, min, max, Number(slider.value));
        setText(understood, '');
        // The field and the slider's spoken value follow from the state (show), as Rust kept it.
        // A drag's values come faster than frames: at most one a frame is applied (app.apply).
        this.onChange({ [spec.key]: v }, { coalesce: true });
      });
      // Typed values apply on Enter or leaving the field, so half-typed numbers are not clamped.
      // While typing, the field keeps what is typed; once committed it shows what Rust used.
      field.addEventListener('input', () => { entry.editing = true; });
      field.addEventListener('change', () => {
        entry.editing = false;
        const typed = field.value;
        const state = this.onChange({ [spec.key]: canonicalNumber(typed) }, { field: spec.key });
        // A notice of this key is said here already (www/notices.js): not the echo over it.
        if (state?.notices?.some(n => n.key === spec.key)) return;
        const used = state?.params?.[spec.key] ?? this.state?.params?.[spec.key];
        understood.classList.remove('refused');
        understood.textContent = Number.isFinite(used)
          ? t('ui.typed_understood', { typed: typed.trim(), value: `${fieldNumber(used)}${spec.unit ? ' ' + spec.unit : ''}` })
          : '';
      });
      row.append(label, el('div', { class: 'inputs' }), understood, help);
      row.querySelector('.inputs').append(slider, field);
      Object.assign(entry, { slider, field, understood });
    } else if (spec.kind === 'choice') {
      const select = el('select', { id, 'aria-describedby': `${id}-help` });
      for (const c of spec.choices) select.append(el('option', { value: c.id }, c.label));
      select.addEventListener('change', () => this.onChange({ [spec.key]: select.value }));
      row.append(label, select, help);
      entry.select = select;
    } else {
      const box = el('input', { type: 'checkbox', id, 'aria-describedby': `${id}-help` });
      box.addEventListener('change', () => this.onChange({ [spec.key]: box.checked }));
      row.append(box, label, help);
      entry.box = box;
    }
    this.rows.set(spec.key, entry);
    return row;
  }

  /** Disables the controls of the locked keys (`keys`: a Set, www/lock.js) and says so next to
   * each label: "set by the course author", also their description (aria-describedby). A
   * refused change of the key is said in the same note (www/notices.js): a status, not a box. */
  lock(keys, note) {
    for (const [key, entry] of this.rows) {
      if (!keys.has(key)) continue;
      const id = `param-${key}`;
      const text = el('small', { id: `${id}-locked`, class: 'locked-note', role: 'status' }, note);
      entry.row.querySelector('label').after(text);
      entry.row.classList.add('locked');
      for (const input of [entry.slider, entry.field, entry.select, entry.box].filter(Boolean)) {
        input.disabled = true;
        input.setAttribute('aria-describedby', `${id}-locked ${id}-help`);
      }
    }
  }

  /** Hides the values of the hidden parameters (`keys`: a Set, the link's hide=): their slider,
   * field or menu is hidden and "hidden" (`text`) stands in their place; show() writes no value
   * into them (nor into the slider's aria-valuetext). */
  hide(keys, text) {
    for (const [key, entry] of this.rows) {
      if (!keys.has(key)) continue;
      entry.hiddenValue = true;
      entry.row.classList.add('value-hidden');
      const inputs = [entry.slider, entry.field, entry.select, entry.box, entry.understood].filter(Boolean);
      for (const input of inputs) {
        input.hidden = true;
        if (input.value !== undefined && input.tagName === 'INPUT') input.value = '';
      }
      inputs[0].before(el('span', { id: `param-${key}-hidden`, class: 'hidden-value' }, text));
    }
  }

  // A force's range depends on the material and the state (show); the others are the table's.
  range(spec) {
    return this.ranges.get(spec.key) || [spec.min, spec.max];
  }

  show(state) {
    const p = state.params;
    this.state = state;
    // A force row's range is the state's (it grows to include a force typed past it); while its
    // slider is in use the range stays, so the thumb does not jump under the pointer or the keys.
    for (const [key, entry] of this.rows) {
      if (entry.spec.force && document.activeElement !== entry.slider) this.ranges.set(key, [0, state.outputs.force_max_n]);
    }
    for (const [key, entry] of this.rows) {
      const v = p[key];
      const why = notUsedBecause(entry.spec, state);
      entry.row.classList.toggle('not-applicable', why !== null);
      if ((entry.row.dataset.why ?? null) !== why) { if (why) entry.row.dataset.why = why; else delete entry.row.dataset.why; }
      // What does not apply, or is not this screen's, is hidden, not greyed (issue 23).
      const hidden = why !== null || entry.place === 'hidden';
      if (entry.row.hidden !== hidden) entry.row.hidden = hidden;
      if (entry.hiddenValue) continue;
      if (entry.slider) {
        const [min, max] = this.range(entry.spec);
        if (document.activeElement !== entry.slider) setProp(entry.slider, 'value', String(toSlider(entry.spec, min, max, v)));
        if (!entry.editing) setProp(entry.field, 'value', fieldNumber(v));
        setAttr(entry.slider, 'aria-valuetext', `${formatNumber(v)} ${entry.spec.unit}`);
      } else if (entry.select) {
        // An imported shape is none of the menu's choices: the state names the menu and what
        // it says instead (state.imported.choice); choosing a shape leaves the file's.
        const shown = state.imported?.choice?.key === key ? textOf(state.imported.choice.text) : null;
        showExtraChoice(entry, shown);
        setProp(entry.select, 'value', shown === null ? String(v) : '');
      } else if (entry.box) {
        setProp(entry.box, 'checked', !!v);
      }
    }
    for (const fs of this.fieldsets) {
      const empty = ![...fs.querySelectorAll('.param')].some(r => !r.hidden);
      if (fs.hidden !== empty) fs.hidden = empty;
    }
  }
}
