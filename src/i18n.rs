//! The English catalogue of the model's words, and message templates with arguments.
//!
//! Every string the page shows from the Rust tables has a stable id derived from its row
//! (`param.E.label`, `group.material`, `output.displacement.label.sphere`, `chart.height.y`,
//! `warning.sphere-large-strain.message`, `notice.out_of_range`, …). [`english`] lists them all
//! with their English text, read from the tables themselves, so a row added later is in the
//! catalogue at once; the page's other languages are JSON files keyed by the same ids
//! (`www/i18n/*.json`), and `tests/i18n.rs` fails when one lacks a key listed here.
//!
//! Notices and warnings carry a template code and arguments besides their English sentence:
//! the page renders them in its language with numbers in its format ([`Arg`]). The URL, the
//! scripting API and exports keep the canonical English text.

use crate::contact::{LoadTest, Regime, Shape, SphereModel, ValidityWarning, YieldConvention};
use crate::params::{Group, Kind, PARAMS};
use crate::report::{
    ChartSpec, OutputSpec, Section, SeriesSpec, Spoken, CHARTS, FORCE_AXIS_LABEL, OUTPUTS,
};
use crate::text::NoticeCode;
// The message leaf's items, where the catalogue's users have always found them.
pub use crate::text::{notice_template, render, Arg, Args};

/// A unit that is a word ("cells") is translated; symbols (mm, MPa, °) are not.
fn is_word(unit: &str) -> bool {
    unit.len() > 2 && unit.chars().all(|c| c.is_ascii_lowercase())
}

// The ids, one function per kind of row: the catalogue below and the page's views use the same.
// A text given per shape has one id when both shapes read the same (`output.height.label`), and
// one per shape (`output.displacement.label.sphere`) when they differ; a biconvex tablet reads
// the sphere's (its crown is loaded by the sphere law). A text of the diametral test only ends
// in `.diametral` (`output.displacement.label.diametral`, `chart.radius.y.diametral`).

/// The id of the text of `pair` (sphere, cylinder) for `shape`.
pub fn per_shape(base: String, pair: (&str, &str), shape: Shape) -> String {
    if pair.0 == pair.1 {
        base
    } else {
        format!("{base}.{}", shape.pick(("sphere", "cylinder")))
    }
}
fn diametral(base: String) -> String {
    format!("{base}.diametral")
}
pub fn param_label(key: &str) -> String {
    format!("param.{key}.label")
}
pub fn param_help(key: &str) -> String {
    format!("param.{key}.help")
}
pub fn param_unit(key: &str) -> String {
    format!("param.{key}.unit")
}
pub fn param_choice(key: &str, choice: &str) -> String {
    format!("param.{key}.choice.{choice}")
}
pub fn group_title(id: &str) -> String {
    format!("group.{id}")
}
pub fn output_label(o: &OutputSpec, shape: Shape) -> String {
    per_shape(format!("output.{}.label", o.name), o.label, shape)
}
/// The id and English of a row's label for a shape in a test (see [`OutputSpec::label_for`]).
pub fn output_label_for(o: &OutputSpec, shape: Shape, test: LoadTest) -> (String, &'static str) {
    match (test, o.diametral) {
        (LoadTest::Diametral, Some((label, _))) => {
            (diametral(format!("output.{}.label", o.name)), label)
        }
        _ => (output_label(o, shape), o.label(shape)),
    }
}
pub fn output_text(name: &str, id: &str) -> String {
    format!("output.{name}.value.{id}")
}
pub fn spoken_phrase(name: &str, pair: (&str, &str), shape: Shape) -> String {
    per_shape(format!("spoken.{name}"), pair, shape)
}
pub fn spoken_diametral(name: &str) -> String {
    diametral(format!("spoken.{name}"))
}
pub fn warning(id: &str, part: &str) -> String {
    format!("warning.{id}.{part}")
}
pub fn chart_caption(c: &ChartSpec, in_diametral: bool) -> String {
    let base = format!("chart.{}.caption", c.id);
    if in_diametral {
        diametral(base)
    } else {
        base
    }
}
pub fn chart_y(c: &ChartSpec, shape: Shape, in_diametral: bool) -> String {
    let base = format!("chart.{}.y", c.id);
    if in_diametral {
        diametral(base)
    } else {
        per_shape(base, c.y_label, shape)
    }
}
pub fn chart_series(c: &ChartSpec, s: &SeriesSpec, shape: Shape, in_diametral: bool) -> String {
    let base = format!("chart.{}.series.{}", c.id, s.curve);
    if in_diametral {
        diametral(base)
    } else {
        per_shape(base, s.label, shape)
    }
}
pub const CHART_X: &str = "chart.x";

