// The math font as the page ships it (tools/mathfont.mjs, run by ./build.sh): cut to what the
// explanation's formulas use, it still has every character they show, in the form browsers
// draw it (a one-letter <mi> in mathematical italic), and its OpenType MATH table.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const require = createRequire(join(root, 'package.json'));
const built = join(root, 'www/vendor/noto-sans-math.woff2');

async function face(path) {
  const fontverter = require('fontverter');
  const hbmod = await import(join(root, 'node_modules/harfbuzzjs/dist/index.mjs'));
  const hb = hbmod.default ?? hbmod;
  const sfnt = await fontverter.convert(readFileSync(path), 'sfnt');
  return new hb.Face(new hb.Blob(sfnt));
}

/** A one-letter <mi>'s character as browsers draw it (MathML Core: mathematical italic). */
function italic(c) {
  if (c >= 0x41 && c <= 0x5a) return 0x1d434 + c - 0x41;
  if (c >= 0x61 && c <= 0x7a) return c === 0x68 ? 0x210e : 0x1d44e + c - 0x61;
  if (c >= 0x391 && c <= 0x3a9) return 0x1d6e2 + c - 0x391;
  if (c >= 0x3b1 && c <= 0x3c9) return 0x1d6fc + c - 0x3b1;
  return c;
}

test('the shipped math font has every character of the explanation\'s formulas, and its MATH table', { skip: !existsSync(built) && 'the page is not built' }, async () => {
  const text = readFileSync(join(root, 'www/teach/explainbody.js'), 'utf8');
  const need = new Set();
  for (const m of text.matchAll(/<math[\s>][\s\S]*?<\/math>/g)) {
    for (const [, tag, content] of m[0].matchAll(/<(mi|mo|mn|mtext)[^>]*>([^<]*)<\/\1>/g)) {
      for (const ch of content) need.add(ch.codePointAt(0));
      if (tag === 'mi' && [...content].length === 1) need.add(italic(content.codePointAt(0)));
    }
  }
  assert.ok(need.size > 40, `${need.size} characters found: the formulas were not read`);
  const subset = await face(built);
  const has = new Set(subset.collectUnicodes());
  const source = new Set((await face(join(root, 'node_modules/@fontsource/noto-sans-math/files/noto-sans-math-latin-400-normal.woff2'))).collectUnicodes());
  // What the source font has, the subset must have (what it lacks falls back to other fonts anyway).
  const missing = [...need].filter(c => source.has(c) && !has.has(c)).map(c => String.fromCodePoint(c));
  assert.deepEqual(missing, []);
  assert.ok(subset.referenceTable('MATH')?.length > 1000, 'the MATH table is kept (brackets and roots stretch)');
  assert.ok(readFileSync(built).length < 60 * 1024, 'the subset is small');
});
