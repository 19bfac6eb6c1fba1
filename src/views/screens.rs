//! The task screens (issue 23; PhET's one screen per task): **Crush** (the axial load–unload of
//! a sphere, cylinder or biconvex tablet), **Breaking test** (the diametral test and the batch,
//! of round, capsule and oval tablets)
//! and **Lab** (everything). A screen says which controls its task shows up front, which sit
//! under "Advanced" and which it hides; which tests it admits; what entering it changes; and a
//! state without a `screen=` in its link opens on the screen it belongs to. The shell builds the
//! tab bar and places the controls from these rules (`schema.screens`, each parameter row's
//! `places`, `state.ui.screen`); it decides none of them.

use crate::params::key;
use serde::Serialize;

use crate::contact::{LoadTest, Shape, PRESETS};
use crate::params::{Group, Params, Spec, CUSTOM};

/// A task screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Screen {
    Crush,
    Breaking,
    Lab,
}

/// Where a screen puts a control.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Place {
    /// Up front: the task's own controls.
    Basic,
    /// Under "Advanced", closed by default: the research settings.
    Advanced,
    /// Not on this screen (the screen sets it, or its task has no use for it).
    Hidden,
}

/// The preset the breaking test opens on when the tablet in the lab cannot stand on its edge
/// (a sphere): a flat-faced tablet of a common excipient.
pub const BREAKING_PRESET: &str = "mcc-typical";

/// The research settings (issue 23: modes, resolution, yield convention, law, friction,
/// camera): under "Advanced" on every screen.
const RESEARCH: &[&str] = &[
    key::YIELD,
    key::LAW,
    key::MODES,
    key::RES,
    key::FRIC,
    key::CUT,
    key::AZ,
    key::EL,
    key::ZOOM,
    key::M,
    key::SEED,
    key::TABLET,
];

impl Screen {
    pub const ALL: [Screen; 3] = [Screen::Crush, Screen::Breaking, Screen::Lab];

    /// The link's `screen=` value.
    pub fn id(self) -> &'static str {
        match self {
            Screen::Crush => "crush",
            Screen::Breaking => "breaking",
            Screen::Lab => "lab",
        }
    }

    pub fn from_id(id: &str) -> Option<Screen> {
        Screen::ALL.into_iter().find(|s| s.id() == id)
    }

    /// The ids of the tab's label and of the sentence under the tab bar that says its task
    /// (their English in [`crate::i18n::UI_TEXTS`]).
    pub fn text_ids(self) -> (&'static str, &'static str) {
        match self {
            Screen::Crush => ("ui.screen.crush", "ui.screen.crush_intro"),
            Screen::Breaking => ("ui.screen.breaking", "ui.screen.breaking_intro"),
            Screen::Lab => ("ui.screen.lab", "ui.screen.lab_intro"),
        }
    }

    /// Whether a state loaded in `test` belongs on this screen.
    pub fn admits(self, test: LoadTest) -> bool {
        match self {
            Screen::Crush => test == LoadTest::Axial,
            Screen::Breaking => test == LoadTest::Diametral,
            Screen::Lab => true,
        }
    }

    /// The shapes the screen's shape menu offers: the crush those with an axial law (not the
    /// elongated tablets, [`Shape::has_axial_law`]); the breaking test those that stand on their
    /// edge (not the sphere, always loaded axially).
    pub fn shapes(self) -> Vec<Shape> {
        Shape::ALL
            .into_iter()
            .filter(|s| match self {
                Screen::Crush => s.has_axial_law(),
                Screen::Breaking => s.stands_on_edge(),
                Screen::Lab => true,
            })
            .collect()
    }

    /// The materials the screen's menu offers: those of its shapes, and a custom one.
    pub fn presets(self) -> Vec<&'static str> {
        let shapes = self.shapes();
        PRESETS
            .iter()
            .filter(|p| shapes.contains(&p.shape))
            .map(|p| p.id)
            .chain([CUSTOM])
            .collect()
    }

    /// Where this screen puts the control of `spec`.
    pub fn place(self, spec: &Spec) -> Place {
        let key = spec.key;
        if spec.group == Group::Play {
            // The crush's own state: Play's panel, no control.
            return Place::Hidden;
        }
        if RESEARCH.contains(&key) {
            return Place::Advanced;
        }
        match (self, key) {
            // The screen sets the test; the Lab offers both.
            (Screen::Crush | Screen::Breaking, key::TEST) => Place::Hidden,
            (_, key::SHAPE | key::PRESET | key::F) => Place::Basic,
            // The tensile strength decides the breaking force: the breaking test's lesson.
            (Screen::Breaking, key::TS) => Place::Basic,
            (Screen::Lab, _) => Place::Basic,
            // The batch panel's own button runs a batch: its size is a setting.
            (Screen::Crush, key::TS | key::BATCH) => Place::Hidden,
            // The material's values and the tablet's size: a preset sets them.
            _ => Place::Advanced,
        }
    }
}

