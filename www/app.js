// The shell's controller: it owns the state and the curves, and is the one path of a change:
// input → lab.update() (Rust validates) → state → views (3D, controls, readouts, charts, URL).
// Views that are not the shell's (the teaching layer) use its methods and two named lists:
//   app.addOverlays(fn)  fn(state, curves) → overlay curves for the charts (before they draw)
//   app.onShown(fn)      fn(state, curves) after each state is shown (readouts and charts)
import { fatal, showNotices } from './notices.js';
import { embedPanels, panelNotices } from './panels.js';
import { t, errorText, catalogue } from './i18n.js';

/** `state` with `notices` added to its own. */
const withNotices = (state, notices) => (notices.length ? { ...state, notices: [...notices, ...state.notices] } : state);

/** `f()`, or `fallback` when it throws (said on the console: a view's own fault). */
function guarded(f, fallback) {
  try {
    return f();
  } catch (e) {
    console.error(e);
    return fallback;
  }
}

const isRecord = v => v !== null && typeof v === 'object' && !Array.isArray(v);

/** A partial change ({ key: value }) as the core's update reads it: `{ keys, values, badTypes,
 * problem }`, each value as text (a number as JS writes it, a boolean as 1 or 0), the keys of
 * values of another type in `badTypes`, `problem` 'not_object' for anything but a plain object
 * (of this realm or another, or Object.create(null)) or why the argument could not be read. Read
 * here, before the call: a script that runs inside it (a getter, a proxy's trap) and throws
 * would leave the core borrowed for good. Pure: tests/unit/state.test.mjs. */
