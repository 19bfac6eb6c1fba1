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

/// Geometry a preset (or a custom material) describes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// Sphere between platens: Eqs. (2)–(6).
    Sphere,
    /// Flat-faced cylinder: Eq. (1).
    Cylinder,
}

impl Shape {
    /// Stable id: `"sphere"` or `"cylinder"`.
    pub fn id(self) -> &'static str {
        match self {
            Shape::Sphere => "sphere",
            Shape::Cylinder => "cylinder",
        }
    }

    /// Inverse of [`Shape::id`].
    pub fn from_id(s: &str) -> Option<Self> {
        [Shape::Sphere, Shape::Cylinder]
            .into_iter()
            .find(|shape| shape.id() == s)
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
    /// The citation Table 1 gives for the row.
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
pub const PRESETS: [Preset; 4] = [
    Preset {
        id: "lactose-sphere",
        name: "Lactose sphere",
        shape: Shape::Sphere,
        radius_mm: 0.1,
        youngs_modulus_mpa: 2080.0,
        poisson_ratio: 0.30,
        micro_yield_strength_mpa: 616.6,
        height_mm: None,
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
        source: "Ahmat et al., 2010",
    },
];

/// The preset with this id, if any.
pub fn preset(id: &str) -> Option<&'static Preset> {
    PRESETS.iter().find(|p| p.id == id)
}
