// The orientation of a capsule or oval in the breaking test (issue 33 §6), as the page shows it:
// across its width, the one with a law; end to end refused with a notice saying why, from a link
// and from the control, the control back on the width and the rest of the state kept; the
// printed report saying how the tablets lay, and an elongated tablet's length in its size.
// Screenshot: test-results/orientation-*.png.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { readFileSync } from 'node:fs';
import { start, open, getState, notices, shown, href as pageHref, ARTIFACTS } from './harness.mjs';

const CAPSULE = '?shape=capsule&preset=mcc-typical&r=4&h=4&band=3&L=16&test=diametral&batch=6&seed=5';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

test('end to end, asked by a link, is refused with the reason, and the tablet is tested across its width', async () => {
  const { page, errors, context } = await open(env, `${CAPSULE}&orient=length`);
  const list = (await notices(page)).filter(n => n.key === 'orient');
  assert.equal(list.length, 1, JSON.stringify(list));
  assert.match(list[0].text, /no formula for the stress that breaks a capsule tablet loaded end to end/);
  assert.match(list[0].text, /tested across its width/);
  const s = await getState(page);
  assert.equal(s.params.orient, 'width');
  // Nothing else of the link is lost; the link the page gives again has no orientation.
  assert.deepEqual([s.params.L, s.params.batch, s.params.seed], [16, 6, 5]);
  assert.doesNotMatch(await pageHref(page), /orient=/);
  assert.match(await pageHref(page), /L=16/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the control offers both, says why not when end to end is chosen, and goes back to the width', async () => {
  const { page, errors, context } = await open(env, `${CAPSULE}&adv=1`);
  const before = await getState(page);
  const select = page.locator('#param-orient');
  assert.equal(await select.isVisible(), true, 'under Advanced on the breaking test');
  assert.deepEqual(await select.locator('option').allTextContents(), ['Across its width (short axis)', 'Along its length (end to end)']);
  await select.selectOption('length');
  await page.waitForFunction(() => [...document.querySelectorAll('#notices li[data-key="orient"]')].length === 1);
  assert.equal(await select.inputValue(), 'width');
  const after = await getState(page);
  assert.deepEqual(after.params, before.params);
  assert.equal(after.outputs.breaking_force_n, before.outputs.breaking_force_n);
  await page.locator('#controls').screenshot({ path: join(ARTIFACTS, 'orientation-refused.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('the report says how the tablets lay and an elongated tablet\'s length; a round one lies across a diameter', async () => {
  const { page, errors, context } = await open(env, CAPSULE);
  await page.evaluate(() => window.tabletSim.batch.testAll());
  await page.waitForFunction(() => window.tabletSim.batch.tested === 6, null, { timeout: 60000 });
  await page.evaluate(() => { window.print = () => {}; });
  await page.click('#batch-print');
  const head = await page.$eval('#batch-report-head', e => e.textContent);
  assert.match(head, /Size: width 8 mm, length 16 mm, thickness 4 mm/);
  assert.match(head, /Orientation: Across its width \(short axis\); every tablet the same way \(Ph\. Eur\. 2\.9\.8\)\./);
  assert.doesNotMatch(head, /across the diameter/);
  await context.close();

  const round = await open(env, '?shape=cylinder&preset=mcc-typical&test=diametral&batch=6&lang=de');
  await round.page.evaluate(() => { window.print = () => {}; });
  await round.page.click('#batch-print');
  const german = await round.page.$eval('#batch-report-head', e => e.textContent);
  assert.match(german, /Lage: Über einen Durchmesser; jede Tablette gleich/);
  assert.match(german, /Größe: Durchmesser/);
  assert.deepEqual([...errors, ...round.errors], []);
  await round.context.close();
});

test('in German the refusal is German', async () => {
  const { page, errors, context } = await open(env, `${CAPSULE}&orient=length&lang=de`);
  await shown(page);
  const list = (await notices(page)).filter(n => n.key === 'orient');
  assert.equal(list.length, 1, JSON.stringify(list));
  assert.match(list[0].text, /orient = length wird nicht angeboten/);
  assert.deepEqual(errors, []);
  await context.close();
});

// The batch (lot) number (issue 33 §5): from the link or the panel's field, as the core keeps it,
// in the field, the link and the printed report; what it cannot hold is said at the field.
test('the batch number: a link\'s cleaned with a notice, the field\'s kept in the link and printed on the report', async () => {
  const { page, errors, context } = await open(env, `${CAPSULE}&lot=%3DL%2F7`);
  const list = (await notices(page)).filter(n => n.key === 'lot');
  assert.equal(list.length, 1, JSON.stringify(list));
  assert.match(list[0].text, /used "L\/7"/);
  const field = page.locator('#batch-lot');
  assert.equal(await field.inputValue(), 'L/7');
  assert.match(await pageHref(page), /[?&]lot=L%2F7(&|$)/);
  await field.fill('<b>Charge 12');
  await field.press('Enter');
  await page.waitForFunction(() => document.getElementById('batch-lot-note').classList.contains('refused'));
  assert.equal(await field.inputValue(), 'bCharge 12');
  assert.match(await page.$eval('#batch-lot-note', e => e.textContent), /a batch number keeps the letters A–Z and a–z, digits, spaces and -_.\/#:\(\)\+/);
  assert.match(await pageHref(page), /[?&]lot=bCharge(%20|\+)12(&|$)/);
  // A plain one clears the note.
  await field.fill('L-2026/118');
  await field.press('Enter');
  await page.waitForFunction(() => !document.getElementById('batch-lot-note').classList.contains('refused'));
  assert.equal(await page.$eval('#batch-lot-note', e => e.textContent), '');
  // The batch CSV says it, under the link's query; the tablets' rows are as before.
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('[data-export="batch-csv"]')]);
  const csv = readFileSync(await dl.path(), 'utf8');
  assert.match(csv, /\n# lot,L-2026\/118\n# material,/);
  assert.match(csv, /\n# orientation,width\n/);
  await page.evaluate(() => { window.print = () => {}; });
  await page.click('#batch-print');
  await page.emulateMedia({ media: 'print' });
  const head = await page.$eval('#batch-report-head', e => e.innerText);
  assert.match(head, /^Breaking-force test report\n+Batch number: L-2026\/118\.\n/);
  assert.equal(await page.$eval('.batch-lot', e => e.getClientRects().length), 0, 'the field is not printed');
  await page.emulateMedia({ media: 'screen' });
  await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
  await page.locator('#batch').screenshot({ path: join(ARTIFACTS, 'orientation-lot.png') });
  // Reset: back to the link's.
  await page.click('#reset-button');
  await page.waitForFunction(() => document.getElementById('batch-lot').value === 'L/7');
  assert.deepEqual(errors, []);
  await context.close();
});
