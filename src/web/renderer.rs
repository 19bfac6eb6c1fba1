//! three-d draws the PDE solid between two platens. A renderer only: it owns the GPU objects and
//! the camera, never params. The context is created on our own canvas
//! (`three_d::Context::from_gl_context`), with three-d's `window` feature off.

use three_d::{
    degrees, vec3, AmbientLight, Camera, ClearState, ColorMaterial, Context, CpuMaterial, CpuMesh,
    DirectionalLight, Gm, Indices, InnerSpace, Mat4, Mesh, PhysicalMaterial, Positions,
    RenderTarget, Srgba, Vec3, Viewport,
};
use wasm_bindgen::JsCast;
use web_sys::{HtmlCanvasElement, WebGl2RenderingContext};

use crate::mesh::TriangleMesh;

/// Vertical field of view of the camera.
const FOV_Y_DEG: f32 = 35.0;

pub struct Renderer {
    context: Context,
    camera: Camera,
    tablet: Option<Gm<Mesh, PhysicalMaterial>>,
    /// The cell edges of Fig. 5/6, as thin prisms.
    edges: Option<Gm<Mesh, ColorMaterial>>,
    platens: [Gm<Mesh, ColorMaterial>; 2],
    ambient: AmbientLight,
    key_light: DirectionalLight,
    fill_light: DirectionalLight,
    width_px: u32,
    height_px: u32,
    /// Size of the undeformed tablet: sets the camera distance and the platen size, so the
    /// deformation shows against a fixed frame.
    scene_radius_mm: f32,
}

/// Why the 3D view is unavailable.
pub fn webgl2_context(canvas: &HtmlCanvasElement) -> Result<WebGl2RenderingContext, String> {
    let options = js_sys::Object::new();
    for (k, v) in [("antialias", true), ("depth", true), ("alpha", false)] {
        js_sys::Reflect::set(&options, &k.into(), &v.into()).map_err(|_| "options".to_string())?;
    }
    // Keeps the last frame readable by screenshots and PNG export.
    js_sys::Reflect::set(&options, &"preserveDrawingBuffer".into(), &true.into())
        .map_err(|_| "options".to_string())?;
    let ctx = canvas
        .get_context_with_context_options("webgl2", &options)
        .map_err(|e| format!("WebGL2 could not be created: {e:?}"))?
        .ok_or_else(|| "this browser has no WebGL2".to_string())?;
    ctx.dyn_into::<WebGl2RenderingContext>()
        .map_err(|_| "the canvas did not return a WebGL2 context".to_string())
}

impl Renderer {
    pub fn new(canvas: &HtmlCanvasElement) -> Result<Self, String> {
        let gl = webgl2_context(canvas)?;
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
        // Translucent, so the tablet stays visible between them from any elevation; shaded by a
        // fixed per-face colour instead of lights: large translucent PBR faces cost SwiftShader
        // ~30 ms a frame.
        let steel = CpuMaterial {
            albedo: Srgba::new(255, 255, 255, 110),
            ..Default::default()
        };
        let platen = || {
            let mut cube = CpuMesh::cube();
            cube.colors = cube.normals.as_ref().map(|normals| {
                normals
                    .iter()
                    .map(|n| {
                        let light = 0.55 + 0.45 * n.dot(vec3(0.3, -0.4, 0.87)).max(0.0);
                        let c = |base: f32| (base * light).round() as u8;
                        Srgba::new(c(150.0), c(158.0), c(172.0), 255)
                    })
                    .collect()
            });
            Gm::new(
                Mesh::new(&context, &cube),
                ColorMaterial::new_transparent(&context, &steel),
            )
        };
        let platens = [platen(), platen()];
        let ambient = AmbientLight::new(&context, 0.35, Srgba::WHITE);
        let key_light = DirectionalLight::new(&context, 2.2, Srgba::WHITE, vec3(-0.6, -0.4, -1.0));
        let fill_light = DirectionalLight::new(&context, 0.8, Srgba::WHITE, vec3(0.8, 0.6, 0.3));
        Ok(Renderer {
            context,
            camera,
            tablet: None,
            edges: None,
            platens,
            ambient,
            key_light,
            fill_light,
            width_px,
            height_px,
            scene_radius_mm: 1.0,
        })
    }

    pub fn resize(&mut self, width_px: u32, height_px: u32) {
        self.width_px = width_px.max(1);
        self.height_px = height_px.max(1);
        self.camera
            .set_viewport(Viewport::new_at_origo(self.width_px, self.height_px));
    }

