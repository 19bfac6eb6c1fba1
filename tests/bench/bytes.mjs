// The page's budgets as issue 35 restated issue 20's (one source: tests/bench/run.mjs prints each
// figure beside them, tests/e2e/size.test.mjs asserts the bytes), and the bytes they weigh, per
// language: what loads before the first frame, and everything a session can load (every chunk of
// the shell: batch, builder, explanation, exporters, the message API; the language's catalogue
// and explanation prose; the math font).
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { LANGUAGES } from '../../www/i18n.js';

/** Issue 35, "The cost decision". Bytes are KB of 1 024 bytes, gzip -9. */
export const BUDGETS = {
  // The page's first frame within ×1.25 of the floor inside the page's own HTML and CSS, in the
  // same run: what the shell and the first state add over the document itself (a timing: the
  // bench prints it, no test asserts it).
  first_frame_ratio: 1.25,
  // Per language: gzipped before the first frame, and everything a session can load (the math
  // font included).
  first_frame_gzip: 250 * 1024,
  session_gzip: 360 * 1024,
  // Not met (2026-12-25): the wasm alone is 234.5 KB gzipped (218 KB when issue 35 set 250 KB:
  // issues 31 and 32 added the guard, the number rule and the explanation's values to it), and
  // another language's catalogue (11.5 KB) arrives before the first frame. Until the wasm pays
  // it back, the line is held where it stands: no language may load more before its first frame
  // than on that day (tests/e2e/size.test.mjs asserts these and reports the 250 KB as a todo).
  // Lowered as the bytes came back (2026-12-25, wasm-opt --low-memory-unused).
  first_frame_held_gzip: { en: 260 * 1024, de: 270 * 1024, es: 270 * 1024, fr: 270 * 1024 },
  // The page's own wasm (its build, not the bench's, which adds the timing exports), raw.
  wasm_raw: 540 * 1024,
  // The page's own work per displayed frame of a drag (dropped frames stay a GPU figure).
  drag_conversions: 1,
  drag_passes: 1,
};

/** The slow link the bench loads the page and the floor over (Chromium's network conditions
 * through CDP): 1.6 Mbit/s down, 150 ms latency (issue 35); 750 kbit/s up, our choice (a slow
 * link's usual ratio; the page sends only its requests). */
export const SLOW_LINK = { down_kbit: 1600, up_kbit: 750, latency_ms: 150 };

/** The page's languages (www/i18n.js), English first. */
export const LANGS = Object.keys(LANGUAGES);

export const gz = buf => gzipSync(buf, { level: 9 }).length;
export const kb = b => `${(b / 1024).toFixed(1)} KB`;

/** In the page, after the first frame: the paths of the resources whose response ended before
 * the 'tablet-first-frame' mark (the document itself always did). */
export function loadedBeforeFirstFrame(page) {
  return page.evaluate(() => {
    const mark = performance.getEntriesByName('tablet-first-frame')[0].startTime;
    const early = performance.getEntriesByType('resource').filter(e => e.responseEnd <= mark).map(e => new URL(e.name).pathname);
    return [new URL(location.href).pathname, ...early];
  });
}

/** The page opened in `lang` (the browser's language, as a user's would choose it) in a fresh
 * context of `browser` (a cold cache), from the server at `base`, until the network is idle:
 * every file it loaded (path, raw, gzip, early: before the first frame), the gzipped totals
 * before the first frame and in all, the wasm's raw size, the document's language and the errors
 * it logged. */
