// The dist generator (tools/dist.mjs) on a tiny fake page: what it inlines, what it copies, and
// that it refuses what would break on a sub-path or beside an uploaded file.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, mkdirSync, writeFileSync, readFileSync, existsSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gunzipSync } from 'node:zlib';
import { createHash } from 'node:crypto';
import { writeDist, SINGLE } from '../../tools/dist.mjs';

// The smallest valid wasm module: magic and version.
const WASM = Buffer.from([0, 0x61, 0x73, 0x6d, 1, 0, 0, 0]);

function fakePage(index, files = {}) {
  const root = mkdtempSync(join(tmpdir(), 'tcl-dist-unit-'));
  const all = {
    'www/main.js': "import { a } from './a.js';\nconst later = import('./late.js');\nwindow.x = a + '</script>';\n",
    'www/a.js': "export const a = 'A';\n",
    'www/late.js': "export const late = 'LATE';\n",
    'www/style.css': 'body { color: red; }\n',
    'www/examples/course.html': '<iframe src="../../index.html"></iframe>\n',
    'www/.hidden': 'not published\n',
    'www/boot.js': "window.__tabletSimWasm = WebAssembly.compileStreaming(fetch('www/pkg/x_bg.wasm')).catch(() => null);\n",
    ...files,
  };
  for (const [p, text] of Object.entries(all)) {
    mkdirSync(join(root, p, '..'), { recursive: true });
    writeFileSync(join(root, p), text);
  }
  mkdirSync(join(root, 'www/pkg'), { recursive: true });
  writeFileSync(join(root, 'www/pkg/x_bg.wasm'), WASM);
  writeFileSync(join(root, 'index.html'), index);
  return root;
}

const INDEX = `<!doctype html><html><head>
<meta http-equiv="Content-Security-Policy" content="default-src 'self'">
<link rel="icon" href="data:,">
<script src="www/boot.js"></script>
<link rel="stylesheet" href="www/style.css">
<script type="module" src="www/main.js"></script>
<link rel="modulepreload" href="www/a.js">
</head><body><p>Hi</p><!-- <script src="www/gone.js"></script> --></body></html>`;

test('the single file inlines modules (dynamic imports too), styles and the wasm; the site is copied', async () => {
  const root = fakePage(INDEX);
  try {
    const out = join(root, 'dist');
    const r = await writeDist({ root, out, quiet: true });
    const html = readFileSync(join(out, SINGLE), 'utf8');
    assert.ok(html.includes("'LATE'") || html.includes('"LATE"'), 'the dynamically imported module is in the bundle');
    assert.ok(html.includes('color:red'), 'the stylesheet is inlined');
    // Inlined gzipped, then base64: the inlined bytes gunzip to the module.
    const b64 = html.match(/const b64 = "([A-Za-z0-9+/=]+)"/)?.[1];
    assert.ok(b64, 'the wasm is inlined as base64');
    assert.deepEqual(gunzipSync(Buffer.from(b64, 'base64')), WASM, 'the inlined bytes are the gzipped module');
    assert.ok(html.includes("DecompressionStream('gzip')") && html.includes('WebAssembly.compile(b)'), 'decompressed and compiled from bytes');
    assert.doesNotMatch(html.replace(/<!--[^]*?-->/g, ''), /compileStreaming|fetch\(|modulepreload|rel="stylesheet"|src="www/);
    // Three inline scripts (the wasm, the module, the blocked-message remover) and the one in the
    // comment: the '</script>' in main.js's code is escaped.
    assert.equal(html.match(/<\/script/gi).length, 4);
    // Its own policy allows exactly its inline scripts and styles, by hash (tools/csp.mjs).
    const policy = html.match(/<meta http-equiv="Content-Security-Policy" content="([^"]*)">/)[1];
    const hash = t => `'sha256-${createHash('sha256').update(t).digest('base64')}'`;
    const text = el => [...html.replace(/<!--[^]*?-->/g, '').matchAll(new RegExp(`<${el}[^>]*>([^]*?)</${el}>`, 'g'))].map(m => m[1]);
    assert.equal(text('script').length, 3);
    assert.deepEqual(policy.match(/script-src ([^;]*)/)[1].split(' ').sort(), [...text('script').map(hash), "'wasm-unsafe-eval'"].sort());
    assert.deepEqual(policy.match(/style-src ([^;]*)/)[1].split(' '), text('style').map(hash));
    assert.doesNotMatch(policy, /unsafe-inline/);
    // Under a host's policy that blocks them, a message says why; its script removes it.
    assert.match(html, /<div id="csp-blocked" class="fatal" role="alert">[^]*Content-Security-Policy[^]*<\/div>\n<script>document\.getElementById\('csp-blocked'\)\.remove\(\)<\/script>/);
    assert.ok(html.includes('<\\/script>'), 'escaped in the string');
    assert.match(html, /<link rel="icon" href="data:,">/);
    assert.ok(existsSync(join(out, 'index.html')) && existsSync(join(out, 'www/examples/course.html')));
    assert.ok(existsSync(join(out, 'www/pkg/x_bg.wasm')));
    assert.ok(!existsSync(join(out, 'www/.hidden')), 'dotfiles are not published');
    assert.deepEqual(r.site.files.sort(), ['index.html', 'www/a.js', 'www/boot.js', 'www/late.js', 'www/main.js', 'www/pkg/x_bg.wasm', 'www/style.css']);
  } finally { rmSync(root, { recursive: true, force: true }); }
});

test('a root-absolute path fails the build, naming the file and line', async () => {
  const root = fakePage(INDEX, { 'www/a.js': "export const a = 'A';\nfetch('/data.json');\n" });
  try {
    await assert.rejects(writeDist({ root, out: join(root, 'dist'), quiet: true }), /www\/a\.js:2: a fetch with a root-absolute path/);
  } finally { rmSync(root, { recursive: true, force: true }); }
  const root2 = fakePage(INDEX.replace('<p>Hi</p>', '<img src="/logo.png" alt="">'));
  try {
    await assert.rejects(writeDist({ root: root2, out: join(root2, 'dist'), quiet: true }), /index\.html:\d+: an attribute with a root-absolute path/);
  } finally { rmSync(root2, { recursive: true, force: true }); }
});

test('a missing file or a file left outside the single file fails the build', async () => {
  const root = fakePage(INDEX.replace('www/style.css', 'www/gone.css'));
  try {
    await assert.rejects(writeDist({ root, out: join(root, 'dist'), quiet: true }), /stylesheet www\/gone\.css is missing/);
  } finally { rmSync(root, { recursive: true, force: true }); }
  const root2 = fakePage(INDEX.replace('<p>Hi</p>', '<img src="www/logo.png" alt="">'), { 'www/logo.png': 'png' });
  try {
    await assert.rejects(writeDist({ root: root2, out: join(root2, 'dist'), quiet: true }), /<img src="www\/logo\.png"> still refers to a file/);
  } finally { rmSync(root2, { recursive: true, force: true }); }
});

test('an inline script or a page without its policy fails the build (tools/csp.mjs)', async () => {
  const root = fakePage(INDEX.replace('<p>Hi</p>', '<p>Hi</p><script>window.y = 1;</script>').replace(/<meta http-equiv[^>]*>\n/, ''));
  try {
    await assert.rejects(writeDist({ root, out: join(root, 'dist'), quiet: true }),
      e => /an inline <script>: the page's Content-Security-Policy/.test(e.message) && /no <meta http-equiv="Content-Security-Policy">/.test(e.message));
  } finally { rmSync(root, { recursive: true, force: true }); }
});
