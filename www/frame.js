// The 3D frame loop: at most one frame per animation frame, whatever asks; the scale bar follows
// each drawn frame.
import { $, setProp, setText } from './dom.js';
import { formatNumber } from './format.js';
import { fatal } from './notices.js';
import { t } from './i18n.js';

/** `markFirstFrame()` is called after each drawn frame (it marks the first one only). */
export function createFrameLoop({ lab, canvas, surface, markFirstFrame }) {
  let pending = false;
  function showScale() {
    const ppm = lab.pixelsPerMm();
    if (!(ppm > 0)) return;
    const target = 90 / ppm;
    const p = Math.pow(10, Math.floor(Math.log10(target)));
    const len = [1, 2, 5, 10].map(m => m * p).find(l => l * ppm >= 60) || target;
    setProp($('scale-bar').style, 'width', `${len * ppm}px`);
    setText($('scale-label'), `${formatNumber(len, 3)} mm`);
    setProp($('scale'), 'hidden', false); // hidden while there was no scale to show
  }
  function draw() {
    pending = false;
    try {
      // The pixel scale changes with the frame drawn at it, never between frames.
      surface.applyPending();
      canvas.dataset.quality = surface.pixelScale === 1 ? 'full' : 'interactive';
      // What this frame drew, beside the scale the CSS shows it at (canvas.dataset.renderWidth,
      // surface.js): equal after every frame (tests/e2e/playframes.test.mjs).
      canvas.dataset.drawnWidth = canvas.dataset.renderWidth ?? String(canvas.width);
      if (lab.render()) {
        showScale();
        markFirstFrame();
      }
      canvas.dataset.frames = String(Number(canvas.dataset.frames || 0) + 1);
    } catch (e) {
      fatal(t('ui.fatal_draw', { error: e.message || e }));
    }
  }
  return function requestFrame() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(draw);
  };
}
