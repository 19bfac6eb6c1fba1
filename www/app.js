// The shell's controller: it owns the state and the curves, and is the one path of a change:
// input → lab.update() (Rust validates) → state → views (3D, controls, readouts, charts, URL).
// Views that are not the shell's (the teaching layer) use its methods and two named lists:
//   app.addOverlays(fn)  fn(state, curves) → overlay curves for the charts (before they draw)
//   app.onShown(fn)      fn(state, curves) after each state is shown (readouts and charts)
import { fatal, showNotices } from './notices.js';
import { resolveLock, filterLocked, unknownLockNotices } from './lock.js';
import { embedPanels, panelNotices } from './panels.js';
import { t, errorText, catalogue } from './i18n.js';

/** `state` with `notices` added to its own. */
const withNotices = (state, notices) => (notices.length ? { ...state, notices: [...notices, ...state.notices] } : state);

const isRecord = v => v !== null && typeof v === 'object' && !Array.isArray(v);

/** `state` with the parts a change gave (Lab.update: the parts that changed; an object part, a
 * struct of the core's, whole or only the fields that changed, e.g. `ui: { play }`). The parts
 * that did not change stay the same objects. Pure: tests/unit/state.test.mjs. */
export function mergeState(state, parts) {
  const next = { ...state };
  for (const [key, value] of Object.entries(parts)) next[key] = isRecord(value) && isRecord(state[key]) ? { ...state[key], ...value } : value;
  return next;
}

export class App {
  /** `lab`: the Lab, in the page's language; `Lab`: its class (more Labs: `newLab`); `keys`: the ShellKeys; `state`:
   * lab.state() as it was first drawn; `notices`: the page's own about the link (its lang=). */
  constructor({ lab, Lab, canvas, keys, state, notices = [] }) {
    Object.assign(this, { lab, Lab, canvas, keys });
    /** The core's tables: parameter rows, groups, shell keys, output rows (lab.schema()). */
    this.schema = lab.schema();
    // The keys whose change alone only turns the camera: nothing to show but a new frame.
    this.viewKeys = new Set(this.schema.params.filter(s => s.effect === 'view').map(s => s.key));
    /** The link's hide= as the core resolved it: `{ outputs, params, notices }`. */
    this.hidden = lab.hidden();
    /** The link's lock= (www/lock.js): `{ keys, why, unknown }`; a hidden parameter is locked too
     * (a student could otherwise read it off a slider's position). */
    this.lock = resolveLock([...(keys.initial.lock || []), ...this.hidden.params], this.schema.params);
    /** The link's kept batch (keep=; Rust's Lab.kept recomputes it): null without one, and for
     * a keep= that holds none, which then says why among the link's notices and leaves the links. */
    const kept = keys.initial.keep ? lab.kept(keys.initial.keep) : null;
    this.kept = kept?.batch ? kept : null;
    keys.set('keep', this.kept?.query ?? null);
    // What the link's show=, lock= and hide= name but the page does not know: said with the link's state.
    this.linkNotices = [...notices, ...panelNotices(embedPanels(keys.initial).unknown), ...unknownLockNotices(this.lock), ...(kept?.notices ?? []), ...this.hidden.notices];
    /** The state as the core last gave it (the page's own notices are added to `state`). */
    this.core = state;
    this.state = withNotices(state, this.linkNotices);
    /** What crossed the boundary and how often the views were shown (counts, for the tests and
     * the bench: tests/e2e/cost.test.mjs): state updates converted, curves converted, view passes. */
    this.stats = { conversions: 0, curves: 0, passes: 0 };
    this.curves = lab.curves();
    this.stats.curves++;
    this.overlayProviders = [];
    this.shownListeners = [];
    this.views = null;
    // The views' passes: at most one per displayed frame (schedule).
    this.pending = null;
    this.shownThisFrame = false;
    this.frameAsked = false;
    this.shownThisTask = false;
    this.taskAsked = false;
    this.afterTask = () => { this.taskAsked = false; this.shownThisTask = false; this.flush(); };
    this.held = null;
    this.afterFrame = () => {
      this.frameAsked = false;
      this.shownThisFrame = false;
      if (this.held) this.applyHeld();
      else this.flush();
    };
  }