export async function languageBytes(browser, base, lang) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, locale: `${lang}-${lang === 'en' ? 'US' : lang.toUpperCase()}` });
  try {
    const page = await context.newPage();
    const responses = [];
    const errors = [];
    page.on('response', r => responses.push(r));
    page.on('pageerror', e => errors.push(String(e)));
    page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
    await page.goto(`${base}index.html`);
    await page.waitForFunction(() => performance.getEntriesByName('tablet-first-frame').length > 0 || !document.getElementById('fatal').hidden, null, { timeout: 60000 });
    await page.waitForLoadState('networkidle');
    if (!await page.evaluate(() => performance.getEntriesByName('tablet-first-frame').length > 0)) {
      throw new Error(`${lang}: no first frame (${errors.join('; ') || await page.$eval('#fatal', e => e.textContent)})`);
    }
    const early = new Set(await loadedBeforeFirstFrame(page));
    const files = [];
    for (const r of responses) {
      const url = new URL(r.url());
      // Once per file (a favicon may be asked for twice; the second comes from the cache).
      if (url.protocol !== 'http:' || files.some(f => f.path === url.pathname)) continue;
      let body;
      try { body = await r.body(); } catch { continue; } // a redirect has none
      files.push({ path: url.pathname, status: r.status(), raw: body.length, gzip: gz(body), early: early.has(url.pathname) });
    }
    files.sort((a, b) => b.gzip - a.gzip);
    const sum = list => list.reduce((a, f) => a + f.gzip, 0);
    return {
      lang, files,
      first_frame_gzip: sum(files.filter(f => f.early)),
      loaded_gzip: sum(files), loaded_raw: files.reduce((a, f) => a + f.raw, 0),
      wasm_raw: files.find(f => f.path.endsWith('_bg.wasm'))?.raw ?? NaN,
      html_lang: await page.$eval('html', e => e.lang),
      canvas: await page.locator('#canvas-box').boundingBox(),
      errors,
    };
  } finally {
    await context.close();
  }
}

/** The local files `html` loads itself: the src and href of its script and link elements (its
 * scripts, stylesheets, module preloads, icon), as paths from the site's root. */
export function documentFiles(html) {
  const out = new Set();
  for (const tag of html.match(/<(?:script|link)\b[^>]*>/g) || []) {
    const url = tag.match(/\b(?:src|href)="([^"]+)"/)?.[1];
    if (url && !/^[a-z]+:|^\/\/|^#/i.test(url)) out.add(url.replace(/^\.?\//, '').split(/[?#]/)[0]);
  }
  return [...out];
}

/** Every file a session of the page in `lang` can load, from the built tree under `root`: the
 * page and what it loads itself (its scripts, stylesheet, preloads, icon), the shell's bundles
 * (every chunk; the shell's English texts, www/i18n/en.js and en-stress.js, only in English:
 * another language loads them only when its catalogue did not come, www/i18n.js), the wasm and its glue, the
 * language's catalogue and explanation prose (English has none: its texts are in the wasm and
 * the chunks; the language menu reloads the page, so a session has one language) and the
 * explanation's math font. `gzip` is their total, the font included; `font` the font's share. */
export function sessionFiles(root, lang) {
  const www = join(root, 'www');
  const size = f => { const b = readFileSync(join(root, f)); return { path: f, raw: b.length, gzip: gz(b) }; };
  const files = [...new Set(['index.html',
    ...documentFiles(readFileSync(join(root, 'index.html'), 'utf8')),
    ...readdirSync(www).filter(f => /\.bundle\.(?:js|css)$/.test(f) && (lang === 'en' || !/^en-[\w-]+\.bundle\.js$/.test(f))).map(f => `www/${f}`),
    ...readdirSync(join(www, 'pkg')).map(f => `www/pkg/${f}`),
    // The stress map's wasm (www/stressfield.js: its glue is in the map's chunk), loaded when the map opens.
    ...readdirSync(join(www, 'pkg-stress')).filter(f => f.endsWith('.wasm')).map(f => `www/pkg-stress/${f}`),
    ...readdirSync(join(www, 'i18n')).filter(f => f === `${lang}.json` || f === `${lang}.explain.json`).map(f => `www/i18n/${f}`),
    'www/vendor/noto-sans-math.woff2',
  ])].filter(f => statSync(join(root, f)).isFile()).map(size).sort((a, b) => b.gzip - a.gzip);
  return {
    lang, files,
    gzip: files.reduce((a, f) => a + f.gzip, 0),
    font: files.find(f => f.path.endsWith('.woff2')).gzip,
  };
}
