// The lab's message API for a course page on another origin (README: "Scripting it from the
// course page"; the protocol in www/protocol.js, the course page's side in www/embed.js).
// Requests are read only from window.parent or window.opener, and, when the link has `origin=`,
// only from those origins; anything else is ignored without a reply. Replies go to the
// requester's origin, never '*'. After `hello` the requester gets `change` and `resize` events.
// Message text is only compared and passed to app.apply as data: never evaluated, never HTML.
import { METHODS, EVENTS, VERSION, isOurs, checkRequest, resultReply, errorReply, eventMessage, originAllowed, plainArrays } from './protocol.js';
import { copyState, setParams } from './api.js';

/** The host's copy of the state: its values, hidden ones included (app.hostValues: the page's
 * own state has them null), for a course page that grades with them. */
const hostState = (app, state = app.getState()) => copyState({ ...state, ...app.hostValues() });

/** The methods: (app, params) → result. setParams is the host's: locks (lock=) let it through. */
const HANDLERS = {
  hello: () => ({ v: VERSION, methods: METHODS, events: EVENTS }),
  getState: app => hostState(app),
  setParams: (app, params) => {
    const result = setParams(app, params, 'host');
    const values = app.hostValues();
    return { ...result, params: values.params, outputs: values.outputs, warnings: values.outputs.warnings };
  },
  // Plain arrays, not Float64Array: the same in every host, and JSON as it is.
  getCurves: app => plainArrays(app.lab.curves()),
};

/** Answers one request; returns the reply. */
export function answer(app, data) {
  const req = checkRequest(data);
  if (!req.ok) return errorReply(req.id, req.message);
  try {
    return resultReply(req.id, HANDLERS[req.method](app, req.params));
  } catch (e) {
    return errorReply(req.id, e && e.message ? e.message : e);
  }
}

/** Starts the message API. `allowed`: the link's `origin=` list (null: any origin); `heights`:
 * www/docheight.js watchHeight(). */
export function startMessages(app, { allowed, heights }) {
  // The windows that said hello, with their origins: the events' recipients.
  const subscribers = new Map();
  const send = (win, origin, msg) => win.postMessage(msg, origin);
  const broadcast = msg => { for (const [win, origin] of subscribers) send(win, origin, msg); };

  window.addEventListener('message', e => {
    const fromHost = e.source && (e.source === window.parent || e.source === window.opener) && e.source !== window;
    if (!fromHost || !isOurs(e.data) || !originAllowed(e.origin, allowed)) return;
    // An opaque origin ('null': a file:// or sandboxed page) cannot be addressed but by '*'.
    if (e.origin === 'null') return;
    const reply = answer(app, e.data);
    send(e.source, e.origin, reply);
    if (e.data.method === 'hello' && reply.result) {
      subscribers.set(e.source, e.origin);
      send(e.source, e.origin, eventMessage('resize', { height: heights.current() }));
    }
  });
  window.addEventListener('tablet-sim:change', e => {
    if (subscribers.size) broadcast(eventMessage('change', { state: hostState(app, e.detail) }));
  });
  heights.on(h => { if (subscribers.size) broadcast(eventMessage('resize', { height: h })); });
}
