//! The biconvex tablet as three Bloor–Wilson patches (issue 22): band + two domes. The solid the
//! page exports ("OBJ: solid", the session's own path) is measured against the exact profile,
//! written here independently of the library: a band of radius c over |z| ≤ W/2 and two
//! spherical caps of radius R_cup = (c² + d²)/(2d), d = (t − W)/2.

mod common;
use common::is_closed;

use std::f64::consts::PI;
use tablet_crushing_lab::mesh::TriangleMesh;
use tablet_crushing_lab::session::Session;

/// The exported OBJ's vertices and triangles (1-based `f a//a b//b c//c`).
fn read_obj(text: &str) -> (Vec<[f64; 3]>, Vec<[usize; 3]>) {
    let (mut v, mut f) = (Vec::new(), Vec::new());
    for line in text.lines() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("v") => {
                let x: Vec<f64> = it.map(|s| s.parse().unwrap()).collect();
                v.push([x[0], x[1], x[2]]);
            }
            Some("f") => {
                let i: Vec<usize> = it
                    .map(|s| s.split('/').next().unwrap().parse::<usize>().unwrap() - 1)
                    .collect();
                f.push([i[0], i[1], i[2]]);
            }
            _ => {}
        }
    }
    (v, f)
}

/// The exact tablet of radius c, thickness t, band W.
struct Exact {
    c: f64,
    t: f64,
    w: f64,
}

impl Exact {
    fn cup_depth(&self) -> f64 {
        0.5 * (self.t - self.w)
    }
    fn cup_radius(&self) -> f64 {
        let d = self.cup_depth();
        (self.c * self.c + d * d) / (2.0 * d)
    }
    /// πc²W + 2·πd²(3R − d)/3.
    fn volume(&self) -> f64 {
        let (d, r) = (self.cup_depth(), self.cup_radius());
        PI * self.c * self.c * self.w + 2.0 * PI * d * d * (3.0 * r - d) / 3.0
    }
    /// Distance in the (ρ, z) half-plane from (ρ, z) to the outline: the band's segment
    /// ρ = c, |z| ≤ W/2, and the caps' arcs (centre (0, ±(t/2 − R)), radius R, |z| ≥ W/2).
    fn distance(&self, rho: f64, z: f64) -> f64 {
        let (c, hw) = (self.c, 0.5 * self.w);
        let z = z.abs();
        let band = (rho - c).hypot((z - z.min(hw)).max(0.0));
        let r = self.cup_radius();
        let zc = 0.5 * self.t - r;
        // Closest point on the full circle, kept if it lies on the cap (z ≥ W/2), else the
        // cap's ends (the band's edge (c, W/2)).
        let (dr, dz) = (rho, z - zc);
        let len = dr.hypot(dz);
        let on_circle = (dr / len * r, zc + dz / len * r);
        let cap = if on_circle.1 >= hw && on_circle.0 >= 0.0 {
            (len - r).abs()
        } else {
            (rho - c).hypot(z - hw)
        };
        band.min(cap)
    }
}

/// What the exported solid of `query` measures against the exact tablet.
struct Measured {
    /// Largest distance of a vertex from the exact outline, mm.
    outline_mm: f64,
    /// Least and largest ρ of the vertices on the band (|z| ≤ W/2), mm.
    band_rho_mm: (f64, f64),
    /// Largest ρ of all vertices, mm.
    max_rho_mm: f64,
    /// The exported mesh's enclosed volume and the state's (parametric) volume, mm³.
    mesh_volume_mm3: f64,
    state_volume_mm3: f64,
    /// Vertices on each of the band's edge circles (ρ = c, z = ±W/2).
    join_vertices: [usize; 2],
    closed: bool,
}

fn measure(query: &str, exact: &Exact) -> Measured {
    let s = Session::open(query);
    assert!(s.notices().is_empty(), "{query}: {:?}", s.notices());
    let (v, f) = read_obj(&s.export_obj());
    let mut m = Measured {
        outline_mm: 0.0,
        band_rho_mm: (f64::INFINITY, 0.0),
        max_rho_mm: 0.0,
        mesh_volume_mm3: 0.0,
        state_volume_mm3: s.state().volume_mm3,
        join_vertices: [0, 0],
        closed: is_closed(&TriangleMesh {
            positions: v.iter().map(|p| p.map(|x| x as f32)).collect(),
            normals: vec![[0.0, 0.0, 1.0]; v.len()],
            scalars: vec![1.0; v.len()],
            cell_parity: Vec::new(),
            indices: f.iter().flatten().map(|&i| i as u32).collect(),
        }),
    };
    let hw = 0.5 * exact.w;
    for p in &v {
        let rho = p[0].hypot(p[1]);
        m.outline_mm = m.outline_mm.max(exact.distance(rho, p[2]));
        m.max_rho_mm = m.max_rho_mm.max(rho);
        if p[2].abs() <= hw {
            m.band_rho_mm = (m.band_rho_mm.0.min(rho), m.band_rho_mm.1.max(rho));
        }
        for (side, z) in [-hw, hw].into_iter().enumerate() {
            if (rho - exact.c).abs() < 1e-4 && (p[2] - z).abs() < 1e-4 {
                m.join_vertices[side] += 1;
            }
        }
    }
    m.mesh_volume_mm3 = f
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| glam::DVec3::from(v[i]));
            a.dot(b.cross(c)) / 6.0
        })
        .sum();
    m
}

