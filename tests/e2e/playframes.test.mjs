// Every frame shows the tablet (issue 31): during a played crush and a slider drag, at device
// scale 1, 2 and 3, the frames the page shows (screenshots of the 3D view as composited) have
// the tablet in the middle of the view, as the settled frame does. Before the fix, frames drawn
// at a lower pixel scale (www/resolution.js) showed the last full-size picture magnified (a
// platen's corner) or a small one in the lower left when the CSS scale and the part of the
// buffer drawn changed in different frames: 6 of 14 on a phone at scale 3.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { start, open, sliderPoint, PIXEL_STATS } from './harness.mjs';

const ARTIFACTS = join(process.cwd(), 'test-results');
mkdirSync(ARTIFACTS, { recursive: true });

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

/** The view's picture: the share of pixels unlike the background in all of it and in its
 * middle third (harness.mjs PIXEL_STATS). */
const shot = async page => {
  const png = await page.locator('#canvas-box').screenshot();
  const stats = await page.evaluate(PIXEL_STATS, png.toString('base64'));
  return { png, all: stats.fraction, mid: stats.middle };
};

for (const [scale, viewport] of [[1, { width: 1366, height: 768 }], [2, { width: 1280, height: 900 }], [3, { width: 390, height: 844 }]]) {
  test(`at device scale ${scale}, every frame of a crush and of a drag shows the tablet in the middle of the view`, async () => {
    const context = await env.browser.newContext({ viewport, deviceScaleFactor: scale });
    const { page, errors } = await open(env, '?preset=kostrolith-sphere&cut=0', { context });
    // The view settled and calibrated (its interactive scale is set when the page is idle).
    await page.waitForFunction(() => document.getElementById('view').dataset.interactiveScale !== undefined, null, { timeout: 20000 });
    const interactive = await page.$eval('#view', c => Number(c.dataset.interactiveScale));
    const settled = await shot(page);
    assert.ok(settled.mid > 0.5, `the settled tablet fills the middle: ${settled.mid}`);
    const bad = [];
    const check = (s, what) => {
      if (!(s.mid > 0.5 * settled.mid) || !(s.all > 0.4 * settled.all && s.all < 2.5 * settled.all)) bad.push({ what, ...s });
    };
    // Every frame, after it is painted: the part of the buffer the CSS scales up is the part the
    // last draw filled (a frame that shows one drawn at another scale is a magnified corner).
    await page.evaluate(() => {
      const c = document.getElementById('view');
      window.__mismatched = [];
      window.__framesSeen = 0;
      const after = () => {
        window.__framesSeen++;
        const shown = c.dataset.renderWidth ?? String(c.width);
        if (c.dataset.drawnWidth !== undefined && shown !== c.dataset.drawnWidth) window.__mismatched.push(`${shown} ≠ ${c.dataset.drawnWidth}`);
        if (!window.__stopWatch) requestAnimationFrame(() => setTimeout(after, 0));
      };
      requestAnimationFrame(() => setTimeout(after, 0));
    });
    // A crush: 14 frames while it plays (at 4×: the whole load in ~1 s, the resolution lowered).
    await page.selectOption('#play-speed', '4');
    await page.evaluate(() => window.tabletSim.crush.play());
    const qualities = [];
    for (let i = 0; i < 14; i++) {
      const s = await shot(page);
      qualities.push(await page.$eval('#view', c => c.dataset.quality));
      check(s, `crush ${i}`);
      if (i === 3) writeFileSync(join(ARTIFACTS, `playframes-crush-${scale}x.png`), s.png);
    }
    await page.evaluate(() => window.tabletSim.crush.pause());
    // A drag of the force slider, frames sampled while the pointer is held.
    await page.locator('#param-F').scrollIntoViewIfNeeded();
    const lo = await sliderPoint(page, '#param-F', 100);
    const hi = await sliderPoint(page, '#param-F', 900);
    await page.mouse.move(lo.x, lo.y);
    await page.mouse.down();
    for (let i = 0; i < 8; i++) {
      await page.mouse.move(lo.x + (i % 2 ? 0.2 : 0.8) * (hi.x - lo.x), lo.y, { steps: 3 });
      check(await shot(page), `drag ${i}`);
      qualities.push(await page.$eval('#view', c => c.dataset.quality));
    }
    await page.mouse.up();
    const watch = await page.evaluate(() => { window.__stopWatch = true; return { seen: window.__framesSeen, mismatched: window.__mismatched }; });
    console.log(`device scale ${scale}: interactive scale ${interactive}; frames sampled at ${[...new Set(qualities)].join(', ')} quality; settled coverage ${settled.all.toFixed(3)} (middle ${settled.mid.toFixed(3)}); ${watch.mismatched.length} of ${watch.seen} frames shown at another scale than drawn`);
    assert.ok(watch.seen > 10, `frames watched: ${watch.seen}`);
    assert.deepEqual(watch.mismatched, [], 'frames whose CSS scale is not the one they were drawn at');
    for (const b of bad) console.log(`  without the tablet: ${b.what}: ${b.all.toFixed(3)} (middle ${b.mid.toFixed(3)})`);
    assert.deepEqual(bad.map(b => b.what), [], 'frames without the tablet in the middle');
    assert.deepEqual(errors, []);
    await context.close();
  });
}
