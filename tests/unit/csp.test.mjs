// Every page declares the site's Content-Security-Policy (tools/csp.mjs, issue 35) and holds to
// what it forbids: no inline script or event handler, no style attribute, no javascript: or data:
// address. The browsers' own verdict, under the policy as a header too: tests/e2e/csp.test.mjs.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PAGES, META } from '../../tools/csp.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const markup = html => html.replace(/<!--[\s\S]*?-->/g, '');

for (const [page, policy] of Object.entries(PAGES)) {
  test(`${page} declares its policy first and breaks none of it`, () => {
    const html = markup(readFileSync(join(root, page), 'utf8'));
    const at = html.indexOf(META(policy));
    assert.ok(at >= 0, `${page}: ${META(policy)}`);
    const first = html.search(/<script\b|<link\b|<style\b/i);
    assert.ok(first < 0 || at < first, `${page}: the policy comes before the first script, link or style it governs`);
    for (const m of html.matchAll(/<script\b([^>]*)>([\s\S]*?)<\/script\s*>/gi)) {
      assert.match(m[1], /\bsrc=/, `${page}: an inline script: ${m[0].slice(0, 80)}`);
      assert.equal(m[2].trim(), '', `${page}: a script with src and a body`);
    }
    assert.doesNotMatch(html, /<style\b/i, `${page}: an inline <style>`);
    for (const m of html.matchAll(/<[a-z][\w-]*\b([^>]*)>/gi)) {
      assert.doesNotMatch(m[1], /(?:^|\s)on[a-z]+\s*=/i, `${page}: an inline event handler: ${m[0].slice(0, 80)}`);
      assert.doesNotMatch(m[1], /(?:^|\s)style\s*=/i, `${page}: a style attribute: ${m[0].slice(0, 80)}`);
      assert.doesNotMatch(m[1], /=\s*["']?\s*(?:javascript|data):/i, `${page}: a javascript: or data: address: ${m[0].slice(0, 80)}`);
    }
    // Origins the exercise player may load files from must be the policy's too.
    const origins = html.match(/<meta name="exercise-origins" content="([^"]*)">/)?.[1].split(',').map(s => s.trim()).filter(Boolean) ?? [];
    const connect = policy.match(/connect-src ([^;]*)/)?.[1].split(' ') ?? [];
    for (const o of origins) assert.ok(connect.includes(o), `${page}: exercise-origins lists ${o}, which its connect-src does not`);
  });
}

test('the policy allows no inline script and no eval, only the wasm compile', () => {
  for (const policy of Object.values(PAGES)) {
    const scripts = policy.match(/script-src ([^;]*)/)[1].split(' ');
    assert.deepEqual(scripts, ["'self'", "'wasm-unsafe-eval'"]);
    assert.doesNotMatch(policy, /unsafe-inline|'unsafe-eval'|\*/);
  }
});
