// The locale guard imported before uPlot (www/locale.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { validLocale, safeLocale } from '../../www/locale.js';

test('locale guard: "C" is not a language tag; a valid fallback is found', () => {
  assert.equal(validLocale('C'), false);
  assert.equal(validLocale('en-US'), true);
  assert.equal(safeLocale('de-DE'), 'de-DE');
  assert.equal(safeLocale('C', ['C', 'fr-FR']), 'fr-FR');
  assert.equal(safeLocale('C', ['C']), 'en');
  assert.equal(safeLocale(undefined, undefined), 'en');
});
