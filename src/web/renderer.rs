//! three-d draws the PDE solid between two platens. A renderer only: it owns the GPU objects and
//! the camera, never params. The context is created on our own canvas
//! (`three_d::Context::from_gl_context`), with three-d's `window` feature off.

use three_d::{
    degrees, vec2, vec3, Camera, ClearState, Context, CpuMesh, Gm, Indices, Mat4, Mesh, Positions,
    RenderTarget, ScissorBox, Srgba, TriangleBuffer, Vec3, Viewport,
};
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{HtmlCanvasElement, WebGl2RenderingContext};

use super::scene_material::{SceneMaterial, LINE_WIDTH_CSS_PX};
use crate::mesh::TriangleMesh;
use crate::session::Scene;

/// Vertical field of view of the camera.
const FOV_Y_DEG: f32 = 35.0;

pub struct Renderer {
    /// The canvas's own context, to ask whether it is lost (three-d's wrapper cannot tell).
    gl: WebGl2RenderingContext,
    /// The clear colour: the canvas's `data-background`.
    background: [f32; 3],
    context: Context,
    camera: Camera,
    tablet: Option<Tablet>,
    platens: [Gm<Mesh, SceneMaterial>; 2],
    width_px: u32,
    height_px: u32,
    /// The part of the canvas drawn into, from its lower-left corner (see `set_render_size`).
    render_size: (u32, u32),
    /// Device pixels per CSS pixel: cell edges keep their width in CSS pixels.
    pixel_ratio: f32,
    /// Size of the undeformed tablet: sets the camera distance and the platen size, so the
    /// deformation shows against a fixed frame.
    scene_radius_mm: f32,
}

/// The context's attributes and the view's background, as the canvas's markup states them
/// (`data-context-attributes`, JSON; `data-background`, "r g b" in 0..1): the page's inline
/// script creates the context from them before the wasm has loaded, and the renderer asks for
/// that very context, or creates it from the same attributes. A canvas without them gets
/// WebGL's defaults and a white background.
fn canvas_setup(canvas: &HtmlCanvasElement) -> Result<(JsValue, [f32; 3]), String> {
    let options = match canvas.get_attribute("data-context-attributes") {
        Some(text) => js_sys::JSON::parse(&text)
            .map_err(|_| "the canvas's data-context-attributes is not JSON".to_string())?,
        None => js_sys::Object::new().into(),
    };
    let mut background = [1.0; 3];
    if let Some(text) = canvas.get_attribute("data-background") {
        for (c, v) in background.iter_mut().zip(text.split_whitespace()) {
            *c = crate::text::parse_number(v)
                .map_or(1.0, |v| v as f32)
                .clamp(0.0, 1.0);
        }
    }
    Ok((options, background))
}

/// The canvas's WebGL2 context, or why the 3D view is unavailable.
fn webgl2_context(
    canvas: &HtmlCanvasElement,
    options: &JsValue,
) -> Result<WebGl2RenderingContext, String> {
    let ctx = canvas
        .get_context_with_context_options("webgl2", options)
        .map_err(|e| format!("WebGL2 could not be created: {e:?}"))?
        .ok_or_else(|| "this browser has no WebGL2".to_string())?;
    let gl = ctx
        .dyn_into::<WebGl2RenderingContext>()
        .map_err(|_| "the canvas did not return a WebGL2 context".to_string())?;
    // A lost context answers every query with null, which glow does not expect (it panics).
    if gl.is_context_lost() {
        return Err("the WebGL2 context is lost".to_string());
    }
    Ok(gl)
}

impl Renderer {
    pub fn new(canvas: &HtmlCanvasElement) -> Result<Self, String> {
        let (options, background) = canvas_setup(canvas)?;
        let web_gl = webgl2_context(canvas, &options)?;
        let gl = web_gl.clone();
        // three-d's API takes an Arc; on wasm there is one thread, so Send/Sync do not matter.
        #[allow(clippy::arc_with_non_send_sync)]
        let gl = std::sync::Arc::new(three_d::context::Context::from_webgl2_context(gl));
        let context = Context::from_gl_context(gl)
            .map_err(|e| format!("three-d could not use the WebGL2 context: {e}"))?;
        let width_px = canvas.width().max(1);
        let height_px = canvas.height().max(1);
        let camera = Camera::new_perspective(
            Viewport::new_at_origo(width_px, height_px),
            vec3(3.0, 0.0, 1.0),
            vec3(0.0, 0.0, 0.0),
            vec3(0.0, 0.0, 1.0),
            degrees(FOV_Y_DEG),
            0.01,
            1000.0,
        );
        // Translucent, so the tablet stays visible between them from any elevation.
        let platen = || {
            let mut cube = CpuMesh::cube();
            cube.colors = Some(vec![Srgba::WHITE; cube.positions.len()]);
            Gm::new(Mesh::new(&context, &cube), SceneMaterial::platen())
        };
        let platens = [platen(), platen()];
        Ok(Renderer {
            gl: web_gl,
            background,
            context,
            camera,
            tablet: None,
            platens,
            width_px,
            height_px,
            render_size: (width_px, height_px),
            pixel_ratio: 1.0,
            scene_radius_mm: 1.0,
        })
    }

