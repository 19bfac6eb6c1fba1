// The guard of lock= and hide= (issue 31) driven as a student would, in each engine
// (E2E_ENGINES; Chromium by default): random sequences of what the page offers (type a value
// good or bad, choose in a menu, drop a file on the view, step a crush, test a batch, open a
// screen, press a key, Reset) on links that lock and hide, with fast-check's model-based
// commands. After each step, on the DOM and the page's address: a locked key keeps its value (as
// the host has it; a crush may move a locked force until its next step), no hidden value is in
// any text a reader meets (the visible text with every <details> open, the fields, the live
// region, every aria-label, aria-valuetext, title and alt, the files it saves: CSV and OBJ), nor
// in the page's own state, and the
// address stays the author's link; no error. GUARD_E2E_SEED and GUARD_E2E_RUNS replay a run.
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fc from 'fast-check';
import { engines, launch, openPage, getState, batchPanel } from './engines.mjs';

const SEED = Number(process.env.GUARD_E2E_SEED ?? 31);
const RUNS = Number(process.env.GUARD_E2E_RUNS ?? 3);

/** Links that lock and hide, the values they hide given to 6 or 7 digits (a test of 4 digits
 * then cannot meet them by chance). */
const LINKS = [
  '?preset=custom&shape=sphere&E=2345.67&nu=0.3&sy=67.8123&r=0.7&F=0.2&hide=E,sy&lock=E,nu,sy,r',
  '?preset=kostrolith-sphere&F=3.1234&lock=F&hide=yield_force_n',
  '?preset=mcc-typical&shape=cylinder&test=diametral&ts=2.34567&seed=7&hide=ts&lock=batch',
  '?preset=mcc-typical&shape=cylinder&F=41.2345&lock=shape&hide=F',
];

/** In the page: the values a reader must not meet: the hidden params' and outputs' as the host has them. */
const HIDDEN = () => {
  const app = window.__tabletSimApp;
  const v = app.hostValues();
  return [
    ...app.hidden.params.map(k => v.params[k]),
    ...app.hidden.outputs.map(k => v.outputs[k]),
  ].filter(x => typeof x === 'number' && Number.isFinite(x) && x !== 0);
};

/** In the page: every text a reader meets, and the numbers of `values` found in it (as the page
 * writes numbers, www/format.js, to 5 or 6 significant digits: a page of data tables meets a
 * value's 4 digits by chance; the core's model test, tests/guard_model.rs, checks those by taint
 * against a twin session). */
const LEAKS = async values => {
  for (const d of document.querySelectorAll('details')) d.open = true;
  const names = ['aria-label', 'aria-valuetext', 'title', 'alt'];
  const attrs = [...document.querySelectorAll(names.map(n => `[${n}]`).join())].flatMap(e => names.map(n => e.getAttribute(n) || ''));
  const fields = [...document.querySelectorAll('input, select, textarea')]
    .filter(e => !e.closest('[hidden]') && !e.hidden && !['range', 'radio', 'checkbox', 'hidden'].includes(e.type)).map(e => e.value);
  // The files the page saved (engines.mjs keeps each download in the page): a CSV or OBJ a
  // student gets is read too.
  const saved = (window.__e2eDownloads || []).filter(d => d.done && d.base64).map(d => `${d.name}\n${atob(d.base64)}`);
  const text = [document.title, document.body.innerText, document.getElementById('live').textContent, ...attrs, ...fields, ...saved].join('\n');
  // The page's number rule is the core's (www/format.js setNumberRule): installed here from a
  // module of its own, as www/main.js installs it.
  const format = await import(new URL('www/format.js', document.baseURI));
  const core = await import(new URL('www/pkg/tablet_crushing_lab.js', document.baseURI));
  await core.default();
  format.setNumberRule({ number: core.formatNumber, fixed: core.formatFixed });
  const { formatNumber } = format;
  const spelled = [...new Set(values.flatMap(v => [5, 6].map(d => formatNumber(v, d))))].filter(n => (n.match(/\d/g) || []).length >= 5);
  const found = [];
  for (const n of spelled) {
    const re = new RegExp(`(?<![\\d.,])${n.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}(?!\\d)`);
    const m = text.match(re);
    if (m) found.push(`${n}: …${text.slice(Math.max(0, m.index - 40), m.index + n.length + 20).replace(/\s+/g, ' ')}…`);
  }
  return found;
};

