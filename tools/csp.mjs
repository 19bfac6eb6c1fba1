// The Content-Security-Policy of every page of the lab (issue 35: a school's IT may serve it under
// a strict policy, and the pages should declare their own). One statement here; each page carries
// it in a <meta http-equiv> (tests/unit/csp.test.mjs holds them to it) and the e2e test
// (tests/e2e/csp.test.mjs) also sends it as a header and collects the violation reports.
//
// Scripts from the page's own origin only: no inline script, no inline event handler, no eval;
// 'wasm-unsafe-eval' is what compiling the simulation's WebAssembly needs (CSP Level 3). Styles
// from files only (the shell sets styles through the CSSOM, which a policy does not govern).
// Frames, fetches, fonts and images: the same origin (the exercise player frames the lab, the lab
// fetches its wasm, catalogues and math font). No plugins; <base> and forms stay on the origin.
// frame-ancestors is left to the host's header: a <meta> policy cannot carry it, and the lab is
// meant to be embedded anywhere.
export const POLICY = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "style-src 'self'",
  "img-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'self'",
].join('; ');

/** Each page of the site and its policy: the example course page may also frame a copy of the
 * lab elsewhere (its ?lab= address, http or https). The exercise player fetches exercise files
 * from its own origin; whoever lists other origins in its exercise-origins <meta> adds them to
 * its connect-src too (README, The exercise player). */
export const PAGES = {
  'index.html': POLICY,
  'www/exercise.html': POLICY,
  'www/examples/course.html': `${POLICY}; frame-src 'self' https: http:`,
};

/** The <meta> element a page carries the policy in (first in its head, before what it governs). */
export const META = policy => `<meta http-equiv="Content-Security-Policy" content="${policy}">`;

/** The single file (tools/dist.mjs) is its inline scripts and styles: its own policy allows
 * exactly those, by their SHA-256 hashes, and the data: URLs its build inlines. */
export const singlePolicy = ({ scripts, styles }) => [
  "default-src 'self'",
  `script-src ${scripts.join(' ')} 'wasm-unsafe-eval'`,
  `style-src ${styles.join(' ')}`,
  "img-src 'self' data:",
  "font-src 'self' data:",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'self'",
].join('; ');
