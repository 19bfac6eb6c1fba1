//! wasm-bindgen-test of the wasm handle, in headless Chromium (`./build.sh test`).
#![cfg(target_arch = "wasm32")]

use tablet_crushing_lab::web::Lab;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

fn get(v: &JsValue, path: &[&str]) -> JsValue {
    path.iter().fold(v.clone(), |acc, k| {
        js_sys::Reflect::get(&acc, &JsValue::from_str(k)).unwrap_or(JsValue::UNDEFINED)
    })
}

fn num(v: &JsValue, path: &[&str]) -> f64 {
    get(v, path).as_f64().unwrap_or(f64::NAN)
}

fn canvas() -> web_sys::HtmlCanvasElement {
    let doc = web_sys::window().unwrap().document().unwrap();
    let c = doc.create_element("canvas").unwrap();
    let c: web_sys::HtmlCanvasElement = c.dyn_into().unwrap();
    c.set_width(320);
    c.set_height(240);
    doc.body().unwrap().append_child(&c).unwrap();
    c
}

/// `lab.update` as the shell calls it (www/app.js pairsOf): keys and values as text, from the page.
fn set(lab: &mut Lab, pairs: &[(&str, &str)]) -> JsValue {
    let keys = pairs.iter().map(|(k, _)| k.to_string()).collect();
    let values = pairs.iter().map(|(_, v)| v.to_string()).collect();
    lab.update(keys, values, Vec::new(), None, "page")
        .ok()
        .unwrap()
}

#[wasm_bindgen_test]
fn opens_on_the_default_state_and_draws() {
    let c = canvas();
    let mut lab = Lab::new(Some(c), "");
    assert!(lab.webgl_error().is_none(), "{:?}", lab.webgl_error());
    lab.resize(320.0, 240.0, 1.0);
    assert!(lab.render());
    let s = lab.state().ok().unwrap();
    assert_eq!(
        get(&s, &["params", "preset"]).as_string().unwrap(),
        "kostrolith-sphere"
    );
    assert_eq!(
        get(&s, &["outputs", "regime"]).as_string().unwrap(),
        "elastic-plastic"
    );
    assert_eq!(num(&s, &["outputs", "cells"]), 2000.0);
    assert!(num(&s, &["outputs", "displacement_mm"]) > 0.0);
    assert!(lab.pixels_per_mm() > 0.0);
}

#[wasm_bindgen_test]
fn without_a_canvas_the_numbers_still_work() {
    let mut lab = Lab::new(None, "F=1");
    assert!(lab.webgl_error().is_some());
    assert!(!lab.render());
    let s = lab.state().ok().unwrap();
    assert_eq!(num(&s, &["params", "F"]), 1.0);
    assert_eq!(
        get(&s, &["outputs", "regime"]).as_string().unwrap(),
        "elastic"
    );
}

#[wasm_bindgen_test]
fn update_goes_through_validation_and_reports_notices() {
    let mut lab = Lab::new(None, "");
    let s = set(&mut lab, &[("nu", "0.7"), ("F", "abc")]);
    let notices: js_sys::Array = get(&s, &["notices"]).dyn_into().unwrap();
    assert_eq!(notices.length(), 2, "one notice per bad value");
    assert_eq!(
        num(&s, &["params", "F"]),
        3.44,
        "a malformed force keeps the current one"
    );
    assert_eq!(
        num(&s, &["params", "nu"]),
        0.49,
        "nu clamped to the table's maximum"
    );
    assert!(num(&s, &["outputs", "displacement_mm"]).is_finite());
    // What the shell could not read (not an object, a value of another type): a notice each,
    // nothing changes.
    let before = lab.query();
    for (bad, problem) in [
        (vec![], Some("not_object")),
        (vec!["F".to_string()], None),
        (vec![], Some("a getter threw")),
    ] {
        let s = lab
            .update(
                Vec::new(),
                Vec::new(),
                bad,
                problem.map(String::from),
                "page",
            )
            .ok()
            .unwrap();
        assert_eq!(lab.query(), before);
        assert_eq!(js_sys::Array::from(&get(&s, &["notices"])).length(), 1);
    }
    // The guard: a locked key is the host's alone.
    let mut locked = Lab::new(None, "F=2&lock=F");
    let s = set(&mut locked, &[("F", "1")]);
    assert_eq!(num(&s, &["params", "F"]), 2.0);
    let s = locked
        .update(vec!["F".into()], vec!["1".into()], Vec::new(), None, "host")
        .ok()
        .unwrap();
    assert_eq!(num(&s, &["params", "F"]), 1.0);
}

