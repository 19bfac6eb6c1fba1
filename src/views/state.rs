//! The state as the page reads it (`Lab.state()`): the params under their URL keys, every
//! output under its API key with the warnings, the readouts and the spoken sentence in the
//! catalogue's language, the share-link query, the notices and the cache keys.

use crate::contact::WeibullFit;
use crate::params::key;
use serde::ser::{SerializeStruct, Serializer};
use serde::Serialize;

use super::hide::{Hide, NOTHING_HIDDEN};
use super::spoken::{spoken_in, SpokenPart};
use super::warnings::WarningView;
use crate::i18n::{output_label_for, output_text, Catalogue, Tr};
use crate::model::State;
use crate::params::{Effect, Notice, Params, Value, PARAMS};
use crate::report::{interned, Interned, Out, Section, OUTPUTS};
use crate::text::Args;

/// `{ params, outputs, readouts, spoken, query, notices, curves_key, unloading_key, webgl,
/// webgl_error, ui }`: the one schema of the state. `params` and `ui` may hold only what
/// changed since a state the page has ([`ParamsView`], [`super::applies::AppliesSince`]).
#[derive(Serialize)]
pub struct StateView<'a> {
    pub params: ParamsView<'a>,
    pub outputs: OutputsView<'a>,
    pub readouts: Vec<ReadoutView<'a>>,
    pub spoken: Vec<SpokenPart<'a>>,
    pub query: String,
    pub notices: Vec<NoticeView>,
    pub curves_key: String,
    pub unloading_key: Option<String>,
    /// Whether the page has a 3D view, and why not (set by the shell's renderer).
    pub webgl: bool,
    pub webgl_error: Option<String>,
    /// What applies to the state: panels, controls, Play, texts ([`super::applies`]); all of
    /// it, or what changed since a `ui` the page has (`ui.sent`).
    pub ui: super::applies::AppliesSince<'a>,
    /// Boundary curves opened from a file, shown as a shape only; `null` otherwise.
    pub imported: Option<ImportedView>,
}

/// An imported shape as the page says it: the file, its curves and patches, and why the force,
/// the charts and the share link do not apply.
#[derive(Serialize)]
pub struct ImportedView {
    pub file: String,
    pub curves: usize,
    pub patches: usize,
    pub shape_only: super::applies::Text,
    pub no_link: super::applies::Text,
    /// The menu that shows the file's shape as its choice, which is none of the table's.
    pub choice: ImportedChoice,
}

/// The parameter whose menu shows an imported shape as its choice ([`ImportedChoice`]): setting
/// it, to any value, leaves the file's shape for the params' tablet (the session does).
pub const IMPORTED_CHOICE_KEY: &str = key::SHAPE;

/// A choice control's entry for an imported shape: the page shows `text` as the selected
/// entry of the control of `key` (a state with `imported: null` has none).
#[derive(Serialize)]
pub struct ImportedChoice {
    #[serde(serialize_with = "interned")]
    pub key: &'static str,
    pub text: super::applies::Text,
}

/// The read-outs of an imported shape, which no contact law covers: its solid's own.
pub const IMPORTED_READOUTS: [&str; 4] = ["height", "volume", "cells", "triangles"];

/// The controls that still apply to an imported shape besides the camera's: the shape menu (to
/// leave the file's shape) and the mesh's own settings. The others are the contact law's, the
/// test's or the tablet's the file replaces.
const IMPORTED_CONTROLS: [&str; 4] = [key::SHAPE, key::MODES, key::RES, key::CUT];

