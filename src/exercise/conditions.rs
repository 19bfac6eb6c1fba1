//! What a check needs of the lab to count (issue 32): the values the exercise's link locks are
//! still the lab's (a dropped file, a saved record or another tool may have moved one), and a
//! reach task is met in the test and on the shape the link sets ("shorten by 0.020 mm" checked
//! in the breaking test said "Reached"). The player asks before every check and on resume
//! (`gradeRefusal` of src/web); the rule is here, natively tested in tests/exercise.rs.

use serde::Serialize;

use super::{Exercise, Kind};
use crate::params::{key, parse_query, spec, Value};
use crate::views::{Hide, Lock};

/// Why a check is not graded.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "code", rename_all = "snake_case")]
pub enum Refusal {
    /// A value the exercise locks (or hides) is not the exercise's.
    Locked { key: &'static str },
    /// A reach task checked in another test, or on another shape, than the exercise's.
    Setting {
        key: &'static str,
        expected: &'static str,
    },
}

/// A lab parameter as the player reads it from the lab's state.
#[derive(Clone, Debug, PartialEq)]
pub enum Now {
    Number(f64),
    Text(String),
    Toggle(bool),
    Missing,
}

impl Exercise {
    /// The keys the exercise's link locks, hidden ones included (`hide=` locks what it hides),
    /// each with its value as the link sets it.
    pub fn locked_values(&self) -> Vec<(&'static str, Value)> {
        let (params, _) = parse_query(&self.lab);
        let hide = Hide::from_query(&self.lab);
        Lock::from_query(&self.lab, &hide)
            .keys
            .iter()
            .filter_map(|(k, _)| spec(k).map(|s| (*k, s.get(&params))))
            .collect()
    }

    /// Why a check of task `index` is not to be graded in a lab whose parameters read `now`
    /// (by key), or `None` when it is.
    pub fn refusal(&self, index: usize, now: impl Fn(&str) -> Now) -> Option<Refusal> {
        if let Some((key, _)) = self
            .locked_values()
            .into_iter()
            .find(|(k, v)| !same(v, &now(k)))
        {
            return Some(Refusal::Locked { key });
        }
        let Kind::Reach { .. } = self.tasks.get(index)?.kind else {
            return None;
        };
        let (params, _) = parse_query(&self.lab);
        [key::TEST, key::SHAPE].into_iter().find_map(|k| {
            let expected = spec(k)?.get(&params);
            match expected {
                Value::Choice(id) if !same(&expected, &now(k)) => Some(Refusal::Setting {
                    key: spec(k)?.key,
                    expected: id,
                }),
                _ => None,
            }
        })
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
