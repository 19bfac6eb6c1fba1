// The exercise player's gradebook link (issue 21): SCORM 1.2 (`API`) and SCORM 2004
// (`API_1484_11`), found by the standard search of window.parent (up to 7 levels) and
// window.opener. Loaded by www/exercise.js only. Without an LMS everything works and the player
// says the score is not being recorded. Tests: tests/unit/scorm.test.mjs,
// tests/e2e/scorm.test.mjs (scorm-again as the LMS).

/** The LMS API a window can reach: `{ version: '1.2' | '2004', api }` or null (ADL's search:
 * the window and its parents, then the opener and its parents). */
export function findApi(win) {
  const search = w => {
    for (let depth = 0; w && depth <= 7; depth++) {
      try {
        if (w.API_1484_11) return { version: '2004', api: w.API_1484_11 };
        if (w.API) return { version: '1.2', api: w.API };
      } catch { /* another origin's window: not ours to read */ }
      if (!w.parent || w.parent === w) break;
      w = w.parent;
    }
    return null;
  };
  return search(win) || (win.opener ? search(win.opener) : null);
}

/** A duration in SCORM 1.2 (`HHHH:MM:SS.SS`) or 2004 (`PT#H#M#S`) form. Pure. */
export function sessionTime(ms, version) {
  const s = Math.max(0, ms) / 1000;
  const h = Math.floor(s / 3600);
  const m = Math.floor((s % 3600) / 60);
  const sec = s % 60;
  if (version === '1.2') return `${String(h).padStart(4, '0')}:${String(m).padStart(2, '0')}:${sec.toFixed(2).padStart(5, '0')}`;
  return `PT${h}H${m}M${sec.toFixed(2)}S`;
}

/** A task's interaction type: numeric (answer, reach) or choice. Pure. */
const interactionType = task => (task.type === 'choose' ? 'choice' : 'numeric');

/** The data-model writes of one check, in order: `[[element, value], …]`. `results[i]` is
 * null (not checked), true or false; `responses[i]` what the student gave (a number, an
 * option's index); `correct[i]` the right value (an answer's at its check, a choice's index) and
 * `ranges[i]` the numbers a right response lies in (`[low, high]`, or null); `share` the one pass
 * mark (exercisePassShare). SCORM 1.2 scores are 0 … 100 (raw 120 of 120 is refused: error 405),
 * so they are said in per cent; 2004's in points, with the scaled share. Pure. */
export function checkWrites({ version, tasks, results, responses, correct, ranges = [], score, max, share, elapsedMs, suspend }) {
  const v12 = version === '1.2';
  const w = [];
  const round2 = x => Math.round(x * 100) / 100;
  const percent = max > 0 ? round2((score / max) * 100) : 0;
  w.push([v12 ? 'cmi.core.score.raw' : 'cmi.score.raw', String(v12 ? percent : round2(score))]);
  w.push([v12 ? 'cmi.core.score.min' : 'cmi.score.min', '0']);
  w.push([v12 ? 'cmi.core.score.max' : 'cmi.score.max', String(v12 ? 100 : max)]);
  if (!v12) w.push(['cmi.score.scaled', String(max > 0 ? Math.round((score / max) * 10000) / 10000 : 0)]);
  tasks.forEach((task, i) => {
    if (results[i] === null) return;
    const n = `cmi.interactions.${i}`;
    w.push([`${n}.id`, task.id]);
    w.push([`${n}.type`, interactionType(task)]);
    w.push([v12 ? `${n}.student_response` : `${n}.learner_response`, String(responses[i])]);
    w.push([`${n}.result`, results[i] ? 'correct' : (v12 ? 'wrong' : 'incorrect')]);
    // A numeric task's right answers are a range in 2004 (`low[:]high`); 1.2 has one number.
    const range = ranges[i];
    if (!v12 && task.type !== 'choose' && Array.isArray(range)) w.push([`${n}.correct_responses.0.pattern`, `${range[0]}[:]${range[1]}`]);
    else if (correct[i] !== null && correct[i] !== undefined) w.push([`${n}.correct_responses.0.pattern`, String(correct[i])]);
  });
  w.push([v12 ? 'cmi.suspend_data' : 'cmi.suspend_data', suspend]);
  w.push([v12 ? 'cmi.core.session_time' : 'cmi.session_time', sessionTime(elapsedMs, version)]);
  const passed = max > 0 && score / max >= share - 1e-9;
  const allChecked = results.every(r => r !== null);
  if (v12) {
    w.push(['cmi.core.lesson_status', passed ? 'passed' : allChecked ? 'failed' : 'incomplete']);
  } else {
    w.push(['cmi.completion_status', allChecked || passed ? 'completed' : 'incomplete']);
    w.push(['cmi.success_status', passed ? 'passed' : allChecked ? 'failed' : 'unknown']);
  }
  return w;
}