#[test]
fn the_exported_biconvex_solid_is_the_tablet_at_rest() {
    // The tablet, the default one, deep cups with thin bands (d/c = 0.4 and 0.6), and
    // a shallow cup.
    for (c, t, w) in [
        (5.0, 4.0, 2.5),
        (4.0, 3.0, 2.0),
        (6.0, 5.0, 1.0),
        (5.0, 3.0, 2.8),
        (5.0, 7.0, 1.0),
    ] {
        let query = format!("shape=biconvex&r={c}&h={t}&band={w}&F=0&res=10");
        let exact = Exact { c, t, w };
        let m = measure(&query, &exact);
        let exact_volume = exact.volume();
        let rel = |v: f64| v / exact_volume - 1.0;
        eprintln!(
            "{query}: outline {:.5} mm ({:.3} % of c); band ρ ∈ [{:.5}, {:.5}] mm, max ρ {:.5} mm; \
             volume: mesh {:.3} ({:+.3} %), state {:.3} ({:+.3} %), exact {exact_volume:.3} mm³",
            m.outline_mm,
            100.0 * m.outline_mm / c,
            m.band_rho_mm.0,
            m.band_rho_mm.1,
            m.max_rho_mm,
            m.mesh_volume_mm3,
            100.0 * rel(m.mesh_volume_mm3),
            m.state_volume_mm3,
            100.0 * rel(m.state_volume_mm3),
        );
        // Every exported vertex within 0.5 % of c of the exact outline.
        assert!(
            m.outline_mm < 0.005 * c,
            "{query}: outline {}",
            m.outline_mm
        );
        // No waist and no bulge: the band's radius and the largest radius within 0.1 % of c (on
        // main the band had a waist of −4.4 % and the solid bulged by +2.8 %).
        assert!(
            m.band_rho_mm.0 > 0.999 * c,
            "{query}: waist {:?}",
            m.band_rho_mm
        );
        assert!(m.max_rho_mm < 1.001 * c, "{query}: bulge {}", m.max_rho_mm);
        // The volume, of the exported mesh and of the parametric solid, within 0.5 %.
        assert!(rel(m.mesh_volume_mm3).abs() < 0.005, "{query}");
        assert!(rel(m.state_volume_mm3).abs() < 0.005, "{query}");
        // Closed, and each join curve's vertices once (48 in v at res 10): no duplicate seam.
        assert!(m.closed, "{query}");
        assert_eq!(m.join_vertices, [48, 48], "{query}");
    }
}

#[test]
fn under_an_axial_load_each_dome_has_the_flat_of_the_sphere_law() {
    for force in [5.0, 50.0, 400.0] {
        let query = format!("shape=biconvex&r=5&h=4&band=2.5&F={force}&res=10");
        let s = Session::open(&query);
        assert!(s.notices().is_empty(), "{query}: {:?}", s.notices());
        let st = s.state();
        let (omega, rc) = (st.displacement_mm, st.contact_radius_mm);
        assert!(omega > 0.0 && rc > 0.0, "{query}");
        // Height from the spines: t − ω; the contact radius of the upper dome (Eq. 26): r_c.
        assert!((st.height_mm - (4.0 - omega)).abs() < 1e-9, "{query}");
        assert!(
            (st.pde_contact_radius_mm / rc - 1.0).abs() < 1e-9,
            "{query}"
        );
        // The exported solid: a flat of radius r_c at z = ±H on each dome, nothing beyond the
        // platens, the band unchanged.
        let (v, _) = read_obj(&s.export_obj());
        let h = 0.5 * (4.0 - omega);
        let (mut top, mut flat_rho, mut band) =
            (f64::NEG_INFINITY, [0.0_f64; 2], (9.0_f64, 0.0_f64));
        for p in &v {
            let rho = p[0].hypot(p[1]);
            top = top.max(p[2].abs());
            for (side, sign) in [-1.0, 1.0].into_iter().enumerate() {
                if (p[2] - sign * h).abs() < 1e-5 {
                    flat_rho[side] = flat_rho[side].max(rho);
                }
            }
            if p[2].abs() <= 1.25 {
                band = (band.0.min(rho), band.1.max(rho));
            }
        }
        eprintln!(
            "{query}: ω {omega:.4} mm, r_c {rc:.4} mm; flats {flat_rho:?}, top {top:.5} (H {h:.5}), \
             band ρ ∈ [{:.5}, {:.5}]",
            band.0, band.1
        );
        assert!(top < h + 1e-4, "{query}: above the platen");
        for r in flat_rho {
            assert!((r / rc - 1.0).abs() < 1e-4, "{query}: flat {r} vs {rc}");
        }
        assert!(
            band.0 > 0.999 * 5.0 && band.1 < 1.001 * 5.0,
            "{query}: {band:?}"
        );
        assert!(is_closed(s.mesh()), "{query}");
    }
}

#[test]
fn the_cut_away_and_the_broken_halves_are_closed_across_the_joins() {
    use tablet_crushing_lab::mesh::split_halves;
    use tablet_crushing_lab::model::{compute_state, grid};
    use tablet_crushing_lab::params::parse_query;
    // The cut-away of the view (cut faces stacked over the three patches).
    let s = Session::open("shape=biconvex&r=5&h=4&band=2.5&F=0&cut=1");
    assert!(is_closed(s.mesh()));
    // The diametral test's halves, each a closed solid across the joins.
    let (p, notices) = parse_query("shape=biconvex&r=5&h=4&band=2.5&test=diametral&cut=0");
    assert!(notices.is_empty(), "{notices:?}");
    let (_, shape) = compute_state(&p).unwrap();
    assert_eq!(shape.patches.len(), 3);
    let halves = split_halves(&shape.patches, &grid(&p), false);
    for half in &halves {
        assert!(is_closed(half));
    }
    let whole = shape.mesh(&grid(&p)).enclosed_volume_mm3();
    let pieces: f64 = halves.iter().map(|h| h.enclosed_volume_mm3()).sum();
    assert!((pieces / whole - 1.0).abs() < 1e-6, "{pieces} vs {whole}");
}
