// Boundary curves from a file, on the page (issue 22 §4), in each engine of tests/e2e/engines.mjs
// (Chromium by default; E2E_ENGINES=firefox,webkit under xvfb-run for the others): the page's own
// "OBJ: boundary curves" export opened again sets the same tablet; an elliptical set of curves is
// a shape only (force and charts off, the sentence shown, the link the last link-able state);
// each bad file gives a message naming its line and leaves the state and the canvas as they were.
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { ARTIFACTS } from './harness.mjs';
import { engines, launch, openPage, gotoPage, canvasStats, download, box, getState, href } from './engines.mjs';

/** Four closed ellipses (a × b mm, 64 points) at z = 0, 1, 2, 3 mm, as OBJ text. */
function ellipses(a = 5, b = 3) {
  const lines = [];
  for (let k = 0; k < 4; k++) {
    for (let j = 0; j < 64; j++) {
      const v = 2 * Math.PI * j / 64;
      lines.push(`v ${a * Math.cos(v)} ${b * Math.sin(v)} ${k}`);
    }
    const idx = Array.from({ length: 64 }, (_, j) => k * 64 + j + 1);
    lines.push(`l ${idx.join(' ')} ${idx[0]}`);
  }
  return lines.join('\n') + '\n';
}

// In the page: a File dropped on the 3D view, or chosen in the "Open boundary curves…" input.
// `size` > 0 makes a file of that many bytes instead (the size limit).
const give = (page, name, text, how = 'drop', size = 0) => page.evaluate(([name, text, how, size]) => {
  const file = new File([size ? new Uint8Array(size) : text], name, { type: 'text/plain' });
  const dt = new DataTransfer();
  dt.items.add(file);
  if (how === 'input') {
    const input = document.getElementById('open-curves-file');
    input.files = dt.files;
    input.dispatchEvent(new Event('change', { bubbles: true }));
  } else {
    document.getElementById('canvas-box').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }
}, [name, text, how, size]);

/** Waits for the import notice about `name`; returns its text. */
async function importNotice(page, name) {
  await page.waitForFunction(n => [...document.querySelectorAll('#notices li[data-key="import"]')].some(l => l.textContent.includes(n)), name);
  return page.evaluate(n => [...document.querySelectorAll('#notices li[data-key="import"]')].find(l => l.textContent.includes(n)).textContent, name);
}

// Two frames after the view is back at full resolution (a change may draw a frame at the
// interactive scale first, whose edges cover other pixels).
const settled = async page => {
  await page.waitForFunction(() => document.getElementById('view').dataset.quality !== 'interactive', null);
  await page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));
};

