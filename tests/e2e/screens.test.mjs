// The task screens (issue 23), in each engine: the first screen holds the lesson (3D view, force,
// key readouts, the first chart on a 1366 × 768 laptop; view and force on a 390 × 844 phone,
// the force still reachable down at the readouts), at most 12 controls before Advanced, the tab
// bar, screen= and adv= in links, old links on their own screen, axe-core on each screen.
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { ARTIFACTS } from './harness.mjs';
import { axeViolations } from './axe.mjs';
import { engines, launch, openPage, getState, href } from './engines.mjs';

const LAPTOP = { width: 1366, height: 768 };
const PHONE = { width: 390, height: 844 };
// The key readouts of each screen's task (issue 23: displacement, contact radius, regime or
// breaking force).
const KEY_READOUTS = {
  crush: ['displacement_mm', 'contact_radius_mm', 'regime'],
  breaking: ['contact_radius_mm', 'regime', 'breaking_force_n'],
  lab: ['displacement_mm', 'contact_radius_mm', 'regime'],
};
const OPEN = { crush: '', breaking: '?screen=breaking', lab: '?screen=lab' };

/** Where the lesson's parts are, in viewport pixels ({ top, bottom } or null when not shown). */
const layout = page => page.evaluate(keys => {
  const place = el => {
    if (!el) return null;
    const r = el.getBoundingClientRect();
    return r.width > 0 && r.height > 0 ? { top: r.top, bottom: r.bottom } : null;
  };
  const chart = document.querySelector('.charts .chart');
  return {
    height: innerHeight,
    screen: document.body.dataset.screen,
    view: place(document.getElementById('canvas-box')),
    force: place(document.querySelector('.param-force')),
    // The first chart: its caption and plot (uPlot's canvas).
    chart: chart && place(chart.querySelector('figcaption')) && place(chart.querySelector('canvas'))
      ? { top: place(chart.querySelector('figcaption')).top, bottom: place(chart.querySelector('canvas')).bottom } : null,
    readouts: Object.fromEntries(keys.map(k => [k, place(document.getElementById(`out-${k}`))])),
  };
}, [...new Set(Object.values(KEY_READOUTS).flat())]);

const inView = (p, height) => p !== null && p.top >= 0 && p.bottom <= height + 0.5;

/** The controls a student sees before "Advanced": visible inputs, menus and buttons of the page's
 * main part (the 3D view's Play panel, the task's controls) that come before its summary. */
const controlsBeforeAdvanced = page => page.evaluate(() => {
  const advanced = document.querySelector('#advanced > summary');
  const shown = el => el.getClientRects().length > 0 && getComputedStyle(el).visibility !== 'hidden';
  return [...document.querySelectorAll('#app input, #app select, #app button, #app textarea')]
    .filter(el => shown(el) && (advanced.compareDocumentPosition(el) & Node.DOCUMENT_POSITION_PRECEDING))
    .map(el => el.id || el.textContent.trim());
});

const clickOn = async (page, selector) => {
  const b = await page.evaluate(s => { const el = document.querySelector(s); el.scrollIntoView({ block: 'center' }); const r = el.getBoundingClientRect(); return { x: r.x + r.width / 2, y: r.y + r.height / 2 }; }, selector);
  await page.click(b.x, b.y);
};

