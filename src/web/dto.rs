//! What crosses to JS: plain serialisable views of the tables, params, outputs and curves, all
//! derived from the rows of [`crate::params::PARAMS`] and [`crate::report::OUTPUTS`].
//!
//! Field names are the scripting API's (`window.tabletSim.getState()`), documented in the README.

use std::cell::RefCell;

use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;

use crate::i18n::{self, Args, Catalogue};

use crate::contact::{LoadTest, Shape};
use crate::model::State;
use crate::params::{Group, Kind, Notice, Params, Value, PARAMS, SHELL_KEYS};
use crate::report::{Out, Section, OUTPUTS};

thread_local! {
    /// The page's language ([`set_catalogue`]); empty: English.
    static CATALOGUE: RefCell<Catalogue> = RefCell::new(Catalogue::default());
}

/// Sets the language of the views' labels (the schema, readouts, spoken parts and charts).
/// The state's `outputs`, `params` and notices' `message` stay English (the scripting API's).
pub fn set_catalogue(catalogue: Catalogue) {
    CATALOGUE.with(|c| *c.borrow_mut() = catalogue);
}

/// The text of catalogue id `id` in the page's language, or `en`.
pub fn tr(id: &str, en: &'static str) -> &'static str {
    CATALOGUE.with(|c| c.borrow().get(id, en))
}

/// A row's label for a shape in a test, in the page's language.
fn output_label(o: &crate::report::OutputSpec, shape: Shape, test: LoadTest) -> &'static str {
    let (id, english) = i18n::output_label_for(o, shape, test);
    tr(&id, english)
}

#[derive(Serialize)]
pub struct ParamRow {
    pub key: &'static str,
    pub label: &'static str,
    pub unit: &'static str,
    pub kind: &'static str,
    pub group: &'static str,
    pub essential: bool,
    pub help: &'static str,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub step: Option<f64>,
    pub log: bool,
    pub integer: bool,
    pub choices: Vec<Choice>,
    /// The shapes whose model reads it.
    pub shapes: Vec<&'static str>,
    /// The tests (`axial`, `diametral`) whose model reads it (round tablets).
    pub tests: Vec<&'static str>,
    /// What a change recomputes: `curves`, `state` or `view` (camera only).
    pub effect: &'static str,
    /// A force: its slider spans the state's `outputs.force_max_n`, not `min … max`.
    pub force: bool,
}

#[derive(Serialize)]
pub struct Choice {
    pub id: &'static str,
    pub label: &'static str,
}

fn param_table() -> Vec<ParamRow> {
    PARAMS
        .iter()
        .map(|s| {
            let (kind, min, max, step, log, integer, choices) = match s.kind {
                Kind::Number {
                    min,
                    max,
                    step,
                    log,
                    integer,
                } => (
                    "number",
                    Some(min),
                    Some(max),
                    Some(step),
                    log,
                    integer,
                    Vec::new(),
                ),
                Kind::Choice(c) => (
                    "choice",
                    None,
                    None,
                    None,
                    false,
                    false,
                    c.iter()
                        .map(|&(id, label)| Choice {
                            id,
                            label: tr(&i18n::param_choice(s.key, id), label),
                        })
                        .collect(),
                ),
                Kind::Toggle => ("toggle", None, None, None, false, false, Vec::new()),
            };
            ParamRow {
                key: s.key,
                label: tr(&i18n::param_label(s.key), s.label),
                unit: tr(&i18n::param_unit(s.key), s.unit),
                kind,
                group: s.group.id(),
                essential: s.essential,
                help: tr(&i18n::param_help(s.key), s.help),
                min,
                max,
                step,
                log,
                integer,
                choices,
                shapes: s.shapes.iter().map(|sh| sh.id()).collect(),
                tests: s.tests.iter().map(|t| t.id()).collect(),
                effect: match s.effect {
                    crate::params::Effect::Curves => "curves",
                    crate::params::Effect::State => "state",
                    crate::params::Effect::View => "view",
                },
                force: s.force,
            }
        })
        .collect()
}

#[derive(Serialize)]
pub struct GroupRow {
    pub id: &'static str,
    pub title: &'static str,
    /// Whether the page builds controls for its rows.
    pub controls: bool,
}

#[derive(Serialize)]
pub struct ShellKeyRow {
    pub key: &'static str,
    pub help: &'static str,
}

#[derive(Serialize)]
pub struct OutputRow {
    pub key: String,
    pub name: &'static str,
    pub unit: &'static str,
    pub label_sphere: &'static str,
    pub label_cylinder: &'static str,
    pub label_biconvex: &'static str,
    /// The label in the diametral test (the shape's label where the row has none of its own).
    pub label_diametral: Option<&'static str>,
    /// The tests (`axial`, `diametral`) whose readouts list it.
    pub tests: Vec<&'static str>,
    pub section: &'static str,
    pub csv: bool,
    pub essential: bool,
    pub digits: u8,
    pub shapes: Vec<&'static str>,
}

/// The tables the shell builds its controls, readouts and link handling from.
#[derive(Serialize)]
pub struct Schema {
    pub params: Vec<ParamRow>,
    pub groups: Vec<GroupRow>,
    pub shell_keys: Vec<ShellKeyRow>,
    pub outputs: Vec<OutputRow>,
}

