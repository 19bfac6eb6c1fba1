//! The wasm boundary: one handle, [`Lab`], with a handful of methods that each delegate in a few
//! lines; the state machine behind it is [`Session`], natively tested. Big data (mesh, curves)
//! stays in Rust; params cross as key/value text through the same
//! [`crate::params::parse`] path whatever their source (URL, control, scripting API). No panic crosses
//! into JS unannounced: a hook reports it to the page before the module traps.

#[cfg(feature = "bench")]
mod bench;
mod renderer;
mod scene_material;

use js_sys::{Float64Array, Object, Reflect};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use crate::i18n::Catalogue;
use crate::params::Notice;
use crate::session::Session;
use crate::text::{Arg, NoticeCode};
use crate::views::applies::{Applies, AppliesSince};
use crate::views::{CurvesView, NoticeView, StateView, UnloadingView};
use renderer::Renderer;

/// A value as JS sees it; a failure is an exception in JS, never a silent `null`.
fn to_js<T: serde::Serialize>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&format!("the state could not be passed to the page: {e}")))
}

/// `{ name: Float64Array, …, key }`: how series cross to the charts.
fn float_arrays(fields: &[(&'static str, &[f64])], key: &str) -> Object {
    let out = Object::new();
    for &(name, values) in fields {
        let _ = Reflect::set(&out, &name.into(), &Float64Array::from(values).into());
    }
    let _ = Reflect::set(&out, &"key".into(), &key.into());
    out
}

/// Reports a panic to the page (`window.__tabletSimPanic`) before the module traps. Installed
/// once, however many handles are made.
fn install_panic_hook() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            let message = info.to_string();
            web_sys::console::error_1(&JsValue::from_str(&message));
            if let Some(w) = web_sys::window() {
                if let Ok(f) = Reflect::get(&w, &"__tabletSimPanic".into()) {
                    if let Some(f) = f.dyn_ref::<js_sys::Function>() {
                        let _ = f.call1(&JsValue::NULL, &JsValue::from_str(&message));
                    }
                }
            }
        }));
    });
}

/// Checks an exercise file (issue 21, [`crate::exercise`]): `{ errors, points, max_points }`,
/// each error naming its field (none: the file is good, and the player reads its texts from the
/// JSON itself), the points of each task (1 where the file gives none) and their sum. No panic
/// crosses.
#[cfg(feature = "exercise")]
#[wasm_bindgen(js_name = checkExercise)]
pub fn check_exercise(text: &str) -> Result<JsValue, JsError> {
    #[derive(serde::Serialize)]
    struct Checked {
        errors: Vec<String>,
        points: Vec<f64>,
        max_points: f64,
    }
    let checked = match crate::exercise::parse(text) {
        Ok(x) => Checked {
            errors: Vec::new(),
            points: x.tasks.iter().map(|t| t.points).collect(),
            max_points: x.max_points(),
        },
        Err(errors) => Checked {
            errors,
            points: Vec::new(),
            max_points: 0.0,
        },
    };
    to_js(&checked)
}

/// Whether task `index` of the exercise file `text` is right ([`crate::exercise::Task::right`]):
/// `response` the typed number or the chosen option's index, `value` the lab's value of the
/// task's output or parameter. `false` for a file that does not read or an index past its tasks.
#[cfg(feature = "exercise")]
#[wasm_bindgen(js_name = gradeTask)]
pub fn grade_task(text: &str, index: usize, response: f64, value: f64) -> bool {
    crate::exercise::parse(text)
        .ok()
        .and_then(|x| x.tasks.get(index).map(|t| t.right(response, value)))
        .unwrap_or(false)
}

/// The player's own sentences in English, `[[id, text], …]` ([`crate::exercise::texts`]): the
/// fallback of its catalogue (www/i18n/exercise/<lang>.json).
#[cfg(feature = "exercise")]
#[wasm_bindgen(js_name = exerciseTexts)]
pub fn exercise_texts() -> Result<JsValue, JsError> {
    to_js(&crate::exercise::texts::PLAYER_TEXTS)
}

