// The stress map inside the tablet (issue 34): the panel #stress in the view, its module and wasm
// (www/teach/stress.js, www/pkg-stress) loaded with its first opening. A flat round tablet in the
// diametral test shows Hondros' disc (orange tension at the centre, purple compression under the
// platens, full colour at the tablet's strength); a sphere loaded axially the Hertz field below a
// contact (full colour at the micro-yield strength s_y, which p0 reaches at yield; its largest
// shear 0.47–0.49 a deep);
// other cases a note. The figures beside the map are the state's own outputs; the probe reads the
// stresses at a point (keyboard and pointer); the link keeps stress=<component>; hide=ts leaves no
// value in MPa; German reads German; axe-core finds nothing. The first two tests run in every
// engine (E2E_ENGINES, tests/e2e/engines.mjs), the rest in Chromium (harness.mjs).
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { start, open, getState, shown, notices, href, ARTIFACTS, ROOT } from './harness.mjs';
import { engines, launch, openPage, getState as stateOf } from './engines.mjs';
import { audit } from './axe.mjs';

const DISC = '?shape=cylinder&test=diametral';
const HERTZ = '?shape=sphere';

/** In the page: whether the panel shows field `kind` ('disc', 'hertz', or '' for the note that
 * there is none); for waitForFunction. */
const FIELD_IS = kind => document.getElementById('stress-body')?.dataset.field === kind;

/** In the page: the map's own pixels (its canvas's drawing buffer): how many are painted (inside
 * the tablet), how many tinted (neither the white of zero stress nor a grey or black line), a
 * hash, the mean colour of the tinted ones in a box round the centre and in a box just below the
 * top contact; and how many differ from the pixels of the last call (kept in the page). */
const MAP_PIXELS = () => {
  const c = document.getElementById('stress-map');
  const w = c.width, h = c.height;
  const d = c.getContext('2d').getImageData(0, 0, w, h).data;
  const tinted = i => d[i + 3] === 255 && Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) >= 12;
  let painted = 0, coloured = 0, hash = 0, differing = null;
  const before = window.__e2eStressPixels;
  if (before && before.length === d.length) differing = 0;
  for (let i = 0; i < d.length; i += 4) {
    if (d[i + 3]) painted++;
    if (tinted(i)) coloured++;
    hash = (hash * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2] + 17 * d[i + 3]) >>> 0;
    if (differing !== null && Math.abs(d[i] - before[i]) + Math.abs(d[i + 1] - before[i + 1]) + Math.abs(d[i + 2] - before[i + 2]) + Math.abs(d[i + 3] - before[i + 3]) > 24) differing++;
  }
  window.__e2eStressPixels = d;
  const mean = (x0, x1, y0, y1) => {
    const s = [0, 0, 0];
    let n = 0;
    for (let y = y0; y <= y1; y++) for (let x = x0; x <= x1; x++) {
      const i = 4 * (y * w + x);
      if (!tinted(i)) continue;
      n++;
      for (let k = 0; k < 3; k++) s[k] += d[i + k];
    }
    return n ? s.map(v => Math.round(v / n)) : null;
  };
  const cx = Math.round((w - 1) / 2), cy = Math.round((h - 1) / 2), k = Math.round(0.03 * w);
  return {
    width: w, height: h, painted, coloured, hash, differing,
    centre: mean(cx - k, cx + k, cy - k, cy + k),
    top: mean(cx - k, cx + k, 2, Math.round(0.04 * h)),
  };
};

/** In the page: the panel as a reader meets it. */
const PANEL = () => {
  const $ = id => document.getElementById(id);
  const visible = e => Boolean(e && e.getClientRects().length);
  const map = $('stress-map');
  return {
    open: $('stress').open,
    field: $('stress-body').dataset.field,
    component: $('stress-body').dataset.component,
    select: $('stress-component')?.value,
    options: [...($('stress-component')?.options || [])].map(o => o.value),
    mapVisible: visible(map),
    mapBox: map ? [map.clientWidth, map.clientHeight] : null,
    mapRole: map?.getAttribute('role'),
    mapTabindex: map?.getAttribute('tabindex'),
    mapLabel: map?.getAttribute('aria-label'),
    legendVisible: visible($('stress-legend')),
    legend: $('stress-legend-text')?.textContent,
    full: $('stress-legend-text')?.dataset.full,
    perUnit: $('stress-legend-text')?.dataset.mpaPerUnit,
    figures: $('stress-figures')?.textContent,
    probe: $('stress-probe')?.textContent,
    none: visible($('stress-none')) ? $('stress-none').textContent : null,
    text: $('stress-body').innerText,
  };
};

