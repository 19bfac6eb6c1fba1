//! The breaking-force test through the model, the tables and the session (issue 14): a
//! diametral crush breaks at F_b, the batch's tablets break at their own F_b, the biconvex tablet's
//! crown is the sphere law with r_s = R_cup, and links without the new keys stay as they were.

use std::f64::consts::PI;
use tablet_crushing_lab::contact::{LoadTest, Shape, SphereLaw, SphereModel, YieldConvention};
use tablet_crushing_lab::model::{compute_curves, compute_state};
use tablet_crushing_lab::params::{parse_query, update, PARAMS};
use tablet_crushing_lab::report::{Out, OUTPUTS};
use tablet_crushing_lab::session::Session;
use tablet_crushing_lab::shape::{biconvex_shape, biconvex_volume_mm3, BiconvexShapeInput};
use tablet_crushing_lab::views::{self, SpokenPart};

fn pairs(kv: &[(&str, String)]) -> Vec<(String, String)> {
    kv.iter().map(|(k, v)| (k.to_string(), v.clone())).collect()
}

fn value(state: &tablet_crushing_lab::model::State, key: &str) -> Out {
    let o = OUTPUTS.iter().find(|o| o.key() == key).unwrap();
    (o.value)(state)
}

#[test]
fn a_diametral_crush_breaks_at_pi_d_t_ts_over_two() {
    let (p, notices) = parse_query("preset=lactose-cylinder-4mm&test=diametral");
    assert!(notices.is_empty(), "{notices:?}");
    let f_b = PI * 8.0 * 3.0 * 1.5 / 2.0;
    let (s, _) = compute_state(&p).unwrap();
    assert_eq!(s.test, LoadTest::Diametral);
    assert!((s.breaking_force_n.unwrap() / f_b - 1.0).abs() < 1e-15);
    assert!(!s.broken && p.force_n < f_b);
    assert!(s.force_max_n > f_b && s.force_limit_n >= 2.0 * f_b * (1.0 - 1e-15));
    // At exactly F_b it is broken, just below it is not.
    let f_b = s.breaking_force_n.unwrap();
    let at = |f: f64| {
        let (q, n) = update(&p, &pairs(&[("F", f.to_string())]));
        assert!(n.is_empty(), "{n:?}");
        compute_state(&q).unwrap().0
    };
    let below = at(f_b * (1.0 - 1e-12));
    let broken = at(f_b);
    let past = at(1.5 * f_b);
    assert!(!below.broken && broken.broken && past.broken);
    assert_eq!(
        value(&broken, "broken"),
        Out::Flag {
            value: true,
            label: "broken"
        }
    );
    assert_eq!(value(&broken, "broken_at_n"), Out::Number(f_b));
    assert_eq!(value(&below, "broken_at_n"), Out::Missing);
    // Past F_b the numbers stay those at break.
    assert_eq!(past.displacement_mm, broken.displacement_mm);
    assert!((past.tensile_stress_mpa.unwrap() / 1.5 - 1.0).abs() < 1e-14);
    // The sentence says "broken at … N" only once broken.
    let says_broken = |s| {
        views::spoken(s).iter().any(|x| {
            matches!(x, SpokenPart::Number { phrase, key, .. } if *phrase == "broken at" && *key == "broken_at_n")
        })
    };
    assert!(says_broken(&broken) && !says_broken(&below));
    // The contact half-width is said instead of a contact radius, the approach instead of a stroke.
    let spoken = views::spoken(&below);
    let phrases: Vec<&str> = spoken
        .iter()
        .filter_map(|x| match x {
            SpokenPart::Number { phrase, .. } => Some(&**phrase),
            _ => None,
        })
        .collect();
    assert_eq!(phrases, ["Force", "approach", "contact half-width"]);
}

