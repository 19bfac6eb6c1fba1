//! The exercise file (issue 21): a graded activity for any LMS, in JSON (README, "Exercise
//! files"). Validated here with messages that name the field (`tasks[2].answer.tolerance:
//! expected a number or "N%"`), graded here too, so the player (www/exercise.js, through
//! `checkExercise` and `ExerciseFile` of src/web/exercise.rs) and native tests read one rule.
//!
//! ```json
//! { "title": "…", "intro": "…", "lab": "preset=…&hide=yield_force_n",
//!   "tasks": [ { "id": "yield", "prompt": "…", "points": 2,
//!                "answer": { "output": "yield_force_n", "tolerance": "2%" } },
//!              { "id": "flatten", "prompt": "…", "reach": { "output": "displacement_mm", "target": 0.1, "tolerance": 0.005 } },
//!              { "id": "law", "prompt": "…", "choose": { "options": ["Hertz", "Antonyuk"], "correct": 1 } } ],
//!   "pass": 0.75 }
//! ```
//! A text is a string or `{ "en": "…", "de": "…" }`; a task may add `hint` and `feedback`
//! (`{ "right": text, "wrong": text }`).

pub mod conditions;
pub mod json;
pub mod texts;

use crate::report::OUTPUTS;
use crate::text::parse_number;
use crate::views::{Hide, Lock};
use json::Json;

/// The most tasks a file may hold: a page of questions, not a bank (issue 32: 5 000 tasks took
/// a minute to load and every lab change re-graded them all).
pub const MAX_TASKS: usize = 100;

/// The link keys the player sets on the lab (www/exercise.js): not the file's.
const PLAYER_KEYS: &[&str] = &["embed", "lang", "origin"];

/// The fields each object of the file may have, by where it is.
const ROOT_FIELDS: &[&str] = &["title", "intro", "lab", "tasks", "pass", "attempts"];
const TASK_FIELDS: &[&str] = &[
    "id", "prompt", "points", "answer", "reach", "choose", "hint", "feedback", "attempts",
];

/// The most checks a task may allow: beyond it, say nothing (unlimited).
pub const MAX_ATTEMPTS: u32 = 99;
const ANSWER_FIELDS: &[&str] = &["output", "param", "tolerance"];
const REACH_FIELDS: &[&str] = &["output", "target", "tolerance"];
const CHOOSE_FIELDS: &[&str] = &["options", "correct"];
const FEEDBACK_FIELDS: &[&str] = &["right", "wrong"];

/// The page's languages: the keys a per-language text may have.
pub const LANGUAGES: &[&str] = &["en", "de", "es", "fr"];

/// A text in one or more languages: `(language, text)`, `en` for a plain string.
#[derive(Clone, Debug, PartialEq)]
pub struct Text(pub Vec<(String, String)>);

impl Text {
    /// The text in `lang`, else English, else the first given.
    pub fn get(&self, lang: &str) -> &str {
        let find = |l: &str| self.0.iter().find(|(k, _)| k == l).map(|(_, t)| t.as_str());
        find(lang)
            .or_else(|| find("en"))
            .or_else(|| self.0.first().map(|(_, t)| t.as_str()))
            .unwrap_or("")
    }
}

/// How near a number must be: absolute (in the output's unit), or a share of the true value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Tolerance {
    Absolute(f64),
    /// A fraction (the file's "2%" is 0.02).
    Relative(f64),
}

impl Tolerance {
    /// Whether `value` is within this tolerance of `target`.
    pub fn within(self, value: f64, target: f64) -> bool {
        let allowed = match self {
            Tolerance::Absolute(t) => t,
            Tolerance::Relative(share) => share * target.abs(),
        };
        // A hair over the bound still counts: 0.1 ± 0.005 takes 0.105 despite float rounding.
        value.is_finite() && (value - target).abs() <= allowed * (1.0 + 1e-12) + 1e-12
    }
}

