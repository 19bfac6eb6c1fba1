//! Material presets: the four rows of Table 1 of Ahmat et al. (≈2011).
//!
//! | id                     | shape    | radius (mm) | E (MPa) | γ    | S_y (MPa) | source (as cited)       |
//! |------------------------|----------|-------------|---------|------|-----------|-------------------------|
//! | `lactose-sphere`       | sphere   | 0.1         | 2080    | 0.30 | 616.6     | Wu et al., 2003         |
//! | `kostrolith-sphere`    | sphere   | 0.7         | 820     | 0.28 | 71.007    | Antonyuk et al., 2005   |
//! | `lactose-cylinder-4mm` | cylinder | 4.0         | 3570    | 0.12 | 222.22    | Wu et al., 2008         |
//! | `lactose-cylinder-5mm` | cylinder | 5.0         | 2640    | 0.21 | 34.013    | Ahmat et al., 2010      |
//!
//! "Radius" is r_s for spheres and the tablet radius c for cylinders. The cylinder S_y values are
//! kept as printed but no equation uses them (science.md §8). Table 1 gives no cylinder heights:
//! [`DEFAULT_CYLINDER_HEIGHT_MM`] = 3 mm is an assumption (science.md §4). The lactose sphere's
//! s_y/E ≈ 0.3 puts yield far beyond the small-strain range (science.md §8); it is kept as printed
//! and the state warnings flag it.

use super::ahmat::CylinderMaterial;
use super::sphere::SphereMaterial;

/// Cylinder height used for the Table 1 presets (mm). An assumption: Table 1 gives no heights;
/// 3 mm is a typical flat-faced tablet (science.md §4).
pub const DEFAULT_CYLINDER_HEIGHT_MM: f64 = 3.0;

/// Tensile strength given to the Table 1 rows (MPa): Table 1 has none; 1.5 MPa is a typical
/// lactose tablet (Fell & Newton 1970 report about 1–2 MPa for spray-dried lactose). A stated
/// default, used only by the diametral test.
pub const TABLE1_TENSILE_STRENGTH_MPA: f64 = 1.5;

/// Height of the "typical" excipient tablets (mm): 10 mm × 3.5 mm, a common round tablet.
pub const TYPICAL_TABLET_HEIGHT_MM: f64 = 3.5;

/// Geometry a preset (or a custom material) describes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// Sphere between platens: Eqs. (2)–(6).
    Sphere,
    /// Flat-faced cylinder: Eq. (1).
    Cylinder,
    /// Round tablet with two spherical domes on a cylindrical band (issue 14): axially its crown
    /// meets the platen as a sphere of the cup radius does.
    Biconvex,
    /// Capsule-shaped tablet (issue 22): two semicircles joined by straight sides, flat or
    /// domed; tested across its short axis only.
    Capsule,
    /// Oval tablet (issue 22): an elliptical outline, flat or domed; tested across its short
    /// axis only.
    Oval,
}

impl Shape {
    pub const ALL: [Shape; 5] = [
        Shape::Sphere,
        Shape::Cylinder,
        Shape::Biconvex,
        Shape::Capsule,
        Shape::Oval,
    ];

    /// A round tablet (flat or biconvex).
    pub fn is_round_tablet(self) -> bool {
        matches!(self, Shape::Cylinder | Shape::Biconvex)
    }

    /// An elongated tablet (capsule or oval): its length L is a parameter, and it is tested
    /// across its short axis only ([`Shape::has_axial_law`]).
    pub fn is_elongated(self) -> bool {
        matches!(self, Shape::Capsule | Shape::Oval)
    }

    /// Of a pair of per-shape texts (a label, an axis), the one this shape takes: a sphere and a
    /// biconvex tablet (whose crowns a sphere law loads) the first, the flat-faced tablets (the
    /// cylinder, capsule and oval) the second. The one rule of every per-shape text: its English
    /// and its catalogue id (`…sphere`, `…cylinder`) follow it alike.
    pub fn pick<T>(self, pair: (T, T)) -> T {
        match self {
            Shape::Sphere | Shape::Biconvex => pair.0,
            Shape::Cylinder | Shape::Capsule | Shape::Oval => pair.1,
        }
    }

