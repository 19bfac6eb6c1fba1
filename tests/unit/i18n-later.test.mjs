// The later panels' texts (the explanation's prose, the stress map's and the batch panel's
// sentences): their English is in www/i18n/en-explain.js, en-stress.js and en-batch.js, another
// language's in <lang>.explain.json. Every English text has its translation, and each keeps the
// same placeholders, each as often ({1} twice stays twice): a dropped {set} would print nothing
// where the number belongs.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { EN_EXPLAIN } from '../../www/i18n/en-explain.js';
import { EN_STRESS } from '../../www/i18n/en-stress.js';
import { EN_BATCH } from '../../www/i18n/en-batch.js';
import { LANGUAGES } from '../../www/i18n.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const english = { ...EN_EXPLAIN, ...EN_STRESS, ...EN_BATCH };
const placeholders = text => [...String(text).matchAll(/\{[A-Za-z0-9_]+\}/g)].map(m => m[0]).sort();

for (const lang of Object.keys(LANGUAGES).filter(l => l !== 'en')) {
  test(`${lang}.explain.json translates every later text with its placeholders, each as often`, () => {
    const texts = JSON.parse(readFileSync(join(root, 'www/i18n', `${lang}.explain.json`), 'utf8'));
    assert.ok(Object.keys(english).length > 100, `${Object.keys(english).length} English texts`);
    const missing = Object.keys(english).filter(id => typeof texts[id] !== 'string');
    assert.deepEqual(missing, []);
    const differ = Object.keys(english).filter(id => JSON.stringify(placeholders(texts[id])) !== JSON.stringify(placeholders(english[id])));
    assert.deepEqual(differ.map(id => `${id}: ${placeholders(english[id])} vs ${placeholders(texts[id])}`), []);
  });
}
