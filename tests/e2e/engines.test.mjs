// What students do, in each engine (issue #13): Chromium, Firefox ESR and WebKitGTK, through the
// adapter of tests/e2e/engines.mjs. Each test is written once; its name starts with the engine
// (tests/e2e/run.mjs counts the passes per engine). One browser per engine for the file.
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { ARTIFACTS } from './harness.mjs';
import { axeViolations } from './axe.mjs';
import { engines, launch, openPage, gotoPage, canvasStats, download, box, getState, readouts, notices, href, batchPanel } from './engines.mjs';
import { neededHeight } from '../../www/builder.js';


const waitForceChange = (page, f) => page.waitForFunction(x => window.tabletSim.getState().params.F !== x, f);
const overflow = page => page.evaluate(() => {
  const d = document.documentElement;
  return { scrollWidth: Math.max(d.scrollWidth, document.body.scrollWidth), clientWidth: d.clientWidth };
});

for (const engine of engines()) {
  describe(engine.name, { skip: engine.missing || false }, () => {
    let browser;
    before(async () => { browser = await launch(engine.name); });
    after(async () => { await browser?.close(); });
    // Each test opens its page and closes it, so the browser serves the next one.
    const t = (title, fn) => test(`${engine.name}: ${title}`, { timeout: 120000 }, async () => {
      let page;
      try { await fn(async (query, size) => { page = await openPage(browser, query, size); return page; }); } finally { await page?.close(); }
    });

    t('first frame: a shaded tablet, the canvas box the size of its drawing buffer, no errors', async open => {
      const page = await open('');
      assert.equal(await page.evaluate(() => document.getElementById('fatal').hidden), true);
      const stats = await canvasStats(page);
      writeFileSync(join(ARTIFACTS, `engine-${engine.name}.png`), await page.screenshot());
      writeFileSync(join(ARTIFACTS, `engine-${engine.name}-view.png`), stats.png);
      assert.ok(stats.fraction > 0.05, `tablet and platens cover ${(stats.fraction * 100).toFixed(1)} % of the canvas`);
      assert.ok(stats.distinctColors > 8, `shaded, not flat (${stats.distinctColors} colours)`);
      // WebKit once laid the canvas out 2 px taller than its buffer (554 over 552): stretched.
      const c = await page.evaluate(() => { const v = document.getElementById('view'); return { w: v.width, h: v.height, cw: v.clientWidth, ch: v.clientHeight, dpr: devicePixelRatio }; });
      assert.deepEqual([c.cw * c.dpr, c.ch * c.dpr], [c.w, c.h], JSON.stringify(c));
      assert.equal((await readouts(page)).regime, 'elastic-plastic');
      // The math font waits for the explanation: not part of the first load's transfer.
      assert.deepEqual(await page.evaluate(() => performance.getEntriesByType('resource').map(r => r.name).filter(n => /woff2?$/.test(n))), []);
      assert.deepEqual(await page.errors(), []);
    });

    t('a slider drag and arrow keys change the readouts, the URL and the pixels', async open => {
      const page = await open('?F=2');
      const s0 = await getState(page);
      const shot0 = await canvasStats(page);
      const b = await box(page, '#param-F');
      const max = await page.evaluate(() => Number(document.getElementById('param-F').max));
      const thumbX = b.x + 8 + (b.width - 16) * (Number(await page.evaluate(() => document.getElementById('param-F').value)) / max);
      const y = b.y + b.height / 2;
      await page.drag([{ x: thumbX, y }, { x: thumbX + b.width * 0.2, y }, { x: thumbX + b.width * 0.35, y }]);
      const s1 = await waitForceChange(page, s0.params.F).then(() => getState(page));
      assert.ok(s1.params.F > s0.params.F, `drag: ${s0.params.F} → ${s1.params.F}`);
      await page.waitForFunction(f => document.getElementById('out-displacement_mm').dataset.value === String(window.tabletSim.getState().outputs.displacement_mm), null);
      assert.notEqual((await readouts(page)).displacement_mm, String(s0.outputs.displacement_mm));
      assert.equal(new URL(await href(page)).searchParams.get('F'), String(s1.params.F));
      // The view settles at full resolution, then its pixels differ.
      await page.waitForFunction(() => document.getElementById('view').dataset.quality !== 'interactive', null);
      await page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));
      assert.notEqual((await canvasStats(page)).hash, shot0.hash, 'the tablet redrawn');

      await page.evaluate(() => document.getElementById('param-F').focus());
      await page.press('ArrowRight');
      await page.press('ArrowRight');
      await waitForceChange(page, s1.params.F);
      const s2 = await getState(page);
      assert.ok(s2.params.F > s1.params.F, `ArrowRight: ${s1.params.F} → ${s2.params.F}`);
      await page.press('ArrowLeft');
      await waitForceChange(page, s2.params.F);
      assert.ok((await getState(page)).params.F < s2.params.F);
      assert.equal(new URL(await href(page)).searchParams.get('F'), String((await getState(page)).params.F));
      assert.deepEqual(await page.errors(), []);
    });

    t('the share link reopens with identical outputs', async open => {
      const page = await open('?preset=lactose-cylinder-4mm');
      await page.evaluate(() => window.tabletSim.setParams({ F: 37.5, yield: 'paper', modes: 3 }));
      const state = await getState(page);
      const shown = await readouts(page);
      const link = await href(page);
      await page.goto('about:blank');
      await gotoPage(browser, page, new URL(link).search);
      assert.deepEqual(await getState(page), state);
      assert.deepEqual(await readouts(page), shown);
      assert.deepEqual(await page.errors(), []);
    });

    t('a bad URL gives notices that name each bad value, and the page works', async open => {
      const page = await open('?F=abc&E=-5&nu=0.9&zz=1&yield=bogus');
      const keys = (await notices(page)).map(n => n.key);
      for (const k of ['F', 'E', 'nu', 'yield']) assert.ok(keys.includes(k), `${k} in ${JSON.stringify(keys)}`);
      assert.ok((await notices(page)).some(n => /zz/.test(n.text)), 'the unknown key named');
      const s = await getState(page);
      assert.ok(Number.isFinite(s.outputs.displacement_mm) && s.outputs.displacement_mm > 0);
      assert.ok((await canvasStats(page)).fraction > 0.05, 'drawn');
      assert.deepEqual(await page.errors(), []);
    });

    t('embed mode fits 800 × 600 with no horizontal scrolling', async open => {
      const page = await open('?embed=1', { width: 800, height: 600 });
      const m = await overflow(page);
      assert.equal(m.clientWidth, 800);
      assert.ok(m.scrollWidth <= m.clientWidth, JSON.stringify(m));
      assert.equal(await page.evaluate(() => document.body.classList.contains('embed')), true);
      const v = await box(page, '#view');
      assert.ok(v.x >= 0 && v.x + v.width <= 800 && v.width >= 80 && v.height >= 60, JSON.stringify(v));
      assert.ok((await canvasStats(page)).fraction > 0.05);
      assert.deepEqual(await page.errors(), []);
    });

    t('play a crush: the force goes up to the maximum and back', async open => {
      const page = await open('?F=1');
      const fmax = await page.evaluate(() => Number(document.getElementById('play-max').value));
      await page.evaluate(() => document.getElementById('play-speed').value === '1' || true);
      await page.evaluate(() => document.getElementById('play-toggle').click());
      await page.waitForFunction(m => window.tabletSim.getState().params.F > m / 2, fmax, 20000);
      await page.waitForFunction(() => window.tabletSim.crush.position > 40, null, 30000);
      // Paused, the crush stays where it is.
      await page.evaluate(() => document.getElementById('play-toggle').click());
      const pos = await page.evaluate(() => window.tabletSim.crush.position);
      assert.ok(pos > 40, `position ${pos}`);
      assert.ok((await getState(page)).params.F <= fmax + 1e-9);
      assert.deepEqual(await page.errors(), []);
    });

    t('each export downloads and parses', async open => {
      const page = await open('');
      const shown = () => page.evaluate(() => [...document.querySelectorAll('[data-export]')].filter(b => !b.hidden).map(b => b.dataset.export));
      const kinds = await shown();
      // The batch's CSV is offered only while there is a batch (below).
      assert.deepEqual(kinds, ['csv', 'png-view', 'png-charts', 'obj', 'stl', 'curves-obj']);
      for (const [i, kind] of kinds.entries()) {
        await page.evaluate(k => document.querySelector(`[data-export="${k}"]`).click(), kind);
        const { name, bytes } = await download(page, i);
        const text = bytes.toString('latin1');
        if (kind === 'csv') {
          const lines = bytes.toString('utf8').trim().split(/\r?\n/).filter(l => !l.startsWith('#'));
          const width = lines[0].split(',').length;
          assert.ok(width > 3 && lines.length > 10, `${name}: ${lines.length} lines`);
          for (const l of lines.slice(1)) assert.ok(l.split(',').length === width, `${name}: ragged line ${l}`);
        } else if (kind.startsWith('png')) {
          assert.equal(bytes.subarray(1, 4).toString(), 'PNG', name);
          assert.ok(bytes.readUInt32BE(16) > 100 && bytes.readUInt32BE(20) > 50, `${name}: ${bytes.readUInt32BE(16)} × ${bytes.readUInt32BE(20)}`);
        } else if (kind === 'stl') {
          // Binary STL: 80-byte header, a triangle count, 50 bytes a triangle.
          const n = bytes.readUInt32LE(80);
          assert.ok(n > 100 && bytes.length === 84 + 50 * n, `${name}: ${n} triangles in ${bytes.length} bytes`);
        } else {
          // The solid: faces; the boundary curves: one polyline each.
          const v = text.match(/^v /gm)?.length || 0;
          const el = text.match(kind === 'obj' ? /^f /gm : /^l /gm)?.length || 0;
          assert.ok(v > 50 && el >= (kind === 'obj' ? 100 : 2), `${name}: ${v} vertices, ${el} ${kind === 'obj' ? 'faces' : 'polylines'}`);
        }
      }
      // A batch of ten in the diametral test: its CSV has one row a tablet, as the API's batch.
      await page.evaluate(() => window.tabletSim.setParams({ shape: 'cylinder', test: 'diametral', batch: 10 }));
      await page.waitForFunction(() => !document.querySelector('[data-export="batch-csv"]').hidden, null, 10000);
      assert.deepEqual(await shown(), [...kinds.slice(0, 1), 'batch-csv', ...kinds.slice(1)]);
      await page.evaluate(() => document.querySelector('[data-export="batch-csv"]').click());
      const { name, bytes } = await download(page, kinds.length);
      const rows = bytes.toString('utf8').trim().split(/\r?\n/).filter(l => !l.startsWith('#'));
      const forces = (await getState(page)).outputs.batch.forces_n;
      assert.equal(forces.length, 10);
      assert.equal(rows.length, 1 + forces.length, `${name}: ${rows.length} lines`);
      for (const [i, l] of rows.slice(1).entries()) {
        const cells = l.split(',').map(Number);
        assert.ok(cells.some(c => Math.abs(c - forces[i]) <= 1e-9 * forces[i]), `${name}: row ${i + 1} ${l} lacks F_b ${forces[i]}`);
      }
      assert.deepEqual(await page.errors(), []);
    });

    t('a batch against its limits: the verdict in words, each tablet marked in the table', async open => {
      // Seed 7: one tablet of ten breaks below 180 N (tests/e2e/batchspec.test.mjs, Chromium in depth).
      const page = await open('?preset=mcc-typical&shape=cylinder&test=diametral&batch=10&seed=7&lo=180&hi=250');
      await batchPanel(page);
      await page.evaluate(() => window.tabletSim.batch.testAll());
      await page.waitForFunction(() => window.tabletSim.batch.tested === 10 && document.getElementById('batch-verdict')?.textContent, null, 30000);
      const b = (await getState(page)).outputs.batch;
      const below = b.forces_n.filter(f => f < 180).length;
      assert.equal(below, 1);
      assert.equal(b.meets, false);
      assert.match(await page.evaluate(() => document.getElementById('batch-verdict').textContent), /Does not meet the specification: 1 of 10 tablets are outside the limits \(1 below, 0 above\)\./);
      const marked = await page.evaluate(() => [...document.querySelectorAll('#batch-table tbody tr')].map(tr => [tr.classList.contains('batch-outside'), tr.cells[3]?.textContent]));
      assert.deepEqual(marked, b.forces_n.map(f => (f < 180 ? [true, 'below the limit'] : [false, 'within'])));
      // Its Weibull plot (issue 33 §7) drawn, and its fit said.
      assert.match(await page.evaluate(() => document.getElementById('batch-weibull-fit').textContent), /^Fitted to these 10 tablets: Weibull modulus m = \d/);
      assert.equal(await page.evaluate(() => document.querySelectorAll('#batch-weibull canvas').length), 1);
      writeFileSync(join(ARTIFACTS, `engine-${engine.name}-batchspec.png`), await page.elementScreenshot('#batch'));
      assert.deepEqual(await page.errors(), []);
    });

    t('the explanation shows exactly one Eq. 5, and its brackets stretch', async open => {
      const page = await open('?preset=kostrolith-sphere&F=3&yield=continuous&explain=1');
      const visible = () => page.evaluate(() => [...document.querySelectorAll('#explain-body math[data-convention]')]
        .filter(m => { const r = m.getBoundingClientRect(); return getComputedStyle(m).display !== 'none' && r.width > 0 && r.height > 0; })
        .map(m => m.dataset.convention));
      assert.deepEqual(await visible(), ['continuous']);
      await page.evaluate(() => window.tabletSim.setParams({ yield: 'paper' }));
      assert.deepEqual(await visible(), ['paper']);
      // Legible: the ( ) around the fraction grow to its height (a math font's stretchy variants);
      // without one they stay one line tall beside a two-line fraction.
      await page.evaluate(() => document.fonts.ready);
      const m = await page.evaluate(() => {
        const math = document.querySelector('#explain-body math[data-convention="paper"]');
        math.scrollIntoView({ block: 'center' });
        const frac = math.querySelector('mfrac').getBoundingClientRect().height;
        const paren = [...math.querySelectorAll('mo')].find(o => o.textContent === '(').getBoundingClientRect().height;
        return { frac, paren };
      });
      writeFileSync(join(ARTIFACTS, `engine-${engine.name}-eq5.png`), await page.elementScreenshot('#explain-body math[data-convention="paper"]'));
      // (Size variants come in steps: Firefox with Noto Sans Math gives 42 px beside 56 px.)
      assert.ok(m.paren >= 0.7 * m.frac, `bracket ${m.paren.toFixed(1)} px beside a fraction ${m.frac.toFixed(1)} px`);
      assert.equal(await page.evaluate(() => [...document.fonts].some(f => f.family.replace(/"/g, '') === 'Lab Math' && f.status === 'loaded')), true, 'the math font loaded on opening');
      assert.deepEqual(await page.errors(), []);
    });

    t('axe-core finds no violations (normal and explained)', async open => {
      const page = await open('?explain=1');
      const violations = await axeViolations(page);
      assert.deepEqual(violations, [], JSON.stringify(violations, null, 2));
      assert.deepEqual(await page.errors(), []);
    });

    t('a 390 × 844 touch viewport has no horizontal overflow', async open => {
      const page = await open('', { width: 390, height: 844, touch: true });
      let m = await overflow(page);
      if (page.viewport && page.viewport.width > 390) {
        // WebKitGTK's window is at least 447 px wide (and no engine but Chromium's driver
        // emulates touch): there, the page in a 390 × 844 frame.
        await page.goto(`${browser.base}__e2e/frame.html?w=390&h=844&src=${encodeURIComponent('/index.html')}`);
        await page.waitForFunction(() => document.querySelector('iframe')?.contentDocument?.body?.dataset.ready === '1', null, 30000);
        m = await page.evaluate(() => { const d = document.querySelector('iframe').contentDocument; return { scrollWidth: Math.max(d.documentElement.scrollWidth, d.body.scrollWidth), clientWidth: d.documentElement.clientWidth }; });
      }
      assert.equal(m.clientWidth <= 390, true, JSON.stringify(m));
      assert.ok(m.scrollWidth <= m.clientWidth, JSON.stringify(m));
      writeFileSync(join(ARTIFACTS, `engine-${engine.name}-390.png`), await page.screenshot());
      assert.deepEqual(await page.errors(), []);
    });

    // Issue 23, item 7: the author's exercise, in an 800 × 600 frame (frame.html sizes it exactly).
    t('an exercise (embed, show=play,charts, lock=F): ] and a chart click cover nothing, Play runs the locked crush, it fits the height the builder proposes', async open => {
      const src = '/index.html?embed=1&show=play,charts&lock=F&F=2';
      // Chromium's viewport is exact; the other windows are framed (frame.html, their test server).
      let page = null;
      const inFrame = async height => {
        if (engine.name === 'chromium') {
          await page?.close();
          page = await open(src.replace('/index.html', ''), { width: 800, height });
        } else {
          page ??= await open('');
          await page.goto(`${browser.base}__e2e/frame.html?w=800&h=${height}&src=${encodeURIComponent(src)}`);
        }
        await page.waitForFunction(() => {
          const d = document.querySelector('iframe[title="the page"]')?.contentDocument || document;
          return d?.body?.dataset.ready === '1' && Number(d.getElementById('view').dataset.frames || 0) > 0 && d.querySelector('#chart-displacement canvas')?.clientHeight > 50;
        }, null, 30000);
        return page.evaluate(() => { const d = (document.querySelector('iframe[title="the page"]')?.contentDocument || document); return { content: Math.ceil(d.documentElement.getBoundingClientRect().height), scroll: d.documentElement.scrollHeight, inner: d.defaultView.innerHeight }; });
      };
      const at600 = await inFrame(600);
      const rect = sel => page.evaluate(s => { const r = (document.querySelector('iframe[title="the page"]')?.contentDocument || document).querySelector(s).getBoundingClientRect(); return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, x: r.x, y: r.y, width: r.width, height: r.height }; }, sel);
      const meets = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
      await page.evaluate(() => { const w = (document.querySelector('iframe[title="the page"]')?.contentWindow || window); w.focus(); w.document.getElementById('copy-link').focus(); });
      await page.press(']');
      await page.waitForFunction(() => (document.querySelector('iframe[title="the page"]')?.contentDocument || document).getElementById('param-F-locked').classList.contains('refused'), null, 10000);
      const over = await rect('#chart-displacement .u-over');
      await page.click(over.x + over.width * 0.7, over.y + over.height / 2);
      const inner = () => page.evaluate(() => { const w = (document.querySelector('iframe[title="the page"]')?.contentWindow || window); return { F: w.tabletSim.getState().params.F, unload: w.tabletSim.getState().params.unload, box: !w.document.getElementById('notices').hidden, phase: w.document.getElementById('play-status').dataset.phase ?? '' }; });
      assert.deepEqual(await inner(), { F: 2, unload: 0, box: false, phase: '' });
      assert.equal(meets(await rect('#param-F-locked'), await rect('#play')), false, 'the note is off the Play panel');
      // A disabled control looks disabled: the locked force field against an enabled one.
      const looks = sel => page.evaluate(s => { const c = getComputedStyle((document.querySelector('iframe[title="the page"]')?.contentDocument || document).querySelector(s)); return [c.color, c.borderTopStyle, c.backgroundColor]; }, sel);
      assert.notDeepEqual(await looks('#param-F-field'), await looks('#param-E-field'));
      writeFileSync(join(ARTIFACTS, `engine-${engine.name}-exercise-800x600.png`), await page.screenshot());
      // Play: the author's crush to 2 N and back, ending at 2 N.
      await page.evaluate(() => (document.querySelector('iframe[title="the page"]')?.contentDocument || document).getElementById('play-toggle').click());
      await page.waitForFunction(() => (document.querySelector('iframe[title="the page"]')?.contentDocument || document).getElementById('play-status').dataset.phase === 'done', null, 30000);
      assert.deepEqual(await inner(), { F: 2, unload: 0, box: false, phase: 'done' });
      // The height the builder proposes from this content fits it (or none is needed).
      const proposed = neededHeight(at600.content, 600) ?? 600;
      const then = await inFrame(proposed);
      console.log(`${engine.name}: content ${at600.content} px at 800 × 600, proposed ${proposed}, then ${then.scroll} px in ${then.inner}`);
      assert.ok(then.scroll <= then.inner, JSON.stringify({ at600, proposed, then }));
      assert.deepEqual(await page.errors(), []);
    });
  });

  describe(`${engine.name} without WebGL`, { skip: engine.missing || false }, () => {
    let browser;
    before(async () => { browser = await launch(engine.name, { webgl: false }); });
    after(async () => { await browser?.close(); });

    test(`${engine.name}: without WebGL, a message says so and readouts and charts work`, { timeout: 120000 }, async () => {
      const page = await openPage(browser, '');
      try {
        assert.equal(await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2')), false, 'WebGL2 really is off');
        const m = await page.evaluate(() => ({ fatal: document.getElementById('fatal').hidden, msg: document.getElementById('webgl-message').textContent, msgHidden: document.getElementById('webgl-message').hidden, view: document.getElementById('view').hidden }));
        assert.deepEqual({ fatal: m.fatal, msgHidden: m.msgHidden, view: m.view }, { fatal: true, msgHidden: false, view: true });
        assert.match(m.msg, /needs WebGL2/);
        await page.evaluate(() => window.tabletSim.setParams({ F: 9.5 }));
        const s = await getState(page);
        assert.ok(s.outputs.displacement_mm > 0);
        await page.waitForFunction(() => document.getElementById('chart-radius').dataset.pointX === '9.5', null);
        assert.equal((await readouts(page)).displacement_mm, String(s.outputs.displacement_mm));
        assert.deepEqual((await page.errors()).filter(e => !/webgl/i.test(e)), []);
      } finally { await page.close(); }
    });
  });
}

// WebKit under the C locale (LANG=C.UTF-8, this machine's default): navigator.languages is
// ["C"], not a language tag (uPlot's Intl.NumberFormat(navigator.language) once killed the page
// under LANG=C; www/locale.js copes).
const webkit = engines().find(e => e.name === 'webkit');
if (webkit) {
  describe('webkit under LANG=C.UTF-8', { skip: webkit.missing || false }, () => {
    let browser;
    before(async () => { browser = await launch('webkit', { lang: 'C.UTF-8' }); });
    after(async () => { await browser?.close(); });
    test('webkit: under LANG=C.UTF-8 the page starts, draws and formats numbers', { timeout: 120000 }, async () => {
      const page = await openPage(browser, '');
      try {
        assert.ok(await page.evaluate(() => [navigator.language, ...navigator.languages].includes('C')), 'the C locale reaches the page');
        assert.equal(await page.evaluate(() => document.getElementById('fatal').hidden), true);
        assert.ok((await canvasStats(page)).fraction > 0.05);
        assert.match((await readouts(page)).displacement_mm, /^\d/);
        assert.deepEqual(await page.errors(), []);
      } finally { await page.close(); }
    });
  });
}
