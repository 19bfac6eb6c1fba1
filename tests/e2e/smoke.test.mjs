// The page loads with no console errors and draws a non-blank tablet.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { start, open, canvasStats, readout, ARTIFACTS } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

test('the page loads without console errors and draws the tablet', async () => {
  const { page, errors, context } = await open(env);
  assert.equal(await page.locator('#fatal').isHidden(), true, await page.locator('#fatal').textContent());
  const stats = await canvasStats(page);
  writeFileSync(join(ARTIFACTS, 'default.png'), stats.png);
  await page.screenshot({ path: join(ARTIFACTS, 'page.png'), fullPage: true });
  assert.ok(stats.fraction > 0.05, `tablet and platens cover ${(stats.fraction * 100).toFixed(1)} % of the canvas`);
  assert.ok(stats.distinctColors > 8, 'shaded, not flat');
  assert.equal(await readout(page, 'regime'), 'elastic-plastic');
  assert.deepEqual(errors, []);
  await context.close();
});
