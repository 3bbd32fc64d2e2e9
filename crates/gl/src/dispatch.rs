//! Context::dispatch: the one match that routes each command to the module that executes it.
//! Generated once from the command list; each arm calls a `cmd_*` method defined in the
//! owning module's `cmds.rs`.

use crate::command::Command;
use crate::context::Context;
use crate::types::Reply;

impl Context {
    pub(crate) fn dispatch(&mut self, cmd: Command) -> Reply {
        match cmd {
            Command::Begin { mode } => {
                self.cmd_begin(mode);
                Reply::None
            }
            Command::End => {
                self.cmd_end();
                Reply::None
            }
            Command::Vertex { v } => {
                self.cmd_vertex(v);
                Reply::None
            }
            Command::Color { c } => {
                self.cmd_color(c);
                Reply::None
            }
            Command::SecondaryColor { c } => {
                self.cmd_secondary_color(c);
                Reply::None
            }
            Command::Normal { n } => {
                self.cmd_normal(n);
                Reply::None
            }
            Command::TexCoord { unit, t } => {
                self.cmd_tex_coord(unit, t);
                Reply::None
            }
            Command::MultiTexCoord { target, t } => {
                self.cmd_multi_tex_coord(target, t);
                Reply::None
            }
            Command::FogCoord { f } => {
                self.cmd_fog_coord(f);
                Reply::None
            }
            Command::EdgeFlag { flag } => {
                self.cmd_edge_flag(flag);
                Reply::None
            }
            Command::Index { i } => {
                self.cmd_index(i);
                Reply::None
            }
            Command::Rect { r } => {
                self.cmd_rect(r);
                Reply::None
            }
            Command::DrawArrays {
                mode,
                first,
                count,
                arrays,
            } => {
                self.cmd_draw_arrays(mode, first, count, arrays);
                Reply::None
            }
            Command::DrawElements {
                mode,
                count,
                indices,
                arrays,
            } => {
                self.cmd_draw_elements(mode, count, indices, arrays);
                Reply::None
            }
            Command::ArrayElement { i, arrays } => {
                self.cmd_array_element(i, arrays);
                Reply::None
            }
            Command::RasterPos { v } => {
                self.cmd_raster_pos(v);
                Reply::None
            }
            Command::WindowPos { v } => {
                self.cmd_window_pos(v);
                Reply::None
            }
            Command::NewList { list, mode } => {
                self.cmd_new_list(list, mode);
                Reply::None
            }
            Command::EndList => {
                self.cmd_end_list();
                Reply::None
            }
            Command::CallList { list } => {
                self.cmd_call_list(list);
                Reply::None
            }
            Command::CallLists { lists } => {
                self.cmd_call_lists(lists);
                Reply::None
            }
            Command::ListBase { base } => {
                self.cmd_list_base(base);
                Reply::None
            }
            Command::GenLists { range } => self.cmd_gen_lists(range),
            Command::DeleteLists { list, range } => {
                self.cmd_delete_lists(list, range);
                Reply::None
            }
            Command::IsList { list } => self.cmd_is_list(list),
            Command::RenderMode { mode } => self.cmd_render_mode(mode),
            Command::SelectBuffer { size } => {
                self.cmd_select_buffer(size);
                Reply::None
            }
            Command::FeedbackBuffer { size, kind } => {
                self.cmd_feedback_buffer(size, kind);
                Reply::None
            }
            Command::InitNames => {
                self.cmd_init_names();
                Reply::None
            }
            Command::LoadName { name } => {
                self.cmd_load_name(name);
                Reply::None
            }
            Command::PushName { name } => {
                self.cmd_push_name(name);
                Reply::None
            }
            Command::PopName => {
                self.cmd_pop_name();
                Reply::None
            }
            Command::PassThrough { token } => {
                self.cmd_pass_through(token);
                Reply::None
            }
            Command::Map1 {
                target,
                u1,
                u2,
                order,
                points,
            } => {
                self.cmd_map1(target, u1, u2, order, points);
                Reply::None
            }
            Command::Map2 {
                target,
                u1,
                u2,
                uorder,
                v1,
                v2,
                vorder,
                points,
            } => {
                self.cmd_map2(target, u1, u2, uorder, v1, v2, vorder, points);
                Reply::None
            }
            Command::MapGrid1 { n, u1, u2 } => {
                self.cmd_map_grid1(n, u1, u2);
                Reply::None
            }
            Command::MapGrid2 {
                un,
                u1,
                u2,
                vn,
                v1,
                v2,
            } => {
                self.cmd_map_grid2(un, u1, u2, vn, v1, v2);
                Reply::None
            }
            Command::EvalCoord1 { u } => {
                self.cmd_eval_coord1(u);
                Reply::None
            }
            Command::EvalCoord2 { u, v } => {
                self.cmd_eval_coord2(u, v);
                Reply::None
            }
            Command::EvalPoint1 { i } => {
                self.cmd_eval_point1(i);
                Reply::None
            }
            Command::EvalPoint2 { i, j } => {
                self.cmd_eval_point2(i, j);
                Reply::None
            }
            Command::EvalMesh1 { mode, i1, i2 } => {
                self.cmd_eval_mesh1(mode, i1, i2);
                Reply::None
            }
            Command::EvalMesh2 {
                mode,
                i1,
                i2,
                j1,
                j2,
            } => {
                self.cmd_eval_mesh2(mode, i1, i2, j1, j2);
                Reply::None
            }
            Command::Enable { cap } => {
                self.cmd_enable(cap);
                Reply::None
            }
            Command::Disable { cap } => {
                self.cmd_disable(cap);
                Reply::None
            }
            Command::EnableClientState { array } => {
                self.cmd_enable_client_state(array);
                Reply::None
            }
            Command::DisableClientState { array } => {
                self.cmd_disable_client_state(array);
                Reply::None
            }
            Command::MatrixMode { mode } => {
                self.cmd_matrix_mode(mode);
                Reply::None
            }
            Command::LoadIdentity => {
                self.cmd_load_identity();
                Reply::None
            }
            Command::LoadMatrix { m } => {
                self.cmd_load_matrix(m);
                Reply::None
            }
            Command::MultMatrix { m } => {
                self.cmd_mult_matrix(m);
                Reply::None
            }
            Command::LoadTransposeMatrix { m } => {
                self.cmd_load_transpose_matrix(m);
                Reply::None
            }
            Command::MultTransposeMatrix { m } => {
                self.cmd_mult_transpose_matrix(m);
                Reply::None
            }
            Command::Rotate { angle, x, y, z } => {
                self.cmd_rotate(angle, x, y, z);
                Reply::None
            }
            Command::Translate { x, y, z } => {
                self.cmd_translate(x, y, z);
                Reply::None
            }
            Command::Scale { x, y, z } => {
                self.cmd_scale(x, y, z);
                Reply::None
            }
            Command::Frustum { l, r, b, t, n, f } => {
                self.cmd_frustum(l, r, b, t, n, f);
                Reply::None
            }
            Command::Ortho { l, r, b, t, n, f } => {
                self.cmd_ortho(l, r, b, t, n, f);
                Reply::None
            }
            Command::PushMatrix => {
                self.cmd_push_matrix();
                Reply::None
            }
            Command::PopMatrix => {
                self.cmd_pop_matrix();
                Reply::None
            }
            Command::ActiveTexture { texture } => {
                self.cmd_active_texture(texture);
                Reply::None
            }
            Command::ClientActiveTexture { texture } => {
                self.cmd_client_active_texture(texture);
                Reply::None
            }
            Command::Viewport { x, y, w, h } => {
                self.cmd_viewport(x, y, w, h);
                Reply::None
            }
            Command::DepthRange { near, far } => {
                self.cmd_depth_range(near, far);
                Reply::None
            }
            Command::ClipPlane { plane, eq } => {
                self.cmd_clip_plane(plane, eq);
                Reply::None
            }
            Command::ShadeModel { mode } => {
                self.cmd_shade_model(mode);
                Reply::None
            }
            Command::FrontFace { mode } => {
                self.cmd_front_face(mode);
                Reply::None
            }
            Command::CullFace { mode } => {
                self.cmd_cull_face(mode);
                Reply::None
            }
            Command::PolygonMode { face, mode } => {
                self.cmd_polygon_mode(face, mode);
                Reply::None
            }
            Command::PolygonOffset { factor, units } => {
                self.cmd_polygon_offset(factor, units);
                Reply::None
            }
            Command::PolygonStipple { pattern } => {
                self.cmd_polygon_stipple(pattern);
                Reply::None
            }
            Command::LineWidth { width } => {
                self.cmd_line_width(width);
                Reply::None
            }
            Command::LineStipple { factor, pattern } => {
                self.cmd_line_stipple(factor, pattern);
                Reply::None
            }
            Command::PointSize { size } => {
                self.cmd_point_size(size);
                Reply::None
            }
            Command::PointParameter { pname, params } => {
                self.cmd_point_parameter(pname, params);
                Reply::None
            }
            Command::Light {
                light,
                pname,
                params,
            } => {
                self.cmd_light(light, pname, params);
                Reply::None
            }
            Command::LightModel { pname, params } => {
                self.cmd_light_model(pname, params);
                Reply::None
            }
            Command::Material {
                face,
                pname,
                params,
            } => {
                self.cmd_material(face, pname, params);
                Reply::None
            }
            Command::ColorMaterial { face, mode } => {
                self.cmd_color_material(face, mode);
                Reply::None
            }
            Command::Fog { pname, params } => {
                self.cmd_fog(pname, params);
                Reply::None
            }
            Command::Hint { target, mode } => {
                self.cmd_hint(target, mode);
                Reply::None
            }
            Command::TexEnv {
                target,
                pname,
                params,
            } => {
                self.cmd_tex_env(target, pname, params);
                Reply::None
            }
            Command::TexGen {
                coord,
                pname,
                params,
            } => {
                self.cmd_tex_gen(coord, pname, params);
                Reply::None
            }
            Command::Scissor { x, y, w, h } => {
                self.cmd_scissor(x, y, w, h);
                Reply::None
            }
            Command::AlphaFunc { func, reference } => {
                self.cmd_alpha_func(func, reference);
                Reply::None
            }
            Command::StencilFunc {
                func,
                reference,
                mask,
            } => {
                self.cmd_stencil_func(func, reference, mask);
                Reply::None
            }
            Command::StencilOp {
                sfail,
                dpfail,
                dppass,
            } => {
                self.cmd_stencil_op(sfail, dpfail, dppass);
                Reply::None
            }
            Command::StencilMask { mask } => {
                self.cmd_stencil_mask(mask);
                Reply::None
            }
            Command::DepthFunc { func } => {
                self.cmd_depth_func(func);
                Reply::None
            }
            Command::DepthMask { flag } => {
                self.cmd_depth_mask(flag);
                Reply::None
            }
            Command::BlendFunc { src, dst } => {
                self.cmd_blend_func(src, dst);
                Reply::None
            }
            Command::BlendFuncSeparate {
                src_rgb,
                dst_rgb,
                src_alpha,
                dst_alpha,
            } => {
                self.cmd_blend_func_separate(src_rgb, dst_rgb, src_alpha, dst_alpha);
                Reply::None
            }
            Command::BlendEquation { mode } => {
                self.cmd_blend_equation(mode);
                Reply::None
            }
            Command::BlendColor { c } => {
                self.cmd_blend_color(c);
                Reply::None
            }
            Command::LogicOp { op } => {
                self.cmd_logic_op(op);
                Reply::None
            }
            Command::ColorMask { r, g, b, a } => {
                self.cmd_color_mask(r, g, b, a);
                Reply::None
            }
            Command::IndexMask { mask } => {
                self.cmd_index_mask(mask);
                Reply::None
            }
            Command::ClearColor { c } => {
                self.cmd_clear_color(c);
                Reply::None
            }
            Command::ClearDepth { d } => {
                self.cmd_clear_depth(d);
                Reply::None
            }
            Command::ClearStencil { s } => {
                self.cmd_clear_stencil(s);
                Reply::None
            }
            Command::ClearIndex { i } => {
                self.cmd_clear_index(i);
                Reply::None
            }
            Command::ClearAccum { c } => {
                self.cmd_clear_accum(c);
                Reply::None
            }
            Command::DrawBuffer { buf } => {
                self.cmd_draw_buffer(buf);
                Reply::None
            }
            Command::ReadBuffer { buf } => {
                self.cmd_read_buffer(buf);
                Reply::None
            }
            Command::SampleCoverage { value, invert } => {
                self.cmd_sample_coverage(value, invert);
                Reply::None
            }
            Command::PushAttrib { mask } => {
                self.cmd_push_attrib(mask);
                Reply::None
            }
            Command::PopAttrib => {
                self.cmd_pop_attrib();
                Reply::None
            }
            Command::PushClientAttrib { mask } => {
                self.cmd_push_client_attrib(mask);
                Reply::None
            }
            Command::PopClientAttrib => {
                self.cmd_pop_client_attrib();
                Reply::None
            }
            Command::PixelStore { pname, param } => {
                self.cmd_pixel_store(pname, param);
                Reply::None
            }
            Command::PixelTransfer { pname, param } => {
                self.cmd_pixel_transfer(pname, param);
                Reply::None
            }
            Command::PixelZoom { x, y } => {
                self.cmd_pixel_zoom(x, y);
                Reply::None
            }
            Command::PixelMap { map, values } => {
                self.cmd_pixel_map(map, values);
                Reply::None
            }
            Command::VertexPointer {
                size,
                ty,
                stride,
                ptr,
            } => {
                self.cmd_vertex_pointer(size, ty, stride, ptr);
                Reply::None
            }
            Command::NormalPointer { ty, stride, ptr } => {
                self.cmd_normal_pointer(ty, stride, ptr);
                Reply::None
            }
            Command::ColorPointer {
                size,
                ty,
                stride,
                ptr,
            } => {
                self.cmd_color_pointer(size, ty, stride, ptr);
                Reply::None
            }
            Command::SecondaryColorPointer {
                size,
                ty,
                stride,
                ptr,
            } => {
                self.cmd_secondary_color_pointer(size, ty, stride, ptr);
                Reply::None
            }
            Command::IndexPointer { ty, stride, ptr } => {
                self.cmd_index_pointer(ty, stride, ptr);
                Reply::None
            }
            Command::TexCoordPointer {
                size,
                ty,
                stride,
                ptr,
            } => {
                self.cmd_tex_coord_pointer(size, ty, stride, ptr);
                Reply::None
            }
            Command::FogCoordPointer { ty, stride, ptr } => {
                self.cmd_fog_coord_pointer(ty, stride, ptr);
                Reply::None
            }
            Command::EdgeFlagPointer { stride, ptr } => {
                self.cmd_edge_flag_pointer(stride, ptr);
                Reply::None
            }
            Command::InterleavedArrays {
                format,
                stride,
                ptr,
            } => {
                self.cmd_interleaved_arrays(format, stride, ptr);
                Reply::None
            }
            Command::GetError => self.cmd_get_error(),
            Command::CallListsError { error } => {
                self.set_error(error);
                Reply::None
            }
            Command::ScalarFormError { .. } => {
                self.set_error(crate::error::GlError::InvalidEnum);
                Reply::None
            }
            Command::GetString { name } => self.cmd_get_string(name),
            Command::GetBooleanv { pname } => self.cmd_get_booleanv(pname),
            Command::GetIntegerv { pname } => self.cmd_get_integerv(pname),
            Command::GetFloatv { pname } => self.cmd_get_floatv(pname),
            Command::GetDoublev { pname } => self.cmd_get_doublev(pname),
            Command::IsEnabled { cap } => self.cmd_is_enabled(cap),
            Command::GetLight { light, pname } => self.cmd_get_light(light, pname),
            Command::GetMaterial { face, pname } => self.cmd_get_material(face, pname),
            Command::GetClipPlane { plane } => self.cmd_get_clip_plane(plane),
            Command::GetTexEnv { target, pname } => self.cmd_get_tex_env(target, pname),
            Command::GetTexGen { coord, pname } => self.cmd_get_tex_gen(coord, pname),
            Command::GetPixelMap { map } => self.cmd_get_pixel_map(map),
            Command::GetPolygonStipple { dest } => self.cmd_get_polygon_stipple(dest),
            Command::GetPointerv { pname } => self.cmd_get_pointerv(pname),
            Command::GetMap { target, query } => self.cmd_get_map(target, query),
            Command::Clear { mask } => {
                self.cmd_clear(mask);
                Reply::None
            }
            Command::Accum { op, value } => {
                self.cmd_accum(op, value);
                Reply::None
            }
            Command::Flush => {
                self.cmd_flush();
                Reply::None
            }
            Command::Finish => {
                self.cmd_finish();
                Reply::None
            }
            Command::Bitmap {
                w,
                h,
                xorig,
                yorig,
                xmove,
                ymove,
                data,
            } => {
                self.cmd_bitmap(w, h, xorig, yorig, xmove, ymove, data);
                Reply::None
            }
            Command::DrawPixels {
                w,
                h,
                format,
                ty,
                data,
            } => {
                self.cmd_draw_pixels(w, h, format, ty, data);
                Reply::None
            }
            Command::CopyPixels { x, y, w, h, ty } => {
                self.cmd_copy_pixels(x, y, w, h, ty);
                Reply::None
            }
            Command::ReadPixels {
                x,
                y,
                w,
                h,
                format,
                ty,
                dest,
            } => self.cmd_read_pixels(x, y, w, h, format, ty, dest),
            Command::TexParameter {
                target,
                pname,
                params,
            } => {
                self.cmd_tex_parameter(target, pname, params);
                Reply::None
            }
            Command::TexImage {
                target,
                level,
                internalformat,
                w,
                h,
                d,
                border,
                format,
                ty,
                data,
            } => {
                self.cmd_tex_image(
                    target,
                    level,
                    internalformat,
                    w,
                    h,
                    d,
                    border,
                    format,
                    ty,
                    data,
                );
                Reply::None
            }
            Command::TexSubImage {
                target,
                level,
                x,
                y,
                z,
                w,
                h,
                d,
                format,
                ty,
                data,
            } => {
                self.cmd_tex_sub_image(target, level, x, y, z, w, h, d, format, ty, data);
                Reply::None
            }
            Command::CopyTexImage {
                target,
                level,
                internalformat,
                x,
                y,
                w,
                h,
                border,
            } => {
                self.cmd_copy_tex_image(target, level, internalformat, x, y, w, h, border);
                Reply::None
            }
            Command::CopyTexSubImage {
                target,
                level,
                xoff,
                yoff,
                zoff,
                x,
                y,
                w,
                h,
            } => {
                self.cmd_copy_tex_sub_image(target, level, xoff, yoff, zoff, x, y, w, h);
                Reply::None
            }
            Command::CompressedTexImage {
                target,
                level,
                internalformat,
                w,
                h,
                d,
                border,
                data,
            } => {
                self.cmd_compressed_tex_image(target, level, internalformat, w, h, d, border, data);
                Reply::None
            }
            Command::CompressedTexSubImage {
                target,
                level,
                x,
                y,
                z,
                w,
                h,
                d,
                format,
                data,
            } => {
                self.cmd_compressed_tex_sub_image(target, level, x, y, z, w, h, d, format, data);
                Reply::None
            }
            Command::BindTexture { target, texture } => {
                self.cmd_bind_texture(target, texture);
                Reply::None
            }
            Command::GenTextures { n } => self.cmd_gen_textures(n),
            Command::DeleteTextures { textures } => {
                self.cmd_delete_textures(textures);
                Reply::None
            }
            Command::IsTexture { texture } => self.cmd_is_texture(texture),
            Command::AreTexturesResident { textures } => self.cmd_are_textures_resident(textures),
            Command::PrioritizeTextures {
                textures,
                priorities,
            } => {
                self.cmd_prioritize_textures(textures, priorities);
                Reply::None
            }
            Command::GetTexParameter { target, pname } => self.cmd_get_tex_parameter(target, pname),
            Command::GetTexLevelParameter {
                target,
                level,
                pname,
            } => self.cmd_get_tex_level_parameter(target, level, pname),
            Command::GetTexImage {
                target,
                level,
                format,
                ty,
                dest,
            } => self.cmd_get_tex_image(target, level, format, ty, dest),
            Command::GetCompressedTexImage { target, level } => {
                self.cmd_get_compressed_tex_image(target, level)
            }
            Command::BindBuffer { target, buffer } => {
                self.cmd_bind_buffer(target, buffer);
                Reply::None
            }
            Command::GenBuffers { n } => self.cmd_gen_buffers(n),
            Command::DeleteBuffers { buffers } => {
                self.cmd_delete_buffers(buffers);
                Reply::None
            }
            Command::IsBuffer { buffer } => self.cmd_is_buffer(buffer),
            Command::BufferData {
                target,
                size,
                data,
                usage,
            } => {
                self.cmd_buffer_data(target, size, data, usage);
                Reply::None
            }
            Command::BufferSubData {
                target,
                offset,
                data,
            } => {
                self.cmd_buffer_sub_data(target, offset, data);
                Reply::None
            }
            Command::GetBufferSubData {
                target,
                offset,
                size,
            } => self.cmd_get_buffer_sub_data(target, offset, size),
            Command::MapBuffer { target, access } => self.cmd_map_buffer(target, access),
            Command::UnmapBuffer { target } => self.cmd_unmap_buffer(target),
            Command::WriteMappedBuffer { target, data } => {
                self.cmd_write_mapped_buffer(target, data);
                Reply::None
            }
            Command::GetBufferParameter { target, pname } => {
                self.cmd_get_buffer_parameter(target, pname)
            }
            Command::GetBufferPointer { target, pname } => {
                self.cmd_get_buffer_pointer(target, pname)
            }
            Command::GenQueries { n } => self.cmd_gen_queries(n),
            Command::DeleteQueries { ids } => {
                self.cmd_delete_queries(ids);
                Reply::None
            }
            Command::IsQuery { id } => self.cmd_is_query(id),
            Command::BeginQuery { target, id } => {
                self.cmd_begin_query(target, id);
                Reply::None
            }
            Command::EndQuery { target } => {
                self.cmd_end_query(target);
                Reply::None
            }
            Command::GetQuery { target, pname } => self.cmd_get_query(target, pname),
            Command::GetQueryObject { id, pname } => self.cmd_get_query_object(id, pname),
        }
    }
}
