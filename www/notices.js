// What the page says about itself: a fatal error (the page cannot go on) and the notices of
// values Rust adjusted. Text only, never HTML. A notice is said where its value was entered: a
// refused change of a locked key in the key's locked note, a typed value's notice under its
// field (www/controls.js), each where it does not cover the lab; the rest (a link's values, the
// API's, a file's) in the box, which floats over the page so that it moves nothing (issue 31).
import { $ } from './dom.js';
import { t, noticeText } from './i18n.js';

/** Shows `message` in the fatal box and ends the busy state. */
export function fatal(message) {
  const box = $('fatal');
  box.textContent = message;
  box.hidden = false;
  $('app').setAttribute('aria-busy', 'false');
}

/** Codes of the notices of a refused change of a locked key (www/lock.js lockedNotice). */
export const REFUSED_CODES = ['locked', 'locked_by'];

/** Splits `notices` into those said next to a shown control (`noteOf(notice)` gives its note)
 * and the rest, for the box. Pure: tests/unit/lock.test.mjs. */
export function splitNotices(notices, noteOf) {
  const inline = [];
  const boxed = [];
  for (const n of notices) (noteOf(n) ? inline : boxed).push(n);
  return { inline, boxed };
}

const rendered = el => (el && el.getClientRects().length ? el : null);

// Where a notice is said, if that place is shown: a locked key's refusal in its locked note
// (www/controls.js lock); one of the value typed into `field` under that field.
// (The field's note is empty, so not rendered, until it says something: the field tells.)
const noteAt = field => n => (REFUSED_CODES.includes(n.code)
  ? rendered(document.getElementById(`param-${n.key}-locked`))
  : n.key === field && rendered(document.getElementById(`param-${n.key}-field`)) ? document.getElementById(`param-${n.key}-understood`) : null);

// The notes under the fields that said the last change's notices: the next change's replace them.
let fieldNotes = [];

/** Lists `notices` ([{ key, message, code, args }] from Rust or the shell), in the page's
 * language, or hides the box when there are none; `field`: the key whose typed field the change
 * came from (its notices are said under it). */
export function showNotices(all, field = null) {
  const noteOf = noteAt(field);
  const { inline, boxed: notices } = splitNotices(all, noteOf);
  for (const note of fieldNotes) { note.textContent = ''; note.classList.remove('refused'); }
  fieldNotes = [];
  for (const n of inline) {
    const note = noteOf(n);
    note.textContent = noticeText(n);
    if (note.classList.contains('understood')) fieldNotes.push(note);
    // Again for each refusal: the highlight restarts (teach.css .refused).
    note.classList.remove('refused');
    void note.offsetWidth;
    note.classList.add('refused');
  }
  const box = $('notices');
  if (!notices.length && box.hidden) return;
  box.replaceChildren();
  if (!notices.length) { box.hidden = true; return; }
  const title = document.createElement('strong');
  title.textContent = t('ui.notices_title');
  const list = document.createElement('ul');
  for (const n of notices) {
    const li = document.createElement('li');
    li.textContent = noticeText(n);
    li.dataset.key = n.key;
    list.append(li);
  }
  const close = document.createElement('button');
  close.type = 'button';
  close.textContent = t('ui.dismiss');
  close.addEventListener('click', () => { box.hidden = true; });
  box.append(title, list, close);
  box.hidden = false;
}