for (const engine of engines()) {
  describe(engine.name, { skip: engine.missing || false }, () => {
    let browser;
    before(async () => { browser = await launch(engine.name); });
    after(async () => { await browser?.close(); });
    const t = (title, fn) => test(`${engine.name}: ${title}`, { timeout: 180000 }, async () => {
      const pages = [];
      const opened = async (query, size) => {
        const p = await openPage(browser, query, size);
        // Closed once, by the test or at its end.
        const close = p.close.bind(p);
        let closed = false;
        p.close = async () => { if (!closed) { closed = true; await close(); } };
        pages.push(p);
        return p;
      };
      try { await fn(opened); } finally { for (const p of pages) await p.close(); }
    });

    t('on a 1366 × 768 laptop each screen shows the view, the force, its key readouts and the first chart, in English and German', async open => {
      // German: the longest labels of the four languages.
      for (const [screen, query] of [...Object.entries(OPEN), ...Object.entries(OPEN).map(([s, q]) => [s, `${q || '?'}${q ? '&' : ''}lang=de`])]) {
        const page = await open(query, LAPTOP);
        const l = await layout(page);
        writeFileSync(join(ARTIFACTS, `screen-${engine.name}-${screen}${query.includes('lang=de') ? '-de' : ''}-1366.png`), await page.screenshot());
        assert.equal(l.screen, screen);
        assert.ok(inView(l.view, l.height), `${screen}: view ${JSON.stringify(l.view)}`);
        assert.ok(inView(l.force, l.height), `${screen}: force ${JSON.stringify(l.force)}`);
        for (const k of KEY_READOUTS[screen]) assert.ok(inView(l.readouts[k], l.height), `${screen}: readout ${k} ${JSON.stringify(l.readouts[k])}`);
        assert.ok(inView(l.chart, l.height), `${screen}: first chart ${JSON.stringify(l.chart)} in ${l.height}`);
        assert.deepEqual(await page.errors(), []);
        await page.close();
      }
    });

    t('on a 390 × 844 phone the view and the force are on the first screen, the force still in reach at the readouts and charts', async open => {
      for (const [screen, query] of Object.entries(OPEN)) {
        const page = await open(query, PHONE);
        const l = await layout(page);
        writeFileSync(join(ARTIFACTS, `screen-${engine.name}-${screen}-390.png`), await page.screenshot());
        assert.ok(inView(l.view, l.height), `${screen}: view ${JSON.stringify(l.view)}`);
        assert.ok(inView(l.force, l.height), `${screen}: force ${JSON.stringify(l.force)}`);
        for (const target of ['#readouts', '.charts']) {
          await page.evaluate(s => document.querySelector(s).scrollIntoView({ block: 'start' }), target);
          const m = await layout(page);
          assert.ok(inView(m.force, m.height), `${screen}, scrolled to ${target}: force ${JSON.stringify(m.force)}`);
        }
        assert.deepEqual(await page.errors(), []);
        await page.close();
      }
    });

    t('the default screen shows at most 12 controls before Advanced, and Advanced is closed', async open => {
      const page = await open('', LAPTOP);
      const before = await controlsBeforeAdvanced(page);
      assert.ok(before.length <= 12, `${before.length} controls: ${before.join(', ')}`);
      assert.ok(before.includes('param-F') && before.includes('param-shape') && before.includes('param-preset'), before.join(', '));
      assert.equal(await page.evaluate(() => document.getElementById('advanced').open), false);
      // Research settings are there, under Advanced; what does not apply is hidden, not greyed.
      const rows = await page.evaluate(() => Object.fromEntries(['modes', 'yield', 'law', 'az', 'fric', 'test', 'ts'].map(k => {
        const row = document.querySelector(`.param[data-key="${k}"]`);
        return [k, { advanced: Boolean(row.closest('#advanced')), hidden: row.hidden }];
      })));
      for (const k of ['modes', 'yield', 'law', 'az']) assert.deepEqual(rows[k], { advanced: true, hidden: false }, k);
      for (const k of ['fric', 'test', 'ts']) assert.equal(rows[k].hidden, true, `${k} does not apply to a sphere's crush`);
    });

    t('the tabs switch the task: the breaking test stands a flat-faced tablet on its edge, Play past F_b; the lab offers both tests', async open => {
      const page = await open('', LAPTOP);
      await clickOn(page, '#screen-tab-breaking');
      await page.waitForFunction(() => document.body.dataset.screen === 'breaking' && window.tabletSim.getState().params.test === 'diametral');
      let s = await getState(page);
      assert.equal(s.params.shape, 'cylinder');
      assert.ok(s.ui.play.default_max_force_n > s.outputs.breaking_force_n, `Play to ${s.ui.play.default_max_force_n} N, F_b ${s.outputs.breaking_force_n} N`);
      assert.equal(await page.evaluate(() => document.getElementById('screen-tab-breaking').getAttribute('aria-current')), 'page');
      await page.waitForFunction(() => !document.getElementById('batch').hidden);
      // The breaking test's own: no sphere in its menus, no test menu.
      assert.deepEqual(await page.evaluate(() => [...document.querySelectorAll('#param-shape option')].filter(o => !o.disabled).map(o => o.value)), ['cylinder', 'biconvex', 'capsule', 'oval']);
      assert.equal(await page.evaluate(() => document.querySelector('.param[data-key="test"]').hidden), true);
      // The link needs no screen=: a diametral test opens on it.
      assert.equal(new URL(await href(page)).searchParams.get('screen'), null);
      // Arrow keys move between the screens too.
      await page.evaluate(() => document.getElementById('screen-tab-breaking').focus());
      await page.press('ArrowRight');
      await page.waitForFunction(() => document.body.dataset.screen === 'lab');
      assert.equal(await page.evaluate(() => document.activeElement.id), 'screen-tab-lab');
      assert.equal(await page.evaluate(() => document.querySelector('.param[data-key="test"]').hidden), false);
      assert.equal(new URL(await href(page)).searchParams.get('screen'), 'lab');
      await clickOn(page, '#screen-tab-crush');
      await page.waitForFunction(() => document.body.dataset.screen === 'crush' && window.tabletSim.getState().params.test === 'axial');
      s = await getState(page);
      assert.equal(s.params.preset, 'mcc-typical', 'the material stays where the crush can use it');
      assert.deepEqual(await page.errors(), []);
    });

    t('screen= and adv= reopen the screen and Advanced; old links open on their state\'s screen unchanged', async open => {
      const page = await open('?shape=cylinder&preset=mcc-typical&test=diametral&F=50&screen=lab&adv=1', LAPTOP);
      assert.equal(await page.evaluate(() => document.body.dataset.screen), 'lab');
      assert.equal(await page.evaluate(() => document.getElementById('advanced').open), true);
      const url = new URL(await href(page));
      assert.equal(url.searchParams.get('screen'), 'lab');
      assert.equal(url.searchParams.get('adv'), '1');
      await page.close();
      const old = await open('?shape=biconvex&test=diametral&F=33.3&r=5&h=4&band=2.5', LAPTOP);
      assert.equal(await old.evaluate(() => document.body.dataset.screen), 'breaking');
      const s = await getState(old);
      assert.deepEqual([s.params.F, s.params.r, s.params.h, s.params.band, s.params.test], [33.3, 5, 4, 2.5, 'diametral']);
      await old.close();
      const bad = await open('?screen=nowhere', LAPTOP);
      assert.equal(await bad.evaluate(() => document.body.dataset.screen), 'crush');
      const text = await bad.evaluate(() => document.getElementById('notices').textContent);
      assert.match(text, /nowhere/);
      assert.deepEqual(await bad.errors(), []);
    });

    t('axe-core finds nothing on each screen, Advanced open and closed', async open => {
      for (const query of ['', '?screen=breaking', '?screen=lab&adv=1']) {
        const page = await open(query, LAPTOP);
        const violations = await axeViolations(page);
        assert.deepEqual(violations, [], `${query}: ${JSON.stringify(violations, null, 2)}`);
        await page.close();
      }
    });
  });
}