#[test]
fn diametral_curves_end_at_the_breaking_force() {
    let (p, _) = parse_query("preset=mcc-typical&test=diametral");
    // The preset's tablet: D = 10 mm, t = 3.5 mm, σ_t = 4 MPa. Fell & Newton (1970), σ_t =
    // 2F/(πDt), so F_b = π·D·t·σ_t/2 = π·10·3.5·4/2 = 70π = 219.911… N.
    assert_eq!(
        (p.radius_mm, p.height_mm, p.tensile_strength_mpa),
        (5.0, 3.5, 4.0)
    );
    let f_b_by_hand = 70.0 * PI;
    let c = compute_curves(&p).unwrap();
    let f_b = c.breaking_force_n.unwrap();
    assert!(
        (f_b / f_b_by_hand - 1.0).abs() < 1e-14,
        "{f_b} vs {f_b_by_hand}"
    );
    assert_eq!(*c.force_n.last().unwrap(), f_b);
    assert_eq!(c.force_n[0], 0.0);
    for (name, col) in c.columns() {
        if !col.is_empty() {
            assert_eq!(col.len(), c.force_n.len(), "{name}");
        }
    }
    assert!(c.pde_contact_radius_mm.is_empty() && c.hertz_displacement_mm.is_empty());
    // The approach and the half-width grow with the force; the loaded diameter shrinks.
    assert!(c.displacement_mm.windows(2).all(|w| w[1] > w[0]));
    assert!(c.contact_radius_mm.windows(2).all(|w| w[1] > w[0]));
    assert!(c.height_mm.windows(2).all(|w| w[1] < w[0]));
    // The state at F_b sits on the curves' last point.
    let (q, _) = update(&p, &pairs(&[("F", f_b.to_string())]));
    let (s, _) = compute_state(&q).unwrap();
    assert_eq!(s.displacement_mm, *c.displacement_mm.last().unwrap());
}

#[test]
fn tablet_i_of_a_batch_breaks_at_its_own_force() {
    let (p, notices) =
        parse_query("shape=cylinder&preset=lactose-typical&test=diametral&batch=10&seed=5");
    assert!(notices.is_empty(), "{notices:?}");
    let (s, _) = compute_state(&p).unwrap();
    let batch = s.batch.clone().unwrap();
    assert_eq!(batch.forces_n.len(), 10);
    for i in 1..=10 {
        let f = batch.forces_n[i - 1];
        let (q, n) = update(
            &p,
            &pairs(&[("tablet", i.to_string()), ("F", f.to_string())]),
        );
        assert!(n.is_empty(), "{i}: {n:?}");
        let (t, _) = compute_state(&q).unwrap();
        assert_eq!(t.breaking_force_n, Some(f), "tablet {i}");
        assert_eq!(t.tablet_strength_mpa, Some(batch.tensile_mpa[i - 1]));
        assert!(t.broken, "tablet {i} at its F_b");
        // The batch is the same whichever tablet is under the platens.
        assert_eq!(t.batch.as_ref(), Some(&batch));
        // A shared link gives the same batch.
        let (r, _) = parse_query(&q.to_query());
        assert_eq!(compute_state(&r).unwrap().0.batch, Some(batch.clone()));
    }
    // Another seed, another batch.
    let (q, _) = update(&p, &pairs(&[("seed", "6".into())]));
    assert_ne!(compute_state(&q).unwrap().0.batch, Some(batch));
}

#[test]
fn spheres_have_no_batch_and_no_diametral_test() {
    let (p, _) = parse_query("test=diametral&batch=10");
    assert_eq!(p.shape, Shape::Sphere);
    let (s, _) = compute_state(&p).unwrap();
    assert_eq!(s.test, LoadTest::Axial);
    assert!(s.batch.is_none() && s.breaking_force_n.is_none() && !s.broken);
}