fn section_id(s: Section) -> &'static str {
    match s {
        Section::Readouts => "readouts",
        Section::Coefficients => "coefficients",
        Section::Data => "data",
    }
}

pub fn schema() -> Schema {
    Schema {
        params: param_table(),
        groups: Group::ALL
            .iter()
            .map(|g| GroupRow {
                id: g.id(),
                title: tr(&i18n::group_title(g.id()), g.title()),
                controls: g.has_controls(),
            })
            .collect(),
        shell_keys: SHELL_KEYS
            .iter()
            .map(|k| ShellKeyRow {
                key: k.key,
                help: k.help,
            })
            .collect(),
        outputs: OUTPUTS
            .iter()
            .map(|o| OutputRow {
                key: o.key(),
                name: o.name,
                unit: o.unit.symbol(),
                label_sphere: output_label(o, Shape::Sphere, LoadTest::Axial),
                label_cylinder: output_label(o, Shape::Cylinder, LoadTest::Axial),
                label_biconvex: output_label(o, Shape::Biconvex, LoadTest::Axial),
                label_diametral: o
                    .diametral
                    .map(|_| output_label(o, Shape::Cylinder, LoadTest::Diametral)),
                tests: o.tests.iter().map(|t| t.id()).collect(),
                section: section_id(o.section),
                csv: o.csv,
                essential: o.essential,
                digits: o.digits,
                shapes: o.shapes.iter().map(|s| s.id()).collect(),
            })
            .collect(),
    }
}

/// Params under their URL keys, typed (numbers as numbers, toggles as booleans), in table order.
pub struct ParamsView<'a>(pub &'a Params);

impl Serialize for ParamsView<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(PARAMS.len()))?;
        for s in PARAMS {
            match s.get(self.0) {
                Value::Number(v) => map.serialize_entry(s.key, &v)?,
                Value::Choice(id) => map.serialize_entry(s.key, id)?,
                Value::Toggle(b) => map.serialize_entry(s.key, &b)?,
            }
        }
        map.end()
    }
}

/// Every output under its API key; the coefficients nested as `coefficients`; the warnings.
pub struct OutputsView<'a>(pub &'a State);

struct Coefficients<'a>(&'a State);

impl Serialize for Coefficients<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(None)?;
        for o in OUTPUTS
            .iter()
            .filter(|o| o.section == Section::Coefficients)
        {
            map.serialize_entry(&o.key(), &(o.value)(self.0))?;
        }
        map.end()
    }
}

impl Serialize for OutputsView<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let s = self.0;
        let mut map = serializer.serialize_map(None)?;
        for o in OUTPUTS
            .iter()
            .filter(|o| o.section != Section::Coefficients)
        {
            map.serialize_entry(&o.key(), &(o.value)(s))?;
        }
        map.serialize_entry("coefficients", &Coefficients(s))?;
        // The batch's breaking forces and summary (issue 14), `null` without a batch.
        map.serialize_entry("batch", &s.batch)?;
        let warnings: Vec<WarningView> = s
            .warnings
            .iter()
            .map(|w| WarningView {
                id: w.id(),
                message: w.message(),
                args: w.args(),
                concerns: w.concerns(),
                flag: w.flag(),
            })
            .collect();
        map.serialize_entry("warnings", &warnings)?;
        map.end()
    }
}

#[derive(Serialize)]
pub struct WarningView {
    pub id: &'static str,
    /// In English; the page says `warning.<id>.message` of its catalogue with `args`.
    pub message: String,
    pub args: Args,
    /// The output keys whose readouts it flags.
    pub concerns: &'static [&'static str],
    /// The mark beside a flagged readout.
    pub flag: &'static str,
}

/// A readout as the page lists it: the row's label for this shape and the value (its unit,
/// digits, section and embed flag are the row's, in [`schema`]).
#[derive(Serialize)]
pub struct ReadoutView {
    pub key: String,
    pub label: &'static str,
    /// A number, a text value's id, or `null` where undefined for this state.
    pub value: Out,
    /// How a text value reads (`elastic–plastic`); `null` for numbers.
    pub text: Option<&'static str>,
}

/// The readouts of a state, in table order: the rows of the readout and coefficient sections
/// that apply to its shape.
pub fn readouts(s: &State) -> Vec<ReadoutView> {
    OUTPUTS
        .iter()
        .filter(|o| o.section != Section::Data && o.applies(s))
        .map(|o| {
            let value = (o.value)(s);
            let text = match value {
                Out::Text { id, label } => Some(tr(&i18n::output_text(o.name, id), label)),
                Out::Flag { label, .. } => Some(tr(&i18n::output_text(o.name, label), label)),
                _ => None,
            };
            ReadoutView {
                key: o.key(),
                label: output_label(o, s.shape, s.test),
                value,
                text,
            }
        })
        .collect()
}

#[derive(Serialize)]
pub struct NoticeView {
    pub key: String,
    /// In English; the page says `notice.<code>` of its catalogue with `args`.
    pub message: String,
    pub code: &'static str,
    pub args: Args,
}

impl From<&Notice> for NoticeView {
    fn from(n: &Notice) -> Self {
        NoticeView {
            key: n.key.clone(),
            message: n.message.clone(),
            code: n.code.id(),
            args: n.args.clone(),
        }
    }
}
