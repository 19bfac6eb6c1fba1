// hide= (issue 21, issue 31): outputs and parameter values the student does not see, in each
// engine (E2E_ENGINES; Chromium by default). A mystery tablet (preset=custom&E=…&sy=…&hide=E,sy&lock=…)
// leaves no hidden value in the page's visible text (every <details> opened first, so the data
// tables and Advanced count), in a slider's aria-valuetext, in the readouts, the chart tables or
// the CSV/OBJ exports, nor in the page's own state (the in-page API's), while the crush runs on
// them; only the host page has them (the message API: app.hostValues); hidden outputs read
// "hidden" and their chart series go; a hidden parameter is locked; an unknown name is said in a
// notice; the page's address stays the author's link and no other link is offered.
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { engines, launch, openPage, getState, notices, href, download } from './engines.mjs';

const E = 2345;
const SY = 67.8;
const MYSTERY = `?preset=custom&E=${E}&sy=${SY}&hide=E,sy&lock=E,nu,sy,r`;
// The hidden values as any page or file could spell them (2345, 2 345, 2,345, 2.345e3; 67.8, 67,8).
const LEAK = /(?<![\d.,])(2[\s.,\u202f\u00a0]?345|67[.,]8)(?![\d])/;

/** Everything the page shows as text, with every <details> open (tables, Advanced, panels). */
const visibleText = page => page.evaluate(() => {
  for (const d of document.querySelectorAll('details')) d.open = true;
  return document.body.innerText;
});
const valueTexts = page => page.evaluate(() => [...document.querySelectorAll('[aria-valuetext]')].map(e => e.getAttribute('aria-valuetext')).join('\n'));
const readoutTexts = page => page.evaluate(() => [...document.querySelectorAll('#readouts dd, #coefficients dd')].map(d => `${d.dataset.key}=${d.textContent}|${d.dataset.value}`).join('\n'));
/** Every text a reader meets: the visible text (every <details> open), the visible fields'
 * values, the live region, and every aria-label, aria-valuetext, title and alt. */
const everyText = page => page.evaluate(() => {
  for (const d of document.querySelectorAll('details')) d.open = true;
  const names = ['aria-label', 'aria-valuetext', 'title', 'alt'];
  const attrs = [...document.querySelectorAll(names.map(n => `[${n}]`).join())].flatMap(e => names.map(n => e.getAttribute(n) || ''));
  const fields = [...document.querySelectorAll('input, select, textarea')]
    .filter(e => !e.closest('[hidden]') && !e.hidden && !['range', 'radio', 'checkbox', 'hidden'].includes(e.type)).map(e => e.value);
  return [document.title, document.body.innerText, document.getElementById('live').textContent, ...attrs, ...fields].join('\n');
});
/** Each of `values` as the page writes a number (www/format.js, to 3 … 6 significant digits),
 * those of at least 3 digits (a shorter one is many numbers). */
const spelled = (page, values) => page.evaluate(async vs => {
  const { formatNumber } = await import(new URL('www/format.js', document.baseURI));
  const all = vs.flatMap(v => [3, 4, 5, 6].map(d => formatNumber(v, d)));
  return [...new Set(all)].filter(n => (n.match(/\d/g) || []).length >= 3);
}, values);
/** The hidden values `values` found in every text of the page, each with its context. */
async function leaks(page, values) {
  const text = await everyText(page);
  const found = [];
  for (const n of await spelled(page, values)) {
    const re = new RegExp(`(?<![\\d.,])${n.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}(?!\\d)`, 'g');
    for (const m of text.matchAll(re)) found.push(`${n}: …${text.slice(Math.max(0, m.index - 50), m.index + n.length + 20).replace(/\s+/g, ' ')}…`);
  }
  return found;
}
/** Waits until the live region has said the state after `act` (it speaks 700 ms after a change). */
async function spoken(page, act) {
  await page.evaluate(() => { document.getElementById('live').textContent = ''; });
  await act();
  await page.waitForFunction(() => document.getElementById('live').textContent !== '', null, 10000);
}

/** The state's values, hidden ones included: what the host page gets (the message API). */
const hostValues = page => page.evaluate(() => window.__tabletSimApp.hostValues());

/** Clicks an export button (in its panel, opened) and returns the downloaded file's text. */
async function exported(page, kind, n) {
  await page.evaluate(k => {
    const b = document.querySelector(`[data-export="${k}"]`);
    b.closest('details')?.setAttribute('open', '');
    b.click();
  }, kind);
  return (await download(page, n)).bytes.toString('utf8');
}

