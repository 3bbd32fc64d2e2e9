//! All GL 1.5 state (spec chapter 6, tables 6.x), one module per attribute group.
//! Owner: state. Initial values follow the tables; setters (`cmds.rs`) validate and raise
//! the spec's errors; queries are in `get.rs`.
//!
//! Each struct is one attribute group (or one part of one), so that glPushAttrib /
//! glPopAttrib save and restore whole structs (spec 6.1.14). State that no attribute bit
//! saves (matrix stacks, evaluator control points) is kept apart.

mod array_cmds;
pub mod attrib;
mod cmds;
pub mod convert;
mod copy;
mod enable;
pub mod extensions;
mod get;
pub mod get_enum;
mod initial;
mod lighting_cmds;
mod stipple;
mod texenv_cmds;
pub mod value;

pub mod arrays;
pub mod current;
pub mod eval;
pub mod fog;
pub mod fragment;
pub mod framebuffer_ctl;
pub mod hint;
pub mod lighting;
pub mod pixel;
pub mod raster;
pub mod texture_unit;
pub mod transform;
pub mod viewport;

pub use arrays::{ArrayPointer, ArrayState};
pub use current::CurrentState;
pub use eval::{EvalMaps, EvalState};
pub use extensions::EXTENSIONS;
pub use fog::FogState;
pub use fragment::{ColorOpsState, DepthState, ScissorState, StencilState};
pub use framebuffer_ctl::{AccumState, ColorBufferCtl};
pub use hint::HintState;
pub use lighting::{Light, LightingState, Material};
pub use pixel::PixelModeState;
pub use raster::{LineState, MultisampleState, PointState, PolygonState, PolygonStipple};
pub use texture_unit::{TexEnv, TexGen, TextureState, TextureUnit};
pub use transform::{Mat4, Matrices, MatrixStack, TransformState};
pub use viewport::ViewportState;

use crate::enums::*;

/// The whole GL state of a context (except display lists, texture/buffer/query objects and
/// the selection/feedback machinery, which their owners keep).
#[derive(Clone, Debug, Default)]
pub struct State {
    /// GL_CURRENT_BIT (table 6.5).
    pub current: CurrentState,
    /// Matrix stacks (table 6.9), in no attribute group.
    pub matrices: Matrices,
    /// GL_TRANSFORM_BIT (table 6.9).
    pub transform: TransformState,
    /// GL_VIEWPORT_BIT (table 6.9).
    pub viewport: ViewportState,
    /// GL_LIGHTING_BIT (tables 6.10-6.12).
    pub lighting: LightingState,
    /// GL_POINT_BIT (table 6.13).
    pub point: PointState,
    /// GL_LINE_BIT (table 6.13).
    pub line: LineState,
    /// GL_POLYGON_BIT (table 6.13).
    pub polygon: PolygonState,
    /// GL_POLYGON_STIPPLE_BIT (table 6.13).
    pub polygon_stipple: PolygonStipple,
    /// GL_MULTISAMPLE_BIT (table 6.14).
    pub multisample: MultisampleState,
    /// GL_SCISSOR_BIT (table 6.19).
    pub scissor: ScissorState,
    /// GL_STENCIL_BUFFER_BIT (tables 6.19, 6.20).
    pub stencil: StencilState,
    /// GL_DEPTH_BUFFER_BIT (tables 6.19, 6.20).
    pub depth: DepthState,
    /// GL_COLOR_BUFFER_BIT, per-fragment part (table 6.19).
    pub color_ops: ColorOpsState,
    /// GL_COLOR_BUFFER_BIT, framebuffer part (table 6.20).
    pub color_buffer: ColorBufferCtl,
    /// GL_ACCUM_BUFFER_BIT (table 6.20).
    pub accum: AccumState,
    /// GL_FOG_BIT (table 6.10).
    pub fog: FogState,
    /// GL_HINT_BIT (table 6.27).
    pub hint: HintState,
    /// GL_PIXEL_MODE_BIT, read buffer and zoom (tables 6.20, 6.22).
    pub pixel_mode: PixelModeState,
    /// glPixelStore PACK_* modes (spec 4.3.2, table 6.21). Added by pixel; type in `pixel`.
    pub(crate) pack: crate::pixel::PixelStoreModes,
    /// glPixelStore UNPACK_* modes (spec 3.6.1, table 6.21). Added by pixel.
    pub(crate) unpack: crate::pixel::PixelStoreModes,
    /// glPixelTransfer state (spec 3.6.3, table 6.22), GL_PIXEL_MODE_BIT. Added by pixel.
    pub(crate) pixel_transfer: crate::pixel::PixelTransferModes,
    /// glPixelMap tables (spec 3.6.3, table 6.23), GL_PIXEL_MODE_BIT. Added by pixel.
    pub(crate) pixel_maps: crate::pixel::PixelMaps,
    /// GL_TEXTURE_BIT, unit state (tables 6.15, 6.18).
    pub texture: TextureState,
    /// GL_CLIENT_VERTEX_ARRAY_BIT (tables 6.6-6.8).
    pub arrays: ArrayState,
    /// GL_EVAL_BIT (table 6.26).
    pub eval: EvalState,
    /// Evaluator control points (table 6.26), in no attribute group.
    pub eval_maps: EvalMaps,
}

