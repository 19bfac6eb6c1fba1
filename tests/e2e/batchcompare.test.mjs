// Batches to compare (issue 23, point 8), in each engine (tests/e2e/engines.mjs): the batch of 10
// runs in at most ~6 s at 1×, "Test all" crushes it in one step, "Keep this batch" holds the MCC
// batch beside the DCP one (two tables, two strip charts, each named by its material), the link's
// keep= reopens both, a keep= that holds no batch gives a notice and no kept batch, the result
// tables never move the 3D view, and axe-core finds nothing.
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { ARTIFACTS } from './harness.mjs';
import { axeViolations } from './axe.mjs';
import { engines, launch, openPage, gotoPage, getState, notices, href, download } from './engines.mjs';

const MCC = '?preset=mcc-typical&test=diametral&seed=7';
/** At most ~6 s at 1× (issue 23), with a margin for a loaded machine's frames. */
const MAX_RUN_SECONDS = 6.5;

// The page's box of the 3D view, as the user sees it (no scrolling first).
const viewBox = page => page.evaluate(() => {
  const r = document.getElementById('canvas-box').getBoundingClientRect();
  return { x: r.x, y: r.y, width: r.width, height: r.height, scrollY };
});
const click = (page, selector) => page.evaluate(s => document.querySelector(s).click(), selector);
// The rows of a result table with their values (untested rows have none).
const table = (page, id) => page.evaluate(i => [...document.querySelectorAll(`#${i} tbody tr:not([data-untested])`)]
  .map(tr => [...tr.cells].map(c => c.dataset.value ?? c.textContent)), id);
const caption = (page, id) => page.evaluate(i => document.querySelector(`#${i} caption`).textContent, id);
const shown = (page, selector) => page.evaluate(s => { const e = document.querySelector(s); return Boolean(e) && !e.closest('[hidden]'); }, selector);
const batchDone = page => page.waitForFunction(() => !window.tabletSim.batch.running && window.tabletSim.batch.tested === 10
  && document.querySelectorAll('#batch-table tbody tr:not([data-untested])').length === 10, null, 30000);

// axe-core's violations on the page, or within `selector` (the batch panel's own).
async function axe(page, selector = null) {
  return (await axeViolations(page, { within: selector })).map(v => `${v.id}: ${v.nodes.slice(0, 3).map(n => n.split(' :: ')[0]).join(', ')}`);
}

