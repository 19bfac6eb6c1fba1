// The page's link follows the state, at most every URL_INTERVAL_MS while changes come fast (a
// drag): each replaceState is a round trip to the browser process, and one per frame cost the
// drag about a fifth of its frames (tests/bench). The first change of a burst is written at once,
// the last when the burst ends, and a pointer or key release writes what is pending.
// Browsers also rate-limit replaceState (Safari throws after 100 calls in 30 s): a refused update
// is retried once the limit has passed, and never breaks the update that asked for it.

export const URL_INTERVAL_MS = 300;
export const URL_RETRY_MS = 1000;

/** The rate limit, pure (tests/unit/url.test.mjs): `write()` performs a write and throws when it
 * is refused; `clock` gives { now, setTimer, clearTimer }. Returns { request, flush, pending }:
 * `request()` writes now or schedules the write, `flush()` writes a pending write now. */
export function rateLimited(write, { interval = URL_INTERVAL_MS, retry = URL_RETRY_MS, clock, onPending = () => {} }) {
  let writtenAt = -Infinity;
  let timer = null;
  function run() {
    clock.clearTimer(timer);
    timer = null;
    onPending(false);
    writtenAt = clock.now();
    try {
      write();
    } catch {
      timer = clock.setTimer(run, retry);
    }
  }
  return {
    request() {
      if (timer) return; // the pending write reads the state then
      const wait = writtenAt + interval - clock.now();
      if (wait <= 0) run();
      else {
        timer = clock.setTimer(run, wait);
        onPending(true);
      }
    },
    flush() { if (timer) run(); },
    get pending() { return timer !== null; },
  };
}

/** Writes `?<query()>` into the page's link (history.replaceState), rate-limited; a pointer or
 * key release flushes. `body.dataset.urlPending` is set while a write waits (tests wait for it). */
export function createUrlWriter(query) {
  const writer = rateLimited(() => history.replaceState(null, '', `${location.pathname}?${query()}`), {
    clock: { now: () => performance.now(), setTimer: (f, ms) => setTimeout(f, ms), clearTimer: t => clearTimeout(t) },
    onPending: on => { if (on) document.body.dataset.urlPending = '1'; else delete document.body.dataset.urlPending; },
  });
  for (const type of ['pointerup', 'pointercancel', 'keyup']) addEventListener(type, () => writer.flush(), { passive: true });
  return { sync: () => writer.request(), flush: () => writer.flush() };
}