  /** The shell's views: { controls, readouts, charts, url, resolution, requestFrame }. */
  attach(views) {
    this.views = views;
    this.charts = views.charts;
  }

  /** Another handle on `query`, in the page's language (a pinned curve's); free it after use.
   * It hides what the page hides (the link's hide=): a pinned curve's name would say E. */
  newLab(query) {
    const hide = this.keys.initial.hide;
    const lab = new this.Lab(undefined, hide?.length ? `${query}&hide=${hide.map(encodeURIComponent).join(',')}` : query);
    lab.setCatalogue(catalogue());
    return lab;
  }

  /** The state, with every change so far applied (also one held for the next frame). */
  getState() {
    this.applyHeld();
    return this.state;
  }
  /** The curves of the current state (converted when its curves' key changed). */
  getCurves() {
    if (this.curves.key !== this.state.curves_key) {
      this.curves = this.lab.curves();
      this.stats.curves++;
    }
    return this.curves;
  }
  requestFrame() { this.views.requestFrame(); }
  addOverlays(fn) { this.overlayProviders.push(fn); }
  onShown(fn) { this.shownListeners.push(fn); }

  /** Notices about the link that the shell finds once its views are built (a refused screen=):
   * said with the link's state, as the others. */
  addLinkNotices(notices) {
    this.linkNotices.push(...notices);
    this.state = withNotices(this.state, notices);
  }

  /** Whether the output of API key `key` is hidden from the student (hide=). */
  outputHidden(key) { return this.hidden.outputs.includes(key); }

  /** `state.outputs` as the page's own texts may say them: the hidden ones (hide=) null, so
   * they read '–' (the API's state keeps them). */
  visibleOutputs(state) {
    if (!this.hidden.outputs.length) return state.outputs;
    return { ...state.outputs, ...Object.fromEntries(this.hidden.outputs.map(k => [k, null])) };
  }

  /** Whether the student may not change `key` (lock=, www/lock.js). */
  locked(key) { return this.lock.keys.has(key); }

  /** Applies a partial change of parameters ({ key: value }); returns the new state. The locked
   * keys are dropped from it, with a notice, unless `source` is 'host' (the host page).
   * `coalesce`: a change among many that each set their keys' values (a slider or a chart
   * dragged): one that comes in a frame whose views are shown already is held for the next
   * frame, merged with the ones after it (each key's last value wins), so that a drag costs one
   * update of the core, one conversion of its state and one pass of the views per displayed
   * frame however many events the frame has; the state returned is then the last one applied. */
  apply(partial, { source, coalesce = false, defer = coalesce || source === 'page' || source === 'host' } = {}) {
    if (coalesce && this.shownThisFrame) {
      this.held = { ...this.held, ...partial };
      this.markPending();
      return this.state;
    }
    this.applyHeld();
    const allowed = filterLocked(partial, this.lock, this.state.params, source);
    const keys = allowed.partial && typeof allowed.partial === 'object' ? Object.keys(allowed.partial) : [];
    // Nothing left to change: the state stays, with the notices of what was refused.
    if (allowed.notices.length && !keys.length) this.core = { ...this.core, notices: [] };
    else this.update(() => this.lab.update(allowed.partial));
    this.state = withNotices(this.core, allowed.notices);
    return this.changed(keys.length > 0 && keys.every(k => this.viewKeys.has(k)), defer);
  }

  /** Opens boundary curves, the text of a file (www/import.js); returns the new state. */
  openCurves(text, name, size) {
    this.applyHeld();
    this.update(() => this.lab.openCurves(text, name, size));
    this.state = this.core;
    return this.changed(false);
  }

