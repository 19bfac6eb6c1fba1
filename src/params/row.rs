//! The parameter table's row type: a row's kind of control, group, what a change makes stale,
//! its typed value and its accessor on [`Params`] (the rows themselves: `table.rs`).

use crate::contact::{LoadTest, Preset, Shape};

use super::Params;

/// What kind of control a parameter gets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// A number with a slider and a typed field. `log`: the slider moves on a log scale;
    /// `integer`: only whole numbers are valid.
    Number {
        min: f64,
        max: f64,
        step: f64,
        log: bool,
        integer: bool,
    },
    /// One of a few named choices: `(id, label)`.
    Choice(&'static [(&'static str, &'static str)]),
    /// On or off, encoded as `1` / `0`.
    Toggle,
}

/// Which part of the page a control belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    Material,
    Load,
    Model,
    View,
    /// State of the load–unload animation: in the share link, not a control of its own.
    Play,
    /// The breaking-force test of a batch of tablets (issue 14).
    Batch,
}

impl Group {
    pub const ALL: [Group; 6] = [
        Group::Material,
        Group::Load,
        Group::Model,
        Group::View,
        Group::Play,
        Group::Batch,
    ];

    pub fn id(self) -> &'static str {
        match self {
            Group::Material => "material",
            Group::Load => "load",
            Group::Model => "model",
            Group::View => "view",
            Group::Play => "play",
            Group::Batch => "batch",
        }
    }

    /// The legend of the group's fieldset.
    pub fn title(self) -> &'static str {
        match self {
            Group::Material => "Material",
            Group::Load => "Load",
            Group::Model => "Model",
            Group::View => "View",
            Group::Play => "Play a crush",
            Group::Batch => "Test a batch",
        }
    }

    /// Whether the page builds controls for the group's rows (the play state has its own).
    pub fn has_controls(self) -> bool {
        self != Group::Play
    }
}

/// What a change of a parameter makes stale.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Effect {
    /// The theory curves (and so the state): the material and the model.
    Curves,
    /// The state at the current force and the mesh, not the curves.
    State,
    /// The camera only: nothing is recomputed, the view is redrawn.
    View,
}

/// A parameter's value, typed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Number(f64),
    /// The id of a choice.
    Choice(&'static str),
    Toggle(bool),
}

/// How a row reads and writes its field of [`Params`]. A choice's setter ignores an id that is
/// not one of the row's choices (the parser has refused it already, with a notice).
#[derive(Clone, Copy, Debug)]
pub enum Access {
    Number(fn(&Params) -> f64, fn(&mut Params, f64)),
    Choice(fn(&Params) -> &'static str, fn(&mut Params, &str)),
    Toggle(fn(&Params) -> bool, fn(&mut Params, bool)),
}

/// One row of the parameter table.
#[derive(Clone, Copy, Debug)]
pub struct Spec {
    /// URL query key, also the scripting API key.
    pub key: &'static str,
    pub label: &'static str,
    pub unit: &'static str,
    pub kind: Kind,
    pub group: Group,
    /// Shown in embed mode too.
    pub essential: bool,
    pub help: &'static str,
    /// The shapes whose model reads it (the page greys it out for the others).
    pub shapes: &'static [Shape],
    /// The tests whose model reads it (for round tablets; spheres are always axial).
    pub tests: &'static [LoadTest],
    pub effect: Effect,
    /// Its value in a Table 1 preset: set for the material rows, which a newly chosen preset or
    /// shape replaces.
    pub preset: Option<fn(&Preset) -> Value>,
    /// A force whose upper limit depends on the material ([`super::force_limit_n`]): parsed after the
    /// material and the model, within `0 ..= force_limit_n`.
    pub force: bool,
    /// Left out of the share link while at this value: the value a link without the key
    /// gets, so links written before the key existed stay as they were.
    pub omit: Option<Value>,
    pub access: Access,
}

impl Spec {
    pub fn get(&self, p: &Params) -> Value {
        match self.access {
            Access::Number(get, _) => Value::Number(get(p)),
            Access::Choice(get, _) => Value::Choice(get(p)),
            Access::Toggle(get, _) => Value::Toggle(get(p)),
        }
    }

    /// Writes a value of the row's own kind (others are ignored).
    pub fn set(&self, p: &mut Params, v: Value) {
        match (self.access, v) {
            (Access::Number(_, set), Value::Number(x)) => set(p, x),
            (Access::Choice(_, set), Value::Choice(id)) => set(p, id),
            (Access::Toggle(_, set), Value::Toggle(b)) => set(p, b),
            _ => {}
        }
    }

    /// The value as the query encodes it. Numbers use Rust's shortest round-trip formatting,
    /// so decoding the query gives back exactly the same `f64`; in exponent form where the plain
    /// one would be long (`1e-320`, not 322 characters).
    pub fn text(&self, p: &Params) -> String {
        match self.get(p) {
            Value::Number(x) => {
                let plain = x.to_string();
                let exp = format!("{x:e}");
                if plain.len() > 20 && exp.len() < plain.len() {
                    exp
                } else {
                    plain
                }
            }
            Value::Choice(id) => id.to_string(),
            Value::Toggle(b) => if b { "1" } else { "0" }.to_string(),
        }
    }

    /// Whether the row is a material value (a preset supplies it).
    pub fn is_material(&self) -> bool {
        self.preset.is_some()
    }
}
