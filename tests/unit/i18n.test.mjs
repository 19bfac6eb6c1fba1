// The page's language and number forms (www/i18n.js, www/format.js): pure parts.
import './core.mjs';
import { test, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { pickLanguage, baseLanguage, canonicalNumber, fill, formatArg, decimalMarkOf, t, setLanguage, noticeText, shellNotice } from '../../www/i18n.js';
import { formatNumber, setDecimalMark } from '../../www/format.js';
import { EN } from '../../www/i18n/en.js';
import { loadCatalogue } from '../../www/i18n.js';

// The shell's English, as an English page (or one whose catalogue failed) loads it.
await loadCatalogue('en');

afterEach(() => { setLanguage('en', {}); setDecimalMark('.'); });

test('the link\'s lang= wins; unknown or invalid tags give English and are refused', () => {
  assert.deepEqual(pickLanguage('de', ['fr']), { lang: 'de', fromLink: true, refused: null });
  assert.deepEqual(pickLanguage('es-MX', []), { lang: 'es', fromLink: true, refused: null });
  assert.deepEqual(pickLanguage('xx-???', ['de']), { lang: 'en', fromLink: true, refused: 'xx-???' });
  assert.deepEqual(pickLanguage('pt', ['de']), { lang: 'en', fromLink: true, refused: 'pt' });
  assert.deepEqual(pickLanguage('', ['de']), { lang: 'en', fromLink: true, refused: '' });
});

test('without lang= the first of the browser\'s languages the page has; invalid tags are skipped', () => {
  assert.equal(pickLanguage(null, ['pt-BR', 'fr-CA', 'de']).lang, 'fr');
  assert.deepEqual(pickLanguage(null, ['C']), { lang: 'en', fromLink: false, refused: null });
  assert.equal(pickLanguage(null, ['C', 'de-AT']).lang, 'de');
  assert.equal(pickLanguage(undefined, undefined).lang, 'en');
  assert.equal(baseLanguage('C'), null);
  assert.equal(baseLanguage('FR-ca'), 'fr');
});

test('the decimal mark is Intl\'s: a comma in de, es and fr, a dot in English', () => {
  assert.equal(decimalMarkOf('en'), '.');
  for (const l of ['de', 'es', 'fr']) assert.equal(decimalMarkOf(l), ',', l);
  assert.equal(decimalMarkOf('C'), '.');
});

test('numbers with the page\'s mark: 0,05806 mm, exponent forms too, no digit grouping', () => {
  setDecimalMark(',');
  assert.equal(formatNumber(0.058061), '0,05806');
  assert.equal(formatNumber(123456), '123500');
  assert.equal(formatNumber(4.295e9), '4,295e9');
  assert.equal(formatNumber(12345.6, 6), '12345,6');
  assert.equal(formatArg({ number: 20.24, decimals: 1 }), '20,2');
  assert.equal(formatArg({ number: 1.5, unit: 'MPa' }), '1,5 MPa');
  assert.equal(formatArg({ number: 0, unit: '' }), '0');
  // A notice's numbers to 4 significant digits, as the core's English; what was typed as typed.
  assert.equal(formatArg({ number: 113.09733552923255, unit: 'N' }), '113,1 N');
  assert.equal(formatArg(2.5000001), '2,5');
  assert.equal(formatArg({ typed: 150.123456789, unit: 'N' }), '150,123 N');
  assert.equal(formatArg({ typed: 2.5, unit: '' }), '2,5');
  setDecimalMark('.');
  assert.equal(formatNumber(0.058061), '0.05806');
});

test('a typed decimal comma is read as a dot where the language writes one; anything else passes', () => {
  assert.equal(canonicalNumber('1,5', ','), '1.5');
  assert.equal(canonicalNumber(' ,25 ', ','), '.25');
  assert.equal(canonicalNumber('1,5e-3', ','), '1.5e-3');
  assert.equal(canonicalNumber('1.5', ','), '1.5');
  assert.equal(canonicalNumber('1,234,5', ','), '1,234,5', 'two commas: the core says what it kept');
  assert.equal(canonicalNumber('1,5', '.'), '1,5', 'English: a comma is no decimal mark');
  assert.equal(canonicalNumber('abc', ','), 'abc');
});

test('templates: {name}s filled from objects or pairs, unknown ones kept; the catalogue, then English', () => {
  assert.equal(fill('{a} and {b} {c}', { a: 1.5, b: 'x' }), '1.5 and x {c}');
  assert.equal(fill('{a}', [['a', { number: 2, unit: 'N' }]]), '2 N');
  setLanguage('de', { 'ui.dismiss': 'Schließen', 'notice.show_unknown': 'show: „{name}“ unbekannt' });
  assert.equal(t('ui.dismiss'), 'Schließen');
  assert.equal(t('ui.link_copied'), EN['ui.link_copied'], 'a missing id reads in English');
  assert.equal(t('no.such', null, 'fallback'), 'fallback');
  const n = shellNotice('show', 'show_unknown', { name: 'x', panels: 'play' });
  assert.equal(n.message, 'show: unknown panel "x" ignored (panels: play)', 'the message stays English');
  assert.equal(noticeText(n), 'show: „x“ unbekannt');
  assert.equal(noticeText({ key: 'x', message: 'plain' }), 'plain');
  assert.equal(noticeText({ key: 'nu', code: 'out_of_range', message: 'EN', args: { key: 'nu', given: { number: 0.9, unit: '' } } }), 'EN',
    'a code the catalogue lacks: the English message');
});

test('the yield marks are the state\'s, the first labelled in the page\'s decimal mark', async () => {
  const { yieldMarks } = await import('../../www/charts.js');
  const label = { id: 'ui.chart_yield', template: 'Fließbeginn {force}', args: { force: { number: 1.14504, unit: 'N' } } };
  const state = { ui: { yield_marks: [{ force_n: 1.14504, displacement_mm: 0.01, label }, { force_n: 1.6, displacement_mm: 0.01, label: null }] } };
  setDecimalMark(',');
  const marks = yieldMarks(state);
  assert.deepEqual(marks.map(m => [m.x, m.label]), [[1.14504, 'Fließbeginn 1,145 N'], [1.6, undefined]]);
  assert.deepEqual(yieldMarks({ ui: {} }), [], 'none where the state has none');
});
