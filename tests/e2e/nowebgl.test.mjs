// Without WebGL the readouts and charts still work and a message says the 3D view needs WebGL2.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, readouts, chartPoints, getState, query } from './harness.mjs';

let env;
before(async () => { env = await start({ extraFlags: ['--disable-webgl', '--disable-3d-apis'] }); });
after(async () => { await env?.stop(); });

test('with WebGL disabled, the message shows and readouts and charts still work', async () => {
  const { page, errors, context } = await open(env);
  assert.equal(await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2')), false, 'WebGL2 really is off');
  assert.equal(await page.locator('#fatal').isHidden(), true, 'not a fatal error');
  const msg = page.locator('#webgl-message');
  assert.equal(await msg.isVisible(), true);
  assert.match(await msg.textContent(), /needs WebGL2/);
  assert.equal(await page.locator('#view').isHidden(), true, 'no blank canvas');
  for (const id of ['chart-displacement', 'chart-radius', 'chart-height']) {
    assert.equal(await page.locator(`#${id} .u-over`).isVisible(), true, `${id} shown`);
  }
  const s0 = await getState(page);
  assert.ok(s0.outputs.displacement_mm > 0);

  // The typed force field and a chart click both work.
  await page.fill('#param-F-field', '9.5');
  await page.press('#param-F-field', 'Enter');
  await page.waitForFunction(() => window.tabletSim.getState().params.F === 9.5);
  const s1 = await getState(page);
  assert.ok(s1.outputs.displacement_mm > s0.outputs.displacement_mm);
  const shown = await readouts(page);
  for (const k of ['displacement_mm', 'contact_radius_mm', 'height_mm', 'regime', 'volume_mm3']) assert.equal(shown[k], String(s1.outputs[k]), k);
  for (const c of await chartPoints(page)) assert.equal(Number(c.x), 9.5, c.id);
  assert.equal((await query(page)).F, '9.5');
  await page.locator('#chart-radius .u-over').scrollIntoViewIfNeeded();
  const box = await page.locator('#chart-radius .u-over').boundingBox();
  await page.mouse.click(box.x + box.width * 0.1, box.y + box.height / 2);
  await page.waitForFunction(() => window.tabletSim.getState().params.F !== 9.5);
  const s2 = await getState(page);
  assert.ok(s2.params.F < 9.5, `chart click set F = ${s2.params.F}`);
  assert.equal((await readouts(page)).displacement_mm, String(s2.outputs.displacement_mm));
  assert.deepEqual(errors.filter(e => !/webgl/i.test(e)), [], 'no errors other than the missing WebGL');
  await context.close();
});
