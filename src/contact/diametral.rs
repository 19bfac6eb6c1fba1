//! The breaking-force test (issue 14): a round tablet on its edge between two flat platens,
//! loaded across its diameter until it splits. The diametral loading and the tensile strength
//! come from USP <1217> "Tablet breaking force"; Ph. Eur. 2.9.8 "Resistance to crushing of
//! tablets" asks for 10 tablets, each in the same orientation to the force, and the mean,
//! minimum and maximum force (the batch, `strength.rs`).
//!
//! Equations (plain text; D = 2c diameter, t thickness at the contact — the band W for a biconvex
//! tablet —, F force, E* = E/(1−γ²) against rigid platens):
//!
//! - line contact half-width, each platen a cylinder-on-flat contact, R = D/2 (Johnson,
//!   Contact Mechanics 1985, §4.3 "Two-dimensional contact of cylindrical bodies", with P = F/t
//!   per unit length; cited by section: the equation numbers were not checked against the book):
//!   b = √(4 F R / (π t E*))
//! - approach of the two platens (the change of the loaded diameter), plane strain, rigid
//!   platens (Johnson 1985, the compression of a cylinder in line contact, §5.6 as cited so far;
//!   section and equation number not checked against the book; after Puttock & Thwaite 1969):
//!   Δ = (2 F (1−γ²) / (π t E)) · (2 ln(4R/b) − 1)
//!   checked in tests/contact_diametral.rs against an independent route: the exact disk stress
//!   field of Hertz-distributed antipodal loads (Flamant pairs plus the uniform tension of
//!   Timoshenko & Goodier, Theory of Elasticity §41), its strain integrated along the diameter.
//!   Johnson's form is the small-contact limit and under-estimates Δ, the more the wider the
//!   contact: at b/R = 0.012, 0.04, 0.11 and 0.24 by 0.063, 0.26, 0.84 and 2.1 % at ν = 0.12
//!   (lactose, Table 1), and by 0.041, 0.16, 0.50 and 1.1 % at ν = 0.3 (about 0.087·b/R and
//!   0.046·b/R at b/R = 0.24; tests/contact_diametral.rs recomputes each figure at its ν).
//!   Plane strain also under-estimates the approach of a thin tablet (t small against D): its
//!   faces are free, so it is nearer plane stress, ε_yy = (σ_yy − γ σ_xx)/E, whose approach
//!   (the same disk stresses, integrated the same way) is 1.5 % larger at γ = 0.12 and 9.9–10.4 %
//!   larger at γ = 0.3 over b/R 0.012–0.24 (the same test); the lab does not correct for it.
//! - tensile stress at the centre, flat faces (Hondros 1959; Fell & Newton 1970):
//!   σ_t = 2F / (π D t)
//! - biconvex faces (Pitt, Newton & Stanley, "Tensile fracture of doubly-convex cylindrical
//!   discs under diametral loading", J. Mater. Sci. 23 (1988) 2723–2728; an empirical fit on
//!   gypsum compacts, not an elasticity solution; quoted in USP <1217>), overall thickness t,
//!   band W:
//!   σ_t = 10F/(πD²) · (2.84 t/D − 0.126 t/W + 3.15 W/D + 0.01)⁻¹
//! - elongated tablets, capsule- and oval-shaped, loaded across the short axis D (Pitt &
//!   Heasley, "Determination of the tensile strength of elongated tablets", Powder Technol. 238
//!   (2013) 169–175; 2-D and 3-D finite-element analysis): the peak principal tensile stress
//!   falls as the tablet is elongated and reaches a limit for L/D > 1.7, about 2/3 of the round
//!   tablet's, so for a convex-faced elongated tablet
//!   σ_t = (2/3)·10F/(πD²)·(2.84 t/D − 0.126 t/W + 3.15 W/D + 0.01)⁻¹
//!   with D the short axis, t the overall thickness, W the wall (band) height. What was checked:
//!   the formula, the symbols and the 1.7 limit against the paper's abstract (its first page,
//!   found with the search tool; the full text was not on this machine). Not checked: the
//!   ranges of t/D and W/D they analysed (the warning uses Pitt 1988's), and whether they give a
//!   flat-faced form; the lab applies the same 2/3 to Fell–Newton for a flat-faced elongated
//!   tablet (W = t), from the abstract's "2/3 that calculated for circular tablets". For
//!   1 < L/D < 1.7 no published form is known to us: the lab offers these shapes from L/D = 1.7
//!   ([`ELONGATED_MIN_ASPECT`]). No published law gives the approach or the contact width of an
//!   elongated tablet (a capsule's flat side meets the platen over an area): they are not shown.
//! - breaking force: σ_t(F_b) = σ_strength, F_b = π D t σ / 2 (flat), F_b = σ π D² k / 10 with
//!   k the Pitt bracket (biconvex). Both σ_t are linear in F, so F_b = σ / (σ_t per newton).
//!
//! Symbols and units: mm, N, MPa.
//!
//! Validity (flagged by [`ValidityWarning`]): Fell–Newton assumes brittle, linear-elastic failure
//! that starts at the centre under a narrow load. A load distributed over a wide contact flat
//! lowers the tensile stress at the centre (Hondros 1959, the load spread over an arc), so the
//! formula fails for wide contacts. Procopio, Zavaliangos & Cunningham (J. Mater. Sci. 38, 2003,
//! 3629) show by finite elements that plasticity, the contact flattening plastically, moves the
//! maximum tensile stress away from the centre: a contact whose Hertz peak pressure
//! p_0 = 2F/(πbt) passes the micro-yield strength s_y is flagged for that; [`WIDE_CONTACT_LIMIT`] b/R = 0.1 is the threshold used here (a chosen round value at
//! the low end of the 0.1–0.2 range of issue 14, not a number from that paper). Pitt's fit is
//! flagged outside the ranges [`PITT_BAND_RANGE`] (W/D) and [`PITT_THICKNESS_RANGE`] (t/D),
//! the ranges of the compacts Pitt et al. (1988) tested as commonly quoted (W/D 0.06–0.3,
//! t/D 0.12–0.44; not checked against the paper itself here, which was not at hand). Podczeck,
//! Drake & Newton (Int. J. Pharm. 454, 2013, 412) re-examined doubly convex tablets by 3D FEM
//! over W/D 0.06–0.5 and D/R 0.25–1.85.