#[wasm_bindgen_test]
fn the_query_restores_exactly_the_same_outputs() {
    let mut a = Lab::new(None, "preset=lactose-cylinder-5mm&F=123.456789&fric=0.37");
    let mut b = Lab::new(None, &a.query());
    let (sa, sb) = (a.state().ok().unwrap(), b.state().ok().unwrap());
    for k in [
        "displacement_mm",
        "height_mm",
        "volume_mm3",
        "contact_radius_mm",
    ] {
        assert_eq!(num(&sa, &["outputs", k]), num(&sb, &["outputs", k]), "{k}");
    }
    set(&mut a, &[("F", &(0.1 + 0.2_f64).to_string())]);
    let mut c = Lab::new(None, &a.query());
    assert_eq!(num(&c.state().ok().unwrap(), &["params", "F"]), 0.1 + 0.2);
}

#[wasm_bindgen_test]
fn curves_cross_as_float64_arrays() {
    let mut lab = Lab::new(None, "");
    // The key is known before the curves are computed (they are computed when first asked).
    let key_of = |lab: &mut Lab| {
        get(&lab.state().ok().unwrap(), &["curves_key"])
            .as_string()
            .unwrap()
    };
    let key_before = key_of(&mut lab);
    let c = lab.curves().ok().unwrap();
    assert_eq!(key_before, key_of(&mut lab));
    let f: js_sys::Float64Array = get(&c, &["force_n"]).dyn_into().unwrap();
    let w: js_sys::Float64Array = get(&c, &["displacement_mm"]).dyn_into().unwrap();
    assert!(f.length() > 100);
    assert_eq!(f.length(), w.length());
    assert_eq!(get(&c, &["key"]).as_string().unwrap(), key_of(&mut lab));
}

#[wasm_bindgen_test]
fn exports_and_the_unloading_branch_cross_the_boundary() {
    let mut lab = Lab::new(None, "F=0&unload=5");
    let s = lab.state().ok().unwrap();
    assert_eq!(
        get(&s, &["outputs", "branch"]).as_string().unwrap(),
        "unloading"
    );
    assert_eq!(
        num(&s, &["outputs", "displacement_mm"]),
        num(&s, &["outputs", "residual_displacement_mm"])
    );
    let stl = lab.export_stl();
    let n = u32::from_le_bytes(stl[80..84].try_into().unwrap()) as usize;
    assert_eq!(stl.len(), 84 + 50 * n);
    assert!(lab.export_obj().contains("\nf "));
    assert!(lab.export_curves_obj().contains("\nl "));
    let csv = lab.export_csv(None);
    assert!(csv.contains("# param,E,") && csv.contains("unloading_displacement_mm"));
    assert!(!get(&lab.unloading_curves(), &["force_n"]).is_undefined());
    let mut loading = Lab::new(None, "F=2");
    assert!(loading.unloading_curves().is_null());
}

