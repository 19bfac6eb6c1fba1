// The lab in an iframe on another origin (issue 12, items 1–3): the message API (www/messages.js)
// through the course page's helper (www/embed.js), the H5P and Canvas resizer messages
// (www/autoheight.js) and the example exercise (www/examples/course.html). The one server is two
// origins: the lab on http://127.0.0.1:P, the course page on http://localhost:P.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { start, open, until, ARTIFACTS } from './harness.mjs';
import { TARGET_MM } from '../../www/examples/exercise.js';

let env, labBase, hostBase;
before(async () => {
  env = await start();
  labBase = env.base;
  hostBase = env.base.replace('127.0.0.1', 'localhost');
  // A served file, not a routed response: Chromium's local network access checks block a
  // page of no address (page.route) from framing a loopback one.
  writeFileSync(join(ARTIFACTS, 'crossorigin-host.html'), HOST_HTML);
});
after(async () => { await env?.stop(); });

const LAB_QUERY = '?embed=1&preset=kostrolith-sphere';
const labLink = (extra = '') => `${labBase}index.html${LAB_QUERY}${extra}`;

/** A minimal course page on the host origin: the lab's iframe (src: its ?lab=), a second iframe
 * that is not the lab's parent, window.msgs (every message from the lab) and window.connect
 * (www/embed.js). */
const HOST_HTML = `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>host</title>
<script>
window.msgs = [];
addEventListener('message', e => {
  const lab = document.getElementById('lab');
  if (lab && e.source === lab.contentWindow) msgs.push({ data: e.data, origin: e.origin });
});
</script>
<script type="module">import { connect } from '/www/embed.js'; window.connect = connect; window.embedLoaded = true;</script>
</head><body>
<iframe id="lab" width="800" height="600" title="lab"></iframe>
<script>document.getElementById('lab').src = new URLSearchParams(location.search).get('lab');</script>
<iframe id="other" title="other" srcdoc="<script>window.replies = []; addEventListener('message', e => replies.push(e.data)); window.send = d => parent.frames[0].postMessage(d, '*');</script>"></iframe>
</body></html>`;

/** Opens the host page with the lab at `src`; returns { page, context, errors, lab } (lab: the frame). */
async function openHost(src, { viewport = { width: 1000, height: 800 } } = {}) {
  const context = await env.browser.newContext({ viewport });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', e => errors.push(String(e)));
  page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(`${hostBase}test-results/crossorigin-host.html?lab=${encodeURIComponent(src)}`);
  await page.waitForFunction(() => window.embedLoaded === true);
  const lab = await (await page.$('#lab')).contentFrame();
  return { page, context, errors, lab };
}

/** connect() in the host page; `window.sim` afterwards. */
async function connectSim(page, options = {}) {
  return page.evaluate(async o => {
    window.sim = await window.connect(document.getElementById('lab'), o);
    window.changes = [];
    window.sim.on('change', s => window.changes.push(s));
    return window.sim.info;
  }, options);
}

/** Posts `data` from the host page to the lab frame; waits for a reply with `id` (or `ms`). */
async function postAndWait(page, data, ms = 5000) {
  return page.evaluate(async ({ data, ms }) => {
    const lab = document.getElementById('lab');
    lab.contentWindow.postMessage(data, new URL(lab.src).origin);
    const end = Date.now() + ms;
    while (Date.now() < end) {
      const r = window.msgs.find(m => m.data && m.data.type === 'tablet-sim' && 'id' in m.data && m.data.id === data.id);
      if (r) return r;
      await new Promise(res => setTimeout(res, 50));
    }
    return null;
  }, { data, ms });
}

