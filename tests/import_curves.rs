//! Boundary curves from a file (issue 22 §4): the page's own exports are recognised and set the
//! tablet, other shapes are shown as a shape only, and each bad file names its line and keeps the
//! current tablet.

use glam::DVec3;
use tablet_crushing_lab::i18n::ENGLISH;
use tablet_crushing_lab::import::{MAX_FILE_BYTES, MAX_VERTICES};
use tablet_crushing_lab::pde::{write_obj, BoundaryCurve};
use tablet_crushing_lab::session::Session;
use tablet_crushing_lab::text::NoticeCode;
use tablet_crushing_lab::views::state::IMPORTED_CHOICE_KEY as CHOICE_KEY;

/// Four ellipses (semi-axes a × b, a ≠ b) at z = 0, t/3, 2t/3, t: no round tablet's curves.
fn ellipses(a: f64, b: f64, t: f64) -> String {
    let curves: Vec<BoundaryCurve> = (0..4)
        .map(|k| BoundaryCurve::ellipse(DVec3::new(0.0, 0.0, t * k as f64 / 3.0), a, b, 64))
        .collect();
    write_obj(&curves)
}

fn scaled(obj: &str, s: f64) -> String {
    obj.lines()
        .map(|l| match l.strip_prefix("v ") {
            Some(rest) => {
                let c: Vec<String> = rest
                    .split_whitespace()
                    .map(|x| (x.parse::<f64>().unwrap() * s).to_string())
                    .collect();
                format!("v {}", c.join(" "))
            }
            None => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_pages_own_curves_are_recognised_and_set_the_tablet() {
    for (query, expect) in [
        ("shape=cylinder&r=5&h=3&F=0", "shape=cylinder&r=5&h=3"),
        ("shape=sphere&r=4&F=0", "shape=sphere&r=4"),
        (
            "shape=biconvex&r=5&h=4&band=2.5&F=0",
            "shape=biconvex&r=5&h=4&band=2.5",
        ),
        // Elongated outlines (issue 22 §4): band and domes, and flat-faced (the band alone).
        (
            "shape=capsule&test=diametral&L=16&r=4&h=5&band=3&F=0",
            "shape=capsule&L=16&r=4&h=5&band=3",
        ),
        (
            "shape=oval&test=diametral&L=14&r=4&h=4&band=2.5&F=0",
            "shape=oval&L=14&r=4&h=4&band=2.5",
        ),
        (
            "shape=capsule&test=diametral&L=18&r=5&h=4&band=4&F=0",
            "shape=capsule&L=18&r=5&h=4",
        ),
    ] {
        let obj = Session::open(query).export_curves_obj();
        let mut s = Session::open("shape=cylinder&r=3&h=2&F=20");
        s.open_curves(&obj, "t.obj", 0);
        assert_eq!(
            s.notices()[0].code,
            NoticeCode::ImportRecognised,
            "{query}: {:?}",
            s.notices()
        );
        assert!(s.imported().is_none());
        let q = s.params().to_query();
        for kv in expect.split('&') {
            assert!(
                q.split('&').any(|p| p == kv) || (kv == "shape=cylinder" && !q.contains("shape=")),
                "{query}: {kv} not in {q}"
            );
        }
        assert_eq!(s.params().force_n, 0.0);
        eprintln!("{query} → {}", s.notices()[0].message);
    }
}

#[test]
fn a_scaled_export_is_the_same_tablet_one_and_a_half_times_larger() {
    let obj = Session::open("shape=cylinder&r=4&h=3&F=0").export_curves_obj();
    let mut s = Session::open("");
    s.open_curves(&scaled(&obj, 1.5), "scaled.obj", 0);
    assert_eq!(
        s.notices()[0].code,
        NoticeCode::ImportRecognised,
        "{:?}",
        s.notices()
    );
    assert!((s.params().radius_mm - 6.0).abs() < 1e-9);
    assert!((s.params().height_mm - 4.5).abs() < 1e-9);
}

#[test]
fn other_curves_are_a_shape_only_and_the_link_keeps_the_last_tablet() {
    let mut s = Session::open("shape=cylinder&r=3&h=2&F=20");
    let query = s.params().to_query();
    s.open_curves(&ellipses(5.0, 3.0, 3.0), "ellipse.obj", 0);
    assert_eq!(
        s.notices()[0].code,
        NoticeCode::ImportShapeOnly,
        "{:?}",
        s.notices()
    );
    let imported = s.imported().expect("a shape only");
    assert_eq!(imported.curves.len(), 4);
    assert_eq!(
        s.params().to_query(),
        query,
        "the link is the last link-able state"
    );
    // An elliptic cylinder: π a b t = 141.37 mm³ (the PDE solid of four equal ellipses, within 1 %).
    let v = s.state().volume_mm3;
    let exact = std::f64::consts::PI * 5.0 * 3.0 * 3.0;
    assert!((v / exact - 1.0).abs() < 0.01, "{v} vs {exact}");
    assert!((s.state().height_mm - 3.0).abs() < 1e-9);
    assert!(s.mesh().triangle_count() > 0);
    assert!(s.export_obj().contains("\nf "));
    assert!(s.export_curves_obj().contains("\nl "));
    // No law gives the file's shape a curve: the page hides the charts (not the last tablet's).
    assert!(!s.view(&ENGLISH).ui.now.charts);
    // The cut-away keeps the shape; a new radius leaves it for the params' tablet.
    s.update(&[("cut".into(), "1".into())], Vec::new());
    assert!(s.imported().is_some());
    s.update(&[("r".into(), "4".into())], Vec::new());
    assert!(s.imported().is_none());
    assert!(
        s.view(&ENGLISH).ui.now.charts,
        "the cylinder's charts again"
    );

    // Scaled by 1.5, the same shape 1.5 times larger: volume × 3.375 (the PDE is linear).
    let mut big = Session::open("");
    big.open_curves(&scaled(&ellipses(5.0, 3.0, 3.0), 1.5), "big.obj", 0);
    let ratio = big.state().volume_mm3 / v;
    eprintln!("shape only: volume {v:.3} mm³ (π a b t = {exact:.3}); scaled × 1.5: × {ratio:.5}");
    assert!((ratio / 3.375 - 1.0).abs() < 0.01, "{ratio}");
}

#[test]
fn a_shape_only_shows_only_what_applies_and_its_menu_leaves_it() {
    let mut s = Session::open("shape=cylinder&r=3&h=2&F=20&unload=25");
    s.open_curves(&ellipses(5.0, 3.0, 3.0), "ellipse.obj", 0);
    assert!(s.imported().is_some(), "a shape only");
    let view = s.view(&ENGLISH);
    let not_used = &view.ui.now.not_used;
    // The contact law's, the test's and the tablet's controls do not apply; the shape menu,
    // the mesh's settings and the camera do.
    for key in [
        "preset", "E", "nu", "sy", "r", "h", "F", "test", "law", "unload", "batch",
    ] {
        assert!(not_used.contains_key(key), "{key} shown");
    }
    for key in [CHOICE_KEY, "modes", "res", "cut", "az", "el", "zoom"] {
        assert!(!not_used.contains_key(key), "{key} hidden");
    }
    assert!(
        view.ui.now.energy_line.is_none(),
        "the params' tablet's unloading is not said"
    );
    let imported = view.imported.as_ref().unwrap();
    assert_eq!(imported.choice.key, CHOICE_KEY);
    assert_eq!(imported.choice.text.render(), "From the file ellipse.obj");
    // Choosing the params' own shape in that menu leaves the file's shape too.
    let revision = s.mesh_revision();
    s.update(&[(CHOICE_KEY.into(), "cylinder".into())], Vec::new());
    assert!(s.imported().is_none());
    assert_ne!(
        s.mesh_revision(),
        revision,
        "the params' tablet is drawn again"
    );
    assert!((s.state().height_mm - 2.0).abs() < 0.5);
}

/// `text` gives notice `code` naming `line`, and the tablet, its link and its mesh stay.
fn refused(text: &str, code: NoticeCode, line: Option<usize>) {
    let mut s = Session::open("shape=cylinder&r=3&h=2&F=20");
    let (query, volume, revision) = (
        s.params().to_query(),
        s.state().volume_mm3,
        s.mesh_revision(),
    );
    s.open_curves(text, "bad.obj", 0);
    let n = &s.notices()[0];
    assert_eq!(n.code, code, "{}", n.message);
    if let Some(line) = line {
        assert!(
            n.message.contains(&format!("line {line}:")),
            "{}",
            n.message
        );
    }
    assert_eq!(s.params().to_query(), query);
    assert_eq!(s.state().volume_mm3, volume);
    assert_eq!(s.mesh_revision(), revision, "the mesh is not rebuilt");
    assert!(s.imported().is_none());
    eprintln!("{}", n.message);
}

#[test]
fn each_bad_file_names_its_line_and_keeps_the_tablet() {
    refused(
        "PK\u{3}\u{4} this is a zip\n",
        NoticeCode::ImportNotObj,
        Some(1),
    );
    refused(
        "<html><body>hi</body></html>\n",
        NoticeCode::ImportNotObj,
        Some(1),
    );
    refused("v 0 0 0\nv NaN 0 0\n", NoticeCode::ImportBadNumber, Some(2));
    refused(
        "v 0 0 0\nv 1 0 0\nv 0 0 1e300\n",
        NoticeCode::ImportHugeCoordinate,
        Some(3),
    );
    let three: String = ellipses(5.0, 3.0, 3.0)
        .lines()
        .take_while(|l| !l.starts_with("o curve_3"))
        .collect::<Vec<_>>()
        .join("\n");
    refused(&three, NoticeCode::ImportTooFewCurves, None);
    let open = ellipses(5.0, 3.0, 3.0).replacen(" 1\n", "\n", 1);
    let open_line = open.lines().position(|l| l.starts_with("l ")).unwrap() + 1;
    refused(&open, NoticeCode::ImportOpenCurve, Some(open_line));
    refused("v 0 0 0\nv 1 0 0\n", NoticeCode::ImportNoCurves, Some(2));
    refused(
        &"#".repeat(MAX_FILE_BYTES + 1),
        NoticeCode::ImportTooBig,
        None,
    );
    let many = "v 0 0 0\n".repeat(MAX_VERTICES + 1);
    refused(
        &many,
        NoticeCode::ImportTooManyVertices,
        Some(MAX_VERTICES + 1),
    );
    refused(
        "v 0 0 0\nv 1 0 0\nl 1 7 1\n",
        NoticeCode::ImportMalformed,
        Some(3),
    );
}
