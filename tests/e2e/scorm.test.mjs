// SCORM packages (issue 21) against a real runtime: scorm-again (npm) as the LMS's API on a host
// page, each unzipped package (1.2 and 2004, from ./build.sh package's tools/package.mjs) in an
// iframe. A scripted student answers right and wrong; the runtime then holds the score and status,
// one interaction per task and a suspend_data that resumes answers, score and the lab's state
// after a reload. The manifest is well formed, names a launchable SCO, and lists every file of the
// zip; a bad exercise writes no zip. Opened without an LMS, the player says so.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, writeFileSync, mkdirSync, existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import JSZip from 'jszip';
import { start, ROOT } from './harness.mjs';
import { packageExercise } from '../../tools/package.mjs';

let env, dir, zips;
before(async () => {
  env = await start();
  mkdirSync(join(ROOT, 'test-results'), { recursive: true });
  dir = mkdtempSync(join(ROOT, 'test-results', 'scorm-'));
  zips = await packageExercise(join(ROOT, 'www', 'exercises', 'kostrolith-yield.json'), dir);
});
after(async () => {
  await env?.stop();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

const RUNTIME = { '1.2': ['scorm12.min.js', 'Scorm12API', 'API'], '2004': ['scorm2004.min.js', 'Scorm2004API', 'API_1484_11'] };

/** Unzips `zip` under the test directory, with a host page that puts scorm-again's API on its
 * window (loaded with `saved`, a runtime's earlier cmi, to resume) and the package in an iframe. */
async function host(version, zip) {
  const z = await JSZip.loadAsync(await import('node:fs').then(fs => fs.readFileSync(zip)));
  const out = join(dir, version.replace('.', ''));
  for (const [name, f] of Object.entries(z.files)) {
    if (f.dir) continue;
    mkdirSync(join(out, name, '..'), { recursive: true });
    writeFileSync(join(out, name), await f.async('nodebuffer'));
  }
  const [file, cls, global] = RUNTIME[version];
  const rel = out.slice(ROOT.length + 1).split('\\').join('/');
  writeFileSync(join(out, 'host.html'), `<!doctype html><meta charset="utf-8"><title>LMS</title>
<script src="/node_modules/scorm-again/dist/${file}"></script>
<script>
  const Api = window.${cls}.default || window.${cls};
  // strict_errors: the runtime refuses what its data model does not allow (not only logs it).
  window.${global} = new Api({ autocommit: false, logLevel: 5, strict_errors: true });
  const saved = sessionStorage.getItem('cmi');
  if (saved) window.${global}.loadFromJSON(JSON.parse(saved));
  window.lms = window.${global};
  // Every call that writes, with the runtime's error code after it: the cross-check that no
  // value the player sends breaks the data model (issue 32, item 5), whatever the player says.
  window.lmsErrors = [];
  const api = window.${global};
  const lastError = api.LMSGetLastError ? 'LMSGetLastError' : 'GetLastError';
  for (const m of ['LMSInitialize', 'LMSSetValue', 'LMSCommit', 'LMSFinish', 'Initialize', 'SetValue', 'Commit', 'Terminate']) {
    if (typeof api[m] !== 'function') continue;
    const call = api[m].bind(api);
    api[m] = (...args) => {
      const r = call(...args);
      const code = String(api[lastError]());
      if (code !== '0') window.lmsErrors.push(m + '(' + args.map(a => JSON.stringify(a)).join(', ') + ') → error ' + code + ': ' + (api.GetErrorString ?? api.LMSGetErrorString).call(api, code));
      return r;
    };
  }
</script>
<iframe id="sco" src="scorm-launch.html" style="width:1200px;height:850px"></iframe>`);
  return `${env.base}${rel}/host.html`;
}

/** The package of `version` on its host page, in a new browser context: its url, the context,
 * a page and the page errors it collects. */
async function lmsSession(version) {
  const zip = zips.find(z => z.endsWith(version === '1.2' ? '.scorm12.zip' : '.scorm2004.zip'));
  const url = await host(version, zip);
  const ctx = await env.browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await ctx.newPage();
  const errors = [];
  page.on('pageerror', e => errors.push(String(e)));
  return { url, ctx, page, errors };
}

/** A runtime's saved cmi that resumes with `suspend_data` (1.2 and 2004 name entry apart). */
const resumeCmi = (suspend_data, version) => ({ suspend_data, ...(version === '1.2' ? { core: { entry: 'resume' } } : { entry: 'resume' }) });

const player = page => page.frame({ url: /exercise\.html/ });
const labFrame = page => page.frame({ url: /index\.html/ });

async function openHost(page, url) {
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById('sco').contentWindow?.document.body?.dataset.ready === '1', null, { timeout: 30000 });
  return player(page);
}

for (const version of ['1.2', '2004']) {
  test(`SCORM ${version}: score, status, interactions and suspend_data in scorm-again; resumed after reload`, async () => {
    const { url, ctx, page, errors } = await lmsSession(version);
    const p = await openHost(page, url);
    assert.equal(await p.$eval('#x-lms', e => e.dataset.lms), version);
    const lab = labFrame(page);
    await lab.waitForFunction(() => document.body.dataset.ready === '1');
    // Hidden from the page (its own state has it null); the host has it by the message API.
    const fy = await lab.evaluate(() => window.__tabletSimApp.hostValues().outputs.yield_force_n);
    // Wrong, then right on the answer; wrong on the choice; the reach task left unchecked.
    await p.fill('#task-0-input', String(fy * 2));
    await p.click('#task-0-check');
    await p.waitForFunction(() => document.getElementById('task-0').dataset.result === 'wrong');
    await p.fill('#task-0-input', String(fy));
    await p.click('#task-0-check');
    await p.waitForFunction(() => document.getElementById('task-0').dataset.result === 'right');
    await p.check('#task-2-option-2');
    await p.click('#task-2-check');
    await p.waitForFunction(() => document.getElementById('task-2').dataset.result === 'wrong');
    // The student moves the lab: its state is saved with the answers.
    await lab.evaluate(() => window.tabletSim.setParams({ F: 4.5 }));
    await p.click('#task-1-check');
    await p.waitForFunction(() => document.getElementById('task-1').dataset.result === 'wrong');
    // The record stands once the player's saves are done (issue 32: read before, under load the
    // status was still incomplete/unknown).
    await p.waitForFunction(() => document.body.dataset.saving === '0');
    const cmi = await page.evaluate(() => JSON.parse(JSON.stringify(window.lms.cmi)));
    const v12 = version === '1.2';
    const score = v12 ? cmi.core.score : cmi.score;
    // 1.2 in per cent (its scores are 0 … 100), 2004 in points.
    assert.equal(Number(score.raw), v12 ? 50 : 2);
    assert.equal(Number(score.max), v12 ? 100 : 4);
    assert.equal(Number(score.min), 0);
    if (!v12) assert.equal(Number(score.scaled), 0.5);
    // All three checked, 2 of 4 < 75 %: failed.
    if (v12) assert.equal(cmi.core.lesson_status, 'failed');
    else assert.deepEqual([cmi.completion_status, cmi.success_status], ['completed', 'failed']);
    const interactions = Object.values(cmi.interactions).filter(i => i && typeof i === 'object' && 'id' in i);
    assert.deepEqual(interactions.map(i => [i.id, i.type, i.result]), [
      ['yield', 'numeric', 'correct'], ['flatten', 'numeric', v12 ? 'wrong' : 'incorrect'], ['law', 'choice', v12 ? 'wrong' : 'incorrect']]);
    if (!v12) assert.deepEqual(interactions.map(i => i.learner_response), [String(fy), await lab.evaluate(() => String(window.tabletSim.getState().outputs.displacement_mm)), '2']);
    const sessionTime = v12 ? cmi.core.session_time : cmi.session_time;
    assert.match(String(sessionTime), v12 ? /^\d{2,4}:\d\d:\d\d(\.\d+)?$/ : /^PT/);
    const suspend = JSON.parse(cmi.suspend_data);
    assert.equal(suspend.params.F, 4.5);
    // Reload with the runtime's data: answers, feedback, score and the lab's force come back.
    await page.evaluate(c => sessionStorage.setItem('cmi', JSON.stringify(c)), resumeCmi(cmi.suspend_data, version));
    const q = await openHost(page, url);
    await q.waitForFunction(() => document.getElementById('task-0').dataset.result === 'right');
    assert.equal(await q.$eval('#task-2', e => e.dataset.result), 'wrong');
    assert.equal(await q.$eval('#task-0-input', e => e.value), String(fy));
    assert.equal(await q.$eval('#x-score', e => e.dataset.score), '2');
    const lab2 = labFrame(page);
    await lab2.waitForFunction(() => window.tabletSim?.getState?.().params.F === 4.5, null, { timeout: 15000 });
    // Leaving the page finishes the session; the runtime refused no write of either session.
    await q.waitForFunction(() => (document.body.dataset.saving ?? '0') === '0');
    await page.evaluate(() => document.getElementById('sco').contentWindow.dispatchEvent(new Event('pagehide')));
    assert.deepEqual(await page.evaluate(() => window.lmsErrors), [], 'the runtime refused no write (strict_errors)');
    assert.deepEqual(errors, []);
    await ctx.close();
  });
}

for (const version of ['1.2', '2004']) {
  test(`SCORM ${version}: a resumed record is graded again, its locked values are not applied, and what is saved holds no answer (issue 32)`, async () => {
    const { url, ctx, page, errors } = await lmsSession(version);
    const v12 = version === '1.2';
    // A record that says every task is right, with a wrong answer, a hidden E of 1000 and the
    // earlier format's right values (as the player before issue 32 saved it, or as forged).
    const forged = JSON.stringify({ v: 1, results: [true, true, true], responses: [99, 0.1, 0], correct: [99, 0.1, 1],
      feedback: ['Right.', 'Reached', 'Right.'], params: { E: 1000, F: 3.2 } });
    await page.goto(url);
    await page.evaluate(c => sessionStorage.setItem('cmi', JSON.stringify(c)), resumeCmi(forged, version));
    const p = await openHost(page, url);
    const lab = labFrame(page);
    await lab.waitForFunction(() => window.__tabletSimApp?.hostValues().params.F === 3.2, null, { timeout: 15000 });
    assert.equal(await lab.evaluate(() => window.__tabletSimApp.hostValues().params.E), 820, 'the exercise\'s E, not the record\'s');
    await p.waitForFunction(() => document.getElementById('task-0').dataset.result === 'wrong');
    assert.equal(await p.$eval('#task-2', e => e.dataset.result), 'wrong', 'option 0 is not Antonyuk');
    assert.equal(await p.$eval('#task-1', e => e.dataset.result), 'wrong', '3.2 N does not flatten it by 0.06 mm');
    const [s, passed, said] = await p.$eval('#x-score', e => [e.dataset.score, e.dataset.passed, e.textContent]);
    assert.deepEqual([s, passed], ['0', 'false'], said);
    // A check saves the student's answers and the lab's free values: no right value, no E.
    await p.check('#task-2-option-1');
    await p.click('#task-2-check');
    await p.waitForFunction(() => document.getElementById('task-2').dataset.result === 'right');
    await p.waitForFunction(() => document.body.dataset.saving === '0');
    const cmi = await page.evaluate(() => JSON.parse(JSON.stringify(window.lms.cmi)));
    const suspend = JSON.parse(cmi.suspend_data);
    assert.deepEqual(Object.keys(suspend).sort(), ['params', 'responses', 'tries', 'v'], await p.textContent('#x-lms'));
    for (const k of ['E', 'nu', 'sy', 'r', 'preset', 'shape']) assert.equal(k in suspend.params, false, `${k} saved`);
    assert.equal(suspend.params.F, 3.2);
    assert.deepEqual(errors, []);
    await ctx.close();
  });
}

test('a package plays its own exercise only: another file on the same site swapped into x= is refused (issue 32)', async () => {
  const url = await host('2004', zips.find(z => z.endsWith('.scorm2004.zip')));
  const base = url.replace(/host\.html$/, '');
  // Another activity's exercise on the same LMS origin (here: copied beside this one).
  const rel = new URL(base).pathname.slice(1);
  writeFileSync(join(ROOT, rel, 'www', 'exercises', 'other.json'), readFileSync(join(ROOT, 'www', 'exercises', 'mystery-tablet.json')));
  const ctx = await env.browser.newContext();
  const page = await ctx.newPage();
  await page.goto(`${base}www/exercise.html?x=exercises/other.json`);
  await page.waitForFunction(() => document.body.dataset.ready, null, { timeout: 30000 });
  assert.equal(await page.$eval('body', b => b.dataset.ready), 'refused');
  assert.match(await page.textContent('#x-message'), /plays its own exercise only/);
  // Its own still plays.
  await page.goto(`${base}www/exercise.html?x=exercises%2Fkostrolith-yield.json`);
  await page.waitForFunction(() => document.body.dataset.ready, null, { timeout: 30000 });
  assert.equal(await page.$eval('body', b => b.dataset.ready), '1');
  await ctx.close();
});

test('the manifests are well formed, name a launchable SCO and list every file of their zip', async () => {
  const ctx = await env.browser.newContext();
  const page = await ctx.newPage();
  for (const zip of zips) {
    const z = await JSZip.loadAsync(await import('node:fs').then(fs => fs.readFileSync(zip)));
    const xml = await z.file('imsmanifest.xml').async('string');
    const read = await page.evaluate(x => {
      const doc = new DOMParser().parseFromString(x, 'application/xml');
      if (doc.getElementsByTagName('parsererror').length) return { error: doc.documentElement.textContent };
      const res = [...doc.getElementsByTagName('resource')];
      const sco = res.find(r => (r.getAttribute('adlcp:scormtype') || r.getAttribute('adlcp:scormType')) === 'sco');
      const item = [...doc.getElementsByTagName('item')].find(i => i.getAttribute('identifierref') === sco?.getAttribute('identifier'));
      return { href: sco?.getAttribute('href'), item: !!item, files: [...doc.getElementsByTagName('file')].map(f => f.getAttribute('href')) };
    }, xml);
    assert.equal(read.error, undefined, `${zip}: ${read.error}`);
    assert.equal(read.href, 'scorm-launch.html');
    assert.ok(read.item, 'an item launches the SCO');
    const inZip = Object.values(z.files).filter(f => !f.dir).map(f => f.name);
    for (const f of read.files) assert.ok(inZip.includes(f), `${f} listed but not in ${zip}`);
    assert.ok(read.files.includes('www/exercises/kostrolith-yield.json') && read.files.includes('www/pkg/tablet_crushing_lab_bg.wasm'));
    assert.ok(!inZip.some(f => f.startsWith('www/exercises/') && !f.endsWith('kostrolith-yield.json')), 'only its own exercise');
  }
  await ctx.close();
});

test('a bad exercise file: its mistakes by field, and no zip', async () => {
  const out = join(dir, 'bad');
  await assert.rejects(packageExercise(join(ROOT, 'tests', 'data', 'exercise-bad.json'), out),
    /tasks\[0\]\.answer\.tolerance: expected a number or "N%", not negative \(-1\)/);
  assert.equal(existsSync(out) ? readdirSync(out).length : 0, 0);
});

test('opened without an LMS, the player says the score is not being recorded', async () => {
  const ctx = await env.browser.newContext();
  const page = await ctx.newPage();
  await page.goto(`${env.base}www/exercise.html?x=exercises/batch-spec.json`);
  await page.waitForFunction(() => document.body.dataset.ready === '1', null, { timeout: 30000 });
  assert.equal(await page.$eval('#x-lms', e => [e.dataset.lms, e.textContent].join('|')), 'none|Not opened from a learning management system: your score is not being recorded.');
  await ctx.close();
});
