// axe-core's audit of a page, for the browser tests (teach-access, i18n, batchcompare, breaking,
// lock, screens, engines). One way in for every engine: a script file from the test server's own
// origin (the repository root it serves), which the pages' Content-Security-Policy allows
// (tools/csp.mjs: scripts from 'self' only); an inline script or eval would be refused.

/** Where the test servers (harness.mjs, engines.mjs) serve axe-core from. */
export const AXE_URL = '/node_modules/axe-core/axe.min.js';

/** Loads axe-core into `target` (a playwright page or frame, or an engines.mjs page: anything with
 * `evaluate(fn, arg)`), once. */
export async function loadAxe(target) {
  await target.evaluate(url => window.axe ? true : new Promise((resolve, reject) => {
    const s = document.createElement('script');
    s.src = url;
    s.onload = () => resolve(true);
    s.onerror = () => reject(new Error(`axe-core did not load from ${url}`));
    document.head.append(s);
  }), AXE_URL);
}

/** axe-core's violations in `target`'s document (or within the element `within` selects):
 * [{ id, impact, help, nodes: ['selector :: summary', …up to 4] }], [] when there are none.
 * `iframes: false` audits this document alone. */
export async function axeViolations(target, { within = null, iframes = true } = {}) {
  await loadAxe(target);
  return target.evaluate(async ([sel, frames]) => {
    const r = await window.axe.run(sel ? document.querySelector(sel) : document, { resultTypes: ['violations'], iframes: frames });
    return r.violations.map(v => ({ id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.slice(0, 4).map(n => n.target.join(' ') + ' :: ' + n.failureSummary) }));
  }, [within, iframes]);
}

/** The page's axe-core violations ([] when there are none). */
export const audit = page => axeViolations(page);
