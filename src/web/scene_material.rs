//! The scene's material, a three-d [`Material`] of our own (shaders/tablet.frag). Self-contained
//! (three-d only) so that the benchmark floor (bench/floor) draws its mesh with exactly this
//! material and shader: the floor then differs from the page only by what the page adds.

use three_d::{
    Blend, Cull, EffectMaterialId, InnerSpace, Light, Material, MaterialType, Program,
    RenderStates, Srgba, Vec3, Vec4, Viewer, WriteMask,
};

/// The one material of the scene (shaders/tablet.frag): diffuse light with a weak highlight and,
/// for the tablet, the cell edges. Tablet and platens share its program: one shader compile
/// before the first frame, and in SwiftShader about half the fragment cost of three-d's
/// PhysicalMaterial (measured: a 739 × 554 frame of one sphere, 50 → 33 ms).
pub struct SceneMaterial {
    pub color: Srgba,
    /// 0: no cell edges; 1: edges in LINE_COLOR.
    pub line_strength: f32,
    /// Cell-edge width in device pixels.
    pub line_width_px: f32,
    pub transparent: bool,
}

impl SceneMaterial {
    pub fn tablet() -> Self {
        SceneMaterial {
            color: Srgba::WHITE,
            line_strength: 0.85,
            line_width_px: LINE_WIDTH_CSS_PX,
            transparent: false,
        }
    }

    pub fn platen() -> Self {
        SceneMaterial {
            color: Srgba::new(150, 158, 172, 110),
            line_strength: 0.0,
            line_width_px: 0.0,
            transparent: true,
        }
    }
}

/// Light directions towards the lights, world space (the camera orbits, the lights stay).
const KEY_TOWARDS: [f32; 3] = [0.6, 0.4, 1.0];
const FILL_TOWARDS: [f32; 3] = [-0.8, -0.6, -0.3];
/// Ambient, key, fill.
const LIGHT_INTENSITY: [f32; 3] = [0.38, 0.72, 0.26];
/// Cell-edge colour (dark brown on the pale tablet) and width in CSS pixels.
const LINE_COLOR: Srgba = Srgba::new(90, 60, 40, 255);
pub const LINE_WIDTH_CSS_PX: f32 = 1.2;

impl Material for SceneMaterial {
    fn id(&self) -> EffectMaterialId {
        // three-d's public id range; one source, so one id.
        EffectMaterialId(0x0001)
    }

    fn fragment_shader_source(&self, _lights: &[&dyn Light]) -> String {
        let mut source = String::from(three_d::ColorMapping::fragment_shader_source());
        source.push_str(include_str!("shaders/tablet.frag"));
        source
    }

    fn use_uniforms(&self, program: &Program, viewer: &dyn Viewer, _lights: &[&dyn Light]) {
        viewer.color_mapping().use_uniforms(program);
        let towards = |d: [f32; 3]| Vec3::from(d).normalize();
        let line = LINE_COLOR.to_linear_srgb();
        program.use_uniform_if_required("cameraPosition", viewer.position());
        program.use_uniform_if_required("surfaceColor", self.color.to_linear_srgb());
        program.use_uniform_if_required("keyDirection", towards(KEY_TOWARDS));
        program.use_uniform_if_required("fillDirection", towards(FILL_TOWARDS));
        program.use_uniform_if_required("lightIntensity", Vec3::from(LIGHT_INTENSITY));
        program.use_uniform_if_required("highlight", 0.12f32);
        program.use_uniform_if_required(
            "lineColor",
            Vec4::new(line.x, line.y, line.z, self.line_strength),
        );
        program.use_uniform_if_required("lineWidthPx", self.line_width_px);
    }

    fn render_states(&self) -> RenderStates {
        if self.transparent {
            // Back faces culled: behind a translucent face they would be blended a second
            // time over most of the view (SwiftShader: ~8 ms a frame).
            RenderStates {
                write_mask: WriteMask::COLOR,
                blend: Blend::TRANSPARENCY,
                cull: Cull::Back,
                ..Default::default()
            }
        } else {
            RenderStates::default()
        }
    }

    fn material_type(&self) -> MaterialType {
        if self.transparent {
            MaterialType::Transparent
        } else {
            MaterialType::Opaque
        }
    }
}