/// One of each warning, for its texts (the numbers do not matter here).
fn warning_samples() -> [ValidityWarning; 11] {
    let all = [
        ValidityWarning::SphereLargeStrain { ratio: 0.0 },
        ValidityWarning::SphereBeyondDiameter { ratio: 0.0 },
        ValidityWarning::PaperYieldJump,
        ValidityWarning::CylinderLargeStroke { ratio: 0.0 },
        ValidityWarning::CylinderSignChange {
            aspect_ratio: 0.0,
            limit: 0.0,
        },
        ValidityWarning::DiametralWideContact { ratio: 0.0 },
        ValidityWarning::DiametralPlasticContact {
            peak_pressure_mpa: 0.0,
            yield_mpa: 0.0,
        },
        ValidityWarning::PittOutsideFit {
            band_ratio: 0.0,
            thickness_ratio: 0.0,
        },
        ValidityWarning::CrownAsSphere { cup_radius_mm: 0.0 },
        ValidityWarning::CrownBeyondDome { ratio: 0.0 },
        ValidityWarning::ElongatedNoContactLaw,
    ];
    // A new warning stops this match compiling until it is listed above (and so translated).
    for w in &all {
        match w {
            ValidityWarning::SphereLargeStrain { .. }
            | ValidityWarning::SphereBeyondDiameter { .. }
            | ValidityWarning::PaperYieldJump
            | ValidityWarning::CylinderLargeStroke { .. }
            | ValidityWarning::CylinderSignChange { .. }
            | ValidityWarning::DiametralWideContact { .. }
            | ValidityWarning::DiametralPlasticContact { .. }
            | ValidityWarning::PittOutsideFit { .. }
            | ValidityWarning::CrownAsSphere { .. }
            | ValidityWarning::CrownBeyondDome { .. }
            | ValidityWarning::ElongatedNoContactLaw => {}
        }
    }
    all
}

/// Every regime, for its label.
fn regimes() -> [Regime; 3] {
    let all = [Regime::Elastic, Regime::ElasticPlastic, Regime::Linear];
    // A new regime stops this match compiling until it is listed above.
    for r in all {
        match r {
            Regime::Elastic | Regime::ElasticPlastic | Regime::Linear => {}
        }
    }
    all
}

