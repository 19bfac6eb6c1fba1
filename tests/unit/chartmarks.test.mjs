// The charts' labels (www/chartmarks.js) drawn on a stand-in uPlot: the tags they paint do not
// cover one another (issue 31: on a phone, the yield label covered the validity band's).
import './core.mjs';
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { drawMarkers, drawValidityLabel } from '../../www/chartmarks.js';

globalThis.devicePixelRatio = 1;

/** A plot of 0…50 N by 0…0.75 mm in a `width` × 100 px box; a canvas that records the tags
 * (fillRect) and texts; text 6.5 px per character, as an 11 px sans-serif about is. */
function plot(width, ys) {
  const bbox = { left: 60, top: 10, width, height: 100 };
  const rects = [];
  const ctx = {
    save() {}, restore() {}, beginPath() {}, moveTo() {}, lineTo() {}, closePath() {}, arc() {}, fill() {}, stroke() {},
    setLineDash() {}, fillText() {},
    measureText: text => ({ width: 6.5 * [...text].length }),
    fillRect: (x, y, w, h) => rects.push({ x0: x, y0: y, x1: x + w, y1: y + h }),
  };
  const u = {
    bbox, ctx,
    series: [{}, { show: true }],
    data: [ys.map((_, i) => i), ys],
    valToPos: (v, scale) => (scale === 'x' ? bbox.left + (v / 50) * bbox.width : bbox.top + bbox.height - (v / 0.75) * bbox.height),
  };
  return { u, rects };
}

const overlap = (a, b) => a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;

test('the validity band\'s label moves clear of the yield label, in every language\'s length', () => {
  // A rising curve that ends near the top (the band's label then goes to the bottom, where the
  // yield label of a point near the origin sits), on plots as narrow as a phone's.
  const ys = Array.from({ length: 50 }, (_, i) => 0.014 * i);
  for (const width of [240, 300, 400, 700]) {
    for (const label of ['yield 1.145 N', 'Fließbeginn 1,145 N', 'limite élastique 1,145 N', 'inicio de la fluencia 1,145 N']) {
      const { u, rects } = plot(width, ys);
      const markers = [{ x: 1.145, y: 0.02, label, fill: '#009e73', shape: 'diamond' }];
      drawValidityLabel(u, 9, markers);
      drawMarkers(u, markers);
      // The band's tag is two rects (white, then its colour) at one place; the yield tag one.
      const [band, , yieldTag] = rects;
      assert.ok(band && yieldTag, `${width}: ${rects.length} tags`);
      assert.ok(!overlap(band, yieldTag), `${width} px, '${label}': the band's label ${JSON.stringify(band)} under the yield label ${JSON.stringify(yieldTag)}`);
    }
  }
});

test('without a marker label the band\'s label keeps its corner: at the bottom under a curve that ends high', () => {
  const ys = Array.from({ length: 50 }, (_, i) => 0.014 * i);
  const { u, rects } = plot(300, ys);
  drawValidityLabel(u, 9, []);
  assert.ok(rects[0].y1 > 100, JSON.stringify(rects[0]));
});
