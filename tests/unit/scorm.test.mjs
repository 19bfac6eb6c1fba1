// www/scorm.js's pure parts: the API search, the session time forms, the writes of a check.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { findApi, sessionTime, checkWrites, masteryShare, openScorm } from '../../www/scorm.js';

test('the API is found on a parent or the opener, 2004 before 1.2; none without an LMS', () => {
  const api = {};
  const top = { API: api };
  top.parent = top;
  const mid = { parent: top };
  const win = { parent: mid };
  assert.deepEqual(findApi(win), { version: '1.2', api });
  const both = { API: {}, API_1484_11: api };
  both.parent = both;
  assert.equal(findApi({ parent: both }).version, '2004');
  const alone = {};
  alone.parent = alone;
  assert.equal(findApi(alone), null);
  const opener = { API_1484_11: api };
  opener.parent = opener;
  assert.equal(findApi({ ...alone, parent: alone, opener }).version, '2004');
});

test('session time: HHHH:MM:SS.SS (1.2) and PT#H#M#S (2004)', () => {
  assert.equal(sessionTime(3723450, '1.2'), '0001:02:03.45');
  assert.equal(sessionTime(3723450, '2004'), 'PT1H2M3.45S');
});

test('a check writes the score, the checked tasks as interactions, suspend data, time and status', () => {
  const tasks = [{ id: 'a', type: 'answer' }, { id: 'b', type: 'choose' }];
  const base = { tasks, correct: [1.5, 1], ranges: [[1.4, 1.6], null], max: 3, share: 0.75, elapsedMs: 1000, suspend: '{}' };
  const w12 = new Map(checkWrites({ ...base, version: '1.2', results: [true, null], responses: [1.5, null], score: 2 }));
  // SCORM 1.2 scores are 0 … 100 (issue 32: raw 120 of 120 was refused with error 405).
  assert.deepEqual(['raw', 'min', 'max'].map(k => w12.get(`cmi.core.score.${k}`)), ['66.67', '0', '100']);
  assert.equal(w12.get('cmi.interactions.0.result'), 'correct');
  assert.equal(w12.get('cmi.interactions.0.correct_responses.0.pattern'), '1.5', '1.2: one number');
  assert.equal(w12.has('cmi.interactions.1.id'), false, 'an unchecked task is no interaction yet');
  assert.equal(w12.get('cmi.core.lesson_status'), 'incomplete', '2 of 3 < 75 %, not all checked');
  const w04 = new Map(checkWrites({ ...base, version: '2004', results: [true, false], responses: [1.5, 0], score: 2 }));
  assert.deepEqual(['raw', 'max', 'scaled'].map(k => w04.get(`cmi.score.${k}`)), ['2', '3', '0.6667']);
  assert.equal(w04.get('cmi.interactions.0.correct_responses.0.pattern'), '1.4[:]1.6', '2004: the tolerance\'s range');
  assert.equal(w04.get('cmi.interactions.1.result'), 'incorrect');
  assert.equal(w04.get('cmi.interactions.1.correct_responses.0.pattern'), '1');
  assert.deepEqual([w04.get('cmi.completion_status'), w04.get('cmi.success_status')], ['completed', 'failed']);
  // The one pass mark decides (the player's exercisePassShare: the LMS's mastery where valid).
  const easy = new Map(checkWrites({ ...base, version: '2004', results: [true, false], responses: [1.5, 0], score: 2, share: 0.5 }));
  assert.equal(easy.get('cmi.success_status'), 'passed');
});

test('a mastery score out of range is no pass mark', () => {
  assert.equal(masteryShare('80', '1.2'), 0.8);
  assert.equal(masteryShare('0.6', '2004'), 0.6);
  for (const [t, v] of [['-50', '1.2'], ['150', '1.2'], ['-0.5', '2004'], ['abc', '2004'], ['', '1.2']]) assert.equal(masteryShare(t, v), null, `${t} (${v})`);
});

test('what the LMS refuses is reported, and the session time is written on finish', () => {
  const calls = [];
  const api = {
    Initialize: () => 'true', Commit: () => 'true', Terminate: () => 'true',
    GetValue: () => '', GetLastError: () => '405', GetErrorString: c => (c === '405' ? 'Incorrect Data Type' : ''),
    SetValue: (e, v) => { calls.push([e, v]); return e === 'cmi.score.raw' ? 'false' : 'true'; },
  };
  const win = { API_1484_11: api };
  win.parent = win;
  const lms = openScorm(win);
  const refused = lms.record([['cmi.score.raw', '120'], ['cmi.score.max', '100']]);
  assert.deepEqual(refused, [{ element: 'cmi.score.raw', code: '405', message: 'Incorrect Data Type' }]);
  lms.finish(61500);
  assert.deepEqual(calls.at(-1), ['cmi.session_time', 'PT0H1M1.50S']);
});
