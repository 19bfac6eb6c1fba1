// How the page merges what a change gives (Lab.update: the state, of `ui` the fields that
// changed) into the state it has (www/app.js mergeState).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mergeState } from '../../www/app.js';

test('a change replaces the parts it gives, and of a struct only the fields it gives', () => {
  const screens = { home: 'load', admit: ['load'] };
  const before = { params: { F: 1, nu: 0.3 }, readouts: [{ key: 'a', value: 1 }], ui: { play: { max: 1 }, screens }, query: 'F=1' };
  const after = mergeState(before, { params: { F: 2, nu: 0.3 }, readouts: [{ key: 'a', value: 2 }], ui: { play: { max: 2 } } });
  assert.deepEqual(after, { params: { F: 2, nu: 0.3 }, readouts: [{ key: 'a', value: 2 }], ui: { play: { max: 2 }, screens }, query: 'F=1' });
  assert.equal(after.ui.screens, screens, 'what did not change is the same object');
  assert.deepEqual(before.ui.play, { max: 1 }, 'the state before is left as it was');
  // Arrays and null are values, not structs: replaced whole.
  assert.deepEqual(mergeState({ notices: [1, 2] }, { notices: [3] }).notices, [3]);
  assert.equal(mergeState({ ui: { energy_line: { id: 'x' } } }, { ui: { energy_line: null } }).ui.energy_line, null);
  // A whole state (Lab.state) over nothing is itself.
  assert.deepEqual(mergeState({}, before), before);
});

test('the API\'s copies are made when first read, once, and read as plain values', async () => {
  const { lazyCopy } = await import('../../www/api.js');
  let made = 0;
  const source = { outputs: { F: 1 } };
  const copy = lazyCopy({ outputs: () => { made++; return structuredClone(source.outputs); }, notices: () => [] });
  assert.equal(made, 0, 'nothing copied until read');
  assert.deepEqual(Object.keys(copy), ['outputs', 'notices']);
  copy.outputs.F = 2;
  assert.equal(copy.outputs.F, 2, 'a copy: the script may change it');
  assert.equal(source.outputs.F, 1, 'and the state it copies stays');
  assert.equal(made, 1, 'copied once');
  assert.deepEqual(JSON.parse(JSON.stringify(copy)), { outputs: { F: 2 }, notices: [] });
  assert.deepEqual(structuredClone(copy), { outputs: { F: 2 }, notices: [] });
  copy.notices = ['x'];
  assert.deepEqual(copy.notices, ['x'], 'writable like a plain property');
});

test('a change is read into text pairs before it reaches the core: a throwing getter or trap is a problem, not a borrowed core', async () => {
  const { pairsOf } = await import('../../www/app.js');
  assert.deepEqual(pairsOf({ F: 2.5, shape: 'cylinder', cut: true, x: null, y: [1] }),
    { keys: ['F', 'shape', 'cut'], values: ['2.5', 'cylinder', '1'], badTypes: ['x', 'y'], problem: null });
  assert.deepEqual(pairsOf({ F: -0 }).values, ['0'], '-0 is written as 0');
  for (const bad of [null, 3, 'F=1', [1], () => 1, new Map([['F', 1]])]) {
    assert.equal(pairsOf(bad).problem, 'not_object', String(bad));
  }
  assert.deepEqual(pairsOf(Object.create(null)).problem, null, 'an object without a prototype is one');
  const getter = { get F() { throw new Error('boom'); } };
  assert.deepEqual(pairsOf(getter), { keys: [], values: [], badTypes: [], problem: 'boom' });
  const trap = new Proxy({}, { ownKeys() { throw new Error('trap'); }, getPrototypeOf: () => Object.prototype });
  assert.equal(pairsOf(trap).problem, 'trap');
  const proto = new Proxy({}, { getPrototypeOf() { throw new Error('proto'); } });
  assert.equal(pairsOf(proto).problem, 'proto');
});
