// The page in the class's language (issue 15): lang= and the browser's languages pick it, the
// labels and the static page are in it, numbers use its decimal mark (readouts, ticks, the spoken
// sentence, notices), typed fields read a decimal comma, the link and the API stay canonical, the
// CSV follows the locale, each language passes axe-core, and no language lacks an id English has.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { readFile } from 'node:fs/promises';
import { audit } from './axe.mjs';
import { start, open, href, notices, ROOT } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

const LANGS = ['de', 'es', 'fr'];
const Q = '?preset=kostrolith-sphere&F=3.44';

/** A browser context whose navigator reports `languages` (the first is navigator.language). */
async function contextWith(languages) {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 900 } });
  await context.addInitScript(list => {
    Object.defineProperty(Navigator.prototype, 'language', { get: () => list[0], configurable: true });
    Object.defineProperty(Navigator.prototype, 'languages', { get: () => Object.freeze([...list]), configurable: true });
  }, languages);
  return context;
}

const labelOf = (page, key) => page.$eval(`label[for="param-${key}"]`, e => e.textContent);
const text = (page, sel) => page.$eval(sel, e => e.textContent.trim());
const placeholders = s => [...new Set(String(s).match(/\{[A-Za-z0-9_]+\}/g) || [])].sort();

test('lang=de: a warning reads in German from the state (sentence, decimal comma, flag); the API keeps its English', async () => {
  // A force past the sphere's limit is clamped to ω = r_s: ω/d = 50.0 %, past small strains.
  const { page, errors } = await open(env, '?lang=de&F=1e9');
  await page.waitForFunction(() => document.querySelector('#readouts dd.flagged .flag'));
  assert.match(await text(page, '#warnings li[data-id="sphere-large-strain"]'), /^Die Kugel ist um 50,0 % ihres Durchmessers/);
  assert.equal(await text(page, '#out-displacement_mm .flag'), '⚠ außerhalb der Gültigkeit');
  const w = await page.evaluate(() => window.tabletSim.getState().outputs.warnings.find(x => x.id === 'sphere-large-strain'));
  assert.match(w.message, /^The sphere is compressed by 50\.0 %/);
  assert.equal(w.flag, '⚠ outside validity');
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('lang=de: German labels and page, 0,05806 in readouts, ticks, sentence and notices; html lang follows', async () => {
  const context = await contextWith(['en-US', 'en']);
  const { page, errors } = await open(env, `${Q}&lang=de&modes=2.5`, { context });
  assert.equal(await page.$eval('html', e => e.lang), 'de');
  assert.equal(await labelOf(page, 'E'), 'Elastizitätsmodul E (MPa)');
  assert.equal(await labelOf(page, 'nu'), 'Querkontraktionszahl (Poissonzahl) γ');
  assert.equal(await labelOf(page, 'sy'), 'Fließspannung s_y (MPa)');
  assert.equal(await text(page, '.group-load legend'), 'Belastung');
  assert.equal(await text(page, '#copy-link'), 'Link kopieren');
  assert.equal(await text(page, '#help-title'), 'Tastaturhilfe');
  // The help keeps its keys: the template's {n} are the element's own <kbd>s.
  assert.equal(await page.$$eval('#help-dialog p kbd', ks => ks.map(k => k.textContent).join(' ')), 'Tab Shift Tab');
  assert.equal(await page.$eval('#param-E-help', e => e.textContent), 'Elastizitätsmodul des Tablettenmaterials (N/mm²)');
  // Numbers: the readout, its data-value canonical.
  const dd = await page.$eval('#out-displacement_mm', e => ({ text: e.textContent, value: e.dataset.value }));
  assert.match(dd.text, /^0,05806 mm/);
  assert.match(dd.value, /^0\.0580/);
  assert.equal(await text(page, '#out-regime_mm, #out-regime'), 'elastisch-plastisch');
  // Chart ticks (uPlot draws them; their text comes from the page's formatter) and axis labels.
  // The page runs the shell's bundle: the source modules imported here are another instance, set to
  // the language the page shows.
  assert.deepEqual(await page.evaluate(async () => {
    (await import('./www/i18n.js')).setLanguage(document.documentElement.lang, {});
    return (await import('./www/charts.js')).tickValues(null, [0, 0.1, 2.5, 10]);
  }), ['0', '0,1', '2,5', '10']);
  const curves = await page.evaluate(() => window.tabletSim.getCurves());
  assert.equal(curves.charts[0].x_label, 'Kraft F (N)');
  assert.equal(curves.charts[0].y_label, 'ω (mm)');
  assert.equal(curves.charts[1].series[0].label, 'r_c, Gl. 6 (mm)');
  // The spoken sentence, after changes settle.
  await page.waitForFunction(() => document.getElementById('live').textContent.length > 0);
  assert.match(await text(page, '#live'), /^Kraft 3,44 N, Verschiebung 0,05806 mm, Kontaktradius 0,2016 mm, elastisch-plastisch/);
  // The link's modes = 2.5 is rounded: the notice in German, its number with a decimal comma.
  const [n] = await notices(page);
  assert.equal(n.key, 'modes');
  assert.equal(n.text, 'modes = 2,5 muss eine ganze Zahl sein; verwendet: 3');
  // The API stays English and canonical.
  const api = await page.evaluate(() => window.tabletSim.setParams({ modes: 2.5 }));
  assert.equal(api.notices[0].message, 'modes = 2.5 must be a whole number; used 3');
  assert.equal(api.notices[0].code, 'whole_number');
  assert.equal(api.outputs.regime, 'elastic-plastic');
  assert.deepEqual(errors, []);
  await context.close();
});

test('lang=de: "1,5" typed into a field is read as 1.5 and the field says what it understood', async () => {
  // The radius is under Advanced (issue 23): opened.
  const { page, errors, context } = await open(env, `${Q}&lang=de&adv=1`);
  await page.fill('#param-r-field', '1,5');
  await page.press('#param-r-field', 'Enter');
  await page.waitForFunction(() => window.tabletSim.getState().params.r === 1.5);
  assert.equal(await page.inputValue('#param-r-field'), '1,5');
  assert.equal(await text(page, '#param-r-understood'), '1,5 → 1,5 mm');
  assert.deepEqual(await notices(page), []);
  // A dot is read too.
  await page.fill('#param-r-field', '2.25');
  await page.press('#param-r-field', 'Enter');
  await page.waitForFunction(() => window.tabletSim.getState().params.r === 2.25);
  assert.equal(await text(page, '#param-r-understood'), '2.25 → 2,25 mm');
  // The link holds the canonical number.
  assert.match(new URL(await href(page)).search, /[?&]r=2\.25(&|$)/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a link made in German, lang removed, reopens in English with identical params and outputs', async () => {
  const de = await open(env, `${Q}&lang=de&adv=1`);
  await de.page.fill('#param-r-field', '0,55');
  await de.page.press('#param-r-field', 'Enter');
  await de.page.waitForFunction(() => window.tabletSim.getState().params.r === 0.55);
  const link = new URL(await href(de.page));
  assert.equal(link.searchParams.get('lang'), 'de', 'a language the link chose stays in its links');
  link.searchParams.delete('lang');
  const german = await de.page.evaluate(() => window.tabletSim.getState());
  const en = await open(env, link.search, { context: await contextWith(['en-GB']) });
  assert.equal(await en.page.$eval('html', e => e.lang), 'en');
  assert.equal(await labelOf(en.page, 'E'), "Young's modulus E (MPa)");
  const english = await en.page.evaluate(() => window.tabletSim.getState());
  assert.deepEqual(english.params, german.params);
  assert.deepEqual(english.outputs, german.outputs);
  assert.match(await text(en.page, '#out-contact_radius_mm'), /^\d+\.\d+ mm/);
  assert.deepEqual([...de.errors, ...en.errors], []);
  await de.context.close();
  await en.context.close();
});

test('without lang= the browser\'s languages choose; the choice is not put into the link', async () => {
  const context = await contextWith(['fr-CA', 'en']);
  const { page, errors } = await open(env, Q, { context });
  assert.equal(await page.$eval('html', e => e.lang), 'fr');
  assert.equal(await labelOf(page, 'E'), "Module d'Young E (MPa)");
  assert.match(await text(page, '#out-displacement_mm'), /^0,05806 mm/);
  assert.equal(new URL(await href(page)).searchParams.has('lang'), false);
  assert.deepEqual(await notices(page), []);
  assert.deepEqual(errors, []);
  await context.close();
});

test('an invalid navigator.language ("C") and lang=xx-??? both open the page in English; only the link gets a notice', async () => {
  const c = await contextWith(['C']);
  const byBrowser = await open(env, Q, { context: c });
  assert.equal(await byBrowser.page.$eval('html', e => e.lang), 'en');
  assert.equal(await labelOf(byBrowser.page, 'E'), "Young's modulus E (MPa)");
  assert.match(await text(byBrowser.page, '#out-displacement_mm'), /^0\.05806 mm/);
  assert.deepEqual(await notices(byBrowser.page), []);
  assert.deepEqual(byBrowser.errors, []);
  await c.close();

  const d = await contextWith(['de-DE']);
  const byLink = await open(env, `${Q}&lang=${encodeURIComponent('xx-???')}`, { context: d });
  assert.equal(await byLink.page.$eval('html', e => e.lang), 'en');
  assert.equal(await labelOf(byLink.page, 'E'), "Young's modulus E (MPa)");
  assert.deepEqual(await notices(byLink.page), [{ key: 'lang', text: 'lang = "xx-???" is not a language of this page (en, de, es, fr); it is shown in English' }]);
  assert.equal(new URL(await href(byLink.page)).searchParams.has('lang'), false, 'the invalid tag is not kept');
  // A valid tag of a language the page does not have: English too, with the notice.
  const other = await open(env, `${Q}&lang=pt-BR`, { context: d });
  assert.equal(await other.page.$eval('html', e => e.lang), 'en');
  assert.equal((await notices(other.page))[0]?.key, 'lang');
  assert.deepEqual([...byLink.errors, ...other.errors], []);
  await d.close();
});

test('the language menu reopens the page in the chosen language, with lang= in its link', async () => {
  const { page, errors, context } = await open(env, Q);
  await Promise.all([page.waitForNavigation(), page.selectOption('#lang-select', 'es')]);
  await page.waitForFunction(() => document.body.dataset.ready === '1');
  assert.equal(await page.$eval('html', e => e.lang), 'es');
  assert.equal(await labelOf(page, 'E'), 'Módulo de Young E (MPa)');
  assert.equal(await page.inputValue('#lang-select'), 'es');
  const link = new URL(await href(page));
  assert.equal(link.searchParams.get('lang'), 'es');
  assert.equal(link.searchParams.get('F'), '3.44');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the embed link builder offers the language: lang= only when one is chosen', async () => {
  const { page, errors, context } = await open(env, Q);
  await page.click('#embed-button');
  // The builder's module loads on this first press (www/share.js), then opens the dialog.
  await page.locator('#embed-dialog').waitFor({ state: 'visible' });
  assert.equal(new URL(await page.inputValue('#embed-link')).searchParams.has('lang'), false);
  await page.selectOption('#embed-lang', 'fr');
  await page.waitForFunction(() => document.getElementById('embed-link').value.includes('lang=fr'));
  assert.match(await page.inputValue('#embed-snippet'), /lang=fr/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('CSV in German: ";" between fields, decimal commas, and the header says so', async () => {
  const { page, errors, context } = await open(env, `${Q}&lang=de`);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-export="csv"]')]);
  const csv = await readFile(await download.path(), 'utf8');
  assert.match(csv, /\n# format;"separator=;";decimal=,\n/);
  const header = csv.split('\n').findIndex(l => l.startsWith('force_N'));
  assert.equal(csv.split('\n')[header], 'force_N;displacement_mm;contact_radius_mm;pde_contact_radius_mm;height_mm;hertz_displacement_mm');
  const row = csv.split('\n')[header + 2].split(';');
  assert.equal(row.length, 6);
  assert.match(row[1], /^\d+,\d+/);
  assert.deepEqual(errors, []);
  await context.close();
  // English: commas and dots, as before.
  const en = await open(env, Q);
  const [d2] = await Promise.all([en.page.waitForEvent('download'), en.page.click('[data-export="csv"]')]);
  assert.match(await readFile(await d2.path(), 'utf8'), /\n# format,"separator=,",decimal=\.\nforce_N|\n# format,"separator=,",decimal=\.\n/);
  await en.context.close();
});

test('lang=de in the breaking-force test: its readouts, captions, model line, batch panel, crush status and explanation are German', async () => {
  const { page, errors, context } = await open(env, '?lang=de&shape=cylinder&test=diametral&preset=mcc-typical&batch=3&explain=1');
  const label = key => page.$eval(`#out-${key}`, dd => dd.previousElementSibling.textContent);
  assert.equal(await label('breaking_force_n'), 'Bruchkraft F_b');
  assert.equal(await label('displacement_mm'), 'Plattenannäherung Δ');
  assert.equal(await text(page, '#out-broken'), 'intakt');
  assert.deepEqual(await page.$$eval('.charts figcaption', cs => cs.map(c => c.textContent)),
    ['Plattenannäherung über der Kraft', 'Kontakthalbbreite über der Kraft', 'Belasteter Durchmesser über der Kraft']);
  assert.match(await text(page, '#convention'), /^Diametrale Druckprüfung: Hertz'scher Linienkontakt/);
  assert.equal(await text(page, '#batch-title'), 'Bruchfestigkeitsprüfung einer Charge');
  assert.match(await text(page, '#batch-summary'), /^Bruchkraft \(n = 3\): Mittelwert \d+,\d+ N/);
  assert.equal(await text(page, '#play-status'), 'Bereit: belastet über den Durchmesser von 0 bis zur Maximalkraft.');
  assert.equal(await text(page, '[data-topic="breaking"] h3'), 'Die Prüfung der Bruchfestigkeit');
  // The explanation keeps its value spans: the breaking force in German figures.
  assert.match(await text(page, '[data-topic="breaking"] [data-x="fb"]'), /^\d+,\d+ N$/);
  // A row the test does not use says so in German (CSS text from the catalogue).
  const why = await page.$eval('label[for="param-fric"]', l => getComputedStyle(l, '::after').content);
  assert.match(why, /in dieser Prüfung nicht verwendet/);
  assert.deepEqual(errors, []);
  await context.close();
});

// The shell's ids (www/i18n/en.js and the static page's data-i18n); the core's tables' ids are
// checked the same way natively (tests/i18n.rs), and there every id of a language must be known.
test('no language lacks an id of the shell English has (its sentences, the static page), nor its {placeholders}', async () => {
  const { page, errors, context } = await open(env, Q);
  const english = await page.evaluate(async () => (await import('./www/i18n.js')).shellEnglish());
  const ids = Object.keys(english);
  assert.ok(ids.length > 120, `${ids.length} ids`);
  for (const id of ['ui.copy_link', 'explain.hertz.p1', 'notice.screen_unknown', 'ui.help_tab', 'ui.canvas_label', 'ui.reset_title']) {
    assert.ok(ids.includes(id), id);
  }
  for (const lang of LANGS) {
    // The page's catalogue and the explanation's prose (fetched when it opens).
    const file = async name => JSON.parse(await readFile(join(ROOT, 'www', 'i18n', `${name}.json`), 'utf8'));
    const texts = { ...await file(lang), ...await file(`${lang}.explain`) };
    const missing = ids.filter(id => typeof texts[id] !== 'string');
    assert.deepEqual(missing, [], `${lang} lacks ${missing.length} ids`);
    for (const id of ids) assert.deepEqual(placeholders(texts[id]), placeholders(english[id]), `${lang} ${id}`);
  }
  console.log(`shell catalogue: ${ids.length} ids in English; ${LANGS.join(', ')} complete`);
  assert.deepEqual(errors, []);
  await context.close();
});

// The explanation's words live apart from its structure (issue 35: a German session carries no
// English prose), so the two must fit: every marked element has its English, whose {1}, {2}, …
// are exactly the element's children, and every English text has its element.
test('the explanation\'s structure and its English fit: each marked element has a text naming each of its children once, each text an element; an English page shows it, a German one loads no English prose', async () => {
  const { page, errors, context } = await open(env, `${Q}&explain=1`);
  const misfits = await page.evaluate(async () => {
    const [{ EXPLAIN_BODY }, { EN_EXPLAIN }] = await Promise.all([import('./www/teach/explainbody.js'), import('./www/i18n/en-explain.js')]);
    const template = document.createElement('template');
    template.innerHTML = EXPLAIN_BODY;
    const out = [];
    const marked = [...template.content.querySelectorAll('[data-i18n]')];
    for (const e of marked) {
      const text = EN_EXPLAIN[e.dataset.i18n];
      if (typeof text !== 'string' || !text.trim()) { out.push(`${e.dataset.i18n}: no English`); continue; }
      const named = [...text.matchAll(/\{(\d+)\}/g)].map(m => Number(m[1])).sort((a, b) => a - b);
      const children = [...e.children].map((_, i) => i + 1);
      if (JSON.stringify(named) !== JSON.stringify(children)) out.push(`${e.dataset.i18n}: names {${named}} of ${children.length} children`);
      if ([...e.childNodes].some(c => c.nodeType === 3 && c.textContent.trim())) out.push(`${e.dataset.i18n}: words in the structure`);
    }
    const ids = new Set(marked.map(e => e.dataset.i18n));
    for (const id of Object.keys(EN_EXPLAIN)) if (!ids.has(id)) out.push(`${id}: no element`);
    return { out, count: marked.length };
  });
  assert.ok(misfits.count > 40, `${misfits.count} marked elements`);
  assert.deepEqual(misfits.out, []);
  await page.waitForFunction(() => document.getElementById('explain-body')?.dataset.loaded === '1');
  assert.equal(await text(page, '[data-topic="hertz"] h3'), 'Elastic contact (Hertz)');
  assert.match(await text(page, '[data-i18n="explain.hertz.p1"]'), /^Below the yield force the sphere deforms elastically: .* modulus E\* = E\/\(1 − γ²\):$/);
  assert.deepEqual(errors, []);
  await context.close();

  const german = await env.browser.newContext({ viewport: { width: 1280, height: 900 } });
  const requested = [];
  german.on('request', r => requested.push(new URL(r.url()).pathname));
  const de = await open(env, `${Q}&explain=1&lang=de`, { context: german });
  await de.page.waitForFunction(() => document.getElementById('explain-body')?.dataset.loaded === '1');
  assert.equal(await text(de.page, '[data-topic="hertz"] h3'), 'Elastischer Kontakt (Hertz)');
  assert.deepEqual(requested.filter(p => /en-explain/.test(p)), [], 'no English prose in a German session');
  assert.deepEqual(de.errors, []);
  await german.close();
});

for (const lang of ['en', ...LANGS]) {
  test(`axe-core finds no violations in ${lang} (explanation open, help open)`, async () => {
    const { page, errors, context } = await open(env, `${Q}&explain=1&lang=${lang}`);
    assert.equal(await page.$eval('html', e => e.lang), lang);
    await page.click('#help-button');
    const violations = await audit(page);
    assert.deepEqual(violations, [], JSON.stringify(violations, null, 2));
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test('lang=de: when the explanation\'s German prose fails to load, the explanation says so and reads in English; the page stays German', async () => {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 900 } });
  await context.route('**/www/i18n/de.explain.json', r => r.fulfill({ status: 404, body: 'gone' }));
  const { page, errors } = await open(env, '?lang=de&explain=1', { context });
  await page.waitForFunction(() => document.getElementById('explain-body')?.dataset.loaded === '1');
  assert.match(await text(page, '#explain-body > p.help'), /^Die Erklärung in dieser Sprache konnte nicht geladen werden \(HTTP 404\)/);
  assert.equal(await text(page, '[data-topic="hertz"] h3'), 'Elastic contact (Hertz)');
  assert.equal(await text(page, '#copy-link'), 'Link kopieren');
  assert.deepEqual(errors.filter(e => !/404|Failed to load resource/.test(e)), []);
  await context.close();
});