/// Whether `score` points pass the exercise file `text` (its `pass` share of the points).
#[cfg(feature = "exercise")]
#[wasm_bindgen(js_name = exercisePassed)]
pub fn exercise_passed(text: &str, score: f64) -> bool {
    crate::exercise::parse(text).is_ok_and(|x| x.passed(score))
}

/// The simulation behind the page: a [`Session`] and, where WebGL2 works, its renderer.
#[wasm_bindgen]
pub struct Lab {
    session: Session,
    renderer: Option<Renderer>,
    /// The session's mesh revision the renderer has; a lost context forces a new upload.
    uploaded_revision: u64,
    webgl_error: Option<String>,
    css_size: (f64, f64, f64),
    /// The page's language (`setCatalogue`): the views borrow their texts from it for the length
    /// of one call. English until set.
    catalogue: Catalogue,
    /// The `ui` and the params of the state last given to the page ([`Lab::state`],
    /// [`Lab::update`]): a change sends what differs from them.
    sent_ui: Option<Applies>,
    sent_params: Option<crate::params::Params>,
}

#[wasm_bindgen]
impl Lab {
    /// Opens the simulation on a URL query. Without a canvas, or without WebGL2, the readouts and
    /// charts still work and [`Lab::webgl_error`] says why there is no 3D view.
    #[wasm_bindgen(constructor)]
    pub fn new(canvas: Option<HtmlCanvasElement>, query: &str) -> Lab {
        install_panic_hook();
        let (renderer, webgl_error) = match canvas.as_ref().map(Renderer::new) {
            Some(Ok(r)) => (Some(r), None),
            Some(Err(e)) => (None, Some(e)),
            None => (None, Some("no canvas".to_string())),
        };
        let mut lab = Lab {
            session: Session::open(query),
            renderer,
            uploaded_revision: 0,
            webgl_error,
            css_size: (1.0, 1.0, 1.0),
            catalogue: Catalogue::empty(),
            sent_ui: None,
            sent_params: None,
        };
        lab.upload();
        lab
    }

    /// Sets this handle's language: `catalogue` is `{ id: text }` (www/i18n/*.json); the labels
    /// of the schema, readouts, warnings, spoken parts and charts it gives from now on follow it.
    /// Anything but an object of strings is English. Returns how many texts it holds.
    #[wasm_bindgen(js_name = setCatalogue)]
    pub fn set_catalogue(&mut self, catalogue: JsValue) -> usize {
        let pairs: Vec<(String, String)> = match catalogue.dyn_ref::<Object>() {
            Some(obj) => Object::entries(obj)
                .iter()
                .filter_map(|e| {
                    let e: js_sys::Array = e.unchecked_into();
                    Some((e.get(0).as_string()?, e.get(1).as_string()?))
                })
                .collect(),
            None => Vec::new(),
        };
        self.catalogue = Catalogue::new(pairs);
        self.catalogue.len()
    }

    /// The tables the shell builds its controls and readouts from: parameter rows, groups,
    /// shell keys, output rows, in this handle's language.
    pub fn schema(&self) -> Result<JsValue, JsError> {
        to_js(&crate::views::schema(&self.catalogue))
    }

    /// What the opening link hides (`hide=`): `{ outputs, params, notices }`, the outputs by API
    /// key, the parameters by URL key, the notices of the names neither table knows. Fixed for
    /// the handle's life (Reset keeps it).
    pub fn hidden(&self) -> Result<JsValue, JsError> {
        #[derive(serde::Serialize)]
        struct HiddenView<'a> {
            // Both lists of one type: one serializer in the wasm.
            outputs: Vec<&'a str>,
            params: &'a [&'static str],
            notices: Vec<NoticeView>,
        }
        let hide = self.session.hide();
        to_js(&HiddenView {
            outputs: hide.outputs.iter().map(String::as_str).collect(),
            params: &hide.params,
            notices: hide.notices().iter().map(NoticeView::from).collect(),
        })
    }

    /// Why there is no 3D view, if there is none.
    #[wasm_bindgen(getter, js_name = webglError)]
    pub fn webgl_error(&self) -> Option<String> {
        self.webgl_error.clone()
    }

    /// Replaces the whole state from a URL query. Returns what changed, as [`Lab::update`].
    #[wasm_bindgen(js_name = setQuery)]
    pub fn set_query(&mut self, query: &str) -> Result<JsValue, JsError> {
        self.session.set_query(query);
        self.changed()
    }

    /// Applies a partial update `{ key: value }` (URL keys; numbers, strings or booleans) over the
    /// current state, through the same validation as a URL. Returns the state, with the notices
    /// of this update, but of `ui` and `params` only the fields that differ from the last state
    /// this handle gave: the page merges them into the state it has.
    /// The mesh goes to the GPU with the next frame ([`Lab::render`]), once however many
    /// updates came before it.
    pub fn update(&mut self, partial: JsValue) -> Result<JsValue, JsError> {
        let (pairs, notices) = pairs_of(&partial);
        self.session.update(&pairs, notices);
        self.changed()
    }

    /// `{ params, outputs, readouts, spoken, query, notices, curves_key, unloading_key, webgl,
    /// webgl_error, ui }`: the whole state (later updates give what changed since).
    pub fn state(&mut self) -> Result<JsValue, JsError> {
        self.sent_ui = None;
        self.sent_params = None;
        self.changed()
    }
}

