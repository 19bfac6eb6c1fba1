//! The render-agnostic mesh: counts, closedness, outward normals, cut-away, mirror, big grids.

mod common;
use common::{is_closed, paper_cutaway};

use glam::{DVec3, Vec3};
use std::f64::consts::{PI, TAU};
use tablet_crushing_lab::mesh::{solid_mesh, TriangleMesh};
use tablet_crushing_lab::pde::*;
use tablet_crushing_lab::shape::*;

fn cylinder() -> TabletShape {
    let input = CylinderShapeInput {
        radius_mm: 5.0,
        height_mm: 4.0,
        stroke_mm: 0.5,
        friction: 0.5,
    };
    cylinder_shape(&input, 1, 64).unwrap()
}

fn face_normal(m: &TriangleMesh, t: &[u32]) -> (Vec3, Vec3) {
    let p = |i: u32| Vec3::from(m.positions[i as usize]);
    let n = (p(t[1]) - p(t[0])).cross(p(t[2]) - p(t[0]));
    (n, (p(t[0]) + p(t[1]) + p(t[2])) / 3.0)
}

/// Every face normal points away from `centre` and agrees with its vertex normals.
fn assert_outward(m: &TriangleMesh, centre: Vec3) {
    for t in m.indices.chunks_exact(3) {
        let (n, c) = face_normal(m, t);
        assert!(n.dot(c - centre) > 0.0, "inward triangle at {c}");
        for &i in t {
            assert!(Vec3::from(m.normals[i as usize]).dot(n) > 0.0);
        }
    }
}

#[test]
fn paper_grid_counts_and_closed_cylinder() {
    let s = cylinder();
    let g = SolidGrid::paper();
    assert_eq!(g.cell_count(), 2000);
    let m = s.mesh(&g);
    assert!(m.check_finite());
    // Outer 2·10·20; each end disc 2·10·20 less the 20 degenerate triangles at the spine.
    assert_eq!(m.triangle_count(), 400 + 2 * 380);
    assert!(is_closed(&m));
    let centre = Vec3::new(0.0, 0.0, (s.full_height_mm() / 2.0) as f32);
    assert_outward(&m, centre);
    assert!(m.scalars.iter().all(|&w| (0.0..=1.0).contains(&w)));
    let v = m.enclosed_volume_mm3();
    assert!(v > 0.0 && (v / s.volume_mm3() - 1.0).abs() < 0.02, "{v}");
}

#[test]
fn cut_away_exposes_the_cell_faces_and_stays_closed() {
    let s = cylinder();
    let g = paper_cutaway();
    assert_eq!(g.cell_count(), 10 * 10 * 15);
    let m = s.mesh(&g);
    // Outer 2·10·15, end sectors 2·(2·10·15 − 15), two cut planes of 2·10·10 cells each.
    assert_eq!(m.triangle_count(), 300 + 2 * 285 + 2 * 200);
    assert!(m.check_finite() && is_closed(&m));
    // The cut planes hold vertices at every interior w_j, coloured by the scalar w.
    let interior = m.scalars.iter().filter(|&&w| w > 0.05 && w < 0.95).count();
    assert!(interior > 0);
    // Three-quarters of the solid.
    let full = s.mesh(&SolidGrid::paper()).enclosed_volume_mm3();
    assert!((m.enclosed_volume_mm3() / full - 0.75).abs() < 0.01);
    // Points on the v = π/2 cut plane lie in the plane x = 0, y ≥ 0.
    let on_plane = m
        .positions
        .iter()
        .filter(|p| p[0].abs() < 1e-5 && p[1] >= 0.0)
        .count();
    assert!(on_plane >= 11 * 11);
}

#[test]
fn large_grid_64_64_256() {
    let s = cylinder();
    let g = SolidGrid {
        u_divisions: 64,
        w_divisions: 64,
        v_divisions: 256,
        ..SolidGrid::paper()
    };
    assert!(g.validate().is_ok());
    assert_eq!(g.cell_count(), 1_048_576);
    let m = s.mesh(&g);
    assert!(m.check_finite() && is_closed(&m));
    assert_eq!(m.triangle_count(), 2 * 64 * 256 + 2 * (2 * 64 * 256 - 256));
    let cut = s.mesh(&SolidGrid {
        v_start: 0.5 * PI,
        ..g
    });
    assert!(cut.check_finite() && is_closed(&cut));
}

