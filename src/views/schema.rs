//! The tables the shell builds its controls, readouts and link handling from, in the language
//! of a catalogue: parameter rows, groups, shell keys, output rows (`lab.schema()`).

use serde::Serialize;

use crate::contact::{LoadTest, Shape};
use crate::i18n::{
    group_title, output_label_for, param_choice, param_help, param_label, param_unit, Catalogue,
};
use crate::params::{Effect, Group, Kind, PARAMS, SHELL_KEYS};
use crate::report::{OutputSpec, Section, OUTPUTS};

use super::applies::ui_text;
use super::screens::{places, Place, Screen, ScreenRow};

/// A row's label for a shape in a test, in the language of `catalogue`.
pub fn output_label<'a>(
    o: &OutputSpec,
    shape: Shape,
    test: LoadTest,
    catalogue: &'a Catalogue,
) -> &'a str {
    let (id, english) = output_label_for(o, shape, test);
    catalogue.get(&id, english)
}

#[derive(Serialize)]
pub struct ParamRow<'a> {
    pub key: &'static str,
    pub label: &'a str,
    pub unit: &'a str,
    pub kind: &'static str,
    pub group: &'static str,
    pub essential: bool,
    pub help: &'a str,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub step: Option<f64>,
    pub log: bool,
    pub integer: bool,
    pub choices: Vec<Choice<'a>>,
    /// The shapes whose model reads it.
    pub shapes: Vec<&'static str>,
    /// The tests (`axial`, `diametral`) whose model reads it (round tablets).
    pub tests: Vec<&'static str>,
    /// What a change recomputes: `curves`, `state` or `view` (camera only).
    pub effect: &'static str,
    /// A force: its slider spans the state's `outputs.force_max_n`, not `min … max`.
    pub force: bool,
    /// The keys a `lock=` of this key locks too ([`super::applies::lock_implies`]).
    pub locks: Vec<&'static str>,
    /// A change of it reloads the material: a lock keeps the locked keys at their values.
    pub reloads_material: bool,
    /// Where each task screen puts it (`basic`, `advanced`, `hidden`), in the order of
    /// `screens`.
    pub places: Vec<Place>,
}

#[derive(Serialize)]
pub struct Choice<'a> {
    pub id: &'static str,
    pub label: &'a str,
}

fn param_table<'a>(catalogue: &'a Catalogue) -> Vec<ParamRow<'a>> {
    let tr = |id: &str, english: &'static str| -> &'a str { catalogue.get(id, english) };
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
                            label: tr(&param_choice(s.key, id), label),
                        })
                        .collect(),
                ),
                Kind::Toggle => ("toggle", None, None, None, false, false, Vec::new()),
            };
            ParamRow {
                key: s.key,
                label: tr(&param_label(s.key), s.label),
                unit: tr(&param_unit(s.key), s.unit),
                kind,
                group: s.group.id(),
                essential: s.essential,
                help: tr(&param_help(s.key), s.help),
                min,
                max,
                step,
                log,
                integer,
                choices,
                shapes: s.shapes.iter().map(|sh| sh.id()).collect(),
                tests: s.tests.iter().map(|t| t.id()).collect(),
                effect: match s.effect {
                    Effect::Curves => "curves",
                    Effect::State => "state",
                    Effect::View => "view",
                },
                force: s.force,
                locks: super::applies::lock_implies(s),
                reloads_material: super::applies::MATERIAL_CHOICES.contains(&s.key),
                places: places(s),
            }
        })
        .collect()
}

#[derive(Serialize)]
pub struct GroupRow<'a> {
    pub id: &'static str,
    pub title: &'a str,
    /// Whether the page builds controls for its rows.
    pub controls: bool,
}

#[derive(Serialize)]
pub struct ShellKeyRow {
    pub key: &'static str,
    pub help: &'static str,
}

#[derive(Serialize)]
pub struct OutputRow<'a> {
    pub key: &'static str,
    pub name: &'static str,
    pub unit: &'static str,
    pub label_sphere: &'a str,
    pub label_cylinder: &'a str,
    pub label_biconvex: &'a str,
    /// The label in the diametral test (the shape's label where the row has none of its own).
    pub label_diametral: Option<&'a str>,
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
pub struct Schema<'a> {
    pub params: Vec<ParamRow<'a>>,
    pub groups: Vec<GroupRow<'a>>,
    pub shell_keys: Vec<ShellKeyRow>,
    pub outputs: Vec<OutputRow<'a>>,
    /// The task screens, in the tab bar's order.
    pub screens: Vec<ScreenRow<'a>>,
    /// The tablets "Test a batch" crushes when the link sets none.
    pub batch_default: usize,
}

fn section_id(s: Section) -> &'static str {
    match s {
        Section::Readouts => "readouts",
        Section::Coefficients => "coefficients",
        Section::Data => "data",
    }
}

/// The schema in the language of `catalogue`.
pub fn schema<'a>(catalogue: &'a Catalogue) -> Schema<'a> {
    let tr = |id: &str, english: &'static str| -> &'a str { catalogue.get(id, english) };
    let output_label = |o: &OutputSpec, shape, test| output_label(o, shape, test, catalogue);
    Schema {
        params: param_table(catalogue),
        groups: Group::ALL
            .iter()
            .map(|g| GroupRow {
                id: g.id(),
                title: tr(&group_title(g.id()), g.title()),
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
        screens: Screen::ALL
            .iter()
            .map(|s| ScreenRow {
                id: s.id(),
                title: ui_text(catalogue, s.text_ids().0),
                intro: ui_text(catalogue, s.text_ids().1),
                choices: s.choices(),
            })
            .collect(),
        batch_default: crate::contact::PHARMACOPOEIA_BATCH,
    }
}
