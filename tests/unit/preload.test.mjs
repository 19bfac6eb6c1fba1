// index.html's modulepreload block (written by tools/bundle.mjs in ./build.sh, checked in ./build.sh test): the chunks
// www/main.bundle.js imports, and theirs, so that the browser fetches them with it instead of
// after parsing it. Checked on the built tree: a stale block would preload files that are gone
// and leave the real ones to the waterfall.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync, existsSync, cpSync, mkdtempSync, rmSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { tmpdir } from 'node:os';
import { fileURLToPath } from 'node:url';
import { bundle, firstFrameChunks } from '../../tools/bundle.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const www = join(root, 'www');

/** The chunks a bundle imports statically (`import … from "./x"`, `import "./x"`; not `import("./x")`). */
const staticImports = file => [...readFileSync(join(www, file), 'utf8').matchAll(/(?:\bfrom|\bimport)\s*"\.\/([^"/]+\.bundle\.js)"/g)].map(m => m[1]);

function closure(file) {
  const found = new Set();
  const visit = f => { for (const c of staticImports(f)) if (!found.has(c)) { found.add(c); visit(c); } };
  visit(file);
  return found;
}

test('index.html preloads exactly the chunks main.bundle.js waits for, and each exists', { skip: !existsSync(join(www, 'main.bundle.js')) && 'not built' }, () => {
  const html = readFileSync(join(root, 'index.html'), 'utf8');
  const block = html.match(/<!-- modulepreload:begin[^>]*-->\r?\n([\s\S]*?)<!-- modulepreload:end -->/);
  assert.ok(block, 'index.html has its modulepreload block');
  const listed = [...block[1].matchAll(/<link rel="modulepreload" href="www\/([^"]+)">/g)].map(m => m[1]);
  assert.ok(listed.length > 0, 'the block lists the chunks');
  for (const f of listed) assert.ok(existsSync(join(www, f)), `${f} exists`);
  assert.deepEqual(new Set(listed), closure('main.bundle.js'));
});

test('firstFrameChunks follows static imports only, each once, without the external glue', () => {
  const outputs = {
    'main.bundle.js': { entryPoint: 'main.js', imports: [
      { path: 'chunk-A.bundle.js', kind: 'import-statement' },
      { path: './pkg/tablet_crushing_lab.js', kind: 'import-statement', external: true },
      { path: 'app-X.bundle.js', kind: 'dynamic-import' },
      { path: 'chunk-B.bundle.js', kind: 'import-statement' },
    ] },
    'chunk-A.bundle.js': { imports: [{ path: 'chunk-C.bundle.js', kind: 'import-statement' }, { path: 'chunk-B.bundle.js', kind: 'import-statement' }] },
    'chunk-B.bundle.js': { imports: [{ path: 'en-Y.bundle.js', kind: 'dynamic-import' }] },
    'chunk-C.bundle.js': { imports: [] },
    'app-X.bundle.js': { entryPoint: 'app.js', imports: [{ path: 'chunk-D.bundle.js', kind: 'import-statement' }] },
  };
  assert.deepEqual(firstFrameChunks(outputs), ['chunk-A.bundle.js', 'chunk-C.bundle.js', 'chunk-B.bundle.js']);
  assert.throws(() => firstFrameChunks({}), /no output of main\.js/);
});

test('the check mode of the bundle never writes index.html and refuses a stale preload block', { skip: !existsSync(join(www, 'vendor')) && 'not built' }, async () => {
  // A copy of the page: the bundle rewrites www/*.bundle.js, which other tests may be reading.
  const tmp = mkdtempSync(join(tmpdir(), 'tcl-preload-'));
  try {
    cpSync(www, join(tmp, 'www'), { recursive: true, filter: f => !f.includes('/pkg-exercise') });
    const index = join(tmp, 'index.html');
    cpSync(join(root, 'index.html'), index);
    await bundle({ www: join(tmp, 'www') }); // writes the block as ./build.sh does
    const fresh = readFileSync(index, 'utf8');
    await bundle({ www: join(tmp, 'www'), check: true }); // a fresh block passes
    const stale = fresh.replace(/(<!-- modulepreload:begin[^>]*-->\r?\n)<link[^>]*>\n/, '$1');
    assert.notEqual(stale, fresh, 'one preload link taken out');
    writeFileSync(index, stale);
    await assert.rejects(bundle({ www: join(tmp, 'www'), check: true }), /modulepreload block is stale[^]*run \.\/build\.sh and commit index\.html/);
    assert.equal(readFileSync(index, 'utf8'), stale, 'the check left index.html as it was');
  } finally { rmSync(tmp, { recursive: true, force: true }); }
});
