// What the page says about itself: a fatal error (the page cannot go on) and the notices of
// values Rust adjusted. Text only, never HTML.
import { $ } from './dom.js';

/** Shows `message` in the fatal box and ends the busy state. */
export function fatal(message) {
  const box = $('fatal');
  box.textContent = message;
  box.hidden = false;
  $('app').setAttribute('aria-busy', 'false');
}

/** Lists `notices` ([{ key, message }] from Rust), or hides the box when there are none. */
export function showNotices(notices) {
  const box = $('notices');
  if (!notices.length && box.hidden) return;
  box.replaceChildren();
  if (!notices.length) { box.hidden = true; return; }
  const title = document.createElement('strong');
  title.textContent = 'Some values were adjusted: ';
  const list = document.createElement('ul');
  for (const n of notices) {
    const li = document.createElement('li');
    li.textContent = n.message;
    li.dataset.key = n.key;
    list.append(li);
  }
  const close = document.createElement('button');
  close.type = 'button';
  close.textContent = 'Dismiss';
  close.addEventListener('click', () => { box.hidden = true; });
  box.append(title, list, close);
  box.hidden = false;
}
