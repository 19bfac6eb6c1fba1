// A seeded fuzzer (as PhET's ?fuzz), in each engine (issue #13): random links, random
// window.tabletSim.setParams sequences, random key presses and pointer drags, for FUZZ_STEPS steps
// (default 60 an engine) from FUZZ_SEED (default 13; a failure prints the seed and step to replay:
// FUZZ_SEED=… FUZZ_STEPS=… E2E_ENGINES=… node --test tests/e2e/fuzz.test.mjs, under xvfb-run for
// Firefox and WebKit). The keys, kinds, ranges and choices come from the page's own schema
// (lab.schema(), the Rust tables), so a key added later is fuzzed too.
// After every step: no page or console error; every output finite or flagged by a warning; every
// bad value named in a notice, and no number in a notice longer than 6 significant digits; no
// batch control (the batch panel, its CSV, an undimmed diametral-only row) in an axial state (a
// sphere is always loaded axially; a cylinder or biconvex tablet unless test=diametral); the page
// answers (the time is printed, not asserted: load varies); every 8th step and at the end, the
// link reopens with identical outputs. Each link opened (a random one, or the page's own when it
// reopens) does not scroll sideways at 390, 800 or 1400 px (in a frame of that width, WebKitGTK's
// window being at least 447 px wide). Memory, after the steps:
// 300 changes on one page leave its DOM node count as it was (every engine) and the JS heap after
// a garbage collection within 2 MB (Chromium: performance.memory; the others do not expose one).
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { engines, launch, openPage, gotoPage, getState, href, box, batchPanel } from './engines.mjs';

const SEED = Number(process.env.FUZZ_SEED || 13);
const STEPS = Number(process.env.FUZZ_STEPS || 60);

/** mulberry32: a small seeded generator. */
function rng(seed) {
  let a = seed >>> 0;
  const next = () => { a = (a + 0x6D2B79F5) >>> 0; let t = a; t = Math.imul(t ^ (t >>> 15), t | 1); t ^= t + Math.imul(t ^ (t >>> 7), t | 61); return ((t ^ (t >>> 14)) >>> 0) / 4294967296; };
  const int = n => Math.floor(next() * n);
  return { next, int, pick: xs => xs[int(xs.length)], chance: p => next() < p };
}

const JUNK = ['<b class=fuzz>b</b>', '', ' ', 'abc', '1e', '--1', '0x10', '<img src=x onerror=alert(1)>', '"><script>alert(1)</script>', '%', '&', '=', '∞', '١٢', 'x'.repeat(10000), '9'.repeat(400), 'NaN', 'Infinity', '1,5,0', '0,0,1'];
// (Not junk, so not here: '-0' is 0 and '1,5' is 1.5, read so in every language: issue 31.)
const SPECIAL = [NaN, Infinity, -Infinity, -0, 0, Number.MAX_VALUE, -Number.MAX_VALUE, Number.MIN_VALUE, 1e308, -1e308, 1e-320];

/** A random number of any magnitude and sign. */
const anyNumber = r => r.chance(0.2) ? r.pick(SPECIAL) : (r.chance(0.5) ? -1 : 1) * 10 ** (r.next() * 616 - 308);

// What Rust's f64 parser takes (after trimming), finite.
const wellFormedNumber = v => /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(String(v).trim()) && Number.isFinite(Number(String(v).trim()));

/** A value for `row`, whether the parser should refuse or clamp it (so name it in a notice), and
 * whether it is malformed (not a number, not a choice: named even when a later value replaces it). */
function valueFor(r, row) {
  const v = pickValue(r, row);
  const malformed = row.choices.length > 0 ? !row.choices.some(c => c.id === String(v.value).trim()) : !wellFormedNumber(v.value);
  return { ...v, malformed };
}

