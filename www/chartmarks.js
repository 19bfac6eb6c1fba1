// What the charts draw into their canvas besides the curves: the point markers (yield, current,
// the breaking force's ✕), the dashed line at the breaking force and the validity band.
import { COLOR } from './palette.js';
import { t } from './i18n.js';

/** Draws one marker (circle or diamond, white rim) at canvas pixel (x, y); `scale` = device pixels per CSS pixel. */
export function drawMarker(ctx, x, y, p, scale = devicePixelRatio) {
  ctx.save();
  ctx.beginPath();
  ctx.fillStyle = p.fill;
  ctx.strokeStyle = '#ffffff';
  ctx.lineWidth = 2 * scale;
  const r = (p.r || 5) * scale;
  if (p.shape === 'cross') {
    // An ✕ with a white rim: drawn twice, wide in white, then narrow in its colour.
    const d = r * 0.85;
    const cross = () => { ctx.beginPath(); ctx.moveTo(x - d, y - d); ctx.lineTo(x + d, y + d); ctx.moveTo(x + d, y - d); ctx.lineTo(x - d, y + d); };
    ctx.lineCap = 'round';
    ctx.lineWidth = 5 * scale; cross(); ctx.stroke();
    ctx.strokeStyle = p.fill; ctx.lineWidth = 2.5 * scale; cross(); ctx.stroke();
    ctx.restore();
    return;
  }
  if (p.shape === 'diamond') {
    ctx.moveTo(x, y - r); ctx.lineTo(x + r, y); ctx.lineTo(x, y + r); ctx.lineTo(x - r, y); ctx.closePath();
  } else {
    ctx.arc(x, y, r, 0, 2 * Math.PI);
  }
  ctx.fill();
  ctx.stroke();
  ctx.restore();
}

// Markers that change with the curves only (yield points): drawn into the chart canvas.
export function drawMarkers(u, points) {
  for (const p of points) {
    if (!Number.isFinite(p.x) || !Number.isFinite(p.y)) continue;
    const x = u.valToPos(p.x, 'x', true);
    const y = u.valToPos(p.y, p.scale || 'y', true);
    drawMarker(u.ctx, x, y, p);
    if (p.label) drawLabel(u, x, y, p);
  }
}

// A marker's label ('yield 1.145 N') beside it, clear of its curve: the labelled points (yield
// points) sit on rising curves, which run below a point to its left and above it to its right,
// so the label goes above and to the left where it fits, else below and to the right. On a
// white tag, so that another series passing under it cannot cut it.
function drawLabel(u, x, y, p) {
  const ctx = u.ctx;
  ctx.save();
  ctx.font = `${11 * devicePixelRatio}px system-ui, sans-serif`;
  const at = labelPlace(u, x, y, p.label);
  tagText(ctx, p.label, at.tx, at.ty, at.align, ['rgba(255, 255, 255, 0.85)'], p.fill);
  ctx.restore();
}

/** Where drawLabel puts the label `text` of the point at canvas (x, y), the 11 px font set:
 * its text's anchor and its tag's box. */
function labelPlace(u, x, y, text) {
  const { left, top, height } = u.bbox;
  const px = devicePixelRatio;
  const w = u.ctx.measureText(text).width;
  const gap = 8 * px;
  const onLeft = x - gap - w >= left;
  const tx = onLeft ? x - gap : x + gap;
  // The text's baseline: the glyphs span about 10 px above it and 3 below.
  const ty = onLeft ? Math.max(top + 12 * px, y - gap) : Math.min(top + height - 4 * px, y + gap + 10 * px);
  const align = onLeft ? 'right' : 'left';
  return { tx, ty, align, box: tagBox(text, tx, ty, align, w) };
}

/** The tag tagText draws behind `text` (its width `w`) at (tx, ty). */
function tagBox(text, tx, ty, align, w) {
  const px = devicePixelRatio;
  const x0 = align === 'right' ? tx - w - 2 * px : tx - 2 * px;
  return { x0, y0: ty - 10 * px, x1: x0 + w + 4 * px, y1: ty + 3 * px };
}

const overlap = (a, b) => a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;

// `text` at (tx, ty) aligned `align`, on a tag filled with each of `fills` in turn (11 px font
// set): a curve passing under it cannot cut it.
function tagText(ctx, text, tx, ty, align, fills, color) {
  const b = tagBox(text, tx, ty, align, ctx.measureText(text).width);
  for (const fill of fills) {
    ctx.fillStyle = fill;
    ctx.fillRect(b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0);
  }
  ctx.textAlign = align;
  ctx.fillStyle = color;
  ctx.fillText(text, tx, ty);
}

