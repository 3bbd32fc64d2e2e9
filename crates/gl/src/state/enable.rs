//! glEnable / glDisable / glIsEnabled and the client-state enables (spec 2.8, 6.1.1 and the
//! "enable" rows of tables 6.5-6.27). One table maps every capability to its flag, so the
//! three commands and glPushAttrib(GL_ENABLE_BIT) cannot disagree. Texture target and
//! texture generation enables address the active texture unit; the texture coordinate array
//! enable the client active unit.

use super::eval::{MAP1_TARGETS, MAP2_TARGETS};
use super::State;
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::types::ArrayKind;

/// Generates a lookup from a capability to its flag, for `&State` and for `&mut State`.
macro_rules! cap_table {
    ($name:ident, ($($r:tt)*)) => {
        /// The flag of server capability `cap` (None: not a capability, INVALID_ENUM).
        pub(crate) fn $name(s: $($r)* State, cap: u32) -> Option<$($r)* bool> {
            let u = s.texture.active;
            let map1 = MAP1_TARGETS.iter().position(|&m| m == cap);
            let map2 = MAP2_TARGETS.iter().position(|&m| m == cap);
            if let Some(i) = map1 {
                return Some($($r)* s.eval.map1_enabled[i]);
            }
            if let Some(i) = map2 {
                return Some($($r)* s.eval.map2_enabled[i]);
            }
            Some(match cap {
                GL_ALPHA_TEST => $($r)* s.color_ops.alpha_test,
                GL_AUTO_NORMAL => $($r)* s.eval.auto_normal,
                GL_BLEND => $($r)* s.color_ops.blend,
                c if (GL_CLIP_PLANE0..GL_CLIP_PLANE0 + 6).contains(&c) => {
                    $($r)* s.transform.clip_enabled[(c - GL_CLIP_PLANE0) as usize]
                }
                GL_COLOR_LOGIC_OP => $($r)* s.color_ops.color_logic_op,
                GL_INDEX_LOGIC_OP => $($r)* s.color_ops.index_logic_op,
                GL_COLOR_MATERIAL => $($r)* s.lighting.color_material,
                GL_CULL_FACE => $($r)* s.polygon.cull,
                GL_DEPTH_TEST => $($r)* s.depth.enabled,
                GL_DITHER => $($r)* s.color_ops.dither,
                GL_FOG => $($r)* s.fog.enabled,
                GL_COLOR_SUM => $($r)* s.fog.color_sum,
                c if (GL_LIGHT0..GL_LIGHT0 + 8).contains(&c) => {
                    $($r)* s.lighting.lights[(c - GL_LIGHT0) as usize].enabled
                }
                GL_LIGHTING => $($r)* s.lighting.enabled,
                GL_LINE_SMOOTH => $($r)* s.line.smooth,
                GL_LINE_STIPPLE => $($r)* s.line.stipple,
                GL_MULTISAMPLE => $($r)* s.multisample.multisample,
                GL_SAMPLE_ALPHA_TO_COVERAGE => $($r)* s.multisample.alpha_to_coverage,
                GL_SAMPLE_ALPHA_TO_ONE => $($r)* s.multisample.alpha_to_one,
                GL_SAMPLE_COVERAGE => $($r)* s.multisample.coverage,
                GL_NORMALIZE => $($r)* s.transform.normalize,
                GL_RESCALE_NORMAL => $($r)* s.transform.rescale_normal,
                GL_POINT_SMOOTH => $($r)* s.point.smooth,
                GL_POLYGON_OFFSET_FILL => $($r)* s.polygon.offset_fill,
                GL_POLYGON_OFFSET_LINE => $($r)* s.polygon.offset_line,
                GL_POLYGON_OFFSET_POINT => $($r)* s.polygon.offset_point,
                GL_POLYGON_SMOOTH => $($r)* s.polygon.smooth,
                GL_POLYGON_STIPPLE => $($r)* s.polygon.stipple,
                GL_SCISSOR_TEST => $($r)* s.scissor.enabled,
                GL_STENCIL_TEST => $($r)* s.stencil.enabled,
                GL_TEXTURE_1D => $($r)* s.texture.units[u].enabled_1d,
                GL_TEXTURE_2D => $($r)* s.texture.units[u].enabled_2d,
                GL_TEXTURE_3D => $($r)* s.texture.units[u].enabled_3d,
                GL_TEXTURE_CUBE_MAP => $($r)* s.texture.units[u].enabled_cube,
                GL_TEXTURE_GEN_S => $($r)* s.texture.units[u].gen[0].enabled,
                GL_TEXTURE_GEN_T => $($r)* s.texture.units[u].gen[1].enabled,
                GL_TEXTURE_GEN_R => $($r)* s.texture.units[u].gen[2].enabled,
                GL_TEXTURE_GEN_Q => $($r)* s.texture.units[u].gen[3].enabled,
                _ => return None,
            })
        }
    };
}

