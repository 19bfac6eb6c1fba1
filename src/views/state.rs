//! The state as the page reads it (`Lab.state()`): the params under their URL keys, every
//! output under its API key with the warnings, the readouts and the spoken sentence in the
//! catalogue's language, the share-link query, the notices and the cache keys.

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
pub const IMPORTED_CHOICE_KEY: &str = "shape";

/// A choice control's entry for an imported shape: the page shows `text` as the selected
/// entry of the control of `key` (a state with `imported: null` has none).
#[derive(Serialize)]
pub struct ImportedChoice {
    #[serde(serialize_with = "interned")]
    pub key: &'static str,
    pub text: super::applies::Text,
}

/// The read-outs of an imported shape, which no contact law covers: its solid's own.
const IMPORTED_READOUTS: [&str; 4] = ["height", "volume", "cells", "triangles"];

/// The controls that still apply to an imported shape besides the camera's: the shape menu (to
/// leave the file's shape) and the mesh's own settings. The others are the contact law's, the
/// test's or the tablet's the file replaces.
const IMPORTED_CONTROLS: [&str; 4] = ["shape", "modes", "res", "cut"];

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
            params: ParamsView(params, None),
            outputs: OutputsView(state, catalogue, &NOTHING_HIDDEN),
            readouts: readouts(state, catalogue),
            spoken: spoken_in(state, catalogue),
            query: params.to_query(),
            notices: notices.iter().map(NoticeView::from).collect(),
            curves_key,
            unloading_key,
            webgl: false,
            webgl_error: None,
            ui: super::applies::AppliesSince {
                now: super::applies::applies(params, state, catalogue),
                sent: None,
            },
            imported: None,
        }
    }

    /// This view as a page that hides `hide` (the link's `hide=`) shows it: the hidden readouts
    /// without their values (`hidden: true`), the spoken sentence without them, the warnings'
    /// numbers `?` where they could say a hidden value. `params` and `outputs` keep the values
    /// (the scripting API's; hidden from view, not secret).
    pub fn hiding(mut self, hide: &'a Hide) -> StateView<'a> {
        if hide.is_empty() {
            return self;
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
        if !hide.params.is_empty() {
            // The pinned curve's name says a custom material's E.
            self.ui.now.pin.args = Hide::mask_args(&self.ui.now.pin.args);
        }
        hide.mask_text(&mut self.ui.now.play.end);
        if let Some(line) = self.ui.now.energy_line.as_mut() {
            hide.mask_text(line);
        }
        if hide.output("breaking_force_n") && self.ui.now.play.loads_only {
            // The default maximum is the breaking force rounded up: the force limit instead
            // (it breaks there too).
            self.ui.now.play.default_max_force_n = self.outputs.0.force_limit_n;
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
pub struct ParamsView<'a>(pub &'a Params, pub Option<&'a Params>);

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

struct Coefficients<'a>(&'a State);

impl Serialize for Coefficients<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_struct("coefficients", OUTPUTS.len())?;
        for o in OUTPUTS
            .iter()
            .filter(|o| o.section == Section::Coefficients)
        {
            map.serialize_field(o.key(), &(o.value)(self.0))?;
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
            map.serialize_field(o.key(), &(o.value)(s))?;
        }
        map.serialize_field("coefficients", &Coefficients(s))?;
        // The batch's breaking forces and summary (issue 14), `null` without a batch.
        map.serialize_field("batch", &s.batch)?;
        let warnings: Vec<WarningView> = s
            .warnings
            .iter()
            .map(|w| WarningView::new(w, catalogue, hide))
            .collect();
        map.serialize_field("warnings", &warnings)?;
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
