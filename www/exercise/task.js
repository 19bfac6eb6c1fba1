// One task of the exercise player (www/exercise.js): its fieldset with the prompt and the answer
// field, choices or live check, its Check button and the attempts left, its feedback, and how a
// saved response is graded again on resume. The grades are Rust's (`file`, the ExerciseFile);
// the task's state is the player's `record` (results, responses, correct, tries).

import { el, textIn, typedNumber, valueOf } from './file.js';

/** Task `task` (index `i`) of the player `p` ({ lang, tx, file, sim, allowed, record, refusal,
 * changed }: `changed()` after a graded check, for the score and the save): `{ box, restore,
 * live }`, `restore(response, state, used)` the resume, `live(state)` a reach task's check on the
 * lab's every change (null for the others). */
export function renderTask(p, task, i) {
  const { lang, tx, file, sim, allowed, refusal, changed } = p;
  const { results, responses, correct, tries } = p.record;
  let live = null;
  const box = el('fieldset', { class: `task task-${task.type}`, id: `task-${i}`, 'data-id': task.id });
  const feedback = el('p', { class: 'feedback', id: `task-${i}-feedback`, role: 'status' });
  const check = el('button', { type: 'button', id: `task-${i}-check` }, tx('check'));
  // The attempts left, beside the button, where the file limits them.
  const left = el('span', { class: 'attempts', id: `task-${i}-attempts` });
  const showTries = () => {
    if (allowed[i] === null || allowed[i] === undefined) return;
    const rest = Math.max(0, allowed[i] - tries[i]);
    left.textContent = rest > 0 ? tx('attempts_left', { left: rest, allowed: allowed[i] }) : tx('no_attempts');
    const spent = rest === 0;
    check.disabled = spent;
    for (const f of box.querySelectorAll('input')) f.disabled = spent;
  };
  /** One more check of this task, if it has one left: whether it may be graded. */
  const spend = () => {
    if (allowed[i] !== null && allowed[i] !== undefined && tries[i] >= allowed[i]) return false;
    tries[i] += 1;
    return true;
  };
  const show = (right, said) => {
    results[i] = right;
    feedback.textContent = said;
    feedback.className = `feedback ${right ? 'right' : 'wrong'}`;
    box.dataset.result = right ? 'right' : 'wrong';
  };
  const judged = (right, extra, response) => {
    const own = right ? task.right : task.wrong;
    responses[i] = response;
    show(right, [extra, own ? textIn(own, lang) : ''].filter(Boolean).join(' '));
  };
  const record = (right, extra, response) => {
    judged(right, extra, response);
    showTries();
    changed();
  };
  /** Says why the lab's `state` cannot grade this task, if it cannot: the check is not counted. */
  const refused = state => {
    const why = refusal(i, state);
    if (why) { feedback.textContent = why; feedback.className = 'feedback refused'; box.dataset.result = 'refused'; }
    return Boolean(why);
  };
  // Resumed: the saved response graded again in the lab as it is now (never the saved result).
  const restore = (response, state, used) => {
    // The checks used come back (a record may say fewer: only the developer tools write one).
    if (Number.isInteger(used) && used >= 0) tries[i] = Math.min(used, allowed[i] ?? used);
    showTries();
    if (response === null || response === undefined || refusal(i, state)) return;
    if (task.type === 'answer') {
      const typed = Number(response);
      box.querySelector('input').value = String(response);
      correct[i] = valueOf(task, state);
      const right = file.grade(i, typed, correct[i]);
      judged(right, right ? tx('right') : tx('wrong'), typed);
    } else if (task.type === 'choose') {
      const r = box.querySelector(`input[value="${Number(response)}"]`);
      if (!r) return;
      r.checked = true;
      const right = file.grade(i, Number(response), NaN);
      judged(right, right ? tx('right') : tx('wrong'), Number(response));
    } else {
      const right = file.grade(i, NaN, valueOf(task, state));
      judged(right, right ? tx('reached') : tx('not_reached'), valueOf(task, state));
    }
  };
  if (task.type === 'choose') {
    box.append(el('legend', {}, textIn(task.prompt, lang)));
    task.options.forEach((o, k) => {
      const id = `task-${i}-option-${k}`;
      const label = el('label', { for: id });
      const radio = el('input', { type: 'radio', name: `task-${i}`, id, value: String(k) });
      label.append(radio, document.createTextNode(` ${textIn(o, lang)}`));
      const row = el('div', { class: 'option' });
      row.append(label);
      box.append(row);
    });
    check.addEventListener('click', async () => {
      const chosen = box.querySelector(`input[name="task-${i}"]:checked`);
      if (!chosen) return;
      if (refused(await sim.getState()) || !spend()) return;
      const right = file.grade(i, Number(chosen.value), NaN);
      record(right, right ? tx('right') : tx('wrong'), Number(chosen.value));
    });
    box.append(check);
  } else {
    const id = `task-${i}-input`;
    box.append(el('legend', { class: 'prompt' }, textIn(task.prompt, lang)));
    if (task.type === 'answer') {
      // The field's label is the task's prompt (aria-labelledby: the legend's text).
      const legendId = `task-${i}-prompt`;
      box.querySelector('legend').id = legendId;
      const input = el('input', { type: 'text', id, inputmode: 'decimal', autocomplete: 'off', 'aria-labelledby': legendId });
      check.addEventListener('click', async () => {
        const typed = typedNumber(input.value);
        if (!Number.isFinite(typed)) { feedback.textContent = tx('not_number', { typed: input.value }); return; }
        const state = await sim.getState();
        if (refused(state) || !spend()) return;
        const right = file.grade(i, typed, valueOf(task, state));
        correct[i] = valueOf(task, state);
        record(right, right ? tx('right') : tx('wrong'), typed);
      });
      input.addEventListener('keydown', e => { if (e.key === 'Enter') { e.preventDefault(); check.click(); } });
      box.append(input, check);
    } else {
      // reach: checked live on each change of the lab, and on Check.
      const grade = state => file.grade(i, NaN, valueOf(task, state));
      check.addEventListener('click', async () => {
        const state = await sim.getState();
        if (refused(state) || !spend()) return;
        const right = grade(state);
        record(right, right ? tx('reached') : tx('not_reached'), valueOf(task, state));
      });
      // Live: no attempt spent, but none once they are all spent.
      const spent = () => allowed[i] !== null && allowed[i] !== undefined && tries[i] >= allowed[i];
      live = state => { if (!spent() && !refusal(i, state) && grade(state) && results[i] !== true) record(true, tx('reached'), valueOf(task, state)); };
      box.append(check);
    }
  }
  if (task.hint) {
    const d = el('details', { class: 'hint' });
    d.append(el('summary', {}, tx('hint')), el('p', {}, textIn(task.hint, lang)));
    box.append(d);
  }
  box.append(left, feedback);
  showTries();
  return { box, restore, live };
}
