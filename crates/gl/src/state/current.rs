//! Current values and the current raster position (spec 2.7, 2.13; table 6.5): the
//! GL_CURRENT_BIT attribute group. The vertex stage writes these (glColor, glNormal, ...,
//! glRasterPos); the state module reads them back for glGet and glPushAttrib.

use crate::limits::MAX_TEXTURE_UNITS;

#[derive(Clone, Debug, PartialEq)]
pub struct CurrentState {
    /// GL_CURRENT_COLOR: 1,1,1,1.
    pub color: [f32; 4],
    /// GL_CURRENT_SECONDARY_COLOR: 0,0,0,1.
    pub secondary_color: [f32; 4],
    /// GL_CURRENT_INDEX: 1.
    pub index: f32,
    /// GL_CURRENT_TEXTURE_COORDS per unit: 0,0,0,1.
    pub tex_coords: [[f32; 4]; MAX_TEXTURE_UNITS],
    /// GL_CURRENT_NORMAL: 0,0,1.
    pub normal: [f32; 3],
    /// GL_CURRENT_FOG_COORD: 0.
    pub fog_coord: f32,
    /// GL_EDGE_FLAG: true.
    pub edge_flag: bool,
    /// GL_CURRENT_RASTER_POSITION (window coordinates x, y, z and clip w): 0,0,0,1.
    pub raster_pos: [f32; 4],
    /// GL_CURRENT_RASTER_DISTANCE: 0.
    pub raster_distance: f32,
    /// GL_CURRENT_RASTER_COLOR: 1,1,1,1.
    pub raster_color: [f32; 4],
    /// GL_CURRENT_RASTER_SECONDARY_COLOR (1.4): 0,0,0,1.
    pub raster_secondary_color: [f32; 4],
    /// GL_CURRENT_RASTER_INDEX: 1.
    pub raster_index: f32,
    /// GL_CURRENT_RASTER_TEXTURE_COORDS per unit: 0,0,0,1.
    pub raster_tex_coords: [[f32; 4]; MAX_TEXTURE_UNITS],
    /// GL_CURRENT_RASTER_POSITION_VALID: true.
    pub raster_valid: bool,
}

impl Default for CurrentState {
    fn default() -> Self {
        CurrentState {
            color: [1.0; 4],
            secondary_color: [0.0, 0.0, 0.0, 1.0],
            index: 1.0,
            tex_coords: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            normal: [0.0, 0.0, 1.0],
            fog_coord: 0.0,
            edge_flag: true,
            raster_pos: [0.0, 0.0, 0.0, 1.0],
            raster_distance: 0.0,
            raster_color: [1.0; 4],
            raster_secondary_color: [0.0, 0.0, 0.0, 1.0],
            raster_index: 1.0,
            raster_tex_coords: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            raster_valid: true,
        }
    }
}
