// Number formatting of the page: locale-free on purpose (toPrecision / toExponential, never
// Intl or navigator.language), so a browser with an invalid language tag still shows numbers
// and the page reads the same in every locale. Pure: tests/unit/format.test.mjs.

/** `digits` significant figures; exponent form outside [1e-3, 1e5); '–' for no number. */
export function formatNumber(v, digits = 4) {
  if (v === null || v === undefined || !Number.isFinite(v)) return '–';
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e5 || a < 1e-3) return v.toExponential(digits - 1);
  return Number(v.toPrecision(digits)).toString();
}

/** A value with its unit ('12.5 N'), '–' when it is not a finite number. */
export const formatValue = (v, unit) => (Number.isFinite(v) ? `${formatNumber(v)}${unit ? ' ' + unit : ''}` : '–');