/// The screen a state belongs to when its link names none: the breaking test for a diametral
/// test, the crush otherwise.
pub fn home(params: &Params) -> Screen {
    match params.effective_test() {
        LoadTest::Diametral => Screen::Breaking,
        LoadTest::Axial => Screen::Crush,
    }
}

/// What entering `screen` from `params` changes, as link keys and values (the page applies
/// them as one change): the crush loads along the axis; the breaking test stands a round tablet
/// on its edge, and a sphere gives way to [`BREAKING_PRESET`]. Nothing when the state already
/// belongs there, so a screen's own state survives a visit to another one and back.
pub fn entry(screen: Screen, params: &Params) -> Vec<(&'static str, &'static str)> {
    let test = params.effective_test();
    if screen.admits(test) {
        return Vec::new();
    }
    match screen {
        // An elongated tablet has no axial law: the crush takes the round tablet of its width.
        Screen::Crush if !params.shape.has_axial_law() => vec![
            (key::SHAPE, Shape::Cylinder.id()),
            (key::TEST, LoadTest::Axial.id()),
        ],
        Screen::Crush => vec![(key::TEST, LoadTest::Axial.id())],
        Screen::Breaking if params.shape.stands_on_edge() => {
            vec![(key::TEST, LoadTest::Diametral.id())]
        }
        Screen::Breaking => vec![
            (key::PRESET, BREAKING_PRESET),
            (key::TEST, LoadTest::Diametral.id()),
        ],
        Screen::Lab => Vec::new(),
    }
}

/// The screens as the schema gives them (`schema.screens`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ScreenRow<'a> {
    pub id: &'static str,
    pub title: &'a str,
    pub intro: &'a str,
    /// The choices its menus offer, by parameter key (a menu not named offers all of its row's).
    pub choices: Choices,
}

/// The menus a screen narrows, named by their parameter keys.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Choices {
    pub shape: Vec<&'static str>,
    pub preset: Vec<&'static str>,
}

impl Screen {
    pub fn choices(self) -> Choices {
        Choices {
            shape: self.shapes().into_iter().map(Shape::id).collect(),
            preset: self.presets(),
        }
    }
}

/// Where each screen puts a row, in the order of [`Screen::ALL`] (`schema.screens`).
pub fn places(spec: &Spec) -> Vec<Place> {
    Screen::ALL.into_iter().map(|s| s.place(spec)).collect()
}

/// The screens of a state (`state.ui.screens`): the one it belongs to, the ones that admit it
/// (a link's `screen=` naming another enters it), and what entering each changes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ScreensView {
    pub home: &'static str,
    pub admit: Vec<&'static str>,
    /// In the order of [`Screen::ALL`]: the change entering it makes, as a link's query (`""`
    /// for none).
    pub entry: Vec<String>,
}

pub fn screens_view(params: &Params) -> ScreensView {
    let test = params.effective_test();
    ScreensView {
        home: home(params).id(),
        admit: Screen::ALL
            .into_iter()
            .filter(|s| s.admits(test))
            .map(Screen::id)
            .collect(),
        entry: Screen::ALL
            .into_iter()
            .map(|s| {
                entry(s, params)
                    .iter()
                    .map(|(k, v)| format!("{k}={v}"))
                    .collect::<Vec<_>>()
                    .join("&")
            })
            .collect(),
    }
}
