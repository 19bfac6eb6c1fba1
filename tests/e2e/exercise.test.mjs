// The exercise player (issue 21): www/exercise.html?x=<file> beside the embedded lab. A scripted
// student answers right and wrong (answer, reach live, choose) and the running score follows;
// every field is labelled by its prompt; a markup-laden file shows its markup as text and runs
// nothing; a file from another origin is refused with a message, and a bad file lists its
// mistakes by field.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start } from './harness.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.stop(); });

async function player(query) {
  const ctx = await env.browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await ctx.newPage();
  const errors = [];
  page.on('pageerror', e => errors.push(String(e)));
  page.on('console', m => { if (m.type() === 'error' && !/404|ERR_/.test(m.text())) errors.push(m.text()); });
  await page.goto(`${env.base}www/exercise.html${query}`);
  await page.waitForFunction(() => document.body.dataset.ready, null, { timeout: 30000 });
  return { page, errors, ctx };
}
test('the player speaks the page\'s languages: its own sentences from its catalogue (German, French)', async () => {
  const { page, errors, ctx } = await player('?x=exercises/kostrolith-yield.json&lang=de');
  assert.equal(await page.textContent('#x-title'), 'Eine Kostrolith-Kugel zerdrücken');
  assert.equal(await page.textContent('#task-0-check'), 'Prüfen');
  assert.equal(await page.textContent('#x-score'), 'Punkte: 0 von 4 (75 % zum Bestehen).');
  assert.match(await page.textContent('#x-lms'), /^Nicht aus einer Lernplattform geöffnet/);
  await page.fill('#task-0-input', 'abc');
  await page.click('#task-0-check');
  assert.equal(await page.textContent('#task-0-feedback'), '„abc“ ist keine Zahl.');
  // A refusal names the control as the German lab labels it.
  await lab(page).waitForFunction(() => document.body.dataset.ready === '1');
  await hostSets(page, { E: 1000 });
  await page.fill('#task-0-input', '1');
  await page.click('#task-0-check');
  await page.waitForFunction(() => document.getElementById('task-0').dataset.result === 'refused');
  assert.match(await page.textContent('#task-0-feedback'), /^Nicht bewertet: Elastizitätsmodul E im Labor/);
  const fr = await player('?x=exercises/kostrolith-yield.json&lang=fr');
  assert.equal(await fr.page.textContent('#task-0-check'), 'Vérifier');
  assert.deepEqual([...errors, ...fr.errors], []);
  await ctx.close();
  await fr.ctx.close();
});

const score = page => page.$eval('#x-score', e => [Number(e.dataset.score), e.dataset.passed === 'true', e.textContent]);
const lab = page => page.frame({ url: /index\.html/ });

test('a student answers right and wrong: feedback and a running score; the yield readouts are hidden in the lab', async () => {
  const { page, errors, ctx } = await player('?x=exercises/kostrolith-yield.json');
  assert.equal(await page.$eval('body', b => b.dataset.ready), '1');
  assert.equal(await page.textContent('#x-title'), 'Crushing a Kostrolith sphere');
  assert.deepEqual(await score(page), [0, false, 'Score: 0 of 4 points (75 % to pass).']);
  // The answer field is labelled by its prompt.
  const field = page.getByLabel('At what force does it start to yield (N)?');
  assert.equal(await field.count(), 1);
  // The lab hides the yield force: not even its own state has it (issue 31); the host does, by
  // the message API (the player grades with it).
  const frame = lab(page);
  await frame.waitForFunction(() => document.body.dataset.ready === '1');
  assert.match(await frame.textContent('#out-yield_force_n'), /^hidden/);
  assert.equal(await frame.evaluate(() => window.tabletSim.getState().outputs.yield_force_n), null);
  const fy = await frame.evaluate(() => window.__tabletSimApp.hostValues().outputs.yield_force_n);
  // Wrong: twice the yield force.
  await field.fill(String(fy * 2));
  await page.click('#task-0-check');
  await page.waitForFunction(() => document.getElementById('task-0').dataset.result === 'wrong');
  assert.equal((await score(page))[0], 0);
  // Right, typed with a decimal comma, 5 % off (within 10 %).
  await field.fill(String((fy * 1.05).toFixed(4)).replace('.', ','));
  await page.click('#task-0-check');
  await page.waitForFunction(() => document.getElementById('task-0').dataset.result === 'right');
  assert.equal((await score(page))[0], 2);
  // choose: wrong, then right, with the file's feedback said as text.
  await page.check('#task-2-option-0');
  await page.click('#task-2-check');
  await page.waitForFunction(() => document.getElementById('task-2').dataset.result === 'wrong');
  assert.match(await page.textContent('#task-2-feedback'), /model line/);
  await page.check('#task-2-option-1');
  await page.click('#task-2-check');
  await page.waitForFunction(() => document.getElementById('task-2').dataset.result === 'right');
  assert.deepEqual((await score(page)).slice(0, 2), [3, true], '3 of 4 passes at 75 %');
  // reach: not yet at F = 3; the student sets a force that flattens it by 0.06 mm (found by
  // bisection on the lab's own API, as a student would by trying), and the check is live.
  await page.click('#task-1-check');
  await page.waitForFunction(() => document.getElementById('task-1').dataset.result === 'wrong');
  const F = await frame.evaluate(() => {
    let lo = 0, hi = 60;
    for (let k = 0; k < 40; k++) {
      const mid = (lo + hi) / 2;
      const s = window.tabletSim.setParams({ F: mid });
      if (s.outputs.displacement_mm < 0.06) lo = mid; else hi = mid;
    }
    return (lo + hi) / 2;
  });
  assert.ok(F > 3, `F ${F}`);
  await page.waitForFunction(() => document.getElementById('task-1').dataset.result === 'right');
  assert.deepEqual((await score(page)).slice(0, 2), [4, true]);
  assert.deepEqual(errors, []);
  await ctx.close();
});

