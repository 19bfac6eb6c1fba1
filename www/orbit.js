// Orbit and zoom of the 3D view: pointer (mouse, pen, touch; two fingers pinch), wheel when the
// view has focus, keyboard. The ranges are the Rust parameter table's rows az, el and zoom.

/** { az, el, zoom: [min, max] } from the parameter rows (lab.schema().params). Pure. */
export function orbitRanges(table) {
  const range = key => {
    const row = table.find(r => r.key === key);
    if (!row || !Number.isFinite(row.min) || !Number.isFinite(row.max)) throw new Error(`no range for ${key} in the parameter table`);
    return [row.min, row.max];
  };
  return { az: range('az'), el: range('el'), zoom: range('zoom') };
}

/** The view after turning `params` by dAz, dEl (degrees) and zooming by `zoomFactor`: the
 * azimuth wraps round its range, elevation and zoom are clamped to theirs. Pure. */
export function orbitStep(params, dAz, dEl, zoomFactor, ranges) {
  const [a0, a1] = ranges.az;
  const span = a1 - a0;
  const az = ((params.az + dAz - a0) % span + span) % span + a0;
  const el = Math.max(ranges.el[0], Math.min(ranges.el[1], params.el + dEl));
  const zoom = Math.max(ranges.zoom[0], Math.min(ranges.zoom[1], params.zoom * zoomFactor));
  return { az: Number(az.toFixed(1)), el: Number(el.toFixed(1)), zoom: Number(zoom.toPrecision(3)) };
}

const KEY_MOVES = step => ({
  ArrowLeft: [-step, 0, 1], ArrowRight: [step, 0, 1], ArrowUp: [0, step, 1], ArrowDown: [0, -step, 1],
  '+': [0, 0, 1.1], '=': [0, 0, 1.1], '-': [0, 0, 1 / 1.1],
});

/** Turns the view on `canvas`: `orbitBy(dAz, dEl, zoomFactor)` applies the change. */
export function attachOrbit(canvas, orbitBy) {
  let drag = null;
  const pointers = new Map();
  canvas.addEventListener('pointerdown', e => {
    canvas.focus();
    canvas.setPointerCapture(e.pointerId);
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    drag = { x: e.clientX, y: e.clientY };
  });
  canvas.addEventListener('pointermove', e => {
    if (!pointers.has(e.pointerId)) return;
    const prev = pointers.get(e.pointerId);
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      const others = [...pointers.entries()].find(([id]) => id !== e.pointerId)[1];
      const d0 = Math.hypot(prev.x - others.x, prev.y - others.y);
      const d1 = Math.hypot(a.x - b.x, a.y - b.y);
      if (d0 > 0) orbitBy(0, 0, d1 / d0);
      return;
    }
    if (!drag) return;
    orbitBy(-(e.clientX - drag.x) * 0.5, (e.clientY - drag.y) * 0.5, 1);
    drag = { x: e.clientX, y: e.clientY };
  });
  // When one finger of a pinch lifts, the other carries on orbiting from where it is.
  const endPointer = e => {
    pointers.delete(e.pointerId);
    const rest = [...pointers.values()][0];
    drag = rest ? { ...rest } : null;
  };
  canvas.addEventListener('pointerup', endPointer);
  canvas.addEventListener('pointercancel', endPointer);
  canvas.addEventListener('wheel', e => {
    if (document.activeElement !== canvas) return; // the page scrolls unless the view has focus
    e.preventDefault();
    orbitBy(0, 0, Math.exp(-e.deltaY * 0.001));
  }, { passive: false });
  canvas.addEventListener('keydown', e => {
    const m = KEY_MOVES(e.shiftKey ? 15 : 5)[e.key];
    if (!m) return;
    e.preventDefault();
    orbitBy(...m);
  });
}
