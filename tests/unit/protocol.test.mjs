// The lab's message protocol (www/protocol.js) and the H5P resizer answers (www/autoheight.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { checkRequest, isOurs, originAllowed, normalizeOrigin, plainArrays, resultReply, errorReply, eventMessage } from '../../www/protocol.js';
import { h5pAnswer, ltiFrameResize } from '../../www/autoheight.js';
import { parseAnswer, checkYield, isFlattened } from '../../www/examples/exercise.js';

const req = fields => ({ type: 'tablet-sim', v: 1, id: 1, ...fields });

test('good requests pass with their id, method and (for setParams) params', () => {
  assert.deepEqual(checkRequest(req({ method: 'hello' })), { ok: true, id: 1, method: 'hello', params: undefined });
  assert.deepEqual(checkRequest(req({ id: 'a', method: 'getState', params: 5 })), { ok: true, id: 'a', method: 'getState', params: undefined });
  assert.deepEqual(checkRequest(req({ method: 'setParams', params: { F: 5 } })), { ok: true, id: 1, method: 'setParams', params: { F: 5 } });
  assert.equal(checkRequest(req({ method: 'getCurves' })).ok, true);
});

test('malformed requests fail with a message, keeping a usable id', () => {
  const bad = [
    [null, null], ['text', null], [[1], null],
    [req({ v: 2, method: 'hello' }), 1], [req({ v: '1', method: 'hello' }), 1],
    [req({ type: 'other', method: 'hello' }), 1],
    [req({ id: undefined, method: 'hello' }), null], [req({ id: '', method: 'hello' }), null],
    [req({ id: {}, method: 'hello' }), null], [req({ id: NaN, method: 'hello' }), null],
    [req({ method: 'nope' }), 1], [req({ method: 'constructor' }), 1], [req({ method: 'toString' }), 1], [req({}), 1],
    [req({ method: 'setParams', params: 5 }), 1], [req({ method: 'setParams', params: null }), 1],
    [req({ method: 'setParams', params: [1] }), 1], [req({ method: 'setParams' }), 1],
    [req({ method: 'setParams', params: 'F=5' }), 1],
  ];
  for (const [data, id] of bad) {
    const r = checkRequest(data);
    assert.equal(r.ok, false, JSON.stringify(data));
    assert.equal(r.id, id, JSON.stringify(data));
    assert.equal(typeof r.message, 'string');
  }
  assert.match(checkRequest(req({ method: 'nope' })).message, /unknown method.*hello, getState, setParams, getCurves/);
});

test('only requests of this protocol are ours: not other protocols, replies or events', () => {
  assert.equal(isOurs(req({ method: 'hello' })), true);
  assert.equal(isOurs(req({ method: 'nope' })), true, 'ours, and answered with an error');
  for (const d of [{ context: 'h5p', action: 'hello' }, '{"subject":"lti.frameResize"}', null, 5,
    req({ result: 1 }), req({ error: { message: 'x' } }), req({ event: 'change' })]) {
    assert.equal(isOurs(d), false, JSON.stringify(d));
  }
});

test('replies and events have the protocol envelope', () => {
  assert.deepEqual(resultReply(3, { a: 1 }), { type: 'tablet-sim', v: 1, id: 3, result: { a: 1 } });
  assert.deepEqual(errorReply(null, 'bad'), { type: 'tablet-sim', v: 1, id: null, error: { message: 'bad' } });
  assert.deepEqual(eventMessage('resize', { height: 700 }), { type: 'tablet-sim', v: 1, event: 'resize', height: 700 });
});

test('origin= list: null allows any origin; entries are compared as origins', () => {
  assert.equal(originAllowed('https://a.org', null), true);
  assert.equal(originAllowed('https://a.org', []), false);
  assert.equal(originAllowed('https://a.org', ['https://a.org/']), true);
  assert.equal(originAllowed('https://a.org', ['https://A.org:443/course']), true);
  assert.equal(originAllowed('https://a.org:8443', ['https://a.org']), false);
  assert.equal(originAllowed('http://a.org', ['https://a.org']), false);
  assert.equal(originAllowed('https://evil.org', ['https://a.org', 'bogus']), false);
  assert.equal(originAllowed('https://b.org', ['*']), true);
  assert.equal(normalizeOrigin('not a url'), 'not a url');
});

test('curves become plain arrays, deeply', () => {
  const c = { key: 'k', F: new Float64Array([1, 2]), series: [{ y: new Float64Array([3]) }], notice: null };
  const p = plainArrays(c);
  assert.deepEqual(p, { key: 'k', F: [1, 2], series: [{ y: [3] }], notice: null });
  assert.ok(Array.isArray(p.F));
});

test('H5P: the frame answers as h5p-resizer.js expects', () => {
  const sizes = () => ({ scrollHeight: 900, clientHeight: 600 });
  const s = { friendly: false };
  assert.equal(h5pAnswer({ context: 'h5p', action: 'resize' }, sizes, s), null, 'no resize before hello');
  assert.deepEqual(h5pAnswer({ context: 'h5p', action: 'ready' }, sizes, s), { context: 'h5p', action: 'hello' });
  assert.deepEqual(h5pAnswer({ context: 'h5p', action: 'hello' }, sizes, s), { context: 'h5p', action: 'prepareResize', scrollHeight: 900, clientHeight: 600 });
  assert.equal(s.friendly, true);
  assert.deepEqual(h5pAnswer({ context: 'h5p', action: 'resizePrepared' }, sizes, s), { context: 'h5p', action: 'resize', scrollHeight: 900 });
  assert.deepEqual(h5pAnswer({ context: 'h5p', action: 'resize' }, sizes, s).action, 'prepareResize');
  for (const d of [{ context: 'other', action: 'hello' }, { context: 'h5p', action: 'x' }, 'h5p', null]) {
    assert.equal(h5pAnswer(d, sizes, { friendly: true }), null);
  }
  assert.deepEqual(JSON.parse(ltiFrameResize(812)), { subject: 'lti.frameResize', height: 812 });
});

test('the example exercise reads typed forces', () => {
  assert.equal(parseAnswer('12.5'), 12.5);
  assert.equal(parseAnswer(' 12,5 N '), 12.5);
  assert.ok(Number.isNaN(parseAnswer('')));
  assert.ok(Number.isNaN(parseAnswer('abc')));
});

test('the example exercise: 2 % on the yield force, 0.06 ± 0.005 mm on the flattening', () => {
  const state = (F, d) => ({ params: { preset: 'kostrolith-sphere', F }, outputs: { yield_force_n: 2, displacement_mm: d } });
  assert.equal(checkYield(state(1, 0), 2.039)[1], 'right');
  assert.equal(checkYield(state(1, 0), 1.961)[1], 'right');
  assert.equal(checkYield(state(1, 0), 2.05)[1], 'wrong');
  assert.equal(checkYield(state(1, 0), NaN)[1], 'wrong');
  assert.equal(checkYield({ ...state(1, 0), params: { preset: 'custom' } }, 2)[1], 'wrong');
  assert.equal(isFlattened(state(1, 0.0649)), true);
  assert.equal(isFlattened(state(1, 0.0551)), true);
  assert.equal(isFlattened(state(1, 0.066)), false);
  assert.equal(isFlattened(state(1, 0.1)), false);
});