#[wasm_bindgen_test]
fn a_lost_context_gets_no_gpu_work_and_the_numbers_go_on() {
    // The context is lost at once (isContextLost() is true before the page sees the
    // `webglcontextlost` event): a change in the same task must not reach three-d's GL calls,
    // which panic on a lost context's null answers.
    let c = canvas();
    let mut lab = Lab::new(Some(c.clone()), "");
    lab.resize(320.0, 240.0, 1.0);
    assert!(lab.render());
    let gl = c.get_context("webgl2").unwrap().unwrap();
    let get_extension: js_sys::Function = get(&gl, &["getExtension"]).dyn_into().unwrap();
    let ext = get_extension
        .call1(&gl, &JsValue::from_str("WEBGL_lose_context"))
        .unwrap();
    assert!(
        !ext.is_null(),
        "WEBGL_lose_context is available in Chromium"
    );
    let lose: js_sys::Function = get(&ext, &["loseContext"]).dyn_into().unwrap();
    lose.call0(&ext).unwrap();
    let s = set(&mut lab, &[("res", "20"), ("shape", "cylinder")]);
    assert_eq!(
        get(&s, &["params", "shape"]).as_string().unwrap(),
        "cylinder"
    );
    assert!(num(&s, &["outputs", "displacement_mm"]) > 0.0);
    lab.resize(200.0, 100.0, 1.0);
    lab.set_render_size(100, 50);
    assert!(!lab.render(), "no frame while the context is lost");
}

#[wasm_bindgen_test]
fn a_catalogue_puts_the_labels_into_the_language_and_leaves_the_api_canonical() {
    let texts = js_sys::Object::new();
    for (k, v) in [
        ("param.E.label", "Elastizitätsmodul E"),
        ("group.load", "Belastung"),
        ("output.regime.label", "Bereich"),
        ("output.regime.value.elastic-plastic", "elastisch-plastisch"),
        ("spoken.force", "Kraft"),
        ("chart.x", "Kraft F (N)"),
        ("output.broken.value.intact", "intakt"),
        (
            "chart.radius.caption.diametral",
            "Kontakthalbbreite über der Kraft",
        ),
    ] {
        js_sys::Reflect::set(&texts, &k.into(), &v.into()).unwrap();
    }
    let texts: JsValue = texts.into();
    let mut lab = Lab::new(None, "F=3.44&modes=2.5");
    assert_eq!(lab.set_catalogue(texts.clone()), 8);
    let schema = lab.schema().ok().unwrap();
    let params = js_sys::Array::from(&get(&schema, &["params"]));
    let e = params
        .iter()
        .find(|r| get(r, &["key"]).as_string().as_deref() == Some("E"))
        .unwrap();
    assert_eq!(
        get(&e, &["label"]).as_string().unwrap(),
        "Elastizitätsmodul E"
    );
    // Untranslated ids read in English.
    let nu = params
        .iter()
        .find(|r| get(r, &["key"]).as_string().as_deref() == Some("nu"))
        .unwrap();
    assert_eq!(get(&nu, &["label"]).as_string().unwrap(), "Poisson ratio γ");
    let s = lab.state().ok().unwrap();
    let readouts = js_sys::Array::from(&get(&s, &["readouts"]));
    let regime = readouts
        .iter()
        .find(|r| get(r, &["key"]).as_string().as_deref() == Some("regime"))
        .unwrap();
    assert_eq!(get(&regime, &["label"]).as_string().unwrap(), "Bereich");
    assert_eq!(
        get(&regime, &["text"]).as_string().unwrap(),
        "elastisch-plastisch"
    );
    assert_eq!(
        get(&regime, &["value"]).as_string().unwrap(),
        "elastic-plastic"
    );
    let spoken = js_sys::Array::from(&get(&s, &["spoken"]));
    assert_eq!(
        get(&spoken.get(0), &["phrase"]).as_string().unwrap(),
        "Kraft"
    );
    // The API's outputs and the notices' message stay canonical; code and args cross.
    assert_eq!(
        get(&s, &["outputs", "regime"]).as_string().unwrap(),
        "elastic-plastic"
    );
    let notice = js_sys::Array::from(&get(&s, &["notices"])).get(0);
    assert_eq!(
        get(&notice, &["message"]).as_string().unwrap(),
        "modes = 2.5 must be a whole number; used 3"
    );
    assert_eq!(get(&notice, &["code"]).as_string().unwrap(), "whole_number");
    assert_eq!(num(&notice, &["args", "given", "typed"]), 2.5);
    let curves = lab.curves().ok().unwrap();
    let charts = js_sys::Array::from(&get(&curves, &["charts"]));
    assert_eq!(
        get(&charts.get(0), &["x_label"]).as_string().unwrap(),
        "Kraft F (N)"
    );
    // The breaking-force test's texts too; its outputs stay canonical.
    let mut diametral = Lab::new(None, "preset=lactose-cylinder-4mm&test=diametral&F=1");
    assert_eq!(diametral.set_catalogue(texts), 8);
    let d = diametral.state().ok().unwrap();
    let broken = js_sys::Array::from(&get(&d, &["readouts"]))
        .iter()
        .find(|r| get(r, &["key"]).as_string().as_deref() == Some("broken"))
        .unwrap();
    assert_eq!(get(&broken, &["text"]).as_string().unwrap(), "intakt");
    assert_eq!(get(&d, &["outputs", "broken"]).as_bool(), Some(false));
    let dc = diametral.curves().ok().unwrap();
    let radius = js_sys::Array::from(&get(&dc, &["charts"])).get(1);
    assert_eq!(
        get(&radius, &["caption"]).as_string().unwrap(),
        "Kontakthalbbreite über der Kraft"
    );
    // The CSV in the decimal-comma style.
    let csv = lab.export_csv(Some(true));
    assert!(
        csv.contains("\n# format;\"separator=;\";decimal=,\n"),
        "{csv:.400}"
    );
    // The language is the handle's, not the page's: another handle is English until told,
    // and anything but an object of texts makes one English again.
    let english = Lab::new(None, "");
    let label_of_e = |lab: &Lab| {
        let schema = lab.schema().ok().unwrap();
        get(
            &js_sys::Array::from(&get(&schema, &["params"])).get(2),
            &["label"],
        )
        .as_string()
        .unwrap()
    };
    assert_eq!(label_of_e(&english), "Young's modulus E");
    assert_eq!(label_of_e(&lab), "Elastizitätsmodul E");
    assert_eq!(lab.set_catalogue(JsValue::NULL), 0);
    assert_eq!(label_of_e(&lab), "Young's modulus E");
}