#[test]
fn fig3_patch_mesh_is_closed_with_positive_volume() {
    let curves = fig3_rectangles(64);
    let sol = PdeSolution::solve(&BoundaryConditions::FourCurves(curves), 5).unwrap();
    let g = SolidGrid {
        u_divisions: 30,
        w_divisions: 4,
        v_divisions: 128,
        ..SolidGrid::paper()
    };
    let m = solid_mesh(&sol, &g, false);
    assert!(m.check_finite() && is_closed(&m));
    let rel = m.enclosed_volume_mm3() / sol.volume_mm3() - 1.0;
    assert!(rel.abs() < 0.01, "mesh vs parametric volume {rel}");
    // Mirrored in its base plane (z = 0, where the first rectangle lies): closed, twice the volume.
    let mm = solid_mesh(&sol, &g, true);
    assert!(is_closed(&mm));
    assert!((mm.enclosed_volume_mm3() / m.enclosed_volume_mm3() - 2.0).abs() < 1e-4);
}

#[test]
fn reversed_parametrisation_still_gives_outward_winding() {
    // Curves listed top-down and turning clockwise: det ∂χ/∂(u,v,w) has the other sign.
    let curves = [0, 1, 2, 3].map(|k| {
        let z = 3.0 - k as f64;
        BoundaryCurve {
            points: (0..32)
                .map(|j| {
                    let v = -TAU * j as f64 / 32.0;
                    DVec3::new(2.0 * v.cos(), 2.0 * v.sin(), z)
                })
                .collect(),
        }
    });
    let sol = PdeSolution::solve(&BoundaryConditions::FourCurves(curves), 1).unwrap();
    let m = solid_mesh(&sol, &SolidGrid::paper(), false);
    assert!(is_closed(&m));
    assert_outward(&m, Vec3::new(0.0, 0.0, 1.5));
    assert!(m.enclosed_volume_mm3() > 0.0);
}

#[test]
fn degenerate_and_invalid_inputs_do_not_panic() {
    let s = cylinder();
    for g in [
        SolidGrid {
            u_divisions: 0,
            w_divisions: 0,
            v_divisions: 0,
            v_start: 0.0,
            v_end: 0.0,
        },
        SolidGrid {
            v_start: f64::NAN,
            ..SolidGrid::paper()
        },
        SolidGrid {
            u_divisions: 100_000,
            v_divisions: 1,
            ..SolidGrid::paper()
        },
    ] {
        let m = s.mesh(&g);
        assert!(m.check_finite() && is_closed(&m), "{g:?}");
    }
    let empty = TriangleMesh::default();
    assert!(!is_closed(&empty) && empty.check_finite());
    assert_eq!(empty.bounding_box(), ([0.0; 3], [0.0; 3]));
    assert_eq!(empty.enclosed_volume_mm3(), 0.0);
    // A single triangle is not closed; bad indices are reported by check_finite.
    let tri = TriangleMesh {
        positions: vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        normals: vec![[0.0, 0.0, 1.0]; 3],
        scalars: vec![1.0; 3],
        cell_parity: vec![[0.0; 2]; 3],
        indices: vec![0, 1, 2],
    };
    assert!(!is_closed(&tri));
    let broken = TriangleMesh {
        indices: vec![0, 1, 7],
        ..tri
    };
    assert!(!broken.check_finite() && !is_closed(&broken));
}

#[test]
fn sphere_vertices_move_little_for_a_small_force_step() {
    let make = |omega: f64| {
        let input = SphereShapeInput {
            radius_mm: 1.0,
            displacement_mm: omega,
            contact_radius_mm: omega.sqrt(),
        };
        sphere_shape(&input, 1, 64)
            .unwrap()
            .mesh(&SolidGrid::paper())
    };
    let (a, b) = (make(0.4), make(0.4 + 1e-5));
    assert_eq!(a.indices, b.indices, "same topology");
    let d = a
        .positions
        .iter()
        .zip(&b.positions)
        .map(|(p, q)| Vec3::from(*p).distance(Vec3::from(*q)))
        .fold(0.0f32, f32::max);
    assert!(d < 1e-4, "{d}");
}

// Cell edges: the mesh marks the grid lines of Fig. 5/6 per vertex (cell_parity); the renderer
// draws a line where an interpolated component is 0 or 1. A mesh edge lies on a grid line
// exactly when its two ends differ in one component (a quad diagonal differs in both).

/// The distinct mesh edges that lie on grid lines, as vertex-index pairs.
fn grid_line_edges(mesh: &tablet_crushing_lab::mesh::TriangleMesh) -> Vec<(u32, u32)> {
    let mut edges = std::collections::BTreeSet::new();
    for t in mesh.indices.chunks_exact(3) {
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            let (pa, pb) = (mesh.cell_parity[a as usize], mesh.cell_parity[b as usize]);
            let differ = (0..2).filter(|&c| pa[c] != pb[c]).count();
            if differ == 1 {
                edges.insert((a.min(b), a.max(b)));
            }
        }
    }
    edges.into_iter().collect()
}

