// The shell's views around the app (www/app.js), set up once the first tablet frame is drawn:
// controls, readouts, charts, the link, interactive resolution, the frame loop, orbit, share and
// the scripting API (on the page and, in a frame, by messages).
import { $ } from './dom.js';
import { Controls } from './controls.js';
import { createScreens } from './screens.js';
import { createReadouts } from './readouts.js';
import { createUrlWriter } from './url.js';
import { createResolution, whenIdle } from './resolution.js';
import { createFrameLoop } from './frame.js';
import { attachOrbit, orbitRanges, orbitStep } from './orbit.js';
import { attachShare } from './share.js';
import { publishApi } from './api.js';
import { t, language, shellNotice } from './i18n.js';
import { attachFullscreen } from './fullscreen.js';
import { attachImport } from './import.js';

function showWebglError(lab, canvas) {
  if (!lab.webglError) return;
  canvas.hidden = true;
  $('scale').hidden = true;
  const msg = $('webgl-message');
  msg.textContent = t('ui.webgl_missing', { error: lab.webglError });
  msg.hidden = false;
}

// The language menu: a choice is explicit, so it goes into the link (lang=), and the page opens
// again in it (every text of the page, the core's too, is made in one language once).
function attachLanguageMenu(app, url) {
  const select = $('lang-select');
  select.value = language();
  select.addEventListener('change', () => {
    app.keys.set('lang', select.value);
    url.flush();
    // A page that hides values has no link of its own (app.guard.links_off): the author's link,
    // then the state's visible values, which win in the link (the hidden ones are locked).
    const off = app.guard.links_off;
    const state = app.getState().query;
    // The author's link's parameters (its shell keys are the page's, below).
    const authored = new URLSearchParams(app.keys.initialQuery);
    for (const { key } of app.schema.shell_keys) authored.delete(key);
    const query = off ? `${authored}&${state}` : state;
    location.replace(`${location.pathname}?${query}${app.keys.query(off ? ['pin', 'keep'] : [])}${location.hash}`);
  });
}

/** Builds the shell's views and attaches them to `app`; returns `calibrate()` (run when idle). */
export function startShell({ app, surface, Charts, markFirstFrame }) {
  const { lab, canvas, schema } = app;
  const readouts = createReadouts(schema);
  const controls = new Controls($('control-form'), schema, (partial, options) => app.apply(partial, options), { embed: app.keys.embed });
  controls.lock(app.lock.keys, t('ui.lock_note'));
  controls.hide(new Set(app.hidden.params), t('ui.hidden'));
  const charts = new Charts([$('chart-displacement'), $('chart-radius'), $('chart-height')], F => app.apply({ F }, { coalesce: true }));
  // A locked force: the charts say so under the pointer (a click is refused with a notice).
  if (app.locked('F')) document.querySelector('.charts').classList.add('force-locked');
  showWebglError(lab, canvas);

  // The state applied (not getState: a drag's value held for the next frame writes the link
  // when it is applied, url.sync).
  // A page that hides values writes no link of its state (it would carry them): its address
  // stays the author's link (app.guard.links_off).
  const url = app.guard.links_off ? { sync() {}, flush() {} } : createUrlWriter(() => app.state.query + app.keys.query());
  app.keys.onChange(() => url.sync());
  const requestFrame = createFrameLoop({ lab, canvas, surface, markFirstFrame });
  const meshKey = () => {
    const p = app.getState().params;
    return `${p.shape}|${p.res}|${p.cut}|${canvas.width}x${canvas.height}`;
  };
  const resolution = createResolution({ lab, canvas, surface, meshKey, requestFrame });
  app.attach({ controls, readouts, charts, url, resolution, requestFrame });
  app.screens = createScreens(app, controls);
  app.addLinkNotices(app.screens.notices);
  // What a link holds that the page does not read, said rather than dropped (issue 31): state
  // after the # (a link's fragment), a kept batch where there is no breaking test.
  const fragment = location.hash.slice(1);
  if (fragment.includes('=')) app.addLinkNotices([shellNotice('link', 'fragment_ignored', { fragment: fragment.slice(0, 40) })]);
  if (app.kept && !app.getState().ui.batch_panel) app.addLinkNotices([shellNotice('keep', 'keep_not_shown', {})]);

  const resize = () => {
    surface.measure();
    surface.fit();
    charts.resize();
    requestFrame();
  };
  new ResizeObserver(resize).observe(surface.box);
  const ranges = orbitRanges(schema.params);
  // Turning the view comes in bursts too: its controls' pass at most once a frame.
  attachOrbit(canvas, (dAz, dEl, zoom) => app.apply(orbitStep(app.getState().params, dAz, dEl, zoom, ranges), { defer: true }));
  // A lost context is restored; until then the last frame stays.
  canvas.addEventListener('webglcontextlost', e => { e.preventDefault(); });
  canvas.addEventListener('webglcontextrestored', () => {
    if (lab.restoreContext(canvas)) resize();
  });
  attachShare({ getQuery: () => app.getState().query, flushUrl: url.flush, app });
  attachFullscreen();
  attachImport(app);
  attachLanguageMenu(app, url);
  publishApi(app);
  // In a frame (or a window a course page opened): the course page's message API and the LMS
  // resizer protocols, loaded only there (a host says hello until the lab answers: www/embed.js);
  // most visits are the page itself, and they would be 3 KB of the first load (issue 20).
  if (window.parent !== window || window.opener) {
    Promise.all([import('./docheight.js'), import('./messages.js'), import('./autoheight.js')]).then(([{ watchHeight }, { startMessages }, { startAutoHeight }]) => {
      const heights = watchHeight();
      startMessages(app, { allowed: app.keys.initial.origin, heights });
      startAutoHeight(heights);
    }, e => console.warn('the message API did not load', e));
  }
  return () => whenIdle(() => { resolution.calibrate(); requestFrame(); });
}
