// The exercise player (issue 21): www/exercise.html?x=<exercise file>[&lang=de]. It reads the
// file (Rust checks it: parseExercise of the wasm module, src/exercise/), shows its title, intro
// and tasks beside the lab (an iframe of index.html?embed=1&<the file's lab query, its hidden
// values sent by message>, driven through www/embed.js's message API), checks answers
// (ExerciseFile: the rule is Rust's, the file read once) and keeps a running score. Every
// text of the file is set as text (textContent), never as HTML: x= is a link anyone can make.
// Files load only from this page's origin or the origins its
// <meta name="exercise-origins"> lists; any other is refused with a message.
// Its parts: www/exercise/file.js (the file's texts and tasks, pure), www/exercise/task.js (one
// task's widgets, checks and resume); the gradebook's adapter www/scorm.js.
// Tests: tests/e2e/exercise.test.mjs, tests/e2e/scorm.test.mjs.

import init, { checkExercise, ExerciseFile, exerciseTexts, formatNumber, formatFixed } from './pkg-exercise/tablet_crushing_lab.js';
import { setNumberRule } from './format.js';
import { connect } from './embed.js';
import { t, pickLanguage, browserLanguages, loadCatalogue, setLanguage } from './i18n.js';
import { el, textIn, allowedOrigin, readExercise } from './exercise/file.js';
import { renderTask } from './exercise/task.js';

// The player's own sentences: their English is Rust's (src/exercise/texts.rs, exerciseTexts),
// the other languages www/i18n/exercise/<lang>.json, read as the page reads its catalogue.
let english = {};
/** The player's sentence `id` in its language, its {name}s filled (www/i18n.js). */
const tx = (id, args) => t(`exercise.${id}`, args, english[`exercise.${id}`]);

const $ = id => document.getElementById(id);
function say(message) {
  $('x-message').textContent = message;
  $('x-message').hidden = false;
  document.body.dataset.ready = 'refused';
}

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
  const record = { results, responses, correct, tries };
  const changed = () => { showScore(); save(); };
  ex.tasks.forEach((task, i) => {
    const { box, restore, live: check } = renderTask({ lang, tx, file, sim, allowed, record, refusal, changed }, task, i);
    restorers.push(restore);
    if (check) live.push(check);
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
