// The example exercise of www/examples/course.html: it reads the lab's state through
// ../embed.js and checks the student's answers. Feedback is set as text only.
import { connect } from '../embed.js';
import { PRESET, TARGET_MM, TOLERANCE_MM, parseAnswer, checkYield, isFlattened } from './exercise.js';

const $ = id => document.getElementById(id);
/** The lab's link: ?lab=<url> if it is http(s), else the lab next to this example. */
function labUrl() {
  const given = new URLSearchParams(location.search).get('lab');
  if (given) {
    try {
      const u = new URL(given, location.href);
      if (u.protocol === 'http:' || u.protocol === 'https:') return u.href;
    } catch { /* not a URL: the default below */ }
  }
  return new URL(`../../index.html?embed=1&preset=${PRESET}`, location.href).href;
}

function say(id, text, result) {
  const el = $(id);
  el.textContent = text;
  if (result) el.dataset.result = result; else delete el.dataset.result;
}

function showFlattening(state, last) {
  const d = state.outputs.displacement_mm;
  $('flat-now').textContent = `F = ${state.params.F.toPrecision(4)} N flattens the sphere by ${d.toFixed(4)} mm.`;
  const done = isFlattened(state);
  // The live region changes only when the answer turns right or wrong, not on every step.
  if (done !== last) {
    if (done) say('flat-feedback', `Right: ${state.params.F.toPrecision(3)} N flattens it by ${d.toFixed(3)} mm.`, 'right');
    else say('flat-feedback', `Not yet: the flattening is not ${TARGET_MM} mm.`, 'wrong');
  }
  return done;
}

async function main() {
  // The task's numbers, stated once (./exercise.js).
  for (const el of document.querySelectorAll('.flat-target')) el.textContent = String(TARGET_MM);
  $('flat-tolerance').textContent = String(TOLERANCE_MM);
  const iframe = $('lab');
  iframe.src = labUrl();
  let sim = null;
  $('task-yield').addEventListener('submit', async e => {
    e.preventDefault();
    if (!sim) { say('yield-feedback', 'The lab is still loading; try again in a moment.', 'wrong'); return; }
    const [text, result] = checkYield(await sim.getState(), parseAnswer($('yield-answer').value));
    say('yield-feedback', text, result);
  });
  try {
    sim = await connect(iframe);
  } catch (e) {
    $('lab-status').textContent = `The lab could not be reached: ${e.message}`;
    return;
  }
  $('lab-status').textContent = 'The lab is ready.';
  // Nothing is said until the flattening is right; then whenever it turns right or wrong.
  let flat = false;
  sim.on('change', state => { flat = showFlattening(state, flat); });
  flat = showFlattening(await sim.getState(), flat);
}

main();
