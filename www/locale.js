// uPlot reads navigator.language when its module loads (`new Intl.NumberFormat(nav.language)`,
// www/vendor/uPlot.esm.js): a browser that reports a tag Intl rejects (WebKitGTK under LANG=C
// says "C") threw "invalid language tag" there and the page never started. Imported before uPlot
// (www/charts.js), this gives `navigator` a valid language of its own: the first valid one of
// navigator.languages, else 'en'. The page's own numbers do not use the locale (www/format.js).

/** Whether Intl accepts `tag` as a locale. */
export function validLocale(tag) {
  try {
    new Intl.NumberFormat(tag);
    return true;
  } catch {
    return false;
  }
}

/** The locale to use for `language` and `languages`: `language` when valid, else the first valid
 * of `languages`, else 'en'. */
export function safeLocale(language, languages = []) {
  if (typeof language === 'string' && validLocale(language)) return language;
  return [...(languages || [])].find(l => typeof l === 'string' && validLocale(l)) || 'en';
}

if (typeof navigator === 'object' && navigator && !validLocale(navigator.language)) {
  const language = safeLocale(undefined, navigator.languages);
  try {
    // An own property of this navigator shadows the prototype's getter.
    Object.defineProperty(navigator, 'language', { value: language, configurable: true, enumerable: true });
  } catch { /* not configurable: nothing more to do here */ }
}
