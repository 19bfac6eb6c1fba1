//! The exercise player's exports (issue 21, `--features exercise`: www/pkg-exercise/, loaded
//! by www/exercise.js only): `checkExercise` names a file's mistakes, and an [`ExerciseFile`]
//! handle, made once from a sound file, grades it. The file is parsed and its lab's conditions
//! read once, not on every check or lab change (issue 32: 500 live tasks cost 0.9 s a change).

use js_sys::Reflect;
use wasm_bindgen::prelude::*;

use super::to_js;
use crate::exercise::conditions::{Conditions, Now};
use crate::exercise::{parse, Exercise};

/// Checks an exercise file (issue 21, [`crate::exercise`]): `{ errors, points, max_points, attempts }`,
/// each error naming its field (none: the file is good, and the player reads its texts from the
/// JSON itself), the points of each task (1 where the file gives none), their sum and the checks
/// each task allows (`null`: unlimited). No panic crosses.
#[wasm_bindgen(js_name = checkExercise)]
pub fn check_exercise(text: &str) -> Result<JsValue, JsError> {
    #[derive(serde::Serialize)]
    struct Checked {
        errors: Vec<String>,
        points: Vec<f64>,
        max_points: f64,
        attempts: Vec<Option<u32>>,
    }
    let checked = match parse(text) {
        Ok(x) => Checked {
            errors: Vec::new(),
            points: x.tasks.iter().map(|t| t.points).collect(),
            max_points: x.max_points(),
            attempts: (0..x.tasks.len()).map(|i| x.attempts_of(i)).collect(),
        },
        Err(errors) => Checked {
            errors,
            points: Vec::new(),
            max_points: 0.0,
            attempts: Vec::new(),
        },
    };
    to_js(&checked)
}

/// The player's own sentences in English, `[[id, text], …]` ([`crate::exercise::texts`]): the
/// fallback of its catalogue (www/i18n/exercise/<lang>.json).
#[wasm_bindgen(js_name = exerciseTexts)]
pub fn exercise_texts() -> Result<JsValue, JsError> {
    to_js(&crate::exercise::texts::PLAYER_TEXTS)
}

/// A sound exercise file, read once: the player's one way to grade it.
#[wasm_bindgen]
pub struct ExerciseFile {
    exercise: Exercise,
    conditions: Conditions,
}

#[wasm_bindgen]
impl ExerciseFile {
    /// Reads `text`; an error lists its mistakes (the player asks `checkExercise` first).
    #[wasm_bindgen(constructor)]
    pub fn new(text: &str) -> Result<ExerciseFile, JsError> {
        let exercise = parse(text).map_err(|e| JsError::new(&e.join("\n")))?;
        let conditions = exercise.conditions();
        Ok(ExerciseFile {
            exercise,
            conditions,
        })
    }

    /// Whether task `index` is right ([`crate::exercise::Task::right`]): `response` the typed
    /// number or the chosen option's index, `value` the lab's value of the task's output or
    /// parameter. `false` for an index past the tasks.
    pub fn grade(&self, index: usize, response: f64, value: f64) -> bool {
        self.exercise
            .tasks
            .get(index)
            .is_some_and(|t| t.right(response, value))
    }

    /// Why a check of task `index` is not to be graded in a lab whose state's `params` (the
    /// host's copy: hidden values included) are given, as `{ code: "locked", key }` or
    /// `{ code: "setting", key, expected }` ([`crate::exercise::conditions`]); `null` when it is.
    pub fn refusal(&self, index: usize, params: JsValue) -> Result<JsValue, JsError> {
        let now = |k: &str| match Reflect::get(&params, &JsValue::from_str(k)) {
            Ok(v) if v.as_f64().is_some() => Now::Number(v.as_f64().unwrap_or(f64::NAN)),
            Ok(v) if v.as_string().is_some() => Now::Text(v.as_string().unwrap_or_default()),
            Ok(v) if v.as_bool().is_some() => Now::Toggle(v.as_bool().unwrap_or(false)),
            _ => Now::Missing,
        };
        to_js(&self.conditions.refusal(&self.exercise, index, now))
    }

    /// Whether `score` points pass, at the one pass mark of the page and the gradebook: the
    /// LMS's `mastery` share where it gives one from 0 to 1, else the file's.
    pub fn passed(&self, score: f64, mastery: Option<f64>) -> bool {
        self.exercise.passed_at(score, mastery)
    }

    /// That pass mark, a share from 0 to 1 ([`Exercise::pass_share`]).
    #[wasm_bindgen(js_name = passShare)]
    pub fn pass_share(&self, mastery: Option<f64>) -> f64 {
        self.exercise.pass_share(mastery)
    }

    /// `[low, high]`: the numbers a right response to task `index` lies in, its output or
    /// parameter reading `value` ([`crate::exercise::Task::range`]); `null` for a choice.
    pub fn range(&self, index: usize, value: f64) -> Option<Vec<f64>> {
        let (low, high) = self.exercise.tasks.get(index)?.range(value)?;
        Some(vec![low, high])
    }

    /// The keys the file locks (hidden ones included): a saved record's lab values for them
    /// are not applied, nor saved (issue 32).
    pub fn locked(&self) -> Vec<String> {
        self.conditions
            .locked
            .iter()
            .map(|(k, _)| k.to_string())
            .collect()
    }

    /// The parameter keys the file hides: the player sends their values to the lab by message
    /// once it has loaded, so that they are not in the frame's address (issue 32).
    pub fn hidden(&self) -> Vec<String> {
        crate::views::Hide::from_query(&self.exercise.lab)
            .params
            .iter()
            .map(|k| k.to_string())
            .collect()
    }
}
