//! What applies to a state, for the shell to show rather than derive: the panels (the batch of
//! the breaking-force test, its CSV), Play's mode, default maximum and sentences, the line under
//! the readouts, the pinned curve's law, the energy line, the explanation's topics and the
//! controls that do not apply (and why). Plus the lock groups of the parameter table: which keys
//! a locked key locks too. Pure: params, state and catalogue in, a serialisable view out.
//!
//! The texts are [`UI_TEXTS`]' (their one English home), given in the catalogue's language as a
//! template with arguments: the page fills them with numbers in its own format.

use crate::params::key;
use std::collections::BTreeMap;

use serde::Serialize;

use crate::contact::{LoadTest, Shape, YieldConvention};
use crate::i18n::{param_choice, Catalogue, UI_TEXTS};
use crate::model::State;
use crate::params::{spec, Kind, Params, Spec, PARAMS};
use crate::text::{decimal_digits, Arg, Args};
use crate::units::Unit;

/// A text of [`UI_TEXTS`] in the catalogue's language, `{name}`s still to fill from `args`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Text {
    pub id: &'static str,
    pub template: String,
    pub args: Args,
}

/// A text of [`UI_TEXTS`] in the language of `catalogue` (the id where it has none).
pub fn ui_text<'a>(catalogue: &'a Catalogue, id: &'static str) -> &'a str {
    let english = UI_TEXTS
        .iter()
        .find(|(k, _)| *k == id)
        .map_or(id, |(_, t)| t);
    catalogue.get(id, english)
}

impl Text {
    pub fn new(catalogue: &Catalogue, id: &'static str, args: Vec<(&'static str, Arg)>) -> Text {
        Text {
            id,
            template: ui_text(catalogue, id).to_string(),
            args: args.into(),
        }
    }

    /// The text with its arguments in English number format (tests, the scripting API).
    pub fn render(&self) -> String {
        crate::text::render(&self.template, &self.args)
    }
}

/// A point marked on the first chart: its force (N) and displacement (mm), and its label.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Mark {
    pub force_n: f64,
    pub displacement_mm: f64,
    pub label: Option<Text>,
}

/// The yield point's marks ([`Applies::yield_marks`]).
fn yield_marks(state: &State, c: &Catalogue) -> Vec<Mark> {
    let (Some(fy), Some(wy)) = (state.yield_force_n, state.yield_displacement_mm) else {
        return Vec::new();
    };
    let label = Text::new(c, "ui.chart_yield", vec![("force", quantity(fy, Unit::N))]);
    let mut marks = vec![Mark {
        force_n: fy,
        displacement_mm: wy,
        label: Some(label),
    }];
    if let Some(onset) = state
        .plastic_onset_force_n
        .filter(|f| *f > fy * (1.0 + 1e-9))
    {
        marks.push(Mark {
            force_n: onset,
            displacement_mm: wy,
            label: None,
        });
    }
    marks
}

/// Why a control does not apply to a state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum NotUsed {
    /// Its row's model does not read it for this shape.
    Shape,
    /// Not in this test (a sphere is always loaded axially).
    Test,
    /// No contact law covers an imported shape (it is shown as a shape only).
    Imported,
}

/// Play a crush in this state.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Play {
    /// A diametral test only loads (a broken tablet is not unloaded); otherwise load, unload.
    pub loads_only: bool,
    /// The maximum force a crush goes to when none is typed (N): the breaking force rounded up
    /// (so it does break), else the current force, else half the slider's range; within the
    /// force limit, to 4 significant digits.
    pub default_max_force_n: f64,
    /// What the default is derived from (the material's values and the test), as an opaque
    /// key: a hash, so that a hidden material value is not in it. The shell writes the default
    /// again when it changes (a new material or test), and keeps a typed maximum while it does not.
    pub basis: String,
    /// The maximum of a crush when the link locks the force (`lock=F` or `unload`, the rows a
    /// crush sets): the author's force, the unloading's maximum when the state is unloaded,
    /// within the force limit. A locked crush goes from 0 to it and back and ends at the
    /// author's state again, so the locked values stay what the author set (README, "Prepared
    /// exercises"). `None` when that force is 0 (then `locked_off`), or where the link hides
    /// the force (the session runs the crush by positions: `Session::crush`).
    pub locked_max_force_n: Option<f64>,
    /// A locked crush's force is 0: there is no crush to play, and Play is off.
    pub locked_off: bool,
    /// What the status says before a crush.
    pub ready: Text,
    /// What it says at the end of a crush, in this (the end) state.
    pub end: Text,
}

