// Number formatting (www/format.js).
import './core.mjs';
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { formatNumber, formatValue, fieldNumber, setDecimalMark } from '../../www/format.js';
import { readoutText } from '../../www/readouts.js';

test('four significant figures by default, trailing zeros dropped', () => {
  assert.equal(formatNumber(1234.5678), '1235');
  assert.equal(formatNumber(0.1234567), '0.1235');
  assert.equal(formatNumber(2.5), '2.5');
  assert.equal(formatNumber(-12.3456), '-12.35');
  assert.equal(formatNumber(3.14159, 3), '3.14');
});

test('a table column keeps its trailing zeros, so its numbers show one precision', () => {
  assert.equal(formatNumber(4.17, 4, true), '4.170');
  assert.equal(formatNumber(3.9624, 4, true), '3.962');
  assert.equal(formatNumber(200, 4, true), '200.0');
  assert.equal(formatNumber(0.05, 3, true), '0.0500');
  // From 10^digits there are no decimals: the plain digits, not toPrecision's exponent.
  assert.equal(formatNumber(12345.6, 4, true), '12350');
  assert.equal(formatNumber(9999.7, 4, true), '10000');
  assert.equal(formatNumber(123456, 4, true), '123500');
  assert.equal(formatNumber(1234567, 4, true), '1.235e6');
  assert.equal(formatNumber(2e-7, 3, true), '2.00e-7');
  setDecimalMark(',');
  try { assert.equal(formatNumber(4.17, 4, true), '4,170'); } finally { setDecimalMark('.'); }
});

test('exponent form from 1e6 and below 1e-4, as the core writes numbers (src/text.rs format_number)', () => {
  // issue 31: the page wrote 1.000e+5 MPa where the API and the CSV said 100000 MPa.
  assert.equal(formatNumber(100000), '100000');
  assert.equal(formatNumber(123456), '123500');
  assert.equal(formatNumber(4.295e9), '4.295e9');
  assert.equal(formatNumber(0.000123456), '0.0001235');
  assert.equal(formatNumber(0.0000123456), '1.235e-5');
  assert.equal(formatNumber(-2e-7, 2), '-2e-7');
  // Just below the exponent threshold, rounding to four figures reaches it: exponent form.
  assert.equal(formatNumber(999999), '1e6');
  // At most 6 significant digits, whatever is asked.
  assert.equal(formatNumber(Math.PI, 17), '3.14159');
});

test('zero, and no number', () => {
  assert.equal(formatNumber(0), '0');
  assert.equal(formatNumber(-0), '0');
  for (const v of [null, undefined, NaN, Infinity, -Infinity]) assert.equal(formatNumber(v), '–');
});

test('values with units, readouts with text values', () => {
  assert.equal(formatValue(12.5, 'N'), '12.5 N');
  assert.equal(formatValue(12.5, ''), '12.5');
  assert.equal(formatValue(null, 'N'), '–');
  // Readouts as the core gives them (state.readouts).
  const mm = { unit: 'mm', digits: 4 };
  assert.equal(readoutText({ value: 0.5 }, mm), '0.5 mm');
  assert.equal(readoutText({ value: 2000 }, { unit: '', digits: 4 }), '2000');
  assert.equal(readoutText({ value: 0.123456 }, { unit: 'N', digits: 3 }), '0.123 N');
  assert.equal(readoutText({ value: 'elastic-plastic', text: 'elastic–plastic' }, { unit: '' }), 'elastic–plastic');
  assert.equal(readoutText({ value: null }, mm), '–');
});

test('formatting does not depend on the locale, even an invalid one', () => {
  const desc = Object.getOwnPropertyDescriptor(globalThis, 'navigator');
  try {
    Object.defineProperty(globalThis, 'navigator', { value: { language: 'C', languages: ['C'] }, configurable: true });
    assert.equal(formatNumber(1234.5678), '1235');
    assert.equal(formatNumber(0.5), '0.5');
  } finally {
    if (desc) Object.defineProperty(globalThis, 'navigator', desc); else delete globalThis.navigator;
  }
});

test('a typed field shows 6 significant digits, in the page\'s mark', () => {
  assert.equal(fieldNumber(439.822971502571), '439.823');
  assert.equal(fieldNumber(0.048278795001384045), '0.0482788');
  assert.equal(fieldNumber(3), '3');
  assert.equal(fieldNumber(1.5e-7), '1.5e-7');
  assert.equal(fieldNumber(NaN), '');
  setDecimalMark(',');
  try { assert.equal(fieldNumber(2.5), '2,5'); } finally { setDecimalMark('.'); }
});
