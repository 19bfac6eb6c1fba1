// The page fits its screen (issue 19): no state scrolls sideways at 390, 800 or 1400 px (a broken
// tablet's current point was drawn past the chart's end; German readouts at 390 px pushed their
// values off the page), the force control is on a phone's first screen and stays there while the
// student scrolls to the readouts, and Play's maximum force is written and read in the page's
// decimal mark.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { start, open, getState, ARTIFACTS } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

const BROKEN = '?shape=cylinder&test=diametral&F=150';
const WIDTHS = [390, 800, 1400];

/** In the page: how far the document reaches past the viewport's width, and what reaches past. */
const SIDEWAYS = () => {
  const root = document.documentElement;
  const past = [...document.querySelectorAll('body *')].filter(e => e.getBoundingClientRect().right > root.clientWidth + 0.5)
    .slice(0, 5).map(e => `${e.tagName.toLowerCase()}${e.id ? '#' + e.id : ''}.${e.className}`);
  return { scrollWidth: root.scrollWidth, clientWidth: root.clientWidth, past };
};

test('no state scrolls sideways at 390, 800 or 1400 px', async () => {
  const states = ['', BROKEN, '?shape=biconvex&test=diametral&F=1e6', '?shape=cylinder&test=diametral&batch=10',
    '?preset=kostrolith-sphere&F=5&unload=5', '?lang=de&shape=biconvex&test=diametral&F=500', '?lang=de&explain=1&shape=biconvex&test=diametral', '?F=1e6&E=1',
    // A readout with a flag after its value (found by the fuzzer: 449 px wide at 390 px).
    '?shape=biconvex&r=1.7459524931413684&h=3&F=424.428',
    // A notice quoting a long run of digits (found by the fuzzer in WebKit: 479 px at 390 px).
    `?test=axial&sy=${'9'.repeat(400)}`,
    // The capsule's formula, explanation open (issue 31: 7 px sideways on a phone).
    '?shape=capsule&explain=1', '?shape=oval&band=2&explain=1&lang=fr'];
  for (const width of WIDTHS) {
    const context = await env.browser.newContext({ viewport: { width, height: 844 } });
    for (const q of states) {
      const { page, errors } = await open(env, q, { context });
      // After the charts' own layout: they size to their box on the frame after a resize.
      await page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));
      const s = await page.evaluate(SIDEWAYS);
      assert.ok(s.scrollWidth <= s.clientWidth, `${q || 'default'} at ${width} px: scrollWidth ${s.scrollWidth} > ${s.clientWidth}, past the edge: ${s.past}`);
      assert.deepEqual(errors, []);
      await page.close();
    }
    await context.close();
  }
});