/// What applies to a state (`state.ui` of the scripting API).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Applies {
    /// The panel of the breaking-force test of a batch (the `batch` row applies).
    pub batch_panel: bool,
    /// The batch CSV export: there is a batch.
    pub batch_csv: bool,
    /// The charts (and what only draws on them: a pinned curve, their PNG): a law gives the
    /// state's curves. Not for an elongated tablet, whose approach and contact width no
    /// published law gives, nor for an imported shape ([`super::StateView::with_import`]);
    /// their charts would be empty axes.
    pub charts: bool,
    pub play: Play,
    /// What a pinned curve of this state is: its preset, or the custom material.
    pub pin: Text,
    /// The law of a pinned curve of this state.
    pub law: Text,
    /// The explanation's words for the yield convention in use.
    pub convention: Text,
    /// The line under the readouts: which law gives these numbers.
    pub model_line: Text,
    /// The energy of the hysteresis loop, where the unloading law applies.
    pub energy_line: Option<Text>,
    /// Which tablet of the batch is under the platens and its strength, where one is (`tablet`
    /// > 0): a break then happens at that tablet's strength, not the slider's σ₀.
    pub batch_tablet: Option<Text>,
    /// The yield point's marks on the first chart (force–displacement): the yield force, and
    /// the plastic onset where it is another force (the printed Eq. 5's √2 jump); the first
    /// labelled. None where a law has no yield point, or the link hides it.
    pub yield_marks: Vec<Mark>,
    /// The explanation's sections (`data-topic`) that this state shows, in the page's order.
    pub topics: Vec<&'static str>,
    /// The controls that do not apply, by key, and why.
    pub not_used: BTreeMap<&'static str, NotUsed>,
    /// The task screen the state belongs to, those that admit it, what entering each changes.
    pub screens: super::screens::ScreensView,
}

/// `state.ui` as a change sends it (issue 20, "send across the boundary only what changed"):
/// the fields of `now` that differ from those of `sent`, the `ui` the page was last given; all
/// of them without one. A change of the force alone leaves most of what applies (screens,
/// controls, panels, topics, texts) as it was, and its conversion to JS, a boundary call per
/// field and string, is not paid again; the page merges the fields into the `ui` it has
/// (www/app.js `mergeState`).
pub struct AppliesSince<'a> {
    pub now: Applies,
    pub sent: Option<&'a Applies>,
}

impl Serialize for AppliesSince<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let (now, sent) = (&self.now, self.sent);
        let mut map = serializer.serialize_struct("Applies", 12)?;
        // Every field of [`Applies`], in its order (tests/state_delta.rs: the same JSON as the
        // derived one without `sent`).
        macro_rules! changed {
            ($($field:ident),*) => {
                $(if sent.is_none_or(|s| s.$field != now.$field) {
                    map.serialize_field(stringify!($field), &now.$field)?;
                } else {
                    map.skip_field(stringify!($field))?;
                })*
            };
        }
        changed!(
            batch_panel,
            batch_csv,
            charts,
            play,
            pin,
            law,
            convention,
            model_line,
            energy_line,
            batch_tablet,
            yield_marks,
            topics,
            not_used,
            screens
        );
        map.end()
    }
}

/// Why `spec` does not apply to these params, or `None` when it does.
pub fn not_used(spec: &Spec, params: &Params) -> Option<NotUsed> {
    if !spec.shapes.contains(&params.shape) {
        Some(NotUsed::Shape)
    } else if !spec.tests.contains(&params.effective_test()) {
        Some(NotUsed::Test)
    } else {
        None
    }
}

/// Whether the row `key` applies to these params.
fn row_applies(key: &str, params: &Params) -> bool {
    spec(key).is_some_and(|s| not_used(s, params).is_none())
}

/// `x` > 0 rounded up to 4 significant figures (a crush to it reaches `x`).
fn round_up_4(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return x;
    }
    let unit = 10f64.powi(x.log10().floor() as i32 - 3);
    decimal_digits((x / unit - 1e-9).ceil() * unit, 4)
}

fn quantity(number: f64, unit: Unit) -> Arg {
    Arg::Quantity {
        number,
        unit: unit.symbol(),
    }
}

