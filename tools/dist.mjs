// `./build.sh dist`: the built page as files to publish (README, "Publishing as files").
//
//   dist/                          the static site: index.html and www/ as served from the repository
//                                  root, every reference relative, so it works from any sub-path
//                                  (https://host/courses/pharm/lab/) of any static host
//   dist/tablet-crushing-lab.html  one self-contained file: the JS module graph (with the charts
//                                  and teaching modules it imports later) bundled by esbuild into one
//                                  inline module, the stylesheets inlined, the wasm inlined as
//                                  base64; it works opened from disk (file://) or uploaded to an LMS
//
// Nothing here lists the page's files: they are derived from index.html (its scripts, stylesheets
// and the wasm its inline script compiles) and from the module graph esbuild follows, so the page
// can change without this script. Run after the build (www/pkg, www/vendor must exist). Fails, and
// says why, when index.html refers to a file that is missing or uses a root-absolute path.

import { build } from 'esbuild';
import { gzipAsync } from '@gfx/zopfli';
import { readFileSync, writeFileSync, existsSync, rmSync, mkdirSync, cpSync, readdirSync, statSync } from 'node:fs';
import { join, dirname, relative, extname, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync, constants } from 'node:zlib';
import { createHash } from 'node:crypto';
import { POLICY, META, singlePolicy } from './csp.mjs';

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
export const SINGLE = 'tablet-crushing-lab.html';

const fail = message => { throw new Error(`dist: ${message}`); };
const log = message => process.stderr.write(`[dist] ${message}\n`);

/** The attributes of a start tag's attribute text, names lower-cased, values entity-decoded. */
function attributes(text) {
  const out = new Map();
  const re = /([^\s=/>"']+)(?:\s*=\s*(?:"([^"]*)"|'([^']*)'|([^\s>"']+)))?/g;
  for (const m of text.matchAll(re)) {
    const raw = m[2] ?? m[3] ?? m[4] ?? '';
    out.set(m[1].toLowerCase(), raw.replace(/&quot;/g, '"').replace(/&#39;/g, "'").replace(/&lt;/g, '<')
      .replace(/&gt;/g, '>').replace(/&amp;/g, '&'));
  }
  return out;
}

