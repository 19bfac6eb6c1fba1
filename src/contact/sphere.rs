//! A sphere (the paper's granule or spherical tablet) crushed between two rigid flat platens:
//! Hertz (Eq. 2) below yield, Antonyuk (Eq. 3) above, yield from Eq. (5), contact radii (Eq. 6).
//!
//! Equations (plain text; ω is the total displacement between the platens, d = 2 r_s):
//!
//! - E* = E/(1−γ²)
//! - ω' = c·r_s (π s_y / (2E*))², c = 1 (paper, Eq. 5 as printed) or 2 (continuous, science.md §3.3)
//! - F_y = F_e(ω') = (E*/3) √(2 r_s) ω'^(3/2)                              Eq. (2) at yield
//! - F_ep(ω') = (π/3) s_y r_s ω' (= F_y continuous, = √2·F_y paper)        science.md §3.3
//! - loading by force:
//!   - F ≤ F_y:             ω = ω' (F/F_y)^(2/3)                               Eq. (2) inverted
//!   - F_y < F ≤ F_ep(ω'):  ω = ω'  (paper only: the force jumps at ω', a vertical segment)
//!   - F > F_ep(ω'):        ω from Eq. (3), stable form of science.md §3.6
//! - loading by displacement: F = F_y (ω/ω')^(3/2) for ω ≤ ω', else
//!   F = (π/2) s_y r_s [ω − (1/3) ω'^(1/3) ω^(2/3)]                          science.md §3.2
//! - contact radii: r_c = √(r_s ω) (Eq. 6, the paper's); a_mech = √(r_s ω/2) (area implied by
//!   Eqs. 2–3); a_geo = √(r_s ω − ω²/4) (exact truncation of the sphere by ω/2 per pole);
//!   science.md §3.4.
//!
//! Symbols and units: r_s radius (mm), E Young's modulus (MPa), γ Poisson ratio (–), s_y micro-yield
//! strength (MPa), F force (N), ω displacement (mm).
//!
//! Validity: small strain, ω/d ≲ 0.1 (flagged by [`ValidityWarning::SphereLargeStrain`]);
//! frictionless rigid platens; no adhesion; quasi-static.
//!
//! References: Ahmat et al. (≈2011) Eqs. (2)–(6); Antonyuk et al. (2010); Hertz (1882);
//! reference/science.md §§3.1–3.6.

use super::antonyuk::{self, YieldConvention};
use super::error::{self, derived_ok, finite_or, ContactError};
use super::hertz;
use super::series::Series;
use super::thornton_ning::{self, SphereModel};
use super::validity::{Regime, ValidityWarning, SPHERE_STRAIN_LIMIT};

/// Material and size of a spherical granule or tablet (one row of Table 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphereMaterial {
    /// Sphere radius r_s (mm), > 0.
    pub radius_mm: f64,
    /// Young's modulus E (MPa = N/mm²), > 0.
    pub youngs_modulus_mpa: f64,
    /// Poisson ratio γ (–), in [0, 0.5).
    pub poisson_ratio: f64,
    /// Micro-yield strength s_y (MPa), the contact pressure at yield, > 0 (Table 1 "S_y").
    pub micro_yield_strength_mpa: f64,
}

/// The validated sphere law in one yield convention, with E*, ω', F_y and F_ep(ω') cached.
///
/// All methods are total: bad input gives a [`ContactError`], outputs are never NaN.
#[derive(Clone, Debug, PartialEq)]
pub struct SphereLaw {
    material: SphereMaterial,
    convention: YieldConvention,
    model: SphereModel,
    effective_modulus_mpa: f64,
    yield_displacement_mm: f64,
    yield_force_n: f64,
    plastic_onset_force_n: f64,
}

