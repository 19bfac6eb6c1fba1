// The shell as the page loads it (run by ./build.sh after the wasm): www/main.js and the modules it
// imports, bundled and minified by esbuild into www/*.bundle.js, and www/page.css (the page's
// stylesheets in cascade order) into www/page.bundle.css. The sources in www/ stay what is read,
// edited and unit-tested; index.html loads only the bundles.
//
// Why: ~40 commented modules cost 52 KB gzipped plus uPlot's 23; bundled, minified, they are about
// half, which is what kept the page under its 300 KB budget (issue 20, "bytes"). Code splitting
// keeps what main.js imports after the first frame (import()) in chunks loaded then, and what a
// user opens later (the batch, the builder, the explanation, the exporters) in chunks loaded only
// then. Every chunk sits in www/ itself, beside the sources, so `new URL('./i18n/…',
// import.meta.url)` (www/i18n.js, www/mathfont.js) still resolves where it did, and the
// wasm-bindgen glue stays its own file in www/pkg/ (its wasm URL is relative to it).

import { build } from 'esbuild';
import { existsSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const WWW = join(ROOT, 'www');
/** What a bundle's file name ends with: ignored by git, removed before each build. */
export const BUNDLE = /\.bundle\.(?:js|css)$/;

/** `check`: index.html is not written; a stale preload block is an error (./build.sh test: a
 * build leaves the tracked tree as it was, and a stale index.html fails rather than being fixed
 * on the machine that tests it). */
export async function bundle({ www = WWW, check = false } = {}) {
  for (const f of readdirSync(www)) if (BUNDLE.test(f)) rmSync(join(www, f));
  const common = { bundle: true, minify: true, charset: 'utf8', logLevel: 'warning', absWorkingDir: www, outdir: www };
  const js = await build({
    ...common,
    entryPoints: ['main.js'],
    format: 'esm',
    splitting: true,
    entryNames: '[name].bundle',
    chunkNames: '[name]-[hash].bundle',
    // The glue wasm-bindgen writes: a file of its own, found by the same relative path. (The
    // stress map's is bundled into its chunk: www/stressfield.js names its wasm's URL.)
    external: ['./pkg/*'],
    // uPlot's MIT licence header goes with its code.
    legalComments: 'inline',
    metafile: true,
  });
  const css = await build({ ...common, entryPoints: ['page.css'], entryNames: '[name].bundle', metafile: true });
  const index = join(www, '..', 'index.html');
  if (existsSync(index)) writePreloads(index, firstFrameChunks(js.metafile.outputs), check);
  return { js: Object.keys(js.metafile.outputs), css: Object.keys(css.metafile.outputs) };
}

/** The chunks main.bundle.js imports statically, and theirs (file names in www/, in the order
 * found): the first frame waits for all of them. Pure, of esbuild's metafile outputs. */
export function firstFrameChunks(outputs) {
  const main = Object.keys(outputs).find(k => outputs[k].entryPoint === 'main.js');
  if (!main) throw new Error('no output of main.js in the metafile');
  const found = [];
  const visit = key => {
    for (const i of outputs[key]?.imports ?? []) {
      if (i.kind !== 'import-statement' || i.external || found.includes(i.path)) continue;
      found.push(i.path);
      visit(i.path);
    }
  };
  visit(main);
  return found.map(p => p.split('/').pop());
}

const PRELOADS = /(<!-- modulepreload:begin[^>]*-->\r?\n)[\s\S]*?(<!-- modulepreload:end -->)/;

/** index.html's modulepreload links between its two marks, one per chunk: fetched with
 * main.bundle.js rather than after it is parsed, when each waited for the parser's inline
 * scripts (tests/bench: ~20 ms of the first frame). Written only when they change; with `check`,
 * a change is thrown instead, naming what differs. */
function writePreloads(index, chunks, check) {
  const html = readFileSync(index, 'utf8');
  if (!PRELOADS.test(html)) throw new Error(`${index}: no <!-- modulepreload:begin … --> … <!-- modulepreload:end --> block`);
  const links = chunks.map(c => `<link rel="modulepreload" href="www/${c}">\n`).join('');
  const next = html.replace(PRELOADS, (_, begin, end) => `${begin}${links}${end}`);
  if (next === html) return;
  if (check) {
    const had = html.match(PRELOADS)[0].split('\n').filter(l => l.startsWith('<link'));
    throw new Error(`index.html's modulepreload block is stale (the shell's chunks changed): run ./build.sh and commit index.html.\n  committed: ${had.join(' ') || '(none)'}\n  built:     ${links.trim().split('\n').join(' ')}`);
  }
  writeFileSync(index, next);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  bundle({ check: process.argv.includes('--check') }).catch(e => { process.stderr.write(`bundle: ${e.message}\n`); process.exit(1); });
}
