//! Export formats: the OBJ and STL of the deformed solid parse back (obj-rs for OBJ, the binary
//! STL layout by hand) with the mesh's triangle count and enclose the reported volume; the boundary
//! curves round-trip through the PDE engine's OBJ reader and re-solve to the same tablet; the CSV
//! header names every parameter with its unit.

mod common;
use common::is_closed;

use std::io::Cursor;

use tablet_crushing_lab::export::{
    boundary_curves, boundary_curves_obj, curves_to_csv, export_mesh, mesh_to_obj, mesh_to_stl,
};
use tablet_crushing_lab::model::{compute, compute_state, compute_unloading_curves, CURVE_POINTS};
use tablet_crushing_lab::params::{parse_query, Params, PARAMS};
use tablet_crushing_lab::pde::{four_curves_from_obj, read_obj, PdeSolution};

fn params(q: &str) -> Params {
    let (p, notices) = parse_query(q);
    assert!(notices.is_empty(), "{notices:?}");
    p
}

/// Signed volume of a triangle soup by the divergence theorem, mm³.
fn soup_volume(tris: &[[[f64; 3]; 3]]) -> f64 {
    tris.iter()
        .map(|[a, b, c]| {
            let cross = [
                b[1] * c[2] - b[2] * c[1],
                b[2] * c[0] - b[0] * c[2],
                b[0] * c[1] - b[1] * c[0],
            ];
            (a[0] * cross[0] + a[1] * cross[1] + a[2] * cross[2]) / 6.0
        })
        .sum()
}

fn parse_stl(bytes: &[u8]) -> Vec<[[f64; 3]; 3]> {
    assert!(bytes.len() >= 84);
    let n = u32::from_le_bytes(bytes[80..84].try_into().unwrap()) as usize;
    assert_eq!(bytes.len(), 84 + 50 * n, "binary STL length");
    let f = |o: usize| f32::from_le_bytes(bytes[o..o + 4].try_into().unwrap()) as f64;
    (0..n)
        .map(|t| {
            let base = 84 + 50 * t + 12; // skip the facet normal
            [0, 1, 2].map(|v| [0, 1, 2].map(|a| f(base + 12 * v + 4 * a)))
        })
        .collect()
}

fn parse_obj_mesh(text: &str) -> Vec<[[f64; 3]; 3]> {
    let raw = obj::raw::parse_obj(Cursor::new(text.as_bytes())).expect("obj-rs parses the OBJ");
    let pos = |i: usize| {
        let p = raw.positions[i];
        [p.0 as f64, p.1 as f64, p.2 as f64]
    };
    raw.polygons
        .iter()
        .map(|poly| match poly {
            obj::raw::object::Polygon::PN(v) => {
                assert_eq!(v.len(), 3, "triangles only");
                [pos(v[0].0), pos(v[1].0), pos(v[2].0)]
            }
            other => panic!("expected f v//vn, got {other:?}"),
        })
        .collect()
}

const CASES: &[&str] = &[
    "",
    "F=0",
    "preset=kostrolith-sphere&F=10&cut=1",
    "preset=lactose-sphere",
    "preset=lactose-cylinder-4mm",
    "preset=lactose-cylinder-5mm&fric=1&res=6",
    "res=4",
    "res=24&modes=3",
];

#[test]
fn stl_and_obj_parse_back_and_enclose_the_reported_volume() {
    for q in CASES {
        let p = params(q);
        let (state, shape) = compute_state(&p).unwrap();
        let mesh = export_mesh(&shape, &p);
        assert!(is_closed(&mesh), "{q}: the exported solid is closed");
        let stl = parse_stl(&mesh_to_stl(&mesh));
        let obj = parse_obj_mesh(&mesh_to_obj(&mesh));
        assert_eq!(stl.len(), mesh.triangle_count(), "{q}");
        assert_eq!(obj.len(), mesh.triangle_count(), "{q}");
        for (what, v) in [
            ("mesh", mesh.enclosed_volume_mm3()),
            ("STL", soup_volume(&stl)),
            ("OBJ", soup_volume(&obj)),
        ] {
            let rel = v / state.volume_mm3 - 1.0;
            // A polyhedron inscribed in the solid: a little below, by the mesh resolution.
            assert!(
                (-0.02..0.001).contains(&rel),
                "{q}: {what} encloses {v} mm³, reported {} mm³ ({:+.3} %)",
                state.volume_mm3,
                rel * 100.0
            );
        }
    }
}