/// The state of the sphere at one force on the loading curve.
#[derive(Clone, Debug, PartialEq)]
pub struct SphereState {
    /// Axial force F (N).
    pub force_n: f64,
    /// Total displacement ω between the platens, both contacts together (mm).
    pub displacement_mm: f64,
    /// Eq. (6), r_c = √(r_s ω): the paper's contact radius (mm).
    pub contact_radius_mm: f64,
    /// a_mech = √(r_s ω/2): the contact radius implied by Eqs. (2)–(3), science.md §3.4 (mm).
    pub mechanical_contact_radius_mm: f64,
    /// a_geo = √(r_s ω − ω²/4): exact flat of a sphere truncated by ω/2 per pole, science.md §3.4
    /// (mm); 0 once ω ≥ 4 r_s, where the formula has no meaning.
    pub geometric_contact_radius_mm: f64,
    /// Elastic for F ≤ F_y, elastic–plastic above (including the paper convention's plateau).
    pub regime: Regime,
    /// Validity flags for this state.
    pub warnings: Vec<ValidityWarning>,
}

/// Least number of points a sampled curve gets, whatever `samples` asks for.
const MIN_SAMPLES: usize = 2;

impl SphereLaw {
    /// Validates the material and caches E* = E/(1−γ²), ω' (Eq. 5 in `convention`),
    /// F_y = F_e(ω') (Eq. 2) and F_ep(ω') = (π/3) s_y r_s ω' (science.md §3.3).
    ///
    /// Errors: non-finite values; radius ≤ 0; E ≤ 0; γ outside [0, 0.5); s_y ≤ 0; or a ratio
    /// s_y/E so extreme that ω' or F_y is not a normal finite f64.
    pub fn new(
        material: SphereMaterial,
        convention: YieldConvention,
    ) -> Result<Self, ContactError> {
        Self::with_model(material, convention, SphereModel::Antonyuk)
    }

    /// The law in another [`SphereModel`]. Thornton–Ning and Hertz use the continuous
    /// convention's yield point whatever `convention` says (their F_y is the Hertz force at the
    /// shared δ_y; Hertz reports it but never yields).
    pub fn with_model(
        material: SphereMaterial,
        convention: YieldConvention,
        model: SphereModel,
    ) -> Result<Self, ContactError> {
        let convention = match model {
            SphereModel::Antonyuk => convention,
            _ => YieldConvention::Continuous,
        };
        let r = error::positive("radius_mm", material.radius_mm, "> 0 mm")?;
        let e = error::positive("youngs_modulus_mpa", material.youngs_modulus_mpa, "> 0 MPa")?;
        let nu = error::poisson(material.poisson_ratio)?;
        let sy = error::positive(
            "micro_yield_strength_mpa",
            material.micro_yield_strength_mpa,
            "> 0 MPa",
        )?;
        let e_star = hertz::effective_modulus_mpa(e, nu);
        if !derived_ok(e_star) {
            return Err(error::err(
                "youngs_modulus_mpa",
                e,
                "> 0 MPa and small enough that E/(1−γ²) is finite",
            ));
        }
        // Eq. (5), Ahmat et al., in the chosen convention (science.md §3.3).
        let w_y = convention.yield_displacement_mm(r, e_star, sy);
        // Eq. (2) at ω = ω'.
        let f_y = hertz::force_n(e_star, r, w_y);
        let f_onset = match convention {
            // Equal by construction (science.md §3.3); reuse F_y so the curve is exactly C⁰.
            YieldConvention::Continuous => f_y,
            YieldConvention::Paper => antonyuk::onset_force_n(r, sy, w_y),
        };
        if !(derived_ok(w_y) && derived_ok(f_y) && derived_ok(f_onset)) {
            return Err(error::err(
                "micro_yield_strength_mpa",
                sy,
                "> 0 MPa, with s_y/E and r_s such that the yield displacement and force are \
                 finite, non-zero numbers",
            ));
        }
        Ok(Self {
            material,
            convention,
            model,
            effective_modulus_mpa: e_star,
            yield_displacement_mm: w_y,
            yield_force_n: f_y,
            plastic_onset_force_n: f_onset,
        })
    }

    /// The validated material.
    pub fn material(&self) -> SphereMaterial {
        self.material
    }