#[test]
fn every_vertex_has_a_cell_parity_of_0_or_1() {
    let shape = cylinder();
    for grid in [
        SolidGrid::paper(),
        SolidGrid {
            v_start: PI / 2.0,
            v_divisions: 15,
            ..SolidGrid::paper()
        },
    ] {
        let mesh = shape.mesh(&grid);
        assert_eq!(mesh.cell_parity.len(), mesh.positions.len());
        assert!(mesh
            .cell_parity
            .iter()
            .flatten()
            .all(|&c| c == 0.0 || c == 1.0));
    }
}

#[test]
fn a_full_turn_with_an_odd_v_count_draws_no_lines_across_v() {
    // An odd cycle cannot alternate 0/1: v gets 0.5 everywhere instead of a wrong seam quad.
    let mesh = cylinder().mesh(&SolidGrid {
        v_divisions: 15,
        ..SolidGrid::paper()
    });
    assert!(mesh.cell_parity.iter().all(|p| p[1] == 0.5));
    assert!(mesh.cell_parity.iter().all(|p| p[0] == 0.0 || p[0] == 1.0));
}

#[test]
fn the_outer_surface_of_a_full_turn_has_its_grid_lines() {
    // Full turn, no cut: outer surface (u rings × v segments + v meridians × u segments),
    // the two end discs (w rings, the spine ring dropped, + radial lines).
    let shape = cylinder();
    let g = SolidGrid::paper();
    let (nu, nw, nv) = (g.u_divisions, g.w_divisions, g.v_divisions);
    let outer = (nu + 1) * nv + nu * nv;
    let disc = nw * nv + nw * nv; // rings at w > 0, radial segments
    assert_eq!(grid_line_edges(&shape.mesh(&g)).len(), outer + 2 * disc);
}

#[test]
fn the_cut_planes_carry_their_u_w_cells() {
    // The paper's Fig. 5 cut-away: each cut plane shows (nu + 1)·nw + nu·(nw + 1) cell edges,
    // the spine (w = 0) included: there the v direction collapses, u does not.
    let shape = cylinder();
    let full = grid_line_edges(&shape.mesh(&SolidGrid::paper())).len();
    let g = SolidGrid {
        v_start: PI / 2.0,
        ..SolidGrid::paper()
    };
    let cut = grid_line_edges(&shape.mesh(&g)).len();
    assert!(cut > 0 && cut != full);
    let (nu, nw) = (g.u_divisions, g.w_divisions);
    let plane = (nu + 1) * nw + nu * (nw + 1);
    let mesh = shape.mesh(&g);
    // Cut-plane vertices: the ones whose normal is horizontal and perpendicular to the radius.
    let on_planes = grid_line_edges(&mesh)
        .into_iter()
        .filter(|&(a, b)| {
            [a, b].iter().all(|&i| {
                let n = mesh.normals[i as usize];
                let p = mesh.positions[i as usize];
                n[2].abs() < 1e-3 && (n[0] * p[0] + n[1] * p[1]).abs() < 1e-4
            })
        })
        .count();
    assert_eq!(on_planes, 2 * plane);
}

#[test]
fn the_mirrored_sphere_has_grid_lines_on_both_halves() {
    let input = SphereShapeInput {
        radius_mm: 0.7,
        displacement_mm: 0.05,
        contact_radius_mm: 0.19,
    };
    let shape = sphere_shape(&input, 1, 64).unwrap();
    let mesh = shape.mesh(&SolidGrid::paper());
    let z = |i: u32| mesh.positions[i as usize][2];
    let edges = grid_line_edges(&mesh);
    let below = edges
        .iter()
        .filter(|&&(a, b)| z(a) < -1e-6 || z(b) < -1e-6)
        .count();
    let above = edges
        .iter()
        .filter(|&&(a, b)| z(a) > 1e-6 || z(b) > 1e-6)
        .count();
    assert!(below > 0 && below == above, "{below} below, {above} above");
}

// The broken tablet of the diametral test: the solid split on the plane of its axis and the load
// axis x (y = 0), the halves moved apart.

use tablet_crushing_lab::mesh::{broken_mesh, split_halves};

