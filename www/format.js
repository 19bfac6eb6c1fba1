// Number formatting of the page: toPrecision / toExponential, never Intl at format time (a
// browser with an invalid language tag still shows numbers), with the page's decimal mark: '.'
// in English, ',' where the page's language writes one (www/i18n.js asks Intl once and sets it
// here). No digit grouping: 12345,6 reads the same in every locale. Pure apart from the mark:
// tests/unit/format.test.mjs.

let mark = '.';

/** Sets the decimal mark ('.' or ','). */
export function setDecimalMark(m) {
  mark = m === ',' ? ',' : '.';
}

export const decimalMark = () => mark;

/** A canonical number text ('0.05806', '1.5e-7') with the page's decimal mark. */
export const localize = text => (mark === '.' ? text : text.replace('.', mark));

/** `digits` significant figures; exponent form outside [1e-3, 1e5); '–' for no number. Trailing
 * zeros go (a readout says 4.17 MPa) unless `keepZeros` (a table's column, whose numbers then
 * all show the same precision: 4.170 under 3.962). */
export function formatNumber(v, digits = 4, keepZeros = false) {
  if (v === null || v === undefined || !Number.isFinite(v)) return '–';
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e5 || a < 1e-3) return localize(v.toExponential(digits - 1));
  const text = v.toPrecision(digits);
  // Where it rounds to 10^digits or more toPrecision writes an exponent; the plain digits have no
  // zeros to keep.
  return localize(keepZeros && !text.includes('e') ? text : Number(text).toString());
}

/** A parameter's typed field as it shows a value: 6 significant digits (as a typed number is
 * echoed, src/text.rs typed_number), shortest form, the page's mark; the state and the link keep
 * the exact value (a clamp to 439.822971502571 N shows 439.823). Pure but for the mark. */
export const fieldNumber = v => (Number.isFinite(v) ? localize(String(Number(v.toPrecision(6)))) : '');

/** `decimals` digits after the mark ('20,2'). */
export const formatFixed = (v, decimals) => (Number.isFinite(v) ? localize(v.toFixed(decimals)) : '–');

/** A value with its unit ('12.5 N'), '–' when it is not a finite number. */
export const formatValue = (v, unit) => (Number.isFinite(v) ? `${formatNumber(v)}${unit ? ' ' + unit : ''}` : '–');