    /// The yield convention (which form of Eq. 5).
    pub fn convention(&self) -> YieldConvention {
        self.convention
    }

    /// The law past yield.
    pub fn model(&self) -> SphereModel {
        self.model
    }

    /// Whether the law is elastic at force F: at or below F_y, or Hertz at any force.
    pub fn is_elastic_at(&self, force_n: f64) -> bool {
        self.model == SphereModel::Hertz || force_n <= self.yield_force_n
    }

    /// E* = E/(1−γ²) (MPa), the effective modulus against a rigid platen (science.md §1).
    pub fn effective_modulus_mpa(&self) -> f64 {
        self.effective_modulus_mpa
    }

    /// ω' (mm): Eq. (5) solved for the yield displacement in the chosen convention
    /// (paper: r_s(πs_y/2E*)²; continuous: 2r_s(πs_y/2E*)², science.md §3.3).
    pub fn yield_displacement_mm(&self) -> f64 {
        self.yield_displacement_mm
    }

    /// F_y = F_e(ω') (N): the Hertz force (Eq. 2) at the yield displacement.
    pub fn yield_force_n(&self) -> f64 {
        self.yield_force_n
    }

    /// F_ep(ω') = (π/3) s_y r_s ω' (N): where Eq. (3) starts (science.md §3.3). Equals F_y in the
    /// continuous convention and √2·F_y in the paper convention.
    pub fn plastic_onset_force_n(&self) -> f64 {
        self.plastic_onset_force_n
    }

    /// Loading displacement ω(F) (mm): Eq. (2) inverted for F ≤ F_y, ω' on the paper
    /// convention's plateau F_y < F ≤ F_ep(ω'), Eq. (3) in the stable form of science.md §3.6
    /// above. Non-decreasing in F.
    ///
    /// Errors: F non-finite or < 0; F so large that ω overflows.
    pub fn displacement_mm(&self, force_n: f64) -> Result<f64, ContactError> {
        let f = error::non_negative("force_n", force_n, ">= 0 N")?;
        let (r, sy) = (
            self.material.radius_mm,
            self.material.micro_yield_strength_mpa,
        );
        let w = if self.is_elastic_at(f) {
            // Eq. (2), Ahmat et al., inverted; relative to (ω', F_y) so ω(F_y) = ω' exactly.
            self.yield_displacement_mm * (f / self.yield_force_n).powf(2.0 / 3.0)
        } else if self.model == SphereModel::ThorntonNing {
            thornton_ning::displacement_mm(r, sy, self.yield_displacement_mm, self.yield_force_n, f)
        } else if f <= self.plastic_onset_force_n {
            // Paper convention only: the force rises from F_e(ω') to F_ep(ω') = √2·F_e(ω') at
            // ω = ω' (science.md §3.3); a monotone ω(F) stays there.
            self.yield_displacement_mm
        } else {
            // Eq. (3), Antonyuk et al. 2010; stable form, reference/science.md §3.6.
            antonyuk::displacement_mm(self.yield_displacement_mm, self.plastic_onset_force_n, f)
        };
        finite_or(
            "force_n",
            force_n,
            w,
            ">= 0 N and small enough that ω is finite",
        )
    }

    /// Loading force F(ω) (N), explicit: Eq. (2) for ω ≤ ω', otherwise
    /// F_ep(ω) = (π/2) s_y r_s [ω − (1/3) ω'^(1/3) ω^(2/3)] (science.md §3.2, the law Eq. 3
    /// inverts). At ω = ω' in the paper convention it returns the lower end F_y of the jump.
    ///
    /// Errors: ω non-finite or < 0; ω so large that F overflows.
    pub fn force_n(&self, displacement_mm: f64) -> Result<f64, ContactError> {
        let w = error::non_negative("displacement_mm", displacement_mm, ">= 0 mm")?;
        let (r, sy) = (
            self.material.radius_mm,
            self.material.micro_yield_strength_mpa,
        );
        let f = if w <= self.yield_displacement_mm || self.model == SphereModel::Hertz {
            // Eq. (2), Ahmat et al., relative to (ω', F_y).
            self.yield_force_n * (w / self.yield_displacement_mm).powf(1.5)
        } else if self.model == SphereModel::ThorntonNing {
            thornton_ning::force_n(r, sy, self.yield_displacement_mm, self.yield_force_n, w)
        } else {
            // Explicit inverse of Eq. (3), science.md §3.2.
            antonyuk::force_n(self.yield_displacement_mm, self.plastic_onset_force_n, w)
        };
        finite_or(
            "displacement_mm",
            displacement_mm,
            f,
            ">= 0 mm and small enough that F is finite",
        )
    }