test('setParams({F: 5}) from another origin gives the outputs of the page itself at F=5', async () => {
  const direct = await open(env, `${LAB_QUERY}&F=5`);
  const own = await direct.page.evaluate(() => window.tabletSim.getState());
  await direct.context.close();

  const { page, context, errors, lab } = await openHost(labLink());
  const info = await connectSim(page);
  assert.deepEqual(info.methods, ['hello', 'getState', 'setParams', 'getCurves']);
  const r = await page.evaluate(() => window.sim.setParams({ F: 5 }));
  assert.equal(r.params.F, 5);
  for (const k of ['displacement_mm', 'contact_radius_mm', 'height_mm']) assert.equal(r.outputs[k], own.outputs[k], k);
  assert.ok(Array.isArray(r.warnings) && Array.isArray(r.notices), 'warnings and notices, as tabletSim.setParams');
  assert.deepEqual(await page.evaluate(() => window.sim.getState()), await lab.evaluate(() => window.tabletSim.getState()));
  // The host's change reaches the host as a change event too.
  await page.waitForFunction(() => window.changes.some(s => s.params.F === 5));
  // A value Rust refuses: a notice, as on the page; nothing changes.
  const bad = await page.evaluate(() => window.sim.setParams({ F: 'lots' }));
  assert.equal(bad.params.F, 5);
  assert.ok(bad.notices.some(n => n.key === 'F'), JSON.stringify(bad.notices));
  // The curves, as plain arrays.
  const curves = await page.evaluate(async () => {
    const c = await window.sim.getCurves();
    const arrays = Object.entries(c).filter(([, v]) => Array.isArray(v) && v.length > 1 && typeof v[0] === 'number');
    return { keys: Object.keys(c), arrays: arrays.map(([k, v]) => [k, v.length]) };
  });
  assert.ok(curves.arrays.length >= 2, `plain number arrays in ${curves.keys}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a student\'s slider move in the frame reaches the host as a change event; the height follows', async () => {
  const { page, context, errors, lab } = await openHost(labLink());
  await connectSim(page);
  const F0 = (await page.evaluate(() => window.sim.getState())).params.F;
  await lab.locator('#param-F').focus();
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(f => window.changes.some(s => s.params.F > f), F0, { timeout: 10000 });
  const labF = await lab.evaluate(() => window.tabletSim.getState().params.F);
  const last = await page.evaluate(() => window.changes.at(-1));
  assert.equal(last.params.F, labF);
  assert.ok(typeof last.outputs.displacement_mm === 'number');

  // resize events arrive and the iframe's height settles at the lab's content height.
  await page.waitForFunction(() => window.msgs.some(m => m.data?.event === 'resize'));
  // Two documents on two origins: read both until they agree (the last resize message set it).
  let labHeight, frameHeight;
  await until(async () => {
    labHeight = await lab.evaluate(() => Math.ceil(document.documentElement.getBoundingClientRect().height));
    frameHeight = await page.$eval('#lab', f => f.clientHeight);
    return labHeight === frameHeight;
  }, { timeout: 15000, what: () => `the iframe (${frameHeight} px) to be as tall as the lab's content (${labHeight} px)` });
  assert.ok(frameHeight > 600, `taller than the snippet's 600 px: ${frameHeight}`);
  const lastResize = await page.evaluate(() => window.msgs.filter(m => m.data?.event === 'resize').at(-1).data.height);
  assert.equal(lastResize, labHeight);
  assert.equal(await page.$eval('#lab', f => f.style.height), `${labHeight}px`);
  // No scroll bar left in the frame.
  assert.equal(await lab.evaluate(() => document.documentElement.scrollHeight <= innerHeight), true);
  assert.deepEqual(errors, []);
  await context.close();
});

test('messages from a window that is not the parent are ignored; malformed ones get errors', async () => {
  const { page, context, errors, lab } = await openHost(labLink());
  await connectSim(page);
  const before = await lab.evaluate(() => window.tabletSim.getState());
  // The sibling frame (same origin as the host, but not the lab's parent) asks and is not answered.
  const other = await (await page.$('#other')).contentFrame();
  // The lab's own listener runs before this one (added later), so once this one has seen both
  // messages the lab has handled them (its handler is synchronous).
  await lab.evaluate(() => { window.seen = []; addEventListener('message', e => window.seen.push(e.data?.id)); });
  await other.evaluate(() => {
    window.send({ type: 'tablet-sim', v: 1, id: 99, method: 'setParams', params: { F: 1 } });
    window.send({ type: 'tablet-sim', v: 1, id: 98, method: 'hello' });
  });
  await lab.waitForFunction(() => window.seen.includes(99) && window.seen.includes(98));
  // A reply the lab posted to the sibling would come before this later reply to the host (the
  // host and the sibling share one origin, so one event loop, and the lab posted it first).
  const after = await postAndWait(page, { type: 'tablet-sim', v: 1, id: 100, method: 'getState' });
  assert.ok(after?.data.result, 'the host is answered after the sibling');
  assert.deepEqual(await other.evaluate(() => window.replies), [], 'no reply to a sibling');
  assert.deepEqual(await lab.evaluate(() => window.tabletSim.getState()), before, 'state unchanged');

  const cases = [
    [{ type: 'tablet-sim', v: 1, id: 7, method: 'setParams', params: 5 }, /setParams needs params/],
    [{ type: 'tablet-sim', v: 1, id: 8, method: 'nope' }, /unknown method/],
    [{ type: 'tablet-sim', v: 2, id: 9, method: 'getState' }, /v must be 1/],
    [{ type: 'tablet-sim', v: 1, id: 10, method: 'setParams', params: [1, 2] }, /setParams needs params/],
    [{ type: 'tablet-sim', v: 1, id: 11, method: 'setParams', params: '<img src=x onerror=alert(1)>' }, /setParams needs params/],
  ];
  for (const [data, message] of cases) {
    const r = await postAndWait(page, data);
    assert.ok(r, `a reply to ${JSON.stringify(data)}`);
    assert.equal(r.origin, labBase.replace(/\/$/, ''));
    assert.deepEqual(Object.keys(r.data).sort(), ['error', 'id', 'type', 'v']);
    assert.match(r.data.error.message, message);
  }
  // Without an id: an error reply with id null.
  const noId = await postAndWait(page, { type: 'tablet-sim', v: 1, id: null, method: 'getState' });
  assert.match(noId.data.error.message, /id must be/);
  assert.deepEqual(await lab.evaluate(() => window.tabletSim.getState()), before, 'state unchanged');
  // sim's promises reject with the message of an error reply.
  const rejected = await page.evaluate(() => window.sim.setParams(null).then(() => 'resolved', e => e.message));
  assert.match(rejected, /setParams needs params/);
  assert.equal(await lab.evaluate(() => document.querySelectorAll('img[src="x"]').length), 0);
  assert.deepEqual(errors, []);
  await context.close();
});

test('with origin=http://example.org the course page on localhost gets no replies; its own origin does', async () => {
  const denied = await openHost(labLink(`&origin=${encodeURIComponent('http://example.org')}`));
  await denied.lab.waitForFunction(() => document.body.dataset.ready === '1', null, { timeout: 30000 });
  const t0 = Date.now();
  const err = await denied.page.evaluate(() => window.connect(document.getElementById('lab'), { timeout: 2000 }).then(() => 'connected', e => e.message));
  assert.match(err, /did not answer within 2 s/);
  assert.ok(Date.now() - t0 < 6000, 'rejects within its timeout');
  // Not one reply, however late: the lab answers H5P's 'ready' (www/autoheight.js, whatever its
  // origin=) after it has handled every hello posted before it, and a reply to one of them
  // would have been posted, so would have arrived, first.
  const h5pHellos = () => denied.page.evaluate(() => window.msgs.filter(m => m.data?.context === 'h5p' && m.data.action === 'hello').length);
  const hellos = await until(h5pHellos, { timeout: 10000, what: 'the lab\'s H5P hello (its resizer listening)' });
  await denied.page.evaluate(() => document.getElementById('lab').contentWindow.postMessage({ context: 'h5p', action: 'ready' }, '*'));
  await until(async () => await h5pHellos() > hellos, { timeout: 10000, what: 'the lab\'s answer to H5P\'s ready, posted after the hellos' });
  const ours = await denied.page.evaluate(() => window.msgs.filter(m => m.data && m.data.type === 'tablet-sim'));
  assert.deepEqual(ours, [], 'not one reply or event');
  await denied.context.close();

  const allowed = await openHost(labLink(`&origin=${encodeURIComponent(hostBase)}`));
  const info = await connectSim(allowed.page);
  assert.equal(info.v, 1);
  assert.deepEqual(allowed.errors, []);
  await allowed.context.close();
});

test('H5P resizer handshake and Canvas lti.frameResize, without the helper', async () => {
  const { page, context, errors, lab } = await openHost(labLink());
  await lab.waitForFunction(() => document.body.dataset.ready === '1', null, { timeout: 30000 });
  const byAction = a => page.evaluate(a => window.msgs.filter(m => m.data?.context === 'h5p' && m.data.action === a).map(m => m.data), a);
  await page.waitForFunction(() => window.msgs.some(m => m.data?.context === 'h5p'));
  assert.deepEqual((await byAction('hello'))[0], { context: 'h5p', action: 'hello' }, 'the frame says hello first');
  // lti.frameResize: a JSON string with the content's height.
  const lti = await page.evaluate(() => window.msgs.filter(m => typeof m.data === 'string').map(m => JSON.parse(m.data)));
  assert.ok(lti.length >= 1 && lti.every(m => m.subject === 'lti.frameResize' && Number.isInteger(m.height) && m.height > 0), JSON.stringify(lti));

  const post = d => page.evaluate(d => document.getElementById('lab').contentWindow.postMessage(d, '*'), d);
  await post({ context: 'h5p', action: 'hello' });
  await page.waitForFunction(() => window.msgs.some(m => m.data?.action === 'prepareResize'));
  const [prep] = await byAction('prepareResize');
  const body = await lab.evaluate(() => ({ scrollHeight: document.body.scrollHeight, clientHeight: document.body.clientHeight }));
  assert.deepEqual(prep, { context: 'h5p', action: 'prepareResize', ...body });
  await post({ context: 'h5p', action: 'resizePrepared' });
  await page.waitForFunction(() => window.msgs.some(m => m.data?.action === 'resize'));
  assert.deepEqual((await byAction('resize'))[0], { context: 'h5p', action: 'resize', scrollHeight: body.scrollHeight });
  await post({ context: 'h5p', action: 'ready' });
  await page.waitForFunction(() => window.msgs.filter(m => m.data?.action === 'hello').length >= 2);
  // The frame's height changes: a new lti.frameResize with the new height.
  const n = lti.length;
  await page.$eval('#lab', f => { f.style.width = '500px'; });
  await page.waitForFunction(k => window.msgs.filter(m => typeof m.data === 'string').length > k, n);
  const h = await lab.evaluate(() => Math.ceil(document.documentElement.getBoundingClientRect().height));
  await page.waitForFunction(h => window.msgs.filter(m => typeof m.data === 'string').some(m => JSON.parse(m.data).height === h), h);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the example course page checks both answers', async () => {
  const context = await env.browser.newContext({ viewport: { width: 1000, height: 900 } });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', e => errors.push(String(e)));
  await page.goto(`${hostBase}www/examples/course.html?lab=${encodeURIComponent(labLink())}`);
  await page.waitForFunction(() => document.getElementById('lab-status').textContent === 'The lab is ready.', null, { timeout: 30000 });
  const lab = await (await page.$('#lab')).contentFrame();
  const yieldForce = await lab.evaluate(() => window.tabletSim.getState().outputs.yield_force_n);

  await page.fill('#yield-answer', String(yieldForce * 1.1));
  await page.press('#yield-answer', 'Enter'); // not a click: the frame may still be growing under it
  await page.waitForFunction(() => document.getElementById('yield-feedback').dataset.result === 'wrong');
  assert.match(await page.textContent('#yield-feedback'), /Not yet/);
  await page.fill('#yield-answer', (yieldForce * 1.01).toPrecision(4));
  await page.press('#yield-answer', 'Enter'); // not a click: the frame may still be growing under it
  await page.waitForFunction(() => document.getElementById('yield-feedback').dataset.result === 'right');
  assert.match(await page.textContent('#yield-feedback'), /Right/);

  // Task 2: the force of TARGET_MM (found by bisection with the lab's own API), typed in the lab.
  const F = await lab.evaluate(target => {
    // Within the slider's range (up to force_max_n), as a student would find it.
    let lo = 0, hi = window.tabletSim.getState().outputs.force_max_n;
    for (let i = 0; i < 40; i++) {
      const mid = (lo + hi) / 2;
      if (window.tabletSim.setParams({ F: mid }).outputs.displacement_mm < target) lo = mid; else hi = mid;
    }
    window.tabletSim.setParams({ F: 0 });
    return (lo + hi) / 2;
  }, TARGET_MM);
  assert.ok(F < await lab.evaluate(() => window.tabletSim.getState().outputs.force_max_n), 'the slider reaches the target');
  // On the way the bisection passed the target (right), then F = 0 (wrong again).
  await page.waitForFunction(() => document.getElementById('flat-feedback').dataset.result === 'wrong');
  await lab.fill('#param-F-field', F.toPrecision(6));
  await lab.press('#param-F-field', 'Enter');
  await page.waitForFunction(() => document.getElementById('flat-feedback').dataset.result === 'right');
  assert.match(await page.textContent('#flat-now'), new RegExp(`flattens the sphere by (${TARGET_MM.toFixed(4)}|${(TARGET_MM - 1e-4).toFixed(4)}) mm`));
  // The student moves the slider away: wrong again, live.
  await lab.locator('#param-F').focus();
  await lab.press('#param-F', 'Home');
  await page.waitForFunction(() => document.getElementById('flat-feedback').dataset.result === 'wrong');
  assert.equal(await page.getAttribute('#flat-feedback', 'aria-live'), 'polite');
  assert.deepEqual(errors, []);
  await context.close();
});

test('with lock=F the student cannot move the force, the course page can', async () => {
  const { page, context, errors, lab } = await openHost(labLink('&lock=F'));
  await connectSim(page);
  const f0 = await lab.evaluate(() => window.tabletSim.getState().params.F);
  // The student: the page's own API and the slider leave F alone.
  const own = await lab.evaluate(() => window.tabletSim.setParams({ F: 1 }));
  assert.equal(own.params.F, f0);
  assert.ok(own.notices.some(n => n.key === 'F'), JSON.stringify(own.notices));
  assert.equal(await lab.$eval('#param-F', e => e.disabled), true);
  // The course page, by messages: it sets the force the exercise needs.
  const r = await page.evaluate(() => window.sim.setParams({ F: 5 }));
  assert.equal(r.params.F, 5);
  assert.equal(await lab.evaluate(() => window.tabletSim.getState().params.F), 5);
  assert.equal(await lab.$eval('#param-F-field', e => e.value), '5');
  // The author's crush (Play under lock=F) now goes to the force the course page set.
  assert.equal(await lab.$eval('#play-max', e => e.value), '5');
  assert.deepEqual(errors, []);
  await context.close();
});
