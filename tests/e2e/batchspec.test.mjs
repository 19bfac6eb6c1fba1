// A batch against its specification (issue 33 §4) as the page shows it: the limits from the link,
// the verdict said in words with the rule it follows, each tablet's standing in its own column
// (words, not colour only), the SD and RSD in the summary, an upper limit below the lower one
// raised with a notice at its field, and a hidden verdict left for the student to find.
// Screenshot: test-results/batchspec-*.png.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, getState, notices, shown, ARTIFACTS } from './harness.mjs';

const BATCH = '?preset=mcc-typical&shape=cylinder&test=diametral&batch=10&seed=7';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

async function testAll(page) {
  await page.evaluate(() => window.tabletSim.batch.testAll());
  await page.waitForFunction(() => window.tabletSim.batch.tested === 10, null, { timeout: 60000 });
  await shown(page);
}

const rows = page => page.$$eval('#batch-table tbody tr:not([data-untested])', trs => trs.map(tr => ({
  force: Number(tr.cells[1].dataset.value ?? tr.cells[1].textContent),
  standing: tr.cells[3]?.textContent ?? null,
  outside: tr.classList.contains('batch-outside'),
})));

test('the verdict, the standing of each tablet and the spread, as the limits in the link judge them', async () => {
  const { page, errors, context } = await open(env, `${BATCH}&nom=210&lo=180&hi=250`);
  await testAll(page);
  const { outputs } = await getState(page);
  const b = outputs.batch;
  assert.deepEqual([b.lower_n, b.upper_n, b.nominal_n], [180, 250, 210]);
  // Counted here from the forces, not taken from the state.
  const below = b.forces_n.filter(f => f < 180).length;
  const above = b.forces_n.filter(f => f > 250).length;
  assert.ok(below + above > 0, 'this seed has a tablet outside');
  assert.equal(b.within, 10 - below - above);
  assert.equal(b.meets, false);
  const table = await rows(page);
  assert.equal(table.length, 10);
  table.forEach((r, i) => {
    const out = b.forces_n[i] < 180 ? 'below the limit' : b.forces_n[i] > 250 ? 'above the limit' : 'within';
    assert.equal(r.standing, out, `tablet ${i + 1} at ${b.forces_n[i]} N`);
    assert.equal(r.outside, out !== 'within');
  });
  const verdict = await page.$eval('#batch-verdict', e => e.textContent);
  assert.match(verdict, /Specification: each tablet from 180 N to 250 N\./);
  assert.match(verdict, /Nominal 210 N\./);
  assert.match(verdict, new RegExp(`Does not meet the specification: ${below + above} of 10 tablets are outside the limits \\(${below} below, ${above} above\\)\\.`));
  assert.match(verdict, /The rule: every tablet within the limits, which are the product’s own: Ph\. Eur\. 2\.9\.8 \(10 tablets\) and USP <1217> \(at least 6\) say how to test, and set none\./);
  // The spread as the forces give it: SD with n − 1, RSD = 100 · SD / mean.
  const mean = b.forces_n.reduce((a, f) => a + f, 0) / 10;
  const sd = Math.sqrt(b.forces_n.reduce((a, f) => a + (f - mean) ** 2, 0) / 9);
  assert.ok(Math.abs(b.sd_n / sd - 1) < 1e-12 && Math.abs(b.rsd_pct / (100 * sd / mean) - 1) < 1e-12);
  const summary = await page.$eval('#batch-summary', e => e.textContent);
  assert.match(summary, new RegExp(`Standard deviation ${sd.toPrecision(4)} N, relative standard deviation ${(100 * sd / mean).toPrecision(4)} %`));
  await page.locator('#batch').screenshot({ path: join(ARTIFACTS, 'batchspec-fails.png') });

  // Wider limits: the same batch meets them.
  await page.evaluate(() => window.tabletSim.setParams({ lo: 100, hi: 300 }));
  await testAll(page);
  assert.match(await page.$eval('#batch-verdict', e => e.textContent), /Meets the specification: all 10 tablets are within the limits\./);
  assert.deepEqual((await rows(page)).map(r => r.outside), Array(10).fill(false));
  assert.deepEqual(errors, []);
  await context.close();
});