    /// A tablet that stands on its edge: the diametral test applies (round or elongated).
    pub fn stands_on_edge(self) -> bool {
        self.is_round_tablet() || self.is_elongated()
    }

    /// Whether a law exact or published for its contact loads the shape along its axis: the
    /// sphere and round tablets (Eq. 1, the sphere laws on a crown). An elongated tablet's
    /// domed face meets a platen in an elliptical contact (Hertz; Johnson 1985, ch. 4), which the
    /// lab does not build, and its flat face in a non-circular flat contact with no closed
    /// form: it is offered the diametral test only. The one home of that rule.
    pub fn has_axial_law(self) -> bool {
        !self.is_elongated()
    }

    /// Whether a preset made for `self` also describes a tablet of `other`: a cylinder's
    /// material serves every tablet (round, biconvex, capsule, oval) of its width and thickness.
    pub fn shares_material_with(self, other: Shape) -> bool {
        self == other || (self.stands_on_edge() && other.stands_on_edge())
    }

    /// Stable id: `"sphere"` or `"cylinder"`.
    pub fn id(self) -> &'static str {
        match self {
            Shape::Sphere => "sphere",
            Shape::Cylinder => "cylinder",
            Shape::Biconvex => "biconvex",
            Shape::Capsule => "capsule",
            Shape::Oval => "oval",
        }
    }

    /// Inverse of [`Shape::id`].
    pub fn from_id(s: &str) -> Option<Self> {
        Shape::ALL.into_iter().find(|shape| shape.id() == s)
    }
}

/// One row of Table 1 (values exactly as printed), plus the assumed height for cylinders.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Preset {
    /// Stable id, e.g. `"kostrolith-sphere"`.
    pub id: &'static str,
    /// Display name.
    pub name: &'static str,
    /// Sphere or cylinder.
    pub shape: Shape,
    /// r_s for spheres, tablet radius c for cylinders (mm).
    pub radius_mm: f64,
    /// Young's modulus E (MPa).
    pub youngs_modulus_mpa: f64,
    /// Poisson ratio γ (–).
    pub poisson_ratio: f64,
    /// Table 1 "S_y" (MPa); used by Eq. (5) for spheres, unused for cylinders.
    pub micro_yield_strength_mpa: f64,
    /// Cylinder height h (mm), `None` for spheres; the presets use [`DEFAULT_CYLINDER_HEIGHT_MM`].
    pub height_mm: Option<f64>,
    /// Tensile strength σ_t (MPa) of the diametral test (issue 14): for the Table 1 rows a stated
    /// default, since the paper gives none ([`TABLE1_TENSILE_STRENGTH_MPA`]).
    pub tensile_strength_mpa: f64,
    /// The citation Table 1 gives for the row (for the "typical" rows: where the values come from).
    pub source: &'static str,
}

impl Preset {
    /// The sphere material of this preset, `None` for a cylinder.
    pub fn sphere_material(&self) -> Option<SphereMaterial> {
        (self.shape == Shape::Sphere).then_some(SphereMaterial {
            radius_mm: self.radius_mm,
            youngs_modulus_mpa: self.youngs_modulus_mpa,
            poisson_ratio: self.poisson_ratio,
            micro_yield_strength_mpa: self.micro_yield_strength_mpa,
        })
    }

    /// The cylinder material of this preset, `None` for a sphere.
    pub fn cylinder_material(&self) -> Option<CylinderMaterial> {
        match (self.shape, self.height_mm) {
            (Shape::Cylinder, Some(h)) => Some(CylinderMaterial {
                radius_mm: self.radius_mm,
                height_mm: h,
                youngs_modulus_mpa: self.youngs_modulus_mpa,
                poisson_ratio: self.poisson_ratio,
            }),
            _ => None,
        }
    }
}

