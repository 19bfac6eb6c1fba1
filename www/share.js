// Share and embed: copy the page's link, or an iframe snippet of the current state in embed mode.
import { $ } from './dom.js';

/** The iframe snippet for a state's query on this page (attribute values escaped). Pure. */
export function embedSnippet(origin, pathname, query) {
  const src = `${origin}${pathname}?${query}&embed=1`;
  return `<iframe src="${src.replace(/&/g, '&amp;').replace(/"/g, '&quot;')}" width="800" height="600" style="border:0;max-width:100%" title="Tablet Crushing Lab" loading="lazy"></iframe>`;
}

/** `getQuery()`: the state's query; `flushUrl()` writes a pending link now. */
export function attachShare({ getQuery, flushUrl }) {
  $('copy-link').addEventListener('click', async () => {
    flushUrl();
    const url = location.href;
    try {
      await navigator.clipboard.writeText(url);
      $('copy-status').textContent = 'Link copied.';
    } catch {
      $('copy-status').textContent = `Copy this link: ${url}`;
    }
  });
  const dialog = $('embed-dialog');
  $('embed-button').addEventListener('click', () => {
    $('embed-snippet').value = embedSnippet(location.origin, location.pathname, getQuery());
    dialog.showModal();
  });
  $('embed-close').addEventListener('click', () => dialog.close());
  $('embed-copy').addEventListener('click', async () => {
    try { await navigator.clipboard.writeText($('embed-snippet').value); } catch { $('embed-snippet').select(); }
  });
}