/// What a task asks.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    /// The student types a number, checked against the output (or the parameter: a mystery
    /// tablet's hidden `E`) in the lab's state at the check; one of the two is given.
    Answer {
        output: Option<String>,
        param: Option<String>,
        tolerance: Tolerance,
    },
    /// The student sets the lab so that the output is within tolerance of the target (live).
    Reach {
        output: String,
        target: f64,
        tolerance: Tolerance,
    },
    /// One of several options; `correct` is the index of the right one.
    Choose { options: Vec<Text>, correct: usize },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Task {
    pub id: String,
    pub prompt: Text,
    pub points: f64,
    pub kind: Kind,
    pub hint: Option<Text>,
    /// Said after a right and after a wrong check.
    pub right: Option<Text>,
    pub wrong: Option<Text>,
    /// How many checks count (issue 32: unlimited checks let E = 100·1.2ⁿ hit "Right" on the
    /// 19th try); `None`: the exercise's default, else unlimited.
    pub attempts: Option<u32>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Exercise {
    pub title: Text,
    pub intro: Option<Text>,
    /// The lab's query (`preset=…&lock=…&hide=…`), without `?`.
    pub lab: String,
    pub tasks: Vec<Task>,
    /// The share of the points needed to pass, 0 … 1.
    pub pass: f64,
    /// The tasks' checks where a task gives none; `None`: unlimited.
    pub attempts: Option<u32>,
}

impl Exercise {
    /// The points of all tasks.
    pub fn max_points(&self) -> f64 {
        self.tasks.iter().map(|t| t.points).sum()
    }

    /// How many checks task `index` allows: its own, else the exercise's; `None`: unlimited.
    pub fn attempts_of(&self, index: usize) -> Option<u32> {
        self.tasks
            .get(index)
            .and_then(|t| t.attempts)
            .or(self.attempts)
    }

    /// Whether `score` points pass.
    pub fn passed(&self, score: f64) -> bool {
        self.passed_at(score, None)
    }

    /// The one pass mark of the page and the gradebook (issue 32: the page used the file's, the
    /// LMS its mastery score, unchecked: a mastery of −50 recorded "passed" at 0 points): the
    /// LMS's `mastery` share where it gives one from 0 to 1, else the file's `pass`.
    pub fn pass_share(&self, mastery: Option<f64>) -> f64 {
        mastery
            .filter(|m| (0.0..=1.0).contains(m))
            .unwrap_or(self.pass)
    }

    /// Whether `score` points pass at [`Self::pass_share`] of `mastery`.
    pub fn passed_at(&self, score: f64, mastery: Option<f64>) -> bool {
        score >= self.pass_share(mastery) * self.max_points() - 1e-9
    }
}

impl Task {
    /// Whether a response is right: `response` the typed number (answer) or the chosen option's
    /// index (choose); `value` the named output of the lab's state (answer, reach).
    pub fn right(&self, response: f64, value: f64) -> bool {
        match &self.kind {
            Kind::Answer { tolerance, .. } => tolerance.within(response, value),
            Kind::Reach {
                target, tolerance, ..
            } => tolerance.within(value, *target),
            Kind::Choose { correct, .. } => response == *correct as f64,
        }
    }

    /// The numbers a right response lies in, `(low, high)`, for a numeric task whose output or
    /// parameter reads `value` (answer) or whose target is fixed (reach): what a SCORM 2004
    /// numeric pattern says (`low[:]high`). `None` for a choice.
    pub fn range(&self, value: f64) -> Option<(f64, f64)> {
        let (centre, tolerance) = match &self.kind {
            Kind::Answer { tolerance, .. } => (value, *tolerance),
            Kind::Reach {
                target, tolerance, ..
            } => (*target, *tolerance),
            Kind::Choose { .. } => return None,
        };
        let allowed = match tolerance {
            Tolerance::Absolute(t) => t,
            Tolerance::Relative(share) => share * centre.abs(),
        };
        centre
            .is_finite()
            .then_some((centre - allowed, centre + allowed))
    }
}

/// Reads and checks an exercise file: the exercise, or every problem found, each naming its
/// field (`tasks[0].answer.output: unknown output "yield"`).
pub fn parse(text: &str) -> Result<Exercise, Vec<String>> {
    let root = json::parse(text).map_err(|e| vec![format!("not JSON: {e}")])?;
    let mut c = Checker { errors: Vec::new() };
    let exercise = c.exercise(&root);
    match exercise {
        Some(x) if c.errors.is_empty() => Ok(x),
        _ => Err(c.errors),
    }
}

struct Checker {
    errors: Vec<String>,
}

impl Checker {
    fn fail<T>(&mut self, path: &str, what: impl std::fmt::Display) -> Option<T> {
        self.errors.push(format!("{path}: {what}"));
        None
    }

    fn exercise(&mut self, root: &Json) -> Option<Exercise> {
        if !matches!(root, Json::Object(_)) {
            return self.fail(
                "(file)",
                format!("expected an object, found {}", root.kind()),
            );
        }
        self.fields(root, "", ROOT_FIELDS);
        let title = self.text(root.get("title"), "title");
        let intro = root.get("intro").and_then(|v| self.text(Some(v), "intro"));
        let lab = self.lab(root.get("lab"));
        let tasks = self.tasks(root.get("tasks"));
        if let (Some(lab), Some(tasks)) = (&lab, &tasks) {
            self.answers_hidden(lab, tasks);
        }
        let attempts = self.attempts(root.get("attempts"), "attempts");
        let pass = match root.get("pass") {
            None => Some(1.0),
            Some(Json::Number(p)) if (0.0..=1.0).contains(p) => Some(*p),
            Some(v) => self.fail(
                "pass",
                format!("expected a share from 0 to 1, found {}", shown(v)),
            ),
        };
        Some(Exercise {
            title: title?,
            intro,
            lab: lab?,
            tasks: tasks?,
            pass: pass?,
            attempts: attempts?,
        })
    }

    fn lab(&mut self, v: Option<&Json>) -> Option<String> {
        let q = match v {
            None => return Some(String::new()),
            Some(Json::String(s)) => s.strip_prefix('?').unwrap_or(s).to_string(),
            Some(v) => {
                return self.fail(
                    "lab",
                    format!("expected a link query (a string), found {}", v.kind()),
                )
            }
        };
        if q.contains('#') {
            return self.fail(
                "lab",
                "a link's query has no '#': the player adds the page's own keys after it",
            );
        }
        // The player embeds the lab itself, in the page's language, and talks to it: a link of
        // the file's own for these would be overridden or would cut the player off (an earlier
        // embed=0 won over the player's embed=1).
        for (k, _) in form_urlencoded::parse(q.as_bytes()) {
            if PLAYER_KEYS.contains(&k.as_ref()) {
                self.fail::<()>(
                    "lab",
                    format!("{k}= is the player's to set (it embeds the lab and talks to it); leave it out"),
                );
            }
        }
        // Read as the page reads a link: every notice the student would see (a value out of
        // its range, a misspelt key, an unknown hide= or lock= name) is the author's mistake.
        let (_, notices) = crate::params::parse_query(&q);
        let hide = Hide::from_query(&q);
        let lock = Lock::from_query(&q, &hide);
        for n in notices.iter().chain(&hide.notices()).chain(&lock.notices()) {
            self.fail::<()>("lab", &n.message);
        }
        Some(q)
    }

    /// Each member of object `v` at `path` is one of `known`; a misspelt one is named with the
    /// nearest known name (`passs: did you mean "pass"?`), since it would be ignored.
    fn fields(&mut self, v: &Json, path: &str, known: &[&str]) {
        let Json::Object(members) = v else { return };
        for (name, _) in members {
            if known.contains(&name.as_str()) {
                continue;
            }
            let at = if path.is_empty() {
                shown_name(name)
            } else {
                format!("{path}.{}", shown_name(name))
            };
            let nearest = known
                .iter()
                .map(|k| (strsim::damerau_levenshtein(&name.to_lowercase(), k), *k))
                .min();
            match nearest {
                Some((d, k)) if d <= 2 && d < k.len() => {
                    self.fail::<()>(&at, format!("unknown field; did you mean \"{k}\"?"))
                }
                _ => self.fail::<()>(
                    &at,
                    format!("unknown field (expected one of {})", known.join(", ")),
                ),
            };
        }
    }

    /// An answer asks for what the student cannot read off the page: an output or a parameter
    /// the lab hides (`hide=`, with what is derived from it), else the task gives itself away.
    fn answers_hidden(&mut self, lab: &str, tasks: &[Task]) {
        let hide = Hide::from_query(lab);
        for (i, t) in tasks.iter().enumerate() {
            let Kind::Answer { output, param, .. } = &t.kind else {
                continue;
            };
            let (field, name, hidden) = match (output, param) {
                (Some(o), _) => ("output", o, hide.output(o)),
                (_, Some(p)) => ("param", p, hide.param(p)),
                _ => continue,
            };
            if !hidden {
                self.fail::<()>(
                    &format!("tasks[{i}].answer.{field}"),
                    format!(
                        "the page shows \"{name}\", so the answer can be read off it: add it to \
                         the lab's hide= (hide={name})"
                    ),
                );
            }
        }
    }

    fn tasks(&mut self, v: Option<&Json>) -> Option<Vec<Task>> {
        let items = match v {
            None => return self.fail("tasks", "missing (a list of tasks)"),
            Some(Json::Array(items)) if items.len() > MAX_TASKS => {
                return self.fail(
                    "tasks",
                    format!("{} tasks; at most {MAX_TASKS}", items.len()),
                )
            }
            Some(Json::Array(items)) if !items.is_empty() => items,
            Some(Json::Array(_)) => return self.fail("tasks", "expected at least one task"),
            Some(v) => return self.fail("tasks", format!("expected an array, found {}", v.kind())),
        };
        let tasks: Vec<Option<Task>> = items
            .iter()
            .enumerate()
            .map(|(i, t)| self.task(t, &format!("tasks[{i}]")))
            .collect();
        let tasks: Option<Vec<Task>> = tasks.into_iter().collect();
        let tasks = tasks?;
        for (i, t) in tasks.iter().enumerate() {
            if tasks[..i].iter().any(|u| u.id == t.id) {
                self.fail::<()>(
                    &format!("tasks[{i}].id"),
                    format!("\"{}\" is used twice", t.id),
                );
            }
        }
        Some(tasks)
    }

    fn task(&mut self, t: &Json, path: &str) -> Option<Task> {
        if !matches!(t, Json::Object(_)) {
            return self.fail(path, format!("expected an object, found {}", t.kind()));
        }
        self.fields(t, path, TASK_FIELDS);
        let id = match t.get("id") {
            Some(Json::String(s)) if is_identifier(s) => Some(s.clone()),
            Some(v) => self.fail(
                &format!("{path}.id"),
                format!(
                    "expected an identifier (a letter, then letters, digits, '-' or '_'; at \
                     most 64), found {}",
                    shown(v)
                ),
            ),
            None => self.fail(&format!("{path}.id"), "missing"),
        };
        let prompt = self.text(t.get("prompt"), &format!("{path}.prompt"));
        let points = match t.get("points") {
            None => Some(1.0),
            Some(Json::Number(p)) if *p > 0.0 => Some(*p),
            Some(v) => self.fail(
                &format!("{path}.points"),
                format!("expected a positive number, found {}", shown(v)),
            ),
        };
        let given: Vec<&str> = ["answer", "reach", "choose"]
            .into_iter()
            .filter(|k| t.get(k).is_some())
            .collect();
        let kind = match given.as_slice() {
            [k] => self.kind(k, t.get(k).unwrap(), &format!("{path}.{k}")),
            [] => self.fail(path, "expected one of \"answer\", \"reach\" or \"choose\""),
            _ => self.fail(
                path,
                format!(
                    "expected one of \"answer\", \"reach\" or \"choose\", found {}",
                    given.join(", ")
                ),
            ),
        };
        let optional =
            |c: &mut Checker, v: Option<&Json>, p: String| v.and_then(|v| c.text(Some(v), &p));
        let hint = optional(self, t.get("hint"), format!("{path}.hint"));
        let feedback = t.get("feedback");
        if let Some(f) = feedback {
            self.fields(f, &format!("{path}.feedback"), FEEDBACK_FIELDS);
        }
        if let Some(f) = feedback.filter(|f| !matches!(f, Json::Object(_))) {
            self.fail::<()>(
                &format!("{path}.feedback"),
                format!(
                    "expected {{ \"right\": …, \"wrong\": … }}, found {}",
                    f.kind()
                ),
            );
        }
        let right = optional(
            self,
            feedback.and_then(|f| f.get("right")),
            format!("{path}.feedback.right"),
        );
        let wrong = optional(
            self,
            feedback.and_then(|f| f.get("wrong")),
            format!("{path}.feedback.wrong"),
        );
        Some(Task {
            id: id?,
            prompt: prompt?,
            points: points?,
            kind: kind?,
            hint,
            right,
            wrong,
            attempts: self.attempts(t.get("attempts"), &format!("{path}.attempts"))?,
        })
    }

    fn kind(&mut self, k: &str, v: &Json, path: &str) -> Option<Kind> {
        if !matches!(v, Json::Object(_)) {
            return self.fail(path, format!("expected an object, found {}", v.kind()));
        }
        let known = match k {
            "answer" => ANSWER_FIELDS,
            "reach" => REACH_FIELDS,
            _ => CHOOSE_FIELDS,
        };
        self.fields(v, path, known);
        match k {
            "answer" => {
                let tolerance = self.tolerance(v.get("tolerance"), &format!("{path}.tolerance"));
                let (output, param) = match (v.get("output"), v.get("param")) {
                    (Some(_), Some(_)) => {
                        self.fail(path, "expected \"output\" or \"param\", not both")?
                    }
                    (None, Some(p)) => (None, Some(self.param(p, &format!("{path}.param"))?)),
                    (o, None) => (Some(self.output(o, &format!("{path}.output"))?), None),
                };
                Some(Kind::Answer {
                    output,
                    param,
                    tolerance: tolerance?,
                })
            }
            "reach" => {
                let output = self.output(v.get("output"), &format!("{path}.output"));
                let target = match v.get("target") {
                    Some(Json::Number(t)) => Some(*t),
                    Some(x) => self.fail(
                        &format!("{path}.target"),
                        format!("expected a number, found {}", shown(x)),
                    ),
                    None => self.fail(&format!("{path}.target"), "missing"),
                };
                let tolerance = self.tolerance(v.get("tolerance"), &format!("{path}.tolerance"));
                Some(Kind::Reach {
                    output: output?,
                    target: target?,
                    tolerance: tolerance?,
                })
            }
            _ => {
                let options = match v.get("options") {
                    Some(Json::Array(o)) if o.len() >= 2 => {
                        let texts: Vec<Option<Text>> = o
                            .iter()
                            .enumerate()
                            .map(|(i, x)| self.text(Some(x), &format!("{path}.options[{i}]")))
                            .collect();
                        texts.into_iter().collect()
                    }
                    Some(x) => self.fail(
                        &format!("{path}.options"),
                        format!("expected at least two options, found {}", shown(x)),
                    ),
                    None => self.fail(&format!("{path}.options"), "missing"),
                };
                let n = options.as_ref().map_or(usize::MAX, Vec::len);
                let correct = match v.get("correct") {
                    Some(Json::Number(c)) if c.fract() == 0.0 && *c >= 0.0 && (*c as usize) < n => {
                        Some(*c as usize)
                    }
                    Some(x) => self.fail(
                        &format!("{path}.correct"),
                        format!(
                            "expected the index of an option (0 … {}), found {}",
                            n.saturating_sub(1),
                            shown(x)
                        ),
                    ),
                    None => self.fail(&format!("{path}.correct"), "missing"),
                };
                Some(Kind::Choose {
                    options: options?,
                    correct: correct?,
                })
            }
        }
    }

    fn output(&mut self, v: Option<&Json>, path: &str) -> Option<String> {
        match v {
            Some(Json::String(name)) if OUTPUTS.iter().any(|o| o.key() == *name) => Some(name.clone()),
            Some(Json::String(name)) => self.fail(path, format!("unknown output \"{name}\" (an output key of the lab's state, such as \"yield_force_n\")")),
            Some(x) => self.fail(path, format!("expected an output key, found {}", x.kind())),
            None => self.fail(path, "missing"),
        }
    }

    fn param(&mut self, v: &Json, path: &str) -> Option<String> {
        match v {
            Json::String(key)
                if crate::params::PARAMS.iter().any(|p| {
                    p.key == key && matches!(p.kind, crate::params::Kind::Number { .. })
                }) =>
            {
                Some(key.clone())
            }
            Json::String(key) => self.fail(
                path,
                format!("unknown number parameter \"{key}\" (a URL key, such as \"E\")"),
            ),
            x => self.fail(
                path,
                format!("expected a parameter key, found {}", x.kind()),
            ),
        }
    }

    /// An optional count of checks: `Some(None)` when not given, `None` after a mistake.
    fn attempts(&mut self, v: Option<&Json>, path: &str) -> Option<Option<u32>> {
        match v {
            None => Some(None),
            Some(Json::Number(n))
                if n.fract() == 0.0 && (1.0..=f64::from(MAX_ATTEMPTS)).contains(n) =>
            {
                Some(Some(*n as u32))
            }
            Some(x) => self.fail(
                path,
                format!(
                    "expected a whole number of checks from 1 to {MAX_ATTEMPTS}, found {}",
                    shown(x)
                ),
            ),
        }
    }

    fn tolerance(&mut self, v: Option<&Json>, path: &str) -> Option<Tolerance> {
        const EXPECTED: &str = "expected a number or \"N%\"";
        match v {
            Some(Json::Number(t)) if *t >= 0.0 => Some(Tolerance::Absolute(*t)),
            Some(Json::Number(t)) => self.fail(path, format!("{EXPECTED}, not negative ({t})")),
            Some(Json::String(s)) => {
                match s.trim().strip_suffix('%').map(|n| parse_number(n.trim())) {
                    Some(Some(p)) if p.is_finite() && p >= 0.0 => {
                        Some(Tolerance::Relative(p / 100.0))
                    }
                    Some(Some(p)) if p < 0.0 => {
                        self.fail(path, format!("{EXPECTED}, not negative ({s})"))
                    }
                    _ => self.fail(path, format!("{EXPECTED}, found \"{s}\"")),
                }
            }
            Some(x) => self.fail(path, format!("{EXPECTED}, found {}", x.kind())),
            None => self.fail(path, format!("missing ({EXPECTED})")),
        }
    }

    fn text(&mut self, v: Option<&Json>, path: &str) -> Option<Text> {
        match v {
            Some(Json::String(s)) => Some(Text(vec![("en".into(), s.clone())])),
            Some(Json::Object(members)) if !members.is_empty() => {
                let mut out = Vec::new();
                for (lang, t) in members {
                    match t {
                        Json::String(s) if LANGUAGES.contains(&lang.as_str()) => {
                            out.push((lang.clone(), s.clone()))
                        }
                        Json::String(_) => {
                            self.fail::<()>(
                                &format!("{path}.{lang}"),
                                format!("unknown language (one of {})", LANGUAGES.join(", ")),
                            );
                        }
                        x => {
                            self.fail::<()>(
                                &format!("{path}.{lang}"),
                                format!("expected a string, found {}", x.kind()),
                            );
                        }
                    }
                }
                Some(Text(out))
            }
            Some(x) => self.fail(
                path,
                format!(
                    "expected a text (a string, or {{\"en\": …, \"de\": …}}), found {}",
                    x.kind()
                ),
            ),
            None => self.fail(path, "missing"),
        }
    }
}

/// Whether `s` is an id a manifest and a record can carry as it is: a letter, then letters,
/// digits, `-` or `_`, at most 64 characters.
fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
        && s.len() <= 64
}

/// A field's name as a message quotes it: as it is when short and plain, else cut.
fn shown_name(name: &str) -> String {
    let plain: String = name
        .chars()
        .map(|c| if c.is_control() { '?' } else { c })
        .take(32)
        .collect();
    if plain.chars().count() < name.chars().count() {
        format!("{plain}…")
    } else {
        plain
    }
}

/// A value as a message quotes it: a short string or number as is, else its kind.
fn shown(v: &Json) -> String {
    match v {
        Json::Number(n) => n.to_string(),
        Json::String(s) if s.chars().count() <= 24 => format!("\"{s}\""),
        v => v.kind().to_string(),
    }
}
