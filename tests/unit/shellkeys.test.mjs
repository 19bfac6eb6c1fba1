// The shell keys of the link (www/shellkeys.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseShellKeys, ShellKeys } from '../../www/shellkeys.js';

test('parsing: toggles read as the core reads them (1, true, on, yes); contrast has three states; pin is a query', () => {
  assert.deepEqual(parseShellKeys(''), { embed: false, explain: false, contrast: null, pin: null, keep: null, origin: null, show: null, lock: null, hide: null, lang: null, screen: null, adv: false, stress: null, lot: null });
  assert.deepEqual(parseShellKeys('?embed=1&explain=1&contrast=1&pin=preset%3Dmcc%26F%3D5'),
    { embed: true, explain: true, contrast: true, pin: 'preset=mcc&F=5', keep: null, origin: null, show: null, lock: null, hide: null, lang: null, screen: null, adv: false, stress: null, lot: null });
  // What a link plainly means (issue 31: embed=true was read as off without a word).
  assert.deepEqual(parseShellKeys('?embed=true&explain=yes&contrast=0&pin='),
    { embed: true, explain: true, contrast: false, pin: null, keep: null, origin: null, show: null, lock: null, hide: null, lang: null, screen: null, adv: false, stress: null, lot: null });
  assert.equal(parseShellKeys('contrast=2').contrast, null, 'any other value is as none (the core says so): the system decides');
  assert.equal(parseShellKeys('embed=maybe').embed, false);
  assert.equal(parseShellKeys('screen=lab&adv=1').screen, 'lab');
  assert.equal(parseShellKeys('screen=lab&adv=1').adv, true);
  assert.equal(parseShellKeys('adv=yes').adv, true);
  assert.equal(parseShellKeys('adv=2').adv, false);
  // Lists are bounded as the core's: 64 names of 40 characters.
  const long = parseShellKeys(`show=${'x'.repeat(100000)},${Array.from({ length: 100 }, (_, i) => `p${i}`).join(',')}`).show;
  assert.equal(long.length, 64);
  assert.equal(long[0].length, 40);
});

test('the link part: embed first, then the keys in the order first set, encoded', () => {
  const k = new ShellKeys('?F=3&embed=1');
  assert.equal(k.embed, true);
  assert.equal(k.initialQuery, '?F=3&embed=1');
  assert.equal(k.query(), '&embed=1');
  k.set('explain', '1');
  k.set('pin', 'preset=mcc&F=5');
  k.set('contrast', '1');
  k.set('explain', '1');
  assert.equal(k.query(), '&embed=1&explain=1&pin=preset%3Dmcc%26F%3D5&contrast=1');
  k.set('pin', null);
  k.set('explain', '');
  assert.equal(k.query(), '&embed=1&contrast=1');
  assert.equal(k.get('contrast'), '1');
  assert.equal(k.get('pin'), null);
});

test('every change is announced (the URL writer follows)', () => {
  const k = new ShellKeys('');
  let n = 0;
  k.onChange(() => n++);
  k.set('explain', '1');
  k.set('explain', null);
  assert.equal(n, 2);
  assert.equal(k.query(), '');
});

test('the author\'s keys are comma lists, kept in the link as given', () => {
  const p = parseShellKeys('?lock=F,%20E,,&show=play,export&origin=https://a.org,http://localhost:8000');
  assert.deepEqual(p.lock, ['F', 'E']);
  assert.deepEqual(p.show, ['play', 'export']);
  assert.deepEqual(p.origin, ['https://a.org', 'http://localhost:8000']);
  assert.deepEqual(parseShellKeys('?lock=').lock, []);
  const k = new ShellKeys('?embed=1&lock=F&show=play,export');
  k.set('explain', '1');
  assert.equal(k.query(), '&embed=1&show=play,export&lock=F&explain=1');
});

test('lang= is read as given, and kept in the page\'s links only when the link had it', () => {
  assert.equal(parseShellKeys('?lang=de').lang, 'de');
  assert.equal(new ShellKeys('?lang=fr&E=3').query(), '&lang=fr');
  assert.equal(new ShellKeys('?E=3').query(), '');
  const k = new ShellKeys('');
  k.set('lang', 'es');
  assert.equal(k.query(), '&lang=es');
});

test('hide= is an author key: a list, kept in the page\'s links as opened', () => {
  const keys = new ShellKeys('?F=2&hide=E,%20sy,,yield_force_n&lock=F');
  assert.deepEqual(keys.initial.hide, ['E', 'sy', 'yield_force_n']);
  assert.match(keys.query(), /&hide=E,sy,yield_force_n(&|$)/);
  assert.equal(new ShellKeys('?F=2').query().includes('hide'), false);
});