/// The material and the test of `params` as one key ([`Play::basis`]): the material rows'
/// values and the test that applies, as the link writes them.
fn play_basis(params: &Params) -> String {
    let material = PARAMS
        .iter()
        .filter(|s| s.is_material())
        .map(|s| s.text(params));
    let text = material
        .chain(std::iter::once(params.effective_test().id().to_string()))
        .collect::<Vec<_>>()
        .join("|");
    crate::text::opaque_key(&text)
}

/// [`Play::locked_max_force_n`]: the author's crush maximum, the larger of `F` and `unload`
/// (an unloaded state was crushed to `unload`; an `unload` below `F` is no unloading).
fn locked_max_force_n(params: &Params, state: &State) -> Option<f64> {
    let fmax = params
        .force_n
        .max(params.unload_from_n)
        .min(state.force_limit_n);
    (fmax.is_finite() && fmax > 0.0).then_some(fmax)
}

/// The outputs (API keys) whose values a state's sentence of id `id` says in its numbers: a
/// page that hides one masks them (`hide=`, [`super::hide::Hide::mask_text`]). The sentences of
/// [`play`] and [`energy_line`], in the order of their arguments there.
pub fn says(id: &str) -> &'static [&'static str] {
    match id {
        "ui.play_broken" => &["breaking_force_n", "broken_at_n"],
        "ui.play_holds" => &["force_n", "breaking_force_n"],
        "ui.play_unloaded_sphere" => &["displacement_mm", "energy_absorbed_nmm"],
        "ui.energy_loop" | "ui.energy_would" => {
            &["energy_absorbed_nmm", "residual_displacement_mm"]
        }
        "ui.batch_tablet_line" => &["tablet_strength_mpa"],
        _ => &[],
    }
}

fn play(params: &Params, state: &State, c: &Catalogue) -> Play {
    let loads_only = state.test == LoadTest::Diametral;
    let fmax = match state.breaking_force_n.filter(|_| loads_only) {
        Some(fb) => round_up_4(fb),
        None if params.force_n > 0.0 => params.force_n,
        None => state.force_max_n / 2.0,
    };
    let ready = if loads_only {
        "ui.play_ready_diametral"
    } else {
        "ui.play_ready"
    };
    let end = match (loads_only, state.shape, &state.unloading) {
        (true, _, _) if state.broken => Text::new(
            c,
            "ui.play_broken",
            vec![(
                "force",
                quantity(state.breaking_force_n.unwrap_or(0.0), Unit::N),
            )],
        ),
        (true, _, _) => Text::new(
            c,
            "ui.play_holds",
            vec![
                ("force", quantity(state.force_n, Unit::N)),
                (
                    "breaking",
                    quantity(state.breaking_force_n.unwrap_or(0.0), Unit::N),
                ),
            ],
        ),
        // The unloading law (science.md §3.7) is the sphere's (the `unload` row).
        (false, _, Some(u)) if row_applies(key::UNLOAD, params) => Text::new(
            c,
            "ui.play_unloaded_sphere",
            vec![
                ("displacement", quantity(state.displacement_mm, Unit::Mm)),
                ("energy", quantity(u.energy_absorbed_nmm, Unit::Nmm)),
            ],
        ),
        (false, Shape::Cylinder, _) => Text::new(c, "ui.play_unloaded_cylinder", vec![]),
        (false, _, _) => Text::new(c, "ui.play_unloaded_biconvex", vec![]),
    };
    Play {
        loads_only,
        default_max_force_n: decimal_digits(fmax.min(state.force_limit_n), 4),
        basis: play_basis(params),
        locked_max_force_n: locked_max_force_n(params, state),
        locked_off: locked_max_force_n(params, state).is_none(),
        ready: Text::new(c, ready, vec![]),
        end,
    }
}

/// The label of choice `id` of the row `key`, in the catalogue's language (the schema's).
fn choice_label<'c>(key: &str, id: &str, c: &'c Catalogue) -> &'c str {
    let english = match spec(key).map(|s| &s.kind) {
        Some(Kind::Choice(choices)) => choices.iter().find(|(k, _)| *k == id).map(|(_, l)| *l),
        _ => None,
    };
    c.get(&param_choice(key, id), english.unwrap_or(""))
}

