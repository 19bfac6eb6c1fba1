// A page whose simulation cannot load says so, in its language, and the scripting API's `ready`
// rejects: the first frame no longer waits for the English catalogue (www/main.js), so the
// message must still wait for it rather than show an id.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { start, ROOT } from './harness.mjs';
import { EN } from '../../www/i18n/en.js';

const GERMAN = JSON.parse(readFileSync(join(ROOT, 'www/i18n/de.json'), 'utf8'));
/** The message `template` gives, any error in its {error}. */
const saying = template => new RegExp(`^${template.split('{error}').map(p => p.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')).join('.+')}$`);

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

async function withoutWasm(query, { thrown } = {}) {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  // The module's bytes never arrive: no WebAssembly for this page.
  await page.route('**/*.wasm', route => route.abort());
  // Or its set-up throws a value that is no Error (index.html's pre-compile stands in for it).
  if (thrown !== undefined) {
    await page.addInitScript(value => {
      Object.defineProperty(window, '__tabletSimWasm', { get: () => Promise.reject(value), set() {} });
    }, thrown);
  }
  await page.goto(`${env.base}index.html${query}`);
  await page.waitForFunction(() => !document.getElementById('fatal').hidden, null, { timeout: 30000 });
  const message = await page.locator('#fatal').textContent();
  const ready = await page.evaluate(() => window.tabletSim.ready.then(() => 'resolved', e => `rejected: ${e && e.message ? e.message : e}`));
  const busy = await page.locator('#app').getAttribute('aria-busy');
  await context.close();
  return { message, ready, busy };
}

test('without its wasm, an English page says the simulation could not load, in English', async () => {
  const { message, ready, busy } = await withoutWasm('');
  assert.match(message, saying(EN['ui.fatal_wasm']));
  assert.match(ready, /^rejected/);
  assert.equal(busy, 'false');
});

test('without its wasm, a German page says so in German', async () => {
  const { message, ready } = await withoutWasm('?lang=de');
  assert.match(message, saying(GERMAN['ui.fatal_wasm']));
  assert.match(ready, /^rejected/);
});

test('a set-up that throws a falsy value is still said as the wasm failing, not taken for success', async () => {
  for (const thrown of [0, '']) {
    const { message, ready } = await withoutWasm('', { thrown });
    assert.match(message, saying(EN['ui.fatal_wasm']), JSON.stringify(thrown));
    assert.match(ready, /^rejected/);
  }
});