for (const engine of engines()) {
  describe(`${engine.name} hide=`, { skip: engine.missing || false }, () => {
    let browser;
    before(async () => { browser = await launch(engine.name); });
    after(async () => { await browser?.close(); });

    test('a mystery tablet: E and s_y are nowhere on the page or in its exports, the crush runs on them', async () => {
      const page = await openPage(browser, MYSTERY);
      const s = await getState(page);
      // The page's own state has them null; the host's has them, and the model uses them.
      assert.equal(s.params.E, null);
      assert.equal(s.params.sy, null);
      assert.equal((await hostValues(page)).params.E, E);
      assert.equal((await hostValues(page)).params.sy, SY);
      for (const key of ['E', 'sy']) {
        assert.equal(await page.evaluate(k => document.getElementById(`param-${k}-hidden`)?.textContent, key), 'hidden');
        assert.equal(await page.evaluate(k => [document.getElementById(`param-${k}`).hidden, document.getElementById(`param-${k}-field`).hidden, document.getElementById(`param-${k}`).disabled].join(), key), 'true,true,true');
      }
      // A typed change from the page's own script is refused (a hidden key is locked).
      await page.evaluate(() => window.tabletSim.setParams({ E: 100, F: 1 }));
      assert.equal((await hostValues(page)).params.E, E);
      const text = await visibleText(page);
      assert.ok(text.includes('hidden'), 'the controls say "hidden"');
      assert.doesNotMatch(text, LEAK, 'no hidden value in the visible text');
      assert.doesNotMatch(await valueTexts(page), LEAK, 'no hidden value in aria-valuetext');
      assert.doesNotMatch(await readoutTexts(page), LEAK, 'no hidden value in the readouts');
      const csv = await exported(page, 'csv', 0);
      assert.match(csv, /^# param,F,/m, 'the CSV has the other parameters');
      assert.doesNotMatch(csv, /^# param,(E|sy),/m);
      assert.doesNotMatch(csv, /[?&]?(E|sy)=/, 'the CSV query leaves out E and sy');
      assert.doesNotMatch(csv, LEAK, 'no hidden value in the CSV');
      assert.doesNotMatch(await exported(page, 'curves-obj', 1), LEAK);
      assert.doesNotMatch((await exported(page, 'obj', 2)).split('\n').filter(l => l.startsWith('#')).join('\n'), LEAK);
      // The page's address stays the author's link (it writes no link of its state, which would
      // carry the values), and Copy link and Embed are off, saying why.
      assert.match(await href(page), /[?&]hide=E,sy(&|$)/);
      assert.doesNotMatch(await href(page), /[?&]F=1(&|$)/, 'not the state after the change of F');
      assert.deepEqual(await page.evaluate(() => ['copy-link', 'embed-button'].map(id => document.getElementById(id).disabled)), [true, true]);
      assert.match(await page.evaluate(() => document.getElementById('copy-status').textContent), /hides some values/);
      await page.close();
    });

    test('hidden outputs read "hidden", lose their chart series and CSV rows; an unknown name is noticed', async () => {
      const plain = await openPage(browser, '?preset=kostrolith-sphere&F=12');
      const shown = await plain.evaluate(() => document.getElementById('out-yield_force_n').textContent);
      await plain.close();
      assert.match(shown, /\d/);
      const page = await openPage(browser, '?preset=kostrolith-sphere&F=12&hide=yield_force_n,plastic_onset_force_n,displacement_mm,nonsense');
      const s = await getState(page);
      assert.equal(s.outputs.yield_force_n, null, 'not even in the page\'s state');
      assert.equal(typeof (await hostValues(page)).outputs.yield_force_n, 'number', 'the host has it');
      assert.match(await page.evaluate(() => document.getElementById('out-yield_force_n').textContent), /^hidden/);
      assert.match(await page.evaluate(() => document.getElementById('out-displacement_mm').textContent), /^hidden/);
      assert.ok(!(await visibleText(page)).includes(shown), `the yield force ${shown} is not shown`);
      assert.equal(await page.evaluate(() => document.getElementById('chart-displacement').dataset.yieldLabel ?? ''), '', 'no yield marker');
      const curves = await page.evaluate(() => window.tabletSim.getCurves().charts.flatMap(c => c.series.map(x => x.curve)));
      assert.ok(!curves.includes('displacement_mm'), `no displacement series: ${curves}`);
      assert.ok(curves.includes('contact_radius_mm'));
      const csv = await exported(page, 'csv', 0);
      assert.doesNotMatch(csv, /^# output,(yield_force|displacement),/m);
      assert.match(csv, /^# output,contact_radius,/m);
      assert.match(csv, /^force_N,contact_radius_mm,/m, 'the displacement column is dropped');
      assert.deepEqual((await notices(page)).filter(n => n.key === 'hide').map(n => /nonsense/.test(n.text)), [true]);
      await page.close();
    });

    test('no hidden value in any text or aria text: Play, the unloading, the explanation, the live region', async () => {
      const query = '?preset=kostrolith-sphere&F=7.345&unload=7.345&explain=1&hide=F,unload,displacement_mm,energy_absorbed_nmm,residual_displacement_mm';
      // The values this state hides, as the host has them.
      const hidden = s => [s.params.F, s.outputs.displacement_mm, s.outputs.energy_absorbed_nmm, s.outputs.residual_displacement_mm].filter(Number.isFinite);
      // The same state without hide= says them: the test can fail. (First, and closed before the
      // hidden page opens: WebKit's adapter drives one page at a time.)
      const plain = await openPage(browser, query.replace(/&hide=.*/, ''));
      await spoken(plain, () => plain.evaluate(() => window.tabletSim.setParams({ nu: 0.31 })));
      assert.ok((await leaks(plain, hidden(await hostValues(plain)))).length > 0, 'the plain page says them');
      await plain.close();
      const page = await openPage(browser, query);
      // The explanation's prose (with its live numbers) is there before the page is read.
      await page.waitForFunction(() => document.getElementById('explain-body').dataset.loaded === '1', null, 10000);
      await spoken(page, () => page.evaluate(() => window.tabletSim.setParams({ nu: 0.31 })));
      assert.equal(await page.evaluate(() => document.querySelector('#explain-body [data-x="force"]').textContent), '–');
      assert.deepEqual(await leaks(page, hidden(await hostValues(page))), [], 'opened');
      // Play at its maximum (its slider's aria-valuetext and status say the force and the
      // displacement there), then at its end (the unloaded state's sentence).
      for (const steps of [40, 40]) {
        await spoken(page, () => page.evaluate(n => window.tabletSim.crush.step(n), steps));
        assert.deepEqual(await leaks(page, hidden(await hostValues(page))), [], `after ${steps} steps`);
      }
      await page.close();
    });

    test('no hidden value in the batch panel: its table, summary, status and kept batch', async () => {
      const page = await openPage(browser, '?preset=mcc-typical&test=diametral&seed=7&batch=10&hide=tensile_stress_mpa');
      await page.evaluate(() => window.tabletSim.batch.testAll());
      await page.evaluate(() => window.tabletSim.batch.keep());
      const s = await hostValues(page);
      const b = s.outputs.batch;
      const values = [...b.tensile_mpa, b.tensile_mean_mpa, b.tensile_sd_mpa, s.outputs.tensile_stress_mpa];
      assert.deepEqual((await getState(page)).outputs.batch.tensile_mpa, [], 'the page\'s state has none');
      assert.deepEqual(await leaks(page, values), []);
      assert.match(await page.evaluate(() => document.querySelector('#batch-table tbody tr td:last-child').textContent), /^hidden$/);
      assert.match(await page.evaluate(() => document.getElementById('batch-summary').textContent), /^Breaking force/);
      const csv = await exported(page, 'batch-csv', 0);
      assert.match(csv, /^tablet,breaking_force_N$/m);
      await page.close();
      // Hidden breaking forces: their column, summary sentence and strip chart go.
      const forces = await openPage(browser, '?preset=mcc-typical&test=diametral&seed=7&batch=10&hide=breaking_force_n');
      await forces.evaluate(() => window.tabletSim.batch.testAll());
      assert.equal(await forces.evaluate(() => document.querySelector('#batch-table tbody tr td').textContent), 'hidden');
      assert.match(await forces.evaluate(() => document.getElementById('batch-summary').textContent), /^Tensile strength/);
      assert.equal(await forces.evaluate(() => document.getElementById('batch-chart').closest('figure').hidden), true);
      await forces.close();
    });

    test('a mystery tablet pinned: the pinned curve\'s name does not say E', async () => {
      const page = await openPage(browser, MYSTERY);
      await page.evaluate(() => document.getElementById('pin-button').click());
      await page.waitForFunction(() => document.getElementById('pin-label').textContent !== '');
      assert.deepEqual(await leaks(page, [E, SY]), []);
      await page.close();
    });
  });
}
