//! How many values each parameter name of the glLight / glMaterial / glLightModel / glFog /
//! glTexEnv / glTexGen / glTexParameter / glPointParameter families takes (spec 2.14.2,
//! 3.10, 3.8.4, 3.8.13, 2.11.4, 3.3). The C ABI needs it to know how much of a `*v` array to
//! read, and to reject a vector-only name passed to a scalar entry point (GL_INVALID_ENUM, as
//! the man pages' Errors sections say). Names not listed take 0 values: nothing is read and
//! the server raises GL_INVALID_ENUM.

use gl::enums::*;

/// (pname, value count) pairs of one command family.
pub type PnameTable = &'static [(u32, usize)];

pub const LIGHT: PnameTable = &[
    (GL_AMBIENT, 4),
    (GL_DIFFUSE, 4),
    (GL_SPECULAR, 4),
    (GL_POSITION, 4),
    (GL_SPOT_DIRECTION, 3),
    (GL_SPOT_EXPONENT, 1),
    (GL_SPOT_CUTOFF, 1),
    (GL_CONSTANT_ATTENUATION, 1),
    (GL_LINEAR_ATTENUATION, 1),
    (GL_QUADRATIC_ATTENUATION, 1),
];

pub const MATERIAL: PnameTable = &[
    (GL_AMBIENT, 4),
    (GL_DIFFUSE, 4),
    (GL_SPECULAR, 4),
    (GL_EMISSION, 4),
    (GL_AMBIENT_AND_DIFFUSE, 4),
    (GL_SHININESS, 1),
    (GL_COLOR_INDEXES, 3),
];

pub const LIGHT_MODEL: PnameTable = &[
    (GL_LIGHT_MODEL_AMBIENT, 4),
    (GL_LIGHT_MODEL_LOCAL_VIEWER, 1),
    (GL_LIGHT_MODEL_TWO_SIDE, 1),
    (GL_LIGHT_MODEL_COLOR_CONTROL, 1),
];

pub const FOG: PnameTable = &[
    (GL_FOG_MODE, 1),
    (GL_FOG_DENSITY, 1),
    (GL_FOG_START, 1),
    (GL_FOG_END, 1),
    (GL_FOG_INDEX, 1),
    (GL_FOG_COORDINATE_SOURCE, 1),
    (GL_FOG_COLOR, 4),
];

pub const TEX_ENV: PnameTable = &[
    (GL_TEXTURE_ENV_MODE, 1),
    (GL_TEXTURE_ENV_COLOR, 4),
    (GL_COMBINE_RGB, 1),
    (GL_COMBINE_ALPHA, 1),
    (GL_SOURCE0_RGB, 1),
    (GL_SOURCE1_RGB, 1),
    (GL_SOURCE2_RGB, 1),
    (GL_SOURCE0_ALPHA, 1),
    (GL_SOURCE1_ALPHA, 1),
    (GL_SOURCE2_ALPHA, 1),
    (GL_OPERAND0_RGB, 1),
    (GL_OPERAND1_RGB, 1),
    (GL_OPERAND2_RGB, 1),
    (GL_OPERAND0_ALPHA, 1),
    (GL_OPERAND1_ALPHA, 1),
    (GL_OPERAND2_ALPHA, 1),
    (GL_RGB_SCALE, 1),
    (GL_ALPHA_SCALE, 1),
    (GL_TEXTURE_LOD_BIAS, 1),
];

pub const TEX_GEN: PnameTable = &[
    (GL_TEXTURE_GEN_MODE, 1),
    (GL_OBJECT_PLANE, 4),
    (GL_EYE_PLANE, 4),
];

pub const TEX_PARAMETER: PnameTable = &[
    (GL_TEXTURE_MIN_FILTER, 1),
    (GL_TEXTURE_MAG_FILTER, 1),
    (GL_TEXTURE_WRAP_S, 1),
    (GL_TEXTURE_WRAP_T, 1),
    (GL_TEXTURE_WRAP_R, 1),
    (GL_TEXTURE_PRIORITY, 1),
    (GL_TEXTURE_MIN_LOD, 1),
    (GL_TEXTURE_MAX_LOD, 1),
    (GL_TEXTURE_BASE_LEVEL, 1),
    (GL_TEXTURE_MAX_LEVEL, 1),
    (GL_TEXTURE_LOD_BIAS, 1),
    (GL_DEPTH_TEXTURE_MODE, 1),
    (GL_TEXTURE_COMPARE_MODE, 1),
    (GL_TEXTURE_COMPARE_FUNC, 1),
    (GL_GENERATE_MIPMAP, 1),
    (GL_TEXTURE_BORDER_COLOR, 4),
];

pub const POINT_PARAMETER: PnameTable = &[
    (GL_POINT_SIZE_MIN, 1),
    (GL_POINT_SIZE_MAX, 1),
    (GL_POINT_FADE_THRESHOLD_SIZE, 1),
    (GL_POINT_DISTANCE_ATTENUATION, 3),
];

/// The number of values `pname` takes in `table` (0: not a name of this family).
pub fn count(table: PnameTable, pname: u32) -> usize {
    table
        .iter()
        .find(|(p, _)| *p == pname)
        .map_or(0, |(_, n)| *n)
}

/// Whether a value of `pname` is an RGBA colour (integer queries map those linearly, spec
/// 6.1.2), for the glGet{Light,Material,TexEnv,TexParameter}iv queries.
pub fn is_color(pname: u32) -> bool {
    matches!(
        pname,
        GL_AMBIENT
            | GL_DIFFUSE
            | GL_SPECULAR
            | GL_EMISSION
            | GL_TEXTURE_ENV_COLOR
            | GL_TEXTURE_BORDER_COLOR
    )
}
