//! The page's handle, [`Lab`]: a [`Session`] and, where WebGL2 works, its renderer. Not in the
//! exercise player's build (`--features exercise`): the player grades and formats, it draws
//! nothing, so its module carries neither the session nor three-d.

use js_sys::{Float64Array, Object, Reflect};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use super::renderer::Renderer;
use super::to_js;
use crate::i18n::Catalogue;
use crate::params::Notice;
use crate::session::Session;
use crate::session::Source;
use crate::text::{Arg, NoticeCode};
use crate::views::applies::{Applies, AppliesSince};
use crate::views::lock::GuardView;
use crate::views::state::{OutputsView, ParamsView};
use crate::views::{CurvesView, NoticeView, StateView, UnloadingView, NOTHING_HIDDEN};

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

    /// Why there is no 3D view, if there is none.
    #[wasm_bindgen(getter, js_name = webglError)]
    pub fn webgl_error(&self) -> Option<String> {
        self.webgl_error.clone()
    }

    /// Back to the state the page opened on (Reset), the locked keys at the values they hold.
    /// Returns what changed, as [`Lab::update`].
    pub fn reset(&mut self) -> Result<JsValue, JsError> {
        self.session.reset();
        self.changed()
    }

    /// Applies a partial update over the current state, through the same validation as a URL:
    /// `keys[i]` set to `values[i]` (URL keys, values as text), by `source` (`page`, `crush` or
    /// `host`: the guard of `lock=` lets only the host change a locked key). `bad_types`: the keys
    /// whose values were neither a number, a string nor a boolean; `problem`: `not_object` when
    /// the page's argument was no plain object, or why it could not be read. The shell reads the
    /// argument into these lists before the call, so no script of the page's runs while the
    /// session is borrowed (a getter that throws would leave it borrowed for good).
    /// Returns the state, with the notices of this update, but of `ui` and `params` only the
    /// fields that differ from the last state this handle gave: the page merges them into the
    /// state it has. The mesh goes to the GPU with the next frame ([`Lab::render`]), once however
    /// many updates came before it.
    pub fn update(
        &mut self,
        keys: Vec<String>,
        values: Vec<String>,
        bad_types: Vec<String>,
        problem: Option<String>,
        source: &str,
    ) -> Result<JsValue, JsError> {
        let mut notices: Vec<Notice> = bad_types
            .into_iter()
            .map(|key| {
                let args = vec![("key", Arg::text(key.clone()))];
                Notice::new(key, NoticeCode::ValueType, args)
            })
            .collect();
        match problem.as_deref() {
            None => {}
            Some("not_object") => {
                notices.push(Notice::new("update", NoticeCode::UpdateNotObject, vec![]))
            }
            Some(error) => notices.push(Notice::new(
                "update",
                NoticeCode::UpdateUnreadable,
                vec![("error", Arg::text(error))],
            )),
        }
        let pairs: Vec<(String, String)> = keys.into_iter().zip(values).collect();
        self.session
            .update_from(Source::from_id(source), &pairs, notices);
        self.changed()
    }

    /// The locked keys back at their values (the end of a played crush of a locked force).
    #[wasm_bindgen(js_name = restoreLocked)]
    pub fn restore_locked(&mut self) -> Result<JsValue, JsError> {
        self.session.restore_locked();
        self.changed()
    }

    /// A played crush at `position` of `steps` to `max_force_n` (a locked force: the author's
    /// maximum, whatever is given), as [`Session::crush`]; returns the state, or `null` when
    /// there is no crush to play.
    pub fn crush(
        &mut self,
        position: f64,
        steps: f64,
        max_force_n: f64,
    ) -> Result<JsValue, JsError> {
        if !self.session.crush(position, steps, max_force_n) {
            return Ok(JsValue::NULL);
        }
        self.changed()
    }

    /// Play's maximum force as typed (`text`: a canonical number, or with a decimal comma),
    /// validated as a parameter's field is: `{ value, notice }`, the force to use and the notice
    /// of a value not used as typed (`null` for none). `default`: the state's
    /// (`ui.play.default_max_force_n`).
    #[wasm_bindgen(js_name = playMax)]
    pub fn play_max(&self, text: &str, default: f64) -> Result<JsValue, JsError> {
        #[derive(serde::Serialize)]
        struct PlayMax {
            value: f64,
            notice: Option<NoticeView>,
        }
        let (value, notice) = self.session.play_max(text, default);
        let mut notice = notice.as_ref().map(NoticeView::from);
        if let Some(n) = notice
            .as_mut()
            .filter(|_| self.session.hide().output("force_n"))
        {
            n.args = crate::views::Hide::mask_args(&n.args);
        }
        to_js(&PlayMax { value, notice })
    }

    /// Tablet `tablet` of a batch of `batch` at fraction `t` of its ramp to its breaking force,
    /// as [`Session::test_tablet`]; returns the state, or `null` where it has no breaking force.
    #[wasm_bindgen(js_name = testTablet)]
    pub fn test_tablet(&mut self, batch: u32, tablet: u32, t: f64) -> Result<JsValue, JsError> {
        if !self.session.test_tablet(batch as usize, tablet as usize, t) {
            return Ok(JsValue::NULL);
        }
        self.changed()
    }

    /// The explanation's current values (`[{ x, text }]`, [`crate::views::explain`]): the page
    /// asks while the explanation is open.
    #[wasm_bindgen(js_name = explainValues)]
    pub fn explain_values(&self) -> Result<JsValue, JsError> {
        let s = &self.session;
        to_js(&crate::views::explain::explain_values(
            s.state(),
            &self.catalogue,
            s.hide(),
        ))
    }

    /// What the link's `lock=` and `hide=` keep the page from doing ([`GuardView`]).
    pub fn guard(&self) -> Result<JsValue, JsError> {
        let s = &self.session;
        to_js(&GuardView::new(s.lock(), s.hide(), &self.catalogue))
    }

    /// The values of the state, hidden ones included: `{ params, outputs }`, for the host page
    /// (the message API) only, which grades with them; the page's own state has them `null`.
    pub fn values(&self) -> Result<JsValue, JsError> {
        #[derive(serde::Serialize)]
        struct Values<'a> {
            params: ParamsView<'a>,
            outputs: OutputsView<'a>,
        }
        let s = &self.session;
        to_js(&Values {
            params: ParamsView(s.params(), None, &NOTHING_HIDDEN),
            outputs: OutputsView(s.state(), &self.catalogue, &NOTHING_HIDDEN),
        })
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
    /// The canonical share-link query of the current state, without what the link hides.
    pub fn query(&self) -> String {
        self.session
            .hide()
            .strip_query(&self.session.params().to_query())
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
        let out = float_arrays(&view.columns, &view.key);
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
                float_arrays(&view.columns, &view.key).into()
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

    /// The file name stem of an export ([`crate::export::file_stem`]): `kind` `batch` (the
    /// state's batch), `kept` (the kept batch of `keep`, the text of `keep=`), or the state's.
    #[wasm_bindgen(js_name = fileStem)]
    pub fn file_stem(&self, kind: &str, keep: Option<String>) -> String {
        let hide = self.session.hide();
        match kind {
            "kept" => match crate::params::parse_keep(keep.as_deref().unwrap_or("")) {
                Ok(p) => format!("{}-kept", crate::export::file_stem(&p, hide, "batch")),
                Err(_) => "tablet-kept-batch".to_string(),
            },
            _ => crate::export::file_stem(self.session.params(), hide, kind),
        }
    }

    /// The batch of the breaking-force test as CSV (one row per tablet, the summary in the
    /// header); `null` without a batch. `decimal_comma`: as [`Lab::export_csv`]; `lot`: the
    /// batch number as the page keeps it (www/teach/lot.js), none when absent or empty.
    #[wasm_bindgen(js_name = exportBatchCsv)]
    pub fn export_batch_csv(
        &self,
        decimal_comma: Option<bool>,
        lot: Option<String>,
    ) -> Option<String> {
        let style = crate::export::CsvStyle::for_decimal_comma(decimal_comma.unwrap_or(false));
        self.session
            .export_batch_csv_of_lot(style, lot.as_deref().unwrap_or(""))
    }

    /// A kept batch (the text of the link's `keep=`, or a state's query to keep it; issue 23):
    /// `{ query, material, seed, batch, notices }`, recomputed from its parameters, in this
    /// handle's language; `batch` is `null` and `notices` says why when the text holds none.
    /// A custom material is named by its E: `?` where the link hides a parameter (`hide=`).
    pub fn kept(&self, text: &str) -> Result<JsValue, JsError> {
        to_js(&crate::views::KeptView::new(
            text,
            &self.catalogue,
            self.session.hide(),
        ))
    }

    /// The current batch kept (Keep this batch), as [`Lab::kept`] of its parameters: the
    /// session's own, hidden ones included, which the page does not have.
    #[wasm_bindgen(js_name = keepCurrent)]
    pub fn keep_current(&self) -> Result<JsValue, JsError> {
        self.kept(&crate::params::kept_query(self.session.params()))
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
