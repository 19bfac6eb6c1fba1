// The message protocol of the lab in an iframe (README: "Scripting it from the course page"):
// what a request must look like, the shapes of replies and events, the origin check and the
// curves as plain arrays. Pure (no DOM): tests/unit/protocol.test.mjs. www/messages.js uses it in
// the lab, www/embed.js speaks the same protocol from the course page.

export const TYPE = 'tablet-sim';
export const VERSION = 1;
export const METHODS = ['hello', 'getState', 'setParams', 'getCurves'];
export const EVENTS = ['change', 'resize'];

const isObject = x => x !== null && typeof x === 'object' && !Array.isArray(x);
const validId = id => (typeof id === 'number' && Number.isFinite(id)) || (typeof id === 'string' && id.length > 0 && id.length <= 200);

/** Is `data` a request of this protocol at all? Messages of other protocols that share the
 * window's channel (H5P's `{context: 'h5p'}`, Canvas's strings, browser extensions) are not,
 * nor are replies and events (answering those could echo between two windows for ever). */
export const isOurs = data => isObject(data) && data.type === TYPE
  && !('result' in data || 'error' in data || 'event' in data);

/** Checks a request: `{ ok: true, id, method, params }` or `{ ok: false, id, message }` (`id`
 * null when the request has no usable one). Reads only the fields it names. */
export function checkRequest(data) {
  if (!isObject(data)) return { ok: false, id: null, message: 'a request must be an object' };
  const id = validId(data.id) ? data.id : null;
  const fail = message => ({ ok: false, id, message });
  if (data.type !== TYPE) return fail(`type must be "${TYPE}"`);
  if (data.v !== VERSION) return fail(`v must be ${VERSION} (this lab speaks version ${VERSION})`);
  if (id === null) return fail('id must be a number or a non-empty string');
  if (typeof data.method !== 'string' || !METHODS.includes(data.method)) {
    return fail(`unknown method; the methods are ${METHODS.join(', ')}`);
  }
  if (data.method === 'setParams' && !isObject(data.params)) {
    return fail('setParams needs params: an object of parameter keys and values, e.g. {"F": 5}');
  }
  return { ok: true, id, method: data.method, params: data.method === 'setParams' ? data.params : undefined };
}

export const resultReply = (id, result) => ({ type: TYPE, v: VERSION, id, result });
export const errorReply = (id, message) => ({ type: TYPE, v: VERSION, id, error: { message: String(message) } });
export const eventMessage = (event, fields) => ({ type: TYPE, v: VERSION, event, ...fields });

/** The origin part of an entry of the `origin=` list ('https://a.org/' → 'https://a.org');
 * an entry that is no URL stays as written (and matches nothing but itself). */
export function normalizeOrigin(entry) {
  try {
    const o = new URL(entry).origin;
    return o === 'null' ? entry : o;
  } catch {
    return entry;
  }
}

/** May a page of `origin` script the lab? `allowed`: the `origin=` list, null when the link
 * has none (then any origin may; the parent-or-opener check still applies). */
export function originAllowed(origin, allowed) {
  if (allowed === null || allowed === undefined) return true;
  return allowed.some(a => a === '*' || normalizeOrigin(a) === origin);
}

/** A deep copy of `value` with every typed array as a plain array (the curves: Float64Array). */
export function plainArrays(value) {
  if (ArrayBuffer.isView(value)) return Array.from(value);
  if (Array.isArray(value)) return value.map(plainArrays);
  if (isObject(value)) return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, plainArrays(v)]));
  return value;
}
