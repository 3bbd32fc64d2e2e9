//! Evaluator state (spec 5.1; table 6.26): the map control points (`EvalMaps`, in no
//! attribute group) and the map enables, grids and GL_AUTO_NORMAL (`EvalState`, GL_EVAL_BIT).

use crate::enums::*;

/// The nine map targets of each dimension, in enum order (GL_MAP1_COLOR_4 = 0x0D90 ...
/// GL_MAP1_VERTEX_4 = 0x0D98; GL_MAP2_* = 0x0DB0 ...).
pub const MAP1_TARGETS: [u32; 9] = [
    GL_MAP1_COLOR_4,
    GL_MAP1_INDEX,
    GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4,
    GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4,
];
pub const MAP2_TARGETS: [u32; 9] = [
    GL_MAP2_COLOR_4,
    GL_MAP2_INDEX,
    GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4,
    GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
];

/// Components per control point of the map at index i of `MAP1_TARGETS`/`MAP2_TARGETS`
/// (table 5.1).
pub const MAP_COMPONENTS: [usize; 9] = [4, 1, 3, 1, 2, 3, 4, 3, 4];

/// Initial value of each map's single control point (table 6.26: the current value defaults).
pub fn map_initial_point(i: usize) -> Vec<f64> {
    match i {
        0 => vec![1.0, 1.0, 1.0, 1.0],
        1 => vec![1.0],
        2 => vec![0.0, 0.0, 1.0],
        3 => vec![0.0],
        4 => vec![0.0, 0.0],
        5 => vec![0.0, 0.0, 0.0],
        6 => vec![0.0, 0.0, 0.0, 1.0],
        7 => vec![0.0, 0.0, 0.0],
        _ => vec![0.0, 0.0, 0.0, 1.0],
    }
}

/// A one-dimensional map: order 1, domain [0,1], one control point.
#[derive(Clone, Debug, PartialEq)]
pub struct Map1 {
    /// GL_ORDER.
    pub order: i32,
    /// GL_DOMAIN u1, u2.
    pub domain: [f64; 2],
    /// GL_COEFF: `order` points of `MAP_COMPONENTS` values, packed.
    pub points: Vec<f64>,
}

/// A two-dimensional map: orders 1,1, domain [0,1]x[0,1], one control point.
#[derive(Clone, Debug, PartialEq)]
pub struct Map2 {
    /// GL_ORDER u, v.
    pub order: [i32; 2],
    /// GL_DOMAIN u1, u2, v1, v2.
    pub domain: [f64; 4],
    /// GL_COEFF: uorder*vorder points of `MAP_COMPONENTS` values; control point R_ij (i along
    /// u, j along v) starts at `(i * vorder + j) * k`, the order glGetMap returns them in.
    pub points: Vec<f64>,
}

/// The control points of every map (not pushed by any attribute bit).
#[derive(Clone, Debug, PartialEq)]
pub struct EvalMaps {
    pub map1: [Map1; 9],
    pub map2: [Map2; 9],
}

impl Default for EvalMaps {
    fn default() -> Self {
        EvalMaps {
            map1: std::array::from_fn(|i| Map1 {
                order: 1,
                domain: [0.0, 1.0],
                points: map_initial_point(i),
            }),
            map2: std::array::from_fn(|i| Map2 {
                order: [1, 1],
                domain: [0.0, 1.0, 0.0, 1.0],
                points: map_initial_point(i),
            }),
        }
    }
}

/// GL_EVAL_BIT.
#[derive(Clone, Debug, PartialEq)]
pub struct EvalState {
    /// GL_MAP1_x enables, `MAP1_TARGETS` order: false.
    pub map1_enabled: [bool; 9],
    /// GL_MAP2_x enables: false.
    pub map2_enabled: [bool; 9],
    /// GL_MAP1_GRID_DOMAIN: 0, 1.
    pub grid1_domain: [f64; 2],
    /// GL_MAP1_GRID_SEGMENTS: 1.
    pub grid1_segments: i32,
    /// GL_MAP2_GRID_DOMAIN: 0,1,0,1.
    pub grid2_domain: [f64; 4],
    /// GL_MAP2_GRID_SEGMENTS: 1, 1.
    pub grid2_segments: [i32; 2],
    /// GL_AUTO_NORMAL: false.
    pub auto_normal: bool,
}

impl Default for EvalState {
    fn default() -> Self {
        EvalState {
            map1_enabled: [false; 9],
            map2_enabled: [false; 9],
            grid1_domain: [0.0, 1.0],
            grid1_segments: 1,
            grid2_domain: [0.0, 1.0, 0.0, 1.0],
            grid2_segments: [1, 1],
            auto_normal: false,
        }
    }
}