function pickValue(r, row) {
  const choice = row.choices.length > 0;
  const u = r.next();
  if (choice) {
    if (u < 0.6) return { value: r.pick(row.choices).id, bad: false };
    const v = r.chance(0.5) ? r.pick(JUNK) : anyNumber(r);
    return { value: v, bad: !row.choices.some(c => c.id === String(v)) };
  }
  if (row.kind === 'number' || row.min != null) {
    if (u < 0.45 && row.min != null) {
      // Inside the table's range (on a log scale when the row is).
      const t = r.next();
      let v = row.log ? row.min * (row.max / row.min) ** t : row.min + (row.max - row.min) * t;
      if (row.integer) v = Math.round(v);
      return { value: v, bad: false };
    }
    if (u < 0.75) {
      const v = anyNumber(r);
      const outside = !Number.isFinite(v) || (!row.force && (v < row.min || v > row.max)) || (row.force && v < 0);
      return { value: v, bad: outside };
    }
    const v = r.pick(JUNK);
    return { value: v, bad: !/^\s*[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?\s*$/i.test(v) || !Number.isFinite(Number(v)) || (!row.force && (Number(v) < row.min || Number(v) > row.max)) };
  }
  return { value: r.chance(0.5) ? r.pick(JUNK) : anyNumber(r), bad: null };
}

/** A random setParams argument: known keys, maybe an unknown key, a shell key or a nested pin. */
function randomPartial(r, schema) {
  const partial = {};
  const bad = new Map(); // key → whether its (last) value is bad
  const n = 1 + r.int(4);
  for (let i = 0; i < n; i++) {
    const row = r.pick(schema.params);
    const { value, bad: isBad } = valueFor(r, row);
    partial[row.key] = value;
    bad.set(row.key, isBad);
  }
  if (r.chance(0.15)) {
    const k = r.pick([`zz${r.int(1000)}`, '__proto__', 'constructor', 'toString', '<b class=fuzz>k</b>', 'f', 'F ']);
    // An own property even for __proto__ (an assignment would set the prototype).
    Object.defineProperty(partial, k, { value: anyNumber(r), enumerable: true, writable: true, configurable: true });
    bad.set(k, true);
  }
  if (r.chance(0.1)) partial.pin = r.chance(0.5) ? { preset: 'lactose-sphere', F: { deeper: [1, NaN] } } : `F=${anyNumber(r)}&yield=paper`;
  return { partial, bad: [...bad].filter(([, b]) => b).map(([k]) => k) };
}

/** A random link query over the schema's keys (and a few others). */
function randomQuery(r, schema) {
  const pairs = [];
  const seen = new Map(); // key → [{ bad, malformed }] in link order
  const n = r.int(5);
  for (let i = 0; i < n; i++) {
    if (r.chance(0.1)) { const k = `q${r.int(50)}`; pairs.push([k, String(anyNumber(r))]); seen.set(k, [{ bad: true }]); continue; }
    if (r.chance(0.1)) { pairs.push([r.pick(schema.shell_keys).key, r.pick(['1', '0', '', 'F=2', 'x'.repeat(300)])]); continue; }
    const row = r.pick(schema.params);
    const v = valueFor(r, row);
    pairs.push([row.key, String(v.value).slice(0, 2000)]);
    seen.set(row.key, [...seen.get(row.key) || [], v]);
  }
  // Later values win: a key is named when its last value is bad, or an earlier one malformed.
  const bad = [...seen].filter(([, vs]) => vs.at(-1).bad || vs.slice(0, -1).some(v => v.malformed)).map(([k]) => k);
  return { query: '?' + pairs.map(([k, v]) => `${encodeURIComponent(k)}=${encodeURIComponent(v)}`).join('&'), bad };
}

const KEYS = ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', '[', ']', '{', '}', '+', '-', '.', ',', 'Home', 'End', 'PageUp', 'PageDown', 'Escape', '?', 'p'];
const FOCUS = ['#param-F', '#view', '#copy-link', '#param-E', '#param-yield', '#play-progress', 'body'];

/** In the page: the invariants that do not depend on the step. `diametralOnly`: the keys of the
 * schema's rows for the diametral test only. */
const CHECK = diametralOnly => {
  const s = window.tabletSim.getState();
  const flagged = new Set(s.outputs.warnings.flatMap(w => w.concerns));
  const unflagged = Object.entries(s.outputs).filter(([k, v]) => typeof v === 'number' && !Number.isFinite(v) && !flagged.has(k)).map(([k]) => k);
  // Written out here, not read from the page: a sphere is always loaded axially.
  const axial = s.params.shape === 'sphere' || s.params.test !== 'diametral';
  const shown = e => Boolean(e) && !e.closest('[hidden]') && e.getClientRects().length > 0;
  const batchShown = !axial ? [] : [
    ...['#batch', '[data-export="batch-csv"]'].filter(sel => shown(document.querySelector(sel))),
    // (WebDriver passes a missing argument as null.)
    ...(diametralOnly || []).filter(k => { const row = document.querySelector(`#control-form .param[data-key="${k}"]`); return shown(row) && !row.classList.contains('not-applicable'); }).map(k => `undimmed ${k}`),
  ];
  // Significant digits of each number in a notice (a mantissa's digits, leading zeros and an
  // integer's trailing zeros not counted); a decimal comma is a mark where the page writes one.
  // Not in a quoted text: a value that is no number is echoed as it came ("…" cuts it short).
  const unquoted = text => text.replace(/["„“«‘][^"“”»’]*["“”»’]/g, '""');
  const longNumbers = [...document.querySelectorAll('#notices li')].flatMap(li => (unquoted(li.textContent).match(/\d+(?:[.,]\d+)*(?:e[-+]?\d+)?/gi) || [])
    .filter(n => {
      const mantissa = n.split(/e/i)[0];
      const digits = /[.,]/.test(mantissa) ? mantissa.replace(/[.,]/g, '').replace(/^0+/, '') : mantissa.replace(/^0+/, '').replace(/0+$/, '');
      return digits.length > 6;
    }).map(n => `${n} in "${li.textContent.slice(0, 160)}"`));
  return {
    unflagged,
    batchShown,
    state: `shape=${s.params.shape} test=${s.params.test} batch=${s.params.batch}`,
    longNumbers,
    // Markup from a value or key, inserted as HTML (never: it is shown as text).
    injected: document.querySelectorAll('img[src="x"], b.fuzz').length,
    nodes: document.getElementsByTagName('*').length,
    notices: [...document.querySelectorAll('#notices li[data-key]')].map(l => ({ key: l.dataset.key, text: l.textContent })),
    fatal: document.getElementById('fatal').hidden ? null : document.getElementById('fatal').textContent,
  };
};

const WIDTHS = [390, 800, 1400];

/** In the page: its link (`query`) in a frame of each width of `widths` × 844 px (one load, then
 * resized); returns, per width, how far the frame's page reaches past its width. */
const SIDEWAYS_IN_FRAME = async ({ query, widths }) => {
  const frame = document.createElement('iframe');
  frame.title = 'fuzz width check';
  frame.style.cssText = `position: absolute; left: 0; top: 0; border: 0; width: ${widths[0]}px; height: 844px;`;
  document.body.append(frame);
  const end = Date.now() + 25000;
  const frames = w => new Promise(r => w.requestAnimationFrame(() => w.requestAnimationFrame(() => r())));
  try {
    frame.src = `${location.pathname}${query}`;
    for (;;) {
      const d = frame.contentDocument;
      const view = d?.getElementById('view');
      if (d?.body?.dataset.ready === '1' && view && (Number(view.dataset.frames || 0) > 0 || view.hidden)) break;
      if (d?.getElementById('fatal')?.hidden === false) return { fatal: d.getElementById('fatal').textContent };
      if (Date.now() > end) return { timeout: true };
      await new Promise(r => setTimeout(r, 50));
    }
    const out = [];
    for (const width of widths) {
      frame.style.width = `${width}px`;
      // After the resize: the page's ResizeObserver resizes the charts, drawn on the next frame.
      await frames(frame.contentWindow);
      const root = frame.contentDocument.documentElement;
      out.push({ width, scrollWidth: Math.max(root.scrollWidth, frame.contentDocument.body.scrollWidth), clientWidth: root.clientWidth,
        past: [...frame.contentDocument.querySelectorAll('body *')].filter(e => e.getBoundingClientRect().right > root.clientWidth + 0.5).slice(0, 3).map(e => `${e.tagName.toLowerCase()}${e.id ? '#' + e.id : ''}.${e.className}`).join(' ') });
    }
    return { out };
  } finally {
    frame.remove();
  }
};

/** The page's outputs, and those of a fresh Lab made from its link (the codec, without a reload),
 * in the page's language (the warnings carry their page texts). */
const REOPENED_IN_PAGE = async () => {
  const { Lab } = await import('/www/pkg/tablet_crushing_lab.js');
  const { catalogue } = await import('/www/i18n.js');
  const lab = new Lab(undefined, location.search.slice(1));
  lab.setCatalogue(catalogue());
  try { return { page: JSON.stringify(window.tabletSim.getState().outputs), link: JSON.stringify(lab.state().outputs) }; } finally { lab.free?.(); }
};

for (const engine of engines()) {
  describe(`${engine.name} fuzzer`, { skip: engine.missing || false }, () => {
    let browser;
    before(async () => { browser = await launch(engine.name, { flags: ['--js-flags=--expose-gc'] }); });
    after(async () => { await browser?.close(); });

    test(`${engine.name}: ${STEPS} random steps from seed ${SEED} keep the page sound`, { timeout: 60000 + STEPS * 10000 }, async () => {
      const r = rng(SEED ^ [...engine.name].reduce((h, c) => h * 31 + c.charCodeAt(0), 0));
      const page = await openPage(browser, '');
      const times = [];
      const memory = [];
      let step = 0, what = 'open';
      const fail = msg => assert.fail(`${engine.name} fuzz seed ${SEED}, step ${step} (${what}): ${msg}\n  replay: FUZZ_SEED=${SEED} FUZZ_STEPS=${step + 1} E2E_ENGINES=${engine.name}`);
      const heap = () => page.evaluate(() => { if (window.gc) window.gc(); return performance.memory?.usedJSHeapSize ?? null; });
      const sideways = [];
      // The link at each width; every overflow is noted and failed at the end (all of them listed).
      const checkWidths = async query => {
        const r = await page.evaluate(SIDEWAYS_IN_FRAME, { query, widths: WIDTHS });
        if (r.fatal) fail(`fatal in a ${WIDTHS[0]} px frame: ${r.fatal}`);
        if (r.timeout) fail('the link did not open in a frame');
        for (const m of r.out) if (m.scrollWidth > m.clientWidth) sideways.push(`step ${step}: ${query.slice(0, 200)} at ${m.width} px: scrollWidth ${m.scrollWidth} > ${m.clientWidth} (${m.past})`);
      };
      const batchFailures = [];
      const numberFailures = [];
      try {
        const schema = await page.evaluate(async () => { const { Lab } = await import('/www/pkg/tablet_crushing_lab.js'); const lab = new Lab(undefined, ''); try { return lab.schema(); } finally { lab.free(); } });
        assert.ok(schema.params.length > 10, 'the schema has its parameter rows');
        const diametralOnly = schema.params.filter(p => p.tests && !p.tests.includes('axial')).map(p => p.key);
        assert.ok(diametralOnly.length > 0, 'the schema has rows for the diametral test only');
        for (step = 0; step < STEPS; step++) {
          const kind = r.pick(['set', 'set', 'set', 'query', 'keys', 'drag', 'notobject']);
          let bad = [];
          if (kind === 'set') {
            const p = randomPartial(r, schema);
            bad = p.bad;
            what = `setParams(${JSON.stringify(p.partial, (k, v) => typeof v === 'number' && !Number.isFinite(v) ? String(v) : typeof v === 'string' && v.length > 60 ? `${v.slice(0, 20)}…(${v.length})` : v)})`;
            // NaN and Infinity cross the drivers as null: build them in the page.
            const res = await page.evaluate(json => {
              const partial = JSON.parse(json, (k, v) => typeof v === 'string' && /^__(NaN|-?Infinity)$/.test(v) ? Number(v.slice(2)) : v);
              const s = window.tabletSim.setParams(partial);
              return { notices: s.notices.map(n => ({ key: n.key, text: n.message ?? n.text ?? String(n) })) };
            }, JSON.stringify(p.partial, (k, v) => typeof v === 'number' && !Number.isFinite(v) ? `__${v}` : v));
            for (const k of bad) {
              if (!res.notices.some(n => n.key === k || String(n.text).includes(k))) fail(`no notice names ${k}: ${JSON.stringify(res.notices)}`);
            }
          } else if (kind === 'notobject') {
            // Anything but an object: a notice, and nothing changes.
            const arg = r.pick(['null', 'undefined', '42', '"F=3"', '[1,2]', 'true', 'NaN', '() => 1', 'Symbol("s")', 'new Map([["F", 3]])']);
            what = `setParams(${arg})`;
            const res = await page.evaluate(a => {
              const before = JSON.stringify(window.tabletSim.getState());
              let s, threw = null;
              // Built from a table, not by eval: the page's Content-Security-Policy forbids eval
              // (tools/csp.mjs), and WebKit applies it to the driver's scripts too.
              const VALUES = {
                null: () => null, undefined: () => undefined, 42: () => 42, '"F=3"': () => 'F=3', '[1,2]': () => [1, 2],
                true: () => true, NaN: () => NaN, '() => 1': () => () => 1, 'Symbol("s")': () => Symbol('s'), 'new Map([["F", 3]])': () => new Map([['F', 3]]),
              };
              try { s = window.tabletSim.setParams(VALUES[a]()); } catch (e) { threw = String(e); }
              return { threw, notices: s ? s.notices.length : 0, same: before === JSON.stringify(window.tabletSim.getState()) };
            }, arg);
            if (res.threw) fail(`setParams threw: ${res.threw}`);
            if (!res.same) fail('the state changed');
            if (!res.notices) fail('no notice');
          } else if (kind === 'query') {
            const q = randomQuery(r, schema);
            what = `open ${q.query.slice(0, 300)}`;
            await gotoPage(browser, page, q.query);
            const shown = (await page.evaluate(CHECK)).notices;
            for (const k of q.bad) {
              if (!shown.some(n => n.key === k || n.text.includes(k))) fail(`no notice names ${k}: ${JSON.stringify(shown).slice(0, 600)}`);
            }
            await checkWidths(q.query);
          } else if (kind === 'keys') {
            const target = r.pick(FOCUS);
            const keys = Array.from({ length: 1 + r.int(5) }, () => r.pick(KEYS));
            what = `keys ${keys.join(' ')} on ${target}`;
            await page.evaluate(t => { document.activeElement?.blur?.(); document.querySelector(t)?.focus(); }, target);
            for (const k of keys) await page.press(k);
            // A played crush or an open dialog would move the state under the checks: stop them.
            await page.evaluate(() => { window.tabletSim.crush?.pause(); document.querySelectorAll('dialog[open]').forEach(d => d.close()); });
          } else {
            const target = r.pick(['#view', '#param-F', '#param-E', '#chart-radius .u-over']);
            const b = await box(page, target);
            if (b.width > 0 && b.height > 0) {
              // Inside the element's visible part (WebDriver refuses a move off the viewport).
              const vw = await page.evaluate(() => [innerWidth, innerHeight]);
              const x0 = Math.max(b.x, 0), x1 = Math.min(b.x + b.width, vw[0]), y0 = Math.max(b.y, 0), y1 = Math.min(b.y + b.height, vw[1]);
              const pts = Array.from({ length: 2 + r.int(3) }, () => ({ x: x0 + 2 + r.next() * Math.max(0, x1 - x0 - 4), y: y0 + 2 + r.next() * Math.max(0, y1 - y0 - 4) }));
              what = `drag on ${target} ${pts.map(p => `${p.x | 0},${p.y | 0}`).join(' → ')}`;
              await page.drag(pts);
            } else what = `drag on hidden ${target}`;
          }
          // The page answers: a round trip and an animation frame.
          const t0 = Date.now();
          await page.evaluate(() => new Promise(res => requestAnimationFrame(() => res())));
          times.push({ ms: Date.now() - t0, what });
          // The batch panel's module loads with the first state that shows it (www/teach.js): once
          // it has come in, the panel has shown the last state (its own import, not a second one).
          await batchPanel(page);
          const c = await page.evaluate(CHECK, diametralOnly);
          const errors = await page.errors();
          if (errors.length) fail(`errors: ${errors.join(' | ').slice(0, 1000)}`);
          if (c.fatal) fail(`fatal: ${c.fatal}`);
          if (c.unflagged.length) fail(`non-finite outputs without a warning: ${c.unflagged}`);
          if (c.injected) fail(`${c.injected} elements made from fuzzed markup`);
          // Noted and failed at the end, so that one run lists each of them (with its step).
          if (c.batchShown.length) batchFailures.push(`step ${step} (${what.slice(0, 160)}): ${c.state}: ${c.batchShown.join(', ')}`);
          if (c.longNumbers.length) numberFailures.push(`step ${step} (${what.slice(0, 160)}): ${c.longNumbers.join('; ')}`);
          if (step % 8 === 7 || step === STEPS - 1) {
            await href(page);
            const inPage = await page.evaluate(REOPENED_IN_PAGE);
            if (inPage.page !== inPage.link) fail(`a Lab from the link differs:\n  page ${inPage.page.slice(0, 400)}\n  link ${inPage.link.slice(0, 400)}`);
            const before = await getState(page);
            const link = await href(page);
            what = `reopen ${new URL(link).search.slice(0, 300)}`;
            await gotoPage(browser, page, new URL(link).search);
            const after = await getState(page);
            try { assert.deepEqual(after.outputs, before.outputs); } catch (e) { fail(`reopened outputs differ: ${e.message.slice(0, 800)}`); }
            const errs = await page.errors();
            if (errs.length) fail(`errors on reopening: ${errs.join(' | ').slice(0, 1000)}`);
            await checkWidths(new URL(link).search);
          }
        }
        // Flat memory: 300 changes on one page, back to where they started, leave the DOM as it was
        // and (Chromium, after a garbage collection) the JS heap within 2 MB.
        what = 'memory';
        await page.evaluate(() => window.tabletSim.setParams({ preset: 'lactose-sphere', F: 1 }));
        const loop = n => page.evaluate(k => {
          for (let i = 0; i < k; i++) window.tabletSim.setParams({ F: 1 + (i % 7), yield: i % 2 ? 'paper' : 'continuous', E: i % 3 ? 'bad' : 500 + i });
          window.tabletSim.setParams({ preset: 'lactose-sphere', F: 1 });
          // What a change leaves to do later, done: the link written and the frame it asked for
          // drawn (the DOM itself is updated within setParams).
          const view = document.getElementById('view');
          const drawn = Number(view.dataset.frames || 0);
          return new Promise(res => {
            const done = () => (!document.body.dataset.urlPending && (view.hidden || Number(view.dataset.frames || 0) > drawn) ? res() : requestAnimationFrame(done));
            requestAnimationFrame(done);
          });
        }, n);
        await loop(50);
        memory.push({ nodes: (await page.evaluate(CHECK)).nodes, heap: await heap() });
        await loop(300);
        memory.push({ nodes: (await page.evaluate(CHECK)).nodes, heap: await heap() });
      } finally {
        const slow = times.filter(t => t.ms > 1000);
        const max = times.reduce((m, t) => Math.max(m, t.ms), 0);
        console.log(`${engine.name} fuzz: seed ${SEED}, ${step} steps; answer time max ${max} ms, ${slow.length} over 1 s${slow.length ? `: ${slow.map(s => `${s.ms} ms after ${s.what.slice(0, 80)}`).join('; ')}` : ''}; memory ${JSON.stringify(memory)}`);
        await page.close();
      }
      assert.equal(memory[1].nodes, memory[0].nodes, `DOM nodes ${memory[0].nodes} → ${memory[1].nodes} over 300 changes`);
      if (memory[0].heap) assert.ok(memory[1].heap - memory[0].heap < 2e6, `JS heap ${memory[0].heap} → ${memory[1].heap} over 300 changes`);
      const replay = `replay: FUZZ_SEED=${SEED} FUZZ_STEPS=${STEPS} E2E_ENGINES=${engine.name}`;
      const found = [['batch controls in an axial state', batchFailures], ['sideways scroll', sideways], ['notice numbers over 6 significant digits', numberFailures]]
        .filter(([, list]) => list.length).map(([what, list]) => `${what} (${list.length}):\n    ${list.join('\n    ')}`);
      assert.deepEqual(found, [], `${engine.name} fuzz seed ${SEED} (${replay}):\n  ${found.join('\n  ')}`);
    });
  });
}
