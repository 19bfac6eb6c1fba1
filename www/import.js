// "Open boundary curves…" (issue 22 §4): a file input, and files dropped on the 3D view, hand an
// OBJ of boundary curves to the core (lab.openCurves through app.openCurves), which parses,
// recognises and solves it and says what it did in the state's notices. This module reads the
// file (none over the core's size limit) and shows what the state says of an imported shape
// (state.imported): its sentences, the force rows the state marks not used, the crush off.
import { $, setProp } from './dom.js';
import { textOf } from './i18n.js';
import { maxCurvesFileBytes } from './pkg/tablet_crushing_lab.js';

/** Reads `file` (a File) and opens it; a file over the limit, or where none may be opened
 * (`off`), is not read: the core refuses it by its size, or says why none opens. */
async function openFile(app, file, off = false) {
  const text = off || file.size > maxCurvesFileBytes() ? '' : await file.text();
  app.openCurves(text, file.name, file.size);
}

function showImported(state, note) {
  const imported = state.imported;
  note.hidden = !imported;
  note.textContent = imported ? `${textOf(imported.shape_only)} ${textOf(imported.no_link)}` : '';
  // The crush (it drives the force) is not there, as the charts are not (state.ui.charts,
  // www/charts.js): hidden, not greyed; a running crush stops.
  const play = $('play');
  if (play) { setProp(play, 'hidden', !!imported); setProp(play, 'inert', !!imported); }
  if (imported) window.tabletSim?.crush?.pause();
  // The force rows the state marks not used for an imported shape are off; a lock stays as it was.
  for (const row of document.querySelectorAll('#control-form [data-why]')) {
    const off = row.dataset.why === 'imported';
    for (const input of row.querySelectorAll('input, select')) {
      if (off && !input.disabled) { input.disabled = true; input.dataset.importOff = '1'; }
      if (!off && input.dataset.importOff) { input.disabled = false; delete input.dataset.importOff; }
    }
  }
  for (const input of document.querySelectorAll('#control-form [data-import-off]')) {
    if (!input.closest('[data-why="imported"]')) { input.disabled = false; delete input.dataset.importOff; }
  }
}

/** Wires the button, its file input and drops on the view to `app` (www/app.js). */
export function attachImport(app) {
  const button = $('open-curves');
  const input = $('open-curves-file');
  const box = $('canvas-box');
  const note = document.createElement('p');
  note.id = 'import-note';
  note.className = 'import-note';
  note.setAttribute('role', 'status');
  note.hidden = true;
  // At the top of the task's column, where the force was: seen with the tablet.
  $('screen-intro').after(note);
  // Where the link locks a key a file sets, no file is opened (the core refuses one too): the
  // button is off, saying why, and the view takes no drop.
  const off = app.guard.file_off;
  if (off) {
    button.disabled = true;
    input.disabled = true;
    const why = document.createElement('small');
    why.id = 'open-curves-off';
    why.className = 'locked-note';
    why.textContent = textOf(off);
    button.after(why);
    button.setAttribute('aria-describedby', why.id);
  }
  button.addEventListener('click', () => { if (!off) input.click(); });
  input.addEventListener('change', () => {
    const file = input.files?.[0];
    input.value = '';
    if (file) openFile(app, file);
  });
  box.addEventListener('dragover', e => {
    if (!off && [...(e.dataTransfer?.types ?? [])].includes('Files')) e.preventDefault();
  });
  box.addEventListener('drop', e => {
    const file = e.dataTransfer?.files?.[0];
    if (!file) return;
    e.preventDefault();
    // A file dropped where none may be opened is said, not opened (the core says why).
    openFile(app, file, !!off);
  });
  // With the views' pass (at most once a frame, www/app.js), and only while there is an
  // imported shape to show or to undo: a change of the force otherwise writes nothing here.
  let wasImported = false;
  const show = state => {
    if (!state.imported && !wasImported) return;
    wasImported = !!state.imported;
    showImported(state, note);
  };
  app.onShown(show);
  show(app.getState());
}
