//! Hints (spec 5.6; table 6.27): the GL_HINT_BIT attribute group. All are GL_DONT_CARE.

use crate::enums::*;

#[derive(Clone, Debug, PartialEq)]
pub struct HintState {
    /// GL_PERSPECTIVE_CORRECTION_HINT.
    pub perspective_correction: u32,
    /// GL_POINT_SMOOTH_HINT.
    pub point_smooth: u32,
    /// GL_LINE_SMOOTH_HINT.
    pub line_smooth: u32,
    /// GL_POLYGON_SMOOTH_HINT.
    pub polygon_smooth: u32,
    /// GL_FOG_HINT.
    pub fog: u32,
    /// GL_GENERATE_MIPMAP_HINT.
    pub generate_mipmap: u32,
    /// GL_TEXTURE_COMPRESSION_HINT.
    pub texture_compression: u32,
}

impl Default for HintState {
    fn default() -> Self {
        HintState {
            perspective_correction: GL_DONT_CARE,
            point_smooth: GL_DONT_CARE,
            line_smooth: GL_DONT_CARE,
            polygon_smooth: GL_DONT_CARE,
            fog: GL_DONT_CARE,
            generate_mipmap: GL_DONT_CARE,
            texture_compression: GL_DONT_CARE,
        }
    }
}
