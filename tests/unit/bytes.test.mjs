// The bench's byte accounting (tests/bench/bytes.mjs) and its slow link's server
// (tests/bench/serve.mjs): what a session counts from the page's own document, and that the
// server sends what a host would (gzip, the wasm's type) and nothing outside the site.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, mkdirSync, writeFileSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gunzipSync } from 'node:zlib';
import { request } from 'node:http';
import { BUDGETS, LANGS, documentFiles, sessionFiles } from '../bench/bytes.mjs';
import { gzipServer } from '../bench/serve.mjs';

test('the budgets are issue 35\'s, for the page\'s four languages', () => {
  assert.deepEqual(LANGS, ['en', 'de', 'es', 'fr']);
  assert.equal(BUDGETS.first_frame_gzip, 250 * 1024);
  assert.equal(BUDGETS.session_gzip, 360 * 1024);
  assert.equal(BUDGETS.wasm_raw, 540 * 1024);
  assert.equal(BUDGETS.first_frame_ratio, 1.25);
});

test('a document\'s own files: its scripts, stylesheets, preloads and icon, not data: or other sites, nor its links', () => {
  const html = `<link rel="icon" href="www/icon.svg"><link rel="icon" href="data:,">
<script src="www/boot-wasm.js"></script><link rel="stylesheet" href="./www/page.bundle.css">
<script type="module" src="www/main.bundle.js?v=1"></script><link rel="modulepreload" href="www/chunk-A.bundle.js">
<script src="https://example.org/x.js"></script><script>inline()</script><a href="www/exercise.html">x</a>`;
  assert.deepEqual(documentFiles(html).sort(),
    ['www/boot-wasm.js', 'www/chunk-A.bundle.js', 'www/icon.svg', 'www/main.bundle.js', 'www/page.bundle.css']);
});

test('a session counts its own language\'s texts, and the shell\'s English only in English', () => {
  const root = mkdtempSync(join(tmpdir(), 'tcl-bytes-'));
  try {
    for (const d of ['www/pkg', 'www/pkg-stress', 'www/i18n', 'www/vendor']) mkdirSync(join(root, d), { recursive: true });
    const files = {
      'index.html': '<script src="www/boot.js"></script><link rel="stylesheet" href="www/page.bundle.css">',
      'www/boot.js': 'x', 'www/page.bundle.css': 'x', 'www/main.bundle.js': 'x', 'www/en-ABC123.bundle.js': 'x',
      'www/pkg/lab.js': 'x', 'www/pkg/lab_bg.wasm': 'x', 'www/pkg-stress/lab.js': 'x', 'www/pkg-stress/lab_bg.wasm': 'x', 'www/i18n/de.json': '{}', 'www/i18n/de.explain.json': '{}',
      'www/i18n/fr.json': '{}', 'www/vendor/noto-sans-math.woff2': 'font', 'www/app.js': 'a source, not loaded',
    };
    for (const [f, t] of Object.entries(files)) writeFileSync(join(root, f), t);
    const paths = lang => sessionFiles(root, lang).files.map(f => f.path).sort();
    const common = ['index.html', 'www/boot.js', 'www/main.bundle.js', 'www/page.bundle.css', 'www/pkg/lab.js', 'www/pkg/lab_bg.wasm', 'www/pkg-stress/lab_bg.wasm', 'www/vendor/noto-sans-math.woff2'];
    assert.deepEqual(paths('en'), [...common, 'www/en-ABC123.bundle.js'].sort());
    assert.deepEqual(paths('de'), [...common, 'www/i18n/de.explain.json', 'www/i18n/de.json'].sort());
    const s = sessionFiles(root, 'de');
    assert.equal(s.gzip, s.files.reduce((a, f) => a + f.gzip, 0));
    assert.ok(s.font > 0 && s.font < s.gzip);
  } finally {
    rmSync(root, { recursive: true, force: true });
  }
});

const get = (url, headers = {}) => new Promise((resolve, reject) => {
  request(url, { headers }, res => {
    const chunks = [];
    res.on('data', c => chunks.push(c));
    res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body: Buffer.concat(chunks) }));
  }).on('error', reject).end();
});

test('the slow link\'s server sends gzip where asked, the wasm as application/wasm, and nothing outside its root', async () => {
  const root = mkdtempSync(join(tmpdir(), 'tcl-serve-'));
  const outside = `${root}-secret.txt`;
  writeFileSync(outside, 'secret');
  mkdirSync(join(root, 'www'));
  const wasm = Buffer.alloc(4096, 7);
  writeFileSync(join(root, 'www', 'a_bg.wasm'), wasm);
  writeFileSync(join(root, 'www', 'f.woff2'), 'font');
  const server = await gzipServer(root);
  try {
    const z = await get(`${server.base}www/a_bg.wasm`, { 'accept-encoding': 'gzip, br' });
    assert.equal(z.status, 200);
    assert.equal(z.headers['content-type'], 'application/wasm');
    assert.equal(z.headers['content-encoding'], 'gzip');
    assert.ok(z.body.length < wasm.length);
    assert.deepEqual(gunzipSync(z.body), wasm);
    const plain = await get(`${server.base}www/a_bg.wasm`);
    assert.equal(plain.headers['content-encoding'], undefined);
    assert.deepEqual(plain.body, wasm);
    const font = await get(`${server.base}www/f.woff2`, { 'accept-encoding': 'gzip' });
    assert.equal(font.headers['content-encoding'], undefined, 'a woff2 is compressed already');
    assert.equal((await get(`${server.base}www/none.js`)).status, 404);
    assert.equal((await get(`${server.base}www`)).status, 404);
    const escape = await get(`${server.base}..%2f${outside.split('/').pop()}`);
    assert.equal(escape.status, 404);
    assert.notEqual(escape.body.toString(), readFileSync(outside, 'utf8'));
  } finally {
    await server.close();
    rmSync(root, { recursive: true, force: true });
    rmSync(outside, { force: true });
  }
});
