// tools/package.mjs (issue 32, item 6): packages named from any file name, a launch page that
// runs, a player bound to its own exercise, the pass mark in both manifests. Needs the built
// exercise module (./build.sh), as `./build.sh test` has it before these tests.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync, readFileSync, rmSync, copyFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import JSZip from 'jszip';
import { POLICY, META } from '../../tools/csp.mjs';
import { packageExercise, packageName } from '../../tools/package.mjs';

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
