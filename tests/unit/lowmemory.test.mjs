// wasm-opt runs with --low-memory-unused (build.sh bindgen_opt): it may fold a constant added to
// an address into the access's offset, which is sound only if nothing lives in the first 1 KB of
// memory. That holds while each module's layout is Rust's wasm32 one: the stack first, from its
// pointer's start down to 0, the data above it. Checked here on the built modules, so that a
// linker setting that moved the data low (or the stack after it) fails here, not in a page.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const modules = ['www/pkg', 'www/pkg-exercise', 'www/pkg-stress'].map(d => join(root, d, 'tablet_crushing_lab_bg.wasm'));
const dis = join(root, 'node_modules/.bin/wasm-dis');

for (const wasm of modules) {
  test(`${wasm.slice(root.length + 1)}: the stack comes first and no data lies in the low 1 KB`, { skip: (!existsSync(wasm) || !existsSync(dis)) && 'not built' }, () => {
    const wat = execFileSync(dis, [wasm], { maxBuffer: 1 << 28, encoding: 'utf8' });
    // __stack_pointer is a mutable i32 global whose start is the stack's top; the others
    // (wasm-bindgen's externref stack: 1024) start lower. The highest start, then, is at least
    // the stack's top, whatever order the globals come in.
    const stack = Math.max(...[...wat.matchAll(/^ \(global \$\S+ \(mut i32\) \(i32\.const (\d+)\)\)/gm)].map(m => Number(m[1])));
    const data = [...wat.matchAll(/^ \(data \$\S+ \(i32\.const (\d+)\)/gm)].map(m => Number(m[1]));
    assert.ok(stack >= 64 * 1024, `the stack starts at ${stack}`);
    assert.ok(data.length > 0, 'data segments found');
    assert.ok(Math.min(...data) >= stack, `data from ${Math.min(...data)}, below the stack's top ${stack}`);
  });
}
