// ./build.sh package FILE.json … (and ./build.sh dist, for every www/exercises/*.json): SCORM
// packages of an exercise (issue 21), dist/<name>.scorm12.zip and dist/<name>.scorm2004.zip.
// Each zip holds imsmanifest.xml, a launch page, the player (www/exercise.* and the modules it
// imports), the exercise and the lab (index.html and what it loads: packageFiles): static files, no
// server, and at its root the ADL/IMS schema files (XSD) the manifest names in xsi:schemaLocation
// (tools/scorm-xsd/, README.txt there says where they come from). The exercise is checked first by
// the Rust rule (checkExercise of the built wasm): a bad file prints its mistakes, each naming its
// field, exits 1 and writes no zip.
// Tests: tests/unit/package.test.mjs (names, the manifests validated against those schemas),
// tests/e2e/scorm.test.mjs (the packages against scorm-again).

import { readFileSync, readdirSync, statSync, mkdirSync, writeFileSync, existsSync } from 'node:fs';
import { join, relative, basename, dirname, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import JSZip from 'jszip';
import { build } from 'esbuild';
import { POLICY, META } from './csp.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');

/** Every file under `dir` (relative to ROOT, with '/'), skipping `skip(relPath)`. */
function files(dir, skip) {
  const out = [];
  for (const name of readdirSync(join(ROOT, dir))) {
    const rel = `${dir}/${name}`;
    if (skip(rel)) continue;
    if (statSync(join(ROOT, rel)).isDirectory()) out.push(...files(rel, skip));
    else out.push(rel);
  }
  return out;
}

/** What a package leaves out of the wasm folders: wasm-bindgen's TypeScript and package files. */
const SKIP = rel => /^www\/pkg(-exercise|-stress)?\/(.*\.d\.ts|package\.json|\.gitignore|README.*)$/.test(rel);

