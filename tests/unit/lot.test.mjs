// The batch (lot) number's rule (www/teach/lot.js, issue 33 §5): what is kept of what a link or
// the panel's field gives, and when the page must say so.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readLot, lotArgs, LOT_MAX_CHARS, LOT_PUNCTUATION } from '../../www/teach/lot.js';
import { EN_BATCH } from '../../www/i18n/en-batch.js';

test('a plain batch number is kept as typed, its white space tidied without a word', () => {
  for (const given of ['L-2026/118', 'B#47.3', 'Charge 12 (A)', 'Lot: 7+1', 'Ex_3', '  K 9  ']) {
    assert.deepEqual(readLot(given), { lot: given.trim(), cleaned: false }, given);
  }
  assert.deepEqual(readLot('A \t  B\n7'), { lot: 'A B 7', cleaned: false });
  for (const none of ['', null, undefined]) assert.deepEqual(readLot(none), { lot: '', cleaned: false });
});

test('what a batch number cannot hold is left out, and said', () => {
  const cases = [
    ['<b>L1</b>', 'bL1/b'], // markup: the report is text
    ['L"1\'', 'L1'],
    ['=HYPERLINK("x")', 'HYPERLINK(x)'], // a spreadsheet formula: its opening punctuation goes
    ['+1-2', '1-2'],
    ['-- 5', '5'],
    ['@L9', 'L9'],
    ['L\u00079\u{1F600}', 'L9'], // a control character, an emoji
    ['Übung α1', 'bung 1'], // ASCII only: a code for labels and scanners
    ['B,2;3', 'B23'], // the CSV's separators: a field never needs quoting
    ['---', ''],
  ];
  for (const [given, lot] of cases) assert.deepEqual(readLot(given), { lot, cleaned: true }, given);
});

test('a long one is cut at the limit, on no trailing space, and a huge one costs nothing', () => {
  const { lot, cleaned } = readLot('A'.repeat(LOT_MAX_CHARS + 5));
  assert.equal(lot.length, LOT_MAX_CHARS);
  assert.equal(cleaned, true);
  assert.equal(readLot(`${'A'.repeat(LOT_MAX_CHARS - 1)} B`).lot, 'A'.repeat(LOT_MAX_CHARS - 1));
  assert.deepEqual(readLot('A'.repeat(LOT_MAX_CHARS)), { lot: 'A'.repeat(LOT_MAX_CHARS), cleaned: false });
  assert.deepEqual(readLot('x'.repeat(1_000_000)), { lot: 'x'.repeat(LOT_MAX_CHARS), cleaned: true });
});

test('the sentence says the rule the reader applies and quotes at most 40 characters', () => {
  const args = lotArgs('x'.repeat(100), 'x'.repeat(LOT_MAX_CHARS));
  assert.equal(args.given, `${'x'.repeat(40)}…`);
  const english = EN_BATCH['ui.batch_lot_cleaned'].replace(/\{(\w+)\}/g, (m, k) => args[k]);
  assert.match(english, new RegExp(`at most ${LOT_MAX_CHARS} characters`));
  for (const c of LOT_PUNCTUATION) assert.ok(english.includes(c), c);
});
