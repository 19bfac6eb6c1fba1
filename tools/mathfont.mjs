// Writes www/vendor/noto-sans-math.woff2: Noto Sans Math cut down to the characters the
// explanation's MathML can show (issue 20: the whole font is 270 KB, more than the rest of a
// session together). HarfBuzz's subsetter (subset-font, npm, dev only) keeps the OpenType MATH
// table for what is kept, so brackets and roots still stretch (tests/e2e/engines.test.mjs checks
// the ( ) of Eq. 5 grow to the fraction's height).
//
//   node tools/mathfont.mjs [source.woff2] [out.woff2]
//
// The characters: every text inside a <math> of the sources below (all languages' explanations),
// the digits and signs, and each letter also in the
// mathematical italic browsers substitute for a one-letter <mi>.

import { readFileSync, writeFileSync, readdirSync, existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import subsetFont from 'subset-font';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const source = process.argv[2] ?? join(root, 'node_modules/@fontsource/noto-sans-math/files/noto-sans-math-latin-400-normal.woff2');
const out = process.argv[3] ?? join(root, 'www/vendor/noto-sans-math.woff2');

/** The files whose <math> elements the page can show. */
function mathSources() {
  const files = [join(root, 'www/teach/explainbody.js'), join(root, 'index.html')];
  const i18n = join(root, 'www/i18n');
  for (const f of readdirSync(i18n)) if (f.endsWith('.json')) files.push(join(i18n, f));
  return files.filter(existsSync);
}

const decode = s => s
  .replace(/&#x([0-9a-f]+);/gi, (_, h) => String.fromCodePoint(parseInt(h, 16)))
  .replace(/&#([0-9]+);/g, (_, d) => String.fromCodePoint(Number(d)))
  .replace(/&(amp|lt|gt|quot|apos|nbsp);/g, (_, n) => ({ amp: '&', lt: '<', gt: '>', quot: '"', apos: "'", nbsp: '\u00a0' })[n])
  .replace(/\\u\{?([0-9a-f]{4,5})\}?/gi, (_, h) => String.fromCodePoint(parseInt(h, 16)));

export function mathText(text) {
  let chars = '';
  for (const m of text.matchAll(/<math[\s>][\s\S]*?<\/math>/g)) {
    chars += decode(m[0].replace(/<[^>]*>/g, '').replace(/\$\{[^}]*\}/g, ''));
  }
  return chars;
}

const range = (from, to) => Array.from({ length: to - from + 1 }, (_, i) => String.fromCodePoint(from + i)).join('');

/** A letter as browsers draw a one-letter <mi> (MathML Core: mathematical italic); else itself. */
export function italic(ch) {
  const c = ch.codePointAt(0);
  const at = cp => String.fromCodePoint(cp);
  if (c >= 0x41 && c <= 0x5a) return at(0x1d434 + c - 0x41);
  if (c >= 0x61 && c <= 0x7a) return c === 0x68 ? at(0x210e) : at(0x1d44e + c - 0x61);
  if (c >= 0x391 && c <= 0x3a9) return at(0x1d6e2 + c - 0x391);
  if (c >= 0x3b1 && c <= 0x3c9) return at(0x1d6fc + c - 0x3b1);
  return ch;
}

export function characters() {
  const formulas = mathSources().map(f => mathText(readFileSync(f, 'utf8'))).join('');
  // Each letter of the formulas also in mathematical italic, as a one-letter <mi> is drawn; the
  // Greek letters and italic alphabets no formula has are left out (issue 34: 7 KB of a session).
  let text = formulas + [...formulas].map(italic).join('');
  // No number is written into a formula (the values are in the prose, in the page's own font):
  // the digits and signs a formula may still show.
  text += ` 0123456789+-=()[]{}/.,:;'`;
  text += '−×·÷±∓√∛∜∑∏∫∂∆∇∞≈≠≤≥≪≫′″‴⁄∝∼∘⋅…';
  return [...new Set(text)].join('');
}

// Run as a script (build.sh); imported (a test), it only gives its functions.
if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  const font = readFileSync(source);
  const subset = await subsetFont(font, characters(), { targetFormat: 'woff2' });
  writeFileSync(out, subset);
  console.log(`math font: ${font.length} → ${subset.length} bytes (${[...characters()].length} characters)`);
}