/// The page's texts that the state chooses between ([`crate::views::applies`]): Play's sentences,
/// the line under the readouts, the pinned curve's name and law, the explanation's convention,
/// the energy line. Their one English home
/// (the page receives them in its language from the state).
pub const UI_TEXTS: &[(&str, &str)] = &[
    // The task screens' tabs and what each is for (src/views/screens.rs).
    ("ui.screen.crush", "Crush"),
    (
        "ui.screen.crush_intro",
        "Squeeze a tablet between two platens and let go: see where it stops springing back.",
    ),
    ("ui.screen.breaking", "Breaking test"),
    (
        "ui.screen.breaking_intro",
        "Load a tablet across its diameter until it breaks, as the pharmacopoeia's test does; \
         then test a batch.",
    ),
    ("ui.screen.lab", "Lab"),
    (
        "ui.screen.lab_intro",
        "Every setting of the lab and both tests, for the lecturer and the curious.",
    ),
    (
        "ui.play_ready",
        "Ready: loads from 0 to the maximum force, then unloads.",
    ),
    (
        "ui.play_ready_diametral",
        "Ready: loads across the diameter from 0 to the maximum force.",
    ),
    (
        "ui.play_unloaded_sphere",
        "Unloaded: a residual displacement of {displacement} stays; the loop's area, {energy}, \
         was absorbed.",
    ),
    (
        "ui.play_unloaded_cylinder",
        "Unloaded: the cylinder law is linear, so the tablet returned to its initial height.",
    ),
    (
        "ui.play_unloaded_biconvex",
        "Unloaded: the lab has no unloading law for a biconvex crown; it retraced its loading \
         curve to the initial height.",
    ),
    (
        "ui.play_broken",
        "Broken at {force}: the tablet split along the loaded diameter.",
    ),
    (
        "ui.play_holds",
        "At the maximum force {force}, below the breaking force {breaking}: the tablet holds.",
    ),
    (
        "ui.import_shape_only",
        "Shape only: no contact law of the lab covers this shape, so the force and the charts \
         are off. Its solid, volume, height and coefficients, the exports and the cut-away work.",
    ),
    (
        "ui.import_model_line",
        "A shape from a file: no contact law (force and charts off).",
    ),
    ("ui.import_shape_choice", "From the file {file}"),
    (
        "ui.import_no_link",
        "An imported shape cannot go in a share link: Copy link gives the last tablet set here, \
         without the file.",
    ),
    (
        "ui.file_off",
        "{key} is set by the course author, so no file can be opened here.",
    ),
    (
        "ui.links_off",
        "This page hides some values, and a link of it would carry them: Copy link and Embed \
         are off here.",
    ),
    (
        "ui.batch_tablet_line",
        "Under the platens: tablet {i} of the batch, strength {strength} (the batch's \
         characteristic strength σ₀ is {ts}).",
    ),
    ("ui.chart_yield", "yield {force}"),
    ("ui.explain_broken_at", "broken at {force}"),
    ("ui.explain_broken", "broken"),
    ("ui.pin_preset", "{preset}"),
    ("ui.pin_custom", "custom {shape}, E {E} MPa"),
    ("ui.pin_law_sphere", "{convention}"),
    ("ui.pin_law_crown", "crown as a sphere, {convention}"),
    ("ui.pin_law_cylinder", "Eq. 1"),
    ("ui.pin_law_diametral", "diametral, Fell & Newton"),
    ("ui.pin_law_diametral_biconvex", "diametral, Pitt et al."),
    (
        "ui.pin_law_diametral_elongated",
        "diametral, Pitt & Heasley",
    ),
    (
        "ui.model_diametral_cylinder",
        "Diametral test: Hertz line contact (approach after Johnson 1985), tensile stress by \
         Fell & Newton.",
    ),
    (
        "ui.model_diametral_biconvex",
        "Diametral test of a biconvex tablet: Hertz line contact on the band, tensile stress by \
         the empirical fit of Pitt et al. (1988).",
    ),
    (
        "ui.model_diametral_elongated",
        "Diametral test across the short axis: tensile stress 2/3 of the round tablet's \
         (Pitt & Heasley 2013 for convex faces, L/D ≥ 1.7; flat faces: the lab's assumption); \
         no law for the approach and the contact width. \
         Elongated tablets are tested this way only: no exact or published law covers their \
         axial contact.",
    ),
    (
        "ui.cylinder_law",
        "Cylinder: Ahmat law, Eq. 1 (linear, no yield).",
    ),
    ("ui.yield_point", "Yield point: {description}"),
    ("ui.explain_convention_paper", "paper: Eq. 5 as printed"),
    (
        "ui.explain_convention_continuous",
        "continuous: corrected Eq. 5",
    ),
    (
        "ui.energy_loop",
        "Hysteresis loop (shaded on the first chart): energy absorbed {energy}, residual \
         displacement {residual}.",
    ),
    (
        "ui.energy_would",
        "Unloading from here would leave {residual} and absorb {energy} (Play a crush draws the \
         loop).",
    ),
];

/// Every translatable string of the Rust tables: (id, English), ids unique, in table order.
pub fn english() -> Vec<(String, &'static str)> {
    let shapes = [Shape::Sphere, Shape::Cylinder];
    let mut out: Vec<(String, &'static str)> = Vec::new();
    let mut add = |id: String, text: &'static str| {
        if !text.is_empty() && !out.iter().any(|(k, _)| *k == id) {
            out.push((id, text));
        }
    };
    for g in Group::ALL {
        add(group_title(g.id()), g.title());
    }
    for s in PARAMS {
        add(param_label(s.key), s.label);
        add(param_help(s.key), s.help);
        if is_word(s.unit) {
            add(param_unit(s.key), s.unit);
        }
        if let Kind::Choice(choices) = s.kind {
            for (id, label) in choices {
                add(param_choice(s.key, id), label);
            }
        }
    }
    for o in OUTPUTS {
        // The data rows' labels are the API's and the CSV's, not on the page.
        if o.section != Section::Data {
            add(output_label(o, shapes[0]), o.label.0);
            add(output_label(o, shapes[1]), o.label.1);
        }
        if let Spoken::Phrase(sphere, cylinder) = o.spoken {
            let pair = (sphere, cylinder);
            add(spoken_phrase(o.name, pair, shapes[0]), sphere);
            add(spoken_phrase(o.name, pair, shapes[1]), cylinder);
        }
        if let Some((label, phrase)) = o.diametral {
            add(
                output_label_for(o, Shape::Cylinder, LoadTest::Diametral).0,
                label,
            );
            if matches!(o.spoken, Spoken::Phrase(..)) {
                add(spoken_diametral(o.name), phrase);
            }
        }
    }
    for r in regimes() {
        add(
            output_text("regime", r.id()),
            crate::report::regime_label(r),
        );
    }
    for b in crate::report::BRANCHES {
        add(output_text("branch", b), b);
    }
    for b in crate::report::BROKEN_LABELS {
        add(output_text("broken", b), b);
    }
    for v in crate::report::VERDICT_LABELS {
        add(output_text("batch_meets", v), v);
    }
    for m in SphereModel::ALL {
        add(output_text("law", m.id()), crate::report::law_label(m));
    }
    for c in YieldConvention::ALL {
        add(
            output_text("convention_description", c.id()),
            c.description(),
        );
    }
    for w in warning_samples() {
        add(warning(w.id(), "message"), w.template());
        add(warning(w.id(), "flag"), w.flag());
        add(warning(w.id(), "spoken"), w.spoken());
    }
    add(CHART_X.to_string(), FORCE_AXIS_LABEL);
    for c in CHARTS {
        add(chart_caption(c, false), c.caption.0);
        add(chart_caption(c, true), c.caption.1);
        add(chart_y(c, shapes[0], false), c.y_label.0);
        add(chart_y(c, shapes[1], false), c.y_label.1);
        add(chart_y(c, shapes[0], true), c.y_diametral);
        for s in c.series {
            add(chart_series(c, s, shapes[0], false), s.label.0);
            add(chart_series(c, s, shapes[1], false), s.label.1);
            if let Some(label) = s.diametral {
                add(chart_series(c, s, shapes[0], true), label);
            }
        }
    }
    for code in NoticeCode::ALL {
        add(format!("notice.{}", code.id()), code.template());
    }
    for (id, text) in UI_TEXTS {
        add(id.to_string(), text);
    }
    out
}

