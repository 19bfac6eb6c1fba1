//! The floor: one lit three-d mesh on the given canvas, drawn once. Same WebGL2 context options
//! and the same kind of material and lights as the page's renderer.

use three_d::{
    degrees, vec3, AmbientLight, Camera, ClearState, Context, CpuMaterial, CpuMesh,
    DirectionalLight, Gm, Mesh, PhysicalMaterial, RenderTarget, Srgba, Viewport,
};
use wasm_bindgen::prelude::*;
use web_sys::{HtmlCanvasElement, WebGl2RenderingContext};

struct Scene {
    context: Context,
    camera: Camera,
    mesh: Gm<Mesh, PhysicalMaterial>,
    ambient: AmbientLight,
    key: DirectionalLight,
    size: (u32, u32),
}

thread_local! {
    static SCENE: std::cell::RefCell<Option<Scene>> = const { std::cell::RefCell::new(None) };
}

fn render(s: &Scene) {
    RenderTarget::screen(&s.context, s.size.0, s.size.1)
        .clear(ClearState::color_and_depth(0.96, 0.97, 0.98, 1.0, 1.0))
        .render(&s.camera, std::iter::once(&s.mesh), &[&s.ambient, &s.key]);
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
    let mesh = Gm::new(
        Mesh::new(&context, &CpuMesh::sphere(32)),
        PhysicalMaterial::new_opaque(
            &context,
            &CpuMaterial {
                albedo: Srgba::new(240, 230, 210, 255),
                roughness: 0.7,
                ..Default::default()
            },
        ),
    );
    let ambient = AmbientLight::new(&context, 0.35, Srgba::WHITE);
    let key = DirectionalLight::new(&context, 2.2, Srgba::WHITE, vec3(-0.6, -0.4, -1.0));
    let scene = Scene {
        context,
        camera,
        mesh,
        ambient,
        key,
        size: (w, h),
    };
    render(&scene);
    SCENE.with(|s| *s.borrow_mut() = Some(scene));
    Ok(())
}
