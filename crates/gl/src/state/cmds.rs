//! The `state` setters called by `Context::dispatch` (spec chapters 2-5): matrices,
//! viewport, rasterization, per-fragment and framebuffer-control state, hints, fog and the
//! pixel modes. Each command validates first and changes nothing when it raises an error
//! (spec 2.5). Lighting, texture environment, vertex arrays, enables, queries and the
//! attribute stacks have files of their own.

use super::convert::{clamp1, clamp1d, clamp4, color_of, enum_of, scalar_of};
use super::transform::Mat4;
use crate::context::Context;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::limits::MAX_VIEWPORT_DIMS;
use crate::types::*;

/// Comparison functions of glAlphaFunc, glDepthFunc, glStencilFunc (spec 4.1.4-4.1.6).
pub(crate) fn is_compare_func(f: u32) -> bool {
    (GL_NEVER..=GL_ALWAYS).contains(&f)
}

fn is_stencil_op(op: u32) -> bool {
    matches!(
        op,
        GL_KEEP
            | GL_ZERO
            | GL_REPLACE
            | GL_INCR
            | GL_DECR
            | GL_INVERT
            | GL_INCR_WRAP
            | GL_DECR_WRAP
    )
}

fn is_face(f: u32) -> bool {
    matches!(f, GL_FRONT | GL_BACK | GL_FRONT_AND_BACK)
}

/// Blend factors (spec 4.1.8, table 4.2). GL 1.4 allows the colour factors on both sides;
/// GL_SRC_ALPHA_SATURATE only for the source.
fn is_blend_factor(f: u32, src: bool) -> bool {
    matches!(
        f,
        GL_ZERO
            | GL_ONE
            | GL_SRC_COLOR
            | GL_ONE_MINUS_SRC_COLOR
            | GL_DST_COLOR
            | GL_ONE_MINUS_DST_COLOR
            | GL_SRC_ALPHA
            | GL_ONE_MINUS_SRC_ALPHA
            | GL_DST_ALPHA
            | GL_ONE_MINUS_DST_ALPHA
            | GL_CONSTANT_COLOR
            | GL_ONE_MINUS_CONSTANT_COLOR
            | GL_CONSTANT_ALPHA
            | GL_ONE_MINUS_CONSTANT_ALPHA
    ) || (src && f == GL_SRC_ALPHA_SATURATE)
}

impl Context {
    /// A scalar-form parameter call naming a multi-valued pname (`Command::ScalarFormError`,
    /// spec 2.14.2): INVALID_ENUM. `material` only decides the Begin/End rule (the table).
    pub(crate) fn cmd_scalar_form_error(&mut self, _material: bool) {
        self.set_error(GlError::InvalidEnum);
    }
    /// Runs a fallible setter and records its error (spec 2.5).
    pub(crate) fn run(&mut self, f: impl FnOnce(&mut Self) -> GlResult) {
        if let Err(e) = f(self) {
            self.set_error(e);
        }
    }

    /// Applies `f` to the current matrix of GL_MATRIX_MODE.
    fn with_matrix(&mut self, f: impl FnOnce(&Mat4) -> Mat4) {
        let m = self.state.current_matrix_stack_mut().top_mut();
        *m = f(m);
    }

