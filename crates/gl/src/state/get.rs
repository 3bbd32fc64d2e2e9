//! glGet{Boolean,Integer,Float,Double}v (spec 6.1.1-6.1.2) for every pname of tables
//! 6.5-6.32, glGetError (2.5) and glGetString (6.1.11). Each pname yields its stored values
//! as `V`s, which the four commands convert as section 6.1.2 says. Capabilities are
//! queryable too (spec 6.1.1: "any of the enables"). State owned by other modules (display
//! lists, selection, buffer objects) is answered from their accessors.

use super::enable::{cap_ref, client_cap};
use super::transform::*;
use super::value::{fs, is, ns, one, V};
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::framebuffer::FramebufferConfig;
use crate::limits::*;
use crate::types::{ArrayKind, Reply};

fn mat(m: &Mat4) -> Vec<V> {
    fs(m.0)
}

fn b(x: bool) -> Vec<V> {
    one(V::B(x))
}
fn e(x: u32) -> Vec<V> {
    one(V::E(x))
}
fn i(x: i64) -> Vec<V> {
    one(V::I(x))
}
fn f(x: f32) -> Vec<V> {
    one(V::F(x as f64))
}

impl Context {
    /// The bound drawable's configuration (the default configuration when none is bound).
    pub(crate) fn fb_config(&self) -> FramebufferConfig {
        match &self.fb {
            Some(fb) => *fb.lock().unwrap_or_else(|e| e.into_inner()).config(),
            None => FramebufferConfig::default(),
        }
    }

    fn array_values(&self, kind: ArrayKind, what: u32) -> Vec<V> {
        let a = self.state.arrays.get(kind);
        match what {
            0 => i(a.size as i64),
            1 => e(a.ty),
            2 => i(a.stride as i64),
            _ => i(a.buffer as i64),
        }
    }

