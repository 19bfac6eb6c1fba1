// lock= (www/lock.js) and show= (www/panels.js): which keys a link locks, what the page's own
// inputs may still change, that the host page (source 'host') is not filtered; the panels shown.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { resolveLock, filterLocked, lockedNotice, unknownLockNotices } from '../../www/lock.js';
import { embedPanels, panelNotices, showList, DEFAULT_PANELS } from '../../www/panels.js';

// The parameter rows' keys and lock groups, as lab.schema().params has them (`locks`, from the
// Rust preset table: tests/views_applies.rs; `band` is a material row no preset sets).
const VALUES = ['E', 'nu', 'sy', 'r', 'h'];
const ROWS = [
  ['shape', ['preset'], true], ['preset', ['shape', ...VALUES], true], ...VALUES.map(k => [k, ['preset', 'shape']]),
  ['band', []], ['F', ['unload']], ['yield'], ['modes'], ['res'], ['fric'], ['cut'], ['az'], ['el'], ['zoom'], ['unload', ['F']],
].map(([key, locks = [], reloads = false]) => ({ key, group: 'x', locks, reloads_material: reloads }));
const PARAMS = { shape: 'sphere', preset: 'kostrolith-sphere', E: 820, F: 3.44, unload: 0, az: 35, yield: 'continuous' };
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
  assert.deepEqual(unknownLockNotices(l).map(n => n.key), ['lock', 'lock']);
  assert.equal(lockedNotice('F', l).message, 'F is set by the course author');
  assert.equal(lockedNotice('unload', l).message, 'unload is set by the course author (it would change F)');
});

test('the page\'s own changes drop the locked keys, with a notice; the host\'s pass', () => {
  const lock = resolveLock(['F'], ROWS);
  const refused = filterLocked({ F: 1 }, lock, PARAMS);
  assert.deepEqual(refused.partial, {});
  assert.deepEqual(refused.notices.map(({ key, message, code }) => ({ key, message, code })), [{ key: 'F', message: 'F is set by the course author', code: 'locked' }]);
  assert.deepEqual(filterLocked({ F: 1, az: 10 }, lock, PARAMS).partial, { az: 10 });
  // A played crush: both keys refused.
  assert.deepEqual(filterLocked({ F: 1, unload: 2 }, lock, PARAMS).notices.map(n => n.key), ['F', 'unload']);
  // The host page (the message API) is not filtered.
  assert.deepEqual(filterLocked({ F: 1 }, lock, PARAMS, 'host'), { partial: { F: 1 }, notices: [] });
  // Nothing locked, or not an object: unchanged (Rust says what is wrong with a bad argument).
  assert.deepEqual(filterLocked({ F: 1 }, resolveLock([], ROWS), PARAMS), { partial: { F: 1 }, notices: [] });
  for (const bad of [null, 'F=1', [1], 3]) assert.equal(filterLocked(bad, lock, PARAMS).partial, bad);
});

test('a material choice keeps the locked keys; locked material values block it', () => {
  // lock=F: a preset would reset the force, so the force stays as it is.
  assert.deepEqual(filterLocked({ preset: 'lactose-sphere' }, resolveLock(['F'], ROWS), PARAMS).partial,
    { preset: 'lactose-sphere', F: 3.44, unload: 0 });
  assert.deepEqual(filterLocked({ shape: 'cylinder' }, resolveLock(['yield'], ROWS), PARAMS).partial,
    { shape: 'cylinder', yield: 'continuous' });
  // lock=E: a preset or a shape would change E: refused.
  const e = filterLocked({ preset: 'lactose-sphere', shape: 'cylinder' }, resolveLock(['E'], ROWS), PARAMS);
  assert.deepEqual(e.partial, {});
  assert.deepEqual(e.notices.map(n => n.message), ['preset is set by the course author (it would change E)',
    'shape is set by the course author (it would change E)']);
  // Other keys pass without the pins.
  assert.deepEqual(filterLocked({ az: 3 }, resolveLock(['F'], ROWS), PARAMS).partial, { az: 3 });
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