#[test]
fn the_biconvex_crown_is_the_sphere_law_of_the_cup_radius() {
    let (p, notices) = parse_query("shape=biconvex&F=20");
    assert!(notices.is_empty(), "{notices:?}");
    // A cylinder preset serves the biconvex tablet: not a custom material.
    assert_eq!(p.preset, Some("lactose-cylinder-4mm"));
    // c = 4, t = 3, W = 2: d = 0.5, R_cup = (16 + 0.25)/1 = 16.25 mm.
    assert!((p.cup_radius_mm() - 16.25).abs() < 1e-12);
    let (s, _) = compute_state(&p).unwrap();
    let sphere = SphereLaw::new(
        tablet_crushing_lab::contact::SphereMaterial {
            radius_mm: 16.25,
            youngs_modulus_mpa: p.youngs_modulus_mpa,
            poisson_ratio: p.poisson_ratio,
            micro_yield_strength_mpa: p.micro_yield_strength_mpa,
        },
        YieldConvention::Continuous,
    )
    .unwrap();
    assert!((s.displacement_mm / sphere.displacement_mm(20.0).unwrap() - 1.0).abs() < 1e-12);
    assert_eq!(s.law, Some(SphereModel::Antonyuk));
    assert!(s.warnings.iter().any(|w| w.id() == "crown-as-sphere"));
    assert_eq!(value(&s, "cup_radius_mm"), Out::Number(p.cup_radius_mm()));
    // The height shrinks by ω (mirrored hemi-solid, Eq. 25).
    assert!((s.height_mm - (3.0 - s.displacement_mm)).abs() < 1e-9);
    assert!(!s.warnings.iter().any(|w| w.id() == "crown-beyond-dome"));
    // Near the end of the force range the flat reaches the band's edge, and it is said.
    let (q, _) = update(&p, &pairs(&[("F", s.force_limit_n.to_string())]));
    let (s, _) = compute_state(&q).unwrap();
    assert!(
        s.warnings.iter().any(|w| w.id() == "crown-beyond-dome"),
        "{:?}",
        s.warnings
    );
    // Back to a cylinder keeps the preset.
    let (q, _) = update(&p, &pairs(&[("shape", "cylinder".into())]));
    assert_eq!(q.preset, Some("lactose-cylinder-4mm"));
}

#[test]
fn the_biconvex_solid_at_rest_has_the_tablet_volume_and_its_domes() {
    let (c, t, w) = (5.0, 4.0, 2.4);
    let exact = biconvex_volume_mm3(c, t, w);
    // The volume of revolution of the profile, by Simpson's rule (independent of the formula).
    let d = 0.5 * (t - w);
    let r = (c * c + d * d) / (2.0 * d);
    let profile = |z: f64| -> f64 {
        if z <= 0.5 * w {
            c
        } else {
            (r * r - (z - (0.5 * t - r)).powi(2)).max(0.0).sqrt()
        }
    };
    let n = 200_000;
    let h = 0.5 * t / n as f64;
    let mut sum = 0.0;
    for i in 0..=n {
        let wgt = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        sum += wgt * profile(h * i as f64).powi(2);
    }
    let numeric = 2.0 * PI * sum * h / 3.0;
    assert!((exact / numeric - 1.0).abs() < 1e-6, "{exact} vs {numeric}");
    // The sphere through the band's edge (c, W/2) and the crown (0, t/2) has radius R_cup.
    let zc = 0.5 * t - r;
    assert!(((c * c + (0.5 * w - zc).powi(2)).sqrt() - r).abs() < 1e-12);
    let shape = biconvex_shape(
        &BiconvexShapeInput {
            radius_mm: c,
            thickness_mm: t,
            band_mm: w,
            displacement_mm: 0.0,
            contact_radius_mm: 0.0,
        },
        1,
        64,
    )
    .unwrap();
    let rel = shape.volume_mm3() / exact - 1.0;
    eprintln!(
        "biconvex PDE solid at rest: volume {:.4} mm³ vs {exact:.4} mm³ ({:+.2} %)",
        shape.volume_mm3(),
        rel * 100.0
    );
    // Band + two domes (issue 22): within 0.5 % (one four-curve patch was −2.5 %).
    assert!(rel.abs() < 0.005, "{rel}");
    assert!((shape.full_height_mm() - t).abs() < 1e-12);
    // Outside the band's range: a typed error, not a panic.
    let bad = BiconvexShapeInput {
        radius_mm: c,
        thickness_mm: t,
        band_mm: t,
        displacement_mm: 0.0,
        contact_radius_mm: 0.0,
    };
    assert!(biconvex_shape(&bad, 1, 64).is_err());
}

#[test]
fn a_band_as_thick_as_the_tablet_is_refused_with_a_notice() {
    let (p, notices) = parse_query("shape=biconvex&h=3&band=3.5");
    assert_eq!(notices.len(), 1, "{notices:?}");
    assert_eq!(notices[0].key, "band");
    assert!(p.band_mm < p.height_mm);
    assert!(compute_state(&p).is_ok());
    // For a cylinder the band is not used, so not refused.
    let (_, notices) = parse_query("shape=cylinder&h=3&band=3.5");
    assert!(notices.is_empty());
}

