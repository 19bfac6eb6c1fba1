//! The spoken sentence of a state (the page's aria-live text), as parts in the catalogue's
//! language.

use serde::Serialize;

use crate::contact::{LoadTest, Shape};
use crate::i18n::{output_text, spoken_diametral, spoken_phrase, warning, Catalogue, Tr, ENGLISH};
use crate::model::State;
use crate::report::{Out, Spoken, OUTPUTS};

/// One part of the spoken sentence: a number the page formats (`key` of `outputs`, with its
/// phrase before it) or a text said as it is.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum SpokenPart<'a> {
    Number {
        phrase: Tr<'a>,
        #[serde(serialize_with = "crate::report::interned")]
        key: &'static str,
        #[serde(serialize_with = "crate::report::interned")]
        unit: &'static str,
    },
    Text {
        text: Tr<'a>,
    },
}

/// The spoken sentence of a state, as parts (the page formats the numbers and joins them).
pub fn spoken(state: &State) -> Vec<SpokenPart<'static>> {
    spoken_in(state, &ENGLISH)
}

/// [`spoken`] in the language of `catalogue`.
pub fn spoken_in<'a>(state: &State, catalogue: &'a Catalogue) -> Vec<SpokenPart<'a>> {
    let tr = |id: &str, english: &'static str| catalogue.tr(id, english);
    let mut parts = Vec::new();
    let mut spoken_keys = Vec::new();
    for o in OUTPUTS {
        match (o.spoken, (o.value)(state)) {
            (Spoken::Phrase(sphere, cylinder), Out::Number(_)) if o.applies(state) => {
                let (id, phrase) = match (state.test, o.diametral, state.shape) {
                    (LoadTest::Diametral, Some((_, phrase)), _) => {
                        (spoken_diametral(o.name), phrase)
                    }
                    (_, _, Shape::Cylinder) => (
                        spoken_phrase(o.name, (sphere, cylinder), Shape::Cylinder),
                        cylinder,
                    ),
                    _ => (
                        spoken_phrase(o.name, (sphere, cylinder), Shape::Sphere),
                        sphere,
                    ),
                };
                parts.push(SpokenPart::Number {
                    phrase: tr(&id, phrase),
                    key: o.key(),
                    unit: o.unit.symbol(),
                });
                spoken_keys.push(o.key());
            }
            (Spoken::Label { unless }, Out::Text { id, label }) if unless != Some(id) => {
                parts.push(SpokenPart::Text {
                    text: tr(&output_text(o.name, id), label),
                });
            }
            _ => {}
        }
    }
    for w in &state.warnings {
        let text = tr(&warning(w.id(), "spoken"), w.spoken());
        let concerns_spoken = w
            .concerns()
            .iter()
            .any(|k| spoken_keys.iter().any(|s| s == k));
        if concerns_spoken && !parts.contains(&SpokenPart::Text { text }) {
            parts.push(SpokenPart::Text { text });
        }
    }
    parts
}
