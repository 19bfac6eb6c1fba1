//! Share links written by the page before the one-table change (tests/data/, made at 810b989)
//! reopen with no notice and the outputs they had: the same params, the contact laws' numbers to
//! the last bit for spheres, and the PDE solid's read-outs (height, volume, the PDE contact
//! radius; a cylinder's top radius) within 1e-12 relative: the quadrature nodes are now computed
//! rather than tabulated, the 4 × 4 systems are factored once, and the cylinder's barrel is solved
//! in closed form instead of by a root finder with a 1e-13 tolerance.

use tablet_crushing_lab::contact::Shape;
use tablet_crushing_lab::model::compute_state;
use tablet_crushing_lab::params::parse_query;

#[test]
fn links_of_the_previous_version_reopen_with_the_same_outputs() {
    let text = include_str!("data/share-links-810b989.tsv");
    let mut n = 0;
    let mut worst: f64 = 0.0;
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let cols: Vec<&str> = line.split('\t').collect();
        let (q, old) = (cols[0], &cols[1..]);
        let (p, notices) = parse_query(q);
        assert!(notices.is_empty(), "{q}: {notices:?}");
        assert_eq!(
            p.to_query().replace("&preset=custom", ""),
            q.replace("&preset=custom", ""),
            "{q}"
        );
        let (s, _) = compute_state(&p).unwrap();
        let new = [
            s.displacement_mm,
            s.contact_radius_mm,
            s.height_mm,
            s.volume_mm3,
            s.pde_contact_radius_mm,
        ];
        for (k, (o, v)) in old.iter().zip(new).enumerate() {
            let o: f64 = o.parse().unwrap();
            let rel = (v - o).abs() / o.abs().max(1e-300);
            if p.shape == Shape::Sphere && k < 2 {
                assert_eq!(v, o, "{q}: output {k}");
            } else {
                assert!(
                    rel < 1e-12 || (v - o).abs() < 1e-15,
                    "{q}: output {k}: {v} vs {o}"
                );
                if (v - o).abs() >= 1e-15 {
                    worst = worst.max(rel);
                }
            }
        }
        n += 1;
    }
    assert!(n >= 40, "{n} links");
    eprintln!("{n} links; largest relative change of a PDE read-out: {worst:e}");
}