test('an upper limit below the lower one is raised to it, with a notice at its field; no limits, no verdict', async () => {
  const { page, errors, context } = await open(env, `${BATCH}&lo=180&hi=150`);
  const list = await notices(page);
  const hi = list.filter(n => n.key === 'hi');
  assert.ok(hi.length >= 1, JSON.stringify(list));
  assert.match(hi[0].text, /150/);
  const s = await getState(page);
  assert.deepEqual([s.params.lo, s.params.hi], [180, 180]);
  await context.close();

  const plain = await open(env, BATCH);
  await testAll(plain.page);
  const { outputs } = await getState(plain.page);
  assert.equal(outputs.batch.meets, null);
  assert.deepEqual(outputs.batch.standing, []);
  assert.equal(await plain.page.$eval('#batch-verdict', e => e.textContent.trim()), '');
  assert.equal(await plain.page.$$eval('#batch-table thead th', ths => ths.length), 3, 'no specification column');
  assert.deepEqual([...errors, ...plain.errors], []);
  await plain.context.close();
});

test('a hidden verdict is not on the page, in the state or in the table; the forces are', async () => {
  const { page, errors, context } = await open(env, `${BATCH}&lo=180&hi=250&hide=batch_within,batch_rsd_pct`);
  await testAll(page);
  const { outputs } = await getState(page);
  assert.equal(outputs.batch.meets, null);
  assert.equal(outputs.batch.within, null);
  assert.equal(outputs.batch.rsd_pct, null);
  assert.equal(outputs.batch.sd_n, null);
  assert.equal(outputs.batch_meets, null);
  assert.equal(outputs.batch_forces_n, undefined);
  assert.equal(outputs.batch.forces_n.length, 10);
  const text = await page.$eval('#batch', e => e.textContent);
  assert.doesNotMatch(text, /Does not meet|Meets the specification|below the limit|relative standard deviation/);
  const html = await page.content();
  assert.doesNotMatch(html, /standing-below|batch-outside/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('in German the panel reads German, its texts fetched when it opens; the English ones are not fetched', async () => {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 900 } });
  const fetched = [];
  context.on('request', r => fetched.push(new URL(r.url()).pathname));
  const { page, errors } = await open(env, `${BATCH}&lo=180&hi=250&lang=de`, { context });
  await testAll(page);
  const verdict = await page.$eval('#batch-verdict', e => e.textContent);
  assert.match(verdict, /Erfüllt die Spezifikation nicht: 1 von 10 Tabletten liegen außerhalb der Grenzen \(1 darunter, 0 darüber\)\./);
  assert.match(verdict, /180 N/);
  assert.ok((await rows(page)).some(r => r.standing === 'unter der Grenze'));
  assert.match(await page.$eval('#batch-summary', e => e.textContent), /Standardabweichung [\d,]+ N/);
  assert.ok(fetched.some(p => p.endsWith('/www/i18n/de.explain.json')), 'the later panels\' texts');
  assert.ok(!fetched.some(p => /\/en(-batch)?-[\w]+\.bundle\.js$/.test(p)), fetched.filter(p => /\/en/.test(p)).join(', '));
  assert.deepEqual(errors, []);
  await context.close();
});

test('the printed report: what was tested, when and how, the results and verdict, and nothing else of the page', async () => {
  const { page, errors, context } = await open(env, `${BATCH}&lo=180&hi=250`);
  // A link's batch is shown whole when the page opens: it can be reported at once.
  assert.equal(await page.$eval('#batch-print', b => b.disabled), false);
  await testAll(page);
  await page.evaluate(() => { window.print = () => { window.__printed = (window.__printed || 0) + 1; }; });
  await page.click('#batch-print');
  assert.equal(await page.evaluate(() => window.__printed), 1);
  await page.emulateMedia({ media: 'print' });
  const shown = sel => page.$eval(sel, e => e.getClientRects().length > 0);
  assert.equal(await shown('#batch-report-head'), true);
  assert.equal(await shown('#batch-table'), true);
  assert.equal(await shown('#batch-verdict'), true);
  for (const gone of ['#view', '#controls', '#batch-run', '#batch-status']) {
    assert.equal(await page.$$eval(gone, es => es.some(e => e.getClientRects().length > 0)), false, `${gone} is not printed`);
  }
  const head = await page.$eval('#batch-report-head', e => e.innerText);
  const p = (await getState(page)).params;
  assert.match(head, /^Breaking-force test report\n/);
  assert.match(head, /Tested [A-Z][a-z]+ \d{1,2}, 20\d\d/);
  assert.match(head, /MCC tablet \(typical\): 10 tablets, seed 7\./);
  assert.match(head, new RegExp(`Size: diameter ${2 * p.r} mm, thickness ${p.h} mm`));
  assert.match(head, /quasi-static/);
  const link = head.match(/This test again: (\S+)/)[1];
  assert.match(link, /seed=7/);
  assert.match(link, /lo=180/);
  await page.screenshot({ path: join(ARTIFACTS, 'batchspec-report.png'), fullPage: true });
  const pdf = await page.pdf({ format: 'A4' });
  const pages = (pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) || []).length;
  assert.ok(pages >= 1 && pages <= 2, `${pages} pages`);
  (await import('node:fs')).writeFileSync(join(ARTIFACTS, 'batchspec-report.pdf'), pdf);
  // After printing, the page is the page again.
  await page.emulateMedia({ media: 'screen' });
  await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
  assert.equal(await page.evaluate(() => document.body.classList.contains('printing-batch') || document.querySelectorAll('.print-path').length > 0), false);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a report of a tablet whose size is hidden leaves the size out, and a page without links its link', async () => {
  const { page, context } = await open(env, `${BATCH}&hide=r`);
  await testAll(page);
  await page.evaluate(() => { window.print = () => {}; });
  await page.click('#batch-print');
  const head = await page.$eval('#batch-report-head', e => e.textContent);
  assert.doesNotMatch(head, /Size:|thickness/);
  assert.doesNotMatch(head, /This test again/, 'a page that hides values has no link of its own');
  await context.close();
});

