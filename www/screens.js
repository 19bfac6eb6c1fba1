// The task screens' tab bar (PhET's one screen per task): Crush, Breaking test, Lab. The rules
// are Rust's (src/views/screens.rs): the screens and their menus (schema.screens), where each
// puts a control (each row's `places`), the screen a state belongs to, the screens that admit
// it and what entering each changes (state.ui.screens). This module only shows them: the tabs,
// the link's `screen=` and `adv=` (www/shellkeys.js), the controls' placement (www/controls.js).
import { $, el } from './dom.js';
import { t, shellNotice } from './i18n.js';

/** The screen a page opens on: the link's `screen=` (entered: its entry change applies where
 * the link's state is not that screen's), else the state's own; with the notices of a refused
 * `screen=` and of a link whose own `test=` the screen overrides. Pure. */
export function openingScreen(screens, linkScreen, ui, linkTest = null) {
  const ids = screens.map(s => s.id);
  const { home, admit } = ui.screens;
  if (linkScreen === null || linkScreen === undefined) return { id: home, enter: false, notices: [] };
  if (!ids.includes(linkScreen)) {
    const used = screens.find(s => s.id === home)?.title ?? home;
    return { id: home, enter: false, notices: [shellNotice('screen', 'screen_unknown', { given: String(linkScreen).slice(0, 40), screens: ids.join(', '), used })] };
  }
  const enter = !admit.includes(linkScreen);
  const notices = enter && linkTest !== null ? [shellNotice('screen', 'screen_sets_test', { given: linkScreen, test: linkTest })] : [];
  return { id: linkScreen, enter, notices };
}

/** The tab bar and the screen in use; `app.screens` is this. */
export function createScreens(app, controls) {
  const { schema, keys } = app;
  const screens = schema.screens;
  const byId = id => screens.find(s => s.id === id);
  const opening = openingScreen(screens, keys.initial.screen, app.getState().ui, new URLSearchParams(keys.initialQuery).get('test'));
  let current = opening.id;
  const tabs = new Map();
  const list = $('screen-tabs');

  // The link keeps screen= only where it is not the state's own screen (an old link's stays as
  // it was written), and adv=1 while Advanced is open.
  const syncKeys = () => {
    const value = current === app.getState().ui.screens.home ? null : current;
    if (keys.get('screen') !== value) keys.set('screen', value);
  };

  const show = () => {
    const screen = byId(current);
    document.body.dataset.screen = current;
    for (const [id, tab] of tabs) {
      const selected = id === current;
      // The screens are the page's navigation (a nav of buttons): the current one is marked.
      if (selected) tab.setAttribute('aria-current', 'page'); else tab.removeAttribute('aria-current');
    }
    const intro = $('screen-intro');
    if (intro) intro.textContent = screen.intro;
    controls.setScreen(screen, screens.indexOf(screen));
  };

  /** Opens screen `id`: its entry change (Rust's, one change), then its controls. */
  const select = (id, { focus = false } = {}) => {
    if (!byId(id)) return;
    const entry = Object.fromEntries(new URLSearchParams(app.getState().ui.screens.entry[screens.indexOf(byId(id))] || ''));
    current = id;
    show();
    if (Object.keys(entry).length) app.apply(entry);
    syncKeys();
    if (focus) tabs.get(id).focus();
  };

  if (!keys.embed) {
    for (const s of screens) {
      const tab = el('button', { type: 'button', class: 'screen-tab', id: `screen-tab-${s.id}`, 'data-screen': s.id }, s.title);
      tab.addEventListener('click', () => select(s.id));
      tabs.set(s.id, tab);
      list.append(tab);
    }
    // Arrows move between the screens and open them, Home and End too (Tab reaches each).
    list.addEventListener('keydown', e => {
      const ids = screens.map(s => s.id);
      const i = ids.indexOf(current);
      const to = { ArrowRight: i + 1, ArrowLeft: i - 1, Home: 0, End: ids.length - 1 }[e.key];
      if (to === undefined) return;
      e.preventDefault();
      select(ids[(to + ids.length) % ids.length], { focus: true });
    });
    const advanced = $('advanced');
    if (keys.initial.adv) advanced.open = true;
    advanced.addEventListener('toggle', () => keys.set('adv', advanced.open ? '1' : null));
    if (keys.initial.adv) keys.set('adv', '1');
  }
  // Embed mode has no tabs: a link's screen= only hides what that screen does not show.
  if (!keys.embed || keys.initial.screen !== null) {
    if (opening.enter) select(opening.id);
    else show();
  }
  syncKeys();

  // A state another path set (the scripting API, Reset) that the screen does not admit moves
  // the page to the state's own screen.
  app.onShown(state => {
    if (!state.ui.screens.admit.includes(current)) {
      current = state.ui.screens.home;
      show();
    }
    syncKeys();
  });

  return {
    notices: opening.notices,
    get current() { return current; },
    select,
    /** Back to the screen the link opened on (Reset, after the link's state is back). */
    reset() {
      select(opening.id);
    },
  };
}