export function pairsOf(partial) {
  const out = { keys: [], values: [], badTypes: [], problem: null };
  try {
    const proto = partial !== null && typeof partial === 'object' ? Object.getPrototypeOf(partial) : undefined;
    if (proto === undefined || Array.isArray(partial) || (proto !== null && Object.getPrototypeOf(proto) !== null)) {
      return { ...out, problem: 'not_object' };
    }
    for (const [key, value] of Object.entries(partial)) {
      const text = typeof value === 'string' ? value
        : typeof value === 'number' ? String(value)
          : typeof value === 'boolean' ? (value ? '1' : '0') : null;
      if (text === null) out.badTypes.push(key);
      else { out.keys.push(key); out.values.push(text); }
    }
  } catch (e) {
    return { keys: [], values: [], badTypes: [], problem: errorText(e) };
  }
  return out;
}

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
    /** What the link's lock= and hide= keep the page from doing, as the core's guard holds it
     * (lab.guard(): the locked keys, what is hidden, a locked force or batch, why no file or
     * link is offered, the notices of the lists). */
    this.guard = lab.guard();
    /** The link's hide= as the core resolved it: `{ outputs, params }`. */
    this.hidden = { outputs: this.guard.hidden_outputs, params: this.guard.hidden_params };
    /** The locked keys (a hidden parameter is locked too: a student could otherwise read it off a
     * slider's position): `{ keys: Set, why: Map(key → the locked key that locks it with it),
     * forceLocked }`. The core refuses their change; the page greys their controls. */
    this.lock = {
      keys: new Set(this.guard.locked),
      why: new Map(this.guard.locked.map((k, i) => [k, this.guard.locked_by[i]]).filter(([, by]) => by)),
      forceLocked: this.guard.force_locked,
    };
    /** The link's kept batch (keep=; Rust's Lab.kept recomputes it): null without one, and for
     * a keep= that holds none, which then says why among the link's notices and leaves the links. */
    const kept = keys.initial.keep ? lab.kept(keys.initial.keep) : null;
    this.kept = kept?.batch ? kept : null;
    keys.set('keep', this.kept?.query ?? null);
    // What the link's show=, lock= and hide= name but the page does not know: said with the link's state.
    this.linkNotices = [...notices, ...panelNotices(embedPanels(keys.initial).unknown), ...this.guard.notices, ...(kept?.notices ?? [])];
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


  /** Whether the student may not change `key` (lock=, www/lock.js). */
  locked(key) { return this.lock.keys.has(key); }

  /** Applies a partial change of parameters ({ key: value }) from `source` ('page', the
   * default: the page's own inputs; 'crush': a played crush; 'host': the course page); returns
   * the new state. The core's guard refuses what the source may not change (a locked key, with a
   * notice at its control; a change that would move one, whole).
   * `coalesce`: a change among many that each set their keys' values (a slider or a chart
   * dragged): one that comes in a frame whose views are shown already is held for the next
   * frame, merged with the ones after it (each key's last value wins), so that a drag costs one
   * update of the core, one conversion of its state and one pass of the views per displayed
   * frame however many events the frame has; the state returned is then the last one applied. */
  apply(partial, { source = 'page', coalesce = false, defer = coalesce || source === 'host', field = null } = {}) {
    if (coalesce && this.shownThisFrame) {
      this.held = { ...this.held, ...partial };
      this.markPending();
      return this.state;
    }
    this.applyHeld();
    const { keys, values, badTypes, problem } = pairsOf(partial);
    this.update(() => this.lab.update(keys, values, badTypes, problem, source));
    this.state = this.core;
    this.noticeField = field;
    return this.changed(keys.length > 0 && keys.every(k => this.viewKeys.has(k)), defer);
  }

  /** A played crush at `position` of `steps` to `maxForce` N (a locked force: the author's
   * maximum, which the core holds): the new state, or null when there is no crush to play. */
  crush(position, steps, maxForce) {
    this.applyHeld();
    if (!this.update(() => this.lab.crush(position, steps, maxForce))) return null;
    this.state = this.core;
    return this.changed(false, true);
  }

  /** Tablet `tablet` of a batch of `batch` at fraction `t` of its ramp to its breaking force:
   * the new state, or null where it has none. */
  testTablet(batch, tablet, t) {
    this.applyHeld();
    if (!this.update(() => this.lab.testTablet(batch, tablet, t))) return null;
    this.state = this.core;
    return this.changed(false, true);
  }

  /** The locked keys back at their values (the end of a locked crush); returns the state. */
  restoreLocked() {
    this.applyHeld();
    this.update(() => this.lab.restoreLocked());
    this.state = this.core;
    return this.changed(false, true);
  }

  /** Opens boundary curves, the text of a file (www/import.js); returns the new state. */
  openCurves(text, name, size) {
    this.applyHeld();
    this.update(() => this.lab.openCurves(text, name, size));
    this.state = this.core;
    return this.changed(false);
  }

  /** Back to the state the link opened with (Reset); returns it. */
  reset() {
    this.held = null;
    this.update(() => this.lab.reset());
    this.state = withNotices(this.core, this.linkNotices);
    return this.changed(false);
  }

  /** The state's values, hidden ones included (`{ params, outputs }`): for the host page only
   * (the message API), which grades with them; the page's own state has them null. */
  hostValues() {
    this.applyHeld();
    return this.lab.values();
  }

  // The change held for this frame (apply's `coalesce`), applied now.
  applyHeld() {
    const held = this.held;
    if (!held) return;
    this.held = null;
    this.apply(held, { defer: true });
  }

  // A call into the core that gives what changed of the state (null: nothing changed; returns
  // false then). One that throws (its state could not be passed to the page) keeps the last state
  // on screen and says so, instead of an uncaught error in an input handler.
  update(f) {
    try {
      const parts = f();
      if (parts === null || parts === undefined) return false;
      this.stats.conversions++;
      this.core = mergeState(this.core, parts);
      return true;
    } catch (e) {
      fatal(t('ui.fatal_state', { error: errorText(e) }));
      return false;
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
    // A typed field's notices are said under it (www/notices.js), the rest in the box.
    if (notices) showNotices(state.notices, this.noticeField);
    this.noticeField = null;
    controls.show(state);
    if (viewOnly) return;
    const curves = this.getCurves();
    // Curves that could not be computed say why (the state's notices were shown already).
    if (curves.notice) showNotices([...state.notices, { key: 'model', message: curves.notice }]);
    readouts(state);
    charts.setOverlays(this.overlayProviders.flatMap(f => guarded(() => f(state, curves), [])));
    charts.setValidityLimit(curves.validity_limit_force_n);
    charts.show(state, curves);
    // One view that throws must not leave the others behind, nor the next change.
    for (const f of this.shownListeners) guarded(() => f(state, curves));
  }
}
