// lock= as the Embed builder resolves it (www/lock.js: which keys a lock of a key locks with it,
// from the schema's rows) and show= (www/panels.js): the panels shown. What the page's inputs may
// change under a lock is the core's guard (src/session/guard.rs, tests/guard.rs).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { resolveLock } from '../../www/lock.js';
import { embedPanels, panelNotices, showList, DEFAULT_PANELS } from '../../www/panels.js';

// The parameter rows' keys and lock groups, as lab.schema().params has them (`locks`, from the
// Rust preset table: tests/views_applies.rs; `band` is a material row no preset sets).
const VALUES = ['E', 'nu', 'sy', 'r', 'h'];
const ROWS = [
  ['shape', ['preset'], true], ['preset', ['shape', ...VALUES], true], ...VALUES.map(k => [k, ['preset', 'shape']]),
  ['band', []], ['F', ['unload']], ['yield'], ['modes'], ['res'], ['fric'], ['cut'], ['az'], ['el'], ['zoom'], ['unload', ['F']],
].map(([key, locks = [], reloads = false]) => ({ key, group: 'x', locks, reloads_material: reloads }));
const sorted = set => [...set].sort();

test('lock=: known keys, the keys they imply, unknown names', () => {
  assert.deepEqual(sorted(resolveLock(['F'], ROWS).keys), ['F', 'unload']);
  assert.deepEqual(sorted(resolveLock(['E'], ROWS).keys), ['E', 'preset', 'shape']);
  assert.deepEqual(sorted(resolveLock(['preset'], ROWS).keys), ['E', 'h', 'nu', 'preset', 'r', 'shape', 'sy']);
  assert.deepEqual(sorted(resolveLock(['shape'], ROWS).keys), ['preset', 'shape']);
  // The rows say what a key locks: a row that locks nothing locks itself only.
  assert.deepEqual(sorted(resolveLock(['band'], ROWS).keys), ['band']);
  assert.deepEqual(sorted(resolveLock(['E', 'preset'], ROWS).why), [['h', 'preset'], ['nu', 'preset'], ['r', 'preset'], ['shape', 'E'], ['sy', 'preset']]);
  assert.deepEqual(sorted(resolveLock(['az', 'az'], ROWS).keys), ['az']);
  assert.deepEqual(sorted(resolveLock(null, ROWS).keys), []);
  const l = resolveLock(['F', 'bogus', 'f'], ROWS);
  assert.deepEqual(l.unknown, ['bogus', 'f'], 'keys are case-sensitive, as in the URL');
});

test('show=: the panels of embed mode', () => {
  assert.deepEqual(embedPanels({ show: null, explain: false }), { shown: DEFAULT_PANELS, unknown: [], explicit: false });
  assert.deepEqual(embedPanels({ show: null, explain: true }).shown, ['explain', ...DEFAULT_PANELS]);
  assert.deepEqual(embedPanels({ show: ['export', 'play', 'nope'], explain: false }),
    { shown: ['play', 'export'], unknown: ['nope'], explicit: true });
  assert.deepEqual(embedPanels({ show: [], explain: false }).shown, []);
  assert.match(panelNotices(['nope'])[0].message, /unknown panel "nope"/);
  // The builder writes show= only when the checked panels are not the default ones.
  assert.equal(showList([...DEFAULT_PANELS].reverse()), null);
  assert.deepEqual(showList(['export', 'play']), ['play', 'export']);
  assert.deepEqual(showList([]), []);
});

// Issue 23, item 7: the author's crush under lock=F, the refusal said beside the control, and
// what the builder says.
import { splitNotices } from '../../www/notices.js';
import { playNote, neededHeight, frameResizeHeight } from '../../www/builder.js';

const FORCE_ROWS = ROWS.map(r => (['F', 'unload'].includes(r.key) ? { ...r, force: true } : r));

test('a notice is said at its control where that is shown, else in the box', () => {
  const notices = [{ key: 'F', code: 'locked', message: 'F is set' }, { key: 'E', code: 'locked', message: 'E is set' }, { key: 'nu', message: 'clamped', code: 'out_of_range' }];
  const shown = new Set(['F', 'nu']);
  const { inline, boxed } = splitNotices(notices, n => shown.has(n.key));
  assert.deepEqual(inline.map(n => n.key), ['F', 'nu']);
  assert.deepEqual(boxed.map(n => n.key), ['E']);
});

test('the builder says what Play does under the locks: the crush to the locked force, or off at 0', () => {
  const play = fmax => ({ locked_max_force_n: fmax });
  const F = resolveLock(['F'], FORCE_ROWS);
  assert.deepEqual(playNote(['play', 'charts'], F, play(3.44)), { id: 'ui.builder_play_locked', args: { fmax: 3.44 } });
  assert.deepEqual(playNote(['play'], F, play(null)), { id: 'ui.builder_play_off', args: {} });
  assert.equal(playNote(['charts'], F, play(3.44)), null, 'no Play panel');
  assert.equal(playNote(null, F, play(3.44)), null, 'the default panels have no Play');
  assert.equal(playNote(['play'], resolveLock(['E'], FORCE_ROWS), play(null)), null, 'the force not locked');
});

test('the builder proposes the height the content needs, in tens of px with 4 % for the other engines, only when it does not fit', () => {
  // Chromium's 736 px: Firefox and WebKit need 752 and 754.
  assert.equal(neededHeight(736, 600), 770);
  assert.equal(neededHeight(736, 770), null, 'the proposal fits');
  assert.equal(neededHeight(600, 600), 630, 'a frame just filled in one engine overflows in another');
  assert.equal(neededHeight(570, 600), null);
  assert.equal(neededHeight(300, 600), null);
  assert.equal(neededHeight(9000, 600), 4000, 'within the size limits');
  assert.equal(neededHeight(undefined, 600), null);
  assert.equal(frameResizeHeight(JSON.stringify({ subject: 'lti.frameResize', height: 736 })), 736);
  assert.equal(frameResizeHeight({ subject: 'lti.frameResize', height: 736 }), 736);
  for (const other of ['{', '"x"', { context: 'h5p', action: 'hello' }, null, JSON.stringify({ subject: 'lti.frameResize', height: 'big' })]) {
    assert.equal(frameResizeHeight(other), null, JSON.stringify(other));
  }
});