    /// The loading state at force F: ω, the three contact radii of science.md §3.4 (Eq. 6,
    /// mechanical, geometric), the regime and the validity warnings.
    pub fn state(&self, force_n: f64) -> Result<SphereState, ContactError> {
        let w = self.displacement_mm(force_n)?;
        let r = self.material.radius_mm;
        let regime = if self.is_elastic_at(force_n) {
            Regime::Elastic
        } else {
            Regime::ElasticPlastic
        };
        let mut warnings = self.strain_warnings(w);
        if self.convention == YieldConvention::Paper && force_n >= self.yield_force_n {
            warnings.push(ValidityWarning::PaperYieldJump);
        }
        Ok(SphereState {
            force_n,
            displacement_mm: w,
            // Eq. (6), Ahmat et al.
            contact_radius_mm: (r * w).sqrt(),
            // Contact area of Eqs. (2)–(3), science.md §3.4.
            mechanical_contact_radius_mm: (0.5 * r * w).sqrt(),
            // Exact truncation, science.md §3.4; clamp keeps ω > 4 r_s from giving NaN.
            geometric_contact_radius_mm: (w * (r - 0.25 * w)).max(0.0).sqrt(),
            regime,
            warnings,
        })
    }

    /// The loading curve from F = 0 to `max_force_n`, sampled uniformly in ω plus a geometric
    /// cluster on both sides of ω' so the kink at yield is resolved. Contains the yield point
    /// (ω', F_y) exactly and, in the paper convention, both ends of the vertical jump
    /// (ω', F_y) and (ω', F_ep(ω')). Sorted by force; ω is non-decreasing. Contact radius is
    /// Eq. (6). About `samples` points (at least 2; up to 3 more for the yield
    /// points and F_max). Invalid `max_force_n` gives an empty series.
    pub fn loading_curve(&self, max_force_n: f64, samples: usize) -> Series {
        self.loading_curve_sampled(max_force_n, samples, true)
    }

    /// The loading curve with `marks` false: uniform in ω only, no points at the yield and no
    /// cluster around it, for a page that hides the yield point (its samples would say it).
    pub fn loading_curve_sampled(&self, max_force_n: f64, samples: usize, marks: bool) -> Series {
        let Ok(w_max) = self.displacement_mm(max_force_n) else {
            return Series::default();
        };
        let n = samples.max(MIN_SAMPLES);
        // A quarter of the points (at most 24) go into the cluster around ω', the rest uniform.
        let levels = if marks { (n / 8).min(12) } else { 0 };
        let n_uniform = n - 2 * levels;
        let w_y = self.yield_displacement_mm;
        let mut pts: Vec<(f64, f64)> = Vec::with_capacity(n + 4);
        let mut add = |w: f64| {
            if (0.0..=w_max).contains(&w) {
                if let Ok(f) = self.force_n(w) {
                    pts.push((f.min(max_force_n), w));
                }
            }
        };
        for i in 0..n_uniform {
            add(w_max * i as f64 / n_uniform as f64);
        }
        // Geometric cluster around ω': offsets 0.3·ω'·2^{-k} on each side (at most 12 levels,
        // down to ~1e-4 ω', finer than any chart needs), so the kink is drawn sharp.
        for k in 0..levels {
            let dw = 0.3 * w_y * 0.5f64.powi(k as i32);
            add(w_y - dw);
            add(w_y + dw);
        }
        if marks && self.yield_force_n <= max_force_n {
            pts.push((self.yield_force_n, w_y));
        }
        if marks && self.plastic_onset_force_n <= max_force_n {
            pts.push((self.plastic_onset_force_n, w_y));
        }
        pts.push((max_force_n, w_max));
        self.series_by_force(pts)
    }

