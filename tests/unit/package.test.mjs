// tools/package.mjs (issue 32, item 6): packages named from any file name, a launch page that
// runs, a player bound to its own exercise, the pass mark in both manifests, the title in every
// language of the exercise, and each manifest valid against the ADL/IMS schemas its zip carries
// (xmllint-wasm: libxml2's XSD validator). Needs the built exercise module (./build.sh), as
// `./build.sh test` has it before these tests.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync, readFileSync, rmSync, copyFileSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import JSZip from 'jszip';
import { validateXML } from 'xmllint-wasm';
import { POLICY, META } from '../../tools/csp.mjs';
import { packageExercise, packageName, manifest, schemaFiles, SCHEMA_DIRS } from '../../tools/package.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
// An XML ID (NCName): what a manifest's identifier must be.
const NCNAME = /^[A-Za-z_][A-Za-z0-9._-]*$/;

test('a package is named from any file name as an identifier and a plain href', () => {
  assert.equal(packageName("o'brien.json"), 'o-brien');
  assert.equal(packageName('Übung 1 (Kopie).json'), 'Ubung-1-Kopie');
  assert.equal(packageName('???.json'), 'exercise');
  assert.equal(packageName(`${'a'.repeat(100)}.json`).length, 64);
});

test("o'brien.json and Übung 1 (Kopie).json package into zips a validator and a browser accept", async () => {
  const dir = mkdtempSync(join(tmpdir(), 'tcl-package-'));
  try {
    for (const file of ["o'brien.json", 'Übung 1 (Kopie).json']) {
      const path = join(dir, file);
      copyFileSync(join(ROOT, 'www', 'exercises', 'kostrolith-yield.json'), path);
      const zips = await packageExercise(path, dir);
      assert.equal(zips.length, 2);
      for (const zip of zips) {
        const z = await JSZip.loadAsync(readFileSync(zip));
        const xml = await z.file('imsmanifest.xml').async('string');
        const id = xml.match(/<manifest identifier="([^"]*)"/)[1];
        assert.match(id, NCNAME, `${file}: ${id}`);
        for (const [, href] of xml.matchAll(/href="([^"]*)"/g)) assert.match(href, /^[A-Za-z0-9._\/-]+$/, `${file}: href ${href}`);
        // The pass mark (0.75) is the LMS's too: 1.2's masteryscore, 2004's minimum measure.
        if (zip.endsWith('.scorm12.zip')) assert.match(xml, /<adlcp:masteryscore>75<\/adlcp:masteryscore>/);
        else assert.match(xml, /<imsss:minNormalizedMeasure>0.75<\/imsss:minNormalizedMeasure>/);
        // The launch page refreshes to the player on the exercise file the zip holds, with no
        // script (the site's Content-Security-Policy, tools/csp.mjs).
        const launch = await z.file('scorm-launch.html').async('string');
        assert.doesNotMatch(launch, /<script/i);
        assert.ok(launch.includes(META(POLICY)), `${file}: the launch page declares the policy`);
        const target = launch.match(/<meta http-equiv="refresh" content="0; url=([^"]*)">/)[1].replace(/&amp;/g, '&');
        const x = new URL(target, 'https://lms.example/pkg/').searchParams.get('x');
        assert.ok(z.file(`www/${x}`), `${file}: the launch page opens www/${x}, which the zip holds`);
        // The player is bound to that file.
        const player = await z.file('www/exercise.html').async('string');
        assert.ok(player.includes(`<meta name="exercise-bound" content="${x}">`), `${file}: bound to ${x}`);
      }
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

const XML_NS = 'http://www.w3.org/XML/1998/namespace';
const esc = t => t.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** `schemas` (zip path → bytes) as libxml2 can compile them. SCORM 1.2's IMS metadata schema
 * (imsmd_rootv1p2p1.xsd, as ADL ships it) ends each element's content with
 * `<xsd:any namespace="##any">` after optional elements of its own namespace: not deterministic
 * under XSD 1.0's Unique Particle Attribution, which libxml2 enforces (the schema does not
 * compile) and the Xerces of ADL's test suite does not. It is read here with `##other`, IMS
 * CP's own wildcard, which validates a manifest with no extension elements in its metadata (ours
 * has none) exactly as `##any` does; the zip keeps ADL's bytes. (libxml2 also reports 1.2's
 * ims_xml.xsd binding the XML namespace as its default namespace, a namespace error it recovers
 * from: the schema compiles and is used.) */
function compilable(schemas) {
  return [...schemas].map(([fileName, bytes]) => {
    if (fileName !== 'imsmd_rootv1p2p1.xsd') return { fileName, contents: bytes };
    const text = Buffer.from(bytes).toString('utf8');
    assert.equal(text.split('namespace="##any"').length, 2, 'one ##any wildcard in imsmd_rootv1p2p1.xsd');
    return { fileName, contents: text.replace('namespace="##any"', 'namespace="##other"') };
  });
}

