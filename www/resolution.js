// Interactive resolution. While a slider, a chart or the view is dragged, keys repeat or a crush
// plays, each frame must fit in a display frame. Where a full-resolution frame does not (software
// WebGL, a weak GPU) those frames are drawn with fewer pixels, and the full picture follows
// SETTLE_MS after the last change: dynamic resolution, as game engines and map viewers do. The
// scale comes from timing frames when the page is idle: 1 on a real GPU.

const GPU_BUDGET_MS = 6; // of a 16.7 ms display frame; the rest is the page's and the compositor's
const MIN_SCALE = 0.3;
const RAPID_MS = 250;
const SETTLE_MS = 200;

export const whenIdle = f => (window.requestIdleCallback || (g => setTimeout(g, 300)))(f);

/** The pixel scale for frames during fast changes, from a frame's cost at full size (`full` ms),
 * its fixed part (`fixed` ms) and its part ∝ pixels at full size (`perPixel` ms). Pure. */
export function interactiveScaleFor(full, fixed, perPixel) {
  if (full <= GPU_BUDGET_MS) return 1;
  return Math.min(1, Math.max(MIN_SCALE, Math.sqrt(Math.max(0, GPU_BUDGET_MS - fixed) / perPixel)));
}

/** `noteChange()` after each change; `calibrate()` when idle. `meshKey()`: what a frame's cost
 * depends on besides pixels (mesh resolution, cut-away, shape, canvas size). */
export function createResolution({ lab, canvas, surface, meshKey, requestFrame }) {
  let interactiveScale = 1;
  let calibratedFor = null;
  let pointerHeld = false;
  let lastChangeAt = -Infinity;
  let settleTimer = null;

  function settle() {
    surface.setPixelScale(1);
    requestFrame();
    if (calibratedFor !== meshKey()) whenIdle(() => { calibrate(); requestFrame(); });
  }
  // SETTLE_MS after the last change: one timer for a burst of changes, not one per change.
  function settleWhenQuiet() {
    const wait = lastChangeAt + SETTLE_MS - performance.now();
    if (wait > 0) { settleTimer = setTimeout(settleWhenQuiet, wait); return; }
    settleTimer = null;
    settle();
  }
  function noteChange() {
    const now = performance.now();
    const rapid = pointerHeld || now - lastChangeAt < RAPID_MS;
    lastChangeAt = now;
    if (rapid && interactiveScale < 1) surface.setPixelScale(interactiveScale);
    if (settleTimer === null && (surface.wantedScale !== 1 || calibratedFor !== meshKey())) settleTimer = setTimeout(settleWhenQuiet, SETTLE_MS);
  }
  const dragsTheView = t => t instanceof Element && (t === canvas || t.matches('input[type="range"]') || !!t.closest('.u-over'));
  addEventListener('pointerdown', e => { if (dragsTheView(e.target)) pointerHeld = true; }, { capture: true, passive: true });
  for (const type of ['pointerup', 'pointercancel']) addEventListener(type, () => { pointerHeld = false; }, { capture: true, passive: true });

  // One frame's cost at render size `size`, readPixels waiting for the GPU (the resolve included).
  function frameMs(gl, size) {
    const pixel = new Uint8Array(4);
    lab.setRenderSize(...size);
    const once = () => {
      const t0 = performance.now();
      lab.render();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      return performance.now() - t0;
    };
    once(); // the first draw of a state also builds the driver's routines for it
    return Math.min(once(), once(), once());
  }
  // A frame costs a + b·s² at pixel scale s (a: per-vertex and fixed work, b: per pixel): timed
  // at s = 1 and s = 1/2.
  function calibrate() {
    const gl = lab.webglError ? null : canvas.getContext('webgl2');
    if (!gl || surface.pixelScale !== 1 || surface.wantedScale !== 1 || performance.now() - lastChangeAt < SETTLE_MS) return;
    const [w, h] = [canvas.width, canvas.height];
    const full = frameMs(gl, [w, h]);
    const half = frameMs(gl, [Math.max(1, Math.round(w / 2)), Math.max(1, Math.round(h / 2))]);
    // The half-size frame must not stay on screen (the drawing buffer is preserved).
    lab.setRenderSize(w, h);
    lab.render();
    // A noisy pair (the half frame not cheaper) falls back to cost ∝ pixels.
    const perPixel = full - half > 0.05 * full ? (full - half) / 0.75 : full;
    const fixed = Math.max(0, full - perPixel);
    interactiveScale = interactiveScaleFor(full, fixed, perPixel);
    calibratedFor = meshKey();
    canvas.dataset.fullFrameMs = full.toFixed(1);
    canvas.dataset.fixedFrameMs = fixed.toFixed(1);
    canvas.dataset.interactiveScale = String(interactiveScale);
  }
  return { noteChange, calibrate };
}