    /// True from the moment the browser takes the context away (before the page sees the
    /// `webglcontextlost` event) until a restored renderer replaces this one.
    pub fn is_context_lost(&self) -> bool {
        self.gl.is_context_lost()
    }

    pub fn resize(&mut self, width_px: u32, height_px: u32, pixel_ratio: f32) {
        self.width_px = width_px.max(1);
        self.height_px = height_px.max(1);
        self.pixel_ratio = if pixel_ratio.is_finite() && pixel_ratio > 0.0 {
            pixel_ratio
        } else {
            1.0
        };
        self.set_render_size(self.width_px, self.height_px);
    }

    /// Draws into the lower-left `width_px × height_px` of the canvas only (clamped to it): the
    /// shell scales the canvas up with CSS for fast changes, so a frame costs fewer pixels
    /// without reallocating the drawing buffer (a resize costs SwiftShader ~40 ms).
    pub fn set_render_size(&mut self, width_px: u32, height_px: u32) {
        self.render_size = (
            width_px.clamp(1, self.width_px),
            height_px.clamp(1, self.height_px),
        );
        let (w, h) = self.render_size;
        self.camera.set_viewport(Viewport::new_at_origo(w, h));
        let line_width_px = self.line_width_px();
        if let Some(t) = &mut self.tablet {
            t.gm.material.line_width_px = line_width_px;
        }
    }

    /// The cell-edge width in drawn pixels: constant in CSS pixels once a part drawn at
    /// `render_size` is scaled up to the canvas.
    fn line_width_px(&self) -> f32 {
        LINE_WIDTH_CSS_PX * self.pixel_ratio * self.render_size.0 as f32 / self.width_px as f32
    }

    /// Shows `mesh` as the tablet, its centre on the tablet's axis moved to the origin between
    /// the platens; a diametral test stands it on its edge (see [`to_scene`]). While the grid stays
    /// the same (a force change) only positions and normals go to the GPU, into the buffers
    /// already there; colours, cell parity and, mostly, triangles are kept.
    pub fn set_tablet(&mut self, mesh: &TriangleMesh, scene: &Scene) {
        self.scene_radius_mm = (scene.radius_mm as f32).max(1e-3);
        let (center_z, edge_on) = (scene.center_z_mm as f32, scene.diametral);
        let positions: Vec<Vec3> = mesh
            .positions
            .iter()
            .map(|&[x, y, z]| to_scene([x, y, z - center_z], edge_on))
            .collect();
        let normals: Vec<Vec3> = mesh.normals.iter().map(|&n| to_scene(n, edge_on)).collect();
        let same_grid = self
            .tablet
            .as_ref()
            .is_some_and(|t| t.scalars == mesh.scalars && t.cell_parity == mesh.cell_parity);
        // three-d's `set_positions` compares with the index count, so the partial setters (one
        // bufferSubData each, the bounding box grown) do the refill; if they refuse, rebuild.
        let refilled = match &mut self.tablet {
            Some(t) if same_grid => {
                let mesh_gpu = &mut t.gm.geometry;
                let ok = mesh_gpu.set_positions_partially(0, &positions).is_ok()
                    && mesh_gpu.set_normals_partially(0, &normals).is_ok();
                if ok && t.indices != mesh.indices {
                    if let TriangleBuffer::IndexedU32(buffer) = mesh_gpu.indices_mut() {
                        buffer.fill(&mesh.indices);
                    }
                    t.indices.clone_from(&mesh.indices);
                }
                ok
            }
            _ => false,
        };
        if !refilled {
            let cpu = CpuMesh {
                positions: Positions::F32(positions),
                indices: Indices::U32(mesh.indices.clone()),
                normals: Some(normals),
                colors: Some(mesh.scalars.iter().map(|&s| colormap(s)).collect()),
                uvs: Some(mesh.cell_parity.iter().map(|&[a, b]| vec2(a, b)).collect()),
                ..Default::default()
            };
            let material = SceneMaterial {
                line_width_px: self.line_width_px(),
                ..SceneMaterial::tablet()
            };
            self.tablet = Some(Tablet {
                gm: Gm::new(Mesh::new(&self.context, &cpu), material),
                scalars: mesh.scalars.clone(),
                cell_parity: mesh.cell_parity.clone(),
                indices: mesh.indices.clone(),
            });
        }
        // Platens: square plates touching the tablet where it is loaded (its end faces, or its
        // rim in a diametral test).
        let side = 1.35 * self.scene_radius_mm;
        let thickness = 0.06 * self.scene_radius_mm;
        for (i, sign) in [1.0f32, -1.0].into_iter().enumerate() {
            let z = sign * (scene.half_height_mm as f32 + thickness);
            self.platens[i].set_transformation(
                Mat4::from_translation(vec3(0.0, 0.0, z))
                    * Mat4::from_nonuniform_scale(side, side, thickness),
            );
        }
    }

