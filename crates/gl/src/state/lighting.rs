//! Lighting (spec 2.14; tables 2.10, 6.10-6.12): lights, materials, the light model, colour
//! material and the shade model — the GL_LIGHTING_BIT attribute group.

use crate::enums::*;
use crate::limits::MAX_LIGHTS;

/// One light source (table 6.12). Position and spot direction are stored in eye coordinates:
/// glLight transforms them by the modelview matrix current at the call (spec 2.14.1).
#[derive(Clone, Debug, PartialEq)]
pub struct Light {
    /// GL_LIGHTi enable: false.
    pub enabled: bool,
    /// GL_AMBIENT: 0,0,0,1.
    pub ambient: [f32; 4],
    /// GL_DIFFUSE: 1,1,1,1 for light 0, 0,0,0,1 otherwise.
    pub diffuse: [f32; 4],
    /// GL_SPECULAR: 1,1,1,1 for light 0, 0,0,0,1 otherwise.
    pub specular: [f32; 4],
    /// GL_POSITION (eye coordinates): 0,0,1,0.
    pub position: [f32; 4],
    /// GL_SPOT_DIRECTION (eye coordinates): 0,0,-1.
    pub spot_direction: [f32; 3],
    /// GL_SPOT_EXPONENT: 0.
    pub spot_exponent: f32,
    /// GL_SPOT_CUTOFF: 180.
    pub spot_cutoff: f32,
    /// GL_CONSTANT_ATTENUATION: 1.
    pub constant_attenuation: f32,
    /// GL_LINEAR_ATTENUATION: 0.
    pub linear_attenuation: f32,
    /// GL_QUADRATIC_ATTENUATION: 0.
    pub quadratic_attenuation: f32,
}

impl Light {
    fn initial(i: usize) -> Self {
        let on = if i == 0 {
            [1.0; 4]
        } else {
            [0.0, 0.0, 0.0, 1.0]
        };
        Light {
            enabled: false,
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: on,
            specular: on,
            position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            constant_attenuation: 1.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
        }
    }
}

/// The material of one face (table 6.11).
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// GL_AMBIENT: 0.2,0.2,0.2,1.
    pub ambient: [f32; 4],
    /// GL_DIFFUSE: 0.8,0.8,0.8,1.
    pub diffuse: [f32; 4],
    /// GL_SPECULAR: 0,0,0,1.
    pub specular: [f32; 4],
    /// GL_EMISSION: 0,0,0,1.
    pub emission: [f32; 4],
    /// GL_SHININESS: 0.
    pub shininess: f32,
    /// GL_COLOR_INDEXES am, dm, sm: 0,1,1.
    pub color_indexes: [f32; 3],
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
            color_indexes: [0.0, 1.0, 1.0],
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct LightingState {
    /// GL_LIGHTING: false.
    pub enabled: bool,
    /// GL_SHADE_MODEL: GL_SMOOTH.
    pub shade_model: u32,
    /// GL_COLOR_MATERIAL: false.
    pub color_material: bool,
    /// GL_COLOR_MATERIAL_FACE: GL_FRONT_AND_BACK.
    pub color_material_face: u32,
    /// GL_COLOR_MATERIAL_PARAMETER: GL_AMBIENT_AND_DIFFUSE.
    pub color_material_mode: u32,
    /// Materials: index 0 front, 1 back.
    pub materials: [Material; 2],
    /// GL_LIGHT_MODEL_AMBIENT: 0.2,0.2,0.2,1.
    pub model_ambient: [f32; 4],
    /// GL_LIGHT_MODEL_LOCAL_VIEWER: false.
    pub local_viewer: bool,
    /// GL_LIGHT_MODEL_TWO_SIDE: false.
    pub two_side: bool,
    /// GL_LIGHT_MODEL_COLOR_CONTROL: GL_SINGLE_COLOR.
    pub color_control: u32,
    pub lights: [Light; MAX_LIGHTS],
}

impl Default for LightingState {
    fn default() -> Self {
        LightingState {
            enabled: false,
            shade_model: GL_SMOOTH,
            color_material: false,
            color_material_face: GL_FRONT_AND_BACK,
            color_material_mode: GL_AMBIENT_AND_DIFFUSE,
            materials: [Material::default(), Material::default()],
            model_ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            two_side: false,
            color_control: GL_SINGLE_COLOR,
            lights: std::array::from_fn(Light::initial),
        }
    }
}