/// What a pinned curve or a kept batch is: its preset's label, or the custom material by shape
/// and E.
pub fn material(params: &Params, c: &Catalogue) -> Text {
    match params.preset {
        Some(id) => Text::new(
            c,
            "ui.pin_preset",
            vec![("preset", Arg::text(choice_label(key::PRESET, id, c)))],
        ),
        None => Text::new(
            c,
            "ui.pin_custom",
            vec![
                (
                    "shape",
                    Arg::text(choice_label(key::SHAPE, params.shape.id(), c).to_ascii_lowercase()),
                ),
                ("E", Arg::Number(params.youngs_modulus_mpa)),
            ],
        ),
    }
}

/// The pinned curve's law: the sphere law's convention (a biconvex crown's too) by its label,
/// Eq. 1, or the diametral test's stress formula.
fn law(params: &Params, state: &State, c: &Catalogue) -> Text {
    let label = choice_label(key::YIELD, params.yield_convention.id(), c);
    let convention = || vec![("convention", Arg::text(label))];
    match (state.test, state.shape) {
        (LoadTest::Diametral, Shape::Biconvex) => {
            Text::new(c, "ui.pin_law_diametral_biconvex", vec![])
        }
        (LoadTest::Diametral, Shape::Capsule | Shape::Oval) => {
            Text::new(c, "ui.pin_law_diametral_elongated", vec![])
        }
        (LoadTest::Diametral, _) => Text::new(c, "ui.pin_law_diametral", vec![]),
        (LoadTest::Axial, Shape::Cylinder) => Text::new(c, "ui.pin_law_cylinder", vec![]),
        (LoadTest::Axial, Shape::Biconvex) => Text::new(c, "ui.pin_law_crown", convention()),
        // Never axial (Shape::has_axial_law).
        (LoadTest::Axial, Shape::Capsule | Shape::Oval) => {
            Text::new(c, "ui.pin_law_diametral_elongated", vec![])
        }
        (LoadTest::Axial, Shape::Sphere) => Text::new(c, "ui.pin_law_sphere", convention()),
    }
}

/// The explanation's words for the convention in use.
fn convention(state: &State, c: &Catalogue) -> Text {
    let id = match state.convention {
        YieldConvention::Paper => "ui.explain_convention_paper",
        YieldConvention::Continuous => "ui.explain_convention_continuous",
    };
    Text::new(c, id, vec![])
}

fn model_line(state: &State, c: &Catalogue) -> Text {
    match (state.test, state.shape) {
        (LoadTest::Diametral, Shape::Biconvex) => {
            Text::new(c, "ui.model_diametral_biconvex", vec![])
        }
        (LoadTest::Diametral, Shape::Capsule | Shape::Oval) => {
            Text::new(c, "ui.model_diametral_elongated", vec![])
        }
        (LoadTest::Diametral, _) => Text::new(c, "ui.model_diametral_cylinder", vec![]),
        (LoadTest::Axial, Shape::Cylinder) => Text::new(c, "ui.cylinder_law", vec![]),
        // A sphere law: its yield point.
        (LoadTest::Axial, _) => {
            let conv = state.convention;
            let id = crate::i18n::output_text("convention_description", conv.id());
            let description = c.get(&id, conv.description());
            Text::new(
                c,
                "ui.yield_point",
                vec![("description", Arg::text(description))],
            )
        }
    }
}

fn energy_line(params: &Params, state: &State, c: &Catalogue) -> Option<Text> {
    let u = state
        .unloading
        .as_ref()
        .filter(|_| row_applies(key::UNLOAD, params))?;
    let id = if state.unloading_branch {
        "ui.energy_loop"
    } else {
        "ui.energy_would"
    };
    Some(Text::new(
        c,
        id,
        vec![
            ("energy", quantity(u.energy_absorbed_nmm, Unit::Nmm)),
            ("residual", quantity(u.residual_displacement_mm, Unit::Mm)),
        ],
    ))
}

fn batch_tablet(params: &Params, state: &State, c: &Catalogue) -> Option<Text> {
    let strength = state.tablet_strength_mpa.filter(|_| params.tablet > 0)?;
    Some(Text::new(
        c,
        "ui.batch_tablet_line",
        vec![
            ("i", Arg::text(params.tablet.to_string())),
            ("strength", quantity(strength, Unit::Mpa)),
            ("ts", quantity(params.tensile_strength_mpa, Unit::Mpa)),
        ],
    ))
}