// The breaking force (diametral test): a dashed line across the plot at F_b, labelled; the
// curves end there.
export function drawBreaking(u, mark, markers) {
  if (!mark || !Number.isFinite(mark.x)) return;
  const { left, top, width, height } = u.bbox;
  const x = u.valToPos(mark.x, 'x', true);
  if (x < left || x > left + width) return;
  const ctx = u.ctx;
  const px = devicePixelRatio;
  ctx.save();
  ctx.strokeStyle = COLOR.breaking;
  ctx.setLineDash([5 * px, 4 * px]);
  ctx.lineWidth = px;
  ctx.beginPath(); ctx.moveTo(x, top); ctx.lineTo(x, top + height); ctx.stroke();
  ctx.fillStyle = COLOR.breaking;
  ctx.font = `${11 * px}px system-ui, sans-serif`;
  // The label on the side of the line with more room, at the top unless the curve ends there.
  const right = x < left + width / 2;
  const end = markers.find(m => m.shape === 'cross' && Number.isFinite(m.y));
  const endY = end ? u.valToPos(end.y, 'y', true) : top + height;
  const y = endY < top + 0.4 * height ? top + height - 6 * px : top + 13 * px;
  ctx.textAlign = right ? 'left' : 'right';
  ctx.fillText(mark.label, x + (right ? 4 : -4) * px, y);
  ctx.restore();
}

// The force range where the core flags the law (validity), shaded under the curves.
export function drawValidity(u, limit) {
  const x0 = validityStart(u, limit);
  if (x0 === null) return;
  const { top, left, width, height } = u.bbox;
  const ctx = u.ctx;
  ctx.save();
  ctx.fillStyle = COLOR.validityFill;
  ctx.fillRect(x0, top, left + width - x0, height);
  ctx.strokeStyle = COLOR.validityLine;
  ctx.setLineDash([4 * devicePixelRatio, 3 * devicePixelRatio]);
  ctx.lineWidth = devicePixelRatio;
  ctx.beginPath(); ctx.moveTo(x0, top); ctx.lineTo(x0, top + height); ctx.stroke();
  ctx.restore();
}

// The band's label, over the curves: in the band's top right corner unless a curve ends in the
// plot's upper third (a rising one), then at the bottom; in the other corner where a marker's
// label (`markers`: drawn after it) would cover it there (issue 31: 'Fließbeginn 1,145 N' over
// 'außerhalb kleiner Dehnungen' on a phone). On a tag of the band's colour, so that a curve
// ending in both thirds passes under it rather than through it.
export function drawValidityLabel(u, limit, markers = []) {
  if (validityStart(u, limit) === null) return;
  const { left, top, width, height } = u.bbox;
  const ctx = u.ctx;
  const px = devicePixelRatio;
  const ends = u.series.slice(1).flatMap((s, k) => {
    if (s.show === false) return [];
    const ys = u.data[k + 1] ?? [];
    for (let j = ys.length - 1; j >= 0; j--) if (Number.isFinite(ys[j])) return [u.valToPos(ys[j], s.scale ?? 'y', true)];
    return [];
  });
  const atBottom = ends.some(y => y < top + height / 3);
  const [bottom, upper] = [top + height - 5 * px, top + 13 * px];
  const label = t('ui.validity_band');
  ctx.save();
  ctx.font = `${11 * px}px system-ui, sans-serif`;
  const tx = left + width - 4 * px;
  const w = ctx.measureText(label).width;
  const taken = markers.filter(m => m.label && Number.isFinite(m.x) && Number.isFinite(m.y))
    .map(m => labelPlace(u, u.valToPos(m.x, 'x', true), u.valToPos(m.y, m.scale || 'y', true), m.label).box);
  const free = ty => !taken.some(b => overlap(b, tagBox(label, tx, ty, 'right', w)));
  const ty = [atBottom ? bottom : upper, atBottom ? upper : bottom].find(free) ?? (atBottom ? bottom : upper);
  // The band's own colour, made opaque: its translucent fill over the chart's white.
  tagText(ctx, label, tx, ty, 'right', ['#ffffff', COLOR.validityFill], COLOR.validityText);
  ctx.restore();
}

/** Where the validity band starts on the canvas, or null when it is not in the plot. */
function validityStart(u, limit) {
  if (!Number.isFinite(limit)) return null;
  const { left, width } = u.bbox;
  const x0 = Math.max(left, u.valToPos(limit, 'x', true));
  return x0 >= left + width ? null : x0;
}