#[test]
fn a_band_too_thin_for_pitt_keeps_the_rest_of_the_link() {
    // W = 0.2 mm on an 8 × 3 mm tablet: Pitt's bracket is −0.74, no stress. The link once fell
    // back to the default tablet; now the band is moved into the fit and the rest is kept.
    let query = "shape=biconvex&test=diametral&r=4&h=3&band=0.2&E=4000&ts=2.5";
    let (p, notices) = parse_query(query);
    assert_eq!(notices.len(), 1, "{notices:?}");
    assert_eq!(
        (notices[0].key.as_str(), notices[0].code.id()),
        ("band", "band_too_thin")
    );
    assert!(p.tablet_geometry().pitt_bracket().unwrap() > 0.0);
    assert!(
        (p.band_mm - 0.48).abs() < 1e-12,
        "W = 0.06 D: {}",
        p.band_mm
    );
    assert_eq!(
        (p.youngs_modulus_mpa, p.tensile_strength_mpa, p.height_mm),
        (4000.0, 2.5, 3.0)
    );
    let session = Session::open(query);
    assert!(
        session.notices().iter().all(|n| n.code != "open_failed"),
        "{:?}",
        session.notices()
    );
    assert!(compute_state(&p).is_ok());
    // Axially the band is not in Pitt's formula: kept as given.
    let (p, notices) = parse_query("shape=biconvex&r=4&h=3&band=0.2");
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(p.band_mm, 0.2);
}

#[test]
fn biconvex_diametral_uses_pitt_and_says_so_outside_its_fit() {
    let (p, _) = parse_query("shape=biconvex&preset=mcc-typical&h=4&band=2.5&test=diametral");
    let (s, _) = compute_state(&p).unwrap();
    let k = 2.84 * 0.4 - 0.126 * 4.0 / 2.5 + 3.15 * 0.25 + 0.01;
    let f_b = 4.0 * PI * 100.0 * k / 10.0;
    assert!((s.breaking_force_n.unwrap() / f_b - 1.0).abs() < 1e-14);
    // At half F_b the MCC contact (s_y = 60 MPa) has yielded: Fell–Newton and Hertz doubtful.
    let ids: Vec<&str> = s.warnings.iter().map(|w| w.id()).collect();
    assert_eq!(ids, ["diametral-plastic-contact"]);
    let (q, _) = update(&p, &pairs(&[("F", "1".into())]));
    let (s, _) = compute_state(&q).unwrap();
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    let (q, _) = update(&q, &pairs(&[("band", "0.5".into())]));
    let (s, _) = compute_state(&q).unwrap();
    let ids: Vec<&str> = s.warnings.iter().map(|w| w.id()).collect();
    assert_eq!(ids, ["pitt-outside-fit"]);
}

#[test]
fn the_three_laws_reach_the_page_through_law() {
    let f = |law: &str| {
        let (p, n) = parse_query(&format!("law={law}&F=3"));
        assert!(n.is_empty());
        compute_state(&p).unwrap().0
    };
    let (a, t, h) = (f("antonyuk"), f("thornton-ning"), f("hertz"));
    assert!(a.displacement_mm > t.displacement_mm && t.displacement_mm > h.displacement_mm);
    assert_eq!(
        value(&t, "law"),
        Out::Text {
            id: "thornton-ning",
            label: "Thornton–Ning"
        }
    );
    assert_eq!(h.regime.id(), "elastic");
    // Below yield they agree.
    let g = |law: &str| {
        let (p, _) = parse_query(&format!("law={law}&F=0.1"));
        compute_state(&p).unwrap().0.displacement_mm
    };
    assert_eq!(g("antonyuk"), g("thornton-ning"));
    assert_eq!(g("antonyuk"), g("hertz"));
}

