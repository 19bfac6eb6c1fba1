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

/// A stack of `patches` patches of ellipses, each patch's last curve the next one's first.
fn stack(patches: usize) -> String {
    let curves: Vec<BoundaryCurve> = (0..patches)
        .flat_map(|p| {
            (0..4).map(move |k| {
                let z = (3 * p + k) as f64 * 0.5;
                BoundaryCurve::ellipse(DVec3::new(0.0, 0.0, z), 5.0, 3.0, 16)
            })
        })
        .collect();
    write_obj(&curves)
}

#[test]
fn a_file_is_bounded_before_any_solve_or_mesh_by_its_curves_points_and_mesh() {
    use tablet_crushing_lab::import::{MAX_CURVES, MAX_CURVE_POINTS, MAX_MESH_NODES};
    // 5 MB of short polylines over 32 vertices made 49 453 patches (issue 31): refused at the
    // first curve past the cap, in well under a second.
    let mut text: String = (0..32).map(|i| format!("v {i} {} 0\n", i % 3)).collect();
    let line = "l 1 2 3 1\n";
    while text.len() + line.len() < MAX_FILE_BYTES {
        text.push_str(line);
    }
    let t0 = std::time::Instant::now();
    refused(
        &text,
        NoticeCode::ImportTooManyCurves,
        Some(32 + MAX_CURVES + 1),
    );
    assert!(t0.elapsed().as_secs_f64() < 2.0, "{:?}", t0.elapsed());
    // A curve of too many points, and points reused past the total.
    let long = format!(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nl {} 1\n",
        "1 2 3 ".repeat(MAX_CURVE_POINTS / 3 + 1)
    );
    refused(&long, NoticeCode::ImportTooManyPoints, Some(4));
    let reused = "v 0 0 0\nv 1 0 0\nv 0 1 0\n".to_string()
        + &format!("l {} 1\n", "1 2 3 ".repeat(MAX_CURVE_POINTS / 3 - 1)).repeat(MAX_CURVES);
    refused(&reused, NoticeCode::ImportTooManyPoints, None);
    // The mesh: 32 patches are refused at res 64, open at res 10, and a change to res 64 is
    // refused then.
    let big = stack(32);
    let mut fine = Session::open("shape=cylinder&r=3&h=2&res=64");
    fine.open_curves(&big, "stack.obj", big.len());
    assert!(fine.imported().is_none());
    assert_eq!(fine.notices()[0].code, NoticeCode::ImportMeshTooBig);
    let mut s = Session::open("shape=cylinder&r=3&h=2&res=10");
    s.open_curves(&big, "stack.obj", big.len());
    assert!(s.imported().is_some(), "{:?}", s.notices());
    s.update(&[("res".into(), "64".into())], Vec::new());
    assert_eq!(s.params().resolution, 10);
    assert_eq!(
        s.notices()[0].code,
        NoticeCode::ImportMeshTooBig,
        "{:?}",
        s.notices()
    );
    assert!(s.notices()[0].message.contains(&MAX_MESH_NODES.to_string()));
}

#[test]
fn curves_that_bound_nothing_are_said_not_opened_as_a_0_mm3_shape() {
    let point = "v 1 1 1\nv 1 1 1\nv 1 1 1\n".to_string() + &"l 1 2 3 1\n".repeat(4);
    refused(&point, NoticeCode::ImportDegenerate, Some(4));
    let line = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\n".to_string() + &"l 1 2 3 4 1\n".repeat(4);
    refused(&line, NoticeCode::ImportDegenerate, Some(5));
    // Four copies of one curve enclose nothing.
    let one = BoundaryCurve::ellipse(DVec3::ZERO, 5.0, 3.0, 32);
    let same = write_obj(&[one.clone(), one.clone(), one.clone(), one]);
    refused(&same, NoticeCode::ImportNoVolume, None);
}

#[test]
fn a_shape_from_a_file_solves_again_with_new_modes_and_exports_its_own_csv() {
    // Curves of three lobes, r = 4 + 0.8 cos 3v: more than one Fourier mode.
    let lobes = |z: f64| BoundaryCurve {
        points: (0..48)
            .map(|i| {
                let v = std::f64::consts::TAU * i as f64 / 48.0;
                let r = 4.0 + 0.8 * (3.0 * v).cos();
                DVec3::new(r * v.cos(), r * v.sin(), z)
            })
            .collect(),
    };
    let obj = write_obj(&[lobes(0.0), lobes(1.0), lobes(2.0), lobes(3.0)]);
    let mut s = Session::open("shape=cylinder&r=3&h=2&modes=1");
    s.open_curves(&obj, "lobes.obj", obj.len());
    assert!(s.imported().is_some(), "{:?}", s.notices());
    let one = s.state().coefficients.clone();
    let volume = s.state().volume_mm3;
    s.update(&[("modes".into(), "6".into())], Vec::new());
    assert_eq!(s.imported().unwrap().modes, 6);
    assert_ne!(
        s.state().coefficients,
        one,
        "modes re-solve the file's shape"
    );
    assert!(
        (s.state().volume_mm3 - volume).abs() > 1e-9,
        "and its volume"
    );
    let csv = s.export_csv();
    assert!(csv.contains("# file,lobes.obj"), "{csv}");
    assert!(csv.contains("# output,volume,"), "{csv}");
    assert!(
        !csv.contains("force_N") && !csv.contains("# query"),
        "not the last tablet's: {csv}"
    );
}
