//! The link key `hide=` (issue 21): a comma list of outputs (their API keys, as in
//! `state.outputs`: `yield_force_n`) and parameters (`E`, `sy`) the student does not see. Their
//! readouts say "hidden", their chart series and CSV columns are dropped, a hidden parameter's
//! value is not shown (the shell locks it too), and a warning that could say a hidden value says
//! `?` for its numbers. Hidden from view, not secret: the scripting API's `state.outputs` and
//! `state.params` keep the values (a host page grades with them), and so does the page's link.

use crate::contact::ValidityWarning;
use crate::params::key;
use crate::params::{Notice, PARAMS};
use crate::report::OUTPUTS;
use crate::text::{Arg, Args, NoticeCode};

/// What a link hides: the names of both tables it knows, and the ones it does not.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Hide {
    /// The API keys of the hidden outputs (`yield_force_n`), in link order.
    pub outputs: Vec<String>,
    /// The keys of the hidden parameters (`E`), in link order; the shell locks them as well.
    pub params: Vec<&'static str>,
    /// The names neither table knows (each said in a notice).
    pub unknown: Vec<String>,
    /// The list was cut to its limits (said in a notice).
    pub cut: bool,
}

/// Nothing hidden.
pub static NOTHING_HIDDEN: Hide = Hide {
    outputs: Vec::new(),
    params: Vec::new(),
    unknown: Vec::new(),
    cut: false,
};

/// Quantities that are one number (issue 31): hiding one hides the others, or they would say it.
/// A parameter and the output of its value (the force set is the force applied, `unload` the
/// force unloaded from); the strength σ₀ set is the nominal tablet's strength, and a broken
/// tablet's centre stress stays the one at F_b, its strength (so does the map's centre tension,
/// σ_x with finite arcs); a broken tablet's `broken_at_n`
/// is its breaking force; the plastic onset is the yield force in the continuous convention; a
/// cylinder's contact radii are one value, and the PDE's contact radius (Eq. 26) is the first
/// mode's coefficients A₁x(1), B₁y(1) of a round tablet; the Hertz field's figures say the
/// contact radius with the force (p₀ = 3F/2πa², the largest shear's depth ≈ 0.48 a); the count
/// of a batch's tablets within its limits says its verdict, its SD with the mean its RSD.
pub const SAME_NUMBER: [&[&str]; 8] = [
    &[key::F, "force_n"],
    &[key::UNLOAD, "unload_from_n"],
    &[
        key::TS,
        "tablet_strength_mpa",
        "tensile_stress_mpa",
        "centre_tension_mpa",
    ],
    &["breaking_force_n", "broken_at_n"],
    &["yield_force_n", "plastic_onset_force_n"],
    // The count within the limits says whether all are (and the verdict, whether any is out);
    // with the mean shown, the force's SD is its RSD.
    &["batch_within", "batch_meets"],
    &["batch_sd_n", "batch_rsd_pct"],
    &[
        "contact_radius_mm",
        "pde_contact_radius_mm",
        "mechanical_contact_radius_mm",
        "a_1x_at_1_mm",
        "b_1y_at_1_mm",
        "peak_pressure_mpa",
        "max_shear_mpa",
        "max_shear_depth_mm",
    ],
];

/// Figures computed from another value (issue 33): hiding the value hides them, not the other
/// way round (a class may be asked the batch's RSD from the forces it sees). Each group of
/// [`SAME_NUMBER`] hides whole first, so a source's whole group is its source.
pub const DERIVED: [(&str, &[&str]); 1] = [(
    "breaking_force_n",
    &[
        "batch_mean_n",
        "batch_sd_n",
        "batch_rsd_pct",
        "batch_within",
        "batch_meets",
    ],
)];

/// Said in place of a hidden value's number in a sentence (a warning): the same in every language.
pub const HIDDEN_NUMBER: &str = "?";

impl Hide {
    /// The names of a comma list (`yield_force_n,E`): outputs by API key, parameters by URL key.
    pub fn parse(list: &str) -> Hide {
        let mut hide = Hide::default();
        hide.add(list);
        hide
    }

    /// The `hide=` of a URL query (`?preset=custom&hide=E,sy`); several are one list.
    pub fn from_query(query: &str) -> Hide {
        let mut hide = Hide::default();
        for list in super::lists::query_lists(query, "hide") {
            hide.add(&list);
        }
        hide
    }