#[wasm_bindgen_test]
fn the_batch_in_wasm_is_the_native_batch_bit_for_bit() {
    // tests/data/batch-seed1.txt was written natively (tests/batch_golden.rs).
    let recorded: Vec<f64> = include_str!("data/batch-seed1.txt")
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.parse().unwrap())
        .collect();
    let mut lab = Lab::new(
        None,
        "preset=lactose-cylinder-4mm&test=diametral&batch=50&tablet=7",
    );
    let s = lab.state().ok().unwrap();
    let tensile = js_sys::Array::from(&get(&s, &["outputs", "batch", "tensile_mpa"]));
    let got: Vec<f64> = tensile.iter().map(|v| v.as_f64().unwrap()).collect();
    assert_eq!(got, recorded);
    // Tablet 7 is the seventh, and breaks at the batch's seventh force.
    let forces = js_sys::Array::from(&get(&s, &["outputs", "batch", "forces_n"]));
    assert_eq!(
        num(&s, &["outputs", "breaking_force_n"]),
        forces.get(6).as_f64().unwrap()
    );
    assert_eq!(get(&s, &["outputs", "broken"]).as_bool(), Some(false));
    // The curves end at that force and carry it for the chart's marker.
    let c = lab.curves().ok().unwrap();
    let f_b = num(&s, &["outputs", "breaking_force_n"]);
    assert_eq!(num(&c, &["breaking_force_n"]), f_b);
    let force = js_sys::Float64Array::from(get(&c, &["force_n"])).to_vec();
    assert_eq!(force.last().copied(), Some(f_b));
    let csv = lab.export_batch_csv(None, None).unwrap();
    assert_eq!(csv.lines().filter(|l| !l.starts_with('#')).count(), 51);
    assert!(!csv.contains("# lot"));
    // The page's batch number (www/teach/lot.js) under the query; the rows the same.
    let with_lot = lab
        .export_batch_csv(None, Some("L-2026/118".into()))
        .unwrap();
    assert!(with_lot.contains("\n# lot,L-2026/118\n"), "{with_lot}");
    assert_eq!(with_lot.replace("# lot,L-2026/118\n", ""), csv);
    assert!(Lab::new(None, "").export_batch_csv(None, None).is_none());
}

