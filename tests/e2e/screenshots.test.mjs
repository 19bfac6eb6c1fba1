// Screenshots as test artifacts (test-results/), to be looked at: the default page, embed mode,
// the cylinder preset and the paper convention. Each also checks what it shows.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, canvasStats, getState, ARTIFACTS } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

const CASES = [
  { name: 'shot-default', query: '', viewport: { width: 1280, height: 900 }, check: s => assert.equal(s.params.yield, 'continuous') },
  { name: 'shot-embed-800x600', query: '?embed=1', viewport: { width: 800, height: 600 }, check: s => assert.equal(s.params.shape, 'sphere') },
  { name: 'shot-cylinder', query: '?preset=lactose-cylinder-4mm', viewport: { width: 1280, height: 900 }, check: s => assert.equal(s.outputs.regime, 'linear') },
  { name: 'shot-paper', query: '?yield=paper', viewport: { width: 1280, height: 900 }, check: s => assert.equal(s.outputs.convention, 'paper') },
];

for (const c of CASES) {
  test(`screenshot ${c.name}`, async () => {
    const { page, errors, context } = await open(env, c.query, { viewport: c.viewport });
    c.check(await getState(page));
    const stats = await canvasStats(page);
    assert.ok(stats.fraction > 0.05 && stats.distinctColors > 8, `${c.name}: tablet drawn and shaded`);
    await page.screenshot({ path: join(ARTIFACTS, `${c.name}.png`), fullPage: true });
    await page.screenshot({ path: join(ARTIFACTS, `${c.name}-viewport.png`) });
    if (c.name === 'shot-default') {
      assert.equal(await page.$$eval('#chart-displacement .u-legend .u-series', l => l.length), 1, 'no Hertz branch in the continuous convention');
    }
    if (c.name === 'shot-paper') {
      // The paper convention draws the Hertz branch on the displacement chart: two series in its legend.
      const legend = await page.$$eval('#chart-displacement .u-legend .u-series', l => l.map(e => e.textContent));
      assert.equal(legend.length, 2, `model and Hertz: ${legend}`);
      assert.match(legend[1], /Hertz/);
    }
    assert.deepEqual(errors, []);
    await context.close();
  });
}
