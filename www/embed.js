// The course page's helper for a Tablet Crushing Lab in an iframe, on any origin (README:
// "Scripting it from the course page"). One ES module, no dependencies: copy it next to the
// course page or import it from the lab's site.
//
//   import { connect } from './embed.js';
//   const sim = await connect(document.querySelector('iframe'));
//   const { params, outputs } = await sim.getState();
//   await sim.setParams({ F: 5 });
//   const off = sim.on('change', state => console.log(state.outputs.displacement_mm));
//
// Messages are accepted only from the iframe's window and the origin of its src (or `origin`).

const TYPE = 'tablet-sim';
const VERSION = 1;

/** The lab's origin: `origin` if given, else that of the iframe's src. */
function labOrigin(iframe, origin) {
  if (origin) return new URL(origin).origin;
  const src = iframe.getAttribute('src');
  if (!src) throw new Error('connect(iframe): the iframe has no src');
  return new URL(src, document.baseURI).origin;
}

/** Sends requests to the lab and routes its replies and events; `close()` stops listening. */
function channel(iframe, origin, timeout) {
  let nextId = 1;
  const pending = new Map();
  const listeners = { change: new Set(), resize: new Set() };
  const onMessage = e => {
    const d = e.data;
    if (e.source !== iframe.contentWindow || e.origin !== origin) return;
    if (!d || typeof d !== 'object' || d.type !== TYPE || d.v !== VERSION) return;
    if (typeof d.event === 'string') {
      for (const f of listeners[d.event] || []) f(d.event === 'resize' ? d.height : d.state);
      return;
    }
    const p = pending.get(d.id);
    if (!p) return;
    pending.delete(d.id);
    clearTimeout(p.timer);
    if (d.error) p.reject(new Error(String(d.error.message)));
    else p.resolve(d.result);
  };
  window.addEventListener('message', onMessage);
  const request = (method, params, ms = timeout) => new Promise((resolve, reject) => {
    const id = nextId++;
    const timer = setTimeout(() => {
      pending.delete(id);
      reject(new Error(`the lab did not answer ${method} within ${ms / 1000} s`));
    }, ms);
    pending.set(id, { resolve, reject, timer });
    const win = iframe.contentWindow;
    if (win) win.postMessage({ type: TYPE, v: VERSION, id, method, ...(params === undefined ? {} : { params }) }, origin);
  });
  const close = () => {
    window.removeEventListener('message', onMessage);
    for (const p of pending.values()) { clearTimeout(p.timer); p.reject(new Error('disconnected')); }
    pending.clear();
  };
  return { request, listeners, close };
}

/** Says hello every `retry` ms until the lab answers (it answers once it has loaded). */
function hello(ch, { timeout, retry, iframe, origin }) {
  return new Promise((resolve, reject) => {
    let done = false;
    const finish = (f, v) => { if (!done) { done = true; clearInterval(timer); clearTimeout(limit); f(v); } };
    const once = () => ch.request('hello', undefined, retry * 4).then(r => finish(resolve, r), () => {});
    const timer = setInterval(once, retry);
    const limit = setTimeout(() => finish(reject, new Error(
      `The lab in the iframe (${iframe.getAttribute('src')}) did not answer within ${timeout / 1000} s. ` +
      `Is it a Tablet Crushing Lab on ${origin}, has it loaded, and does its link's origin= list allow this page (${location.origin})?`)), timeout);
    once();
  });
}

/** Connects to the lab in `iframe`; resolves once it answers (rejects after `timeout` ms).
 * Options: `origin` (default: the iframe's src's), `timeout` (15000), `retry` (250),
 * `autoHeight` (true: the iframe's height follows the lab's content). */
export async function connect(iframe, { origin, timeout = 15000, retry = 250, autoHeight = true } = {}) {
  const target = labOrigin(iframe, origin);
  const ch = channel(iframe, target, timeout);
  let info;
  try {
    info = await hello(ch, { timeout, retry, iframe, origin: target });
  } catch (e) {
    ch.close();
    throw e;
  }
  const on = (event, fn) => {
    const set = ch.listeners[event];
    if (!set) throw new Error(`unknown event "${event}": the events are change and resize`);
    set.add(fn);
    return () => { set.delete(fn); };
  };
  if (autoHeight) on('resize', h => { if (Number.isFinite(h) && h > 0) iframe.style.height = `${h}px`; });
  // A reloaded lab has forgotten this page: say hello again so that the events keep coming.
  const reload = () => { hello(ch, { timeout, retry, iframe, origin: target }).catch(() => {}); };
  iframe.addEventListener('load', reload);
  return {
    info,
    origin: target,
    getState: () => ch.request('getState'),
    setParams: partial => ch.request('setParams', partial),
    getCurves: () => ch.request('getCurves'),
    on,
    close: () => { iframe.removeEventListener('load', reload); ch.close(); },
  };
}
