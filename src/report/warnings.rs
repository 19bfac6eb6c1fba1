//! The validity warnings' texts, in one place: the sentence (a template and its arguments, built
//! by the law in [`crate::contact::ValidityWarning::args`]), the mark beside a flagged readout,
//! the words the spoken sentence adds, and the outputs each warning concerns.

use crate::contact::ValidityWarning;
use crate::text::render;

impl ValidityWarning {
    /// A plain sentence for a student, with the numbers that triggered it (in English; the
    /// page renders [`Self::template`] in its language with [`Self::args`]).
    pub fn message(&self) -> String {
        render(self.template(), &self.args())
    }

    /// The sentence with `{name}` placeholders for [`Self::args`].
    pub fn template(&self) -> &'static str {
        match self {
            ValidityWarning::SphereLargeStrain { .. } => {
                "The sphere is compressed by {ratio_pct} % of its diameter; Hertz's law (Eq. 2) and \
                 the elastic–plastic law (Eq. 3) assume small strains and are trusted only up to \
                 about {limit_pct} %."
            }
            ValidityWarning::SphereBeyondDiameter { .. } => {
                "The predicted displacement is {ratio_pct} % of the diameter: the sphere would be \
                 squashed to less than zero thickness, so these numbers are no longer physical."
            }
            ValidityWarning::PaperYieldJump => {
                "With Eq. 5 as printed (paper convention) the elastic–plastic law starts at \
                 √2 ≈ {sqrt2} times the Hertz yield force, so the force jumps by {jump_pct} % at the \
                 yield displacement; the continuous convention removes the jump."
            }
            ValidityWarning::CylinderLargeStroke { .. } => {
                "The platen stroke is {ratio_pct} % of the tablet height; the linear cylinder law \
                 (Eq. 1) is trusted only up to about {limit_pct} %."
            }
            ValidityWarning::CylinderSignChange { .. } => {
                "This tablet is tall (height/radius = {aspect_ratio}, limit {limit}): there Eq. 1 \
                 changes sign and predicts that the tablet gets longer when it is squeezed, which \
                 is not physical."
            }
            ValidityWarning::DiametralWideContact { .. } => {
                "The contact flat is {ratio_pct} % of the radius wide: the tensile stress 2F/(πDt) \
                 assumes a narrow load and failure starting at the centre; a load spread over a \
                 wide flat lowers the stress at the centre (Hondros 1959), so the breaking force \
                 is doubtful here (flagged above {limit_pct} %)."
            }
            ValidityWarning::DiametralPlasticContact { .. } => {
                "The contact pressure under the platens peaks at {peak_pressure} MPa, past the \
                 micro-yield strength s_y = {yield_strength} MPa: the contact flattens plastically, \
                 which moves the peak tensile stress away from the centre (Procopio, Zavaliangos \
                 & Cunningham 2003); neither the elastic line contact nor the tensile-strength \
                 formula includes it."
            }
            ValidityWarning::PittOutsideFit { .. } => {
                "Band/diameter W/D = {band_ratio} and thickness/diameter t/D = {thickness_ratio}: \
                 Pitt's formula is an empirical fit to tablets with W/D {band_min}–{band_max} and \
                 t/D {thickness_min}–{thickness_max}; outside them it is an extrapolation."
            }
            ValidityWarning::CrownBeyondDome { .. } => {
                "The flat on the crown has reached {ratio_pct} % of the tablet's radius: the dome \
                 is used up, the platen meets the band's edge, and the sphere law no longer \
                 describes the contact."
            }
            ValidityWarning::CrownAsSphere { .. } => {
                "Axially the domed face meets the platen as a sphere of the cup radius \
                 R_cup = {cup_radius} mm does: the sphere law is used with r_s = R_cup while the \
                 flat stays on the dome."
            }
            ValidityWarning::ElongatedNoContactLaw => {
                "The tensile stress of this elongated tablet is 2/3 of the round tablet's of the same \
                 width, for L/D ≥ 1.7: Pitt & Heasley's (2013) finite-element result for convex faces; \
                 for flat faces the lab's own assumption (a 2-D elasticity estimate gives 0.78–0.88 of \
                 Fell & Newton). USP <1217> notes that capsule-shaped tablets may best be broken in a \
                 three-point flexure test. No published law gives the platens' approach or the contact \
                 width across its short axis, so neither is shown, nor are their charts."
            }
        }
    }

    /// The API keys of the outputs the warning is about: the page flags their readouts.
    pub fn concerns(&self) -> &'static [&'static str] {
        match self {
            ValidityWarning::SphereLargeStrain { .. } => &["displacement_mm", "contact_radius_mm"],
            ValidityWarning::SphereBeyondDiameter { .. } => &["displacement_mm", "height_mm"],
            ValidityWarning::PaperYieldJump => &["yield_force_n", "plastic_onset_force_n"],
            ValidityWarning::CylinderLargeStroke { .. } => &["displacement_mm"],
            ValidityWarning::CylinderSignChange { .. } => &["displacement_mm"],
            ValidityWarning::DiametralWideContact { .. } => &[
                "tensile_stress_mpa",
                "breaking_force_n",
                "contact_radius_mm",
            ],
            // The elastic line contact's width and approach: the test's result, F_b and
            // 2F/(πDt), is the pharmacopoeia's formula whatever the contact does (issue 31: the
            // default test flagged its own result from 55 N).
            ValidityWarning::DiametralPlasticContact { .. } => {
                &["contact_radius_mm", "displacement_mm"]
            }
            ValidityWarning::PittOutsideFit { .. } => &["tensile_stress_mpa", "breaking_force_n"],
            ValidityWarning::CrownAsSphere { .. } => &["cup_radius_mm"],
            ValidityWarning::CrownBeyondDome { .. } => &["contact_radius_mm", "displacement_mm"],
            ValidityWarning::ElongatedNoContactLaw => &["tensile_stress_mpa"],
        }
    }

    /// The mark beside a flagged readout: most warnings are a law used past its validity; the
    /// paper convention's is a discontinuity of the printed Eq. 5.
    pub fn flag(&self) -> &'static str {
        match self {
            ValidityWarning::PaperYieldJump => "⚠ √2 jump at yield (Eq. 5 as printed)",
            ValidityWarning::CrownAsSphere { .. } => "ℹ crown loaded as a sphere of R_cup",
            ValidityWarning::PittOutsideFit { .. } => "⚠ outside Pitt's fitted range",
            ValidityWarning::ElongatedNoContactLaw => {
                "ℹ 2/3 of a round tablet (Pitt & Heasley 2013; flat: assumed)"
            }
            _ => "⚠ outside validity",
        }
    }

    /// What the spoken sentence adds when the warning concerns a spoken output.
    pub fn spoken(&self) -> &'static str {
        match self {
            ValidityWarning::SphereLargeStrain { .. }
            | ValidityWarning::CylinderLargeStroke { .. } => {
                "outside the small-strain range of the law"
            }
            ValidityWarning::SphereBeyondDiameter { .. } => "beyond the diameter, not physical",
            ValidityWarning::CylinderSignChange { .. } => {
                "past the sign change of Eq. 1, not physical"
            }
            ValidityWarning::PaperYieldJump => "at the √2 jump of Eq. 5 as printed",
            ValidityWarning::DiametralWideContact { .. } => {
                "contact too wide for the tensile-strength formula"
            }
            ValidityWarning::DiametralPlasticContact { .. } => "the contact flattens plastically",
            ValidityWarning::PittOutsideFit { .. } => "outside the range of Pitt's fit",
            ValidityWarning::CrownAsSphere { .. } => "crown loaded as a sphere of the cup radius",
            ValidityWarning::CrownBeyondDome { .. } => "the flat has reached the band's edge",
            ValidityWarning::ElongatedNoContactLaw => {
                "from Pitt and Heasley's elongated-tablet fit"
            }
        }
    }
}