/** In the page: a file of another tablet's curves (a cylinder the page would recognise), dropped
 * on the 3D view as a user drops one. Returns how many files the page had opened before: it reads
 * a dropped file in a task of its own (www/import.js), then opens it (app.openCurves, counted
 * here), or says why it opens none, on the same path. */
const DROP = () => {
  const app = window.__tabletSimApp;
  if (!app.e2eOpened) {
    const own = app.openCurves;
    app.e2eOpened = { n: 0 };
    app.openCurves = function (...args) { try { return own.apply(this, args); } finally { app.e2eOpened.n++; } };
  }
  const opened = app.e2eOpened.n;
  const lab = window.__tabletSimApp.newLab('shape=cylinder&preset=mcc-typical&r=4.321&h=2.5&F=0');
  const text = lab.exportCurvesObj();
  lab.free();
  const dt = new DataTransfer();
  dt.items.add(new File([text], 'tablet.obj', { type: 'model/obj' }));
  const box = document.getElementById('canvas-box');
  box.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
  box.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  return opened;
};

// Each command acts through the DOM where a student would (a field typed into and left, a menu
// chosen, a button clicked) and reports whether it could (a control off the screen is skipped).
const act = (page, fn, arg) => page.evaluate(fn, arg);

class TypeField {
  constructor(key, text) { Object.assign(this, { key, text }); }
  check() { return true; }
  async run(m, r) {
    await act(r.page, ([key, text]) => {
      const f = document.getElementById(`param-${key}-field`);
      if (!f || f.disabled || !f.getClientRects().length) return false;
      f.value = text;
      f.dispatchEvent(new Event('input', { bubbles: true }));
      f.dispatchEvent(new Event('change', { bubbles: true }));
      return true;
    }, [this.key, this.text]);
    await invariants(m, r, this);
  }
  toString() { return `type ${this.key} = ${JSON.stringify(this.text)}`; }
}

class ChooseMenu {
  constructor(key, at) { Object.assign(this, { key, at }); }
  check() { return true; }
  async run(m, r) {
    await act(r.page, ([key, at]) => {
      const s = document.getElementById(`param-${key}`);
      if (!s || s.tagName !== 'SELECT' || s.disabled || !s.getClientRects().length) return false;
      const options = [...s.options].filter(o => !o.disabled);
      if (!options.length) return false;
      s.value = options[Math.floor(at * options.length) % options.length].value;
      s.dispatchEvent(new Event('change', { bubbles: true }));
      return true;
    }, [this.key, this.at]);
    await invariants(m, r, this);
  }
  toString() { return `choose ${this.key} at ${this.at.toFixed(2)}`; }
}

class Click {
  constructor(id) { this.id = id; }
  check() { return true; }
  async run(m, r) {
    await act(r.page, id => {
      const b = document.getElementById(id);
      if (!b || b.disabled || !b.getClientRects().length) return false;
      b.click();
      return true;
    }, this.id);
    // What a click starts runs on the next frames (a batch's crush ramps frame by frame): two of
    // them drawn, the page's callbacks run before this one's. (The batch panel's module, which a
    // click into the diametral test loads, is waited for with every step: invariants.)
    await r.page.evaluate(() => new Promise(res => requestAnimationFrame(() => requestAnimationFrame(() => res()))));
    await invariants(m, r, this);
  }
  toString() { return `click #${this.id}`; }
}

class Drop {
  check() { return true; }
  async run(m, r) {
    const opened = await act(r.page, DROP);
    await r.page.waitForFunction(n => window.__tabletSimApp.e2eOpened.n > n, opened, 15000);
    await invariants(m, r, this);
  }
  toString() { return 'drop a file on the view'; }
}

class Save {
  constructor(kind) { this.kind = kind; }
  check() { return true; }
  async run(m, r) {
    await act(r.page, kind => {
      const b = document.querySelector(`[data-export="${kind}"]`);
      if (!b || b.hidden || b.disabled || !b.getClientRects().length) return false;
      b.click();
      return true;
    }, this.kind);
    await r.page.waitForFunction(() => (window.__e2eDownloads || []).every(d => d.done), null, 15000);
    await invariants(m, r, this);
  }
  toString() { return `save ${this.kind}`; }
}