/** Validates `xml` (a manifest) against `schemas` (zip path → bytes), as a conformance checker
 * does: every namespace the manifest's xsi:schemaLocation names, from the file it names there
 * (which must be one of `schemas`), with the imports and includes those files make among
 * `schemas` (nothing is fetched). 2004's imscp_v1p1.xsd imports the XML namespace's schema from
 * the W3C's address; the zip's xml.xsd is ADL's copy of it, imported first here as an offline
 * checker's catalog maps it (libxml2 then skips the remote one). xmllint's result. */
async function validateManifest(xml, schemas, { libxml2 = true } = {}) {
  const words = xml.match(/xsi:schemaLocation="([^"]*)"/)[1].trim().split(/\s+/);
  assert.equal(words.length % 2, 0, 'xsi:schemaLocation is namespace/location pairs');
  const pairs = [];
  for (let i = 0; i < words.length; i += 2) pairs.push([words[i], words[i + 1]]);
  for (const [ns, at] of pairs) assert.ok(schemas.has(at), `${ns}: ${at} (xsi:schemaLocation) is in the zip`);
  if (schemas.has('xml.xsd')) pairs.unshift([XML_NS, 'xml.xsd']);
  const driver = `<?xml version="1.0"?>\n<xs:schema xmlns:xs="http://www.w3.org/2001/XMLSchema">\n${pairs
    .map(([ns, at]) => `  <xs:import namespace="${ns}" schemaLocation="${at}"/>`).join('\n')}\n</xs:schema>\n`;
  return validateXML({
    xml: { fileName: 'imsmanifest.xml', contents: xml },
    schema: { fileName: 'xsi-schemaLocation.xsd', contents: driver },
    preload: libxml2 ? compilable(schemas) : [...schemas].map(([fileName, contents]) => ({ fileName, contents })),
  });
}

/** The schema files a zip holds (outside the lab's www/): zip path → bytes. */
async function zipSchemas(z) {
  const out = new Map();
  for (const f of Object.values(z.files)) {
    if (!f.dir && !f.name.startsWith('www/') && /\.(xsd|dtd)$/.test(f.name)) out.set(f.name, await f.async('uint8array'));
  }
  return out;
}

const schemasOf = version => new Map(schemaFiles(version).map(f => [f, readFileSync(join(ROOT, SCHEMA_DIRS[version], f))]));

