//! Fog (spec 3.10; table 6.10) and the colour sum enable (spec 3.9): GL_FOG_BIT.

use super::initial::with_initial_values;
use crate::enums::*;

with_initial_values! {
    #[derive(Clone, Debug, PartialEq)]
    pub struct FogState {
        /// GL_FOG: false.
        pub enabled: bool = false,
        /// GL_FOG_COLOR: 0,0,0,0 (clamped to [0,1]).
        pub color: [f32; 4] = [0.0; 4],
        /// GL_FOG_INDEX: 0.
        pub index: f32 = 0.0,
        /// GL_FOG_DENSITY: 1.
        pub density: f32 = 1.0,
        /// GL_FOG_START: 0.
        pub start: f32 = 0.0,
        /// GL_FOG_END: 1.
        pub end: f32 = 1.0,
        /// GL_FOG_MODE: GL_EXP.
        pub mode: u32 = GL_EXP,
        /// GL_FOG_COORD_SRC (1.4 GL_FOG_COORDINATE_SOURCE): GL_FRAGMENT_DEPTH.
        pub coord_src: u32 = GL_FRAGMENT_DEPTH,
        /// GL_COLOR_SUM (spec 3.9, table 6.10, pushed with GL_FOG_BIT): false.
        pub color_sum: bool = false,
    }
}
