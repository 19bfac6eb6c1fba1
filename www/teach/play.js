// Play a crush: load from 0 to F_max, then unload, as a sequence of positions (a diametral test
// only loads: it ends at F_max, broken if F_max reaches the breaking force). Each position is
// a state the core reaches from it (app.crush: Rust's Session::crush computes the forces, so a
// locked or hidden force is the core's to drive, never the page's).
import { $ } from '../dom.js';
import { formatValue as fmt, localize } from '../format.js';
import { t, textOf, canonicalNumber, noticeText } from '../i18n.js';

// Positions of the load–unload cycle: 0 … HALF loads to F_max, HALF … STEPS unloads to 0.
export const STEPS = 80;
const HALF = STEPS / 2;
const CYCLE_SECONDS = 8; // at 1×

/** What the status line says at `position` of a crush in `state`: the state says whether the
 * crush only loads (a diametral test loads to fracture) and what its start and end say
 * (state.ui.play). Pure. */
export function phaseText(position, state, fmax) {
  const o = state.outputs;
  const play = state.ui.play;
  const force = fmt(o.force_n, 'N');
  if (position <= 0) return textOf(play.ready);
  if (play.loads_only) {
    return position < HALF && !o.broken ? t('ui.play_loading', { force, fmax: fmt(fmax, 'N') }) : textOf(play.end);
  }
  if (position < HALF) return t('ui.play_loading', { force, fmax: fmt(fmax, 'N') });
  if (position === HALF) return t('ui.play_max', { force, displacement: fmt(o.displacement_mm, 'mm') });
  if (position < STEPS) return t('ui.play_unloading', { force });
  return textOf(play.end);
}

const phaseOf = pos => (pos >= STEPS ? 'done' : pos === HALF ? 'max' : pos > HALF ? 'unloading' : pos > 0 ? 'loading' : 'ready');

// The maximum force field is a text field in the page's decimal mark, as the parameters' typed
// fields (www/controls.js): written with localize, read with canonicalNumber (a comma or a dot).
const typedMax = maxInput => Number(canonicalNumber(maxInput.value));

/** Whether the maximum force field takes the state's default (state.ui.play: a diametral test's
 * breaking force rounded up, so it does break; else the current force): when it is empty, or was
 * written for another material or test (`basis`, the ui.play.basis it was last written for). A
 * maximum typed for this material and test stays (the core validated it when it was typed:
 * lab.playMax). Pure. */
export function takesDefault(typed, basis, state) {
  return !(typed > 0) || basis !== state.ui.play.basis;
}

/** Writes the state's default into the maximum field where it takes it; returns the basis it
 * is written for now. */
function syncMaxInput(maxInput, state, basis) {
  if (takesDefault(typedMax(maxInput), basis, state)) {
    maxInput.value = localize(String(state.ui.play.default_max_force_n));
  }
  return state.ui.play.basis;
}

// The buttons, the position slider, the maximum force and the reduced-motion note.
function attachPlayControls(crush, { toggle, progress, maxInput, status, reducedMotion }) {
  toggle.addEventListener('click', crush.play);
  $('play-step').addEventListener('click', () => crush.step(1));
  $('play-back').addEventListener('click', () => crush.step(-1));
  progress.addEventListener('input', () => crush.seek(Number(progress.value)));
  maxInput.addEventListener('change', crush.restart);
  const motionNote = () => {
    toggle.title = reducedMotion.matches ? t('ui.play_reduced_title') : '';
    if (reducedMotion.matches) status.textContent = t('ui.play_reduced_status');
  };
  reducedMotion.addEventListener?.('change', motionNote);
  motionNote();
  window.addEventListener('tablet-sim:change', crush.changed);
}

// A locked force (lock=F or unload): the crush is the author's. It goes from 0 to the locked
// force and back (the core holds it: state.ui.play.locked_max_force_n says it, null where the
// link hides the force) and ends at the author's values again (app.restoreLocked), so the lock
// holds; its maximum is not typed. At a locked force of 0 there is nothing to crush
// (ui.play.locked_off): the panel is off and says why. The note is under the title.
function lockNote(text) {
  const p = document.createElement('p');
  p.className = 'locked-note play-locked';
  p.id = 'play-locked';
  p.textContent = text;
  $('play-title').after(p);
  $('play').setAttribute('aria-describedby', p.id);
  return p;
}

function lockPanel(play) {
  const note = t('ui.lock_note');
  if (play.locked_off) {
    for (const c of $('play').querySelectorAll('button, input, select')) c.disabled = true;
    return lockNote(t('ui.play_locked_off', { note }));
  }
  $('play-max').disabled = true;
  return lockNote(t('ui.play_locked_crush', { note, fmax: fmt(play.locked_max_force_n, 'N') }));
}

