//! Cell edges: the grid lines the renderer draws over the solid lie on the mesh and count as the
//! grid says.

use tablet_crushing_lab::pde::SolidGrid;
use tablet_crushing_lab::shape::{
    cylinder_shape, sphere_shape, CylinderShapeInput, SphereShapeInput,
};

fn cylinder() -> tablet_crushing_lab::shape::TabletShape {
    let input = CylinderShapeInput {
        radius_mm: 5.0,
        height_mm: 3.0,
        stroke_mm: 0.3,
        friction: 0.5,
    };
    cylinder_shape(&input, 1, 64).unwrap()
}

#[test]
fn edges_are_segments_between_mesh_vertices() {
    let shape = cylinder();
    let grid = SolidGrid {
        v_start: std::f64::consts::FRAC_PI_2,
        ..SolidGrid::paper()
    };
    let mesh = shape.mesh(&grid);
    let edges = shape.cell_edges(&grid);
    assert!(!edges.is_empty());
    let near = |p: [f32; 3]| {
        mesh.positions
            .iter()
            .any(|q| (0..3).all(|i| (p[i] - q[i]).abs() < 1e-5))
    };
    for [a, b] in &edges {
        assert!(near(*a) && near(*b), "{a:?}–{b:?} is not on the mesh");
        assert!(a != b);
    }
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
    assert_eq!(shape.cell_edges(&g).len(), outer + 2 * disc);
}

#[test]
fn the_mirrored_sphere_has_edges_on_both_halves() {
    let input = SphereShapeInput {
        radius_mm: 0.7,
        displacement_mm: 0.05,
        contact_radius_mm: 0.19,
    };
    let shape = sphere_shape(&input, 1, 64).unwrap();
    let edges = shape.cell_edges(&SolidGrid::paper());
    let below = edges
        .iter()
        .filter(|[a, b]| a[2] < -1e-6 || b[2] < -1e-6)
        .count();
    let above = edges
        .iter()
        .filter(|[a, b]| a[2] > 1e-6 || b[2] > 1e-6)
        .count();
    assert!(below > 0 && below == above, "{below} below, {above} above");
}
