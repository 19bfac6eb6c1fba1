// The 3D view's drawing surface: the canvas fills the box's content area (CSS decides the box) in
// device pixels, and frames may be drawn with fewer pixels (the pixel scale, www/resolution.js).

export class Surface {
  constructor(canvas, box) {
    this.canvas = canvas;
    this.box = box;
    this.lab = null;
    this.cssSize = null;
    // Below 1 only while changes come fast: frames are drawn into the lower-left part of the
    // canvas and CSS scales that part up to the box (which clips the rest), so the drawing buffer
    // is never reallocated (a canvas resize costs SwiftShader ~40 ms).
    this.pixelScale = 1;
    // The scale asked for, applied with the next frame drawn (applyPending): the CSS scale and
    // the part of the buffer drawn must change in the same frame, or the compositor shows the
    // last frame's full-size picture magnified (a platen's corner) or a small one in a corner
    // (issue 31: 6 of 14 frames of a crush on a phone).
    this.wantedScale = 1;
  }

  /** Reads the box's content size (CSS pixels). */
  measure() {
    const b = this.box.getBoundingClientRect();
    const cs = getComputedStyle(this.box);
    this.cssSize = {
      width: Math.max(0, b.width - parseFloat(cs.borderLeftWidth) - parseFloat(cs.borderRightWidth)),
      height: Math.max(0, b.height - parseFloat(cs.borderTopWidth) - parseFloat(cs.borderBottomWidth)),
    };
  }

  /** Gives the drawing buffer the measured size. Setting a canvas dimension, even to its value,
   * resets the drawing buffer: only on change. */
  setCanvasSize() {
    const dpr = window.devicePixelRatio || 1;
    const [w, h] = [Math.max(1, Math.round(this.cssSize.width * dpr)), Math.max(1, Math.round(this.cssSize.height * dpr))];
    if (this.canvas.width !== w) this.canvas.width = w;
    if (this.canvas.height !== h) this.canvas.height = h;
  }

  /** Sizes the canvas and tells the renderer (`lab`, once attached). */
  fit(lab = this.lab) {
    this.lab = lab;
    if (!this.cssSize) this.measure();
    this.setCanvasSize();
    lab.resize(this.cssSize.width, this.cssSize.height, window.devicePixelRatio || 1);
    this.applyPixelScale();
  }

  /** Asks for pixel scale `s` from the next frame on (www/frame.js applies it as it draws). */
  setPixelScale(s) {
    this.wantedScale = s;
  }

  /** Applies the scale asked for, in the frame that draws with it. */
  applyPending() {
    if (this.wantedScale === this.pixelScale) return;
    this.pixelScale = this.wantedScale;
    this.applyPixelScale();
  }

  applyPixelScale() {
    const { canvas, pixelScale } = this;
    const [w, h] = [canvas.width, canvas.height];
    const [rw, rh] = pixelScale === 1 ? [w, h] : [Math.max(1, Math.round(w * pixelScale)), Math.max(1, Math.round(h * pixelScale))];
    this.lab.setRenderSize(rw, rh);
    canvas.style.transform = pixelScale === 1 ? '' : `scale(${w / rw}, ${h / rh})`;
    canvas.dataset.renderWidth = String(rw);
    canvas.dataset.renderHeight = String(rh);
  }
}
