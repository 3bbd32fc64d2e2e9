//! Rasterization state (spec 3.3-3.6; tables 6.13, 6.14): points, lines, polygons, polygon
//! stipple and multisampling. One struct per attribute group: GL_POINT_BIT, GL_LINE_BIT,
//! GL_POLYGON_BIT, GL_POLYGON_STIPPLE_BIT, GL_MULTISAMPLE_BIT.

use crate::enums::*;
use crate::limits::POINT_SIZE_RANGE;

/// GL_POINT_BIT (table 6.13, spec 3.3).
#[derive(Clone, Debug, PartialEq)]
pub struct PointState {
    /// GL_POINT_SIZE: 1.
    pub size: f32,
    /// GL_POINT_SMOOTH: false.
    pub smooth: bool,
    /// GL_POINT_SIZE_MIN: 0.
    pub size_min: f32,
    /// GL_POINT_SIZE_MAX: the implementation's maximum point size (1 in the tables' minimum).
    pub size_max: f32,
    /// GL_POINT_FADE_THRESHOLD_SIZE: 1.
    pub fade_threshold: f32,
    /// GL_POINT_DISTANCE_ATTENUATION a, b, c: 1,0,0.
    pub distance_attenuation: [f32; 3],
}

impl Default for PointState {
    fn default() -> Self {
        PointState {
            size: 1.0,
            smooth: false,
            size_min: 0.0,
            size_max: POINT_SIZE_RANGE[1],
            fade_threshold: 1.0,
            distance_attenuation: [1.0, 0.0, 0.0],
        }
    }
}

/// GL_LINE_BIT (table 6.13, spec 3.4).
#[derive(Clone, Debug, PartialEq)]
pub struct LineState {
    /// GL_LINE_WIDTH: 1.
    pub width: f32,
    /// GL_LINE_SMOOTH: false.
    pub smooth: bool,
    /// GL_LINE_STIPPLE (enable): false.
    pub stipple: bool,
    /// GL_LINE_STIPPLE_PATTERN: all ones (0xFFFF).
    pub stipple_pattern: u16,
    /// GL_LINE_STIPPLE_REPEAT: 1 (clamped to [1,256]).
    pub stipple_repeat: i32,
}

impl Default for LineState {
    fn default() -> Self {
        LineState {
            width: 1.0,
            smooth: false,
            stipple: false,
            stipple_pattern: 0xFFFF,
            stipple_repeat: 1,
        }
    }
}

/// GL_POLYGON_BIT (table 6.13, spec 3.5).
#[derive(Clone, Debug, PartialEq)]
pub struct PolygonState {
    /// GL_CULL_FACE (enable): false.
    pub cull: bool,
    /// GL_CULL_FACE_MODE: GL_BACK.
    pub cull_face: u32,
    /// GL_FRONT_FACE: GL_CCW.
    pub front_face: u32,
    /// GL_POLYGON_MODE front, back: GL_FILL, GL_FILL.
    pub mode: [u32; 2],
    /// GL_POLYGON_SMOOTH: false.
    pub smooth: bool,
    /// GL_POLYGON_STIPPLE (enable): false.
    pub stipple: bool,
    /// GL_POLYGON_OFFSET_FACTOR: 0.
    pub offset_factor: f32,
    /// GL_POLYGON_OFFSET_UNITS: 0.
    pub offset_units: f32,
    /// GL_POLYGON_OFFSET_POINT: false.
    pub offset_point: bool,
    /// GL_POLYGON_OFFSET_LINE: false.
    pub offset_line: bool,
    /// GL_POLYGON_OFFSET_FILL: false.
    pub offset_fill: bool,
}

impl Default for PolygonState {
    fn default() -> Self {
        PolygonState {
            cull: false,
            cull_face: GL_BACK,
            front_face: GL_CCW,
            mode: [GL_FILL, GL_FILL],
            smooth: false,
            stipple: false,
            offset_factor: 0.0,
            offset_units: 0.0,
            offset_point: false,
            offset_line: false,
            offset_fill: false,
        }
    }
}

/// GL_POLYGON_STIPPLE_BIT (table 6.13): the 32x32 stipple pattern as unpacked by
/// glPolygonStipple (spec 3.5.2), one u32 per row, row 0 at the bottom. `rows[y]` holds the
/// row's 32 bits with the pixel x mod 32 == 0 in bit 31 (the first bit of the unpacked
/// bitmap row). Initially all ones.
#[derive(Clone, Debug, PartialEq)]
pub struct PolygonStipple {
    pub rows: [u32; 32],
}

impl Default for PolygonStipple {
    fn default() -> Self {
        PolygonStipple {
            rows: [u32::MAX; 32],
        }
    }
}

impl PolygonStipple {
    /// Whether the fragment at window (x, y) passes the stipple (spec 3.5.2).
    pub fn passes(&self, x: i32, y: i32) -> bool {
        let row = self.rows[y.rem_euclid(32) as usize];
        (row >> (31 - x.rem_euclid(32))) & 1 != 0
    }
}

/// GL_MULTISAMPLE_BIT (table 6.14, spec 3.2.1). No multisample buffer exists
/// (GL_SAMPLE_BUFFERS is 0), so these only matter for queries.
#[derive(Clone, Debug, PartialEq)]
pub struct MultisampleState {
    /// GL_MULTISAMPLE: true.
    pub multisample: bool,
    /// GL_SAMPLE_ALPHA_TO_COVERAGE: false.
    pub alpha_to_coverage: bool,
    /// GL_SAMPLE_ALPHA_TO_ONE: false.
    pub alpha_to_one: bool,
    /// GL_SAMPLE_COVERAGE: false.
    pub coverage: bool,
    /// GL_SAMPLE_COVERAGE_VALUE: 1 (clamped to [0,1]).
    pub coverage_value: f32,
    /// GL_SAMPLE_COVERAGE_INVERT: false.
    pub coverage_invert: bool,
}

impl Default for MultisampleState {
    fn default() -> Self {
        MultisampleState {
            multisample: true,
            alpha_to_coverage: false,
            alpha_to_one: false,
            coverage: false,
            coverage_value: 1.0,
            coverage_invert: false,
        }
    }
}
