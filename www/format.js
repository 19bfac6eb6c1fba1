// Number formatting of the page: the core's one rule (src/text.rs format_number), never Intl at
// format time (a browser with an invalid language tag still shows numbers), with the page's
// decimal mark: '.' in English, ',' where the page's language writes one (www/i18n.js asks Intl
// once and sets it here). No digit grouping: 12345,6 reads the same in every locale. Pure apart
// from the mark and the installed rule: tests/unit/format.test.mjs.

let mark = '.';

/** Sets the decimal mark ('.' or ','). */
export function setDecimalMark(m) {
  mark = m === ',' ? ',' : '.';
}

export const decimalMark = () => mark;

/** A canonical number text ('0.05806', '1.5e-7') with the page's decimal mark. */
export const localize = text => (mark === '.' ? text : text.replace('.', mark));

/** The core's rule (src/text.rs format_number, format_fixed): `setNumberRule` installs the
 * module's exports when it has loaded, so that the page, the API and the notices write every
 * number alike. Before that (a page whose core failed to load shows no results) the plain
 * shortest form stands in. */
let rule = {
  number: (v, digits) => String(Number(v.toPrecision(Math.min(6, Math.max(1, digits))))),
  fixed: (v, decimals) => v.toFixed(decimals),
};

/** Installs the core's `{ number(v, digits, keepZeros), fixed(v, decimals) }`. */
export function setNumberRule(core) {
  rule = core;
}

/** `digits` significant figures (at most 6); exponent form outside [1e-4, 1e6); '–' for no
 * number. Trailing zeros go (a readout says 4.17 MPa) unless `keepZeros` (a table's column,
 * whose numbers then all show the same precision: 4.170 under 3.962). */
export function formatNumber(v, digits = 4, keepZeros = false) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return '–';
  return localize(rule.number(v, digits, keepZeros));
}

/** A parameter's typed field as it shows a value: 6 significant digits (as a typed number is
 * echoed), the page's mark; the state and the link keep the exact value (a clamp to
 * 439.822971502571 N shows 439.823). */
export const fieldNumber = v => (typeof v === 'number' && Number.isFinite(v) ? formatNumber(v, 6) : '');

/** `decimals` digits after the mark ('20,2'). */
export const formatFixed = (v, decimals) => (typeof v === 'number' && Number.isFinite(v) ? localize(rule.fixed(v, decimals)) : '–');

/** A value with its unit ('12.5 N'), '–' when it is not a finite number. */
export const formatValue = (v, unit) => (Number.isFinite(v) ? `${formatNumber(v)}${unit ? ' ' + unit : ''}` : '–');
