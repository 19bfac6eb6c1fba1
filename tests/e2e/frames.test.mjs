// Frames during a 2-second slider drag at the default resolution. Timings belong in a benchmark
// (./build.sh bench): this prints them and asserts only that frames were drawn while dragging.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, getState, frames, sliderPoint } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

test('a 2-second slider drag keeps drawing frames (figures printed)', async () => {
  const { page, errors, context } = await open(env);
  const s0 = await getState(page);
  assert.equal(s0.params.res, 10, 'default resolution');
  await page.locator('#param-F').scrollIntoViewIfNeeded();
  const lo = await sliderPoint(page, '#param-F', 50);
  const hi = await sliderPoint(page, '#param-F', 950);
  const start0 = await sliderPoint(page, '#param-F', Number(await page.$eval('#param-F', e => e.value)));
  await page.evaluate(() => {
    const t = window.__frameTimes = [];
    window.__updates = 0;
    window.addEventListener('tablet-sim:change', () => { window.__updates++; });
    const tick = ts => { t.push(ts); if (!window.__stopFrames) requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
  });
  const frames0 = await frames(page);
  await page.mouse.move(start0.x, start0.y);
  await page.mouse.down();
  // Sweep back and forth across the track for 2 s: one mouse move per round trip, as fast as
  // the browser takes them (a user's drag is slower than this).
  const t0 = Date.now();
  let moves = 0;
  while (Date.now() - t0 < 2000) {
    const phase = ((Date.now() - t0) / 1000) % 1; // one full sweep per second
    const f = phase < 0.5 ? phase * 2 : 2 - phase * 2;
    await page.mouse.move(lo.x + f * (hi.x - lo.x), lo.y);
    moves++;
  }
  await page.mouse.up();
  const r = await page.evaluate(() => { window.__stopFrames = true; return { times: window.__frameTimes, updates: window.__updates }; });
  const drawn = (await frames(page)) - frames0;
  const iv = r.times.slice(1).map((t, i) => t - r.times[i]).sort((a, b) => a - b);
  const median = iv[Math.floor(iv.length / 2)];
  const worst = iv[iv.length - 1];
  const dropped = iv.filter(d => d > 1.5 * median).length;
  const p95 = iv[Math.floor(iv.length * 0.95)];
  console.log(`\nslider drag, 2 s, res=${s0.params.res} (${s0.outputs.cells} cells, ${s0.outputs.triangles} triangles):`);
  console.log(`  mouse moves ${moves}, state updates ${r.updates}, 3D frames drawn ${drawn}, rAF intervals ${iv.length}`);
  console.log(`  frame interval median ${median.toFixed(1)} ms, p95 ${p95.toFixed(1)} ms, worst ${worst.toFixed(1)} ms`);
  console.log(`  dropped (interval > 1.5 × median): ${dropped} of ${iv.length}\n`);

  // Only that it kept working: on a loaded 2-core machine a few moves are all 2 s may give.
  assert.ok(r.updates >= 2, `the drag changed the force ${r.updates} times`);
  assert.ok(drawn >= 2, `${drawn} frames drawn during the drag`);
  assert.ok(iv.length >= 2, 'requestAnimationFrame kept running');
  assert.notEqual((await getState(page)).params.F, s0.params.F);
  assert.deepEqual(errors, []);
  await context.close();
});