for (const engine of engines()) {
  describe(engine.name, { skip: engine.missing || false }, () => {
    let browser;
    before(async () => { browser = await launch(engine.name); });
    after(async () => { await browser?.close(); });
    const t = (title, fn) => test(`${engine.name}: ${title}`, { timeout: 180000 }, async () => {
      let page;
      try { await fn(async (query, size) => { page = await openPage(browser, query, size); return page; }); } finally { await page?.close(); }
    });

    t('MCC at 1× in ≤ ~6 s, Test all, keep it, DCP beside it; the link reopens both; the view never moves', async open => {
      const page = await open(MCC, { width: 1366, height: 768 });
      await page.waitForFunction(() => Boolean(document.getElementById('batch-run')), null, 30000);
      // (An element screenshot scrolls to it: back to the top before the view is measured.)
      if (engine.name === 'chromium') writeFileSync(join(ARTIFACTS, 'batchcompare-1366-before.png'), await page.elementScreenshot('#batch'));
      await page.evaluate(() => scrollTo(0, 0));
      const view0 = await viewBox(page);
      // Test 10 tablets at 1×, timed in the page from the click to the last tablet in the table.
      assert.equal(await page.evaluate(() => document.getElementById('play-speed').value), '1');
      await page.evaluate(() => {
        window.__states = 0;
        window.addEventListener('tablet-sim:change', () => { window.__states++; });
        window.__t0 = performance.now();
        document.getElementById('batch-run').click();
      });
      await batchDone(page);
      const [seconds, states] = await page.evaluate(() => [(performance.now() - window.__t0) / 1000, window.__states]);
      // The states the run drew: a slow machine draws fewer (the schedule holds the total).
      console.log(`${engine.name}: Test 10 tablets at 1× took ${seconds.toFixed(2)} s, ${states} states (${(1000 * seconds / states).toFixed(0)} ms each)`);
      // The schedule holds 10 tablets to 4.6 s as long as the machine draws the two states a
      // tablet needs at least (F = 0, F = F_b) within its 0.47 s; a machine loaded past that (a
      // state in over 200 ms) is held to those two states per tablet instead, and says so.
      const msPerState = 1000 * seconds / states;
      const bound = msPerState > 200 ? Math.max(MAX_RUN_SECONDS, 10 * 2.5 * msPerState / 1000) : MAX_RUN_SECONDS;
      if (bound > MAX_RUN_SECONDS) console.log(`${engine.name}: the machine drew a state in ${msPerState.toFixed(0)} ms: held to ${bound.toFixed(1)} s, not ${MAX_RUN_SECONDS} s`);
      assert.ok(seconds <= bound, `${seconds.toFixed(2)} s at 1× (${states} states)`);
      assert.deepEqual(await viewBox(page), view0, 'the run moved the 3D view');
      const mcc = (await getState(page)).outputs.batch;
      const mccTable = await table(page, 'batch-table');
      assert.deepEqual(mccTable.map(r => Number(r[1])), mcc.forces_n);

      // Test all: the whole batch in one step, the table complete at once.
      await page.evaluate(() => window.tabletSim.setParams({ seed: 8 }));
      await click(page, '#batch-all');
      const all = await getState(page);
      assert.equal(all.params.tablet, 10);
      assert.equal(all.outputs.broken, true);
      assert.deepEqual((await table(page, 'batch-table')).map(r => Number(r[1])), all.outputs.batch.forces_n);
      assert.equal(await page.evaluate(() => window.tabletSim.batch.running), false);
      await page.evaluate(() => window.tabletSim.setParams({ seed: 7 }));
      await click(page, '#batch-all');
      assert.deepEqual(await table(page, 'batch-table'), mccTable);

      // Keep it, switch the material to DCP as a lecturer does (the material menu), run.
      await click(page, '#batch-keep');
      assert.equal(await shown(page, '#batch-kept-table'), true);
      assert.equal(await shown(page, '#batch-clear-kept'), true);
      // The charts of the narrowed current column are redrawn to its width (the same batch
      // kept beside it gives the strip chart the same axis: its width alone must redraw it).
      const overflow = await page.evaluate(() => [...document.querySelectorAll('#batch-column canvas')]
        .map(c => c.getBoundingClientRect().width - document.getElementById('batch-column').clientWidth).filter(d => d > 1));
      assert.deepEqual(overflow, [], 'a chart wider than its column');
      await page.evaluate(() => { const s = document.getElementById('param-preset'); s.value = 'dcp-typical'; s.dispatchEvent(new Event('change')); });
      assert.equal((await getState(page)).params.preset, 'dcp-typical');
      await page.evaluate(() => document.getElementById('batch-run').click());
      await batchDone(page);
      const dcp = (await getState(page)).outputs.batch;
      assert.notDeepEqual(dcp.forces_n, mcc.forces_n);
      assert.deepEqual((await table(page, 'batch-table')).map(r => Number(r[1])), dcp.forces_n);
      assert.deepEqual(await table(page, 'batch-kept-table'), mccTable);
      assert.match(await caption(page, 'batch-table'), /^DCP tablet \(typical\): /);
      assert.match(await caption(page, 'batch-kept-table'), /^Kept batch, MCC tablet \(typical\): .*seed 7/);
      const charts = await page.evaluate(() => ['batch', 'batch-kept'].map(id => ({
        caption: document.querySelector(`#${id}-column figcaption`).textContent,
        canvas: Boolean(document.querySelector(`#${id}-chart canvas`)),
      })));
      assert.match(charts[0].caption, /^DCP tablet/);
      assert.match(charts[1].caption, /^MCC tablet/);
      assert.ok(charts.every(c => c.canvas), JSON.stringify(charts));
      assert.deepEqual(await viewBox(page), view0, 'keeping and the second run moved the 3D view');
      // The kept batch's CSV names its material and has its rows.
      assert.equal(await shown(page, '[data-export="kept-batch-csv"]'), true);
      await click(page, '[data-export="kept-batch-csv"]');
      const file = await download(page, 0);
      // Its name and header say the tablets: shape, size, material, seed (issue 31).
      assert.equal(file.name, 'tablet-batch10-cylinder-D10mm-t3.5mm-mcc-typical-seed7-kept.csv');
      const lines = file.bytes.toString('utf8').split('\n');
      assert.ok(lines.includes('# material,MCC tablet (typical)'), lines.slice(0, 4).join(' | '));
      assert.ok(lines.includes('# tablet,cylinder,D (mm),10,t (mm),3.5') && lines.includes('# seed,7'), lines.slice(0, 6).join(' | '));
      assert.equal(lines.filter(l => /^\d+,/.test(l)).map(l => Number(l.split(',')[1])).join(), mcc.forces_n.join());
      if (engine.name === 'chromium') {
        await page.evaluate(() => document.getElementById('batch').scrollIntoView());
        writeFileSync(join(ARTIFACTS, 'batchcompare-1366.png'), await page.screenshot());
        writeFileSync(join(ARTIFACTS, 'batchcompare-1366-panel.png'), await page.elementScreenshot('#batch'));
        await page.evaluate(() => scrollTo(0, 0));
      }

      // The link keeps the kept batch; reopened, both tables, the same numbers.
      const link = new URL(await href(page));
      const keep = link.searchParams.get('keep');
      assert.match(keep, /preset=mcc-typical/);
      assert.match(keep, /seed=7/);
      assert.doesNotMatch(keep, /(^|&)(F|tablet)=/);
      await gotoPage(browser, page, link.search);
      await page.waitForFunction(() => document.querySelectorAll('#batch-kept-table tbody tr').length === 10, null, 30000);
      assert.deepEqual(await table(page, 'batch-kept-table'), mccTable);
      assert.deepEqual((await table(page, 'batch-table')).map(r => Number(r[1])), dcp.forces_n);
      assert.deepEqual(await notices(page), []);
      // Both batches on the page: axe-core's audit (asserted last, after the clearing below).
      const panel = await axe(page, '#batch');
      const violations = await axe(page);

      // Clear kept batch: gone, and gone from the link.
      await click(page, '#batch-clear-kept');
      assert.equal(await shown(page, '#batch-kept-table'), false);
      assert.equal(new URL(await href(page)).searchParams.get('keep'), null);
      assert.deepEqual(await page.errors(), []);
      // The panel's own first: a violation elsewhere on the page is said apart from it.
      assert.deepEqual(panel, [], 'the batch panel');
      assert.deepEqual(violations, [], 'the page');
    });

    t('a keep= that holds no batch gives a notice and no kept batch; an old link opens as before', async open => {
      const page = await open(`${MCC}&batch=10&keep=${encodeURIComponent('preset=mcc-typical&batch=zz')}`);
      await page.waitForFunction(() => Boolean(document.getElementById('batch-run')), null, 30000);
      const ns = await notices(page);
      assert.equal(ns.length, 1, JSON.stringify(ns));
      assert.equal(ns[0].key, 'keep');
      assert.match(ns[0].text, /no batch is kept/);
      assert.equal(await shown(page, '#batch-kept-table'), false);
      assert.equal(new URL(await href(page)).searchParams.get('keep'), null);
      assert.equal((await table(page, 'batch-table')).length, 10);
      assert.deepEqual(await page.errors(), []);
    });

    if (engine.name === 'chromium') {
      t('on a phone (390 × 844) the kept batch is below the current one, the view does not move', async open => {
        const keep = encodeURIComponent('preset=mcc-typical&test=diametral&batch=10&seed=7');
        const page = await open(`?preset=dcp-typical&test=diametral&keep=${keep}`, { width: 390, height: 844 });
        await page.waitForFunction(() => Boolean(document.getElementById('batch-run')), null, 30000);
        const view0 = await viewBox(page);
        await page.evaluate(() => document.getElementById('batch-run').click());
        await batchDone(page);
        assert.deepEqual(await viewBox(page), view0);
        const [a, b] = await page.evaluate(() => ['batch-column', 'batch-kept-column'].map(id => document.getElementById(id).getBoundingClientRect().toJSON()));
        assert.ok(b.top >= a.bottom - 1 || b.left >= a.right - 1, JSON.stringify({ a, b }));
        await page.evaluate(() => document.getElementById('batch-results').scrollIntoView());
        writeFileSync(join(ARTIFACTS, 'batchcompare-390.png'), await page.screenshot());
        writeFileSync(join(ARTIFACTS, 'batchcompare-390-panel.png'), await page.elementScreenshot('#batch'));
        const panel = await axe(page, '#batch');
        const violations = await axe(page);
        assert.deepEqual(await page.errors(), []);
        assert.deepEqual(panel, [], 'the batch panel');
        assert.deepEqual(violations, [], 'the page');
      });
    }
  });
}