const escapeAttr = v => v.replace(/&/g, '&amp;').replace(/"/g, '&quot;');
const tagWith = (name, attrs) => `<${name}${[...attrs].map(([k, v]) => (v === '' ? ` ${k}` : ` ${k}="${escapeAttr(v)}"`)).join('')}>`;

/** A reference to a file of the site (not a data: URL, another site, a fragment). */
const isLocal = url => url !== '' && !/^(?:[a-z][a-z0-9+.-]*:|\/\/|#)/i.test(url);

/** Root-absolute references ("/www/…"): they break on a sub-path. */
const ABSOLUTE = [
  [/\b(?:src|href|action|poster|formaction)\s*=\s*["']?\/(?!\/)/gi, 'an attribute'],
  [/\b(?:import|from)\s*\(?\s*["'`]\/(?!\/)/g, 'an import'],
  [/\b(?:fetch|compileStreaming|instantiateStreaming)\s*\(\s*["'`]\/(?!\/)/g, 'a fetch'],
  [/\bnew\s+(?:URL|Worker|SharedWorker)\s*\(\s*["'`]\/(?!\/)/g, 'a URL'],
  [/\burl\(\s*["']?\/(?!\/)/g, 'a CSS url()'],
];

function absolutePaths(file, text) {
  const found = [];
  for (const [re, what] of ABSOLUTE) {
    for (const m of text.matchAll(re)) {
      const line = text.slice(0, m.index).split('\n').length;
      found.push(`${file}:${line}: ${what} with a root-absolute path: ${text.slice(m.index, m.index + 60).split('\n')[0]}`);
    }
  }
  return found;
}

/** Every start tag of interest in index.html (HTML comments are skipped). */
const TAGS = /<!--[\s\S]*?-->|<script\b([^>]*)>([\s\S]*?)<\/script\s*>|<link\b([^>]*)>/gi;

function* tags(html) {
  for (const m of html.matchAll(TAGS)) {
    if (m[0].startsWith('<!--')) continue;
    if (m[0].toLowerCase().startsWith('<script')) yield { kind: 'script', match: m, attrs: attributes(m[1]), body: m[2] };
    else yield { kind: 'link', match: m, attrs: attributes(m[3]) };
  }
}

const rels = attrs => (attrs.get('rel') || '').toLowerCase().split(/\s+/);

/** The wasm an inline script compiles early (`compileStreaming(fetch('…wasm'))`), if any. */
const wasmOf = body => body.match(/["'`]([^"'`]+\.wasm)["'`]/)?.[1];

// The metafile names its inputs relative to `absWorkingDir`: the page's own root, so that they
// read as the site's paths wherever the checkout is (issue 35: with the project's root there, a
// page packed from a temporary folder named its files from the project, which only agreed when
// both sat two folders below /).
async function bundleJs(entry, format, root) {
  const r = await build({
    entryPoints: [entry], bundle: true, splitting: false, format, write: false, minify: true,
    metafile: true, charset: 'utf8', legalComments: 'eof', logLevel: 'warning', absWorkingDir: root,
  });
  return { code: r.outputFiles[0].text, inputs: Object.keys(r.metafile.inputs) };
}

async function bundleCss(entry, root) {
  const r = await build({
    entryPoints: [entry], bundle: true, write: false, minify: true, metafile: true, charset: 'utf8',
    logLevel: 'warning', absWorkingDir: root, outdir: 'out',
    loader: { '.png': 'dataurl', '.jpg': 'dataurl', '.gif': 'dataurl', '.svg': 'dataurl', '.webp': 'dataurl', '.woff': 'dataurl', '.woff2': 'dataurl' },
  });
  return { code: r.outputFiles.find(f => f.path.endsWith('.css')).text, inputs: Object.keys(r.metafile.inputs) };
}

/** Text that goes inside <script> / <style>: it must not end the element early. */
function inlineSafe(code, element) {
  // In a string, regex or comment `<\/script` means the same; nowhere else can it occur.
  let out = code.replace(new RegExp(`</(${element})`, 'gi'), '<\\/$1');
  // `<!--` inside a script switches the HTML parser into an escaped state; `<\!--` is the same
  // string (an identity escape).
  if (element === 'script') out = out.replace(/<!--/g, '<\\!--');
  return out;
}

/** The inline script that compiles the wasm from its bytes, without a fetch. The bytes are
 * gzipped before base64: base64 of the raw module gzips to 1.3 × the module's own gzip (the
 * transport's compression cannot see through base64), base64 of gzipped bytes to 1.0 ×; the
 * browser's DecompressionStream (all three engines) restores them. Zopfli writes the same gzip
 * format 5 % smaller than zlib's level 9 (229 → 217 KB for the wasm), once, at build time. */
async function wasmBoot(bytes, name = '__tabletSimWasm') {
  const b64 = Buffer.from(await gzipAsync(bytes, { numiterations: 15 })).toString('base64');
  return `
  // A wasm module of the page, gzipped and inlined as base64 by tools/dist.mjs (this file is
  // self-contained): decompressed and compiled from its bytes, no fetch; the inline module hands
  // the compiled module to wasm-bindgen's init. A failed compile rejects there, so the page says why.
  window.${name} = (() => {
    if (typeof WebAssembly !== 'object' || typeof DecompressionStream !== 'function') return null;
    const b64 = "${b64}";
    let bytes;
    if (typeof Uint8Array.fromBase64 === 'function') bytes = Uint8Array.fromBase64(b64);
    else {
      const s = atob(b64);
      bytes = new Uint8Array(s.length);
      for (let i = 0; i < s.length; i++) bytes[i] = s.charCodeAt(i);
    }
    const wasm = new Response(new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'))).arrayBuffer();
    const compiled = wasm.then(b => WebAssembly.compile(b));
    compiled.catch(() => {}); // handled where it is awaited
    return compiled;
  })();
`;
}

const CSP_META = /<meta http-equiv="Content-Security-Policy" content="[^"]*">/i;
const sha256 = text => `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;

/** The single file under its own policy: the site's (tools/csp.mjs) allows no inline script, and
 * the single file is nothing else, so it allows exactly its own scripts and styles by hash. Under
 * a host's stricter policy (a header without those hashes, issue 35) nothing would run and the
 * page would stay blank: a message, shown first and removed by a script of its own, says why. */
function withOwnPolicy(html) {
  const site = POLICY.match(/script-src [^;]*/)[0];
  let single = html.replace(/<body\b[^>]*>/i, body => `${body}
<div id="csp-blocked" class="fatal" role="alert">
<p>Tablet Crushing Lab could not start: the server that sent this page does not let its scripts
run (its Content-Security-Policy). This single-file version is made of inline scripts. Ask for the
site version (a folder of files, which needs only <code>${site}</code>), or for a policy that
allows this file's own scripts.</p>
<details><summary>For the site's administrator</summary><p><code>@POLICY@</code></p></details>
</div>
<script>document.getElementById('csp-blocked').remove()</script>`);
  // The elements' text as the browser hashes it; HTML comments skipped (they may name tags).
  const bodies = el => [...single.matchAll(new RegExp(`<!--[\\s\\S]*?-->|<${el}\\b[^>]*>([\\s\\S]*?)</${el}\\s*>`, 'gi'))]
    .filter(m => !m[0].startsWith('<!--')).map(m => m[1]);
  const policy = singlePolicy({ scripts: [...new Set(bodies('script').map(sha256))], styles: [...new Set(bodies('style').map(sha256))] });
  single = single.replace(CSP_META, () => META(policy)).replace('@POLICY@', () => policy.replace(/&/g, '&amp;').replace(/</g, '&lt;'));
  return single;
}

const gz = buf => gzipSync(buf, { level: constants.Z_BEST_COMPRESSION }).length;

function walk(dir) {
  const out = [];
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) out.push(...walk(p));
    else out.push(p);
  }
  return out;
}

export async function writeDist({ root = ROOT, out = join(ROOT, 'dist'), quiet = false } = {}) {
  const say = quiet ? () => {} : log;
  const indexPath = join(root, 'index.html');
  const html = readFileSync(indexPath, 'utf8');
  const problems = absolutePaths('index.html', html);

  // --- What the page needs, derived from index.html and the module graph. ---
  const needed = new Set(); // paths relative to the root, with '/'
  const rel = p => relative(root, join(root, p)).split(sep).join('/');
  const replacements = []; // [match, replacement text] for the single file
  let wasmFound = false;
  for (const t of tags(html)) {
    if (t.kind === 'link') {
      const href = t.attrs.get('href') || '';
      const r = rels(t.attrs);
      if (!isLocal(href)) continue;
      needed.add(rel(href));
      if (r.includes('stylesheet')) {
        if (!existsSync(join(root, href))) { problems.push(`index.html: stylesheet ${href} is missing`); continue; }
        const { code, inputs } = await bundleCss(join(root, href), root);
        inputs.forEach(i => needed.add(rel(i)));
        const media = t.attrs.get('media');
        replacements.push([t.match, `${tagWith('style', media ? [['media', media]] : [])}${inlineSafe(code.trim(), 'style')}</style>`]);
      } else if (r.includes('icon')) {
        // The icon as a data: address (the single file's policy allows data: images).
        if (!existsSync(join(root, href))) { problems.push(`index.html: icon ${href} is missing`); continue; }
        const type = t.attrs.get('type') || ({ '.svg': 'image/svg+xml', '.png': 'image/png', '.ico': 'image/x-icon' })[extname(href)] || 'application/octet-stream';
        const data = `data:${type};base64,${readFileSync(join(root, href)).toString('base64')}`;
        replacements.push([t.match, t.match[0].replace(/href\s*=\s*("[^"]*"|'[^']*'|[^\s>]+)/i, `href="${data}"`)]);
      } else if (r.some(x => ['modulepreload', 'preload', 'prefetch'].includes(x))) {
        replacements.push([t.match, '']); // everything it would fetch is inline
      } else {
        problems.push(`index.html: <link rel="${t.attrs.get('rel')}" href="${href}">: no way to inline it`);
      }
    } else {
      const src = t.attrs.get('src');
      const type = (t.attrs.get('type') || '').toLowerCase();
      if (src !== undefined) {
        if (!isLocal(src)) continue;
        needed.add(rel(src));
        if (!existsSync(join(root, src))) { problems.push(`index.html: script ${src} is missing`); continue; }
        const module = type === 'module';
        const classic = readFileSync(join(root, src), 'utf8');
        const wasm = !module && wasmOf(classic);
        if (wasm && classic.includes('__tabletSimWasm')) {
          // The script that compiles the wasm early: in the single file, the module's bytes.
          needed.add(rel(wasm));
          if (!existsSync(join(root, wasm))) { problems.push(`index.html: ${wasm} is missing (run ./build.sh first)`); continue; }
          // The stress map's module too (www/stressfield.js takes it from the page where it is
          // there): 5 KB, which a file opened from disk could not fetch.
          const stress = 'www/pkg-stress/tablet_crushing_lab_bg.wasm';
          const stressBoot = existsSync(join(root, stress)) ? await wasmBoot(readFileSync(join(root, stress)), '__tabletSimStressWasm') : '';
          replacements.push([t.match, `<script>${await wasmBoot(readFileSync(join(root, wasm)))}${stressBoot}</script>`]);
          wasmFound = true;
          continue;
        }
        if (!module && (t.attrs.has('defer') || t.attrs.has('async'))) {
          problems.push(`index.html: classic script ${src} with defer/async cannot be inlined as is`);
          continue;
        }
        const { code, inputs } = await bundleJs(join(root, src), module ? 'esm' : 'iife', root);
        inputs.forEach(i => needed.add(rel(i)));
        const attrs = [...t.attrs].filter(([k]) => !['src', 'integrity', 'crossorigin', 'async', 'defer'].includes(k));
        replacements.push([t.match, `${tagWith('script', attrs)}${inlineSafe(code.trim(), 'script')}</script>`]);
      } else {
        // The page's policy allows no inline script (tools/csp.mjs): one here is a mistake.
        problems.push(`index.html: an inline <script>: the page's Content-Security-Policy (tools/csp.mjs) forbids it; make it a file`);
      }
    }
  }
  if (!wasmFound) problems.push('index.html: no script compiles the wasm early (window.__tabletSimWasm, www/boot-wasm.js)');
  if (!CSP_META.test(html)) problems.push(`index.html: no <meta http-equiv="Content-Security-Policy"> (tools/csp.mjs)`);
  for (const p of needed) {
    if (p.startsWith('..')) problems.push(`the page uses ${p}, outside the site`);
    else if (!existsSync(join(root, p))) problems.push(`the page uses ${p}, which is missing (run ./build.sh first)`);
  }

  // --- (a) The static site: index.html and www/ as they are. ---
  rmSync(out, { recursive: true, force: true });
  mkdirSync(out, { recursive: true });
  cpSync(indexPath, join(out, 'index.html'));
  const top = new Set([...needed].map(p => p.split('/')[0]).filter(p => p !== 'index.html'));
  for (const dir of top) {
    // Whole directories (www/ brings examples and the host helper too), dotfiles left out.
    cpSync(join(root, dir), join(out, dir), { recursive: true, filter: s => !relative(root, s).split(sep).some(part => part.startsWith('.')) });
  }
  for (const f of walk(out)) {
    if (['.html', '.js', '.mjs', '.css'].includes(extname(f))) problems.push(...absolutePaths(relative(out, f), readFileSync(f, 'utf8')));
  }

  // --- (b) The single file. ---
  let single = html;
  for (const [m, text] of replacements) single = single.replace(m[0], () => text);
  single = withOwnPolicy(single);
  // Whatever still refers to a file would be missing beside an uploaded file.
  const markup = single.replace(/<!--[\s\S]*?-->|(<(script|style)\b[^>]*>)[\s\S]*?<\/\2\s*>/gi, '$1');
  for (const m of markup.matchAll(/<(\w+)\b([^>]*)>/g)) {
    const a = attributes(m[2]);
    for (const k of ['src', 'href', 'poster', 'data']) {
      const v = a.get(k);
      if (v === undefined || !isLocal(v)) continue;
      if (m[1].toLowerCase() === 'a') say(`warning: ${SINGLE}: <a href="${v}"> leads to a file that is not in it`);
      else problems.push(`${SINGLE}: <${m[1]} ${k}="${v}"> still refers to a file`);
    }
  }
  if (problems.length) fail(`\n  ${problems.join('\n  ')}`);
  writeFileSync(join(out, SINGLE), single);

  // --- Sizes (README, "Publishing as files"). ---
  const siteFiles = ['index.html', ...needed].filter(p => existsSync(join(out, p)));
  const site = siteFiles.reduce((s, p) => { const b = readFileSync(join(out, p)); return { bytes: s.bytes + b.length, gzip: s.gzip + gz(b) }; }, { bytes: 0, gzip: 0 });
  const one = Buffer.from(single);
  const kb = n => `${(n / 1024).toFixed(1)} KB`;
  say(`dist/: ${siteFiles.length} files the page loads, ${kb(site.bytes)} (${kb(site.gzip)} gzipped)`);
  say(`dist/${SINGLE}: ${kb(one.length)} (${kb(gz(one))} gzipped)`);
  say(`dist/${SINGLE}: its Content-Security-Policy (for a host that sends one): ${single.match(CSP_META)[0].match(/content="([^"]*)"/)[1]}`);
  return { site: { files: siteFiles, ...site }, single: { bytes: one.length, gzip: gz(one) } };
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  writeDist().catch(e => { process.stderr.write(`${e.message}\n`); process.exit(1); });
}
