//! The broken tablet of the diametral test in the page's state machine: at F ≥ F_b the session's
//! mesh is the solid split on its loaded diametral plane, the halves moved apart; below F_b, and
//! in an axial test, it is the whole solid. The scene stands a diametral tablet on its edge.

mod common;
use common::is_closed;

use tablet_crushing_lab::mesh::TriangleMesh;
use tablet_crushing_lab::session::{Session, BROKEN_GAP_PER_DIAMETER};

fn pairs(list: &[(&str, &str)]) -> Vec<(String, String)> {
    list.iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

/// The mesh's vertices on each side of the split plane y = 0 that lie at least `gap / 2` from it.
fn sides(m: &TriangleMesh, gap: f32) -> (usize, usize, usize) {
    let (mut pos, mut neg, mut between) = (0, 0, 0);
    for p in &m.positions {
        if p[1] >= gap / 2.0 - 1e-4 {
            pos += 1;
        } else if p[1] <= -gap / 2.0 + 1e-4 {
            neg += 1;
        } else {
            between += 1;
        }
    }
    (pos, neg, between)
}

fn assert_broken_at_f_b(query: &str) {
    let mut s = Session::open(query);
    assert!(s.notices().is_empty(), "{query}: {:?}", s.notices());
    assert!(s.scene().diametral, "{query}");
    let fb = s
        .state()
        .breaking_force_n
        .expect("a diametral state has F_b");
    let whole = s.mesh().clone();
    assert!(!s.state().broken && is_closed(&whole), "{query}");
    let (_, _, between) = sides(&whole, 0.1);
    assert!(between > 0, "the whole tablet spans the split plane");

    s.update(&pairs(&[("F", &format!("{}", fb * 0.999))]), Vec::new());
    assert!(!s.state().broken);
    assert_eq!(s.mesh().triangle_count(), whole.triangle_count());

    s.update(&pairs(&[("F", &format!("{fb}"))]), Vec::new());
    assert!(s.state().broken, "{query}: broken at exactly F_b");
    let m = s.mesh();
    let gap = (BROKEN_GAP_PER_DIAMETER * 2.0 * s.params().radius_mm) as f32;
    let (pos, neg, between) = sides(m, gap);
    assert_eq!(between, 0, "{query}: no vertex in the gap");
    assert_eq!(pos, neg, "{query}: two mirror-image halves");
    // Two halves with their cut faces: more triangles than the whole, the same volume.
    assert!(m.triangle_count() > whole.triangle_count());
    assert_eq!(s.state().triangles, m.triangle_count());
    let rel = m.enclosed_volume_mm3() / whole.enclosed_volume_mm3() - 1.0;
    assert!(rel.abs() < 1e-3, "{query}: volume {rel}");
    // The scene: half the loaded diameter between the platens.
    let scene = s.scene();
    assert!((scene.half_height_mm - s.state().height_mm / 2.0).abs() < 1e-12);
}

#[test]
fn a_flat_tablet_breaks_into_two_halves_at_f_b() {
    assert_broken_at_f_b("preset=lactose-cylinder-4mm&test=diametral&cut=0");
}

#[test]
fn a_biconvex_tablet_breaks_into_two_halves_at_f_b() {
    assert_broken_at_f_b("preset=lactose-cylinder-4mm&shape=biconvex&test=diametral&cut=0");
}

#[test]
fn a_batch_tablet_breaks_at_its_own_force() {
    let mut s = Session::open("preset=lactose-cylinder-4mm&test=diametral&batch=10&seed=7");
    let forces = s.state().batch.as_ref().unwrap().forces_n.clone();
    s.update(
        &pairs(&[("tablet", "4"), ("F", &format!("{}", forces[3]))]),
        Vec::new(),
    );
    assert!(s.notices().is_empty(), "{:?}", s.notices());
    assert!(s.state().broken);
    assert_eq!(sides(s.mesh(), 0.1).2, 0);
}

#[test]
fn an_axial_test_never_splits() {
    let mut s = Session::open("preset=lactose-cylinder-4mm&F=100");
    assert!(!s.scene().diametral);
    let n = s.mesh().triangle_count();
    s.update(&pairs(&[("F", "200")]), Vec::new());
    assert!(!s.state().broken);
    assert_eq!(s.mesh().triangle_count(), n);
    assert!(is_closed(s.mesh()));
}

#[test]
fn a_broken_tablet_is_shown_whole_even_with_the_cut_away() {
    // The halves' cut faces show the interior cells: the cut-away of v ∈ [0, π/2] is not
    // applied on top, so both halves are whole and the pieces hold the whole tablet's volume.
    let whole = Session::open("preset=lactose-cylinder-4mm&test=diametral&cut=0")
        .mesh()
        .enclosed_volume_mm3();
    let mut s = Session::open("preset=lactose-cylinder-4mm&test=diametral&cut=1");
    assert!(s.params().cutaway);
    assert!(s.mesh().enclosed_volume_mm3() < 0.8 * whole);
    let fb = s.state().breaking_force_n.unwrap();
    s.update(&pairs(&[("F", &format!("{fb}"))]), Vec::new());
    assert!(s.state().broken);
    let gap = (BROKEN_GAP_PER_DIAMETER * 2.0 * s.params().radius_mm) as f32;
    let (pos, neg, between) = sides(s.mesh(), gap);
    assert_eq!((between, pos), (0, neg));
    let rel = s.mesh().enclosed_volume_mm3() / whole - 1.0;
    assert!(rel.abs() < 1e-3, "{rel}");
}

#[test]
fn the_batch_is_computed_only_in_the_diametral_test_of_a_round_tablet() {
    // The batch is the breaking-force test's: crushed across the diameter, in turn.
    let diametral = Session::open("shape=cylinder&test=diametral&batch=3");
    assert_eq!(
        diametral.state().batch.as_ref().map(|b| b.forces_n.len()),
        Some(3)
    );
    assert!(diametral.export_batch_csv().is_some());
    // Loaded along the axis, a cylinder has no breaking force, so no batch and no batch CSV.
    for q in [
        "shape=cylinder&test=axial&batch=3",
        "shape=biconvex&batch=3",
        // The sphere is always loaded axially, whatever the link says.
        "shape=sphere&test=diametral&batch=10",
    ] {
        let s = Session::open(q);
        assert!(s.state().batch.is_none(), "{q}: {:?}", s.state().batch);
        assert!(s.export_batch_csv().is_none(), "{q}");
    }
}