impl Lab {
    /// The state, of its `ui` the fields that changed since the last one given.
    fn changed(&mut self) -> Result<JsValue, JsError> {
        let mut view = self.session.view(&self.catalogue);
        view.webgl = self.renderer.is_some();
        view.webgl_error = self.webgl_error.clone();
        view.ui.sent = self.sent_ui.as_ref();
        view.params.1 = self.sent_params.as_ref();
        let js = to_js(&view);
        let StateView {
            ui: AppliesSince { now, .. },
            ..
        } = view;
        // A state the page did not get: the next one gives all of `ui` and the params again.
        self.sent_params = js.is_ok().then(|| self.session.params().clone());
        self.sent_ui = js.is_ok().then_some(now);
        js
    }
}

#[wasm_bindgen]
impl Lab {
    /// The canonical share-link query of the current state.
    pub fn query(&self) -> String {
        self.session.params().to_query()
    }

    /// The theory curves as Float64Arrays, sampled at common forces, with the charts that draw
    /// them (`charts`), the force above which the laws are flagged and, if the curves could not
    /// be computed, the `notice` that says why.
    pub fn curves(&mut self) -> Result<JsValue, JsError> {
        // Computed first: a failure to compute them sets the notice.
        self.session.curves();
        let notice = self.session.curves_notice().map(|n| n.message.clone());
        let (params, curves, hide) = self.session.curves_with_hide();
        let view = CurvesView::new(params, curves, notice, &self.catalogue).hiding(hide);
        // The columns first, as typed arrays, then the view's other fields.
        let out = float_arrays(&view.columns, view.key);
        Object::assign(&out, &to_js(&view)?.unchecked_into());
        Ok(out.into())
    }

    /// The unloading branch from `unload` = F_max (spheres, science.md §3.7) as Float64Arrays
    /// (`force_n`, `displacement_mm`, `contact_radius_mm`, `pde_contact_radius_mm`, `height_mm`,
    /// `key`), at the loading curves' forces below F_max and at F_max; `null` on the loading curve
    /// or for a cylinder (Eq. 1 retraces loading).
    #[wasm_bindgen(js_name = unloadingCurves)]
    pub fn unloading_curves(&mut self) -> JsValue {
        match self.session.unloading_with_hide() {
            (Some(curves), hide) => {
                let view = UnloadingView::new(curves, hide);
                float_arrays(&view.columns, view.key).into()
            }
            (None, _) => JsValue::NULL,
        }
    }

    /// The deformed solid, whole and closed, as Wavefront OBJ (mm).
    #[wasm_bindgen(js_name = exportObj)]
    pub fn export_obj(&self) -> String {
        self.session.export_obj()
    }

    /// The deformed solid, whole and closed, as binary STL (mm).
    #[wasm_bindgen(js_name = exportStl)]
    pub fn export_stl(&self) -> Vec<u8> {
        self.session.export_stl()
    }

    /// The four boundary curves of the PDE solution as OBJ polylines (readable by `pde::read_obj`).
    #[wasm_bindgen(js_name = exportCurvesObj)]
    pub fn export_curves_obj(&self) -> String {
        self.session.export_curves_obj()
    }

