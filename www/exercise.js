// The exercise player (issue 21): www/exercise.html?x=<exercise file>[&lang=de]. It reads the
// file (Rust checks it: parseExercise of the wasm module, src/exercise/), shows its title, intro
// and tasks beside the lab (an iframe of index.html?embed=1&<the file's lab query, its hidden
// values sent by message>, driven through www/embed.js's message API), checks answers
// (ExerciseFile: the rule is Rust's, the file read once) and keeps a running score. Every
// text of the file is set as text (textContent), never as HTML: x= is a link anyone can make.
// Files load only from this page's origin or the origins its
// <meta name="exercise-origins"> lists; any other is refused with a message.
// Tests: tests/e2e/exercise.test.mjs.

import init, { checkExercise, ExerciseFile, exerciseTexts, formatNumber, formatFixed } from './pkg-exercise/tablet_crushing_lab.js';
import { setNumberRule } from './format.js';
import { connect } from './embed.js';
import { t, pickLanguage, browserLanguages, loadCatalogue, setLanguage } from './i18n.js';

// The player's own sentences: their English is Rust's (src/exercise/texts.rs, exerciseTexts),
// the other languages www/i18n/exercise/<lang>.json, read as the page reads its catalogue.
let english = {};
/** The player's sentence `id` in its language, its {name}s filled (www/i18n.js). */
const tx = (id, args) => t(`exercise.${id}`, args, english[`exercise.${id}`]);

/** The text of `t` (a file text: { en, de, … }) in `lang`, else English, else the first. Pure. */
export const textIn = (t, lang) => (t ? t[lang] ?? t.en ?? Object.values(t)[0] ?? '' : '');

/** A typed number, with a decimal comma or point: the number, or NaN. Pure. */
export function typedNumber(typed) {
  const s = String(typed).trim().replace(/\s/g, '');
  const canonical = s.includes(',') && !s.includes('.') ? s.replace(',', '.') : s;
  return /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(canonical) ? Number(canonical) : NaN;
}

/** Whether the file at `url` may be loaded by a page of `pageOrigin` with the listed `origins`. */
export function allowedOrigin(url, pageOrigin, origins) {
  return url.origin === pageOrigin || origins.includes(url.origin);
}

/** A checked file as the player shows it: texts as `{ lang: text }`, each task's `type` (answer,
 * reach, choose) with its fields, the points Rust read. Pure. */
export function readExercise(json, points) {
  const text = t => (typeof t === 'string' ? { en: t } : t);
  return {
    title: text(json.title),
    intro: json.intro === undefined ? null : text(json.intro),
    lab: String(json.lab ?? '').replace(/^\?/, ''),
    pass: json.pass ?? 1,
    tasks: json.tasks.map((t, i) => {
      const type = ['answer', 'reach', 'choose'].find(k => t[k] !== undefined);
      return {
        id: t.id, type, points: points[i], prompt: text(t.prompt),
        hint: t.hint === undefined ? null : text(t.hint),
        right: t.feedback?.right === undefined ? null : text(t.feedback.right),
        wrong: t.feedback?.wrong === undefined ? null : text(t.feedback.wrong),
        output: t[type].output, param: t[type].param,
        correct: type === 'choose' ? t.choose.correct : type === 'reach' ? t.reach.target : null,
        options: type === 'choose' ? t.choose.options.map(text) : null,
      };
    }),
  };
}

const $ = id => document.getElementById(id);
const el = (tag, attrs = {}, text) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
};

function say(message) {
  $('x-message').textContent = message;
  $('x-message').hidden = false;
  document.body.dataset.ready = 'refused';
}

/** The value a task is graded against: its output, or its parameter, in the lab's state. */
const valueOf = (task, state) => (task.param ? state.params[task.param] : state.outputs[task.output]);