/// Table 1 of Ahmat et al. (≈2011), in its order.
pub const PRESETS: [Preset; 7] = [
    Preset {
        id: "lactose-sphere",
        name: "Lactose sphere",
        shape: Shape::Sphere,
        radius_mm: 0.1,
        youngs_modulus_mpa: 2080.0,
        poisson_ratio: 0.30,
        micro_yield_strength_mpa: 616.6,
        height_mm: None,
        tensile_strength_mpa: TABLE1_TENSILE_STRENGTH_MPA,
        source: "Wu et al., 2003",
    },
    Preset {
        id: "kostrolith-sphere",
        name: "Kostrolith sphere",
        shape: Shape::Sphere,
        radius_mm: 0.7,
        youngs_modulus_mpa: 820.0,
        poisson_ratio: 0.28,
        micro_yield_strength_mpa: 71.007,
        height_mm: None,
        tensile_strength_mpa: TABLE1_TENSILE_STRENGTH_MPA,
        source: "Antonyuk et al., 2005",
    },
    Preset {
        id: "lactose-cylinder-4mm",
        name: "Lactose cylinder, radius 4 mm",
        shape: Shape::Cylinder,
        radius_mm: 4.0,
        youngs_modulus_mpa: 3570.0,
        poisson_ratio: 0.12,
        micro_yield_strength_mpa: 222.22,
        height_mm: Some(DEFAULT_CYLINDER_HEIGHT_MM),
        tensile_strength_mpa: TABLE1_TENSILE_STRENGTH_MPA,
        source: "Wu et al., 2008",
    },
    Preset {
        id: "lactose-cylinder-5mm",
        name: "Lactose cylinder, radius 5 mm",
        shape: Shape::Cylinder,
        radius_mm: 5.0,
        youngs_modulus_mpa: 2640.0,
        poisson_ratio: 0.21,
        micro_yield_strength_mpa: 34.013,
        height_mm: Some(DEFAULT_CYLINDER_HEIGHT_MM),
        tensile_strength_mpa: TABLE1_TENSILE_STRENGTH_MPA,
        source: "Ahmat et al., 2010",
    },
    // "Typical" excipient tablets (issue 14 §5): a flat-faced 10 mm × 3.5 mm tablet at a solid
    // fraction of about 0.85. Rounded values of the order the sources report, for teaching; not
    // measurements of one product. E and γ of compacts: Roberts, Rowe & York, Int. J. Pharm. 105
    // (1994) 177 (Poisson ratios), Roberts & Rowe, Int. J. Pharm. 37 (1987) 15 (moduli, zero
    // porosity; lowered here for 15 % porosity); s_y taken as the Heckel mean yield pressure;
    // σ_t: Fell & Newton, J. Pharm. Sci. 59 (1970) 688 (lactose), and Sun, J. Pharm. Sci. 100
    // (2011) 4943 (MCC, DCP at similar solid fraction).
    Preset {
        id: "mcc-typical",
        name: "Microcrystalline cellulose tablet (typical)",
        shape: Shape::Cylinder,
        radius_mm: 5.0,
        youngs_modulus_mpa: 5000.0,
        poisson_ratio: 0.31,
        micro_yield_strength_mpa: 60.0,
        height_mm: Some(TYPICAL_TABLET_HEIGHT_MM),
        tensile_strength_mpa: 4.0,
        source: "typical: Roberts & Rowe 1987; Roberts, Rowe & York 1994; Sun 2011",
    },
    Preset {
        id: "lactose-typical",
        name: "Lactose tablet (typical)",
        shape: Shape::Cylinder,
        radius_mm: 5.0,
        youngs_modulus_mpa: 3000.0,
        poisson_ratio: 0.24,
        micro_yield_strength_mpa: 180.0,
        height_mm: Some(TYPICAL_TABLET_HEIGHT_MM),
        tensile_strength_mpa: 1.5,
        source: "typical: Roberts & Rowe 1987; Roberts, Rowe & York 1994; Fell & Newton 1970",
    },
    Preset {
        id: "dcp-typical",
        name: "Dicalcium phosphate tablet (typical)",
        shape: Shape::Cylinder,
        radius_mm: 5.0,
        youngs_modulus_mpa: 8000.0,
        poisson_ratio: 0.27,
        micro_yield_strength_mpa: 450.0,
        height_mm: Some(TYPICAL_TABLET_HEIGHT_MM),
        tensile_strength_mpa: 1.2,
        source: "typical: Roberts & Rowe 1987; Roberts, Rowe & York 1994; Sun 2011",
    },
];

/// The preset with this id, if any.
pub fn preset(id: &str) -> Option<&'static Preset> {
    PRESETS.iter().find(|p| p.id == id)
}