impl<'a> StateView<'a> {
    /// The view of `state` computed from `params`, with `notices`, in the language of
    /// `catalogue`; `webgl` false until the caller says otherwise.
    pub fn new(
        params: &'a Params,
        state: &'a State,
        notices: &[Notice],
        curves_key: String,
        unloading_key: Option<String>,
        catalogue: &'a Catalogue,
    ) -> StateView<'a> {
        StateView {
            params: ParamsView(params, None, &NOTHING_HIDDEN),
            outputs: OutputsView(state, catalogue, &NOTHING_HIDDEN),
            readouts: readouts(state, catalogue),
            spoken: spoken_in(state, catalogue),
            query: params.to_query(),
            notices: notices.iter().map(NoticeView::from).collect(),
            // Opaque: the keys are made of the params' values.
            curves_key: crate::text::opaque_key(&curves_key),
            unloading_key: unloading_key.as_deref().map(crate::text::opaque_key),
            webgl: false,
            webgl_error: None,
            ui: super::applies::AppliesSince {
                now: super::applies::applies(params, state, catalogue),
                sent: None,
            },
            imported: None,
        }
    }

    /// This view as a page that hides `hide` (the link's `hide=`) shows it: nothing of a hidden
    /// value reaches the page. Its `params` and `outputs` are `null` (the host page gets them
    /// by the message API, `Lab.values`), the readouts say "hidden" (`hidden: true`), the
    /// spoken sentence and the share-link query leave them out, the warnings' and Play's
    /// numbers are `?` where they could say one, and Play's default maximum is not derived from
    /// a hidden breaking force.
    pub fn hiding(mut self, hide: &'a Hide) -> StateView<'a> {
        if hide.is_empty() {
            return self;
        }
        self.params.2 = hide;
        self.query = hide.strip_query(&self.query);
        for n in self
            .notices
            .iter_mut()
            .filter(|n| hide.masks_notice(&n.key))
        {
            n.args = Hide::mask_args(&n.args);
            n.message = crate::text::render(crate::text::notice_template(n.code), &n.args);
        }
        for r in &mut self.readouts {
            if hide.output(r.key) {
                r.value = Out::Missing;
                r.text = None;
                r.hidden = true;
            }
        }
        self.spoken
            .retain(|p| !matches!(p, SpokenPart::Number { key, .. } if hide.output(key)));
        self.outputs.2 = hide;
        hide.mask_material(&mut self.ui.now.pin);
        // A hidden yield point draws no mark: its place on the force axis would say it.
        if hide.output("yield_force_n") || hide.output("yield_displacement_mm") {
            self.ui.now.yield_marks.clear();
        }
        hide.mask_text(&mut self.ui.now.play.end);
        for line in [&mut self.ui.now.energy_line, &mut self.ui.now.batch_tablet]
            .into_iter()
            .flatten()
        {
            hide.mask_text(line);
        }
        if hide.output("breaking_force_n") && self.ui.now.play.loads_only {
            // The default maximum is the breaking force rounded up: the slider's end instead,
            // a rounded number past it (it breaks there too).
            self.ui.now.play.default_max_force_n = self.outputs.0.force_max_n;
        }
        if hide.param(key::F) {
            // The locked crush's maximum is the author's force: the session knows it, the
            // page runs the crush by positions (Session::crush). The default maximum is the
            // force itself where there is no breaking force: the slider's end instead.
            self.ui.now.play.locked_max_force_n = None;
            if !self.ui.now.play.loads_only {
                self.ui.now.play.default_max_force_n = self.outputs.0.force_max_n;
            }
        }
        self
    }

    /// The view of an imported shape (`file`, `curves` in `patches`): only its solid's
    /// read-outs, the force rows not used, and the sentences that say why.
    pub fn with_import(
        mut self,
        file: &str,
        curves: usize,
        patches: usize,
        catalogue: &Catalogue,
    ) -> Self {
        self.readouts.retain(|r| {
            OUTPUTS.iter().any(|o| {
                o.key() == r.key
                    && (o.section == Section::Coefficients || IMPORTED_READOUTS.contains(&o.name))
            })
        });
        for s in PARAMS
            .iter()
            .filter(|s| s.effect != Effect::View && !IMPORTED_CONTROLS.contains(&s.key))
        {
            self.ui
                .now
                .not_used
                .insert(s.key, super::applies::NotUsed::Imported);
        }
        self.ui.now.topics.clear();
        // No law gives the file's shape a curve: the params' tablet's would be the wrong ones.
        self.ui.now.charts = false;
        // The unloading sentence is the params' tablet's (no law unloads the file's shape).
        self.ui.now.energy_line = None;
        self.ui.now.batch_tablet = None;
        self.ui.now.yield_marks.clear();
        // The law's line would name the params' tablet, which is not the one shown.
        self.ui.now.model_line =
            super::applies::Text::new(catalogue, "ui.import_model_line", vec![]);
        self.imported = Some(ImportedView {
            file: file.to_string(),
            curves,
            patches,
            shape_only: super::applies::Text::new(catalogue, "ui.import_shape_only", vec![]),
            no_link: super::applies::Text::new(catalogue, "ui.import_no_link", vec![]),
            choice: ImportedChoice {
                key: IMPORTED_CHOICE_KEY,
                text: super::applies::Text::new(
                    catalogue,
                    "ui.import_shape_choice",
                    vec![("file", crate::text::Arg::text(file))],
                ),
            },
        });
        self
    }
}

