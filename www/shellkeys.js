// The shell keys: link keys that are page state, not simulation state (Rust's params.rs skips
// them: SHELL_KEYS there). This module is the only JS that reads them from a link and holds their current
// values for the URL writer (www/url.js). (The inline script of index.html reads `embed` once
// more, before any module runs, to lay the page out at once.) Pure: tests/unit/shellkeys.test.mjs.
//
//   embed=1     the page inside an iframe: the essentials only (fixed for the page's life)
//   explain=1   the explanation open
//   pin=<query> a pinned comparison curve: the query of its state
//   contrast=1  high contrast; contrast=0 off even where the system prefers more contrast
//   origin=a,b  the origins whose pages may script the lab by messages (fixed, kept in links)
//   show=a,b    the panels shown in embed mode (fixed, kept in links)
//   lock=F,E    the parameter keys the student cannot change (fixed, kept in links)
//   hide=E,yield_force_n  the parameters and outputs the student does not see (fixed, kept in
//               links; the core resolves the names: lab.guard().hidden)
//   screen=lab  the task screen (www/screens.js); kept in links where it is not the state's own
//   adv=1       the Advanced settings open
//   lang=de     the page's language (www/i18n.js); kept in links only when the link or the
//               language menu chose it
//   stress=sx   the stress map open (www/teach/stress.js), with a component (sx, sy, shear, sz,
//               sr, st) or 1 for the field's default
//   keep=<query> a kept batch of the breaking-force test (www/teach/batch.js): the query of
//               its parameters, which Rust's Lab.kept checks and recomputes

// The Rust table SHELL_KEYS (src/params.rs) lists each key parseShellKeys reads, so that the
// parser passes them over: tests/e2e/onesource.test.mjs records the keys it reads and checks.
/** The keys a course author sets in the link: fixed for the page's life and kept in its links. */
const AUTHOR_KEYS = ['origin', 'show', 'lock', 'hide'];

/** A toggle's value as the core reads a toggle (src/params/parse.rs parse_toggle: 1, true, on,
 * yes; 0, false, off, no): true, false, or null for anything else (the core says so). Pure. */
export function toggle(text) {
  if (text === null || text === undefined) return null;
  const t = String(text).trim();
  if (['1', 'true', 'on', 'yes'].includes(t)) return true;
  if (['0', 'false', 'off', 'no'].includes(t)) return false;
  return null;
}

/** A comma list: its trimmed, non-empty items ([] for none), at most 64 of at most 40
 * characters each, as the core reads lock= and hide= (src/views/lists.rs, which says when a list
 * is cut): a 100 kB name would fill the page with the link's text. Pure. */
const commaList = text => (text || '').split(',').map(s => s.trim()).filter(Boolean).slice(0, 64).map(s => s.slice(0, 40));

/** The shell keys of a link's query: `{ embed, explain, contrast, pin, keep, origin, show, lock, hide,
 * lang, screen, adv, stress, lot }`; `screen`, `stress` and `lot` are the link's text or null;
 * `contrast` is null when the link does not say (the system preference decides); `origin`,
 * `show`, `lock` and `hide` are lists, null when the link does not say; `lang` is the link's text or null. */
export function parseShellKeys(search) {
  const q = new URLSearchParams(search);
  return {
    embed: toggle(q.get('embed')) === true,
    explain: toggle(q.get('explain')) === true,
    // An invalid value is as none: the system's preference decides (the core says so).
    contrast: toggle(q.get('contrast')),
    pin: q.get('pin') || null,
    keep: q.get('keep') || null,
    lang: q.get('lang'),
    screen: q.get('screen'),
    adv: toggle(q.get('adv')) === true,
    stress: q.get('stress'),
    lot: q.get('lot'),
    ...Object.fromEntries(AUTHOR_KEYS.map(k => [k, q.has(k) ? commaList(q.get(k)) : null])),
  };
}

/** The shell keys of the page: as opened (`initial`, `initialQuery`) and now (`set`, `query`). */
export class ShellKeys {
  constructor(search) {
    this.initialQuery = search;
    this.initial = parseShellKeys(search);
    this.embed = this.initial.embed;
    this.values = new Map(); // the changeable keys, in the order they were first set
    this.listeners = [];
    // A language the link chose stays in the page's links (www/main.js drops an invalid one).
    if (this.initial.lang !== null) this.values.set('lang', this.initial.lang);
    // The batch number stays in the links as given until the batch panel reads it (www/teach/lot.js).
    if (this.initial.lot) this.values.set('lot', this.initial.lot);
  }

  /** Sets `key` (explain, pin, contrast, lang, screen, adv, keep) to `value`; null, undefined or '' removes it. */
  set(key, value) {
    if (value === null || value === undefined || value === '') this.values.delete(key);
    else this.values.set(key, String(value));
    for (const f of this.listeners) f();
  }

  get(key) {
    return this.values.get(key) ?? null;
  }

  /** Calls `f` after each change (the URL writer follows them). */
  onChange(f) {
    this.listeners.push(f);
  }

  /** The shell keys' part of the page's link: '&embed=1&explain=1…' ('' for none), without
   * the keys `without` names (a page that hides values puts no pin= nor keep= in a link: they
   * are the queries of states, which hold them). */
  query(without = []) {
    let q = this.embed ? '&embed=1' : '';
    for (const k of AUTHOR_KEYS) {
      const list = this.initial[k];
      if (list) q += `&${k}=${list.map(encodeURIComponent).join(',')}`;
    }
    for (const [k, v] of this.values) if (!without.includes(k)) q += `&${encodeURIComponent(k)}=${encodeURIComponent(v)}`;
    return q;
  }
}
