// Every page under its Content-Security-Policy (issue 35, item 4), in the three engines: the
// policy the page declares in its <meta> (tools/csp.mjs) is also sent as a header, with a
// report-uri to this server, and each page is used as a student or author would (the lab drawn,
// the explanation with its math font, the embed builder's preview, the exercise player with the
// lab in its frame, the example course page, the dist site, the single file). No violation may
// be reported. Two controls show that a refusal is seen: the lab under a policy without
// 'wasm-unsafe-eval' (refused, reported, and the page says so; WebKitGTK refuses without a
// report), and the single file under the site's policy (its inline scripts refused and reported:
// its own message says why).
//
// "No report" is read after a sentinel: a deliberately blocked image in each document, whose
// report arrives after any the page made before it.

import { describe, test, before, after, beforeEach, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { existsSync, readFileSync } from 'node:fs';
import { join, normalize, extname } from 'node:path';
import { ROOT } from './harness.mjs';
import { engines, launch, TYPES } from './engines.mjs';
import { PAGES, POLICY } from '../../tools/csp.mjs';

const SINGLE = 'dist/tablet-crushing-lab.html';
const BUILT = existsSync(join(ROOT, 'www/pkg')) && existsSync(join(ROOT, SINGLE));
const singleMeta = () => readFileSync(join(ROOT, SINGLE), 'utf8').match(/<meta http-equiv="Content-Security-Policy" content="([^"]*)">/)[1];