use std::f64::consts::PI;

use super::validity::{Regime, ValidityWarning};

/// b/R above which the Fell–Newton stress is flagged (module doc).
pub const WIDE_CONTACT_LIMIT: f64 = 0.1;
/// W/D over which Pitt et al. (1988) fitted their formula.
pub const PITT_BAND_RANGE: (f64, f64) = (0.06, 0.3);
/// t/D over which Pitt et al. (1988) fitted their formula.
pub const PITT_THICKNESS_RANGE: (f64, f64) = (0.12, 0.44);

/// L/D from which Pitt & Heasley (2013) found the peak tensile stress of an elongated tablet at
/// its limit, 2/3 of the round tablet's: their formula holds from here on. For 1 < L/D < 1.7
/// no published form is known to us, so the lab offers elongated tablets from L/D = 1.7.
pub const ELONGATED_MIN_ASPECT: f64 = 1.7;
/// Pitt & Heasley (2013): the limiting peak tensile stress of a convex-faced elongated tablet is
/// about 2/3 of the round tablet's of the same width D. A flat-faced one takes the same 2/3 of
/// Fell & Newton by the lab's own assumption: their formula is for convex faces, and an
/// independent 2-D elasticity estimate gives 0.78–0.88 of Fell & Newton for a narrow contact
/// (issue 34's audit); USP <1217> remarks that capsule-shaped tablets may best be broken in a
/// three-point flexure test.
pub const ELONGATED_STRESS_FACTOR: f64 = 2.0 / 3.0;

/// How the platens load a round tablet.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LoadTest {
    /// Along the axis (the paper's Eq. 1 for a flat cylinder; the sphere laws for a crown).
    #[default]
    Axial,
    /// Across a diameter, to fracture: the breaking-force test.
    Diametral,
}

impl LoadTest {
    pub const ALL: [LoadTest; 2] = [LoadTest::Axial, LoadTest::Diametral];

    pub fn id(self) -> &'static str {
        match self {
            LoadTest::Axial => "axial",
            LoadTest::Diametral => "diametral",
        }
    }

    pub fn from_id(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|t| t.id() == id)
    }
}

/// How an elongated tablet (capsule, oval) lies between the platens of the breaking test
/// (issue 33 §6). Ph. Eur. 2.9.8 asks every tablet in the same orientation and that it be
/// recorded; for oblong tablets USP <1217> (SOTAX's reading) asks the most reproducible one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Orientation {
    /// On its edge, its length along the platens, loaded across its width D (the short
    /// axis): the one Pitt & Heasley's (2013) tensile-strength formula covers.
    #[default]
    AcrossWidth,
    /// Loaded end to end, along its length L. The lab has no formula of the stress that breaks
    /// a tablet so loaded (Pitt & Heasley's is across the width), so it offers this orientation
    /// only to refuse it, saying why: a tester offers it, and a student should learn why not.
    AlongLength,
}

impl Orientation {
    pub const ALL: [Orientation; 2] = [Orientation::AcrossWidth, Orientation::AlongLength];