/// Params under their URL keys, typed (numbers as numbers, toggles as booleans), in table order.
/// A struct to serde, not a map: its keys are the table's own texts, which serde-wasm-bindgen
/// makes into JS strings once (as [`Interned`]) instead of once per state.
/// The second: the params the page has (the last state it was given); then only the keys whose
/// value differs are written, and the page merges them into its own (issue 20: a change of the
/// force sends one param, not all of them).
/// The third: what the page hides (a hidden parameter is `null`).
pub struct ParamsView<'a>(pub &'a Params, pub Option<&'a Params>, pub &'a Hide);

impl Serialize for ParamsView<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_struct("params", PARAMS.len())?;
        for s in PARAMS {
            let value = s.get(self.0);
            // By bits: -0 and 0 are other texts in the link, so the page must get the change.
            let same = |sent: &Params| match (s.get(sent), value) {
                (Value::Number(a), Value::Number(b)) => a.to_bits() == b.to_bits(),
                (a, b) => a == b,
            };
            if self.1.is_some_and(same) {
                continue;
            }
            if self.2.param(s.key) {
                map.serialize_field(s.key, &None::<f64>)?;
                continue;
            }
            match value {
                Value::Number(v) => map.serialize_field(s.key, &v)?,
                Value::Choice(id) => map.serialize_field(s.key, &Interned(id))?,
                Value::Toggle(b) => map.serialize_field(s.key, &b)?,
            }
        }
        map.end()
    }
}

/// Every output under its API key; the coefficients nested as `coefficients`; the warnings,
/// their page texts in the catalogue's language.
/// The third: what the page hides (the warnings' numbers it could say are `?`).
pub struct OutputsView<'a>(pub &'a State, pub &'a Catalogue, pub &'a Hide);

struct Coefficients<'a>(&'a State, &'a Hide);

impl Serialize for Coefficients<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_struct("coefficients", OUTPUTS.len())?;
        for o in OUTPUTS
            .iter()
            .filter(|o| o.section == Section::Coefficients)
        {
            if self.1.output(o.key()) {
                map.serialize_field(o.key(), &Out::Missing)?;
            } else {
                map.serialize_field(o.key(), &(o.value)(self.0))?;
            }
        }
        map.end()
    }
}

impl Serialize for OutputsView<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let (s, catalogue, hide) = (self.0, self.1, self.2);
        // A struct, as ParamsView: the keys made into JS strings once.
        let mut map = serializer.serialize_struct("outputs", OUTPUTS.len() + 3)?;
        for o in OUTPUTS
            .iter()
            .filter(|o| o.section != Section::Coefficients)
        {
            if hide.output(o.key()) {
                map.serialize_field(o.key(), &Out::Missing)?;
            } else {
                map.serialize_field(o.key(), &(o.value)(s))?;
            }
        }
        map.serialize_field("coefficients", &Coefficients(s, hide))?;
        // The batch's breaking forces and summary (issue 14), `null` without a batch; a hidden
        // quantity's column and summary `null`.
        map.serialize_field(
            "batch",
            &s.batch.clone().map(|b| BatchView(b, s.spec, hide)),
        )?;
        let warnings: Vec<WarningView> = s
            .warnings
            .iter()
            .map(|w| WarningView::new(w, catalogue, hide))
            .collect();
        map.serialize_field("warnings", &warnings)?;
        map.end()
    }
}

/// A batch as the page reads it: the forces (an empty list, and their summary `null`) where the
/// breaking force is hidden, the strengths where the tensile stress is; `count` its tablets. Its
/// specification (issue 33): the nominal value and limits (`null` where none), each tablet's
/// standing (`below`, `within`, `above`; empty without limits) and the verdict (`within`, `meets`),
/// said only where the forces are shown and the link does not hide the verdict; a summary row the
/// link hides (`batch_sd_n`, …) is `null` too.
pub struct BatchView<'a>(
    pub crate::contact::Batch,
    pub crate::contact::Specification,
    pub &'a Hide,
);