/** In the page: `values` as the page writes numbers (www/format.js) to `digits` significant
 * digits. */
const FORMAT = async ([values, digits]) => {
  const { formatNumber } = await import(new URL('www/format.js', document.baseURI));
  return values.map(v => formatNumber(v, digits));
};

const near = (a, b, rel = 1e-9) => Math.abs(a - b) <= rel * Math.max(Math.abs(a), Math.abs(b));

/** The disc's numbers from the state alone: the arcs' half-angle α = asin(b/R), the arc pressure
 * p = F/(2Rt·sin α) (the MPa of one unit of the map), and σx at the centre in units of p,
 * (2/π)(sin 2α − α) (Hondros). */
function discOf(s) {
  const alpha = Math.asin(s.outputs.contact_radius_mm / s.params.r);
  const p = s.params.F / (2 * s.params.r * s.params.h * Math.sin(alpha));
  return { alpha, p, centre: (2 / Math.PI) * (Math.sin(2 * alpha) - alpha) };
}

// ---- In every engine: the disc's map and its force -------------------------------------------

for (const engine of engines()) {
  describe(`${engine.name} stress map`, { skip: engine.missing || false }, () => {
    let browser;
    before(async () => { browser = await launch(engine.name); });
    after(async () => { await browser?.close(); });
    // Each test opens its page and closes it (WebKit's adapter drives one page at a time).
    const t = (title, fn) => test(`${engine.name}: ${title}`, { timeout: 120000 }, async () => {
      let page;
      try { await fn(async query => { page = await openPage(browser, query); return page; }); } finally { await page?.close(); }
    });

    t('opening "Stress inside the tablet" draws σx on the face: orange at the centre, purple under the platens; the legend at the strength, the figures the state\'s', async openP => {
      const page = await openP(`${DISC}&F=20`);
      assert.equal((await page.evaluate(PANEL)).open, false, 'the panel starts closed');
      assert.equal(await page.evaluate(() => document.getElementById('stress-body').childElementCount), 0, 'nothing loaded before it opens');
      // Its code, wasm and texts load when it opens, not with the page (issue 34).
      const loaded = () => page.evaluate(() => performance.getEntriesByType('resource').map(e => new URL(e.name).pathname)
        .filter(p => /\/pkg-stress\/|\/stress-[\w]+\.bundle\.js$|\.explain\.json$/.test(p)));
      assert.deepEqual(await loaded(), [], 'the map loads nothing before it opens');
      await page.evaluate(() => document.querySelector('#stress > summary').click());
      await page.waitForFunction(FIELD_IS, 'disc', 30000);
      assert.ok((await loaded()).some(p => p.endsWith('_bg.wasm')), `opened, the map has loaded its module: ${await loaded()}`);
      const panel = await page.evaluate(PANEL);
      assert.equal(panel.component, 'sx');
      assert.equal(panel.select, 'sx');
      assert.deepEqual(panel.options, ['sx', 'sy', 'shear']);
      assert.ok(panel.mapVisible && panel.mapBox[0] > 100 && panel.mapBox[1] > 100, `the map is shown (${panel.mapBox})`);
      assert.equal(panel.mapRole, 'img');
      assert.equal(panel.mapTabindex, '0');
      assert.match(panel.mapLabel, /σx/, 'the map is named with its component');
      assert.ok(panel.legendVisible, 'the legend is shown');
      assert.equal(panel.none, null, 'no "no field" note');

      const px = await page.evaluate(MAP_PIXELS);
      const disc = Math.PI / 4 * px.width * px.height;
      assert.ok(px.painted > 0.9 * disc && px.painted < 1.1 * disc, `the tablet's face is painted: ${px.painted} pixels of a disc of ${Math.round(disc)}`);
      assert.ok(px.coloured > 0.3 * disc, `most of the face is coloured, not white: ${px.coloured} of ${Math.round(disc)}`);
      assert.ok(px.centre && px.centre[0] > px.centre[2] + 40, `σx at the centre is tension, orange (r > b): rgb ${px.centre}`);
      assert.ok(px.top && px.top[2] > px.top[0] + 20, `σx just below the top contact is compression, purple (b > r): rgb ${px.top}`);
      const legendPainted = await page.evaluate(() => {
        const c = document.getElementById('stress-legend');
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 3; i < d.length; i += 4) if (d[i]) n++;
        return n / (c.width * c.height);
      });
      assert.ok(legendPainted > 0.95, `the legend's colour bar is painted (${legendPainted})`);

      const s = await stateOf(page);
      const o = s.outputs;
      assert.equal(o.broken, false, 'F = 20 N does not break it');
      // Full colour at the tablet's strength; one unit of the map is the arc pressure p.
      const full = Number(panel.full), perUnit = Number(panel.perUnit);
      const d = discOf(s);
      assert.ok(near(full * perUnit, o.tablet_strength_mpa), `full colour ${full} × ${perUnit} MPa = the strength ${o.tablet_strength_mpa} MPa`);
      assert.ok(near(perUnit, d.p), `MPa per unit ${perUnit} = the arc pressure F/(2Rt sin α) = ${d.p}`);
      assert.ok(near(perUnit * d.centre, o.centre_tension_mpa), `MPa per unit × σx(0)/p = ${perUnit * d.centre} = the centre tension ${o.centre_tension_mpa}`);
      const [strength, minus] = await page.evaluate(FORMAT, [[o.tablet_strength_mpa, -o.tablet_strength_mpa], 4]);
      assert.ok(panel.legend.includes(strength) && panel.legend.includes(minus) && /MPa/.test(panel.legend), `the legend runs from ${minus} to ${strength} MPa: "${panel.legend}"`);
      // The figures: the state's centre tension and Fell–Newton stress, and the arc pressure (the
      // MPa per unit), each to the precision it is shown (the digits: the Chromium test below).
      for (const [what, re, v] of [['the centre tension', /Centre: σx = (\S+) MPa/, o.centre_tension_mpa], ['the arc pressure', /arc pressure p = (\S+) MPa/, perUnit], ["Fell–Newton's stress", /2F\/\(πDt\) = (\S+) MPa/, o.tensile_stress_mpa]]) {
        const m = panel.figures.match(re);
        assert.ok(m && Math.abs(Number(m[1]) / v - 1) < 0.005, `the figures say ${what} ${v} MPa: "${panel.figures}"`);
      }
      await page.evaluate(() => document.getElementById('stress').scrollIntoView({ block: 'start' }));
      writeFileSync(join(ARTIFACTS, `stress-disc-${engine.name}.png`), await page.elementScreenshot('#stress'));
      assert.deepEqual(await page.errors(), []);
    });

    t('a larger force deepens the map\'s colours; its MPa per unit follows the centre tension', async openP => {
      const page = await openP(`${DISC}&F=20&stress=1`);
      await page.waitForFunction(FIELD_IS, 'disc', 30000);
      const s1 = await stateOf(page);
      const p1 = await page.evaluate(PANEL);
      const px1 = await page.evaluate(MAP_PIXELS);
      await page.evaluate(() => { window.tabletSim.setParams({ F: 50 }); });
      await page.waitForFunction(before => window.tabletSim.getState().params.F === 50 && document.getElementById('stress-legend-text').dataset.mpaPerUnit !== before, p1.perUnit, 15000);
      const s2 = await stateOf(page);
      const p2 = await page.evaluate(PANEL);
      const px2 = await page.evaluate(MAP_PIXELS);
      assert.equal(s2.outputs.broken, false, 'F = 50 N does not break it either');
      assert.ok(s2.outputs.centre_tension_mpa > 2 * s1.outputs.centre_tension_mpa, `the centre tension grows: ${s1.outputs.centre_tension_mpa} → ${s2.outputs.centre_tension_mpa} MPa`);
      assert.ok(px2.differing > 0.1 * px2.painted, `the map changed: ${px2.differing} of ${px2.painted} pixels`);
      assert.notEqual(px2.hash, px1.hash);
      assert.ok(px2.centre[2] < px1.centre[2] - 30, `the centre's orange deepens: rgb ${px1.centre} → ${px2.centre}`);
      for (const [s, p] of [[s1, p1], [s2, p2]]) {
        const perUnit = Number(p.perUnit);
        const d = discOf(s);
        assert.ok(near(perUnit * d.centre, s.outputs.centre_tension_mpa), `at F = ${s.params.F} N: MPa per unit ${perUnit} × σx(0)/p ${d.centre} = the centre tension ${s.outputs.centre_tension_mpa} MPa`);
        assert.ok(near(Number(p.full) * perUnit, s.outputs.tablet_strength_mpa), `at F = ${s.params.F} N full colour stays at the strength`);
      }
      assert.ok(Number(p2.perUnit) > Number(p1.perUnit), `MPa per unit grows with the force: ${p1.perUnit} → ${p2.perUnit}`);
      assert.deepEqual(await page.errors(), []);
    });
  });
}