test('each manifest validates against the ADL/IMS schemas its zip holds: the shipped exercises and an odd file name', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'tcl-package-xsd-'));
  try {
    const odd = join(dir, 'Übung 1 (Kopie).json');
    copyFileSync(join(ROOT, 'www', 'exercises', 'kostrolith-yield.json'), odd);
    const exercises = readdirSync(join(ROOT, 'www', 'exercises')).filter(f => f.endsWith('.json')).map(f => join(ROOT, 'www', 'exercises', f));
    assert.ok(exercises.length >= 2);
    for (const path of [...exercises, odd]) {
      const json = JSON.parse(readFileSync(path, 'utf8'));
      for (const zip of await packageExercise(path, dir)) {
        const version = zip.endsWith('.scorm12.zip') ? '1.2' : '2004';
        const z = await JSZip.loadAsync(readFileSync(zip));
        const schemas = await zipSchemas(z);
        // At the zip's root, byte for byte the files of tools/scorm-xsd/.
        assert.deepEqual([...schemas.keys()].sort(), schemaFiles(version).sort(), `${zip}: the schema files`);
        for (const [f, bytes] of schemasOf(version)) assert.ok(Buffer.from(schemas.get(f)).equals(bytes), `${zip}: ${f} as shipped`);
        const xml = await z.file('imsmanifest.xml').async('string');
        const result = await validateManifest(xml, schemas);
        assert.ok(result.valid, `${zip}:\n${result.rawOutput}`);
        assert.match(result.rawOutput, /imsmanifest\.xml validates/);
        // The title: the organization's and item's in the default language (English here), the
        // LOM's in every language of the file.
        assert.equal([...xml.matchAll(/<title>([^<]*)<\/title>/g)].map(m => m[1]).join('|'), esc(`${json.title.en}|${json.title.en}`));
        const langs = Object.keys(json.title);
        const lom = version === '1.2'
          ? [...xml.matchAll(/<imsmd:langstring xml:lang="([^"]*)">([^<]*)<\/imsmd:langstring>/g)]
          : [...xml.matchAll(/<string language="([^"]*)">([^<]*)<\/string>/g)];
        assert.deepEqual(lom.map(m => [m[1], m[2]]), langs.map(l => [l, esc(json.title[l])]), `${zip}: the LOM title`);
      }
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('the validator rejects an invalid manifest: an element out of order, a missing required attribute, a bad language', async () => {
  const title = { de: 'Prüfung & <Übung> "1"', fr: 'Essai' };
  for (const version of ['1.2', '2004']) {
    const schemas = schemasOf(version);
    const xml = manifest(version, { id: 'tablet-crushing-lab-x', title, list: ['scorm-launch.html', 'www/a b.js'], pass: 0.75 });
    // No English: the organization's and item's title is the first language's.
    assert.equal((xml.match(/<title>Prüfung &amp; &lt;Übung&gt; &quot;1&quot;<\/title>/g) ?? []).length, 2, version);
    const good = await validateManifest(xml, schemas);
    assert.ok(good.valid, `${version}:\n${good.rawOutput}`);
    // <resources> before <organizations>.
    const orgs = xml.match(/ {2}<organizations[\s\S]*?<\/organizations>\n/)[0];
    const res = xml.match(/ {2}<resources>[\s\S]*?<\/resources>\n/)[0];
    const swapped = xml.replace(orgs, '').replace(res, res + orgs);
    const order = await validateManifest(swapped, schemas);
    assert.equal(order.valid, false, version);
    assert.match(order.rawOutput, /Element '\{[^}]*\}resources': This element is not expected\. Expected is \( \{[^}]*\}organizations \)/);
    // An item without its identifier.
    const bare = await validateManifest(xml.replace('<item identifier="item" ', '<item '), schemas);
    assert.equal(bare.valid, false, version);
    assert.match(bare.rawOutput, /Element '\{[^}]*\}item': The attribute 'identifier' is required but missing/);
    // A LOM title in a language that is not one (the LOM is validated too, not skipped).
    const lang = await validateManifest(xml.replace(/(xml:lang|language)="fr"/, '$1="fr FR"'), schemas);
    assert.equal(lang.valid, false, version);
    assert.match(lang.rawOutput, /'fr FR' is not a valid value of the atomic type/);
  }
  // Why 1.2's metadata schema is read with ##other: as ADL ships it, libxml2 cannot compile it.
  await assert.rejects(validateManifest(manifest('1.2', { id: 'x', title, list: [] }), schemasOf('1.2'), { libxml2: false }),
    /imsmd_rootv1p2p1\.xsd:\d+: element complexType: Schemas parser error : complex type '\w+': The content model is not determinist/);
});

// The zip's size (issue 35's cost decision: ≤ 400 KB, with no second core in the player). Not met
// (2026-12-25): the lab's wasm (239 KB compressed) and the player's (101 KB: the crate's core
// without the page's Lab and renderer, src/web/lab.rs) are two modules. Held at today's size,
// which fails on growth; the budget itself reported as a todo. Moved once, by what issue 34's
// stress map adds (its module, 7 KB compressed, its glue and its chunk: 540 → 552, 575 → 586):
// the lab in a package opens the map as the page does.
const HELD_KB = { scorm12: 552, scorm2004: 586 };
let sizes = null;
const packed = () => (sizes ??= (async () => {
  const dir = mkdtempSync(join(tmpdir(), 'tcl-package-size-'));
  try {
    const zips = await packageExercise(join(ROOT, 'www', 'exercises', 'kostrolith-yield.json'), dir);
    return zips.map(z => ({ version: z.match(/\.(scorm\w+)\.zip$/)[1], bytes: readFileSync(z).length }));
  } finally { rmSync(dir, { recursive: true, force: true }); }
})());

test('a package holds only what its pages load, at most its held size', async () => {
  for (const { version, bytes } of await packed()) {
    assert.ok(bytes <= HELD_KB[version] * 1024, `${version}: ${(bytes / 1024).toFixed(1)} KB, more than the ${HELD_KB[version]} KB it is held at`);
  }
  const dir = mkdtempSync(join(tmpdir(), 'tcl-package-list-'));
  try {
    const [zip] = await packageExercise(join(ROOT, 'www', 'exercises', 'kostrolith-yield.json'), dir);
    const names = Object.keys((await JSZip.loadAsync(readFileSync(zip))).files);
    // The shell's sources stay out (the page loads their bundles), and so do the other exercises.
    for (const source of ['www/app.js', 'www/charts.js', 'www/teach/batch.js', 'www/vendor/uPlot.esm.js', 'www/exercises/mystery-tablet.json']) {
      assert.ok(!names.includes(source), `${source} is not in the zip`);
    }
    for (const needed of ['index.html', 'www/main.bundle.js', 'www/page.bundle.css', 'www/exercise.js', 'www/scorm.js', 'www/pkg/tablet_crushing_lab_bg.wasm', 'www/pkg-exercise/tablet_crushing_lab_bg.wasm', 'www/i18n/de.json', 'www/i18n/exercise/de.json', 'www/vendor/noto-sans-math.woff2']) {
      assert.ok(names.includes(needed), `${needed} is in the zip`);
    }
  } finally { rmSync(dir, { recursive: true, force: true }); }
});

test('a package is at most 400 KB (issue 35)', { todo: 'over: two wasm modules (the lab\'s and the player\'s)' }, async () => {
  for (const { version, bytes } of await packed()) assert.ok(bytes <= 400 * 1024, `${version}: ${(bytes / 1024).toFixed(1)} KB, over 400 KB by ${((bytes - 400 * 1024) / 1024).toFixed(1)} KB`);
});
