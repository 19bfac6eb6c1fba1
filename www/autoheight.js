// Auto-height without the course page's own script: when the page is in a frame it speaks the
// resizer protocols of H5P and Canvas, so an H5P "Iframe embedder" or a Canvas page sizes the
// frame to the content.
//
// H5P (h5p-php-library js/h5p-resizer.js, the parent side; js/h5p.js H5P.communicator, the
// frame side, which this follows): the frame sends {context:'h5p', action:'hello'}; the parent
// answers 'hello'; the frame then sends 'prepareResize' {scrollHeight, clientHeight} (of
// document.body); the parent sets the frame to clientHeight and answers 'resizePrepared' (only
// when the sizes differ); the frame sends 'resize' {scrollHeight}, the height the parent sets.
// The parent says 'ready' when its resizer loads after the frame (answer: hello again) and
// 'resize' when its window resizes (answer: prepareResize again).
//
// Canvas (and Sakai/Tsugi, Lumen, IMathAS): {subject: 'lti.frameResize', height} to the parent,
// as a JSON string: Canvas parses strings and takes objects, several other LMS read strings only.
//
// Both are posted with targetOrigin '*', as H5P itself does: the parent's origin is unknown (any
// LMS) and the messages carry nothing but a height and the protocol's words. Only messages
// from window.parent are read.

/** The H5P frame side's reply to a message `data` from the parent, or null (pure). `sizes`:
 * () => { scrollHeight, clientHeight }; `session.friendly` becomes true at the parent's hello. */
export function h5pAnswer(data, sizes, session) {
  if (!data || typeof data !== 'object' || data.context !== 'h5p') return null;
  switch (data.action) {
    case 'ready': return { context: 'h5p', action: 'hello' };
    case 'hello':
      session.friendly = true;
      return { context: 'h5p', action: 'prepareResize', ...sizes() };
    case 'resize': return session.friendly ? { context: 'h5p', action: 'prepareResize', ...sizes() } : null;
    case 'resizePrepared': return { context: 'h5p', action: 'resize', scrollHeight: sizes().scrollHeight };
    default: return null;
  }
}

export const ltiFrameResize = height => JSON.stringify({ subject: 'lti.frameResize', height });

/** Starts both protocols if the page is in a frame; `heights`: www/docheight.js watchHeight(). */
export function startAutoHeight(heights) {
  if (window.parent === window) return;
  const parent = window.parent;
  const post = msg => parent.postMessage(msg, '*'); // only a height: see the top of this file
  const sizes = () => ({ scrollHeight: document.body.scrollHeight, clientHeight: document.body.clientHeight });
  const session = { friendly: false };
  window.addEventListener('message', e => {
    if (e.source !== parent) return;
    const answer = h5pAnswer(e.data, sizes, session);
    if (answer) post(answer);
  });
  post({ context: 'h5p', action: 'hello' });
  post(ltiFrameResize(heights.current()));
  heights.on(height => {
    post(ltiFrameResize(height));
    if (session.friendly) post({ context: 'h5p', action: 'prepareResize', ...sizes() });
  });
}