#[test]
fn links_without_the_new_keys_carry_none_of_them() {
    let new_keys = ["band", "ts", "test", "law", "batch", "m", "seed", "tablet"];
    for q in [
        "",
        "preset=lactose-cylinder-4mm",
        "shape=cylinder&F=3",
        "preset=lactose-sphere",
    ] {
        let (p, _) = parse_query(q);
        let link = p.to_query();
        for k in new_keys {
            assert!(
                !link.split('&').any(|kv| kv.starts_with(&format!("{k}="))),
                "{q}: {link}"
            );
        }
    }
    // And each is written once it differs from what a link without it means.
    let (q, _) = parse_query(
        "shape=cylinder&test=diametral&law=hertz&batch=3&m=4&seed=9&tablet=2&ts=2&band=1.5",
    );
    let link = q.to_query();
    for k in new_keys {
        assert!(
            link.split('&').any(|kv| kv.starts_with(&format!("{k}="))),
            "{k}: {link}"
        );
    }
    assert_eq!(
        PARAMS.iter().filter(|s| new_keys.contains(&s.key)).count(),
        8
    );
}

#[test]
fn the_session_exports_the_batch_and_the_new_outputs() {
    let mut s = Session::open("preset=lactose-cylinder-4mm&test=diametral&batch=10");
    let csv = s.export_batch_csv().unwrap();
    let rows: Vec<&str> = csv.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(rows[0], "tablet,breaking_force_N,tensile_strength_MPa");
    assert_eq!(rows.len(), 11);
    let batch = s.state().batch.clone().unwrap();
    for (i, row) in rows[1..].iter().enumerate() {
        let cols: Vec<f64> = row.split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(
            cols,
            [(i + 1) as f64, batch.forces_n[i], batch.tensile_mpa[i]]
        );
    }
    assert!(csv.contains(&format!("# summary,mean_breaking_force,{},N", batch.mean_n)));
    let main = s.export_csv();
    for key in [
        "tensile_stress",
        "breaking_force",
        "broken",
        "contact_radius",
    ] {
        assert!(main.contains(&format!("# output,{key},")), "{key}");
    }
    assert!(Session::open("").export_batch_csv().is_none());
}

#[test]
fn the_contact_half_width_is_one_output() {
    // E = 3000 MPa, γ = 0.25: E* = 3000/(1 − 0.0625) = 3200 MPa; D = 10 mm (R = 5), t = 3 mm,
    // F = 50 N < F_b = π·10·3·1.5/2 = 70.7 N. Hertz line contact (Johnson 1985, §4.3):
    // b = √(4FR/(πtE*)) = √(1000/(π·9600)) = 0.182091… mm.
    let (p, notices) = parse_query("shape=cylinder&test=diametral&E=3000&nu=0.25&r=5&h=3&F=50");
    assert!(notices.is_empty(), "{notices:?}");
    let (s, _) = compute_state(&p).unwrap();
    let b = (1000.0 / (PI * 9600.0)).sqrt();
    let same: Vec<&str> = OUTPUTS
        .iter()
        .filter(|o| matches!((o.value)(&s), Out::Number(v) if (v / b - 1.0).abs() < 1e-12))
        .map(|o| o.key())
        .collect();
    assert_eq!(same, ["contact_radius_mm"], "b is one fact, one output");
}

#[test]
fn the_diametral_regime_is_elastic_plastic_exactly_when_the_contact_flattens_plastically() {
    use tablet_crushing_lab::contact::{Regime, ValidityWarning};
    let mut both = [false, false];
    for preset in ["mcc-typical", "lactose-cylinder-4mm", "dcp-typical"] {
        for fraction in [0.0, 0.01, 0.1, 0.3, 0.6, 1.0] {
            let (p, _) = parse_query(&format!("preset={preset}&test=diametral"));
            let f_b = p.breaking_force_n().unwrap();
            let (p, _) = parse_query(&format!(
                "preset={preset}&test=diametral&F={}",
                fraction * f_b
            ));
            let (s, _) = compute_state(&p).unwrap();
            let plastic = s
                .warnings
                .iter()
                .any(|w| matches!(w, ValidityWarning::DiametralPlasticContact { .. }));
            let expected = if plastic {
                Regime::ElasticPlastic
            } else {
                Regime::Elastic
            };
            assert_eq!(s.regime, expected, "{preset} at {fraction} F_b");
            both[usize::from(plastic)] = true;
        }
    }
    assert_eq!(both, [true, true], "both regimes are reached");
}