    pub fn id(self) -> &'static str {
        match self {
            Orientation::AcrossWidth => "width",
            Orientation::AlongLength => "length",
        }
    }

    pub fn from_id(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|o| o.id() == id)
    }

    /// How a tablet of `shape` lies in the breaking test, as a report records it (Ph. Eur.
    /// 2.9.8 asks it): an elongated one across its width, the one orientation with a law; a
    /// round one across a diameter (`diameter`).
    pub fn recorded(shape: super::Shape) -> &'static str {
        if shape.is_elongated() {
            Orientation::AcrossWidth.id()
        } else {
            "diameter"
        }
    }
}

/// Geometry of a round tablet in the diametral test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tablet {
    /// Diameter D = 2c (mm).
    pub diameter_mm: f64,
    /// Overall thickness t (mm).
    pub thickness_mm: f64,
    /// Band (land) thickness W (mm): `None` for a flat-faced tablet (W = t).
    pub band_mm: Option<f64>,
    /// Overall length L (mm) of an elongated (capsule or oval) tablet loaded across its short
    /// axis D, L/D ≥ [`ELONGATED_MIN_ASPECT`]; `None` for a round tablet.
    pub length_mm: Option<f64>,
}

impl Tablet {
    /// The length of the line contact: the band of a biconvex tablet, else the thickness.
    pub fn contact_length_mm(&self) -> f64 {
        self.band_mm.unwrap_or(self.thickness_mm)
    }

    /// Pitt's bracket 2.84 t/D − 0.126 t/W + 3.15 W/D + 0.01 (Pitt et al. 1988).
    pub fn pitt_bracket(&self) -> Option<f64> {
        let (d, t) = (self.diameter_mm, self.thickness_mm);
        self.band_mm
            .map(|w| 2.84 * t / d - 0.126 * t / w + 3.15 * w / d + 0.01)
    }

    /// The band W₀ (mm) at which Pitt's bracket is 0 for this D and t: the fit gives a stress
    /// for W > W₀ only (the bracket grows with W). Bracket·W = (3.15/D) W² + (2.84 t/D + 0.01) W
    /// − 0.126 t, a quadratic with one positive root.
    pub fn pitt_band_root_mm(&self) -> f64 {
        let (d, t) = (self.diameter_mm, self.thickness_mm);
        let (a, b, c) = (3.15 / d, 2.84 * t / d + 0.01, -0.126 * t);
        (-b + (b * b - 4.0 * a * c).sqrt()) / (2.0 * a)
    }

    /// The thickness t (mm) above which a band W = f·t has a positive Pitt bracket on a tablet
    /// of diameter D: the bracket at W = f·t is (2.84 + 3.15 f) t/D − 0.126/f + 0.01.
    pub fn pitt_min_thickness_mm(diameter_mm: f64, band_fraction: f64) -> f64 {
        let f = band_fraction;
        diameter_mm * (0.126 / f - 0.01) / (2.84 + 3.15 * f)
    }

    /// Whether the tablet is elongated (a capsule or an oval across its short axis).
    pub fn is_elongated(&self) -> bool {
        self.length_mm.is_some()
    }

    /// σ_t per newton of force (1/mm²): Fell–Newton 2/(πDt), or Pitt 10/(πD² k); for an
    /// elongated tablet 2/3 of either (Pitt & Heasley 2013 for convex faces; for flat ones the
    /// lab's assumption, [`ELONGATED_STRESS_FACTOR`]). `None` when Pitt's bracket is ≤ 0
    /// (a band so thin the fit has no meaning).
    pub fn tensile_stress_per_n(&self) -> Option<f64> {
        let d = self.diameter_mm;
        let round = match self.pitt_bracket() {
            // Pitt, Newton & Stanley (1988), J. Mater. Sci. 23, 2723: σ_t = 10F/(πD²)·(2.84 t/D − 0.126 t/W + 3.15 W/D + 0.01)⁻¹.
            Some(k) => (k > 0.0).then(|| 10.0 / (PI * d * d * k))?,
            // Fell & Newton (1970), Hondros: σ_t = 2F/(πDt).
            None => 2.0 / (PI * d * self.thickness_mm),
        };
        // Pitt & Heasley (2013), Powder Technol. 238, 169, for L/D ≥ 1.7 (module doc):
        // σ_t = (2/3)·10F/(πD²)·(2.84 t/D − 0.126 t/W + 3.15 W/D + 0.01)⁻¹, D the short axis;
        // flat-faced, 2/3 of Fell–Newton: the lab's assumption (ELONGATED_STRESS_FACTOR).
        Some(match self.length_mm {
            Some(_) => ELONGATED_STRESS_FACTOR * round,
            None => round,
        })
    }