  /** Replaces the whole state from a query (Reset); returns it. */
  setQuery(query) {
    this.update(() => this.lab.setQuery(query));
    this.state = withNotices(this.core, this.linkNotices);
    return this.changed(false);
  }

  // The change held for this frame (apply's `coalesce`), applied now.
  applyHeld() {
    const held = this.held;
    if (!held) return;
    this.held = null;
    this.apply(held, { defer: true });
  }

  // A call into the core that gives what changed of the state. One that throws (its state could
  // not be passed to the page) keeps the last state on screen and says so, instead of an
  // uncaught error in an input handler.
  update(f) {
    try {
      const parts = f();
      this.stats.conversions++;
      this.core = mergeState(this.core, parts);
    } catch (e) {
      fatal(t('ui.fatal_state', { error: errorText(e) }));
    }
  }

  // The state is current at once (the return value, getState, the change event, the link); the
  // views show it in their next pass (schedule).
  changed(viewOnly, defer = false) {
    this.schedule({ full: !viewOnly, notices: true, defer });
    this.follow();
    window.dispatchEvent(new CustomEvent('tablet-sim:change', { detail: this.state }));
    return this.state;
  }

  /** Shows the current state again (after a view option changed: pin, contrast). */
  refresh() {
    this.schedule({ full: true, notices: false });
    this.follow();
  }

  // What follows the state at each change, cheap or rate-limited: the link, the 3D view's frame.
  follow() {
    this.views.url.sync();
    this.views.resolution.noteChange();
    this.requestFrame();
  }

  // The views show the latest state once for a burst of changes (issue 20): a drag's values
  // that come in a frame already shown are held for the next frame (apply's `coalesce`), so a
  // drag costs one pass per displayed frame; a script's loop of changes in one task (`defer`:
  // the scripting and the message API) shows its first change at once and its last at the end
  // of the task, so the page is current when the script's task ends. A change of the page's own
  // controls (a menu, a typed value, Reset) shows at once.
  // `body.dataset.viewsPending` is set while a pass waits for its frame (tests wait for it).
  // `full`: more than the controls (a change of the camera only shows the controls); `notices`:
  // a change's notices replace those shown (a refresh keeps what is shown, a dismissed box too).
  schedule({ full, notices, defer = false }) {
    const was = this.pending;
    this.pending = { full: full || !!was?.full, notices: notices || !!was?.notices };
    if (!this.shownThisTask || !defer) this.flush();
    else this.markPending();
  }

  // Once per wait, not per change: an attribute written again costs as much as a new one.
  markPending() {
    if (!this.pendingMarked) { this.pendingMarked = true; document.body.dataset.viewsPending = '1'; }
  }

  flush() {
    if (!this.pending) return;
    const { full, notices } = this.pending;
    this.pending = null;
    if (this.pendingMarked) { this.pendingMarked = false; delete document.body.dataset.viewsPending; }
    this.shownThisFrame = true;
    this.shownThisTask = true;
    if (!this.frameAsked) { this.frameAsked = true; requestAnimationFrame(this.afterFrame); }
    if (!this.taskAsked) { this.taskAsked = true; queueMicrotask(this.afterTask); }
    this.stats.passes++;
    this.show(!full, notices);
  }

  show(viewOnly, notices) {
    const { controls, readouts, charts } = this.views;
    const state = this.state;
    if (notices) showNotices(state.notices);
    controls.show(state);
    if (viewOnly) return;
    const curves = this.getCurves();
    // Curves that could not be computed say why (the state's notices were shown already).
    if (curves.notice) showNotices([...state.notices, { key: 'model', message: curves.notice }]);
    readouts(state);
    charts.setOverlays(this.overlayProviders.flatMap(f => f(state, curves)));
    charts.setValidityLimit(curves.validity_limit_force_n);
    charts.show(state, curves);
    for (const f of this.shownListeners) f(state, curves);
  }
}
