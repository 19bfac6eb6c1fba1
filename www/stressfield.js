// The stress map's wasm (www/pkg-stress/, built with `--features stress`: src/web/stress.rs),
// loaded when the map is first switched on. Its grids are written into the module's memory; this
// reads them as Float32Arrays, copied, so the next call may overwrite the buffer.
import init, * as field from './pkg-stress/tablet_crushing_lab.js';

// The glue is bundled into this module's chunk (www/stress-*.bundle.js, beside this file in www/),
// so its own default URL would not be its folder's: the wasm's, from here.
const WASM = new URL('./pkg-stress/tablet_crushing_lab_bg.wasm', import.meta.url);

let ready = null;

/** The fields' functions once the module is there: `{ discGrid(b, R, n), hertzGrid(ν, cols, rows,
 * rMax, zMax), discAt, hertzAt, hertzMaxShear, hertzMaxShearDepth, arcHalfAngle }`;
 * a grid is a Float32Array of its cells' values (4 a cell for the disc, 5 for Hertz). */
export function loadField() {
  // The single file (tools/dist.mjs) has the module compiled from its own bytes.
  const compiled = typeof window === 'object' ? window.__tabletSimStressWasm : null;
  return (ready ||= Promise.resolve(compiled).then(m => init({ module_or_path: m ?? WASM })).then(wasm => {
    const read = (ptr, n) => new Float32Array(wasm.memory.buffer, ptr, n).slice();
    const side = n => Math.max(2, Math.min(256, Math.round(n)));
    return {
      ...field,
      discGrid: (b, r, n) => read(field.discGrid(b, r, side(n)), 4 * side(n) ** 2),
      hertzGrid: (nu, cols, rows, rMax, zMax) => read(field.hertzGrid(nu, side(cols), side(rows), rMax, zMax), 5 * side(cols) * side(rows)),
    };
  }, error => { ready = null; throw error; }));
}