/// The RGB of the canvas's centre pixel, read right after a frame (the buffer is still there).
fn centre_pixel(c: &web_sys::HtmlCanvasElement) -> [u8; 3] {
    pixel_at(c, 0, 0)
}

/// The RGB of the pixel `(dx, dy)` right of and above the canvas's centre.
fn pixel_at(c: &web_sys::HtmlCanvasElement, dx: i32, dy: i32) -> [u8; 3] {
    let gl: web_sys::WebGl2RenderingContext = c
        .get_context("webgl2")
        .unwrap()
        .unwrap()
        .dyn_into()
        .unwrap();
    let mut px = [0u8; 4];
    gl.read_pixels_with_opt_u8_array(
        (c.width() / 2) as i32 + dx,
        (c.height() / 2) as i32 + dy,
        1,
        1,
        web_sys::WebGl2RenderingContext::RGBA,
        web_sys::WebGl2RenderingContext::UNSIGNED_BYTE,
        Some(&mut px),
    )
    .unwrap();
    [px[0], px[1], px[2]]
}

#[wasm_bindgen_test]
fn a_diametral_tablet_stands_on_its_edge_and_splits_at_f_b() {
    // Looking along the tablet's axis (az = 0, el = 0): the face covers the centre of the view;
    // broken, the gap between the halves does (the background, white without data-background).
    let c = canvas();
    let mut lab = Lab::new(
        Some(c.clone()),
        "preset=lactose-cylinder-4mm&test=diametral&cut=0&az=0&el=0&F=10",
    );
    lab.resize(320.0, 240.0, 1.0);
    assert!(lab.render());
    let intact = centre_pixel(&c);
    assert_ne!(intact, [255, 255, 255], "the face is in the middle");
    // On its edge the face is a disc of radius c = 4 mm: 2 mm right and 3 mm up is on it (an
    // axial tablet, 3 mm high, ends 1.5 mm up).
    let mm = lab.pixels_per_mm();
    let off = |x: f64| (x * mm).round() as i32;
    assert_ne!(pixel_at(&c, off(2.0), off(3.0)), [255, 255, 255]);
    let s = lab.state().ok().unwrap();
    let f_b = num(&s, &["outputs", "breaking_force_n"]);
    let s = set(&mut lab, &[("F", &f_b.to_string())]);
    assert_eq!(get(&s, &["outputs", "broken"]).as_bool(), Some(true));
    assert!(lab.render());
    assert_eq!(
        centre_pixel(&c),
        [255, 255, 255],
        "the gap is in the middle"
    );
    assert_ne!(
        pixel_at(&c, off(2.0), off(3.0)),
        [255, 255, 255],
        "a half is there"
    );
    // Axial, the same view looks at the tablet's rim from the side: tablet in the middle.
    set(&mut lab, &[("test", "axial"), ("F", "10")]);
    assert!(lab.render());
    assert_ne!(centre_pixel(&c), [255, 255, 255]);
    assert_eq!(
        pixel_at(&c, off(2.0), off(3.0)),
        [255, 255, 255],
        "above an axial tablet"
    );
}