    /// (F, ω) points sorted by force, one per force, with the Eq. (6) contact radius.
    fn series_by_force(&self, mut pts: Vec<(f64, f64)>) -> Series {
        // An insertion sort: the points come nearly in order (uniform in ω, then a few dozen
        // around the yield), and std's sort was 6 KB of the page's wasm for this one call.
        let order = |a: &(f64, f64), b: &(f64, f64)| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1));
        for i in 1..pts.len() {
            let mut j = i;
            while j > 0 && order(&pts[j - 1], &pts[j]).is_gt() {
                pts.swap(j - 1, j);
                j -= 1;
            }
        }
        pts.dedup_by(|a, b| a.0 == b.0);
        let r = self.material.radius_mm;
        let mut s = Series::default();
        for (f, w) in pts {
            // Eq. (6), Ahmat et al.
            s.push(f, w, (r * w).sqrt());
        }
        s
    }

    /// Pure Hertz displacement, Eq. (2) inverted, at any force, also past yield (where the page
    /// draws it as the `paper` convention's reference branch).
    pub fn hertz_displacement_mm(&self, force_n: f64) -> Result<f64, ContactError> {
        error::non_negative("force_n", force_n, ">= 0 N")?;
        // Eq. (2), Ahmat et al., inverted, relative to (ω', F_y): ω = ω'·(F/F_y)^{2/3}.
        Ok(self.yield_displacement_mm * (force_n / self.yield_force_n).powf(2.0 / 3.0))
    }

    /// Work done on the loading curve from 0 to ω (N·mm): (2/5) F_e ω for ω ≤ ω' (Eq. 2
    /// integrated), plus ∫_{ω'}^{ω} F_ep dω in closed form above (antonyuk module doc). The paper
    /// convention's vertical jump at ω' adds no work (dω = 0).
    ///
    /// Errors: ω non-finite or < 0, or the work overflows.
    pub fn loading_work_nmm(&self, displacement_mm: f64) -> Result<f64, ContactError> {
        let f = self.force_n(displacement_mm)?;
        let w = displacement_mm;
        let (r, sy) = (
            self.material.radius_mm,
            self.material.micro_yield_strength_mpa,
        );
        let (w_y, f_y) = (self.yield_displacement_mm, self.yield_force_n);
        let work = if w <= w_y || self.model == SphereModel::Hertz {
            hertz::work_nmm(f, w)
        } else if self.model == SphereModel::ThorntonNing {
            hertz::work_nmm(f_y, w_y) + thornton_ning::work_nmm(r, sy, w_y, f_y, w)
        } else {
            hertz::work_nmm(self.yield_force_n, self.yield_displacement_mm)
                + antonyuk::work_nmm(self.yield_displacement_mm, self.plastic_onset_force_n, w)
        };
        finite_or(
            "displacement_mm",
            displacement_mm,
            work,
            ">= 0 mm and small enough that the work is finite",
        )
    }

    /// The small-strain warnings at a displacement ω (any branch): ω/d past
    /// [`SPHERE_STRAIN_LIMIT`], and ω ≥ d.
    pub fn strain_warnings(&self, displacement_mm: f64) -> Vec<ValidityWarning> {
        let ratio = displacement_mm / (2.0 * self.material.radius_mm);
        let mut warnings = Vec::new();
        if ratio > SPHERE_STRAIN_LIMIT {
            warnings.push(ValidityWarning::SphereLargeStrain { ratio });
        }
        if ratio >= 1.0 {
            warnings.push(ValidityWarning::SphereBeyondDiameter { ratio });
        }
        warnings
    }
}