impl State {
    /// Sets viewport and scissor box to the window size (first make-current, spec 2.11.1).
    pub(crate) fn set_window_size(&mut self, w: i32, h: i32) {
        self.viewport.viewport = [0, 0, w, h];
        self.scissor.rect = [0, 0, w, h];
    }

    /// Sets GL_DRAW_BUFFER and GL_READ_BUFFER to their initial values for the first bound
    /// framebuffer (table 6.20: GL_BACK if it is double-buffered, else GL_FRONT).
    pub(crate) fn set_default_buffers(&mut self, double_buffered: bool) {
        let b = if double_buffered { GL_BACK } else { GL_FRONT };
        self.color_buffer.draw_buffer = b;
        self.pixel_mode.read_buffer = b;
    }

    /// The current matrix of GL_MATRIX_MODE (the texture mode addresses the active unit).
    pub fn current_matrix_stack(&self) -> &MatrixStack {
        match self.transform.matrix_mode {
            GL_PROJECTION => &self.matrices.projection,
            GL_TEXTURE => &self.matrices.texture[self.texture.active],
            _ => &self.matrices.modelview,
        }
    }

    pub fn current_matrix_stack_mut(&mut self) -> &mut MatrixStack {
        match self.transform.matrix_mode {
            GL_PROJECTION => &mut self.matrices.projection,
            GL_TEXTURE => &mut self.matrices.texture[self.texture.active],
            _ => &mut self.matrices.modelview,
        }
    }

    /// GL_COLOR_MATERIAL tracking (spec 2.14.3): while it is enabled, the material parameters
    /// named by glColorMaterial follow the current colour. Runs on glEnable(GL_COLOR_MATERIAL)
    /// and glColorMaterial; the vertex stage calls it when glColor changes the current colour
    /// (or reads the current colour in place of those parameters, which is equivalent).
    pub fn track_color_material(&mut self) {
        let l = &mut self.lighting;
        if !l.color_material {
            return;
        }
        let c = self.current.color;
        let faces: &[usize] = match l.color_material_face {
            GL_FRONT => &[0],
            GL_BACK => &[1],
            _ => &[0, 1],
        };
        for &f in faces {
            let m = &mut l.materials[f];
            match l.color_material_mode {
                GL_EMISSION => m.emission = c,
                GL_AMBIENT => m.ambient = c,
                GL_DIFFUSE => m.diffuse = c,
                GL_SPECULAR => m.specular = c,
                _ => {
                    m.ambient = c;
                    m.diffuse = c;
                }
            }
        }
    }

    /// The current modelview matrix.
    pub fn modelview(&self) -> &Mat4 {
        self.matrices.modelview.top()
    }

    /// The current projection matrix.
    pub fn projection(&self) -> &Mat4 {
        self.matrices.projection.top()
    }
}

#[cfg(test)]
mod tests;