#[test]
fn the_split_halves_are_closed_and_make_up_the_whole() {
    let s = cylinder();
    let g = SolidGrid::paper();
    let whole = s.mesh(&g).enclosed_volume_mm3();
    let halves = split_halves(&s.patches, &g, false);
    for (k, h) in halves.iter().enumerate() {
        assert!(h.check_finite() && is_closed(h), "half {k}");
        // 10 of the 20 v cells each: outer 2·10·10, end sectors 2·(2·10·10 − 10), cut faces 2·2·10·10.
        assert_eq!(h.triangle_count(), 200 + 2 * 190 + 2 * 200, "half {k}");
        let v = h.enclosed_volume_mm3();
        assert!((v / whole - 0.5).abs() < 1e-3, "half {k}: {v} of {whole}");
        // One side of the split plane each; the section's vertices lie in it.
        let side = if k == 0 { 1.0 } else { -1.0 };
        assert!(h.positions.iter().all(|p| side * p[1] >= -1e-5), "half {k}");
        let on_plane = h.positions.iter().filter(|p| p[1].abs() < 1e-5).count();
        assert!(on_plane >= 2 * 11 * 11, "half {k}: {on_plane}");
    }
    let sum = halves[0].enclosed_volume_mm3() + halves[1].enclosed_volume_mm3();
    assert!((sum / whole - 1.0).abs() < 1e-6, "{sum} vs {whole}");
}

#[test]
fn the_broken_mirrored_solid_splits_into_two_closed_halves() {
    // The sphere's solid is a hemisphere mirrored in its equator: each half mirrors too.
    let input = SphereShapeInput {
        radius_mm: 0.7,
        displacement_mm: 0.05,
        contact_radius_mm: 0.19,
    };
    let s = sphere_shape(&input, 1, 64).unwrap();
    let g = SolidGrid::paper();
    let whole = s.mesh(&g).enclosed_volume_mm3();
    let halves = split_halves(&s.patches, &g, true);
    for h in &halves {
        assert!(is_closed(h));
        assert!((h.enclosed_volume_mm3() / whole - 0.5).abs() < 1e-3);
    }
}

#[test]
fn the_broken_mesh_moves_the_halves_apart_by_the_gap() {
    let s = cylinder();
    let g = SolidGrid::paper();
    let gap = 0.8_f32;
    let m = broken_mesh(&s.patches, &g, false, gap as f64);
    let halves = split_halves(&s.patches, &g, false);
    assert!(m.check_finite());
    assert_eq!(
        m.triangle_count(),
        halves[0].triangle_count() + halves[1].triangle_count()
    );
    assert_eq!(m.cell_parity.len(), m.positions.len());
    // No vertex in the gap; each cut face at ±gap/2; the volume is the whole's (two bodies).
    assert!(m.positions.iter().all(|p| p[1].abs() >= gap / 2.0 - 1e-5));
    let at = |y: f32| {
        m.positions
            .iter()
            .filter(|p| (p[1] - y).abs() < 1e-5)
            .count()
    };
    assert!(at(gap / 2.0) >= 2 * 11 * 11 && at(-gap / 2.0) >= 2 * 11 * 11);
    let whole = s.mesh(&g).enclosed_volume_mm3();
    assert!((m.enclosed_volume_mm3() / whole - 1.0).abs() < 1e-3);
    // Outward: each face normal points away from its own half's centre.
    let n = halves[0].indices.len();
    for (range, cy) in [(0..n, gap / 2.0), (n..m.indices.len(), -gap / 2.0)] {
        for t in m.indices[range].chunks_exact(3) {
            let (nrm, c) = face_normal(&m, t);
            let centre = Vec3::new(0.0, cy, 2.0);
            assert!(nrm.dot(c - centre) > -1e-6, "inward triangle at {c}");
        }
    }
}

#[test]
fn a_cut_away_broken_tablet_keeps_its_cut_away() {
    // v ∈ [π/2, 2π]: the upper half is the quarter [π/2, π], the lower the half [π, 2π].
    let s = cylinder();
    let g = paper_cutaway();
    let [upper, lower] = split_halves(&s.patches, &g, false);
    assert!(is_closed(&upper) && is_closed(&lower));
    let whole = s.mesh(&SolidGrid::paper()).enclosed_volume_mm3();
    assert!((upper.enclosed_volume_mm3() / whole - 0.25).abs() < 2e-3);
    assert!((lower.enclosed_volume_mm3() / whole - 0.5).abs() < 1e-3);
    // The grid's cell size in v is kept: 15 cells over 3π/2, so 5 and 10.
    assert_eq!(
        upper.triangle_count(),
        2 * 10 * 5 + 2 * (2 * 10 * 5 - 5) + 2 * 200
    );
}