// The Weibull plot (issue 33 §7): the fit the page says is the one of the strengths it shows,
// recomputed here (sorted, Benard's ranks, least squares); shown once the whole batch is tested;
// with m hidden (an exercise: read m off the plot), the points stay and no m is said.
const fitOf = strengths => {
  const x = [...strengths].sort((a, b) => a - b).map(Math.log);
  const n = x.length;
  const y = x.map((_, i) => Math.log(-Math.log(1 - (i + 1 - 0.3) / (n + 0.4))));
  const xm = x.reduce((a, v) => a + v, 0) / n;
  const ym = y.reduce((a, v) => a + v, 0) / n;
  const m = x.reduce((a, v, i) => a + (v - xm) * (y[i] - ym), 0) / x.reduce((a, v) => a + (v - xm) ** 2, 0);
  return { m, scale: Math.exp(xm - ym / m) };
};
// The page's number rule: significant digits, no trailing zeros.
const sig = (v, digits) => String(Number(v.toPrecision(digits)));
const tensileCells = page => page.$$eval('#batch-table tbody tr:not([data-untested])', trs => trs.map(tr => Number(tr.cells[2].dataset.value)));

test('the Weibull plot of a tested batch: its fitted m and σ_0 are the shown strengths\', beside the m and σ_0 set; not before the batch is done', async () => {
  const { page, errors, context } = await open(env, '?preset=mcc-typical&shape=cylinder&test=diametral&seed=7&m=8');
  await page.waitForSelector('#batch-run');
  assert.equal(await page.$eval('#batch-column .batch-weibull', e => e.hidden), true, 'no plot before a batch');
  // Crushed in turn: no plot while tablets are still to come.
  await page.evaluate(() => { window.__run = window.tabletSim.batch.run(); });
  await page.waitForFunction(() => window.tabletSim.batch.tested >= 2 && window.tabletSim.batch.tested < 10, null, { timeout: 30000 });
  assert.equal(await page.$eval('#batch-column .batch-weibull', e => e.hidden), true, 'no plot before the last tablet');
  await page.evaluate(() => window.__run);
  await page.waitForFunction(() => window.tabletSim.batch.tested === 10);
  await shown(page);
  await page.waitForFunction(() => document.getElementById('batch-weibull-fit')?.textContent);
  const strengths = await tensileCells(page);
  assert.equal(strengths.length, 10);
  const { m, scale } = fitOf(strengths);
  const text = await page.$eval('#batch-weibull-fit', e => e.textContent);
  assert.match(text, new RegExp(`Weibull modulus m = ${sig(m, 3)} \\(the batch was drawn with m = 8\\)`));
  const ts = (await getState(page)).params.ts;
  assert.match(text, new RegExp(`Scale parameter σ_0 = ${sig(scale, 4)} MPa: 63 % of such tablets break below it \\(drawn with ${ts} MPa\\)`));
  assert.equal(await page.$eval('#batch-weibull', e => e.getAttribute('role') === 'img' && e.querySelectorAll('canvas').length), 1);
  await page.locator('#batch-column .batch-weibull').screenshot({ path: join(ARTIFACTS, 'batchspec-weibull.png') });
  assert.deepEqual(errors, []);
  await context.close();

  const hidden = await open(env, `${BATCH}&m=8&hide=m`);
  await hidden.page.waitForFunction(() => document.getElementById('batch-weibull-fit')?.textContent);
  const said = await hidden.page.$eval('#batch-weibull-fit', e => e.textContent);
  assert.doesNotMatch(said, /m = \d/, said);
  assert.match(said, /The Weibull modulus m is the slope of a line through the points\./);
  assert.equal((await getState(hidden.page)).outputs.batch.weibull_ln_ln.length, 10);
  assert.deepEqual(hidden.errors, []);
  await hidden.context.close();
});