/** Returns { play, step(by), rewind(), syncMaxInput(state) } and publishes tabletSim.crush. */
export function createPlay(app) {
  const reducedMotion = window.matchMedia('(prefers-reduced-motion: reduce)');
  const maxInput = $('play-max');
  const progress = $('play-progress');
  const toggle = $('play-toggle');
  const status = $('play-status');
  progress.max = String(STEPS);
  toggle.textContent = t('ui.play_play');
  let pos = 0;
  let playing = false;
  let lastTime = 0;
  let fmax = 0;
  let driving = false;

  // lock=F: the author's crush (see lockPanel); its maximum as the state says it (null where
  // the link hides the force), taken again from each state the crush did not reach.
  const forceLocked = app.lock.forceLocked;
  const locked = forceLocked && app.getState().ui.play.locked_off;
  let lockedMax = app.getState().ui.play.locked_max_force_n;
  if (forceLocked) lockPanel(app.getState().ui.play);
  // The maximum of the next crush: the typed one as the core validates it (its default and
  // range are the state's: lab.playMax), a value it does not take said under the field, as a
  // parameter's is; a locked crush's is the core's.
  const maxNote = $('play-max-note');
  function readMax() {
    if (forceLocked) { fmax = lockedMax; return; }
    const { value, notice } = app.lab.playMax(canonicalNumber(maxInput.value), app.getState().ui.play.default_max_force_n);
    fmax = value;
    maxNote.textContent = notice ? noticeText(notice) : '';
    maxNote.classList.toggle('refused', !!notice);
    // The field shows the force used, in the page's decimal mark ("1,5" in English is 1.5).
    if (maxInput.value.trim() !== '') maxInput.value = localize(String(value));
  }
  // The end of this crush: the maximum force for a diametral test, else back at 0.
  const last = () => (app.getState().ui.play.loads_only ? HALF : STEPS);
  const ended = () => pos >= last();
  function goTo(position) {
    if (locked) return;
    pos = Math.max(0, Math.min(last(), position));
    if (pos === 0) readMax();
    driving = true;
    const state = app.crush(pos, STEPS, fmax ?? NaN) ?? app.getState();
    // The author's crush ends at the author's values (the lock holds), saying so.
    const back = forceLocked && ended() ? app.restoreLocked() : null;
    driving = false;
    progress.value = String(Math.round(pos));
    // Its words say the outputs the page has: a hidden one (hide=) is null there and reads '–'.
    progress.setAttribute('aria-valuetext', t(pos <= HALF ? 'ui.play_valuetext_loading' : 'ui.play_valuetext_unloading', { force: fmt(state.outputs.force_n, 'N') }));
    const text = phaseText(pos, state, fmax);
    status.textContent = back ? t('ui.play_locked_end', { end: text, force: fmt(back.outputs.force_n, 'N') }) : text;
    status.dataset.phase = phaseOf(pos);
  }
  function setPlaying(on) {
    playing = on;
    toggle.textContent = on ? t('ui.play_pause') : t('ui.play_play');
    toggle.setAttribute('aria-pressed', on ? 'true' : 'false');
    if (on) { lastTime = performance.now(); requestAnimationFrame(tick); }
  }
  function tick(now) {
    if (!playing) return;
    const speed = Number($('play-speed').value) || 1;
    const dt = Math.min(0.1, Math.max(0, (now - lastTime) / 1000));
    lastTime = now;
    let next = pos + dt * speed * STEPS / CYCLE_SECONDS;
    // Stop exactly at the maximum for one frame, and at the end.
    if (pos < HALF && next > HALF) next = HALF;
    goTo(next);
    if (ended()) { setPlaying(false); return; }
    requestAnimationFrame(tick);
  }
  function play() {
    if (locked) return;
    if (ended() || pos === 0) { readMax(); pos = 0; }
    // Reduced motion: no automatic animation, one step per press instead.
    if (reducedMotion.matches) { step(STEPS / 8); return; }
    setPlaying(!playing);
  }
  function step(by) {
    setPlaying(false);
    if (ended() && by > 0) pos = 0;
    if (pos === 0) readMax();
    // Whole steps, landing on the maximum.
    let next = Math.round(pos) + by;
    if (pos < HALF && next > HALF) next = HALF;
    if (pos > HALF && next < HALF) next = HALF;
    goTo(next);
  }
  /** Stops and goes back to the start, the maximum force from the state again (Reset). */
  function rewind() {
    setPlaying(false);
    pos = 0;
    progress.value = '0';
    maxInput.value = '';
  }
  const crush = {
    play, step,
    pause: () => setPlaying(false),
    // The slider or the maximum force moved by hand: the crush stops there.
    seek: position => { setPlaying(false); if (pos === 0) readMax(); goTo(position); },
    restart: () => { setPlaying(false); pos = 0; progress.value = '0'; readMax(); },
    // Anything else that changes the state stops the animation.
    changed: () => { if (!driving && playing) setPlaying(false); },
  };
  attachPlayControls(crush, { toggle, progress, maxInput, status, reducedMotion });

  // Scripting hook for course authors and tests: the crush's position.
  window.tabletSim.crush = {
    play: () => { if (!playing) play(); },
    pause: crush.pause,
    step,
    get position() { return pos; },
    steps: STEPS,
  };
  // Before a crush, the status says what one does here (a diametral test only loads).
  const idle = state => {
    if (pos !== 0 || playing || reducedMotion.matches || status.dataset.phase) return;
    const text = state.ui.play.loads_only ? phaseText(0, state, 0) : initialStatus;
    if (status.textContent !== text) status.textContent = text;
  };
  const initialStatus = status.textContent;
  // The ui.play.basis the maximum field was last written for (kept here, not in the DOM).
  let basis = null;
  // Each state shown: a change the crush did not make (the host page's, Reset) is the author's.
  const sync = state => {
    // Another material or test: the last crush's end ("broken at 219.9 N") is not this tablet's;
    // the crush is back at its start and says what it does.
    if (!forceLocked && basis !== null && basis !== state.ui.play.basis && !playing && !driving && pos !== 0) {
      pos = 0;
      progress.value = '0';
      delete status.dataset.phase;
    }
    if (forceLocked && !driving) lockedMax = state.ui.play.locked_max_force_n;
    if (forceLocked) maxInput.value = lockedMax == null ? '' : localize(String(lockedMax));
    else basis = syncMaxInput(maxInput, state, basis);
    idle(state);
  };
  return { play, step, rewind, syncMaxInput: sync };
}
