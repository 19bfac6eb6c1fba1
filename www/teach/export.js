// Exports: CSV of the curves and state, CSV of a batch of tablets, OBJ/STL of the solid, OBJ of the boundary curves, PNG of
// the 3D view and of the charts. Files named after the state.
import { el, download } from '../dom.js';
import { decimalMark } from '../format.js';
import { t, errorText } from '../i18n.js';
import { drawMarker } from '../chartmarks.js';
import { showNotices } from '../notices.js';

// One image of the chart canvases side by side, with captions, current points and legends.
function chartsImage(parts) {
  const dpr = devicePixelRatio;
  const pad = 8 * dpr;
  const titleH = 22 * dpr;
  const lineH = 16 * dpr;
  const w = parts.reduce((s, p) => s + p.canvas.width, 0) + pad * (parts.length + 1);
  const legendH = Math.max(...parts.map(p => p.legend.length)) * lineH;
  const h = Math.max(...parts.map(p => p.canvas.height)) + titleH + legendH + 2 * pad;
  const out = el('canvas');
  out.width = w; out.height = h;
  const g = out.getContext('2d');
  g.fillStyle = '#ffffff'; g.fillRect(0, 0, w, h);
  g.fillStyle = '#000000'; g.font = `600 ${14 * dpr}px system-ui, sans-serif`;
  let x = pad;
  for (const p of parts) {
    g.fillText(p.caption, x, pad + 14 * dpr);
    g.drawImage(p.canvas, x, pad + titleH);
    for (const q of p.points) drawMarker(g, x + q.px, pad + titleH + q.py, q);
    g.font = `${12 * dpr}px system-ui, sans-serif`;
    p.legend.forEach((l, k) => {
      const y = pad + titleH + p.canvas.height + k * lineH;
      g.fillStyle = l.color || '#000000';
      g.fillRect(x, y + 4 * dpr, 14 * dpr, 4 * dpr);
      g.fillStyle = '#000000';
      g.fillText(l.label, x + 20 * dpr, y + 10 * dpr);
    });
    g.font = `600 ${14 * dpr}px system-ui, sans-serif`;
    x += p.canvas.width + pad;
  }
  return out;
}

const pngOf = canvas => new Promise(res => canvas.toBlob(res, 'image/png'));

/** A file's content as a Blob, or an error that says why there is none: an export that failed
 * or came out empty downloads nothing. */
async function contentOf(make, type) {
  const data = await make();
  const blob = data instanceof Blob ? data : new Blob([data ?? ''], { type });
  if (!blob.size) throw new Error('it came out empty');
  return blob;
}

/** Wires the [data-export] buttons. */
/** Downloads the export `kind` (a button's data-export) of the app's current state. */
export async function runExport(app, kind) {
  const { lab, canvas } = app;
  // The core names the files (src/export.rs file_stem), without what the link hides.
  const name = () => lab.fileStem('state');
  // [file name suffix, MIME type, content, file name stem (else `name`)]
  const exporters = {
    // Where the page's language writes a decimal comma: ';' between fields and decimal commas.
    csv: ['.csv', 'text/csv', () => lab.exportCsv(decimalMark() === ',')],
    // The core's batch CSV (null without a batch: nothing is downloaded, a notice says why).
    'batch-csv': ['.csv', 'text/csv', () => lab.exportBatchCsv(decimalMark() === ',', app.lot || null), () => lab.fileStem('batch')],
    // The kept batch (keep=), recomputed by the core from its parameters; its material named.
    'kept-batch-csv': ['.csv', 'text/csv', () => lab.exportKeptBatchCsv(app.keys.get('keep') ?? '', decimalMark() === ','), () => lab.fileStem('kept', app.keys.get('keep') ?? '')],
    obj: ['-solid.obj', 'model/obj', () => lab.exportObj()],
    stl: ['-solid.stl', 'model/stl', () => lab.exportStl()],
    'curves-obj': ['-curves.obj', 'model/obj', () => lab.exportCurvesObj()],
    // The context keeps its drawing buffer (preserveDrawingBuffer), so the last frame is there.
    'png-view': ['-3d.png', 'image/png', () => pngOf(canvas)],
    'png-charts': ['-charts.png', 'image/png', () => pngOf(chartsImage(app.charts.canvases()))],
  };
  const [suffix, type, make, stem = name] = exporters[kind];
  try {
    download(`${stem()}${suffix}`, await contentOf(make, type));
  } catch (e) {
    showNotices([{ key: 'export', message: t('ui.export_failed', { kind, error: errorText(e) }) }]);
  }
}