#[test]
fn the_default_export_is_within_half_a_percent() {
    let p = Params::default();
    let (state, shape) = compute_state(&p).unwrap();
    let v = soup_volume(&parse_stl(&mesh_to_stl(&export_mesh(&shape, &p))));
    let rel = (v / state.volume_mm3 - 1.0).abs();
    assert!(rel < 0.005, "{:.3} %", rel * 100.0);
}

#[test]
fn boundary_curves_round_trip_and_resolve_to_the_same_tablet() {
    for q in CASES {
        let p = params(q);
        let (_, shape) = compute_state(&p).unwrap();
        let curves = boundary_curves(&shape, 64);
        let text = boundary_curves_obj(&shape, 64);
        let back = read_obj(&text).expect("the PDE engine reads its own OBJ");
        assert_eq!(back, curves, "{q}: exact round trip");
        let bc = four_curves_from_obj(&text).unwrap();
        let again = PdeSolution::solve(&bc, p.modes).unwrap();
        let (h0, h1) = (shape.solution().height_mm(), again.height_mm());
        let (r0, r1) = (
            shape.solution().contact_radius_mm(),
            again.contact_radius_mm(),
        );
        assert!(
            (h0 - h1).abs() < 1e-9 * h0,
            "{q}: Eq. 25 height {h0} vs {h1}"
        );
        assert!(
            (r0 - r1).abs() < 1e-9 * r0.max(1e-3),
            "{q}: Eq. 26 {r0} vs {r1}"
        );
    }
}

#[test]
fn csv_header_names_every_parameter_with_its_unit_and_the_state() {
    let p = params("preset=kostrolith-sphere&F=3&yield=paper");
    let out = compute(&p).unwrap();
    let csv = curves_to_csv(&p, &out.state, &out.curves, None);
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[1].starts_with("# query,"));
    for s in PARAMS {
        let v = s.text(&p);
        let want = format!("# param,{},{v},{},", s.key, s.unit);
        assert!(lines.iter().any(|l| l.starts_with(&want)), "missing {want}");
    }
    assert!(csv.contains(&format!(
        "# output,displacement,{},mm",
        out.state.displacement_mm
    )));
    assert!(csv.contains(&format!("# output,volume,{},mm^3", out.state.volume_mm3)));
    assert!(csv.contains("# warning,paper-yield-jump,"));
    let header = lines
        .iter()
        .position(|l| l.starts_with("force_N,"))
        .unwrap();
    assert_eq!(
        lines[header],
        "force_N,displacement_mm,contact_radius_mm,pde_contact_radius_mm,height_mm,hertz_displacement_mm"
    );
    let rows = &lines[header + 1..];
    assert!(rows.len() >= CURVE_POINTS);
    assert_eq!(rows.len(), out.curves.force_n.len());
    for (row, (f, w)) in rows
        .iter()
        .zip(out.curves.force_n.iter().zip(&out.curves.displacement_mm))
    {
        let cols: Vec<f64> = row.split(',').map(|c| c.parse().unwrap()).collect();
        assert_eq!(cols.len(), 6);
        assert_eq!((cols[0], cols[1]), (*f, *w), "exact round-trip numbers");
    }
}