    /// Adds the names of a comma list (at most [`super::lists::MAX_LIST_NAMES`], each cut to
    /// [`super::lists::MAX_NAME_CHARS`]), and what hides with each (the groups of [`SAME_NUMBER`]).
    fn add(&mut self, list: &str) {
        let (names, cut) = super::lists::list_names(list);
        self.cut |= cut;
        for name in names {
            let known =
                OUTPUTS.iter().any(|o| o.has_key(&name)) || PARAMS.iter().any(|p| p.key == name);
            if known {
                self.push(&name);
            } else if !self.unknown.contains(&name) {
                self.unknown.push(name);
            }
        }
        for group in SAME_NUMBER {
            if group.iter().any(|n| self.names(n)) {
                for n in group {
                    self.push(n);
                }
            }
        }
        for (source, derived) in DERIVED {
            if self.names(source) {
                for n in derived {
                    self.push(n);
                }
            }
        }
    }

    /// Whether `name` (an output's API key or a parameter's key) is hidden.
    fn names(&self, name: &str) -> bool {
        self.output(name) || self.param(name)
    }

    /// Hides `name`, an output's API key or a parameter's key of the tables.
    fn push(&mut self, name: &str) {
        if self.names(name) {
            return;
        }
        if let Some(o) = OUTPUTS.iter().find(|o| o.has_key(name)) {
            self.outputs.push(o.key().to_string());
        } else if let Some(p) = PARAMS.iter().find(|p| p.key == name) {
            self.params.push(p.key);
        }
    }

    pub fn is_empty(&self) -> bool {
        self.outputs.is_empty() && self.params.is_empty()
    }

    /// Whether the output of API key `key` (`yield_force_n`) is hidden.
    pub fn output(&self, key: &str) -> bool {
        self.outputs.iter().any(|k| k == key)
    }

    /// Whether a curve column `name` (an output key, `force_n`) is shown: the force, every
    /// chart's x, always is.
    pub fn shows_column(&self, name: &str) -> bool {
        name == "force_n" || !self.output(name)
    }

    /// Whether the parameter `key` is hidden.
    pub fn param(&self, key: &str) -> bool {
        self.params.contains(&key)
    }

    /// Whether a sentence about outputs `concerns` could say a hidden value: it concerns a
    /// hidden output, or any parameter is hidden (a warning's numbers may be material values).
    pub fn masks(&self, concerns: &[&str]) -> bool {
        !self.params.is_empty() || concerns.iter().any(|k| self.output(k))
    }

    /// Masks the numbers of a state's sentence ([`crate::views::applies::Text`]) that says one
    /// of the outputs `says` ([`crate::views::applies::says`]) when one of them is hidden.
    pub fn mask_text(&self, text: &mut crate::views::applies::Text) {
        if crate::views::applies::says(text.id)
            .iter()
            .any(|k| self.output(k))
        {
            text.args = Hide::mask_args(&text.args);
        }
    }

    /// A warning's English sentence and arguments as a page that hides this says them: its
    /// numbers `?` where it could say a hidden value ([`Hide::masks`]).
    pub fn said(&self, w: &ValidityWarning) -> (String, Args) {
        if self.masks(w.concerns()) {
            let args = Hide::mask_args(&w.args());
            (crate::text::render(w.template(), &args), args)
        } else {
            (w.message(), w.args())
        }
    }

    /// Whether a notice of link or input key `key` could say a hidden value: a hidden
    /// parameter's (a host's value of it, clamped, is said to the page too).
    pub fn masks_notice(&self, key: &str) -> bool {
        self.param(key)
    }

    /// What a pinned curve or a kept batch is ([`crate::views::applies::material`]) as a page
    /// that hides this says it: a custom material is named by its E, `?` where any parameter is
    /// hidden (the one rule of the state's pin, the kept batch and the batch CSV).
    pub fn mask_material(&self, material: &mut crate::views::applies::Text) {
        if !self.params.is_empty() {
            material.args = Hide::mask_args(&material.args);
        }
    }

    /// `args` with every number said as [`HIDDEN_NUMBER`] (texts stay: ids and keys).
    pub fn mask_args(args: &Args) -> Args {
        Args(
            args.iter()
                .map(|(name, a)| match a {
                    Arg::Text(_) => (*name, a.clone()),
                    _ => (*name, Arg::text(HIDDEN_NUMBER)),
                })
                .collect(),
        )
    }

    /// A link without its hidden parameters' pairs (the CSV's `# query` line; the query is
    /// canonical, [`crate::params::Params::to_query`]: its keys are written as they are).
    pub fn strip_query(&self, query: &str) -> String {
        let mut out = String::new();
        for pair in query.split('&') {
            if !self.param(pair.split('=').next().unwrap_or(pair)) {
                if !out.is_empty() {
                    out.push('&');
                }
                out.push_str(pair);
            }
        }
        out
    }

    /// The notices of the names neither table knows, and of a list cut to its limits.
    pub fn notices(&self) -> Vec<Notice> {
        super::lists::list_notices("hide", NoticeCode::HideUnknown, &self.unknown, self.cut)
    }
}
