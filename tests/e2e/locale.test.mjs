// A browser whose navigator.language is not a valid language tag still runs the page (issue
// #11, bug 3: WebKitGTK under LANG=C reports "C", and uPlot's `new Intl.NumberFormat(language)`
// threw "invalid language tag" as its module loaded, so the page never started).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

// As such a browser has it: the Navigator prototype's getters say "C".
const languageC = () => {
  Object.defineProperty(Navigator.prototype, 'language', { get: () => 'C', configurable: true, enumerable: true });
  Object.defineProperty(Navigator.prototype, 'languages', { get: () => Object.freeze(['C']), configurable: true, enumerable: true });
};

test('navigator.language "C": the page starts, with its charts, and without errors', async () => {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 900 } });
  await context.addInitScript(languageC);
  const { page, errors } = await open(env, '?preset=kostrolith-sphere&F=3', { context });
  assert.equal(await page.evaluate(() => {
    try { new Intl.NumberFormat('C'); return 'accepted'; } catch { return 'rejected'; }
  }), 'rejected', 'the browser itself rejects the tag');
  assert.equal(await page.locator('#fatal').isHidden(), true, await page.locator('#fatal').textContent());
  assert.equal(await page.evaluate(() => document.body.dataset.ready), '1');
  for (const id of ['chart-displacement', 'chart-radius', 'chart-height']) {
    assert.equal(await page.locator(`#${id} .u-over`).isVisible(), true, `${id} shown`);
    assert.ok(await page.locator(`#${id} canvas`).count() > 0, `${id} has its canvas`);
  }
  // Numbers are shown, and the charts still set the force.
  assert.match(await page.$eval('#out-displacement_mm', e => e.textContent), /^\d[\d.e+-]* mm/);
  const before = await page.evaluate(() => window.tabletSim.getState().params.F);
  await page.locator('#chart-displacement .u-over').scrollIntoViewIfNeeded();
  const over = await page.locator('#chart-displacement .u-over').boundingBox();
  await page.mouse.click(over.x + over.width * 0.8, over.y + over.height / 2);
  await page.waitForFunction(f => window.tabletSim.getState().params.F !== f, before, { timeout: 5000 });
  assert.deepEqual(errors, []);
  await context.close();
});
