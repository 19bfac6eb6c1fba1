//! OBJ polylines: round trip, four-curve loading, and one test per malformed-file error.

use glam::DVec3;
use tablet_crushing_lab::pde::*;

fn check_err(text: &str, line: usize, reason_part: &str) {
    let e = read_obj(text).expect_err("should fail");
    assert_eq!(e.line, line, "{e}");
    assert!(
        e.reason.contains(reason_part),
        "reason {:?} lacks {reason_part:?}",
        e.reason
    );
    assert!(e.to_string().contains(&format!("line {line}")), "{e}");
}

#[test]
fn write_then_read_is_exact() {
    let mut curves = fig3_rectangles(40).to_vec();
    curves.push(BoundaryCurve::ellipse(
        DVec3::new(0.1, 1.0 / 3.0, -2.5e-7),
        1.7,
        0.3,
        40,
    ));
    let text = write_obj(&curves);
    assert!(text.lines().any(|l| l.starts_with("l ")));
    let back = read_obj(&text).unwrap();
    assert_eq!(
        back, curves,
        "f64 coordinates survive the round trip bit for bit"
    );
    assert_eq!(write_obj(&back), text);
}

#[test]
fn four_curves_from_obj_solves() {
    let curves = fig3_rectangles(32);
    let bc = four_curves_from_obj(&write_obj(&curves)).unwrap();
    assert_eq!(bc, BoundaryConditions::FourCurves(curves));
    assert!(PdeSolution::solve(&bc, 5).is_ok());
}

#[test]
fn hand_written_file_with_comments_groups_and_an_open_polyline() {
    let text = "# a triangle and a square\n\
                o curves\n\
                v 0 0 0\nv 1 0 0\nv 0 1 0 # third\n\
                g tri\n\
                l 1 2 3 1\n\
                v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n\
                l -4 -3 -2 -1\n";
    let c = read_obj(text).unwrap();
    assert_eq!(c.len(), 2);
    assert_eq!(c[0].points.len(), 3, "repeated closing index dropped");
    assert_eq!(
        c[1].points.len(),
        4,
        "relative indices, open polyline closed implicitly"
    );
    assert_eq!(c[1].points[2], DVec3::new(1.0, 1.0, 1.0));
}

#[test]
fn bad_number() {
    check_err("v 0 0 0\nv 1 x 0\n", 2, "bad number 'x'");
    check_err("v 0 0\n", 1, "vertex needs");
    check_err("v 0 0 inf\n", 1, "bad number");
}

#[test]
fn missing_vertex_index() {
    check_err(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1\n",
        4,
        "missing vertex index",
    );
    check_err(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 /2 3\n",
        4,
        "missing vertex index",
    );
    check_err(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 two 3\n",
        4,
        "bad vertex index 'two'",
    );
}

#[test]
fn index_out_of_range() {
    check_err("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nl 1 2 7\n", 5, "out of range");
    check_err("v 0 0 0\nv 1 0 0\nv 0 1 0\nl 0 1 2\n", 4, "out of range");
    check_err("v 0 0 0\nv 1 0 0\nv 0 1 0\nl -4 1 2\n", 4, "out of range");
    // A vertex defined after its use is out of range at that line, as OBJ requires.
    check_err("v 0 0 0\nv 1 0 0\nl 1 2 3\nv 0 1 0\n", 3, "out of range");
}

#[test]
fn no_polyline() {
    check_err("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", 4, "no polyline");
    check_err("", 1, "no polyline");
}

#[test]
fn too_few_points() {
    check_err("v 0 0 0\nv 1 0 0\nl 1 2 1\n", 3, "too few points");
    check_err(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\nl 2 3\n",
        5,
        "too few points",
    );
}

#[test]
fn wrong_number_of_curves() {
    let three = write_obj(&fig3_rectangles(16)[..3]);
    let e = four_curves_from_obj(&three).unwrap_err();
    assert!(
        e.reason.contains("expected 4") && e.reason.contains("found 3"),
        "{e}"
    );
    assert_eq!(e.line, three.lines().count());
    let mut five = fig3_rectangles(16).to_vec();
    five.push(five[0].clone());
    let text = write_obj(&five);
    let e = four_curves_from_obj(&text).unwrap_err();
    assert!(e.reason.contains("found 5"));
    let fifth_l = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.starts_with("l "))
        .nth(4)
        .unwrap()
        .0;
    assert_eq!(e.line, fifth_l + 1, "names the fifth polyline's line");
    // Unequal sampling is named at the offending curve.
    let mut uneven = fig3_rectangles(16).to_vec();
    uneven[2] = BoundaryCurve::circle(DVec3::ZERO, 1.0, 12);
    let text = write_obj(&uneven);
    let e = four_curves_from_obj(&text).unwrap_err();
    let third_l = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.starts_with("l "))
        .nth(2)
        .unwrap()
        .0;
    assert_eq!(e.line, third_l + 1);
    assert!(e.reason.contains("equal sampling"));
}

#[test]
fn statements_obj_rs_would_panic_on_are_rejected_by_line() {
    // obj-rs implements free-form geometry as unimplemented!(); these must be typed errors.
    for stmt in [
        "cstype bezier",
        "deg 3",
        "curv 0 1 1 2",
        "bmat u 1 0",
        "step 1",
        "surf 0 1 0 1 1",
    ] {
        let text = format!("v 0 0 0\n{stmt}\n");
        check_err(&text, 2, "unsupported statement");
    }
    check_err("v 0 0 0\nbogus 1 2\n", 2, "unsupported statement 'bogus'");
    check_err("v 0 0 0 \\", 1, "continuation");
    check_err("v 0 0 0\ng\n", 2, "exactly one name");
}

#[test]
fn line_continuations_are_joined() {
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 \\\n 2 3\n";
    let c = read_obj(text).unwrap();
    assert_eq!(c[0].points.len(), 3);
}

/// Our reader against the independent obj-rs parser (its raw `l` elements over its f32
/// positions) on files it accepts: the same polylines over the same vertices.
#[test]
fn reader_agrees_with_obj_rs() {
    let written = write_obj(&fig3_rectangles(24));
    let hand = "# comments, groups, relative and v/vt indices, a continuation\n\
                o curves\nv 0 0 0\nv 1 0 0\nv 0 1 0 # third\nvt 0 0\nvt 1 0\nvt 0 1\n\
                g tri\nl 1/1 2/2 3/3 1/1\n\
                v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nl -4 -3 \\\n -2 -1\n\
                f 1 2 3\n";
    for text in [written.as_str(), hand] {
        let ours = read_obj(text).unwrap();
        let raw = ::obj::raw::parse_obj(text.as_bytes()).expect("obj-rs parses it");
        assert_eq!(ours.len(), raw.lines.len());
        for (curve, line) in ours.iter().zip(&raw.lines) {
            let mut idx: Vec<usize> = match line {
                ::obj::raw::object::Line::P(v) => v.clone(),
                ::obj::raw::object::Line::PT(v) => v.iter().map(|&(p, _)| p).collect(),
            };
            if idx.first() == idx.last() {
                idx.pop();
            }
            assert_eq!(curve.points.len(), idx.len());
            for (p, &i) in curve.points.iter().zip(&idx) {
                let q = raw.positions[i];
                let q = DVec3::new(q.0 as f64, q.1 as f64, q.2 as f64);
                assert!((*p - q).abs().max_element() <= 1e-6 * (1.0 + p.abs().max_element()));
            }
        }
    }
}
