// The exercise player's pure reading of a checked file (www/exercise.js, www/exercise/task.js):
// its texts in a language, a typed number, the origins it may come from, the tasks as shown.

/** The text of `t` (a file text: { en, de, … }) in `lang`, else English, else the first. Pure. */
export const textIn = (t, lang) => (t ? t[lang] ?? t.en ?? Object.values(t)[0] ?? '' : '');

/** A typed number, with a decimal comma or point: the number, or NaN. Pure. */
export function typedNumber(typed) {
  const s = String(typed).trim().replace(/\s/g, '');
  const canonical = s.includes(',') && !s.includes('.') ? s.replace(',', '.') : s;
  return /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(canonical) ? Number(canonical) : NaN;
}

/** Whether the file at `url` may be loaded by a page of `pageOrigin` with the listed `origins`. */
export function allowedOrigin(url, pageOrigin, origins) {
  return url.origin === pageOrigin || origins.includes(url.origin);
}

/** A checked file as the player shows it: texts as `{ lang: text }`, each task's `type` (answer,
 * reach, choose) with its fields, the points Rust read. Pure. */
export function readExercise(json, points) {
  const text = t => (typeof t === 'string' ? { en: t } : t);
  return {
    title: text(json.title),
    intro: json.intro === undefined ? null : text(json.intro),
    lab: String(json.lab ?? '').replace(/^\?/, ''),
    pass: json.pass ?? 1,
    tasks: json.tasks.map((t, i) => {
      const type = ['answer', 'reach', 'choose'].find(k => t[k] !== undefined);
      return {
        id: t.id, type, points: points[i], prompt: text(t.prompt),
        hint: t.hint === undefined ? null : text(t.hint),
        right: t.feedback?.right === undefined ? null : text(t.feedback.right),
        wrong: t.feedback?.wrong === undefined ? null : text(t.feedback.wrong),
        output: t[type].output, param: t[type].param,
        correct: type === 'choose' ? t.choose.correct : type === 'reach' ? t.reach.target : null,
        options: type === 'choose' ? t.choose.options.map(text) : null,
      };
    }),
  };
}

/** The value a task is graded against: its output, or its parameter, in the lab's state. */
export const valueOf = (task, state) => (task.param ? state.params[task.param] : state.outputs[task.output]);

/** An element with attributes and, if given, its text (set as text, never as HTML). */
export const el = (tag, attrs = {}, text) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
};