/** A mastery score as the LMS gives it (1.2: 0 … 100; 2004: a scaled share), as a share from 0
 * to 1, or null for none or one out of range (a mastery of −50 passed 0 points). Pure. */
export function masteryShare(text, version) {
  if (text === '' || text === null || text === undefined) return null;
  const n = Number(text);
  const share = version === '1.2' ? n / 100 : n;
  return Number.isFinite(share) && share >= 0 && share <= 1 ? share : null;
}

/** Connects to the LMS of `win`, if any: `{ version, resume, mastery, record(writes), finish(ms) }`,
 * or null without one. `resume` is the saved suspend_data ('' for none). `record` returns what
 * the LMS refused, `[{ element, code, message }]` (each call's return checked, the commit too);
 * `finish(ms)` writes the session time before it ends the session. */
export function openScorm(win) {
  const found = findApi(win);
  if (!found) return null;
  const { version, api } = found;
  const v12 = version === '1.2';
  const call = (m12, m2004, ...args) => {
    try { return api[v12 ? m12 : m2004](...args); } catch { return ''; }
  };
  if (String(call('LMSInitialize', 'Initialize', '')) !== 'true') return null;
  const get = e => String(call('LMSGetValue', 'GetValue', e) ?? '');
  const set = (e, value) => call('LMSSetValue', 'SetValue', e, value);
  const resume = get('cmi.suspend_data');
  const mastery = masteryShare(v12 ? get('cmi.student_data.mastery_score') : get('cmi.scaled_passing_score'), version);
  const refusal = element => {
    const code = String(call('LMSGetLastError', 'GetLastError') ?? '');
    return { element, code, message: String(call('LMSGetErrorString', 'GetErrorString', code) ?? '') };
  };
  if (v12) {
    if (get('cmi.core.lesson_status') === 'not attempted' || !resume) set('cmi.core.lesson_status', 'incomplete');
  } else if (get('cmi.completion_status') !== 'completed') {
    set('cmi.completion_status', 'incomplete');
  }
  // Resumed: the LMS must know to keep the suspend data at the end.
  set(v12 ? 'cmi.core.exit' : 'cmi.exit', 'suspend');
  call('LMSCommit', 'Commit', '');
  let finished = false;
  return {
    version,
    resume,
    mastery,
    record(writes) {
      const refused = [];
      for (const [e, value] of writes) if (String(set(e, value)) !== 'true') refused.push(refusal(e));
      if (String(call('LMSCommit', 'Commit', '')) !== 'true') refused.push(refusal('commit'));
      return refused;
    },
    finish(elapsedMs) {
      if (finished) return;
      finished = true;
      // The session's time on every finish, a check or not (a resumed session reported 0 s).
      if (Number.isFinite(elapsedMs)) set(v12 ? 'cmi.core.session_time' : 'cmi.session_time', sessionTime(elapsedMs, version));
      call('LMSCommit', 'Commit', '');
      call('LMSFinish', 'Terminate', '');
    },
  };
}