    /// Opens boundary curves: `text`, the content of a file named `file` (issue 22 §4). A round
    /// tablet's set its params; any other shape is shown as a shape only; a bad file changes
    /// nothing. The notices say which. Returns the state.
    /// `size_bytes`: the file's size, which the shell checks against [`max_curves_file_bytes`]
    /// before it reads (a larger file arrives as "" and is refused by its size).
    #[wasm_bindgen(js_name = openCurves)]
    pub fn open_curves(
        &mut self,
        text: &str,
        file: &str,
        size_bytes: f64,
    ) -> Result<JsValue, JsError> {
        let declared = if size_bytes.is_finite() && size_bytes > 0.0 {
            size_bytes.min(usize::MAX as f64) as usize
        } else {
            0
        };
        self.session.open_curves(text, file, declared);
        self.upload();
        self.state()
    }

    /// The curves and the state as CSV: parameters and outputs with units in a header.
    #[wasm_bindgen(js_name = exportCsv)]
    pub fn export_csv(&mut self, decimal_comma: Option<bool>) -> String {
        let style = crate::export::CsvStyle::for_decimal_comma(decimal_comma.unwrap_or(false));
        self.session.export_csv_styled(style)
    }

    /// The batch of the breaking-force test as CSV (one row per tablet, the summary in the
    /// header); `null` without a batch. `decimal_comma`: as [`Lab::export_csv`].
    #[wasm_bindgen(js_name = exportBatchCsv)]
    pub fn export_batch_csv(&self, decimal_comma: Option<bool>) -> Option<String> {
        let style = crate::export::CsvStyle::for_decimal_comma(decimal_comma.unwrap_or(false));
        self.session.export_batch_csv_styled(style)
    }

    /// A kept batch (the text of the link's `keep=`, or a state's query to keep it; issue 23):
    /// `{ query, material, seed, batch, notices }`, recomputed from its parameters, in this
    /// handle's language; `batch` is `null` and `notices` says why when the text holds none.
    /// A custom material is named by its E: `?` where the link hides a parameter (`hide=`).
    pub fn kept(&self, text: &str) -> Result<JsValue, JsError> {
        let mut view = crate::views::KeptView::new(text, &self.catalogue);
        if let Some(material) = view
            .material
            .as_mut()
            .filter(|_| !self.session.hide().params.is_empty())
        {
            material.args = crate::views::Hide::mask_args(&material.args);
        }
        to_js(&view)
    }

    /// A kept batch (the text of `keep=`) as CSV, as [`Lab::export_batch_csv`]; `null` when the
    /// text holds no batch.
    #[wasm_bindgen(js_name = exportKeptBatchCsv)]
    pub fn export_kept_batch_csv(&self, text: &str, decimal_comma: Option<bool>) -> Option<String> {
        let style = crate::export::CsvStyle::for_decimal_comma(decimal_comma.unwrap_or(false));
        crate::export::kept_batch_to_csv(text, style, self.session.hide())
    }

    /// Sets the canvas size: CSS pixels and the device pixel ratio (sharp on high-DPI screens).
    pub fn resize(&mut self, css_width: f64, css_height: f64, device_pixel_ratio: f64) {
        self.css_size = (css_width, css_height, device_pixel_ratio);
        if let Some(r) = self.live_renderer() {
            let px = |v: f64| (v * device_pixel_ratio).round().clamp(1.0, 8192.0) as u32;
            r.resize(px(css_width), px(css_height), device_pixel_ratio as f32);
        }
    }

    /// Draws the next frames into the lower-left `width × height` device pixels of the canvas
    /// only (clamped to the canvas; the canvas size after a resize): the shell scales that part
    /// up while changes come fast.
    #[wasm_bindgen(js_name = setRenderSize)]
    pub fn set_render_size(&mut self, width_px: u32, height_px: u32) {
        if let Some(r) = self.live_renderer() {
            r.set_render_size(width_px, height_px);
        }
    }

    /// Draws one frame. Returns false when there is no 3D view (none, or its context is lost).
    pub fn render(&mut self) -> bool {
        self.upload();
        let p = self.session.params();
        let view = (
            p.view_azimuth_deg as f32,
            p.view_elevation_deg as f32,
            p.view_zoom as f32,
        );
        match self.live_renderer() {
            Some(r) => {
                r.set_view(view.0, view.1, view.2);
                r.render();
                true
            }
            None => false,
        }
    }