/// A language's translations of the ids of [`english`]: a missing id reads in English.
/// A few hundred texts, looked up a few dozen times per state: a list (no hashing code in the
/// page's wasm). The views borrow their texts from it, so it owns them once (nothing leaks).
#[derive(Clone, Debug, Default)]
pub struct Catalogue {
    texts: Vec<(String, String)>,
}

/// The catalogue of no translations: every text in English.
pub static ENGLISH: Catalogue = Catalogue::empty();

/// A text in the catalogue's language, as [`Catalogue::tr`] gives it: the table's own English
/// (static: it crosses to JS as one shared string, made once, as [`crate::report::Interned`]) or
/// the catalogue's translation. Reads as the `str` it holds.
#[derive(Clone, Copy, Debug)]
pub enum Tr<'a> {
    English(&'static str),
    Translated(&'a str),
}

impl std::ops::Deref for Tr<'_> {
    type Target = str;
    fn deref(&self) -> &str {
        match *self {
            Tr::English(s) => s,
            Tr::Translated(s) => s,
        }
    }
}

/// Equal when the texts are: where a text came from does not make it another.
impl PartialEq for Tr<'_> {
    fn eq(&self, other: &Tr<'_>) -> bool {
        **self == **other
    }
}

impl Eq for Tr<'_> {}

impl PartialEq<&str> for Tr<'_> {
    fn eq(&self, other: &&str) -> bool {
        **self == **other
    }
}

impl std::fmt::Display for Tr<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self)
    }
}

impl serde::Serialize for Tr<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match *self {
            Tr::English(s) => crate::report::Interned(s).serialize(serializer),
            Tr::Translated(s) => serializer.serialize_str(s),
        }
    }
}

impl Catalogue {
    /// The catalogue of `pairs` (id, text); ids that are no table's are kept, never looked up.
    pub fn new(pairs: impl IntoIterator<Item = (String, String)>) -> Catalogue {
        Catalogue {
            texts: pairs.into_iter().collect(),
        }
    }

    /// No translations (see [`ENGLISH`]).
    pub const fn empty() -> Catalogue {
        Catalogue { texts: Vec::new() }
    }

    /// The text of `id`, or `english` when the catalogue has none, saying which.
    pub fn tr<'a>(&'a self, id: &str, english: &'static str) -> Tr<'a> {
        match self.texts.iter().find(|(k, _)| k == id) {
            Some((_, t)) => Tr::Translated(t),
            None => Tr::English(english),
        }
    }

    /// The text of `id`, or `english` when the catalogue has none.
    pub fn get<'a>(&'a self, id: &str, english: &'a str) -> &'a str {
        self.texts
            .iter()
            .find(|(k, _)| k == id)
            .map_or(english, |(_, t)| t.as_str())
    }

    pub fn len(&self) -> usize {
        self.texts.len()
    }

    pub fn is_empty(&self) -> bool {
        self.texts.is_empty()
    }
}
