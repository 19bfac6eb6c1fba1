// index.html's modulepreload block (written by tools/bundle.mjs in every ./build.sh): the chunks
// www/main.bundle.js imports, and theirs, so that the browser fetches them with it instead of
// after parsing it. Checked on the built tree: a stale block would preload files that are gone
// and leave the real ones to the waterfall.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, existsSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { firstFrameChunks } from '../../tools/bundle.mjs';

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
