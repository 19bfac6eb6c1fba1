// The URL writer's rate limit (www/url.js), on a fake clock.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { rateLimited, URL_INTERVAL_MS, URL_RETRY_MS } from '../../www/url.js';

function fakeClock() {
  let t = 0;
  let timers = [];
  let id = 0;
  return {
    now: () => t,
    setTimer: (f, ms) => { timers.push({ id: ++id, at: t + ms, f }); return id; },
    clearTimer: i => { timers = timers.filter(x => x.id !== i); },
    advance(ms) {
      const end = t + ms;
      for (;;) {
        const next = timers.filter(x => x.at <= end).sort((a, b) => a.at - b.at)[0];
        if (!next) break;
        timers = timers.filter(x => x !== next);
        t = next.at;
        next.f();
      }
      t = end;
    },
  };
}

test('the first change is written at once, a burst once more at its end', () => {
  const clock = fakeClock();
  const writes = [];
  const pending = [];
  const w = rateLimited(() => writes.push(clock.now()), { clock, onPending: on => pending.push(on) });
  w.request();
  assert.deepEqual(writes, [0]);
  for (let i = 0; i < 10; i++) { clock.advance(16); w.request(); }
  assert.deepEqual(writes, [0], 'nothing more within the interval');
  assert.equal(w.pending, true);
  clock.advance(URL_INTERVAL_MS);
  assert.deepEqual(writes, [0, URL_INTERVAL_MS], 'the pending write when the interval has passed');
  assert.equal(w.pending, false);
  assert.deepEqual(pending, [false, true, false], 'each write clears the mark; a scheduled one sets it');
});

test('after a quiet interval a change is written at once again', () => {
  const clock = fakeClock();
  const writes = [];
  const w = rateLimited(() => writes.push(clock.now()), { clock });
  w.request();
  clock.advance(URL_INTERVAL_MS + 1);
  w.request();
  assert.deepEqual(writes, [0, URL_INTERVAL_MS + 1]);
});

test('flush writes a pending write now, and nothing when none is pending', () => {
  const clock = fakeClock();
  const writes = [];
  const w = rateLimited(() => writes.push(clock.now()), { clock });
  w.flush();
  assert.deepEqual(writes, []);
  w.request();
  clock.advance(50);
  w.request();
  w.flush();
  assert.deepEqual(writes, [0, 50]);
  clock.advance(1000);
  assert.deepEqual(writes, [0, 50], 'the flushed write is not written again');
});

test('a refused write (the browser\'s own limit) is retried later and does not throw', () => {
  const clock = fakeClock();
  let refuse = 2;
  const writes = [];
  const w = rateLimited(() => { if (refuse-- > 0) throw new Error('SecurityError'); writes.push(clock.now()); }, { clock });
  assert.doesNotThrow(() => w.request());
  assert.deepEqual(writes, []);
  assert.equal(w.pending, true);
  w.request(); // a retry is pending: no extra write
  clock.advance(URL_RETRY_MS);
  assert.deepEqual(writes, []);
  clock.advance(URL_RETRY_MS);
  assert.deepEqual(writes, [2 * URL_RETRY_MS]);
  assert.equal(w.pending, false);
});
