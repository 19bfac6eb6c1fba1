//! What a check needs of the lab to count (issue 32): the values the exercise's link locks are
//! still the lab's (a dropped file, a saved record or another tool may have moved one), and a
//! reach task is met in the test and on the shape the link sets ("shorten by 0.020 mm" checked
//! in the breaking test said "Reached"). The player asks before every check and on resume
//! (`ExerciseFile.refusal` of src/web/exercise.rs); the rule is here, natively tested in tests/exercise.rs.

use serde::Serialize;

use super::{Exercise, Kind};
use crate::params::{key, parse_query, spec, Kind as ParamKind, Value};
use crate::views::{Hide, Lock};

/// Why a check is not graded. The student reads it by the control's label (the parameter
/// table's English; the player shows the lab's catalogue's where it has one), not by its key.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "code", rename_all = "snake_case")]
pub enum Refusal {
    /// A value the exercise locks (or hides) is not the exercise's.
    Locked {
        key: &'static str,
        label: &'static str,
    },
    /// A reach task checked in another test, or on another shape, than the exercise's.
    Setting {
        key: &'static str,
        label: &'static str,
        expected: &'static str,
        expected_label: &'static str,
    },
}

impl Refusal {
    fn locked(key: &'static str) -> Refusal {
        Refusal::Locked {
            key,
            label: spec(key).map_or(key, |s| s.label),
        }
    }

    fn setting(key: &'static str, expected: &'static str) -> Refusal {
        let s = spec(key);
        let expected_label = match s.map(|s| &s.kind) {
            Some(ParamKind::Choice(choices)) => choices
                .iter()
                .find(|(id, _)| *id == expected)
                .map_or(expected, |(_, l)| *l),
            _ => expected,
        };
        Refusal::Setting {
            key,
            label: s.map_or(key, |s| s.label),
            expected,
            expected_label,
        }
    }
}

/// A lab parameter as the player reads it from the lab's state.
#[derive(Clone, Debug, PartialEq)]
pub enum Now {
    Number(f64),
    Text(String),
    Toggle(bool),
    Missing,
}

/// What an exercise's lab must hold for a check to count, read from its link once (the player
/// asks on every lab change for each live task: issue 32 had the file parsed each time).
#[derive(Clone, Debug, PartialEq)]
pub struct Conditions {
    /// The keys the link locks, hidden ones included (`hide=` locks what it hides), with their
    /// values as the link sets it.
    pub locked: Vec<(&'static str, Value)>,
    /// The test and the shape a reach task is met in: the link's.
    pub setting: Vec<(&'static str, &'static str)>,
}

impl Exercise {
    /// The conditions of this exercise's lab ([`Conditions`]).
    pub fn conditions(&self) -> Conditions {
        let (params, _) = parse_query(&self.lab);
        let hide = Hide::from_query(&self.lab);
        let value = |k: &str| spec(k).map(|s| (s.key, s.get(&params)));
        Conditions {
            locked: Lock::from_query(&self.lab, &hide)
                .keys
                .iter()
                .filter_map(|(k, _)| value(k))
                .collect(),
            setting: [key::TEST, key::SHAPE]
                .into_iter()
                .filter_map(|k| match value(k)? {
                    (key, Value::Choice(id)) => Some((key, id)),
                    _ => None,
                })
                .collect(),
        }
    }

    /// The keys the exercise's link locks, with their values ([`Conditions::locked`]).
    pub fn locked_values(&self) -> Vec<(&'static str, Value)> {
        self.conditions().locked
    }

    /// Why a check of task `index` is not to be graded in a lab whose parameters read `now`
    /// (by key), or `None` when it is ([`Conditions::refusal`]).
    pub fn refusal(&self, index: usize, now: impl Fn(&str) -> Now) -> Option<Refusal> {
        self.conditions().refusal(self, index, now)
    }
}

impl Conditions {
    /// Why a check of task `index` of `exercise` is not to be graded in a lab whose parameters
    /// read `now` (by key), or `None` when it is.
    pub fn refusal(
        &self,
        exercise: &Exercise,
        index: usize,
        now: impl Fn(&str) -> Now,
    ) -> Option<Refusal> {
        if let Some((key, _)) = self.locked.iter().find(|(k, v)| !same(v, &now(k))) {
            return Some(Refusal::locked(key));
        }
        let Kind::Reach { .. } = exercise.tasks.get(index)?.kind else {
            return None;
        };
        self.setting
            .iter()
            .find(|(k, id)| !same(&Value::Choice(id), &now(k)))
            .map(|&(key, expected)| Refusal::setting(key, expected))
    }
}

/// Whether the lab's `now` is the link's `value`: a number to 1e-9 of itself (the page's state
/// carries the parsed number, a message's copy may round-trip it).
fn same(value: &Value, now: &Now) -> bool {
    match (value, now) {
        (Value::Number(a), Now::Number(b)) => (a - b).abs() <= 1e-9 * a.abs().max(b.abs()),
        (Value::Choice(a), Now::Text(b)) => a == b,
        (Value::Toggle(a), Now::Toggle(b)) => a == b,
        _ => false,
    }
}