/** Posts a host's setParams to the player's lab, as a course page or another tool would (the
 * message API: set as the author, so lock= lets it through). */
const hostSets = (page, params) => page.evaluate(p => document.getElementById('x-lab').contentWindow
  .postMessage({ type: 'tablet-sim', v: 1, id: 9001, method: 'setParams', params: p }, '*'), params);

test('a check is not graded in a lab that is not the exercise\'s: a locked value moved, a reach task in another test (issue 32)', async () => {
  const { page, errors, ctx } = await player('?x=exercises/kostrolith-yield.json');
  const frame = lab(page);
  await frame.waitForFunction(() => document.body.dataset.ready === '1');
  const fy = await frame.evaluate(() => window.__tabletSimApp.hostValues().outputs.yield_force_n);
  // The locked E moved (what a dropped file did before the guard, or a forged record): the
  // right answer for the exercise's tablet is not graded, nor the choice.
  await hostSets(page, { E: 1000 });
  await frame.waitForFunction(() => window.__tabletSimApp.hostValues().params.E === 1000);
  await page.fill('#task-0-input', String(fy));
  await page.click('#task-0-check');
  await page.waitForFunction(() => document.getElementById('task-0').dataset.result === 'refused');
  // Named as the student sees the control (its label), not by its link key.
  assert.match(await page.textContent('#task-0-feedback'), /^Not graded: the lab's Young's modulus E is no longer the exercise's/);
  await page.check('#task-2-option-1');
  await page.click('#task-2-check');
  await page.waitForFunction(() => document.getElementById('task-2').dataset.result === 'refused');
  assert.equal((await score(page))[0], 0);
  // Back to the exercise's E: graded again.
  await hostSets(page, { E: 820 });
  await frame.waitForFunction(() => window.__tabletSimApp.hostValues().params.E === 820);
  await page.click('#task-0-check');
  await page.waitForFunction(() => document.getElementById('task-0').dataset.result === 'right');
  // The reach task in the diametral test, at a force that flattens the sphere's diameter by
  // about 0.06 mm there: neither live nor on Check is it "Reached".
  await hostSets(page, { test: 'diametral', F: 3.6 });
  await frame.waitForFunction(() => window.__tabletSimApp.hostValues().params.test === 'diametral');
  await page.click('#task-1-check');
  await page.waitForFunction(() => document.getElementById('task-1').dataset.result === 'refused');
  assert.match(await page.textContent('#task-1-feedback'), /done with Test: Axial \(along the axis\)\./);
  assert.equal((await score(page))[0], 2);
  assert.deepEqual(errors, []);
  await ctx.close();
});

test('checks are limited where the file says: E = 100·1.2ⁿ cannot be tried until it is right (issue 32)', async () => {
  const { page, errors, ctx } = await player('?x=../tests/data/exercise-attempts.json');
  const field = page.getByLabel("Young's modulus E of the material (MPa)");
  assert.equal(await page.textContent('#task-0-attempts'), '2 of 2 checks left.');
  for (const [n, left] of [[100, '1 of 2 checks left.'], [120, 'No checks left.']]) {
    await field.fill(String(n));
    await page.click('#task-0-check');
    await page.waitForFunction(t => document.getElementById('task-0-attempts').textContent === t, left);
  }
  assert.equal(await page.$eval('#task-0-check', b => b.disabled), true);
  assert.equal(await page.$eval('#task-0-input', f => f.disabled), true);
  assert.equal(await page.$eval('#task-0', e => e.dataset.result), 'wrong');
  assert.deepEqual((await score(page)).slice(0, 2), [0, false]);
  assert.deepEqual(errors, []);
  await ctx.close();
});

test('a mystery tablet: E within 10 % is right, 20 % off is wrong', async () => {
  const { page, ctx } = await player('?x=exercises/mystery-tablet.json');
  // The hidden E and s_y are not in the lab's address (issue 32): it gets them by message.
  const src = await page.$eval('#x-lab', f => f.src);
  assert.ok(!/2345|67\.8/.test(src) && /hide=E%2Csy|hide=E,sy/.test(src), src);
  assert.equal(await lab(page).evaluate(() => window.__tabletSimApp.hostValues().params.E), 2345);
  const field = page.getByLabel("Young's modulus E of the material (MPa)");
  await field.fill('2700');
  await page.click('#task-0-check');
  await page.waitForFunction(() => document.getElementById('task-0').dataset.result === 'wrong');
  await field.fill('2200');
  await page.click('#task-0-check');
  await page.waitForFunction(() => document.getElementById('task-0').dataset.result === 'right');
  assert.deepEqual((await score(page)).slice(0, 2), [1, true]);
  await ctx.close();
});

test('markup in an exercise file shows as text and runs nothing', async () => {
  const { page, errors, ctx } = await player('?x=../tests/data/exercise-markup.json');
  assert.equal(await page.$eval('body', b => b.dataset.ready), '1');
  assert.equal(await page.textContent('#x-title'), '<img src=x onerror="window.__pwned = 1">Markup title');
  assert.equal(await page.textContent('#x-intro'), '<script>window.__pwned = 2</script><b>bold?</b>');
  await page.getByLabel('<img src=x onerror="window.__pwned = 3"> force (N)?').fill('1');
  await page.click('#task-0-check');
  await page.waitForFunction(() => document.getElementById('task-0').dataset.result === 'right');
  assert.equal(await page.textContent('#task-0-feedback'), 'Right. <script>window.__pwned = 5</script>right');
  await page.check('#task-1-option-0');
  await page.click('#task-1-check');
  await page.waitForFunction(() => document.getElementById('task-1').dataset.result === 'wrong');
  await page.$$eval('details', ds => ds.forEach(d => { d.open = true; }));
  // Nothing the file holds became an element: no img, script, b or iframe outside the lab's.
  assert.deepEqual(await page.$$eval('.tasks-side img, .tasks-side script, .tasks-side b, .tasks-side iframe', es => es.length), 0);
  assert.equal(await page.evaluate(() => window.__pwned), undefined);
  assert.deepEqual(errors, []);
  await ctx.close();
});

test('a file from another origin is refused with a message; a bad file lists its mistakes by field', async () => {
  const foreign = env.base.replace('127.0.0.1', 'localhost');
  const { page, ctx } = await player(`?x=${encodeURIComponent(`${foreign}www/exercises/kostrolith-yield.json`)}`);
  assert.equal(await page.$eval('body', b => b.dataset.ready), 'refused');
  assert.match(await page.textContent('#x-message'), /^Refused: the exercise file http:\/\/localhost:\d+\/www\/exercises\/kostrolith-yield\.json is on http:\/\/localhost:\d+/);
  assert.equal(await page.$eval('#x-lab', f => f.hidden), true, 'no lab');
  await page.goto(`${env.base}www/exercise.html?x=../tests/data/exercise-bad.json`);
  await page.waitForFunction(() => document.body.dataset.ready);
  const mistakes = await page.$$eval('#x-errors li', ls => ls.map(l => l.textContent));
  assert.ok(mistakes.includes('tasks[0].answer.tolerance: expected a number or "N%", not negative (-1)'), mistakes.join('\n'));
  assert.ok(mistakes.some(m => m.startsWith('tasks[1].answer.output: unknown output "nope"')), mistakes.join('\n'));
  await ctx.close();
});