    /// The values of `pname`, or None when it is not a state variable (INVALID_ENUM).
    pub(crate) fn get_values(&self, pname: u32) -> Option<Vec<V>> {
        let s = &self.state;
        let unit = &s.texture.units[s.texture.active];
        let cu = s.current.clone();
        let ct = ArrayKind::TexCoord(s.arrays.client_active as u8);
        use ArrayKind as K;
        Some(match pname {
            // Table 6.5: current values.
            GL_CURRENT_COLOR => ns(cu.color),
            GL_CURRENT_SECONDARY_COLOR => ns(cu.secondary_color),
            GL_CURRENT_INDEX => f(cu.index),
            GL_CURRENT_TEXTURE_COORDS => fs(cu.tex_coords[s.texture.active]),
            GL_CURRENT_NORMAL => ns(cu.normal),
            GL_CURRENT_FOG_COORD => f(cu.fog_coord),
            GL_CURRENT_RASTER_POSITION => fs(cu.raster_pos),
            GL_CURRENT_RASTER_DISTANCE => f(cu.raster_distance),
            GL_CURRENT_RASTER_COLOR => ns(cu.raster_color),
            GL_CURRENT_RASTER_INDEX => f(cu.raster_index),
            GL_CURRENT_RASTER_TEXTURE_COORDS => fs(cu.raster_tex_coords[s.texture.active]),
            GL_CURRENT_RASTER_POSITION_VALID => b(cu.raster_valid),
            GL_EDGE_FLAG => b(cu.edge_flag),
            // Tables 6.6-6.8: vertex arrays and buffer bindings.
            GL_CLIENT_ACTIVE_TEXTURE => e(GL_TEXTURE0 + s.arrays.client_active as u32),
            GL_VERTEX_ARRAY_SIZE => self.array_values(K::Vertex, 0),
            GL_VERTEX_ARRAY_TYPE => self.array_values(K::Vertex, 1),
            GL_VERTEX_ARRAY_STRIDE => self.array_values(K::Vertex, 2),
            GL_VERTEX_ARRAY_BUFFER_BINDING => self.array_values(K::Vertex, 3),
            GL_NORMAL_ARRAY_TYPE => self.array_values(K::Normal, 1),
            GL_NORMAL_ARRAY_STRIDE => self.array_values(K::Normal, 2),
            GL_NORMAL_ARRAY_BUFFER_BINDING => self.array_values(K::Normal, 3),
            GL_FOG_COORD_ARRAY_TYPE => self.array_values(K::FogCoord, 1),
            GL_FOG_COORD_ARRAY_STRIDE => self.array_values(K::FogCoord, 2),
            GL_FOG_COORD_ARRAY_BUFFER_BINDING => self.array_values(K::FogCoord, 3),
            GL_COLOR_ARRAY_SIZE => self.array_values(K::Color, 0),
            GL_COLOR_ARRAY_TYPE => self.array_values(K::Color, 1),
            GL_COLOR_ARRAY_STRIDE => self.array_values(K::Color, 2),
            GL_COLOR_ARRAY_BUFFER_BINDING => self.array_values(K::Color, 3),
            GL_SECONDARY_COLOR_ARRAY_SIZE => self.array_values(K::SecondaryColor, 0),
            GL_SECONDARY_COLOR_ARRAY_TYPE => self.array_values(K::SecondaryColor, 1),
            GL_SECONDARY_COLOR_ARRAY_STRIDE => self.array_values(K::SecondaryColor, 2),
            GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING => self.array_values(K::SecondaryColor, 3),
            GL_INDEX_ARRAY_TYPE => self.array_values(K::Index, 1),
            GL_INDEX_ARRAY_STRIDE => self.array_values(K::Index, 2),
            GL_INDEX_ARRAY_BUFFER_BINDING => self.array_values(K::Index, 3),
            GL_TEXTURE_COORD_ARRAY_SIZE => self.array_values(ct, 0),
            GL_TEXTURE_COORD_ARRAY_TYPE => self.array_values(ct, 1),
            GL_TEXTURE_COORD_ARRAY_STRIDE => self.array_values(ct, 2),
            GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING => self.array_values(ct, 3),
            GL_EDGE_FLAG_ARRAY_STRIDE => self.array_values(K::EdgeFlag, 2),
            GL_EDGE_FLAG_ARRAY_BUFFER_BINDING => self.array_values(K::EdgeFlag, 3),
            GL_ARRAY_BUFFER_BINDING => i(s.arrays.array_buffer as i64),
            GL_ELEMENT_ARRAY_BUFFER_BINDING => i(s.arrays.element_array_buffer as i64),
            // Table 6.9: transformation.
            GL_MODELVIEW_MATRIX => mat(s.matrices.modelview.top()),
            GL_PROJECTION_MATRIX => mat(s.matrices.projection.top()),
            GL_TEXTURE_MATRIX => mat(s.matrices.texture[s.texture.active].top()),
            GL_TRANSPOSE_MODELVIEW_MATRIX => mat(&s.matrices.modelview.top().transpose()),
            GL_TRANSPOSE_PROJECTION_MATRIX => mat(&s.matrices.projection.top().transpose()),
            GL_TRANSPOSE_TEXTURE_MATRIX => {
                mat(&s.matrices.texture[s.texture.active].top().transpose())
            }
            GL_VIEWPORT => is(s.viewport.viewport),
            GL_DEPTH_RANGE => s.viewport.depth_range.iter().map(|&x| V::N(x)).collect(),
            GL_MODELVIEW_STACK_DEPTH => i(s.matrices.modelview.depth() as i64),
            GL_PROJECTION_STACK_DEPTH => i(s.matrices.projection.depth() as i64),
            GL_TEXTURE_STACK_DEPTH => i(s.matrices.texture[s.texture.active].depth() as i64),
            GL_MATRIX_MODE => e(s.transform.matrix_mode),
            // Table 6.10: colouring.
            GL_FOG_COLOR => ns(s.fog.color),
            GL_FOG_INDEX => f(s.fog.index),
            GL_FOG_DENSITY => f(s.fog.density),
            GL_FOG_START => f(s.fog.start),
            GL_FOG_END => f(s.fog.end),
            GL_FOG_MODE => e(s.fog.mode),
            GL_FOG_COORD_SRC => e(s.fog.coord_src),
            GL_SHADE_MODEL => e(s.lighting.shade_model),
            // Table 6.11: lighting.
            GL_COLOR_MATERIAL_PARAMETER => e(s.lighting.color_material_mode),
            GL_COLOR_MATERIAL_FACE => e(s.lighting.color_material_face),
            GL_LIGHT_MODEL_AMBIENT => ns(s.lighting.model_ambient),
            GL_LIGHT_MODEL_LOCAL_VIEWER => b(s.lighting.local_viewer),
            GL_LIGHT_MODEL_TWO_SIDE => b(s.lighting.two_side),
            GL_LIGHT_MODEL_COLOR_CONTROL => e(s.lighting.color_control),
            // Table 6.13: rasterization.
            GL_POINT_SIZE => f(s.point.size),
            GL_POINT_SIZE_MIN => f(s.point.size_min),
            GL_POINT_SIZE_MAX => f(s.point.size_max),
            GL_POINT_FADE_THRESHOLD_SIZE => f(s.point.fade_threshold),
            GL_POINT_DISTANCE_ATTENUATION => fs(s.point.distance_attenuation),
            GL_LINE_WIDTH => f(s.line.width),
            GL_LINE_STIPPLE_PATTERN => i(s.line.stipple_pattern as i64),
            GL_LINE_STIPPLE_REPEAT => i(s.line.stipple_repeat as i64),
            GL_CULL_FACE_MODE => e(s.polygon.cull_face),
            GL_FRONT_FACE => e(s.polygon.front_face),
            GL_POLYGON_MODE => vec![V::E(s.polygon.mode[0]), V::E(s.polygon.mode[1])],
            GL_POLYGON_OFFSET_FACTOR => f(s.polygon.offset_factor),
            GL_POLYGON_OFFSET_UNITS => f(s.polygon.offset_units),
            // Table 6.14: multisampling.
            GL_SAMPLE_COVERAGE_VALUE => f(s.multisample.coverage_value),
            GL_SAMPLE_COVERAGE_INVERT => b(s.multisample.coverage_invert),
            // Tables 6.15, 6.18: texture units.
            GL_TEXTURE_BINDING_1D => i(unit.binding_1d as i64),
            GL_TEXTURE_BINDING_2D => i(unit.binding_2d as i64),
            GL_TEXTURE_BINDING_3D => i(unit.binding_3d as i64),
            GL_TEXTURE_BINDING_CUBE_MAP => i(unit.binding_cube as i64),
            GL_ACTIVE_TEXTURE => e(GL_TEXTURE0 + s.texture.active as u32),
            // Table 6.19: pixel operations.
            GL_SCISSOR_BOX => is(s.scissor.rect),
            GL_ALPHA_TEST_FUNC => e(s.color_ops.alpha_func),
            GL_ALPHA_TEST_REF => one(V::N(s.color_ops.alpha_ref as f64)),
            GL_STENCIL_FUNC => e(s.stencil.func),
            GL_STENCIL_VALUE_MASK => one(V::U(s.stencil.value_mask)),
            GL_STENCIL_REF => {
                let max = (1i64 << self.fb_config().stencil_bits) - 1;
                i((s.stencil.reference as i64).clamp(0, max))
            }
            GL_STENCIL_FAIL => e(s.stencil.fail),
            GL_STENCIL_PASS_DEPTH_FAIL => e(s.stencil.depth_fail),
            GL_STENCIL_PASS_DEPTH_PASS => e(s.stencil.depth_pass),
            GL_DEPTH_FUNC => e(s.depth.func),
            GL_BLEND_SRC | GL_BLEND_SRC_RGB => e(s.color_ops.blend_src_rgb),
            GL_BLEND_DST | GL_BLEND_DST_RGB => e(s.color_ops.blend_dst_rgb),
            GL_BLEND_SRC_ALPHA => e(s.color_ops.blend_src_alpha),
            GL_BLEND_DST_ALPHA => e(s.color_ops.blend_dst_alpha),
            GL_BLEND_EQUATION => e(s.color_ops.blend_equation),
            GL_BLEND_COLOR => ns(s.color_ops.blend_color),
            GL_LOGIC_OP_MODE => e(s.color_ops.logic_op),
            // Table 6.20: framebuffer control.
            GL_DRAW_BUFFER => e(s.color_buffer.draw_buffer),
            GL_INDEX_WRITEMASK => one(V::U(s.color_buffer.index_writemask)),
            GL_COLOR_WRITEMASK => s.color_buffer.color_writemask.map(V::B).to_vec(),
            GL_DEPTH_WRITEMASK => b(s.depth.writemask),
            GL_STENCIL_WRITEMASK => one(V::U(s.stencil.writemask)),
            GL_COLOR_CLEAR_VALUE => ns(s.color_buffer.clear_color),
            GL_INDEX_CLEAR_VALUE => f(s.color_buffer.clear_index),
            GL_DEPTH_CLEAR_VALUE => one(V::N(s.depth.clear)),
            GL_STENCIL_CLEAR_VALUE => i(s.stencil.clear as i64),
            GL_ACCUM_CLEAR_VALUE => ns(s.accum.clear),
            // Tables 6.21-6.23: pixels.
            GL_ZOOM_X => f(s.pixel_mode.zoom_x),
            GL_ZOOM_Y => f(s.pixel_mode.zoom_y),
            GL_READ_BUFFER => e(s.pixel_mode.read_buffer),
            GL_MAP_COLOR => b(s.pixel_transfer.map_color),
            GL_MAP_STENCIL => b(s.pixel_transfer.map_stencil),
            GL_INDEX_SHIFT => i(s.pixel_transfer.index_shift as i64),
            GL_INDEX_OFFSET => i(s.pixel_transfer.index_offset as i64),
            p if crate::pixel::PixelStoreModes::set_of(p).is_some() => {
                let pack = crate::pixel::PixelStoreModes::set_of(p)
                    == Some(crate::pixel::store::StoreSet::Pack);
                let v = if pack { &s.pack } else { &s.unpack }.get(p)?;
                let boolean = [
                    GL_PACK_SWAP_BYTES,
                    GL_PACK_LSB_FIRST,
                    GL_UNPACK_SWAP_BYTES,
                    GL_UNPACK_LSB_FIRST,
                ];
                if boolean.contains(&p) {
                    b(v != 0)
                } else {
                    i(v as i64)
                }
            }
            p if s.pixel_transfer.get(p).is_some() => f(s.pixel_transfer.get(p)?),
            p if s.pixel_maps.size_of(p).is_some() => i(s.pixel_maps.size_of(p)? as i64),
            // Table 6.26: evaluators.
            GL_MAP1_GRID_DOMAIN => s.eval.grid1_domain.iter().map(|&x| V::F(x)).collect(),
            GL_MAP2_GRID_DOMAIN => s.eval.grid2_domain.iter().map(|&x| V::F(x)).collect(),
            GL_MAP1_GRID_SEGMENTS => i(s.eval.grid1_segments as i64),
            GL_MAP2_GRID_SEGMENTS => is(s.eval.grid2_segments),
            // Table 6.27: hints.
            GL_PERSPECTIVE_CORRECTION_HINT => e(s.hint.perspective_correction),
            GL_POINT_SMOOTH_HINT => e(s.hint.point_smooth),
            GL_LINE_SMOOTH_HINT => e(s.hint.line_smooth),
            GL_POLYGON_SMOOTH_HINT => e(s.hint.polygon_smooth),
            GL_FOG_HINT => e(s.hint.fog),
            GL_GENERATE_MIPMAP_HINT => e(s.hint.generate_mipmap),
            GL_TEXTURE_COMPRESSION_HINT => e(s.hint.texture_compression),
            // Tables 6.28-6.30: implementation-dependent values.
            GL_MAX_LIGHTS => i(MAX_LIGHTS as i64),
            GL_MAX_CLIP_PLANES => i(MAX_CLIP_PLANES as i64),
            GL_MAX_MODELVIEW_STACK_DEPTH => i(MAX_MODELVIEW_STACK_DEPTH as i64),
            GL_MAX_PROJECTION_STACK_DEPTH => i(MAX_PROJECTION_STACK_DEPTH as i64),
            GL_MAX_TEXTURE_STACK_DEPTH => i(MAX_TEXTURE_STACK_DEPTH as i64),
            GL_SUBPIXEL_BITS => i(SUBPIXEL_BITS as i64),
            GL_MAX_3D_TEXTURE_SIZE => i(MAX_3D_TEXTURE_SIZE as i64),
            GL_MAX_TEXTURE_SIZE => i(MAX_TEXTURE_SIZE as i64),
            GL_MAX_TEXTURE_LOD_BIAS => f(crate::limits::MAX_TEXTURE_LOD_BIAS),
            GL_MAX_CUBE_MAP_TEXTURE_SIZE => i(MAX_CUBE_MAP_TEXTURE_SIZE as i64),
            GL_MAX_PIXEL_MAP_TABLE => i(crate::limits::MAX_PIXEL_MAP_TABLE as i64),
            GL_MAX_NAME_STACK_DEPTH => i(MAX_NAME_STACK_DEPTH as i64),
            GL_MAX_LIST_NESTING => i(MAX_LIST_NESTING as i64),
            GL_MAX_EVAL_ORDER => i(MAX_EVAL_ORDER as i64),
            GL_MAX_VIEWPORT_DIMS => is(MAX_VIEWPORT_DIMS),
            GL_MAX_ATTRIB_STACK_DEPTH => i(MAX_ATTRIB_STACK_DEPTH as i64),
            GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => i(MAX_CLIENT_ATTRIB_STACK_DEPTH as i64),
            GL_AUX_BUFFERS => i(0),
            GL_RGBA_MODE => b(true),
            GL_INDEX_MODE => b(false),
            GL_DOUBLEBUFFER => b(self.fb_config().double_buffered),
            GL_STEREO => b(false),
            GL_ALIASED_POINT_SIZE_RANGE | GL_SMOOTH_POINT_SIZE_RANGE => fs(POINT_SIZE_RANGE),
            GL_SMOOTH_POINT_SIZE_GRANULARITY => f(POINT_SIZE_GRANULARITY),
            GL_ALIASED_LINE_WIDTH_RANGE | GL_SMOOTH_LINE_WIDTH_RANGE => fs(LINE_WIDTH_RANGE),
            GL_SMOOTH_LINE_WIDTH_GRANULARITY => f(LINE_WIDTH_GRANULARITY),
            GL_MAX_ELEMENTS_INDICES => i(MAX_ELEMENTS_INDICES as i64),
            GL_MAX_ELEMENTS_VERTICES => i(MAX_ELEMENTS_VERTICES as i64),
            GL_MAX_TEXTURE_UNITS => i(MAX_TEXTURE_UNITS as i64),
            GL_SAMPLE_BUFFERS | GL_SAMPLES => i(0),
            GL_NUM_COMPRESSED_TEXTURE_FORMATS => i(0),
            GL_COMPRESSED_TEXTURE_FORMATS => Vec::new(),
            // Table 6.31: framebuffer depths.
            GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS => i(8),
            GL_ALPHA_BITS => i(self.fb_config().alpha_bits as i64),
            GL_INDEX_BITS => i(0),
            GL_DEPTH_BITS => i(self.fb_config().depth_bits as i64),
            GL_STENCIL_BITS => i(self.fb_config().stencil_bits as i64),
            GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
                i(self.fb_config().accum_bits as i64)
            }
            // Table 6.32: miscellaneous.
            GL_ATTRIB_STACK_DEPTH => i(self.attrib_stack.len() as i64),
            GL_CLIENT_ATTRIB_STACK_DEPTH => i(self.client_attrib_stack.len() as i64),
            p => {
                if let Some(v) = self.other_owner_value(p) {
                    return Some(v);
                }
                if let Some(&v) = cap_ref(s, p) {
                    return Some(b(v));
                }
                let k = client_cap(s, p)?;
                b(s.arrays.get(k).enabled)
            }
        })
    }

    /// Table 6.32 state kept by other modules (display lists, selection and feedback).
    fn other_owner_value(&self, pname: u32) -> Option<Vec<V>> {
        let v = &self.vertex;
        Some(match pname {
            GL_LIST_BASE => i(self.lists.list_base() as i64),
            GL_LIST_INDEX => i(self.lists.list_index() as i64),
            GL_LIST_MODE => e(self.lists.list_mode()),
            GL_NAME_STACK_DEPTH => i(v.name_stack_depth() as i64),
            GL_RENDER_MODE => e(v.render_mode()),
            GL_SELECTION_BUFFER_SIZE => i(v.select_buffer_size() as i64),
            GL_FEEDBACK_BUFFER_SIZE => i(v.feedback_buffer().0 as i64),
            // Before the first glFeedbackBuffer the vertex stage holds 0, which is no valid
            // type; table 6.32's initial value is GL_2D.
            GL_FEEDBACK_BUFFER_TYPE => match v.feedback_buffer().1 {
                0 => e(GL_2D),
                k => e(k),
            },
            _ => return None,
        })
    }

    fn get_or_error(&mut self, pname: u32) -> Vec<V> {
        match self.get_values(pname) {
            Some(v) => v,
            None => {
                self.set_error(GlError::InvalidEnum);
                Vec::new()
            }
        }
    }

    /// The values of `pname` converted by `to` (spec 6.1.2) into the reply `reply`.
    fn get_as<T>(&mut self, pname: u32, to: fn(V) -> T, reply: fn(Vec<T>) -> Reply) -> Reply {
        reply(self.get_or_error(pname).into_iter().map(to).collect())
    }

    pub(crate) fn cmd_get_booleanv(&mut self, pname: u32) -> Reply {
        self.get_as(pname, V::to_bool, Reply::Bools)
    }
    pub(crate) fn cmd_get_integerv(&mut self, pname: u32) -> Reply {
        self.get_as(pname, V::to_int, Reply::Ints)
    }
    pub(crate) fn cmd_get_floatv(&mut self, pname: u32) -> Reply {
        self.get_as(pname, V::to_float, Reply::Floats)
    }
    pub(crate) fn cmd_get_doublev(&mut self, pname: u32) -> Reply {
        self.get_as(pname, V::to_double, Reply::Doubles)
    }

    /// Spec 2.5: returns the recorded error (GL_NO_ERROR if none) and clears it.
    pub(crate) fn cmd_get_error(&mut self) -> Reply {
        Reply::Uint(self.error.take().map_or(GL_NO_ERROR, |e| e.code()))
    }

    /// Spec 6.1.11.
    pub(crate) fn cmd_get_string(&mut self, name: u32) -> Reply {
        match name {
            GL_VENDOR => Reply::Str("softgl".into()),
            GL_RENDERER => Reply::Str(format!(
                "softgl ({}, {} threads)",
                simd::Level::current().name(),
                rayon::current_num_threads()
            )),
            GL_VERSION => Reply::Str("1.5 softgl 0.1.0".into()),
            GL_EXTENSIONS => Reply::Str(super::extensions::EXTENSIONS.join(" ")),
            _ => {
                self.set_error(GlError::InvalidEnum);
                Reply::None
            }
        }
    }
}