const esc = s => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** The package's name from an exercise file's name: ASCII letters, digits, '-' and '_' (accents
 * dropped, anything else a '-'), so that it is an XML ID in the manifest, a plain href and a file
 * name in any zip tool (issue 32: "o'brien.json" broke the launch page's script, "Übung 1
 * (Kopie).json" gave an invalid identifier). Pure. */
export function packageName(fileName) {
  const ascii = fileName.replace(/\.json$/i, '').normalize('NFKD').replace(/[\u0300-\u036f]/g, '');
  const slug = ascii.replace(/[^A-Za-z0-9_-]+/g, '-').replace(/^-+|-+$/g, '').slice(0, 64);
  return slug || 'exercise';
}

/** The schema files of each version's manifest, as ADL ships them with a package: the folder
 * under tools/scorm-xsd/ whose files (subfolders kept: 2004's LOM has common/, extend/, unique/,
 * vocab/) go to the zip's root, where xsi:schemaLocation points. */
export const SCHEMA_DIRS = { '1.2': 'tools/scorm-xsd/scorm12', '2004': 'tools/scorm-xsd/scorm2004' };

/** The schema files of `version`'s manifest: their paths in the zip (relative to its root). */
export function schemaFiles(version) {
  const dir = SCHEMA_DIRS[version];
  return files(dir, () => false).map(f => f.slice(dir.length + 1));
}

/** The exercise's title in each language it gives, `{ lang: text }` (a plain string is English,
 * as the player reads it). Pure. */
export const titles = json => (typeof json.title === 'string' ? { en: json.title } : { ...json.title });

/** The title the LMS lists: English, else the first language given (the player's default, Rust's
 * Text::get). Pure. */
export const defaultTitle = t => (typeof t === 'string' ? t : t.en ?? Object.values(t)[0] ?? '');

/** imsmanifest.xml of SCORM 1.2 or 2004 (4th edition): one organization, one SCO (the launch
 * page), every file of the package listed in its resource; the title (a string or
 * `{ lang: text }`) in its default language as the organization's and item's, and in every
 * language (with the list of those languages) as the package's LOM metadata (1.2: IMS metadata
 * 1.2.1's langstrings with xml:lang; 2004: IEEE LOM's strings with language), valid against the
 * schemas in tools/scorm-xsd/. Pure. */
export function manifest(version, { id, title, list, pass = 1 }) {
  const fileTags = list.map(f => `      <file href="${esc(f)}"/>`).join('\n');
  const all = titles({ title });
  const langs = Object.keys(all);
  const shown = esc(defaultTitle(all));
  if (version === '1.2') {
    const strings = langs.map(l => `          <imsmd:langstring xml:lang="${esc(l)}">${esc(all[l])}</imsmd:langstring>`).join('\n');
    const languages = langs.map(l => `        <imsmd:language>${esc(l)}</imsmd:language>`).join('\n');
    return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${esc(id)}" version="1"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:imsmd="http://www.imsglobal.org/xsd/imsmd_rootv1p2p1"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.imsglobal.org/xsd/imsmd_rootv1p2p1 imsmd_rootv1p2p1.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
    <imsmd:lom>
      <imsmd:general>
        <imsmd:title>
${strings}
        </imsmd:title>
${languages}
      </imsmd:general>
    </imsmd:lom>
  </metadata>
  <organizations default="org">
    <organization identifier="org">
      <title>${shown}</title>
      <item identifier="item" identifierref="sco" isvisible="true">
        <title>${shown}</title>
        <adlcp:masteryscore>${Math.round(pass * 100)}</adlcp:masteryscore>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="sco" type="webcontent" adlcp:scormtype="sco" href="scorm-launch.html">
${fileTags}
    </resource>
  </resources>
</manifest>
`;
  }
  const strings = langs.map(l => `          <string language="${esc(l)}">${esc(all[l])}</string>`).join('\n');
  const languages = langs.map(l => `        <language>${esc(l)}</language>`).join('\n');
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${esc(id)}" version="1"
  xmlns="http://www.imsglobal.org/xsd/imscp_v1p1"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_v1p3"
  xmlns:adlseq="http://www.adlnet.org/xsd/adlseq_v1p3"
  xmlns:adlnav="http://www.adlnet.org/xsd/adlnav_v1p3"
  xmlns:imsss="http://www.imsglobal.org/xsd/imsss"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsglobal.org/xsd/imscp_v1p1 imscp_v1p1.xsd http://www.adlnet.org/xsd/adlcp_v1p3 adlcp_v1p3.xsd http://www.adlnet.org/xsd/adlseq_v1p3 adlseq_v1p3.xsd http://www.adlnet.org/xsd/adlnav_v1p3 adlnav_v1p3.xsd http://www.imsglobal.org/xsd/imsss imsss_v1p0.xsd http://ltsc.ieee.org/xsd/LOM lom.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>2004 4th Edition</schemaversion>
    <lom xmlns="http://ltsc.ieee.org/xsd/LOM">
      <general>
        <title>
${strings}
        </title>
${languages}
      </general>
    </lom>
  </metadata>
  <organizations default="org">
    <organization identifier="org">
      <title>${shown}</title>
      <item identifier="item" identifierref="sco" isvisible="true">
        <title>${shown}</title>
        <imsss:sequencing>
          <imsss:objectives>
            <imsss:primaryObjective objectiveID="pass" satisfiedByMeasure="true">
              <imsss:minNormalizedMeasure>${pass}</imsss:minNormalizedMeasure>
            </imsss:primaryObjective>
          </imsss:objectives>
        </imsss:sequencing>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="sco" type="webcontent" adlcp:scormType="sco" href="scorm-launch.html">
${fileTags}
    </resource>
  </resources>
</manifest>
`;
}

/** The launch page: opens the player on the exercise in the same window (the LMS API search
 * goes from the player's window, whose parents stay the LMS's). A refresh, not a script: the
 * page declares the site's Content-Security-Policy (tools/csp.mjs), and a refresh navigates
 * replacing this page in the history, as location.replace did. */
export const launchPage = name => {
  const href = `www/exercise.html?x=${encodeURIComponent(`exercises/${name}.json`)}`;
  return `<!doctype html>
<html lang="en"><head><meta charset="utf-8">
${META(POLICY)}
<meta http-equiv="refresh" content="0; url=${esc(href)}">
<title>Exercise</title>
</head><body><p><a href="${esc(href)}">Open the exercise</a></p></body></html>
`;
};

/** The player as a package ships it: bound to its own exercise (a meta the player reads), so
 * that another exercise's file on the same LMS, swapped into x=, is refused rather than recorded
 * into this activity (issue 32). Pure. */
export const boundPlayer = (html, name) => {
  const meta = `<meta name="exercise-bound" content="${esc(`exercises/${name}.json`)}">`;
  if (!html.includes('<meta name="exercise-origins"')) throw new Error('www/exercise.html: no exercise-origins meta to bind beside');
  return html.replace('<meta name="exercise-origins"', `${meta}\n<meta name="exercise-origins"`);
};

/** Checks `text` with the Rust rule (the built wasm): its mistakes, [] for a good file. */
async function mistakes(text) {
  const pkg = join(ROOT, 'www', 'pkg-exercise');
  const { default: init, checkExercise } = await import(join(pkg, 'tablet_crushing_lab.js'));
  await init({ module_or_path: readFileSync(join(pkg, 'tablet_crushing_lab_bg.wasm')) });
  return checkExercise(text).errors;
}

/** What a package's pages load, derived, not listed (a zip of the whole www/ carried every
 * source module beside the bundles the page loads instead): the lab as index.html loads it (the
 * files it names, the shell's bundles, the wasm and its glue (and the stress map's), the catalogues and explanation
 * prose, the math font), and the player: its page's files, the modules www/exercise.js imports
 * (esbuild's metafile: its dynamic import of the SCORM adapter too), its wasm and catalogues. */
export async function packageFiles(root = ROOT) {
  const local = u => u && !/^[a-z]+:|^\/\/|^#/i.test(u);
  const named = (page, dir) => [...readFileSync(join(root, page), 'utf8').replace(/<!--[\s\S]*?-->/g, '')
    .matchAll(/<(?:script|link)\b[^>]*?\b(?:src|href)="([^"]+)"/g)].map(m => m[1].split(/[?#]/)[0]).filter(local)
    .map(u => (dir ? `${dir}/${u}` : u).replace(/^\.\//, ''));
  const graph = await build({
    entryPoints: ['exercise.js'], bundle: true, write: false, metafile: true, format: 'esm', logLevel: 'silent',
    absWorkingDir: join(root, 'www'), outdir: 'out', splitting: true, external: ['./pkg-exercise/*'],
  });
  const dir = (d, keep) => readdirSync(join(root, d)).filter(f => keep(f) && statSync(join(root, d, f)).isFile()).map(f => `${d}/${f}`);
  const wasm = d => dir(d, f => !SKIP(`${d}/${f}`));
  return [...new Set([
    'index.html', ...named('index.html', ''),
    ...dir('www', f => /\.bundle\.(?:js|css)$/.test(f)),
    ...wasm('www/pkg'),
    // The stress map's wasm (www/stressfield.js, whose chunk has its glue: the lab loads it when
    // the map opens).
    ...dir('www/pkg-stress', f => f.endsWith('.wasm')),
    ...dir('www/i18n', f => f.endsWith('.json')),
    'www/vendor/noto-sans-math.woff2',
    'www/exercise.html', ...named('www/exercise.html', 'www'),
    ...Object.keys(graph.metafile.inputs).map(i => `www/${i}`),
    ...wasm('www/pkg-exercise'),
    ...dir('www/i18n/exercise', f => f.endsWith('.json')),
  ])].sort();
}

/** The package budget (issue 35's cost decision, issue 32): each zip at most 400 KB. */
export const PACKAGE_BUDGET = 400 * 1024;

/** Writes the two packages of the exercise file `path`; returns their paths, or throws with
 * the file's mistakes (writing nothing). */
export async function packageExercise(path, outDir = join(ROOT, 'dist')) {
  let text;
  try {
    text = readFileSync(path, 'utf8');
  } catch (e) {
    throw new Error(`${path}: ${e.message}`);
  }
  const errors = await mistakes(text);
  if (errors.length) throw new Error(`${path}:\n  ${errors.join('\n  ')}`);
  const name = packageName(basename(path));
  const json = JSON.parse(text);
  const title = titles(json);
  const lab = await packageFiles();
  const list = ['scorm-launch.html', ...lab, `www/exercises/${name}.json`];
  mkdirSync(outDir, { recursive: true });
  const written = [];
  for (const [version, suffix] of [['1.2', 'scorm12'], ['2004', 'scorm2004']]) {
    const zip = new JSZip();
    zip.file('imsmanifest.xml', manifest(version, { id: `tablet-crushing-lab-${name}`, title, list, pass: json.pass ?? 1 }));
    zip.file('scorm-launch.html', launchPage(name));
    for (const f of schemaFiles(version)) zip.file(f, readFileSync(join(ROOT, SCHEMA_DIRS[version], ...f.split('/'))));
    for (const f of lab) {
      const bytes = readFileSync(join(ROOT, f.split('/').join(sep)));
      zip.file(f, f === 'www/exercise.html' ? boundPlayer(bytes.toString('utf8'), name) : bytes);
    }
    zip.file(`www/exercises/${name}.json`, text);
    const out = join(outDir, `${name}.${suffix}.zip`);
    writeFileSync(out, await zip.generateAsync({ type: 'nodebuffer', compression: 'DEFLATE' }));
    written.push(out);
  }
  return written;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const paths = process.argv.slice(2);
  if (!paths.length) {
    console.error('usage: ./build.sh package FILE.json …');
    process.exit(2);
  }
  if (!existsSync(join(ROOT, 'www', 'pkg-exercise', 'tablet_crushing_lab_bg.wasm'))) {
    console.error('the wasm is not built: run ./build.sh first');
    process.exit(2);
  }
  let failed = false;
  for (const p of paths) {
    try {
      for (const out of await packageExercise(p)) {
        const size = statSync(out).size;
        console.log(`${relative(process.cwd(), out)}: ${(size / 1024).toFixed(1)} KB (budget ${PACKAGE_BUDGET / 1024} KB${size > PACKAGE_BUDGET ? `: over by ${((size - PACKAGE_BUDGET) / 1024).toFixed(1)} KB` : ''})`);
      }
    } catch (e) {
      console.error(e.message);
      failed = true;
    }
  }
  process.exit(failed ? 1 : 0);
}