async function main() {
  const q = new URLSearchParams(location.search);
  // The page's languages, chosen as the page chooses (the link's lang=, else the browser's).
  const { lang } = pickLanguage(q.get('lang'), browserLanguages());
  await init();
  setNumberRule({ number: formatNumber, fixed: formatFixed });
  english = Object.fromEntries(exerciseTexts());
  setLanguage(lang, (await loadCatalogue(lang, 'exercise/')).texts);
  // The lab's own labels in this language (the lab in the frame loads the same file), for a
  // refusal that names a control; English from Rust.
  const labCatalogue = lang === 'en' ? Promise.resolve({}) : loadCatalogue(lang).then(c => c.texts);
  const x = q.get('x');
  if (!x) return say(tx('no_file'));
  let url;
  try {
    url = new URL(x, location.href);
  } catch {
    return say(tx('failed', { url: x, error: 'not a link' }));
  }
  const listed = (document.querySelector('meta[name="exercise-origins"]')?.content || '')
    .split(',').map(s => s.trim()).filter(Boolean).map(s => { try { return new URL(s).origin; } catch { return null; } });
  if (!allowedOrigin(url, location.origin, listed)) return say(tx('refused', { url: url.href, origin: url.origin }));
  // A package's player is bound to its own exercise (tools/package.mjs): another file on the
  // same site, swapped into x=, would be recorded into this activity.
  const bound = document.querySelector('meta[name="exercise-bound"]')?.content;
  if (bound && new URL(bound, location.href).href !== url.href) return say(tx('not_bound', { url: url.href }));
  let text;
  try {
    const r = await fetch(url, { credentials: 'same-origin' });
    if (!r.ok) throw new Error(`HTTP ${r.status}`);
    text = await r.text();
  } catch (e) {
    return say(tx('failed', { url: url.href, error: String(e.message || e) }));
  }
  // Rust checks the file (every problem, each naming its field); a good file's texts are read
  // from the JSON here.
  const read = checkExercise(text);
  if (read.errors.length) {
    say(tx('invalid'));
    const list = $('x-errors');
    for (const m of read.errors) list.append(el('li', {}, m));
    list.hidden = false;
    return;
  }
  const ex = readExercise(JSON.parse(text), read.points);
  // The file read once by Rust: every grade, refusal and pass mark below asks it.
  const file = new ExerciseFile(text);
  document.documentElement.lang = ex.title[lang] ? lang : 'en';
  $('x-title').textContent = textIn(ex.title, lang);
  document.title = `${textIn(ex.title, lang)} · Tablet Crushing Lab`;
  if (ex.intro) { $('x-intro').textContent = textIn(ex.intro, lang); $('x-intro').hidden = false; }

  const results = ex.tasks.map(() => null); // null: not checked; true/false: the last check
  const responses = ex.tasks.map(() => null); // what the student gave at the last check
  const correct = ex.tasks.map(t => t.correct); // an answer's: the lab's value at its check (for the LMS)
  // The checks each task allows (Rust: null for unlimited) and those used, saved and resumed.
  const allowed = read.attempts;
  const tries = ex.tasks.map(() => 0);
  // The keys the exercise locks (hidden ones included): never taken from a saved record, never saved.
  const locked = new Set(file.locked());
  const unlocked = params => Object.fromEntries(Object.entries(params || {}).filter(([k]) => !locked.has(k)));
  /** Why a check of task `i` is not graded in the lab's `state` (Rust: file.refusal), as a sentence naming the control by its label; null when it is. */
  const labTexts = await labCatalogue;
  const refusal = (i, state) => {
    const r = file.refusal(i, state.params);
    if (!r) return null;
    const label = labTexts[`param.${r.key}.label`] ?? r.label;
    return r.code === 'locked' ? tx('refused_locked', { label })
      : tx('refused_setting', { label, expected: labTexts[`param.${r.key}.choice.${r.expected}`] ?? r.expected_label });
  };
  const started = performance.now();
  // The gradebook (SCORM 1.2 or 2004), when an LMS launched the player (www/scorm.js).
  const scorm = await import('./scorm.js');
  const lms = scorm.openScorm(window);
  $('x-lms').textContent = lms ? tx('recording', { version: lms.version }) : tx('not_recording');
  $('x-lms').dataset.lms = lms ? lms.version : 'none';
  if (lms) window.addEventListener('pagehide', () => lms.finish(performance.now() - started));
  // One pass mark for the page and the gradebook (Rust): the LMS's mastery score where it gives
  // one in range, else the file's.
  const mastery = lms?.mastery ?? undefined;
  const share = file.passShare(mastery);
  // What the LMS refused at the last save, if anything: the page then says so and not "Passed".
  let refusedByLms = null;
  const score = () => ex.tasks.reduce((s, t, i) => s + (results[i] ? t.points : 0), 0);
  const showScore = () => {
    const s = score();
    const passed = file.passed(s, mastery) && !refusedByLms;
    $('x-score').textContent = `${tx('score', { score: s, max: read.max_points, pass: Math.round(share * 100) })}${passed ? ` ${tx('passed')}` : ''}`;
    $('x-score').dataset.score = String(s);
    $('x-score').dataset.passed = String(passed);
    window.dispatchEvent(new CustomEvent('exercise:score', { detail: { score: s, max: read.max_points, passed, results: [...results] } }));
  };
  // After each check: score, interactions, the answers and the lab's parameters (suspend_data),
  // session time and status, committed. suspend_data keeps what the student gave and the lab's
  // values they may change: not the results (regraded on resume), not the right values, nor any
  // locked or hidden value (issue 32).
  // Saves run one after another, each whole (score, interactions and status in one commit);
  // body[data-saving] counts those under way, so a reader (a test) knows when the record stands.
  let saving = Promise.resolve();
  let pendingSaves = 0;
  const save = () => {
    if (!lms) return;
    pendingSaves += 1;
    document.body.dataset.saving = String(pendingSaves);
    // A save that fails before the LMS is reached (the lab did not answer) is said as a refusal.
    saving = saving.then(saveNow).catch(e => {
      refusedByLms = { element: 'suspend_data', code: '-', message: String(e?.message || e) };
      $('x-lms').textContent = tx('lms_refused', refusedByLms);
      showScore();
    }).then(() => {
      pendingSaves -= 1;
      document.body.dataset.saving = String(pendingSaves);
    });
  };
  const saveNow = async () => {
    const state = await sim.getState();
    const suspend = JSON.stringify({ v: 2, responses, tries, params: unlocked(state.params) });
    const ranges = ex.tasks.map((t, i) => (t.type === 'choose' || results[i] === null ? null : file.range(i, Number(correct[i]))));
    const refused = lms.record(scorm.checkWrites({ version: lms.version, tasks: ex.tasks, results, responses, correct, ranges, score: score(), max: read.max_points, share, elapsedMs: performance.now() - started, suspend }));
    refusedByLms = refused.length ? refused[0] : null;
    $('x-lms').textContent = refusedByLms ? tx('lms_refused', refusedByLms) : tx('recording', { version: lms.version });
    $('x-lms').dataset.lms = refusedByLms ? 'refused' : lms.version;
    showScore();
  };

  // The lab: the file's query in embed mode, this page's language.
  const frame = $('x-lab');
  // The hidden values are not in the frame's address (a browser's "open frame in a new tab"
  // shows it): the lab opens without them and gets them by message, as the host, with the forces
  // after them (their ranges may depend on them).
  const link = new URLSearchParams(ex.lab);
  const secret = {};
  for (const k of file.hidden()) {
    if (link.has(k)) secret[k] = link.get(k);
    link.delete(k);
  }
  if (Object.keys(secret).length) for (const k of ['F', 'unload']) if (link.has(k)) secret[k] = link.get(k);
  link.set('embed', '1');
  if (q.get('lang')) link.set('lang', lang);
  frame.src = `../index.html?${link}`;
  frame.hidden = false;
  let sim;
  try {
    sim = await connect(frame, { timeout: 30000 });
    if (Object.keys(secret).length) await sim.setParams(secret);
  } catch (e) {
    return say(tx('lab_failed', { error: String(e.message || e) }));
  }

  const form = $('x-tasks');
  const live = [];
  const restorers = [];
  ex.tasks.forEach((task, i) => {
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
      showScore();
      save();
    };
    /** Says why the lab's `state` cannot grade this task, if it cannot: the check is not counted. */
    const refused = state => {
      const why = refusal(i, state);
      if (why) { feedback.textContent = why; feedback.className = 'feedback refused'; box.dataset.result = 'refused'; }
      return Boolean(why);
    };
    // Resumed: the saved response graded again in the lab as it is now (never the saved result).
    restorers.push((response, state, used) => {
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
    });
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
        const chosen = form.querySelector(`input[name="task-${i}"]:checked`);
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
        live.push(state => { if (!spent() && !refusal(i, state) && grade(state) && results[i] !== true) record(true, tx('reached'), valueOf(task, state)); });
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
    form.append(box);
  });
  // Reopened with saved data: the lab's values the student may change (a locked or hidden one
  // in the record is not applied: the exercise's stands), then each saved response graded again
  // in that lab, so a record that says "right" or carries another E counts for nothing.
  const saved = (() => { try { return lms?.resume ? JSON.parse(lms.resume) : null; } catch { return null; } })();
  if (saved && (saved.v === 1 || saved.v === 2) && typeof saved === 'object') {
    if (saved.params && typeof saved.params === 'object') await sim.setParams(unlocked(saved.params));
    const state = await sim.getState();
    restorers.forEach((f, i) => f(Array.isArray(saved.responses) ? saved.responses[i] : null, state, Array.isArray(saved.tries) ? saved.tries[i] : null));
  }
  sim.on('change', state => { for (const f of live) f(state); });
  showScore();
  $('player').setAttribute('aria-busy', 'false');
  document.body.dataset.ready = '1';
}

// Before its texts are there (the wasm did not load), the error as it is.
main().catch(e => say(english['exercise.failed'] ? tx('failed', { url: new URLSearchParams(location.search).get('x') || '', error: String(e.message || e) }) : String(e.message || e)));
