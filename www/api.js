// The scripting API for course authors (README: "Scripting API"): window.tabletSim.
// `ready` exists from the start; the rest is published once the page runs.

let resolveReady, rejectReady;
const ready = new Promise((res, rej) => { resolveReady = res; rejectReady = rej; });
ready.catch(() => {});

/** Creates window.tabletSim with its `ready` promise (at the start of www/main.js). */
export function startApi() {
  window.tabletSim = { ready };
}

/** Adds getState / setParams / getCurves, on the app's own paths (www/app.js). */
export function publishApi(app) {
  const copy = s => ({ params: { ...s.params }, outputs: structuredClone(s.outputs) });
  window.tabletSim.getState = () => copy(app.getState());
  // Rust checks the argument: anything but an object gives a notice and changes nothing.
  window.tabletSim.setParams = partial => {
    const s = app.apply(partial);
    return { ...copy(s), warnings: s.outputs.warnings, notices: s.notices };
  };
  window.tabletSim.getCurves = () => app.lab.curves();
}

/** The page is running: `ready` resolves to the API. */
export const apiReady = () => resolveReady(window.tabletSim);
/** The page failed to start: `ready` rejects. */
export const apiFailed = e => rejectReady(e);