class Crush {
  constructor(steps) { this.steps = steps; }
  check() { return true; }
  async run(m, r) {
    await act(r.page, n => window.tabletSim.crush.step(n), this.steps);
    await invariants(m, r, this);
  }
  toString() { return `crush ${this.steps} steps`; }
}

class Key {
  constructor(key) { this.key = key; }
  check() { return true; }
  async run(m, r) {
    await act(r.page, () => { document.activeElement?.blur?.(); });
    await r.page.press(this.key);
    await invariants(m, r, this);
  }
  toString() { return `key ${this.key}`; }
}

async function invariants(m, r, cmd) {
  const { page } = r;
  await page.waitForFunction(() => !document.body.dataset.viewsPending, null, 5000);
  // The batch panel (its module loads with the first state that shows it) is read too.
  await batchPanel(page);
  const now = await page.evaluate(() => window.__tabletSimApp.hostValues().params);
  // A crush under way may hold a locked force elsewhere: its end, or any change, brings it back.
  const crushing = await page.evaluate(() => { const p = window.tabletSim.crush.position; return p > 0 && p < window.tabletSim.crush.steps; });
  for (const k of m.locked) {
    if (crushing && (k === 'F' || k === 'unload')) continue;
    assert.equal(now[k], m.held[k], `after ${cmd}: locked ${k} moved (${m.held[k]} → ${now[k]})`);
  }
  const state = await getState(page);
  for (const k of m.hiddenParams) assert.equal(state.params[k], null, `after ${cmd}: hidden ${k} in the page's state`);
  assert.deepEqual(await page.evaluate(LEAKS, await page.evaluate(HIDDEN)), [], `after ${cmd}: a hidden value is said`);
  assert.equal(await page.evaluate(() => location.search), m.search, `after ${cmd}: the address is not the author's link`);
  assert.deepEqual(await page.errors(), [], `after ${cmd}`);
}

const KEYS = ['F', 'E', 'nu', 'sy', 'r', 'h', 'ts', 'batch', 'tablet', 'm', 'seed'];
const commands = [
  fc.tuple(fc.constantFrom(...KEYS), fc.constantFrom('abc', '-3', '1,5', '1e400', '2.5', '123.456', '')).map(([k, t]) => new TypeField(k, t)),
  fc.tuple(fc.constantFrom('shape', 'preset', 'test', 'law', 'yield'), fc.double({ min: 0, max: 0.999, noNaN: true })).map(([k, a]) => new ChooseMenu(k, a)),
  fc.constantFrom('batch-all', 'batch-run', 'reset-button', 'screen-tab-crush', 'screen-tab-breaking', 'screen-tab-lab', 'pin-button').map(id => new Click(id)),
  fc.constant(new Drop()),
  fc.constantFrom('csv', 'batch-csv', 'kept-batch-csv', 'curves-obj').map(kind => new Save(kind)),
  fc.constantFrom(5, 20, 40).map(n => new Crush(n)),
  fc.constantFrom(']', '}', '[').map(k => new Key(k)),
];

for (const engine of engines()) {
  describe(`${engine.name} guard`, { skip: engine.missing || false }, () => {
    let browser;
    before(async () => { browser = await launch(engine.name); });
    after(async () => { await browser?.close(); });

    test(`${engine.name}: random sequences of a student's actions keep every lock and every hidden value`, { timeout: 600000 }, async () => {
      const failures = [];
      await fc.assert(fc.asyncProperty(fc.constantFrom(...LINKS), fc.commands(commands, { maxCommands: 7 }), async (link, cmds) => {
        const page = await openPage(browser, link);
        try {
          const setup = async () => {
            const model = await page.evaluate(() => {
              const app = window.__tabletSimApp;
              return { locked: [...app.lock.keys], hiddenParams: app.hidden.params, held: app.hostValues().params, search: location.search };
            });
            return { model, real: { page } };
          };
          await fc.asyncModelRun(setup, cmds);
        } catch (e) {
          failures.push(`${link}: ${cmds}`);
          throw e;
        } finally {
          await page.close();
        }
      }), { numRuns: RUNS, seed: SEED, endOnFailure: true });
      assert.deepEqual(failures, []);
    });
  });
}
