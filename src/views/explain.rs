//! The current values the explanation's prose shows (`Lab.explainValues()`, the `[data-x]`
//! spans of www/teach/explainbody.js): each a text in the catalogue's language with its numbers
//! and units as arguments, so the shell states no value, symbol or unit of its own (issue 31).
//! An output the link hides reads `–`, as its readout says "hidden".

use crate::params::key;
use serde::Serialize;

use super::applies::{ui_text, Text};
use super::hide::Hide;
use crate::i18n::{output_text, param_choice, Catalogue};
use crate::model::State;
use crate::params::{spec, Kind};
use crate::report::{Out, OUTPUTS};
use crate::text::{Arg, Args};
use crate::units::Unit;

/// One span's value: the span's `data-x` and its text.
#[derive(Serialize)]
pub struct ExplainValue {
    pub x: &'static str,
    pub text: Text,
}

/// The spans: `data-x`, the output key whose value it says, a symbol before it (`F_y = …`),
/// its unit.
const VALUES: [(&str, &str, &str, Unit); 17] = [
    ("force", "force_n", "", Unit::N),
    ("omega", "displacement_mm", "", Unit::Mm),
    ("fy", "yield_force_n", "F_y = ", Unit::N),
    ("wy", "yield_displacement_mm", "ω′ = ", Unit::Mm),
    ("residual", "residual_displacement_mm", "ω_p = ", Unit::Mm),
    ("energy", "energy_absorbed_nmm", "", Unit::Nmm),
    ("fmax", "unload_from_n", "", Unit::N),
    ("height", "height_mm", "H = ", Unit::Mm),
    ("pde-rc", "pde_contact_radius_mm", "r_c = ", Unit::Mm),
    ("fb", "breaking_force_n", "", Unit::N),
    ("sigma", "tensile_stress_mpa", "", Unit::Mpa),
    ("ts", "tablet_strength_mpa", "", Unit::Mpa),
    ("b", "contact_radius_mm", "", Unit::Mm),
    // The stress map's figures (issue 34).
    ("centre", "centre_tension_mpa", "σ_x(0) = ", Unit::Mpa),
    ("p0", "peak_pressure_mpa", "p₀ = ", Unit::Mpa),
    ("tau", "max_shear_mpa", "τ_max = ", Unit::Mpa),
    ("tau-depth", "max_shear_depth_mm", "", Unit::Mm),
];

/// The number of output `key` in `state`, unless `hide` hides it.
fn number(state: &State, hide: &Hide, key: &str) -> Option<f64> {
    let o = OUTPUTS.iter().find(|o| o.has_key(key))?;
    match (o.value)(state) {
        Out::Number(v) if !hide.output(key) => Some(v),
        _ => None,
    }
}

/// A text of its own template (`{symbol}{value}`), not a catalogue's.
fn plain(template: &str, args: Vec<(&'static str, Arg)>) -> Text {
    Text {
        id: "",
        template: template.to_string(),
        args: Args(args),
    }
}

/// The explanation's values of `state`, as a page that hides `hide` says them, in the language
/// of `catalogue`.
pub fn explain_values(state: &State, catalogue: &Catalogue, hide: &Hide) -> Vec<ExplainValue> {
    let dash = || plain("–", vec![]);
    let mut out: Vec<ExplainValue> = VALUES
        .iter()
        .map(|&(x, key, symbol, unit)| {
            let text = match number(state, hide, key) {
                Some(v) => plain(
                    &format!("{symbol}{{value}}"),
                    vec![(
                        "value",
                        Arg::Quantity {
                            number: v,
                            unit: unit.symbol(),
                        },
                    )],
                ),
                None => dash(),
            };
            ExplainValue { x, text }
        })
        .collect();
    // The force as a share of the yield force, in whole per cent.
    let share = match (
        number(state, hide, "force_n"),
        number(state, hide, "yield_force_n"),
    ) {
        (Some(f), Some(fy)) if fy > 0.0 => plain(
            "{share} %",
            vec![(
                "share",
                Arg::Fixed {
                    number: 100.0 * f / fy,
                    decimals: 0,
                },
            )],
        ),
        _ => dash(),
    };
    out.push(ExplainValue {
        x: "yield-share",
        text: share,
    });
    // Broken at its breaking force, or intact: the readout's words.
    let broken = if state.broken {
        match number(state, hide, "broken_at_n").or(number(state, hide, "breaking_force_n")) {
            Some(f) => Text::new(
                catalogue,
                "ui.explain_broken_at",
                vec![(
                    "force",
                    Arg::Quantity {
                        number: f,
                        unit: Unit::N.symbol(),
                    },
                )],
            ),
            None => plain(ui_text(catalogue, "ui.explain_broken"), vec![]),
        }
    } else {
        plain(
            catalogue.get(&output_text("broken", "intact"), "intact"),
            vec![],
        )
    };
    out.push(ExplainValue {
        x: "broken",
        text: broken,
    });
    // The sphere law by its choice label; the convention in use by its words.
    let law = state.law.map(|m| {
        let english = match spec(key::LAW).map(|s| s.kind) {
            Some(Kind::Choice(c)) => c.iter().find(|(id, _)| *id == m.id()).map_or("", |c| c.1),
            _ => "",
        };
        plain(
            catalogue.get(&param_choice(key::LAW, m.id()), english),
            vec![],
        )
    });
    out.push(ExplainValue {
        x: "law",
        text: law.unwrap_or_else(dash),
    });
    out
}