    /// CSS pixels per mm at the tablet's centre (the scale bar); 0 without a 3D view.
    #[wasm_bindgen(js_name = pixelsPerMm)]
    pub fn pixels_per_mm(&self) -> f64 {
        match &self.renderer {
            Some(r) => {
                r.pixels_per_mm(self.session.params().view_zoom as f32) as f64 / self.css_size.2
            }
            None => 0.0,
        }
    }

    /// Re-creates the GPU side after a lost WebGL context came back.
    #[wasm_bindgen(js_name = restoreContext)]
    pub fn restore_context(&mut self, canvas: &HtmlCanvasElement) -> bool {
        match Renderer::new(canvas) {
            Ok(r) => {
                self.renderer = Some(r);
                self.webgl_error = None;
                self.uploaded_revision = 0;
                let (w, h, dpr) = self.css_size;
                self.resize(w, h, dpr);
                self.upload();
                true
            }
            Err(e) => {
                self.webgl_error = Some(e);
                false
            }
        }
    }
}

impl Lab {
    /// The renderer, unless its context is lost: a lost context answers every GL call with
    /// null, which three-d does not expect (it panics). No GPU work until it is restored.
    fn live_renderer(&mut self) -> Option<&mut Renderer> {
        self.renderer.as_mut().filter(|r| !r.is_context_lost())
    }

    /// Hands the session's mesh to the renderer if it has not got it yet.
    fn upload(&mut self) {
        let revision = self.session.mesh_revision();
        if revision == self.uploaded_revision {
            return;
        }
        let scene = self.session.scene();
        let Some(r) = self.renderer.as_mut().filter(|r| !r.is_context_lost()) else {
            return;
        };
        r.set_tablet(self.session.mesh(), &scene);
        self.uploaded_revision = revision;
    }
}

/// The largest boundary-curve file the page opens (bytes): the shell reads no larger one.
#[wasm_bindgen(js_name = maxCurvesFileBytes)]
pub fn max_curves_file_bytes() -> usize {
    crate::import::MAX_FILE_BYTES
}

/// `{ … }` or `Object.create(null)`, from this realm or another (a course page's frame).
fn is_plain(obj: &Object) -> bool {
    let proto = Object::get_prototype_of(obj);
    proto.is_null() || Object::get_prototype_of(&proto).is_null()
}

/// A JS object `{ key: value }` as key/value text for [`params::update`]; values of another
/// type, or anything but an object, give a notice instead.
fn pairs_of(partial: &JsValue) -> (Vec<(String, String)>, Vec<Notice>) {
    let mut pairs = Vec::new();
    let mut notices = Vec::new();
    // A plain object only (its prototype is some realm's Object.prototype, or null): a Map, an
    // array or a function has no entries of its own, or the wrong ones, and changed nothing
    // silently (found by tests/e2e/fuzz.test.mjs, seed 1).
    // (Not `dyn_ref::<Object>`: `instanceof Object` is false for another realm's objects and for
    // `Object.create(null)`.)
    let Some(obj) = Some(partial)
        .filter(|v| v.is_object())
        .map(|v| v.unchecked_ref::<Object>())
        .filter(|o| is_plain(o))
    else {
        notices.push(Notice::new(
            "update",
            NoticeCode::UpdateNotObject,
            Vec::new(),
        ));
        return (pairs, notices);
    };
    for entry in Object::entries(obj).iter() {
        let entry: js_sys::Array = entry.unchecked_into();
        let key = entry.get(0).as_string().unwrap_or_default();
        let value = entry.get(1);
        let text = if let Some(s) = value.as_string() {
            s
        } else if let Some(n) = value.as_f64() {
            n.to_string()
        } else if let Some(b) = value.as_bool() {
            if b { "1" } else { "0" }.to_string()
        } else {
            notices.push(Notice::new(
                key.clone(),
                NoticeCode::ValueType,
                vec![("key", Arg::text(key.clone()))],
            ));
            continue;
        };
        pairs.push((key, text));
    }
    (pairs, notices)
}
