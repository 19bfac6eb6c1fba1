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

// A marker's label ('yield 1.145 N') beside it, on the side with room, inside the plot.
function drawLabel(u, x, y, p) {
  const { left, top, width } = u.bbox;
  const ctx = u.ctx;
  const px = devicePixelRatio;
  ctx.save();
  ctx.font = `${11 * px}px system-ui, sans-serif`;
  ctx.fillStyle = p.fill;
  const right = x < left + width / 2;
  ctx.textAlign = right ? 'left' : 'right';
  const ty = Math.max(top + 12 * px, y - 8 * px);
  ctx.lineWidth = 3 * px;
  ctx.strokeStyle = '#ffffff';
  ctx.strokeText(p.label, x + (right ? 8 : -8) * px, ty);
  ctx.fillText(p.label, x + (right ? 8 : -8) * px, ty);
  ctx.restore();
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
  if (!Number.isFinite(limit)) return;
  const { left, top, width, height } = u.bbox;
  const x0 = Math.max(left, u.valToPos(limit, 'x', true));
  if (x0 >= left + width) return;
  const ctx = u.ctx;
  ctx.save();
  ctx.fillStyle = COLOR.validityFill;
  ctx.fillRect(x0, top, left + width - x0, height);
  ctx.strokeStyle = COLOR.validityLine;
  ctx.setLineDash([4 * devicePixelRatio, 3 * devicePixelRatio]);
  ctx.lineWidth = devicePixelRatio;
  ctx.beginPath(); ctx.moveTo(x0, top); ctx.lineTo(x0, top + height); ctx.stroke();
  ctx.fillStyle = COLOR.validityText;
  ctx.font = `${11 * devicePixelRatio}px system-ui, sans-serif`;
  ctx.textAlign = 'right';
  ctx.fillText(t('ui.validity_band'), left + width - 4 * devicePixelRatio, top + 13 * devicePixelRatio);
  ctx.restore();
}
