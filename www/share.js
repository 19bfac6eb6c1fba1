// Share and embed: copy the page's link; the Embed dialog builds an embed link (www/builder.js).
import { $ } from './dom.js';
import { t, errorText, fill } from './i18n.js';

/** `getQuery()`: the state's query; `flushUrl()` writes a pending link now; `app` (www/app.js). */
export function attachShare({ getQuery, flushUrl, app }) {
  // A page that hides values offers no link of its state: it would carry them (the core says why).
  const off = app.guard.links_off;
  if (off) {
    for (const id of ['copy-link', 'embed-button']) {
      const b = $(id);
      b.disabled = true;
      b.setAttribute('aria-describedby', 'copy-status');
    }
    $('copy-status').textContent = fill(off.template, off.args);
    return;
  }
  $('copy-link').addEventListener('click', async () => {
    flushUrl();
    const url = location.href;
    try {
      await navigator.clipboard.writeText(url);
      $('copy-status').textContent = t('ui.link_copied');
    } catch {
      $('copy-status').textContent = t('ui.copy_this_link', { url });
    }
  });
  // The Embed dialog's builder loads on the first press (most visits never open it): it wires
  // the dialog, then handles this press as its own. A failed load says so; the next press retries.
  const button = $('embed-button');
  const first = async () => {
    try {
      const { attachBuilder } = await import('./builder.js');
      button.removeEventListener('click', first);
      attachBuilder(app, getQuery);
      button.click();
    } catch (error) {
      $('copy-status').textContent = t('ui.module_failed', { error: errorText(error) });
    }
  };
  button.addEventListener('click', first);
}