    pub(crate) fn cmd_matrix_mode(&mut self, mode: u32) {
        self.run(|c| {
            if !matches!(mode, GL_MODELVIEW | GL_PROJECTION | GL_TEXTURE) {
                return Err(GlError::InvalidEnum);
            }
            c.state.transform.matrix_mode = mode;
            Ok(())
        })
    }
    pub(crate) fn cmd_load_identity(&mut self) {
        self.with_matrix(|_| Mat4::IDENTITY);
    }
    pub(crate) fn cmd_load_matrix(&mut self, m: [f32; 16]) {
        self.with_matrix(|_| Mat4(m));
    }
    pub(crate) fn cmd_mult_matrix(&mut self, m: [f32; 16]) {
        self.with_matrix(|c| c.mul(&Mat4(m)));
    }
    pub(crate) fn cmd_load_transpose_matrix(&mut self, m: [f32; 16]) {
        self.with_matrix(|_| Mat4(m).transpose());
    }
    pub(crate) fn cmd_mult_transpose_matrix(&mut self, m: [f32; 16]) {
        self.with_matrix(|c| c.mul(&Mat4(m).transpose()));
    }
    pub(crate) fn cmd_rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        self.with_matrix(|c| c.mul(&Mat4::rotate(angle, x, y, z)));
    }
    pub(crate) fn cmd_translate(&mut self, x: f32, y: f32, z: f32) {
        self.with_matrix(|c| c.mul(&Mat4::translate(x, y, z)));
    }
    pub(crate) fn cmd_scale(&mut self, x: f32, y: f32, z: f32) {
        self.with_matrix(|c| c.mul(&Mat4::scale(x, y, z)));
    }
    /// Spec 2.11.2: INVALID_VALUE if n <= 0, f <= 0, l == r, b == t or n == f.
    pub(crate) fn cmd_frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
            return self.set_error(GlError::InvalidValue);
        }
        self.with_matrix(|c| c.mul(&Mat4::frustum(l, r, b, t, n, f)));
    }
    /// Spec 2.11.2: INVALID_VALUE if l == r, b == t or n == f.
    pub(crate) fn cmd_ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        if l == r || b == t || n == f {
            return self.set_error(GlError::InvalidValue);
        }
        self.with_matrix(|c| c.mul(&Mat4::ortho(l, r, b, t, n, f)));
    }
    pub(crate) fn cmd_push_matrix(&mut self) {
        if !self.state.current_matrix_stack_mut().push() {
            self.set_error(GlError::StackOverflow);
        }
    }
    pub(crate) fn cmd_pop_matrix(&mut self) {
        if !self.state.current_matrix_stack_mut().pop() {
            self.set_error(GlError::StackUnderflow);
        }
    }

    /// Spec 2.11.1: negative sizes are INVALID_VALUE; sizes clamp to GL_MAX_VIEWPORT_DIMS.
    pub(crate) fn cmd_viewport(&mut self, x: i32, y: i32, w: i32, h: i32) {
        if w < 0 || h < 0 {
            return self.set_error(GlError::InvalidValue);
        }
        self.state.viewport.viewport = [
            x,
            y,
            w.min(MAX_VIEWPORT_DIMS[0]),
            h.min(MAX_VIEWPORT_DIMS[1]),
        ];
    }
    pub(crate) fn cmd_depth_range(&mut self, near: f64, far: f64) {
        self.state.viewport.depth_range = [clamp1d(near, 0.0, 1.0), clamp1d(far, 0.0, 1.0)];
    }
    /// Spec 2.12: the plane is transformed by the inverse of the current modelview matrix.
    pub(crate) fn cmd_clip_plane(&mut self, plane: u32, eq: [f64; 4]) {
        let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        if i >= crate::limits::MAX_CLIP_PLANES {
            return self.set_error(GlError::InvalidEnum);
        }
        let inv = self.state.modelview().inverse_or_identity();
        self.state.transform.clip_planes[i] = inv.transform_row(eq);
    }

    pub(crate) fn cmd_shade_model(&mut self, mode: u32) {
        if !matches!(mode, GL_FLAT | GL_SMOOTH) {
            return self.set_error(GlError::InvalidEnum);
        }
        self.state.lighting.shade_model = mode;
    }
    pub(crate) fn cmd_front_face(&mut self, mode: u32) {
        if !matches!(mode, GL_CW | GL_CCW) {
            return self.set_error(GlError::InvalidEnum);
        }
        self.state.polygon.front_face = mode;
    }
    pub(crate) fn cmd_cull_face(&mut self, mode: u32) {
        if !is_face(mode) {
            return self.set_error(GlError::InvalidEnum);
        }
        self.state.polygon.cull_face = mode;
    }
    pub(crate) fn cmd_polygon_mode(&mut self, face: u32, mode: u32) {
        if !is_face(face) || !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
            return self.set_error(GlError::InvalidEnum);
        }
        let m = &mut self.state.polygon.mode;
        if face != GL_BACK {
            m[0] = mode;
        }
        if face != GL_FRONT {
            m[1] = mode;
        }
    }
    pub(crate) fn cmd_polygon_offset(&mut self, factor: f32, units: f32) {
        self.state.polygon.offset_factor = factor;
        self.state.polygon.offset_units = units;
    }
    /// Spec 3.5.2: the pattern is unpacked like a 32x32 bitmap under the unpack modes.
    /// `pattern` holds the client memory the C ABI copied (unpack_image_size bytes).
    pub(crate) fn cmd_polygon_stipple(&mut self, pattern: Pixels) {
        match super::stipple::unpack(&pattern.unpack, &pattern.bytes) {
            Some(rows) => self.state.polygon_stipple.rows = rows,
            None => self.set_error(GlError::InvalidOperation),
        }
    }
    pub(crate) fn cmd_line_width(&mut self, width: f32) {
        if width.is_nan() || width <= 0.0 {
            return self.set_error(GlError::InvalidValue);
        }
        self.state.line.width = width;
    }
    /// Spec 3.4.2: the repeat factor is clamped to [1, 256].
    pub(crate) fn cmd_line_stipple(&mut self, factor: i32, pattern: u16) {
        self.state.line.stipple_repeat = factor.clamp(1, 256);
        self.state.line.stipple_pattern = pattern;
    }
    pub(crate) fn cmd_point_size(&mut self, size: f32) {
        if size.is_nan() || size <= 0.0 {
            return self.set_error(GlError::InvalidValue);
        }
        self.state.point.size = size;
    }
    /// Spec 3.3: negative sizes and fade threshold are INVALID_VALUE.
    pub(crate) fn cmd_point_parameter(&mut self, pname: u32, params: Params) {
        self.run(|c| {
            let v = params.as_f32();
            let p = &mut c.state.point;
            let nonneg = |x: f32| {
                if x >= 0.0 {
                    Ok(x)
                } else {
                    Err(GlError::InvalidValue)
                }
            };
            match pname {
                GL_POINT_SIZE_MIN => p.size_min = nonneg(v[0])?,
                GL_POINT_SIZE_MAX => p.size_max = nonneg(v[0])?,
                GL_POINT_FADE_THRESHOLD_SIZE => p.fade_threshold = nonneg(v[0])?,
                GL_POINT_DISTANCE_ATTENUATION => p.distance_attenuation = [v[0], v[1], v[2]],
                _ => return Err(GlError::InvalidEnum),
            }
            Ok(())
        })
    }

    pub(crate) fn cmd_fog(&mut self, pname: u32, params: Params) {
        self.run(|c| {
            let f = &mut c.state.fog;
            match pname {
                GL_FOG_MODE => {
                    let m = enum_of(&params);
                    if !matches!(m, GL_LINEAR | GL_EXP | GL_EXP2) {
                        return Err(GlError::InvalidEnum);
                    }
                    f.mode = m;
                }
                GL_FOG_DENSITY => {
                    let d = scalar_of(&params);
                    if d.is_nan() || d < 0.0 {
                        return Err(GlError::InvalidValue);
                    }
                    f.density = d;
                }
                GL_FOG_START => f.start = scalar_of(&params),
                GL_FOG_END => f.end = scalar_of(&params),
                GL_FOG_INDEX => f.index = scalar_of(&params),
                GL_FOG_COLOR => f.color = clamp4(color_of(&params), 0.0, 1.0),
                GL_FOG_COORD_SRC => {
                    let m = enum_of(&params);
                    if !matches!(m, GL_FOG_COORD | GL_FRAGMENT_DEPTH) {
                        return Err(GlError::InvalidEnum);
                    }
                    f.coord_src = m;
                }
                _ => return Err(GlError::InvalidEnum),
            }
            Ok(())
        })
    }

    /// Spec 5.6.
    pub(crate) fn cmd_hint(&mut self, target: u32, mode: u32) {
        if !matches!(mode, GL_FASTEST | GL_NICEST | GL_DONT_CARE) {
            return self.set_error(GlError::InvalidEnum);
        }
        let h = &mut self.state.hint;
        let slot = match target {
            GL_PERSPECTIVE_CORRECTION_HINT => &mut h.perspective_correction,
            GL_POINT_SMOOTH_HINT => &mut h.point_smooth,
            GL_LINE_SMOOTH_HINT => &mut h.line_smooth,
            GL_POLYGON_SMOOTH_HINT => &mut h.polygon_smooth,
            GL_FOG_HINT => &mut h.fog,
            GL_GENERATE_MIPMAP_HINT => &mut h.generate_mipmap,
            GL_TEXTURE_COMPRESSION_HINT => &mut h.texture_compression,
            _ => return self.set_error(GlError::InvalidEnum),
        };
        *slot = mode;
    }

    pub(crate) fn cmd_scissor(&mut self, x: i32, y: i32, w: i32, h: i32) {
        if w < 0 || h < 0 {
            return self.set_error(GlError::InvalidValue);
        }
        self.state.scissor.rect = [x, y, w, h];
    }
    pub(crate) fn cmd_alpha_func(&mut self, func: u32, reference: f32) {
        if !is_compare_func(func) {
            return self.set_error(GlError::InvalidEnum);
        }
        self.state.color_ops.alpha_func = func;
        self.state.color_ops.alpha_ref = clamp1(reference, 0.0, 1.0);
    }
    pub(crate) fn cmd_stencil_func(&mut self, func: u32, reference: i32, mask: u32) {
        if !is_compare_func(func) {
            return self.set_error(GlError::InvalidEnum);
        }
        let s = &mut self.state.stencil;
        s.func = func;
        s.reference = reference;
        s.value_mask = mask;
    }
    pub(crate) fn cmd_stencil_op(&mut self, sfail: u32, dpfail: u32, dppass: u32) {
        if !is_stencil_op(sfail) || !is_stencil_op(dpfail) || !is_stencil_op(dppass) {
            return self.set_error(GlError::InvalidEnum);
        }
        let s = &mut self.state.stencil;
        s.fail = sfail;
        s.depth_fail = dpfail;
        s.depth_pass = dppass;
    }
    pub(crate) fn cmd_stencil_mask(&mut self, mask: u32) {
        self.state.stencil.writemask = mask;
    }
    pub(crate) fn cmd_depth_func(&mut self, func: u32) {
        if !is_compare_func(func) {
            return self.set_error(GlError::InvalidEnum);
        }
        self.state.depth.func = func;
    }
    pub(crate) fn cmd_depth_mask(&mut self, flag: bool) {
        self.state.depth.writemask = flag;
    }
    pub(crate) fn cmd_blend_func(&mut self, src: u32, dst: u32) {
        self.cmd_blend_func_separate(src, dst, src, dst);
    }
    pub(crate) fn cmd_blend_func_separate(
        &mut self,
        src_rgb: u32,
        dst_rgb: u32,
        src_alpha: u32,
        dst_alpha: u32,
    ) {
        if !is_blend_factor(src_rgb, true)
            || !is_blend_factor(src_alpha, true)
            || !is_blend_factor(dst_rgb, false)
            || !is_blend_factor(dst_alpha, false)
        {
            return self.set_error(GlError::InvalidEnum);
        }
        let o = &mut self.state.color_ops;
        o.blend_src_rgb = src_rgb;
        o.blend_dst_rgb = dst_rgb;
        o.blend_src_alpha = src_alpha;
        o.blend_dst_alpha = dst_alpha;
    }
    pub(crate) fn cmd_blend_equation(&mut self, mode: u32) {
        if !matches!(
            mode,
            GL_FUNC_ADD | GL_FUNC_SUBTRACT | GL_FUNC_REVERSE_SUBTRACT | GL_MIN | GL_MAX
        ) {
            return self.set_error(GlError::InvalidEnum);
        }
        self.state.color_ops.blend_equation = mode;
    }
    pub(crate) fn cmd_blend_color(&mut self, c: [f32; 4]) {
        self.state.color_ops.blend_color = clamp4(c, 0.0, 1.0);
    }
    pub(crate) fn cmd_logic_op(&mut self, op: u32) {
        if !(GL_CLEAR..=GL_SET).contains(&op) {
            return self.set_error(GlError::InvalidEnum);
        }
        self.state.color_ops.logic_op = op;
    }
    pub(crate) fn cmd_color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) {
        self.state.color_buffer.color_writemask = [r, g, b, a];
    }
    pub(crate) fn cmd_index_mask(&mut self, mask: u32) {
        self.state.color_buffer.index_writemask = mask;
    }
    pub(crate) fn cmd_clear_color(&mut self, c: [f32; 4]) {
        self.state.color_buffer.clear_color = clamp4(c, 0.0, 1.0);
    }
    pub(crate) fn cmd_clear_depth(&mut self, d: f64) {
        self.state.depth.clear = clamp1d(d, 0.0, 1.0);
    }
    pub(crate) fn cmd_clear_stencil(&mut self, s: i32) {
        self.state.stencil.clear = s;
    }
    /// Spec 4.2.3: the index is converted to fixed point with unspecified fractional
    /// precision; like Mesa, softgl keeps no fraction (and, with no index buffer, no mask).
    pub(crate) fn cmd_clear_index(&mut self, i: f32) {
        self.state.color_buffer.clear_index = if i.is_finite() { i.trunc() } else { 0.0 };
    }
    pub(crate) fn cmd_clear_accum(&mut self, c: [f32; 4]) {
        self.state.accum.clear = clamp4(c, -1.0, 1.0);
    }

    /// Whether the bound drawable is double-buffered (false when none is bound).
    pub(crate) fn fb_double_buffered(&self) -> bool {
        self.fb_config().double_buffered
    }

    /// Checks a colour buffer name (spec 4.2.1): unknown enums are INVALID_ENUM, buffers the
    /// drawable lacks (back buffer of a single-buffered drawable, right buffers, aux
    /// buffers) INVALID_OPERATION. `for_draw`: GL_NONE and GL_FRONT_AND_BACK are allowed
    /// (glDrawBuffer); glReadBuffer treats them as INVALID_ENUM (spec 4.3.2).
    fn check_color_buffer(&self, buf: u32, for_draw: bool) -> GlResult {
        let ok = match buf {
            GL_NONE | GL_FRONT_AND_BACK if !for_draw => return Err(GlError::InvalidEnum),
            GL_NONE | GL_FRONT | GL_FRONT_LEFT | GL_LEFT | GL_FRONT_AND_BACK => true,
            GL_BACK | GL_BACK_LEFT => self.fb_double_buffered(),
            GL_FRONT_RIGHT | GL_BACK_RIGHT | GL_RIGHT => false,
            b if (GL_AUX0..GL_AUX0 + 4).contains(&b) => false,
            _ => return Err(GlError::InvalidEnum),
        };
        if ok {
            Ok(())
        } else {
            Err(GlError::InvalidOperation)
        }
    }
    pub(crate) fn cmd_draw_buffer(&mut self, buf: u32) {
        self.run(|c| {
            c.check_color_buffer(buf, true)?;
            c.state.color_buffer.draw_buffer = buf;
            Ok(())
        })
    }
    pub(crate) fn cmd_read_buffer(&mut self, buf: u32) {
        self.run(|c| {
            c.check_color_buffer(buf, false)?;
            c.state.pixel_mode.read_buffer = buf;
            Ok(())
        })
    }
    pub(crate) fn cmd_sample_coverage(&mut self, value: f32, invert: bool) {
        self.state.multisample.coverage_value = clamp1(value, 0.0, 1.0);
        self.state.multisample.coverage_invert = invert;
    }

    /// Spec 3.6.1; the modes and their validation are `crate::pixel::PixelStoreModes`.
    pub(crate) fn cmd_pixel_store(&mut self, pname: u32, param: f32) {
        use crate::pixel::store::StoreSet;
        self.run(|c| match crate::pixel::PixelStoreModes::set_of(pname) {
            Some(StoreSet::Pack) => c.state.pack.set(pname, param),
            Some(StoreSet::Unpack) => c.state.unpack.set(pname, param),
            None => Err(GlError::InvalidEnum),
        })
    }
    pub(crate) fn cmd_pixel_transfer(&mut self, pname: u32, param: f32) {
        self.run(|c| c.state.pixel_transfer.set(pname, param))
    }
    pub(crate) fn cmd_pixel_zoom(&mut self, x: f32, y: f32) {
        self.state.pixel_mode.zoom_x = x;
        self.state.pixel_mode.zoom_y = y;
    }
    pub(crate) fn cmd_pixel_map(&mut self, map: u32, values: Shared<f32>) {
        self.run(|c| c.state.pixel_maps.set(map, &values))
    }
}