cap_table!(cap_ref, (&));
cap_table!(cap_mut, (&mut));

/// The array a client-state enum names (GL_TEXTURE_COORD_ARRAY: the client active unit).
pub(crate) fn client_cap(s: &State, array: u32) -> Option<ArrayKind> {
    Some(match array {
        GL_VERTEX_ARRAY => ArrayKind::Vertex,
        GL_NORMAL_ARRAY => ArrayKind::Normal,
        GL_COLOR_ARRAY => ArrayKind::Color,
        GL_SECONDARY_COLOR_ARRAY => ArrayKind::SecondaryColor,
        GL_INDEX_ARRAY => ArrayKind::Index,
        GL_FOG_COORD_ARRAY => ArrayKind::FogCoord,
        GL_EDGE_FLAG_ARRAY => ArrayKind::EdgeFlag,
        GL_TEXTURE_COORD_ARRAY => ArrayKind::TexCoord(s.arrays.client_active as u8),
        _ => return None,
    })
}

/// Every server capability that is not per texture unit, for GL_ENABLE_BIT.
pub(crate) fn global_caps() -> impl Iterator<Item = u32> {
    const CAPS: [u32; 29] = [
        GL_ALPHA_TEST,
        GL_COLOR_SUM,
        GL_AUTO_NORMAL,
        GL_BLEND,
        GL_COLOR_LOGIC_OP,
        GL_INDEX_LOGIC_OP,
        GL_COLOR_MATERIAL,
        GL_CULL_FACE,
        GL_DEPTH_TEST,
        GL_DITHER,
        GL_FOG,
        GL_LIGHTING,
        GL_LINE_SMOOTH,
        GL_LINE_STIPPLE,
        GL_MULTISAMPLE,
        GL_SAMPLE_ALPHA_TO_COVERAGE,
        GL_SAMPLE_ALPHA_TO_ONE,
        GL_SAMPLE_COVERAGE,
        GL_NORMALIZE,
        GL_RESCALE_NORMAL,
        GL_POINT_SMOOTH,
        GL_POLYGON_OFFSET_FILL,
        GL_POLYGON_OFFSET_LINE,
        GL_POLYGON_OFFSET_POINT,
        GL_POLYGON_SMOOTH,
        GL_POLYGON_STIPPLE,
        GL_SCISSOR_TEST,
        GL_STENCIL_TEST,
        GL_LIGHT0,
    ];
    CAPS.into_iter()
        .chain(GL_LIGHT0 + 1..GL_LIGHT0 + 8)
        .chain(GL_CLIP_PLANE0..GL_CLIP_PLANE0 + 6)
        .chain(MAP1_TARGETS)
        .chain(MAP2_TARGETS)
}

impl Context {
    /// glEnable/glDisable. The spec names the client arrays only for glEnableClientState,
    /// but Mesa (and the drivers of its time) also accept them here, and programs (piglit's
    /// line-flat-clip-color among them) rely on it, so they are set as glEnableClientState
    /// would.
    fn set_cap(&mut self, cap: u32, on: bool) {
        if cap_ref(&self.state, cap).is_none() && client_cap(&self.state, cap).is_some() {
            return self.set_client_cap(cap, on);
        }
        match cap_mut(&mut self.state, cap) {
            Some(f) => *f = on,
            None => return self.set_error(GlError::InvalidEnum),
        }
        if cap == GL_COLOR_MATERIAL {
            self.state.track_color_material();
        }
    }
    pub(crate) fn cmd_enable(&mut self, cap: u32) {
        self.set_cap(cap, true);
    }
    pub(crate) fn cmd_disable(&mut self, cap: u32) {
        self.set_cap(cap, false);
    }
    fn set_client_cap(&mut self, array: u32, on: bool) {
        match client_cap(&self.state, array) {
            Some(k) => self.state.arrays.get_mut(k).enabled = on,
            None => self.set_error(GlError::InvalidEnum),
        }
    }
    pub(crate) fn cmd_enable_client_state(&mut self, array: u32) {
        self.set_client_cap(array, true);
    }
    pub(crate) fn cmd_disable_client_state(&mut self, array: u32) {
        self.set_client_cap(array, false);
    }
    /// Spec 6.1.1: server capabilities and client arrays; anything else is INVALID_ENUM.
    pub(crate) fn cmd_is_enabled(&mut self, cap: u32) -> crate::types::Reply {
        use crate::types::Reply;
        if let Some(&v) = cap_ref(&self.state, cap) {
            return Reply::Bool(v);
        }
        if let Some(k) = client_cap(&self.state, cap) {
            return Reply::Bool(self.state.arrays.get(k).enabled);
        }
        self.set_error(GlError::InvalidEnum);
        Reply::Bool(false)
    }
}
