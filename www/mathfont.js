// The math font of the explanation's MathML (Noto Sans Math, SIL OFL; npm @fontsource/noto-sans-math,
// copied to www/vendor by build.sh): without a font with an OpenType MATH table, Chromium and WebKit
// draw brackets and roots one line tall beside a two-line fraction. Cut by tools/mathfont.mjs to the
// characters the explanation's formulas use (28 KB of the 270), and fetched only when the
// explanation first opens, never on the first load; style.css names it first in the
// math font stack, and where it cannot load (the single-file copy) the system's math fonts serve.

let requested = false;

/** Loads the math font once (the explanation opened). */
export function loadMathFont() {
  if (requested || typeof FontFace !== 'function') return;
  requested = true;
  try {
    const face = new FontFace('Lab Math', `url(${new URL('vendor/noto-sans-math.woff2', import.meta.url)}) format("woff2")`);
    document.fonts.add(face);
    face.load().catch(() => document.fonts.delete(face));
  } catch { /* no module URL (the single-file copy): the system's math fonts */ }
}
