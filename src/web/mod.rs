//! The wasm boundary: one handle, [`Lab`], with a handful of methods that each delegate in a few
//! lines. Big data (mesh, curves) stays in Rust; params cross as key/value text through the same
//! [`params::parse`] path whatever their source (URL, control, scripting API). No panic crosses
//! into JS unannounced: a hook reports it to the page before the module traps.

#[cfg(feature = "bench")]
mod bench;
mod dto;
mod renderer;
mod scene_material;

use js_sys::{Float64Array, Object, Reflect};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use crate::contact::Shape;
use crate::export;
use crate::model::{self, Curves, State};
use crate::params::{self, Notice, Params};
use crate::shape::TabletShape;
use dto::{NoticeView, OutputsView, ParamsView};
use renderer::Renderer;

fn to_js<T: serde::Serialize>(value: &T) -> JsValue {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap_or(JsValue::NULL)
}

/// `{ name: Float64Array, …, key }`: how series cross to the charts.
fn float_arrays(fields: &[(&str, &[f64])], key: &str) -> Object {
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

/// The simulation behind the page.
#[wasm_bindgen]
pub struct Lab {
    params: Params,
    notices: Vec<Notice>,
    state: State,
    /// The theory curves of the current params; `None` until first asked for, so the page's
    /// first frame does not wait for them.
    curves: Option<Curves>,
    triangles: usize,
    renderer: Option<Renderer>,
    webgl_error: Option<String>,
    css_size: (f64, f64, f64),
    /// The hysteresis branch of the current `unload`, computed when first asked for.
    unloading: Option<Curves>,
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
        let (params, mut notices) = params::parse_query(query);
        let computed = match model::compute_state(&params) {
            Ok(c) => (params, c),
            Err(e) => {
                // A combination the laws refuse: open on the defaults and say so.
                notices.push(Notice {
                    key: "query".into(),
                    message: format!("{e}; opened with the default tablet instead"),
                });
                let p = Params::default();
                let c =
                    model::compute_state(&p).expect("the default params compute (tested natively)");
                (p, c)
            }
        };
        let (params, (state, shape)) = computed;
        let mut lab = Lab {
            params,
            notices,
            triangles: 0,
            state,
            curves: None,
            renderer,
            webgl_error,
            css_size: (1.0, 1.0, 1.0),
            unloading: None,
        };
        lab.upload(&shape);
        lab
    }

    /// The parameter table the shell builds its controls from.
    #[wasm_bindgen(js_name = paramTable)]
    pub fn param_table() -> JsValue {
        to_js(&dto::param_table())
    }

    /// Why there is no 3D view, if there is none.
    #[wasm_bindgen(getter, js_name = webglError)]
    pub fn webgl_error(&self) -> Option<String> {
        self.webgl_error.clone()
    }

    /// Replaces the whole state from a URL query. Returns the state.
    #[wasm_bindgen(js_name = setQuery)]
    pub fn set_query(&mut self, query: &str) -> JsValue {
        let (params, notices) = params::parse_query(query);
        self.apply(params, notices);
        self.state_js()
    }

    /// Applies a partial update `{ key: value }` (URL keys; numbers, strings or booleans) over the
    /// current state, through the same validation as a URL. Returns the state, with the notices
    /// of this update.
    pub fn update(&mut self, partial: JsValue) -> JsValue {
        let mut pairs = Vec::new();
        let mut notices = Vec::new();
        if let Some(obj) = partial.dyn_ref::<Object>() {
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
                    notices.push(Notice {
                        key: key.clone(),
                        message: format!("{key} must be a number or a string; ignored"),
                    });
                    continue;
                };
                pairs.push((key, text));
            }
        } else {
            notices.push(Notice {
                key: "update".into(),
                message: "setParams expects an object such as { F: 2.5 }; nothing changed".into(),
            });
        }
        let (params, mut more) = params::update(&self.params, &pairs);
        notices.append(&mut more);
        self.apply(params, notices);
        self.state_js()
    }

    /// `{ params, outputs, query, notices }`.
    pub fn state(&self) -> JsValue {
        self.state_js()
    }

    /// The canonical share-link query of the current state.
    pub fn query(&self) -> String {
        self.params.to_query()
    }

    /// The theory curves as Float64Arrays, sampled at common forces.
    pub fn curves(&mut self) -> JsValue {
        let c = curves_now(&mut self.curves, &self.params, &mut self.notices);
        let out = float_arrays(
            &[
                ("force_n", &c.force_n),
                ("displacement_mm", &c.displacement_mm),
                ("contact_radius_mm", &c.contact_radius_mm),
                ("pde_contact_radius_mm", &c.pde_contact_radius_mm),
                ("height_mm", &c.height_mm),
                ("hertz_displacement_mm", &c.hertz_displacement_mm),
            ],
            &c.key,
        );
        let limit = model::validity_limit_force_n(&self.params, c);
        let _ = Reflect::set(
            &out,
            &"validity_limit_force_n".into(),
            &limit.map_or(JsValue::NULL, JsValue::from_f64),
        );
        out.into()
    }

    /// The unloading branch from `unload` = F_max (spheres, science.md §3.7) as Float64Arrays
    /// (`force_n`, `displacement_mm`, `contact_radius_mm`, `pde_contact_radius_mm`, `height_mm`,
    /// `key`), at the loading curves' forces below F_max and at F_max; `null` on the loading curve
    /// or for a cylinder (Eq. 1 retraces loading).
    #[wasm_bindgen(js_name = unloadingCurves)]
    pub fn unloading_curves(&mut self) -> JsValue {
        match self.unloading_branch() {
            Some(c) => float_arrays(
                &[
                    ("force_n", &c.force_n),
                    ("displacement_mm", &c.displacement_mm),
                    ("contact_radius_mm", &c.contact_radius_mm),
                    ("pde_contact_radius_mm", &c.pde_contact_radius_mm),
                    ("height_mm", &c.height_mm),
                ],
                &c.key,
            )
            .into(),
            None => JsValue::NULL,
        }
    }

    /// The deformed solid, whole and closed, as Wavefront OBJ (mm).
    #[wasm_bindgen(js_name = exportObj)]
    pub fn export_obj(&self) -> String {
        self.export_shape()
            .map(|s| export::mesh_to_obj(&export::export_mesh(&s, &self.params)))
            .unwrap_or_default()
    }

    /// The deformed solid, whole and closed, as binary STL (mm).
    #[wasm_bindgen(js_name = exportStl)]
    pub fn export_stl(&self) -> Vec<u8> {
        self.export_shape()
            .map(|s| export::mesh_to_stl(&export::export_mesh(&s, &self.params)))
            .unwrap_or_default()
    }

    /// The four boundary curves of the PDE solution as OBJ polylines (readable by `pde::read_obj`).
    #[wasm_bindgen(js_name = exportCurvesObj)]
    pub fn export_curves_obj(&self) -> String {
        self.export_shape()
            .map(|s| export::boundary_curves_obj(&s, model::CURVE_SAMPLES))
            .unwrap_or_default()
    }

    /// The curves and the state as CSV: parameters and outputs with units in a header.
    #[wasm_bindgen(js_name = exportCsv)]
    pub fn export_csv(&mut self) -> String {
        let unloading = self.unloading_branch().cloned();
        let curves = curves_now(&mut self.curves, &self.params, &mut self.notices);
        export::curves_to_csv(&self.params, &self.state, curves, unloading.as_ref())
    }

    /// Identifies the current curves: unchanged while only the force or the view moves.
    #[wasm_bindgen(getter, js_name = curvesKey)]
    pub fn curves_key(&self) -> String {
        self.current_curves_key()
    }

    /// Sets the canvas size: CSS pixels and the device pixel ratio (sharp on high-DPI screens).
    pub fn resize(&mut self, css_width: f64, css_height: f64, device_pixel_ratio: f64) {
        self.css_size = (css_width, css_height, device_pixel_ratio);
        if let Some(r) = &mut self.renderer {
            let px = |v: f64| (v * device_pixel_ratio).round().clamp(1.0, 8192.0) as u32;
            r.resize(px(css_width), px(css_height), device_pixel_ratio as f32);
        }
    }

    /// Draws the next frames into the lower-left `width × height` device pixels of the canvas
    /// only (clamped to the canvas; the canvas size after a resize): the shell scales that part
    /// up while changes come fast.
    #[wasm_bindgen(js_name = setRenderSize)]
    pub fn set_render_size(&mut self, width_px: u32, height_px: u32) {
        if let Some(r) = &mut self.renderer {
            r.set_render_size(width_px, height_px);
        }
    }

    /// Draws one frame. Returns false when there is no 3D view.
    pub fn render(&mut self) -> bool {
        let p = &self.params;
        match &mut self.renderer {
            Some(r) => {
                r.set_view(
                    p.view_azimuth_deg as f32,
                    p.view_elevation_deg as f32,
                    p.view_zoom as f32,
                );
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
            Some(r) => r.pixels_per_mm(self.params.view_zoom as f32) as f64 / self.css_size.2,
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
                let (w, h, dpr) = self.css_size;
                self.resize(w, h, dpr);
                if let Ok((_, shape)) = model::compute_state(&self.params) {
                    self.upload(&shape);
                }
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
    fn export_shape(&self) -> Option<crate::shape::TabletShape> {
        model::compute_state(&self.params)
            .ok()
            .map(|(_, shape)| shape)
    }

    /// The key of the current curves, computed or not.
    fn current_curves_key(&self) -> String {
        match &self.curves {
            Some(c) => c.key.clone(),
            None => Curves::key_of(&self.params),
        }
    }

    fn unloading_branch(&mut self) -> Option<&Curves> {
        if self.params.shape != Shape::Sphere || self.params.unload_from_n <= 0.0 {
            return None;
        }
        let curves = curves_now(&mut self.curves, &self.params, &mut self.notices);
        let key = format!("{}|unload={}", curves.key, self.params.unload_from_n);
        if self.unloading.as_ref().map(|c| c.key.as_str()) != Some(key.as_str()) {
            self.unloading = model::compute_unloading_curves(&self.params, curves)
                .ok()
                .flatten();
        }
        self.unloading.as_ref()
    }

    /// Computes the new params; on a refusal keeps the last good state and adds a notice.
    fn apply(&mut self, params: Params, mut notices: Vec<Notice>) {
        let curves_stale = Curves::key_of(&params) != self.current_curves_key();
        let view_only = params_differ_only_in_view(&self.params, &params);
        if view_only {
            self.params = params;
            self.notices = notices;
            return;
        }
        let result = model::compute_state(&params).and_then(|(state, shape)| {
            let curves = if curves_stale {
                Some(model::compute_curves(&params)?)
            } else {
                None
            };
            Ok((state, shape, curves))
        });
        match result {
            Ok((state, shape, curves)) => {
                self.params = params;
                self.state = state;
                self.upload(&shape);
                if let Some(c) = curves {
                    self.curves = Some(c);
                }
            }
            Err(e) => notices.push(Notice {
                key: "model".into(),
                message: format!("{e}; kept the previous state"),
            }),
        }
        self.notices = notices;
    }

    /// Meshes the shape of the current params and hands it to the renderer.
    fn upload(&mut self, shape: &TabletShape) {
        let (p, state) = (&self.params, &self.state);
        let grid = model::grid(p);
        let mesh = shape.mesh(&grid);
        self.triangles = mesh.triangle_count();
        if let Some(r) = &mut self.renderer {
            let (center_z, scene_radius) = match p.shape {
                Shape::Sphere => (0.0, p.radius_mm),
                Shape::Cylinder => (state.height_mm / 2.0, p.radius_mm.max(p.height_mm / 2.0)),
            };
            r.set_tablet(
                &mesh,
                center_z as f32,
                (state.height_mm / 2.0) as f32,
                scene_radius as f32,
            );
        }
    }

    fn state_js(&self) -> JsValue {
        #[derive(serde::Serialize)]
        struct View {
            params: ParamsView,
            outputs: OutputsView,
            query: String,
            notices: Vec<NoticeView>,
            webgl: bool,
            webgl_error: Option<String>,
        }
        to_js(&View {
            params: ParamsView::from(&self.params),
            outputs: OutputsView::new(&self.state, self.triangles),
            query: self.params.to_query(),
            notices: self.notices.iter().map(NoticeView::from).collect(),
            webgl: self.renderer.is_some(),
            webgl_error: self.webgl_error.clone(),
        })
    }
}

/// The curves of `params`, computed into `curves` if not yet there (a free function over the
/// handle's fields, so callers keep reading the other fields). The state computed, so the curves
/// do too (the same laws over 0..F_max, tested natively); should they not, the charts stay empty
/// and a notice says why, instead of a panic.
fn curves_now<'a>(
    curves: &'a mut Option<Curves>,
    params: &Params,
    notices: &mut Vec<Notice>,
) -> &'a Curves {
    curves.get_or_insert_with(|| match model::compute_curves(params) {
        Ok(c) => c,
        Err(e) => {
            notices.push(Notice {
                key: "model".into(),
                message: format!("{e}; the charts are empty"),
            });
            Curves {
                key: Curves::key_of(params),
                ..Curves::default()
            }
        }
    })
}

/// True when only the camera changed: nothing to recompute.
fn params_differ_only_in_view(a: &Params, b: &Params) -> bool {
    let strip = |p: &Params| Params {
        view_azimuth_deg: 0.0,
        view_elevation_deg: 0.0,
        view_zoom: 1.0,
        ..p.clone()
    };
    strip(a) == strip(b)
}