    fn camera_distance_mm(&self, zoom: f32) -> f32 {
        5.5 * self.scene_radius_mm / zoom.max(0.05)
    }

    pub fn set_view(&mut self, azimuth_deg: f32, elevation_deg: f32, zoom: f32) {
        // In f64, the core's sine and cosine: f32's sinf and cosf would be 2.6 KB more wasm.
        let (az, el) = (
            f64::from(azimuth_deg).to_radians(),
            f64::from(elevation_deg).to_radians(),
        );
        let d = self.camera_distance_mm(zoom);
        let eye = vec3(
            d * (el.cos() * az.cos()) as f32,
            d * (el.cos() * az.sin()) as f32,
            d * el.sin() as f32,
        );
        self.camera
            .set_view(eye, vec3(0.0, 0.0, 0.0), vec3(0.0, 0.0, 1.0));
        self.camera
            .set_perspective_projection(degrees(FOV_Y_DEG), d * 0.02, d * 10.0);
    }

    /// Device pixels per mm at the tablet's centre, for the scale bar.
    pub fn pixels_per_mm(&self, zoom: f32) -> f32 {
        let d = self.camera_distance_mm(zoom);
        self.height_px as f32 / (2.0 * d * (FOV_Y_DEG.to_radians() / 2.0).tan())
    }

    pub fn render(&self) {
        let target = RenderTarget::screen(&self.context, self.width_px, self.height_px);
        let (width, height) = self.render_size;
        let [r, g, b] = self.background;
        let part = ScissorBox {
            x: 0,
            y: 0,
            width,
            height,
        };
        target.clear_partially(part, ClearState::color_and_depth(r, g, b, 1.0, 1.0));
        // Opaque first, the translucent platens last so they blend over the tablet.
        if let Some(t) = &self.tablet {
            target.render_partially(part, &self.camera, std::iter::once(&t.gm), &[]);
        }
        target.render_partially(part, &self.camera, self.platens.iter(), &[]);
    }
}

/// A point or direction of the tablet's frame in the scene, whose z axis is the load axis between
/// the platens. Axial: the same. Diametral (`edge_on`): the tablet stands on its edge, its load
/// axis x (the diameter through v = 0, where it splits) vertical and its own axis z horizontal,
/// towards the default camera, so the face shows and the halves part sideways (±y). A rotation
/// (det +1): (x, y, z) → (−z, y, x), so normals turn with it.
fn to_scene([x, y, z]: [f32; 3], edge_on: bool) -> Vec3 {
    if edge_on {
        vec3(-z, y, x)
    } else {
        vec3(x, y, z)
    }
}

/// Colour for the mesh scalar in [0, 1]: a pale tablet-white outside, warmer towards the spine,
/// with steps that make the cells of a cut face readable. Colour-blind safe (one hue, lightness).
fn colormap(s: f32) -> Srgba {
    let t = s.clamp(0.0, 1.0);
    let lerp = |a: f32, b: f32| (a + (b - a) * t).round() as u8;
    Srgba::new(
        lerp(196.0, 246.0),
        lerp(120.0, 241.0),
        lerp(64.0, 228.0),
        255,
    )
}

/// The tablet on the GPU, with what it was built from: a new mesh on the same grid only
/// needs new positions and normals.
struct Tablet {
    gm: Gm<Mesh, SceneMaterial>,
    scalars: Vec<f32>,
    cell_parity: Vec<[f32; 2]>,
    indices: Vec<u32>,
}