// ---- Chromium: the rest ---------------------------------------------------------------------

describe('the stress map in Chromium', () => {
  let env;
  before(async () => { env = await start(); });
  after(async () => { await env?.stop(); });
  /** Opens `query` with the map open (stress=1 unless the query says stress=) and waits for its
   * field `kind`. */
  async function openMap(query, kind) {
    const opened = await open(env, /[?&]stress=/.test(query) ? query : `${query}&stress=1`);
    await opened.page.waitForFunction(FIELD_IS, kind, { timeout: 30000 });
    await shown(opened.page);
    return opened;
  }

  test('a sphere: the Hertz field below the contact, its largest shear 0.47–0.49 a deep, its colours growing with the force', { timeout: 120000 }, async () => {
    const { page, errors, context } = await openMap(HERTZ, 'hertz');
    const panel = await page.evaluate(PANEL);
    assert.equal(panel.component, 'shear', 'the largest shear first');
    assert.deepEqual(panel.options, ['shear', 'sz', 'sr', 'st']);
    assert.ok(panel.mapVisible, 'the map is shown');
    assert.match(panel.mapLabel, /below the contact/);
    const px1 = await page.evaluate(MAP_PIXELS);
    assert.ok(px1.painted === px1.width * px1.height, `the whole section is painted: ${px1.painted} of ${px1.width * px1.height}`);
    assert.ok(px1.coloured > 0.5 * px1.painted, `coloured: ${px1.coloured} of ${px1.painted}`);

    const s = await getState(page);
    const o = s.outputs;
    // Hertz's contact radius from the state's own p0 and F: F = (2/3)π a² p0.
    const a = Math.sqrt(3 * s.params.F / (2 * Math.PI * o.peak_pressure_mpa));
    assert.ok(o.max_shear_depth_mm / a >= 0.47 && o.max_shear_depth_mm / a <= 0.49, `the state's largest shear lies ${o.max_shear_depth_mm / a} a deep`);
    assert.ok(o.max_shear_mpa / o.peak_pressure_mpa > 0.30 && o.max_shear_mpa / o.peak_pressure_mpa < 0.32, `τmax/p0 = ${o.max_shear_mpa / o.peak_pressure_mpa}`);
    const depth = panel.figures.match(/(\d+[.,]\d+) a\b/);
    assert.ok(depth && Number(depth[1].replace(',', '.')) >= 0.47 && Number(depth[1].replace(',', '.')) <= 0.49, `the figures put the largest shear 0.47–0.49 a deep: "${panel.figures}"`);
    // The probe starts at the marker of the largest shear, on the axis.
    await page.focus('#stress-map');
    const [r0, z0] = await page.evaluate(FORMAT, [[0, Number(depth[1])], 2]);
    await page.waitForFunction(text => document.getElementById('stress-probe').textContent.startsWith(text), `At r = ${r0} a, depth z = ${z0} a:`);
    // Full colour at the micro-yield strength s_y, which p0 reaches at the yield force (the
    // shear at its share of it, τmax/p0): the same MPa at any force, so the colours grow with it.
    const scaleMpa = p => Number(p.full) * Number(p.perUnit);
    const want = s.params.sy * o.max_shear_mpa / o.peak_pressure_mpa;
    assert.ok(near(scaleMpa(panel), want, 1e-4), `full colour ${scaleMpa(panel)} MPa = s_y ${s.params.sy} MPa × τmax/p0 = ${want}`);
    assert.ok(near(Number(panel.perUnit), o.peak_pressure_mpa), `MPa per unit ${panel.perUnit} = p0 ${o.peak_pressure_mpa}`);
    await page.locator('#stress').screenshot({ path: join(ARTIFACTS, 'stress-hertz.png') });
    await page.evaluate(() => { window.tabletSim.setParams({ F: 1 }); });
    await page.waitForFunction(before => document.getElementById('stress-legend-text').dataset.mpaPerUnit !== before, panel.perUnit);
    const s2 = await getState(page);
    const panel2 = await page.evaluate(PANEL);
    const px2 = await page.evaluate(MAP_PIXELS);
    assert.ok(s2.outputs.peak_pressure_mpa < o.peak_pressure_mpa, 'p0 falls with the force');
    assert.ok(near(Number(panel2.perUnit), s2.outputs.peak_pressure_mpa), `MPa per unit ${panel2.perUnit} = p0 ${s2.outputs.peak_pressure_mpa}`);
    assert.ok(near(scaleMpa(panel2), scaleMpa(panel), 1e-6), `full colour stays at ${scaleMpa(panel)} MPa (${scaleMpa(panel2)})`);
    assert.ok(px2.differing > 0.1 * px2.painted, `the map's colours changed with the force: ${px2.differing} of ${px2.painted} pixels`);
    for (const [what, re, v] of [['p0', /p₀ = (\S+) MPa/, s2.outputs.peak_pressure_mpa], ['τmax', /shear is (\S+) MPa/, s2.outputs.max_shear_mpa], ['its depth', /= (\S+) mm below/, s2.outputs.max_shear_depth_mm]]) {
      const m = panel2.figures.match(re);
      assert.ok(m && Math.abs(Number(m[1]) / v - 1) < 0.005, `the figures say ${what} ${v}: "${panel2.figures}"`);
    }
    assert.deepEqual(errors, []);
    await context.close();
  });

  test('the figures write the state\'s numbers as the page writes numbers: 4 significant digits, as the readouts', { timeout: 120000 }, async () => {
    // Each figure the panel states, the state's value as formatNumber(v, 4) writes it (the
    // readout of the same Fell–Newton stress says it so beside the map).
    const wrong = [];
    for (const [query, kind, keys] of [
      [`${DISC}&F=20`, 'disc', ['centre_tension_mpa', 'tensile_stress_mpa']],
      [`${HERTZ}&F=1`, 'hertz', ['peak_pressure_mpa', 'max_shear_mpa', 'max_shear_depth_mm']],
    ]) {
      const { page, errors, context } = await openMap(query, kind);
      const o = (await getState(page)).outputs;
      const figures = await page.textContent('#stress-figures');
      const written = await page.evaluate(FORMAT, [keys.map(k => o[k]), 4]);
      const missing = keys.filter((k, i) => !new RegExp(`(?<![\\d.,])${written[i].replace('.', '\\.')}(?!\\d)`).test(figures));
      for (const k of missing) wrong.push(`${k} = ${o[k]} should read ${written[keys.indexOf(k)]}`);
      if (kind === 'disc' && missing.length) wrong.push(`the readout beside it: "${await page.textContent('#out-tensile_stress_mpa')}"`);
      if (missing.length) wrong.push(`the ${kind} figures say: "${figures}"`);
      assert.deepEqual(errors, []);
      await context.close();
    }
    assert.deepEqual(wrong, [], `the figures write the state's numbers to 4 significant digits, as the readouts do:\n${wrong.join('\n')}`);
  });

  test('the probe: focus the map and the arrow keys read the stresses at a point; Shift moves five steps; the pointer too', { timeout: 120000 }, async () => {
    const { page, errors, context } = await openMap(`${DISC}&F=20`, 'disc');
    assert.equal(await page.getAttribute('#stress-probe', 'aria-live'), 'polite');
    const probe = () => page.textContent('#stress-probe');
    const hint = await probe();
    assert.match(hint, /arrow keys/, 'before focus, the probe says how to use it');
    await page.focus('#stress-map');
    await page.waitForFunction(() => document.getElementById('stress-probe').textContent.startsWith('At x = 0 R, y = 0 R:'));
    const centre = await probe();
    assert.match(centre, /σx = [-\d.e]+ MPa \([-\d.e]+ p\), σy = /, `values in MPa and in p: "${centre}"`);
    const seen = [centre];
    const pixels = [(await page.evaluate(MAP_PIXELS)).hash];
    for (const key of ['ArrowRight', 'ArrowRight', 'ArrowRight', 'ArrowUp', 'ArrowUp']) {
      await page.keyboard.press(key);
      const now = await probe();
      assert.ok(!seen.includes(now), `${key} (press ${seen.length}) changed the probe: "${now}"`);
      seen.push(now);
      pixels.push((await page.evaluate(MAP_PIXELS)).hash);
    }
    assert.equal(new Set(pixels).size, pixels.length, 'the cross moves on the map with each key');
    assert.equal((await getState(page)).params.F, 20, 'the arrow keys move the probe, not the force');
    const [x, y, x5] = await page.evaluate(FORMAT, [[0.15, 0.1, 0.4], 4]);
    assert.ok(seen.at(-1).startsWith(`At x = ${x} R, y = ${y} R:`), `three steps right, two up: "${seen.at(-1)}"`);
    await page.keyboard.press('Shift+ArrowRight');
    assert.ok((await probe()).startsWith(`At x = ${x5} R, y = ${y} R:`), `Shift+ArrowRight moves five steps: "${await probe()}"`);
    // Out of the tablet the cross stays where it was (0.4 → 0.65 → 0.9, then 1.15 would be out).
    for (let i = 0; i < 3; i++) await page.keyboard.press('Shift+ArrowRight');
    const [x9] = await page.evaluate(FORMAT, [[0.9], 4]);
    assert.ok((await probe()).startsWith(`At x = ${x9} R, y = ${y} R:`), `the cross stays inside the tablet: "${await probe()}"`);
    // The pointer over the map: at (−0.5 R, 0.5 R).
    const box = await page.locator('#stress-map').boundingBox();
    await page.mouse.move(box.x + box.width * (1 - 0.5) / 2, box.y + box.height * (1 - 0.5) / 2);
    await page.waitForFunction(() => /^At x = -0\.\d+ R, y = 0\.\d+ R:/.test(document.getElementById('stress-probe').textContent));
    const m = (await probe()).match(/^At x = (-?[\d.]+) R, y = (-?[\d.]+) R:/);
    assert.ok(Math.abs(Number(m[1]) + 0.5) < 0.02 && Math.abs(Number(m[2]) - 0.5) < 0.02, `the pointer at (−0.5, 0.5) R: "${await probe()}"`);
    assert.deepEqual(errors, []);
    await context.close();
  });

  test('no closed-form field: a biconvex tablet on its edge, a flat cylinder squeezed axially and the unloading branch say so, with no map', { timeout: 120000 }, async () => {
    const cases = [
      ['?shape=biconvex&test=diametral', /No closed-form field exists for this shape/],
      ['?shape=cylinder', /flat-faced cylinder squeezed axially is not a Hertz contact/],
      ['?shape=sphere&F=2&unload=3', /unloading branch/],
    ];
    for (const [query, said] of cases) {
      const { page, errors, context } = await openMap(query, '');
      const panel = await page.evaluate(PANEL);
      assert.ok(panel.none, `${query}: the note is shown`);
      assert.match(panel.none, said, `${query}: "${panel.none}"`);
      assert.equal(panel.mapVisible, false, `${query}: no map`);
      assert.equal(panel.legendVisible, false, `${query}: no legend`);
      assert.equal(panel.text.trim(), panel.none.trim(), `${query}: the note alone`);
      assert.deepEqual(errors, []);
      await context.close();
    }
  });

  test('the link: choosing σy writes stress=sy, which reopens with σy; stress=bogus opens σx with a notice naming it', { timeout: 120000 }, async () => {
    const { page, errors, context } = await openMap(`${DISC}&F=20`, 'disc');
    const before = (await page.evaluate(MAP_PIXELS)).hash;
    await page.selectOption('#stress-component', 'sy');
    await page.waitForFunction(() => document.getElementById('stress-body').dataset.component === 'sy');
    assert.match(await page.getAttribute('#stress-map', 'aria-label'), /σy/);
    assert.notEqual((await page.evaluate(MAP_PIXELS)).hash, before, 'the map shows another component');
    const link = await href(page);
    assert.equal(new URL(link).searchParams.get('stress'), 'sy', `the address: ${link}`);
    // Closed, the panel leaves the link.
    await page.click('#stress > summary');
    await page.waitForFunction(() => !document.getElementById('stress').open);
    // The details' toggle event comes a task after `open` changes; then the address follows.
    await page.waitForFunction(() => !new URLSearchParams(location.search).has('stress'), null, { timeout: 5000 })
      .catch(() => {});
    assert.equal(new URL(await href(page)).searchParams.get('stress'), null, 'closed: no stress= in the address');
    assert.deepEqual(errors, []);
    await context.close();

    const again = await openMap(new URL(link).search, 'disc');
    const panel = await again.page.evaluate(PANEL);
    assert.equal(panel.open, true);
    assert.equal(panel.component, 'sy', 'the link reopens σy');
    assert.equal(panel.select, 'sy');
    assert.deepEqual(again.errors, []);
    await again.context.close();

    const bogus = await openMap(`${DISC}&F=20&stress=bogus`, 'disc');
    assert.equal((await bogus.page.evaluate(PANEL)).component, 'sx', 'the default component');
    const said = (await notices(bogus.page)).filter(n => n.key === 'stress');
    assert.equal(said.length, 1, JSON.stringify(await notices(bogus.page)));
    assert.match(said[0].text, /"bogus"/);
    assert.deepEqual(bogus.errors, []);
    await bogus.context.close();
  });

  test('hide=ts: the map says its values in units of p only; neither the strength nor the centre tension in MPa is anywhere in it', { timeout: 120000 }, async () => {
    const query = `${DISC}&F=50&ts=2.375`;
    /** Every text of the panel a reader meets, the probe moved off the centre too, and every
     * aria-label of the page. */
    const texts = async page => {
      await page.focus('#stress-map');
      const atCentre = await page.textContent('#stress-probe');
      await page.keyboard.press('ArrowRight');
      return page.evaluate(centre => [
        centre,
        document.getElementById('stress-body').innerText,
        JSON.stringify({ ...document.getElementById('stress-legend-text').dataset }),
        ...[...document.querySelectorAll('[aria-label]')].map(e => e.getAttribute('aria-label')),
      ].join('\n'), atCentre);
    };
    const leaks = async (page, text, values) => {
      const spellings = [...new Set((await Promise.all([3, 4, 5, 6].map(d => page.evaluate(FORMAT, [values, d])))).flat())]
        .filter(n => (n.match(/\d/g) || []).length >= 3);
      const found = [];
      for (const n of spellings) {
        const re = new RegExp(`(?<![\\d.,])${n.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}(?!\\d)`, 'g');
        for (const m of text.matchAll(re)) found.push(`${n}: …${text.slice(Math.max(0, m.index - 40), m.index + n.length + 20).replace(/\s+/g, ' ')}…`);
      }
      return { spellings, found };
    };
    // The same state without hide= says them (so the test can fail).
    const plain = await openMap(query, 'disc');
    const o = (await getState(plain.page)).outputs;
    const hidden = [o.tablet_strength_mpa, o.centre_tension_mpa, o.tensile_stress_mpa];
    assert.ok(hidden.every(Number.isFinite) && o.broken === false, JSON.stringify(hidden));
    const control = await leaks(plain.page, await texts(plain.page), hidden);
    assert.ok(control.found.length > 0, `the plain map says the values: ${control.spellings}`);
    await plain.context.close();

    const { page, errors, context } = await openMap(`${query}&hide=ts`, 'disc');
    const s = await getState(page);
    assert.deepEqual([s.outputs.tablet_strength_mpa, s.outputs.centre_tension_mpa, s.outputs.tensile_stress_mpa], [null, null, null], 'hidden in the state');
    const panel = await page.evaluate(PANEL);
    assert.equal(panel.perUnit, '', 'no MPa per unit');
    assert.match(panel.figures, /strength is hidden here/);
    assert.doesNotMatch(panel.legend, /\d MPa/, `the legend in units of p: "${panel.legend}"`);
    const text = await texts(page);
    assert.doesNotMatch(await page.textContent('#stress-probe'), /MPa/, 'the probe in units of p');
    const { spellings, found } = await leaks(page, text, hidden);
    assert.deepEqual(found, [], `none of ${spellings.join(', ')} in the map's texts`);
    assert.deepEqual(errors, []);
    await context.close();
  });

  for (const [name, query, kind] of [['the disc', `${DISC}&F=20`, 'disc'], ['the Hertz field', HERTZ, 'hertz']]) {
    test(`axe-core finds no violations with the map open: ${name}`, { timeout: 120000 }, async () => {
      const { page, errors, context } = await openMap(query, kind);
      await page.focus('#stress-map');
      await page.keyboard.press('ArrowRight');
      const violations = await audit(page);
      assert.deepEqual(violations, [], JSON.stringify(violations, null, 2));
      assert.deepEqual(errors, []);
      await context.close();
    });
  }

  test('lang=de: the panel reads German, with the decimal comma', { timeout: 120000 }, async () => {
    // The map's own sentences come with the explanation's (de.explain.json); its title with the page's.
    const de = { ...JSON.parse(readFileSync(join(ROOT, 'www/i18n/de.json'), 'utf8')), ...JSON.parse(readFileSync(join(ROOT, 'www/i18n/de.explain.json'), 'utf8')) };
    for (const [query, kind] of [[`${DISC}&F=20`, 'disc'], [HERTZ, 'hertz']]) {
      const { page, errors, context } = await openMap(`${query}&lang=de`, kind);
      assert.equal(await page.textContent('#stress > summary'), 'Spannung im Inneren der Tablette');
      assert.equal(await page.textContent('#stress-what'), de[`stress.what_${kind}`]);
      assert.equal(await page.textContent('label[for="stress-component"]'), de['stress.component']);
      const options = await page.$$eval('#stress-component option', os => os.map(o => [o.value, o.textContent]));
      assert.deepEqual(options, options.map(([v]) => [v, de[`stress.${kind}_${v}`]]));
      await page.focus('#stress-map');
      const panel = await page.evaluate(PANEL);
      assert.match(panel.legend, /^Skala: .* MPa \(/, panel.legend);
      assert.match(panel.figures, kind === 'disc' ? /^Mitte: σx = \d+,\d+ MPa/ : /^Größter Kontaktdruck p₀ = \d+(,\d+)? MPa/, panel.figures);
      assert.match(panel.probe, kind === 'disc' ? /^Bei x = 0 R, y = 0 R: σx = / : /^Bei r = 0 a, Tiefe z = 0,47 a: /, panel.probe);
      assert.match(panel.mapLabel, kind === 'disc' ? /^Karte von σx, quer/ : /^Karte von Größte Schubspannung unter dem Kontakt/);
      assert.doesNotMatch(panel.text, /\d\.\d/, 'no decimal point in German');
      assert.match(panel.text, /\d,\d/, 'the decimal comma');
      assert.deepEqual(errors, []);
      await context.close();
    }
  });
});