    /// The tensile stress at the centre at force F (MPa).
    pub fn tensile_stress_mpa(&self, force_n: f64) -> Option<f64> {
        self.tensile_stress_per_n().map(|k| k * force_n)
    }

    /// The force at which σ_t reaches the strength (N): πDt·σ/2 flat, σπD²k/10 biconvex.
    pub fn breaking_force_n(&self, strength_mpa: f64) -> Option<f64> {
        self.tensile_stress_per_n().map(|k| strength_mpa / k)
    }

    /// Hertz line-contact half-width b = √(4FR/(πtE*)), R = D/2 (Johnson 1985, ch. 4)
    /// (mm).
    pub fn contact_half_width_mm(&self, effective_modulus_mpa: f64, force_n: f64) -> f64 {
        let r = 0.5 * self.diameter_mm;
        (4.0 * force_n * r / (PI * self.contact_length_mm() * effective_modulus_mpa)).sqrt()
    }

    /// Approach of the platens Δ (mm): Johnson (1985), a cylinder in line contact (module doc),
    /// plane strain, rigid platens, Δ = (2F(1−γ²)/(πtE))·(2 ln(4R/b) − 1); 0 at F = 0.
    pub fn approach_mm(&self, youngs_modulus_mpa: f64, poisson_ratio: f64, force_n: f64) -> f64 {
        if force_n <= 0.0 {
            return 0.0;
        }
        let e_star = super::hertz::effective_modulus_mpa(youngs_modulus_mpa, poisson_ratio);
        let b = self.contact_half_width_mm(e_star, force_n);
        let r = 0.5 * self.diameter_mm;
        2.0 * force_n / (PI * self.contact_length_mm() * e_star) * (2.0 * (4.0 * r / b).ln() - 1.0)
    }

    /// Peak pressure of the line contact p_0 = 2P/(πb), P = F/t per unit length (Johnson 1985,
    /// §4.3) (MPa); 0 at F = 0.
    pub fn peak_pressure_mpa(&self, force_n: f64, half_width_mm: f64) -> f64 {
        if force_n <= 0.0 || half_width_mm <= 0.0 {
            return 0.0;
        }
        2.0 * force_n / (PI * half_width_mm * self.contact_length_mm())
    }

    /// Whether the line contact flattens plastically: elastic Hertz is the contact's law only
    /// while its peak pressure p_0 (Johnson 1985, ch. 4) stays below the micro-yield strength s_y;
    /// past it the contact flows, which moves the peak tensile stress off the centre (Procopio,
    /// Zavaliangos & Cunningham 2003). The one
    /// rule of the contact's regime and of its warning.
    pub fn flattens_plastically(&self, force_n: f64, half_width_mm: f64, yield_mpa: f64) -> bool {
        yield_mpa > 0.0 && self.peak_pressure_mpa(force_n, half_width_mm) > yield_mpa
    }

    /// The regime of the line contact at force F with half-width b: elastic–plastic once it
    /// [flattens plastically](Self::flattens_plastically), else elastic.
    pub fn contact_regime(&self, force_n: f64, half_width_mm: f64, yield_mpa: f64) -> Regime {
        if self.flattens_plastically(force_n, half_width_mm, yield_mpa) {
            Regime::ElasticPlastic
        } else {
            Regime::Elastic
        }
    }

    /// The validity warnings at force F with contact half-width b; `yield_mpa`: the contact
    /// pressure at which the material flows (the micro-yield strength s_y, as for the sphere).
    pub fn warnings(
        &self,
        force_n: f64,
        half_width_mm: f64,
        yield_mpa: f64,
    ) -> Vec<ValidityWarning> {
        let mut out = Vec::new();
        let ratio = half_width_mm / (0.5 * self.diameter_mm);
        if ratio > WIDE_CONTACT_LIMIT {
            out.push(ValidityWarning::DiametralWideContact { ratio });
        }
        if self.flattens_plastically(force_n, half_width_mm, yield_mpa) {
            out.push(ValidityWarning::DiametralPlasticContact {
                peak_pressure_mpa: self.peak_pressure_mpa(force_n, half_width_mm),
                yield_mpa,
            });
        }
        if self.is_elongated() {
            out.push(ValidityWarning::ElongatedNoContactLaw);
        }
        if let Some(w) = self.band_mm {
            let (band, thick) = (w / self.diameter_mm, self.thickness_mm / self.diameter_mm);
            let outside = |x: f64, (lo, hi): (f64, f64)| x < lo || x > hi;
            if outside(band, PITT_BAND_RANGE) || outside(thick, PITT_THICKNESS_RANGE) {
                out.push(ValidityWarning::PittOutsideFit {
                    band_ratio: band,
                    thickness_ratio: thick,
                });
            }
        }
        out
    }
}