for (const engine of engines()) {
  describe(engine.name, { skip: engine.missing || false }, () => {
    let browser;
    before(async () => { browser = await launch(engine.name); });
    after(async () => { await browser?.close(); });
    const t = (title, fn) => test(`${engine.name}: ${title}`, { timeout: 180000 }, async () => {
      let page;
      try { await fn(async query => { page = await openPage(browser, query); return page; }); } finally { await page?.close(); }
    });

    t('the page\'s own boundary-curve export, opened again, is the same tablet', async open => {
      const page = await open('?shape=biconvex&r=5&h=4&band=2.5&F=0');
      const b = await box(page, '[data-export="curves-obj"]');
      await page.click(b.x + b.width / 2, b.y + b.height / 2);
      const { bytes } = await download(page, 0);
      const obj = bytes.toString('utf8');
      assert.equal(obj.split('\n').filter(l => l.startsWith('l ')).length, 12, 'band and two domes: 12 curves');
      await gotoPage(browser, page, '?shape=cylinder&r=3&h=2&F=10');
      await give(page, 'tablet-curves.obj', obj, 'input');
      const text = await importNotice(page, 'tablet-curves.obj');
      assert.match(text, /shape = biconvex, r = 5, h = 4, band = 2\.5/, text);
      const s = await getState(page);
      assert.deepEqual([s.params.shape, s.params.r, s.params.h, s.params.band, s.params.F], ['biconvex', 5, 4, 2.5, 0]);
      assert.equal(s.ui.not_used.F, undefined, 'a recognised tablet has its force');
    });

    t('an elliptical set of curves is a shape only: force and charts off, the sentence shown, the link the last link-able one', async open => {
      const page = await open('?shape=cylinder&r=3&h=2&F=10');
      const before = new URL(await href(page)).search;
      await give(page, 'ellipse.obj', ellipses());
      const text = await importNotice(page, 'ellipse.obj');
      assert.match(text, /4 boundary curves in 1 patches, shown as a shape only/, text);
      const s = await getState(page);
      assert.equal(s.ui.not_used.F, 'imported');
      // An elliptic cylinder 5 × 3 × 3 mm: π a b t = 141.37 mm³, within 1 %.
      assert.ok(Math.abs(s.outputs.volume_mm3 / (Math.PI * 5 * 3 * 3) - 1) < 0.01, String(s.outputs.volume_mm3));
      assert.ok(Math.abs(s.outputs.height_mm - 3) < 1e-9, String(s.outputs.height_mm));
      const ui = await page.evaluate(() => ({
        force: document.getElementById('param-F').disabled,
        field: document.getElementById('param-F-field').disabled,
        charts: document.querySelector('.charts').inert,
        chartsHidden: document.querySelector('.charts').hidden,
        playHidden: document.getElementById('play').hidden,
        note: document.getElementById('import-note').hidden ? null : document.getElementById('import-note').textContent,
        volume: document.getElementById('out-volume_mm3')?.hidden,
        displacement: document.getElementById('out-displacement_mm')?.hidden,
      }));
      assert.equal(ui.force, true, 'the force slider is off');
      assert.equal(ui.field, true, 'the force field is off');
      assert.equal(ui.charts, true, 'the charts are off');
      assert.equal(ui.chartsHidden, true, 'no law gives the shape a curve: the charts are not shown (not the last tablet\'s, greyed)');
      assert.equal(ui.playHidden, true, 'no crush without a law: hidden, not greyed');
      assert.match(ui.note ?? '', /no contact law/, String(ui.note));
      assert.match(ui.note ?? '', /cannot go in a share link/, String(ui.note));
      assert.equal(ui.volume, false, 'the volume is shown');
      assert.equal(ui.displacement, true, 'no contact law, no displacement');
      // Copy link: the last link-able state.
      const c = await box(page, '#copy-link');
      await page.click(c.x + c.width / 2, c.y + c.height / 2);
      await page.waitForFunction(() => document.getElementById('copy-status').textContent !== '');
      assert.equal(new URL(await href(page)).search, before);
      await settled(page);
      const stats = await canvasStats(page);
      writeFileSync(join(ARTIFACTS, `objimport-shape-only-${engine.name}.png`), stats.png);
      assert.ok(stats.fraction > 0.05, `the solid covers ${(stats.fraction * 100).toFixed(1)} % of the view`);
      // The shape menu says the file's shape, the material's and the law's controls are not
      // there (no law covers the shape), the mesh's are; no unloading sentence of the last tablet.
      const menu = await page.evaluate(() => {
        const shape = document.getElementById('param-shape');
        const row = id => document.getElementById(id)?.closest('.param');
        return {
          shown: shape.options[shape.selectedIndex].textContent,
          value: shape.value,
          material: row('param-preset')?.hidden,
          law: row('param-law')?.hidden,
          mesh: row('param-res')?.hidden,
          energy: document.getElementById('energy-line')?.hidden,
        };
      });
      assert.equal(menu.shown, 'From the file ellipse.obj');
      assert.equal(menu.value, '');
      assert.equal(menu.material, true, 'the material menu is not shown');
      assert.equal(menu.law, true, 'the law is not shown');
      assert.equal(menu.mesh, false, 'the mesh resolution is shown');
      assert.equal(menu.energy, true, 'the unloading sentence of the last tablet is not said');
      // Choosing a shape in that menu, even the last tablet's own, leaves the file's shape: the
      // force and the material are back.
      await page.evaluate(() => {
        const shape = document.getElementById('param-shape');
        shape.value = 'cylinder';
        shape.dispatchEvent(new Event('change', { bubbles: true }));
      });
      await settled(page);
      const back = await getState(page);
      assert.equal(back.ui.not_used.F, undefined);
      assert.equal(await page.evaluate(() => document.getElementById('param-F').disabled), false);
      assert.equal(await page.evaluate(() => document.getElementById('param-shape').options[0].value), 'sphere', 'the file\'s entry is gone');
      assert.equal(await page.evaluate(() => document.getElementById('param-preset').closest('.param').hidden), false);
      assert.deepEqual(await page.evaluate(() => [document.querySelector('.charts').hidden, document.querySelector('.charts').inert, document.getElementById('play').hidden]),
        [false, false, false], 'the charts and the crush are back');
    });

    t('each bad file: a message naming the line, and the state and the canvas unchanged', async open => {
      const page = await open('?shape=cylinder&r=3&h=2&F=10');
      // The baseline after a change that changes nothing (an unknown key's notice, dismissed):
      // the first frame can differ in its pixels from a redraw of the same state.
      const frames = () => page.evaluate(() => Number(document.getElementById('view').dataset.frames));
      const redrawn = n => page.waitForFunction(k => Number(document.getElementById('view').dataset.frames) > k, n);
      // The tablet's pixels: how many differ from the background (the page's idle calibration
      // redraws the same tablet with other low bits, so not a hash of every pixel).
      const covered = async () => (await canvasStats(page)).differing;
      let drawn = await frames();
      await page.evaluate(() => window.tabletSim.setParams({ no_such_key: 1 }));
      await page.evaluate(() => document.querySelector('#notices button').click());
      await redrawn(drawn);
      await settled(page);
      const canvas0 = await covered();
      const state0 = await getState(page);
      const many = 'v 0 0 0\n'.repeat(200001);
      const cases = [
        ['not-obj.obj', '<html><body>not curves</body></html>\n', /line 1: "<html><body>not/],
        ['nan.obj', 'v 0 0 0\nv NaN 0 0\n', /line 2: "NaN" is not a finite number/],
        ['huge.obj', 'v 0 0 0\nv 0 1e300 0\n', /line 2: the coordinate 1e300 lies beyond/],
        ['three.obj', ellipses().split('\n').slice(0, 195).join('\n') + '\n', /line 195: 3 curves, but a solid needs 4 per patch/],
        ['open.obj', ellipses().replace(/ 1\n/, '\n'), /line 65: the curve is open/],
        ['many.obj', many, /line 200001: more than 200000 vertices/],
        ['big.obj', '', /big\.obj is 5\.0 MB, over the limit of 5\.0 MB/, 5 * 1024 * 1024 + 1],
      ];
      for (const [name, text, expected, size] of cases) {
        drawn = await frames();
        await give(page, name, text, 'drop', size ?? 0);
        const said = await importNotice(page, name);
        assert.match(said, expected, said);
        assert.match(said, /kept the current tablet/, said);
        const s = await getState(page);
        assert.deepEqual(s.params, state0.params, name);
        assert.deepEqual(s.outputs, state0.outputs, name);
        // The notices box moves the view down the page: dismissed, the view is where it was.
        await page.evaluate(() => document.querySelector('#notices button').click());
        await redrawn(drawn);
        await settled(page);
        const now = await covered();
        assert.ok(Math.abs(now - canvas0) <= 0.005 * canvas0, `${name}: the tablet covers ${now} pixels, was ${canvas0}`);
      }
      assert.deepEqual(await page.errors(), []);
    });
  });
}