/// The explanation's sections for this state: a sphere law's (a sphere, a biconvex crown), the
/// cylinder's, the breaking-force test's, Pitt's fit (biconvex), the PDE's contact radius (axial).
fn topics(state: &State) -> Vec<&'static str> {
    use crate::contact::{Regime, SphereModel};
    let sphere_law = state.law.is_some();
    let diametral = state.test == LoadTest::Diametral;
    let loading = !state.unloading_branch;
    [
        (
            "hertz",
            sphere_law && state.regime == Regime::Elastic && loading,
        ),
        ("yield", sphere_law),
        // Eq. 3 is Antonyuk's: the other laws' plastic branch is in `laws`.
        (
            "plastic",
            state.regime == Regime::ElasticPlastic && state.law == Some(SphereModel::Antonyuk),
        ),
        ("unloading", sphere_law && !loading),
        ("convention", sphere_law),
        ("laws", sphere_law),
        ("cylinder", state.shape == Shape::Cylinder && !diametral),
        ("breaking", diametral),
        ("tensile", diametral),
        // The line contact is a round tablet's; an elongated one has no law for it.
        ("line", diametral && !state.shape.is_elongated()),
        ("pitt", state.shape == Shape::Biconvex),
        ("elongated", state.shape.is_elongated()),
        // The PDE's contact radius (Eq. 26) is the platen flat of an axial test.
        ("pde", !diametral),
    ]
    .into_iter()
    .filter_map(|(topic, shown)| shown.then_some(topic))
    .collect()
}

/// What applies to `state` of `params`, its texts in `catalogue`'s language.
pub fn applies(params: &Params, state: &State, catalogue: &Catalogue) -> Applies {
    Applies {
        batch_panel: row_applies(key::BATCH, params),
        batch_csv: state.batch.is_some(),
        charts: !state.shape.is_elongated(),
        play: play(params, state, catalogue),
        pin: material(params, catalogue),
        law: law(params, state, catalogue),
        convention: convention(state, catalogue),
        model_line: model_line(state, catalogue),
        energy_line: energy_line(params, state, catalogue),
        batch_tablet: batch_tablet(params, state, catalogue),
        yield_marks: yield_marks(state, catalogue),
        topics: topics(state),
        not_used: not_used_rows(params),
        screens: super::screens::screens_view(params),
    }
}

/// The rows that do not apply, by key. Inserted one by one: `collect` into a map sorts its input
/// first, and that stable sort alone was 9 KB of the page's wasm.
fn not_used_rows(params: &Params) -> BTreeMap<&'static str, NotUsed> {
    let mut rows = BTreeMap::new();
    for s in PARAMS {
        if let Some(why) = not_used(s, params) {
            rows.insert(s.key, why);
        }
    }
    rows
}

/// The keys whose change reloads the material (and resets the forces): see
/// [`crate::params::update`]. A lock of any key keeps them at their values.
pub const MATERIAL_CHOICES: [&str; 2] = [key::PRESET, key::SHAPE];

/// The keys locked with `spec` (`lock=` of a link): a change of one of them would change it.
/// A material value (a preset sets it) locks the material choice; the preset locks the shape and
/// the material values; the shape locks the preset; a force locks the other force (a played crush
/// sets both, a force set alone clears `unload`).
pub fn lock_implies(spec: &Spec) -> Vec<&'static str> {
    let material_values = || {
        PARAMS
            .iter()
            .filter(|s| s.is_material() && !MATERIAL_CHOICES.contains(&s.key))
            .map(|s| s.key)
    };
    let others = |keys: Vec<&'static str>| keys.into_iter().filter(|k| *k != spec.key).collect();
    if spec.key == key::PRESET {
        others(
            std::iter::once(key::SHAPE)
                .chain(material_values())
                .collect(),
        )
    } else if spec.key == key::SHAPE {
        vec![key::PRESET]
    } else if spec.is_material() {
        MATERIAL_CHOICES.to_vec()
    } else if spec.force {
        others(PARAMS.iter().filter(|s| s.force).map(|s| s.key).collect())
    } else {
        Vec::new()
    }
}

#[cfg(test)]
mod tests {
    use super::round_up_4;

    #[test]
    fn rounds_up_to_4_significant_digits() {
        assert_eq!(round_up_4(50.4721), 50.48);
        assert_eq!(round_up_4(56.5486677), 56.55);
        assert_eq!(round_up_4(12.34), 12.34);
        assert_eq!(round_up_4(0.0012341), 0.001235);
        for x in [50.4721, 1234.5678, 0.98765, 7.0] {
            assert!(round_up_4(x) >= x, "{x}");
        }
    }
}
