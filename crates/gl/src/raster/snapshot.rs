//! The render-state snapshot of the GL state (spec 3.3-3.5, 4.1): which of `State`'s values
//! rasterization and the per-fragment operations read, as `RenderState` holds them.

use crate::enums::*;
use crate::render_state::{BlendState, FogState, RenderState, StencilState};
use crate::state::State;

impl RenderState {
    /// The snapshot of `s` (without framebuffer: see `set_framebuffer`).
    pub fn from_state(s: &State) -> RenderState {
        let ops = &s.color_ops;
        let (draw_front, draw_back) = match s.color_buffer.draw_buffer {
            GL_FRONT | GL_FRONT_LEFT => (true, false),
            GL_BACK | GL_BACK_LEFT => (false, true),
            // Table 4.4: LEFT is the front left and the back left buffer.
            GL_FRONT_AND_BACK | GL_LEFT => (true, true),
            _ => (false, false),
        };
        let st = &s.stencil;
        let fog = &s.fog;
        let mut tex_units = 0;
        for (i, u) in s.texture.units.iter().enumerate() {
            if u.enabled_1d || u.enabled_2d || u.enabled_3d || u.enabled_cube {
                tex_units |= 1 << i;
            }
        }
        RenderState {
            draw_front,
            draw_back,
            scissor: s.scissor.enabled.then_some(s.scissor.rect),
            alpha_test: ops
                .alpha_test
                .then_some((ops.alpha_func, ops.alpha_ref.clamp(0.0, 1.0))),
            stencil: st.enabled.then_some(StencilState {
                func: st.func,
                reference: st.reference,
                value_mask: st.value_mask,
                fail: st.fail,
                zfail: st.depth_fail,
                zpass: st.depth_pass,
                write_mask: st.writemask,
            }),
            depth_func: s.depth.enabled.then_some(s.depth.func),
            depth_mask: s.depth.writemask,
            blend: ops.blend.then_some(BlendState {
                src_rgb: ops.blend_src_rgb,
                dst_rgb: ops.blend_dst_rgb,
                src_alpha: ops.blend_src_alpha,
                dst_alpha: ops.blend_dst_alpha,
                equation: ops.blend_equation,
                color: ops.blend_color.map(|c| c.clamp(0.0, 1.0)),
            }),
            logic_op: ops.color_logic_op.then_some(ops.logic_op),
            color_mask: s.color_buffer.color_writemask,
            dither: ops.dither,
            polygon_stipple: s.polygon.stipple.then_some(s.polygon_stipple.rows),
            line_stipple: s.line.stipple.then_some((
                s.line.stipple_repeat.clamp(1, 256) as u32,
                s.line.stipple_pattern,
            )),
            line_width: s.line.width,
            point_smooth: s.point.smooth,
            line_smooth: s.line.smooth,
            // Spec 3.9: with lighting the sum is always applied (the secondary colour is zero
            // unless SEPARATE_SPECULAR_COLOR, so it is skipped then); without, GL_COLOR_SUM.
            color_sum: if s.lighting.enabled {
                s.lighting.color_control == GL_SEPARATE_SPECULAR_COLOR
            } else {
                s.fog.color_sum
            },
            fog: fog.enabled.then_some(FogState {
                mode: fog.mode,
                density: fog.density,
                start: fog.start,
                end: fog.end,
                color: fog.color.map(|c| c.clamp(0.0, 1.0)),
            }),
            tex_units,
            ..RenderState::default()
        }
    }
}