#[test]
fn csv_with_the_unloading_branch_has_its_columns() {
    let p = params("F=0&unload=3");
    let out = compute(&p).unwrap();
    let unl = compute_unloading_curves(&p, &out.curves).unwrap().unwrap();
    let csv = curves_to_csv(&p, &out.state, &out.curves, Some(&unl));
    assert!(csv.contains("# output,branch,unloading,"));
    assert!(csv
        .contains(",unloading_displacement_mm,unloading_contact_radius_mm,unloading_pde_contact_radius_mm,unloading_height_mm\n"));
    let first = csv.lines().find(|l| l.starts_with("0,")).unwrap();
    let cols: Vec<&str> = first.split(',').collect();
    let residual = out
        .state
        .unloading
        .as_ref()
        .unwrap()
        .residual_displacement_mm;
    assert_eq!(cols[6].parse::<f64>().unwrap(), residual);
    // Above F_max the unloading columns are empty; F_max has a row of its own at the loop's top.
    let top = out.curves.force_n.last().unwrap();
    let top_row = csv
        .lines()
        .find(|l| l.starts_with(&format!("{top},")))
        .unwrap();
    assert!(top_row.ends_with(",,,"), "{top_row}");
    let fmax_row = csv.lines().find(|l| l.starts_with("3,")).unwrap();
    let cols: Vec<&str> = fmax_row.split(',').collect();
    let w_max = out.state.unloading.as_ref().unwrap().max_displacement_mm;
    let w = cols[6].parse::<f64>().unwrap();
    assert!((w / w_max - 1.0).abs() < 1e-12, "{w} vs ω_max {w_max}");
}

#[test]
fn the_diametral_csv_has_hondros_field_on_the_loaded_diameter_unless_the_strength_is_hidden() {
    use tablet_crushing_lab::contact::stress::{arc_half_angle_rad, disc_stress};
    use tablet_crushing_lab::export::{curves_to_csv_hiding, CsvStyle};
    use tablet_crushing_lab::views::Hide;
    let p = params("shape=cylinder&test=diametral&F=40");
    let out = compute(&p).unwrap();
    let csv = curves_to_csv(&p, &out.state, &out.curves, None);
    let field: Vec<Vec<f64>> = csv
        .lines()
        .filter(|l| l.starts_with("# field,") && !l.contains("y_over_R"))
        .map(|l| l.split(',').skip(1).map(|v| v.parse().unwrap()).collect())
        .collect();
    assert!(csv.contains("# field,y_over_R,sigma_x_MPa,sigma_y_MPa"));
    assert_eq!(field.len(), 11, "the centre to the contact in tenths of R");
    let centre = out.state.stress.centre_tension_mpa.unwrap();
    assert!(
        (field[0][1] - centre).abs() < 1e-9 * centre,
        "σ_x at the centre is the state's"
    );
    // The whole line follows the field, scaled by p = F/(2Rt sin α) (the state's centre / σ_x(0)).
    let alpha = arc_half_angle_rad(out.state.contact_radius_mm, p.radius_mm);
    let p_mpa = p.force_n / (2.0 * p.radius_mm * p.height_mm * alpha.sin());
    for row in &field {
        let f = disc_stress(0.0, row[0], alpha);
        assert!((row[1] - f.sigma_x * p_mpa).abs() < 1e-6 * p_mpa, "{row:?}");
        assert!((row[2] - f.sigma_y * p_mpa).abs() < 1e-6 * p_mpa, "{row:?}");
    }
    // Tension across the diameter, compression along it; −p under the arc.
    assert!(field[..9].iter().all(|r| r[1] > 0.0 && r[2] < 0.0));
    assert!((field[10][2] + p_mpa).abs() < 1e-6 * p_mpa);
    let hidden = curves_to_csv_hiding(
        &p,
        &out.state,
        &out.curves,
        None,
        CsvStyle::for_decimal_comma(false),
        &Hide::parse("ts"),
    );
    assert!(
        !hidden.contains("# field"),
        "a hidden strength hides the field's MPa"
    );
    // A sphere or a biconvex tablet has no such lines.
    for q in ["shape=sphere&F=3", "shape=biconvex&test=diametral&F=30"] {
        let p = params(q);
        let out = compute(&p).unwrap();
        assert!(
            !curves_to_csv(&p, &out.state, &out.curves, None).contains("# field"),
            "{q}"
        );
    }
}
