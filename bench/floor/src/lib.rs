//! The floor: one lit three-d mesh on the given canvas, drawn once. The same WebGL2 context
//! options, and the very material and shader the page draws its tablet with (the page's
//! src/web/scene_material.rs, included as source), so the floor is the least the page's way of
//! drawing can cost: one mesh, one shader program, no app.

use three_d::{
    degrees, vec2, vec3, Camera, ClearState, Context, CpuMesh, Gm, Mesh, RenderTarget, Srgba,
    Viewport,
};
use wasm_bindgen::prelude::*;
use web_sys::{HtmlCanvasElement, WebGl2RenderingContext};

// The platen constructor is the page's, unused here.
#[allow(dead_code)]
#[path = "../../../src/web/scene_material.rs"]
mod scene_material;
use scene_material::SceneMaterial;

struct Scene {
    context: Context,
    camera: Camera,
    mesh: Gm<Mesh, SceneMaterial>,
    size: (u32, u32),
}

thread_local! {
    static SCENE: std::cell::RefCell<Option<Scene>> = const { std::cell::RefCell::new(None) };
}

fn render(s: &Scene) {
    RenderTarget::screen(&s.context, s.size.0, s.size.1)
        .clear(ClearState::color_and_depth(0.96, 0.97, 0.98, 1.0, 1.0))
        .render(&s.camera, std::iter::once(&s.mesh), &[]);
}

/// Draws the scene again (the benchmark's per-frame cost of the floor).
#[wasm_bindgen]
pub fn redraw() {
    SCENE.with(|s| {
        if let Some(s) = &*s.borrow() {
            render(s);
        }
    });
}

/// Sets up the scene on the canvas and draws it once.
#[wasm_bindgen]
pub fn draw(canvas: &HtmlCanvasElement) -> Result<(), JsValue> {
    let options = js_sys::Object::new();
    for (k, v) in [
        ("antialias", true),
        ("depth", true),
        ("alpha", false),
        ("preserveDrawingBuffer", true),
    ] {
        js_sys::Reflect::set(&options, &k.into(), &v.into())?;
    }
    let gl: WebGl2RenderingContext = canvas
        .get_context_with_context_options("webgl2", &options)?
        .ok_or("no WebGL2")?
        .dyn_into()?;
    #[allow(clippy::arc_with_non_send_sync)]
    let gl = std::sync::Arc::new(three_d::context::Context::from_webgl2_context(gl));
    let context = Context::from_gl_context(gl).map_err(|e| e.to_string())?;
    let (w, h) = (canvas.width().max(1), canvas.height().max(1));
    let camera = Camera::new_perspective(
        Viewport::new_at_origo(w, h),
        vec3(3.0, 1.0, 1.5),
        vec3(0.0, 0.0, 0.0),
        vec3(0.0, 0.0, 1.0),
        degrees(35.0),
        0.01,
        100.0,
    );
    // The attributes of the page's tablet (normals, colours, uvs), so the same program; uvs of
    // 0.5 draw no cell edges.
    let mut sphere = CpuMesh::sphere(32);
    let n = sphere.positions.len();
    sphere.colors = Some(vec![Srgba::new(240, 230, 210, 255); n]);
    sphere.uvs = Some(vec![vec2(0.5, 0.5); n]);
    let mesh = Gm::new(Mesh::new(&context, &sphere), SceneMaterial::tablet());
    let scene = Scene {
        context,
        camera,
        mesh,
        size: (w, h),
    };
    render(&scene);
    SCENE.with(|s| *s.borrow_mut() = Some(scene));
    Ok(())
}
