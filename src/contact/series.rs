//! Sampled force–displacement curves for the charts.

/// A curve sampled from a contact law: parallel columns of equal length.
///
/// `contact_radius_mm` is the paper's Eq. (6), r_c = √(r_s ω), for spheres (on unloading, the
/// same truncation formula on the unloaded profile, √(R_p (ω − ω_p)), science.md §3.7), and the
/// constant tablet radius c for cylinders (frictionless platens, Eq. 1 has no radial term at
/// the rim).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Series {
    /// Axial force F (N).
    pub force_n: Vec<f64>,
    /// Total displacement between the platens ω (sphere) or platen stroke (cylinder) (mm).
    pub displacement_mm: Vec<f64>,
    /// Contact radius (mm), see the type doc.
    pub contact_radius_mm: Vec<f64>,
}

impl Series {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.force_n.len()
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.force_n.is_empty()
    }

    pub(crate) fn push(&mut self, force_n: f64, displacement_mm: f64, contact_radius_mm: f64) {
        self.force_n.push(force_n);
        self.displacement_mm.push(displacement_mm);
        self.contact_radius_mm.push(contact_radius_mm);
    }
}
