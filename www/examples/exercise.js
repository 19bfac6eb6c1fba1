// The checks of the example exercise (www/examples/course.html): pure, tests/unit/protocol.test.mjs.

export const PRESET = 'kostrolith-sphere';
// 0.06 mm, as www/exercises/kostrolith-yield.json asks: the slider reaches it (its 5 N end
// flattens the sphere by about 0.09 mm; 0.1 mm needed 6.24 N, past it: issue 32).
export const TARGET_MM = 0.06;
export const TOLERANCE_MM = 0.005;

/** A number typed by a student: '12.5', '12,5', ' 12.5 N ' → 12.5; NaN for anything else. */
export function parseAnswer(text) {
  const t = String(text).trim().replace(/\s*N$/i, '').replace(',', '.');
  return t === '' ? NaN : Number(t);
}

/** Task 1: the answer (N) against the state's yield force, within 2 %: [feedback, 'right' | 'wrong']. */
export function checkYield(state, answer) {
  if (state.params.preset !== PRESET) return ['The lab shows another material: choose "Kostrolith sphere" again and check once more.', 'wrong'];
  if (!Number.isFinite(answer)) return ['Type a force in N, e.g. 1.5.', 'wrong'];
  const truth = state.outputs.yield_force_n;
  if (Math.abs(answer - truth) <= 0.02 * truth) return [`Right: the sphere starts to yield at about ${truth.toPrecision(3)} N.`, 'right'];
  return [`Not yet: ${answer} N is ${answer < truth ? 'below' : 'above'} the yield force. Watch where the regime changes from elastic.`, 'wrong'];
}

/** Task 2: is the state's flattening TARGET_MM (± TOLERANCE_MM) on the Kostrolith sphere? */
export const isFlattened = state => state.params.preset === PRESET
  && Math.abs(state.outputs.displacement_mm - TARGET_MM) <= TOLERANCE_MM;
