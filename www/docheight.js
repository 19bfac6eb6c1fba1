// The height of the page's content, for a parent that sizes the iframe to it (www/messages.js,
// www/autoheight.js). Not `documentElement.scrollHeight`: that is never less than the frame's
// own height, so a frame would grow but never shrink back.

/** The content's height in CSS pixels, rounded up. */
const documentHeight = () => Math.ceil(document.documentElement.getBoundingClientRect().height);

/** Watches the content's height: `current()`, and `on(fn)` calls `fn(height)` after each change. */
export function watchHeight() {
  const listeners = [];
  let last = documentHeight();
  new ResizeObserver(() => {
    const h = documentHeight();
    if (h === last) return;
    last = h;
    for (const f of listeners) f(h);
  }).observe(document.documentElement);
  return { current: () => last, on: fn => { listeners.push(fn); } };
}
