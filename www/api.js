// The scripting API for course authors (README: "Scripting API"): window.tabletSim.
// `ready` exists from the start; the rest is published once the page runs.

let resolveReady, rejectReady;
const ready = new Promise((res, rej) => { resolveReady = res; rejectReady = rej; });
ready.catch(() => {});

/** Creates window.tabletSim with its `ready` promise (at the start of www/main.js). */
export function startApi() {
  window.tabletSim = { ready };
}

/** An object of the values `make` gives, each made when first read (then a plain value): the
 * API's copies cost nothing until read, and a script's loop of setParams reads one value or
 * none (issue 20: the copies were a tenth of a change's cost). The states they copy from are
 * never changed (www/app.js makes a new one per change), so a late read gives the same copy.
 * Pure: tests/unit/state.test.mjs. */
export function lazyCopy(make) {
  const out = {};
  const settle = (key, value) => Object.defineProperty(out, key, { value, enumerable: true, writable: true, configurable: true });
  for (const [key, f] of Object.entries(make)) {
    Object.defineProperty(out, key, {
      enumerable: true, configurable: true,
      get() { const v = f(); settle(key, v); return v; },
      set(v) { settle(key, v); },
    });
  }
  return out;
}

const stateCopies = s => ({ params: () => ({ ...s.params }), outputs: () => structuredClone(s.outputs), ui: () => structuredClone(s.ui) });

/** The API's view of a state: `{ params, outputs, ui }` (ui: what applies, README), a copy. */
export const copyState = s => lazyCopy(stateCopies(s));

/** Applies `partial` as `source` ('page': the page's own script; 'host': the course page through
 * the message API, www/messages.js); returns `{ params, outputs, warnings, notices }`. Rust
 * checks the argument: anything but an object gives a notice and changes nothing. */
export function setParams(app, partial, source) {
  // A script's loop of changes shows its first at once and its last at the end of its task.
  const s = app.apply(partial, { source, defer: true });
  return lazyCopy({ ...stateCopies(s), warnings: () => s.outputs.warnings, notices: () => s.notices });
}

/** Adds getState / setParams / getCurves, on the app's own paths (www/app.js). */
export function publishApi(app) {
  window.tabletSim.getState = () => copyState(app.getState());
  window.tabletSim.setParams = partial => setParams(app, partial, 'page');
  window.tabletSim.getCurves = () => app.lab.curves();
  // Not an API: the page's app for tests and the bench (its counts, app.stats:
  // tests/e2e/cost.test.mjs; its stages timed: tests/bench), the page running one bundle.
  window.__tabletSimApp = app;
}

/** The page is running: `ready` resolves to the API. */
export const apiReady = () => resolveReady(window.tabletSim);
/** The page failed to start: `ready` rejects. */
export const apiFailed = e => rejectReady(e);