test('a broken tablet\'s current point stays in its chart: the ✕ at the breaking force marks where it broke', async () => {
  const { page, errors, context } = await open(env, BROKEN, { viewport: { width: 1400, height: 900 } });
  const s = await getState(page);
  assert.equal(s.outputs.broken, true);
  assert.ok(s.outputs.force_n > s.outputs.breaking_force_n * 1.5, 'the force is well past the breaking force');
  const points = await page.$$eval('.chart-point', els => els.map(e => {
    const p = e.getBoundingClientRect(), o = e.parentElement.getBoundingClientRect();
    return { hidden: e.hidden, left: p.left, right: p.right, plotLeft: o.left, plotRight: o.right };
  }));
  assert.ok(points.length >= 3, 'a current point on each chart');
  // A point drawn is in its plot (a marker's radius and rim past the edge at most).
  for (const p of points.filter(q => !q.hidden)) assert.ok(p.right <= p.plotRight + 9 && p.left >= p.plotLeft - 9, JSON.stringify(p));
  const sw = await page.evaluate(SIDEWAYS);
  assert.ok(sw.scrollWidth <= sw.clientWidth, JSON.stringify(sw));
  // Back below the breaking force, the point is drawn again, on the curve.
  await page.evaluate(() => window.tabletSim.setParams({ F: 20 }));
  assert.ok(await page.$$eval('.chart-point', els => els.length >= 3 && els.every(e => !e.hidden)), 'the points are back below F_b');
  await page.screenshot({ path: join(ARTIFACTS, 'fit-broken-1400.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

/** In the page: the force slider's box and whether a press at its centre reaches it. */
const FORCE = () => {
  const s = document.getElementById('param-F');
  const r = s.getBoundingClientRect();
  const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
  return { top: r.top, bottom: r.bottom, width: r.width, reached: hit === s, innerHeight };
};

test('on a 390 × 844 phone the force slider is on the first screen and stays reachable down to the readouts', async () => {
  for (const q of ['', BROKEN]) {
    const { page, errors, context } = await open(env, q, { viewport: { width: 390, height: 844 }, context: await env.browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true }) });
    const first = await page.evaluate(FORCE);
    assert.equal(await page.evaluate(() => scrollY), 0);
    assert.ok(first.top >= 0 && first.bottom <= 844, `${q || 'default'}: the slider at ${first.top}…${first.bottom} px, on the first 844 px`);
    assert.ok(first.width >= 150 && first.reached, `${q || 'default'}: a usable slider, not covered: ${JSON.stringify(first)}`);
    if (!q) await page.screenshot({ path: join(ARTIFACTS, 'fit-phone-first-screen.png') });
    // Down at the readouts and charts: the slider is still on screen, and it still works.
    await page.evaluate(() => document.querySelector('.charts').scrollIntoView({ block: 'start' }));
    assert.ok(await page.evaluate(() => scrollY) > 844, 'scrolled past the first screen');
    await page.evaluate(() => document.querySelector('.readouts').scrollIntoView({ block: 'start' }));
    const down = await page.evaluate(FORCE);
    assert.ok(await page.evaluate(() => scrollY) > 0, 'scrolled to the readouts');
    assert.ok(down.top >= 0 && down.bottom <= down.innerHeight && down.reached, `at the readouts: ${JSON.stringify(down)}`);
    // The readouts' heading is not under it.
    const heading = await page.$eval('.readouts h2', h => { const r = h.getBoundingClientRect(); return document.elementFromPoint(r.left + 5, r.top + r.height / 2) === h; });
    assert.ok(heading, 'the readouts heading is visible, not covered');
    const F0 = (await getState(page)).params.F;
    await page.focus('#param-F');
    await page.keyboard.press('ArrowLeft');
    assert.ok((await getState(page)).params.F < F0, 'the force moves from there');
    if (!q) await page.screenshot({ path: join(ARTIFACTS, 'fit-phone-readouts.png') });
    // The end of the page can be scrolled clear of it.
    await page.evaluate(() => scrollTo(0, document.documentElement.scrollHeight));
    const last = await page.evaluate(() => { const f = document.querySelector('.foot'); const r = f.getBoundingClientRect(); return document.elementFromPoint(r.left + 5, r.bottom - 3)?.closest('.foot') === f; });
    assert.ok(last, 'the footer is not hidden under the force control');
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test('lang=de: Play\'s maximum force is written with a decimal comma and read in it', async () => {
  const { page, errors, context } = await open(env, '?lang=de&shape=cylinder&test=diametral');
  const fb = (await getState(page)).outputs.breaking_force_n;
  const shown = await page.inputValue('#play-max');
  assert.match(shown, /^\d+,\d+$/, `the breaking force rounded up, with a comma: ${shown}`);
  assert.ok(Number(shown.replace(',', '.')) >= fb, `${shown} ≥ ${fb}`);
  // A typed comma: the crush loads to 2.5 N.
  await page.fill('#play-max', '2,5');
  await page.dispatchEvent('#play-max', 'change');
  await page.evaluate(() => window.tabletSim.crush.step(40));
  assert.equal((await getState(page)).params.F, 2.5);
  assert.equal(await page.inputValue('#play-max'), '2,5');
  // A dot is read too, as in the other fields.
  await page.fill('#play-max', '3.5');
  await page.dispatchEvent('#play-max', 'change');
  await page.evaluate(() => window.tabletSim.crush.step(40));
  assert.equal((await getState(page)).params.F, 3.5);
  assert.deepEqual(errors, []);
  await context.close();
});