    /// Replaces the tablet's mesh; `center_z_mm` is moved to the origin, between the platens.
    pub fn set_tablet(
        &mut self,
        mesh: &TriangleMesh,
        edges: &[[[f32; 3]; 2]],
        center_z_mm: f32,
        half_height_mm: f32,
        scene_radius_mm: f32,
    ) {
        self.scene_radius_mm = scene_radius_mm.max(1e-3);
        let positions: Vec<Vec3> = mesh
            .positions
            .iter()
            .map(|p| vec3(p[0], p[1], p[2] - center_z_mm))
            .collect();
        let normals: Vec<Vec3> = mesh
            .normals
            .iter()
            .map(|n| vec3(n[0], n[1], n[2]))
            .collect();
        let colors: Vec<Srgba> = mesh.scalars.iter().map(|&s| colormap(s)).collect();
        let cpu = CpuMesh {
            positions: Positions::F32(positions),
            indices: Indices::U32(mesh.indices.clone()),
            normals: Some(normals),
            colors: Some(colors),
            ..Default::default()
        };
        let material = CpuMaterial {
            albedo: Srgba::WHITE,
            metallic: 0.0,
            roughness: 0.7,
            ..Default::default()
        };
        match &mut self.tablet {
            // Reuse the material; three-d's Mesh owns its buffers, so the geometry is new.
            Some(gm) => gm.geometry = Mesh::new(&self.context, &cpu),
            None => {
                self.tablet = Some(Gm::new(
                    Mesh::new(&self.context, &cpu),
                    PhysicalMaterial::new_opaque(&self.context, &material),
                ))
            }
        }
        self.set_edges(edges, center_z_mm);
        // Platens: square plates touching the tablet's end faces.
        let side = 1.35 * self.scene_radius_mm;
        let thickness = 0.06 * self.scene_radius_mm;
        for (i, sign) in [1.0f32, -1.0].into_iter().enumerate() {
            let z = sign * (half_height_mm + thickness);
            self.platens[i].set_transformation(
                Mat4::from_translation(vec3(0.0, 0.0, z))
                    * Mat4::from_nonuniform_scale(side, side, thickness),
            );
        }
    }

    /// Each edge becomes a thin triangular prism, all in one plain mesh: as cheap to draw as it
    /// gets (instanced cylinders cost SwiftShader ~65 ms a frame at 2000 edges; this ~5 ms).
    fn set_edges(&mut self, edges: &[[[f32; 3]; 2]], center_z_mm: f32) {
        let radius = 0.004 * self.scene_radius_mm;
        let shift = vec3(0.0, 0.0, center_z_mm);
        let mut positions = Vec::with_capacity(edges.len() * 6);
        let mut indices: Vec<u32> = Vec::with_capacity(edges.len() * 18);
        for [a, b] in edges {
            let (a, b) = (Vec3::from(*a) - shift, Vec3::from(*b) - shift);
            let d = b - a;
            let len = d.magnitude();
            if len <= 0.0 || !len.is_finite() {
                continue;
            }
            let x = d / len;
            let helper = if x.z.abs() < 0.9 {
                vec3(0.0, 0.0, 1.0)
            } else {
                vec3(1.0, 0.0, 0.0)
            };
            let y = x.cross(helper).normalize();
            let z = x.cross(y);
            let base = positions.len() as u32;
            for end in [a, b] {
                for k in 0..3 {
                    let t = k as f32 * std::f32::consts::TAU / 3.0;
                    positions.push(end + (y * t.cos() + z * t.sin()) * radius);
                }
            }
            for k in 0..3u32 {
                let (p, q) = (k, (k + 1) % 3);
                indices.extend([
                    base + p,
                    base + q,
                    base + 3 + q,
                    base + p,
                    base + 3 + q,
                    base + 3 + p,
                ]);
            }
        }
        let cpu = CpuMesh {
            positions: Positions::F32(positions),
            indices: Indices::U32(indices),
            ..Default::default()
        };
        let mesh = Mesh::new(&self.context, &cpu);
        match &mut self.edges {
            Some(gm) => gm.geometry = mesh,
            None => {
                let material = ColorMaterial {
                    color: Srgba::new(90, 60, 40, 255),
                    ..Default::default()
                };
                self.edges = Some(Gm::new(mesh, material));
            }
        }
    }

    fn camera_distance_mm(&self, zoom: f32) -> f32 {
        5.5 * self.scene_radius_mm / zoom.max(0.05)
    }

    pub fn set_view(&mut self, azimuth_deg: f32, elevation_deg: f32, zoom: f32) {
        let (az, el) = (azimuth_deg.to_radians(), elevation_deg.to_radians());
        let d = self.camera_distance_mm(zoom);
        let eye = vec3(
            d * el.cos() * az.cos(),
            d * el.cos() * az.sin(),
            d * el.sin(),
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
        target.clear(ClearState::color_and_depth(0.96, 0.97, 0.98, 1.0, 1.0));
        let lights: [&dyn three_d::Light; 3] = [&self.ambient, &self.key_light, &self.fill_light];
        // Opaque first, the translucent platens last so they blend over the tablet.
        if let Some(t) = &self.tablet {
            target.render(&self.camera, std::iter::once(t), &lights);
        }
        if let Some(e) = &self.edges {
            target.render(&self.camera, std::iter::once(e), &[]);
        }
        target.render(&self.camera, self.platens.iter(), &lights);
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