impl Serialize for BatchView<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let (b, spec, hide) = (&self.0, &self.1, self.2);
        let forces = !hide.output("breaking_force_n");
        let tensile = !hide.output("tensile_stress_mpa");
        // A figure of the forces, unless the link hides its own row (hiding the forces hides
        // them all: hide.rs DERIVED).
        let of_forces = |key: &str| !hide.output(key);
        fn column(shown: bool, v: &[f64]) -> &[f64] {
            if shown {
                v
            } else {
                &[]
            }
        }
        use crate::params::key::{HI, LO, M, NOM, TS};
        let verdict = b.verdict(spec).filter(|_| of_forces("batch_within"));
        let standings: Vec<&str> = if verdict.is_some() {
            b.standings(spec).iter().map(|s| s.id()).collect()
        } else {
            Vec::new()
        };
        // The Weibull plot (issue 33 §7) of the shown strengths: x = ln σ and y = ln ln(1/(1 − P))
        // per tablet in rising order (empty where the strengths are hidden or too few), the
        // fitted modulus and scale, and the ones the batch was drawn from. A parameter the link
        // hides takes its estimate too (an exercise may ask for m read off the plot), not the
        // points.
        let fit = WeibullFit::of(column(tensile, &b.tensile_mpa));
        let (ln_strength, ln_ln) = fit
            .as_ref()
            .map_or((&[][..], &[][..]), |f| (&f.ln_strength[..], &f.ln_ln[..]));
        let mut map = serializer.serialize_struct("batch", 22)?;
        map.serialize_field("forces_n", column(forces, &b.forces_n))?;
        map.serialize_field("tensile_mpa", column(tensile, &b.tensile_mpa))?;
        map.serialize_field("weibull_ln_strength", ln_strength)?;
        map.serialize_field("weibull_ln_ln", ln_ln)?;
        // Each figure with whether it is shown: a hidden one is `null`.
        for (name, shown, value) in [
            ("mean_n", of_forces("batch_mean_n"), Some(b.mean_n)),
            ("min_n", forces, Some(b.min_n)),
            ("max_n", forces, Some(b.max_n)),
            ("sd_n", of_forces("batch_sd_n"), Some(b.sd_n)),
            ("rsd_pct", of_forces("batch_rsd_pct"), Some(b.rsd_pct)),
            ("tensile_mean_mpa", tensile, Some(b.tensile_mean_mpa)),
            ("tensile_sd_mpa", tensile, Some(b.tensile_sd_mpa)),
            ("count", true, Some(b.forces_n.len() as f64)),
            ("nominal_n", !hide.param(NOM), spec.nominal_n),
            ("lower_n", !hide.param(LO), spec.lower_n),
            ("upper_n", !hide.param(HI), spec.upper_n),
            ("within", true, verdict.map(|v| v.within as f64)),
            (
                "weibull_modulus",
                !hide.param(M),
                fit.as_ref().map(|f| f.modulus),
            ),
            (
                "weibull_scale_mpa",
                !hide.param(TS),
                fit.as_ref().map(|f| f.scale_mpa),
            ),
            ("set_modulus", !hide.param(M), Some(b.modulus)),
            ("set_scale_mpa", !hide.param(TS), Some(b.scale_mpa)),
        ] {
            map.serialize_field(name, &Out::maybe(value.filter(|_| shown)))?;
        }
        map.serialize_field("standing", &standings)?;
        let meets = verdict.map_or(Out::Missing, |v| Out::Flag {
            value: v.meets(),
            label: "",
        });
        map.serialize_field("meets", &meets)?;
        map.end()
    }
}

/// A readout as the page lists it: the row's label for this shape and the value (its unit,
/// digits, section and embed flag are the row's, in [`super::schema::schema`]).
#[derive(Serialize)]
pub struct ReadoutView<'a> {
    #[serde(serialize_with = "interned")]
    pub key: &'static str,
    pub label: Tr<'a>,
    /// A number, a text value's id, or `null` where undefined for this state.
    pub value: Out,
    /// How a text value reads (`elastic–plastic`); `null` for numbers.
    pub text: Option<Tr<'a>>,
    /// Hidden by the link's `hide=`: the page says "hidden" (its value is `null`).
    pub hidden: bool,
}

/// The readouts of a state, in table order: the rows of the readout and coefficient sections
/// that apply to its shape.
pub fn readouts<'a>(s: &State, catalogue: &'a Catalogue) -> Vec<ReadoutView<'a>> {
    let tr = |id: &str, english: &'static str| catalogue.tr(id, english);
    OUTPUTS
        .iter()
        .filter(|o| o.section != Section::Data && o.applies(s))
        .map(|o| {
            // Float noise reads 0 (the outputs keep it).
            let value = super::readable::readable((o.value)(s), o.unit, s);
            let text = match value {
                Out::Text { id, label } => Some(tr(&output_text(o.name, id), label)),
                Out::Flag { label, .. } => Some(tr(&output_text(o.name, label), label)),
                _ => None,
            };
            ReadoutView {
                key: o.key(),
                label: {
                    let (id, english) = output_label_for(o, s.shape, s.test);
                    tr(&id, english)
                },
                value,
                text,
                hidden: false,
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