/** The policy a page is sent with: its own (dist/ pages as the site's), unless `override` says. */
function policyFor(path, override) {
  if (override?.[path] !== undefined) return override[path];
  if (path === SINGLE) return singleMeta();
  return PAGES[path.replace(/^dist\//, '')] ?? POLICY;
}

/** The repository root over HTTP, each HTML page with its policy as a header reporting here;
 * `hook` (WebKit's error hook, engines.mjs) first in each page's head. */
async function serve(hook) {
  const reports = [];
  let override = null;
  const server = createServer(async (req, res) => {
    const path = decodeURIComponent(new URL(req.url, 'http://x').pathname).replace(/^\//, '');
    if (path === '__csp-report') {
      let body = '';
      for await (const chunk of req) body += chunk;
      try { reports.push(JSON.parse(body)['csp-report'] ?? JSON.parse(body)); } catch { reports.push({ unparsed: body }); }
      res.writeHead(204); res.end(); return;
    }
    if (path === '__e2e/hook.js') { res.writeHead(200, { 'content-type': TYPES['.js'] }); res.end(hook); return; }
    const file = normalize(join(ROOT, path));
    if (!file.startsWith(ROOT)) { res.writeHead(403); res.end(); return; }
    try {
      let body = await readFile(file);
      const type = TYPES[extname(file)] || 'application/octet-stream';
      const headers = { 'content-type': type, 'cache-control': 'no-store' };
      if (type.startsWith('text/html')) {
        headers['content-security-policy'] = `${policyFor(path, override)}; report-uri /__csp-report`;
        // Only where the page's policy lets a script file run: the single file's allows its own
        // inline scripts alone, so WebKit's errors are not read there (its readiness is).
        if (hook && /script-src[^;]*'self'/.test(headers['content-security-policy'])) body = Buffer.from(String(body).replace(/<head>/i, '<head><script src="/__e2e/hook.js"></script>'));
      }
      res.writeHead(200, headers);
      res.end(body);
    } catch { res.writeHead(404); res.end('not found'); }
  });
  await new Promise(r => server.listen(0, '127.0.0.1', r));
  return {
    base: `http://127.0.0.1:${server.address().port}/`,
    reports,
    set override(o) { override = o; },
    close: () => new Promise(r => { server.close(r); server.closeAllConnections(); }),
  };
}

const SENTINEL = 'https://csp-sentinel.invalid/';

/** A blocked image in the page and in each same-origin frame of it; then waits for their reports. */
async function sentinel(page, server, tag) {
  const count = await page.evaluate(url => {
    const docs = [window, ...[...document.querySelectorAll('iframe')].map(f => { try { return f.contentWindow.document && f.contentWindow; } catch { return null; } }).filter(Boolean)];
    docs.forEach((w, i) => { new w.Image().src = `${url}${i}.png`; });
    return docs.length;
  }, `${SENTINEL}${tag}/`);
  const end = Date.now() + 15000;
  const mine = () => server.reports.filter(r => String(r['blocked-uri'] ?? '').startsWith(`${SENTINEL}${tag}/`) || String(r['blocked-uri']) === 'https://csp-sentinel.invalid');
  while (mine().length < count) {
    if (Date.now() > end) throw new Error(`${tag}: ${mine().length} of ${count} sentinel reports arrived in 15 s (reports: ${JSON.stringify(server.reports).slice(0, 400)})`);
    await new Promise(r => setTimeout(r, 50));
  }
}

const violations = server => server.reports.filter(r => !String(r['blocked-uri'] ?? '').includes('csp-sentinel.invalid'));
const said = r => `${r['violated-directive'] ?? r['effective-directive']} blocked ${r['blocked-uri']} in ${r['document-uri']}${r['script-sample'] ? ` (${r['script-sample']})` : ''}`;

const labReady = () => document.body?.dataset.ready === '1' && Number(document.getElementById('view')?.dataset.frames || 0) > 0;

// What each page is opened with and waited for; `then` uses it further.
const PAGES_USED = [
  { name: 'the lab', url: 'index.html', ready: labReady },
  {
    name: 'the lab with its explanation (math font)', url: 'index.html?explain=1',
    ready: () => document.body?.dataset.ready === '1' && [...document.fonts].some(f => f.family.replace(/"/g, '') === 'Lab Math' && f.status === 'loaded'),
  },
  {
    name: 'the embed builder and its preview', url: 'index.html',
    ready: labReady,
    then: async page => {
      await page.evaluate(() => document.getElementById('embed-button').click());
      await page.waitForFunction(() => {
        const f = document.getElementById('embed-preview');
        return f?.contentDocument?.body?.dataset.ready === '1';
      }, null, 30000);
    },
  },
  {
    name: 'the exercise player with the lab in its frame', url: 'www/exercise.html?x=exercises/mystery-tablet.json',
    ready: () => document.body?.dataset.ready === '1' && document.querySelector('iframe')?.contentDocument?.body?.dataset.ready === '1',
  },
  {
    name: 'the example course page', url: 'www/examples/course.html',
    ready: () => document.getElementById('lab-status')?.textContent === 'The lab is ready.',
  },
  { name: 'the dist site', url: 'dist/index.html', ready: labReady },
  { name: 'the single file under its own policy', url: SINGLE, ready: () => document.body?.dataset.ready === '1' && Number(document.getElementById('view')?.dataset.frames || 0) > 0 && !document.getElementById('csp-blocked') },
];

for (const engine of engines()) {
  describe(`${engine.name}: every page under its Content-Security-Policy`, { skip: engine.missing || (!BUILT && 'not built (./build.sh dist)') }, () => {
    let browser, server, page;
    before(async () => {
      browser = await launch(engine.name);
      const hook = engine.name === 'webkit' ? await (await fetch(`${browser.base}__e2e/hook.js`)).text() : '';
      server = await serve(hook);
    });
    after(async () => { await browser?.close(); await server?.close(); });
    // A page of its own for each test (its errors its own; WebKit has one page at a time).
    beforeEach(async () => { page = await browser.newPage({ width: 1280, height: 900 }); });
    afterEach(async () => { await page?.close(); page = null; });

    PAGES_USED.forEach((p, i) => test(`${engine.name}: ${p.name}: works and reports no violation`, async () => {
      server.override = null;
      server.reports.length = 0;
      await page.goto(`${server.base}${p.url}`);
      await page.waitForFunction(p.ready, null, 60000);
      await p.then?.(page);
      await sentinel(page, server, `ok${i}`);
      assert.deepEqual(violations(server).map(said), [], `${engine.name}, ${p.name}`);
      const errors = (await page.errors()).filter(e => !e.includes('csp-sentinel.invalid'));
      assert.deepEqual(errors, [], `${engine.name}, ${p.name}: errors`);
    }));

    test(`${engine.name}: control: without wasm-unsafe-eval the wasm is refused, reported, and the page says so`, async () => {
      server.override = { 'index.html': POLICY.replace(" 'wasm-unsafe-eval'", '') };
      server.reports.length = 0;
      await page.goto(`${server.base}index.html`);
      await page.waitForFunction(() => document.getElementById('fatal')?.hidden === false, null, 60000);
      const fatal = await page.evaluate(() => document.getElementById('fatal').textContent);
      assert.match(fatal, /WebAssembly|wasm/i, fatal);
      await sentinel(page, server, 'nowasm');
      // WebKitGTK 2.50 refuses the compile but sends no report of it (the sentinel's arrives).
      if (engine.name !== 'webkit') assert.ok(violations(server).some(r => /script-src/.test(r['violated-directive'] ?? r['effective-directive'] ?? '')), `${engine.name}: a script-src report: ${JSON.stringify(server.reports)}`);
    });

    test(`${engine.name}: control: the single file under the site's policy says why it cannot start`, async () => {
      server.override = { [SINGLE]: POLICY };
      server.reports.length = 0;
      await page.goto(`${server.base}${SINGLE}`);
      // Nothing of the page runs: the message it starts with stays, readable.
      await page.waitForFunction(() => document.readyState === 'complete', null, 30000);
      const shown = await page.evaluate(() => {
        const m = document.getElementById('csp-blocked');
        return m && m.getBoundingClientRect().height > 0 ? m.textContent : null;
      });
      assert.match(shown ?? '', /could not start[^]*Content-Security-Policy/, `${engine.name}: the message`);
      await sentinel(page, server, 'single');
      assert.ok(violations(server).some(r => /script-src/.test(r['violated-directive'] ?? r['effective-directive'] ?? '')), `${engine.name}: the inline scripts reported: ${JSON.stringify(server.reports).slice(0, 400)}`);
    });
  });
}
