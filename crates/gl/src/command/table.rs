//! The command table: one row per GL command, the single source of the `Command` enum, its
//! GL name, its display-list behaviour (spec 5.4), the Begin/End rule (spec 2.6.3), whether it
//! answers the caller, `Context::dispatch`, and (through the enum's serde derive) its wire
//! encoding.
//!
//! A row reads
//!
//! ```text
//! Name { field: Type, ... } => handler, LIST, inside: BEGIN_END, reply: REPLY;
//! ```
//!
//! - `Name` is the GL command without its `gl` prefix and type suffix: the C ABI folds
//!   glColor3ub, glColor4fv, ... into `Color` (normalised by table 2.9).
//! - `handler` is the `Context` method that executes it, defined in the owning module's
//!   `cmds.rs`; it takes the fields in row order and returns `()` or a `Reply`.
//! - `LIST` is an expression of type [`ListMode`](super::ListMode) over the fields: `Compiled`
//!   (stored in a list being defined) or `Immediate` (spec 5.4's list of commands executed
//!   immediately while a list is compiled, and the proxy forms of glTexImage).
//! - `inside` is an expression over the fields: whether the command is allowed between
//!   glBegin and glEnd (spec 2.6.3; others raise INVALID_OPERATION there).
//! - `reply` says whether the caller waits for an answer (Get*, Is*, Gen*, RenderMode, ...):
//!   a remote client must make a round trip for exactly these.
//!
//! In the expressions the fields are bound by reference. Adding a GL command is one row here
//! plus its handler.

/// Calls the macro `$m` with every row of the table (the consumers are `define_commands!` in
//  `command/mod.rs` and `define_dispatch!` in `dispatch.rs`).
macro_rules! for_each_command {
    ($m:ident) => {
        $m! {
            Begin { mode: u32 } => cmd_begin, Compiled, inside: false, reply: false;
            End => cmd_end, Compiled, inside: true, reply: false;
            Vertex { v: [f32; 4] } => cmd_vertex, Compiled, inside: true, reply: false;
            Color { c: [f32; 4] } => cmd_color, Compiled, inside: true, reply: false;
            SecondaryColor { c: [f32; 3] } => cmd_secondary_color, Compiled, inside: true, reply: false;
            Normal { n: [f32; 3] } => cmd_normal, Compiled, inside: true, reply: false;
            TexCoord { unit: u32, t: [f32; 4] } => cmd_tex_coord, Compiled, inside: true, reply: false;
            MultiTexCoord {
                target: u32,
                t: [f32; 4],
            } => cmd_multi_tex_coord, Compiled, inside: true, reply: false;
            FogCoord { f: f32 } => cmd_fog_coord, Compiled, inside: true, reply: false;
            EdgeFlag { flag: bool } => cmd_edge_flag, Compiled, inside: true, reply: false;
            Index { i: f32 } => cmd_index, Compiled, inside: true, reply: false;
            Rect { r: [f32; 4] } => cmd_rect, Compiled, inside: false, reply: false;
            DrawArrays {
                mode: u32,
                first: i32,
                count: i32,
                arrays: ClientArrays,
            } => cmd_draw_arrays, Compiled, inside: false, reply: false;
            DrawElements {
                mode: u32,
                count: i32,
                indices: Indices,
                arrays: ClientArrays,
            } => cmd_draw_elements, Compiled, inside: false, reply: false;
            ArrayElement {
                i: i32,
                arrays: ClientArrays,
            } => cmd_array_element, Compiled, inside: true, reply: false;
            RasterPos { v: [f32; 4] } => cmd_raster_pos, Compiled, inside: false, reply: false;
            WindowPos { v: [f32; 3] } => cmd_window_pos, Compiled, inside: false, reply: false;
            NewList { list: u32, mode: u32 } => cmd_new_list, Immediate, inside: false, reply: false;
            EndList => cmd_end_list, Immediate, inside: false, reply: false;
            CallList { list: u32 } => cmd_call_list, Compiled, inside: true, reply: false;
            CallLists { lists: Shared<u32> } => cmd_call_lists, Compiled, inside: true, reply: false;
            ListBase { base: u32 } => cmd_list_base, Compiled, inside: false, reply: false;
            GenLists { range: i32 } => cmd_gen_lists, Immediate, inside: false, reply: true;
            DeleteLists {
                list: u32,
                range: i32,
            } => cmd_delete_lists, Immediate, inside: false, reply: false;
            IsList { list: u32 } => cmd_is_list, Immediate, inside: false, reply: true;
            RenderMode { mode: u32 } => cmd_render_mode, Immediate, inside: false, reply: true;
            SelectBuffer { size: i32 } => cmd_select_buffer, Immediate, inside: false, reply: false;
            FeedbackBuffer {
                size: i32,
                kind: u32,
            } => cmd_feedback_buffer, Immediate, inside: false, reply: false;
            InitNames => cmd_init_names, Compiled, inside: false, reply: false;
            LoadName { name: u32 } => cmd_load_name, Compiled, inside: false, reply: false;
            PushName { name: u32 } => cmd_push_name, Compiled, inside: false, reply: false;
            PopName => cmd_pop_name, Compiled, inside: false, reply: false;
            PassThrough { token: f32 } => cmd_pass_through, Compiled, inside: false, reply: false;
            Map1 {
                target: u32,
                u1: f64,
                u2: f64,
                order: i32,
                points: Shared<f64>,
            } => cmd_map1, Compiled, inside: false, reply: false;
            Map2 {
                target: u32,
                u1: f64,
                u2: f64,
                uorder: i32,
                v1: f64,
                v2: f64,
                vorder: i32,
                points: Shared<f64>,
            } => cmd_map2, Compiled, inside: false, reply: false;
            MapGrid1 { n: i32, u1: f64, u2: f64 } => cmd_map_grid1, Compiled, inside: false, reply: false;
            MapGrid2 {
                un: i32,
                u1: f64,
                u2: f64,
                vn: i32,
                v1: f64,
                v2: f64,
            } => cmd_map_grid2, Compiled, inside: false, reply: false;
            EvalCoord1 { u: f64 } => cmd_eval_coord1, Compiled, inside: true, reply: false;
            EvalCoord2 { u: f64, v: f64 } => cmd_eval_coord2, Compiled, inside: true, reply: false;
            EvalPoint1 { i: i32 } => cmd_eval_point1, Compiled, inside: true, reply: false;
            EvalPoint2 { i: i32, j: i32 } => cmd_eval_point2, Compiled, inside: true, reply: false;
            EvalMesh1 {
                mode: u32,
                i1: i32,
                i2: i32,
            } => cmd_eval_mesh1, Compiled, inside: false, reply: false;
            EvalMesh2 {
                mode: u32,
                i1: i32,
                i2: i32,
                j1: i32,
                j2: i32,
            } => cmd_eval_mesh2, Compiled, inside: false, reply: false;
            Enable { cap: u32 } => cmd_enable, Compiled, inside: false, reply: false;
            Disable { cap: u32 } => cmd_disable, Compiled, inside: false, reply: false;
            EnableClientState {
                array: u32,
            } => cmd_enable_client_state, Immediate, inside: false, reply: false;
            DisableClientState {
                array: u32,
            } => cmd_disable_client_state, Immediate, inside: false, reply: false;
            MatrixMode { mode: u32 } => cmd_matrix_mode, Compiled, inside: false, reply: false;
            LoadIdentity => cmd_load_identity, Compiled, inside: false, reply: false;
            LoadMatrix { m: [f32; 16] } => cmd_load_matrix, Compiled, inside: false, reply: false;
            MultMatrix { m: [f32; 16] } => cmd_mult_matrix, Compiled, inside: false, reply: false;
            LoadTransposeMatrix {
                m: [f32; 16],
            } => cmd_load_transpose_matrix, Compiled, inside: false, reply: false;
            MultTransposeMatrix {
                m: [f32; 16],
            } => cmd_mult_transpose_matrix, Compiled, inside: false, reply: false;
            Rotate {
                angle: f32,
                x: f32,
                y: f32,
                z: f32,
            } => cmd_rotate, Compiled, inside: false, reply: false;
            Translate { x: f32, y: f32, z: f32 } => cmd_translate, Compiled, inside: false, reply: false;
            Scale { x: f32, y: f32, z: f32 } => cmd_scale, Compiled, inside: false, reply: false;
            Frustum {
                l: f64,
                r: f64,
                b: f64,
                t: f64,
                n: f64,
                f: f64,
            } => cmd_frustum, Compiled, inside: false, reply: false;
            Ortho {
                l: f64,
                r: f64,
                b: f64,
                t: f64,
                n: f64,
                f: f64,
            } => cmd_ortho, Compiled, inside: false, reply: false;
            PushMatrix => cmd_push_matrix, Compiled, inside: false, reply: false;
            PopMatrix => cmd_pop_matrix, Compiled, inside: false, reply: false;
            ActiveTexture { texture: u32 } => cmd_active_texture, Compiled, inside: false, reply: false;
            ClientActiveTexture {
                texture: u32,
            } => cmd_client_active_texture, Immediate, inside: false, reply: false;
            Viewport {
                x: i32,
                y: i32,
                w: i32,
                h: i32,
            } => cmd_viewport, Compiled, inside: false, reply: false;
            DepthRange { near: f64, far: f64 } => cmd_depth_range, Compiled, inside: false, reply: false;
            ClipPlane { plane: u32, eq: [f64; 4] } => cmd_clip_plane, Compiled, inside: false, reply: false;
            ShadeModel { mode: u32 } => cmd_shade_model, Compiled, inside: false, reply: false;
            FrontFace { mode: u32 } => cmd_front_face, Compiled, inside: false, reply: false;
            CullFace { mode: u32 } => cmd_cull_face, Compiled, inside: false, reply: false;
            PolygonMode { face: u32, mode: u32 } => cmd_polygon_mode, Compiled, inside: false, reply: false;
            PolygonOffset {
                factor: f32,
                units: f32,
            } => cmd_polygon_offset, Compiled, inside: false, reply: false;
            PolygonStipple {
                pattern: Pixels,
            } => cmd_polygon_stipple, Compiled, inside: false, reply: false;
            LineWidth { width: f32 } => cmd_line_width, Compiled, inside: false, reply: false;
            LineStipple {
                factor: i32,
                pattern: u16,
            } => cmd_line_stipple, Compiled, inside: false, reply: false;
            PointSize { size: f32 } => cmd_point_size, Compiled, inside: false, reply: false;
            PointParameter {
                pname: u32,
                params: Params,
            } => cmd_point_parameter, Compiled, inside: false, reply: false;
            Light {
                light: u32,
                pname: u32,
                params: Params,
            } => cmd_light, Compiled, inside: false, reply: false;
            LightModel {
                pname: u32,
                params: Params,
            } => cmd_light_model, Compiled, inside: false, reply: false;
            Material {
                face: u32,
                pname: u32,
                params: Params,
            } => cmd_material, Compiled, inside: true, reply: false;
            ColorMaterial {
                face: u32,
                mode: u32,
            } => cmd_color_material, Compiled, inside: false, reply: false;
            Fog { pname: u32, params: Params } => cmd_fog, Compiled, inside: false, reply: false;
            Hint { target: u32, mode: u32 } => cmd_hint, Compiled, inside: false, reply: false;
            TexEnv {
                target: u32,
                pname: u32,
                params: Params,
            } => cmd_tex_env, Compiled, inside: false, reply: false;
            TexGen {
                coord: u32,
                pname: u32,
                params: Params,
            } => cmd_tex_gen, Compiled, inside: false, reply: false;
            Scissor {
                x: i32,
                y: i32,
                w: i32,
                h: i32,
            } => cmd_scissor, Compiled, inside: false, reply: false;
            AlphaFunc {
                func: u32,
                reference: f32,
            } => cmd_alpha_func, Compiled, inside: false, reply: false;
            StencilFunc {
                func: u32,
                reference: i32,
                mask: u32,
            } => cmd_stencil_func, Compiled, inside: false, reply: false;
            StencilOp {
                sfail: u32,
                dpfail: u32,
                dppass: u32,
            } => cmd_stencil_op, Compiled, inside: false, reply: false;
            StencilMask { mask: u32 } => cmd_stencil_mask, Compiled, inside: false, reply: false;
            DepthFunc { func: u32 } => cmd_depth_func, Compiled, inside: false, reply: false;
            DepthMask { flag: bool } => cmd_depth_mask, Compiled, inside: false, reply: false;
            BlendFunc { src: u32, dst: u32 } => cmd_blend_func, Compiled, inside: false, reply: false;
            BlendFuncSeparate {
                src_rgb: u32,
                dst_rgb: u32,
                src_alpha: u32,
                dst_alpha: u32,
            } => cmd_blend_func_separate, Compiled, inside: false, reply: false;
            BlendEquation { mode: u32 } => cmd_blend_equation, Compiled, inside: false, reply: false;
            BlendColor { c: [f32; 4] } => cmd_blend_color, Compiled, inside: false, reply: false;
            LogicOp { op: u32 } => cmd_logic_op, Compiled, inside: false, reply: false;
            ColorMask {
                r: bool,
                g: bool,
                b: bool,
                a: bool,
            } => cmd_color_mask, Compiled, inside: false, reply: false;
            IndexMask { mask: u32 } => cmd_index_mask, Compiled, inside: false, reply: false;
            ClearColor { c: [f32; 4] } => cmd_clear_color, Compiled, inside: false, reply: false;
            ClearDepth { d: f64 } => cmd_clear_depth, Compiled, inside: false, reply: false;
            ClearStencil { s: i32 } => cmd_clear_stencil, Compiled, inside: false, reply: false;
            ClearIndex { i: f32 } => cmd_clear_index, Compiled, inside: false, reply: false;
            ClearAccum { c: [f32; 4] } => cmd_clear_accum, Compiled, inside: false, reply: false;
            DrawBuffer { buf: u32 } => cmd_draw_buffer, Compiled, inside: false, reply: false;
            ReadBuffer { buf: u32 } => cmd_read_buffer, Compiled, inside: false, reply: false;
            SampleCoverage {
                value: f32,
                invert: bool,
            } => cmd_sample_coverage, Compiled, inside: false, reply: false;
            PushAttrib { mask: u32 } => cmd_push_attrib, Compiled, inside: false, reply: false;
            PopAttrib => cmd_pop_attrib, Compiled, inside: false, reply: false;
            PushClientAttrib {
                mask: u32,
            } => cmd_push_client_attrib, Immediate, inside: false, reply: false;
            PopClientAttrib => cmd_pop_client_attrib, Immediate, inside: false, reply: false;
            PixelStore {
                pname: u32,
                param: f32,
            } => cmd_pixel_store, Immediate, inside: false, reply: false;
            PixelTransfer {
                pname: u32,
                param: f32,
            } => cmd_pixel_transfer, Compiled, inside: false, reply: false;
            PixelZoom { x: f32, y: f32 } => cmd_pixel_zoom, Compiled, inside: false, reply: false;
            PixelMap { map: u32, values: Shared<f32> } => cmd_pixel_map, Compiled, inside: false, reply: false;
            VertexPointer {
                size: i32,
                ty: u32,
                stride: i32,
                offset: u64,
            } => cmd_vertex_pointer, Immediate, inside: false, reply: false;
            NormalPointer {
                ty: u32,
                stride: i32,
                offset: u64,
            } => cmd_normal_pointer, Immediate, inside: false, reply: false;
            ColorPointer {
                size: i32,
                ty: u32,
                stride: i32,
                offset: u64,
            } => cmd_color_pointer, Immediate, inside: false, reply: false;
            SecondaryColorPointer {
                size: i32,
                ty: u32,
                stride: i32,
                offset: u64,
            } => cmd_secondary_color_pointer, Immediate, inside: false, reply: false;
            IndexPointer {
                ty: u32,
                stride: i32,
                offset: u64,
            } => cmd_index_pointer, Immediate, inside: false, reply: false;
            TexCoordPointer {
                size: i32,
                ty: u32,
                stride: i32,
                offset: u64,
            } => cmd_tex_coord_pointer, Immediate, inside: false, reply: false;
            FogCoordPointer {
                ty: u32,
                stride: i32,
                offset: u64,
            } => cmd_fog_coord_pointer, Immediate, inside: false, reply: false;
            EdgeFlagPointer {
                stride: i32,
                offset: u64,
            } => cmd_edge_flag_pointer, Immediate, inside: false, reply: false;
            InterleavedArrays {
                format: u32,
                stride: i32,
                offset: u64,
            } => cmd_interleaved_arrays, Immediate, inside: false, reply: false;
            GetError => cmd_get_error, Immediate, inside: false, reply: true;
            /// An error the C ABI found in the arguments of glCallLists (a negative n or an unknown
            /// type: it must decode the names itself). It stands for the failed glCallLists: allowed
            /// between Begin and End and compiled into display lists, so that in GL_COMPILE mode the
            /// error is raised when the list runs (spec 5.4), not at compile time.
            CallListsError { error: GlError } => cmd_call_lists_error, Compiled, inside: true, reply: false;
            /// A scalar-form parameter call (glLightf, glMaterialf, glTexGenf, glTexParameterf, ...)
            /// naming a multi-valued pname: INVALID_ENUM (spec 2.14.2). Only the C ABI knows which
            /// form was called, so it sends this in place of the failed call: the Begin/End rule
            /// (spec 2.6.3) comes first, as for the command it stands for (`material`: Material is
            /// allowed between Begin and End), and a list being compiled holds it and raises the
            /// error when the list runs (spec 5.4), not at compile time.
            ScalarFormError {
                material: bool,
            } => cmd_scalar_form_error, Compiled, inside: *material, reply: false;
            GetString { name: u32 } => cmd_get_string, Immediate, inside: false, reply: true;
            GetBooleanv { pname: u32 } => cmd_get_booleanv, Immediate, inside: false, reply: true;
            GetIntegerv { pname: u32 } => cmd_get_integerv, Immediate, inside: false, reply: true;
            GetFloatv { pname: u32 } => cmd_get_floatv, Immediate, inside: false, reply: true;
            GetDoublev { pname: u32 } => cmd_get_doublev, Immediate, inside: false, reply: true;
            IsEnabled { cap: u32 } => cmd_is_enabled, Immediate, inside: false, reply: true;
            GetLight { light: u32, pname: u32 } => cmd_get_light, Immediate, inside: false, reply: true;
            GetMaterial {
                face: u32,
                pname: u32,
            } => cmd_get_material, Immediate, inside: false, reply: true;
            GetClipPlane { plane: u32 } => cmd_get_clip_plane, Immediate, inside: false, reply: true;
            GetTexEnv { target: u32, pname: u32 } => cmd_get_tex_env, Immediate, inside: false, reply: true;
            GetTexGen { coord: u32, pname: u32 } => cmd_get_tex_gen, Immediate, inside: false, reply: true;
            GetPixelMap { map: u32 } => cmd_get_pixel_map, Immediate, inside: false, reply: true;
            GetPolygonStipple {
                dest: Vec<u8>,
            } => cmd_get_polygon_stipple, Immediate, inside: false, reply: true;
            GetPointerv { pname: u32 } => cmd_get_pointerv, Immediate, inside: false, reply: true;
            GetMap { target: u32, query: u32 } => cmd_get_map, Immediate, inside: false, reply: true;
            Clear { mask: u32 } => cmd_clear, Compiled, inside: false, reply: false;
            Accum { op: u32, value: f32 } => cmd_accum, Compiled, inside: false, reply: false;
            Flush => cmd_flush, Immediate, inside: false, reply: false;
            Finish => cmd_finish, Immediate, inside: false, reply: false;
            Bitmap {
                w: i32,
                h: i32,
                xorig: f32,
                yorig: f32,
                xmove: f32,
                ymove: f32,
                data: Option<Pixels>,
            } => cmd_bitmap, Compiled, inside: false, reply: false;
            DrawPixels {
                w: i32,
                h: i32,
                format: u32,
                ty: u32,
                data: Option<Pixels>,
            } => cmd_draw_pixels, Compiled, inside: false, reply: false;
            CopyPixels {
                x: i32,
                y: i32,
                w: i32,
                h: i32,
                ty: u32,
            } => cmd_copy_pixels, Compiled, inside: false, reply: false;
            ReadPixels {
                x: i32,
                y: i32,
                w: i32,
                h: i32,
                format: u32,
                ty: u32,
                dest: Vec<u8>,
            } => cmd_read_pixels, Immediate, inside: false, reply: true;
            TexParameter {
                target: u32,
                pname: u32,
                params: Params,
            } => cmd_tex_parameter, Compiled, inside: false, reply: false;
            TexImage {
                target: u32,
                level: i32,
                internalformat: i32,
                w: i32,
                h: i32,
                d: i32,
                border: i32,
                format: u32,
                ty: u32,
                data: Option<Pixels>,
            } => cmd_tex_image, if proxy_target(*target) { Immediate } else { Compiled }, inside: false, reply: false;
            TexSubImage {
                target: u32,
                level: i32,
                x: i32,
                y: i32,
                z: i32,
                w: i32,
                h: i32,
                d: i32,
                format: u32,
                ty: u32,
                data: Option<Pixels>,
            } => cmd_tex_sub_image, Compiled, inside: false, reply: false;
            CopyTexImage {
                target: u32,
                level: i32,
                internalformat: u32,
                x: i32,
                y: i32,
                w: i32,
                h: i32,
                border: i32,
            } => cmd_copy_tex_image, Compiled, inside: false, reply: false;
            CopyTexSubImage {
                target: u32,
                level: i32,
                xoff: i32,
                yoff: i32,
                zoff: i32,
                x: i32,
                y: i32,
                w: i32,
                h: i32,
            } => cmd_copy_tex_sub_image, Compiled, inside: false, reply: false;
            CompressedTexImage {
                target: u32,
                level: i32,
                internalformat: u32,
                w: i32,
                h: i32,
                d: i32,
                border: i32,
                data: Bytes,
            } => cmd_compressed_tex_image, Compiled, inside: false, reply: false;
            CompressedTexSubImage {
                target: u32,
                level: i32,
                x: i32,
                y: i32,
                z: i32,
                w: i32,
                h: i32,
                d: i32,
                format: u32,
                data: Bytes,
            } => cmd_compressed_tex_sub_image, Compiled, inside: false, reply: false;
            BindTexture {
                target: u32,
                texture: u32,
            } => cmd_bind_texture, Compiled, inside: false, reply: false;
            GenTextures { n: i32 } => cmd_gen_textures, Immediate, inside: false, reply: true;
            DeleteTextures {
                textures: Vec<u32>,
            } => cmd_delete_textures, Immediate, inside: false, reply: false;
            IsTexture { texture: u32 } => cmd_is_texture, Immediate, inside: false, reply: true;
            AreTexturesResident {
                textures: Vec<u32>,
            } => cmd_are_textures_resident, Immediate, inside: false, reply: true;
            PrioritizeTextures {
                textures: Shared<u32>,
                priorities: Shared<f32>,
            } => cmd_prioritize_textures, Compiled, inside: false, reply: false;
            GetTexParameter {
                target: u32,
                pname: u32,
            } => cmd_get_tex_parameter, Immediate, inside: false, reply: true;
            GetTexLevelParameter {
                target: u32,
                level: i32,
                pname: u32,
            } => cmd_get_tex_level_parameter, Immediate, inside: false, reply: true;
            GetTexImage {
                target: u32,
                level: i32,
                format: u32,
                ty: u32,
                dest: Vec<u8>,
            } => cmd_get_tex_image, Immediate, inside: false, reply: true;
            GetCompressedTexImage {
                target: u32,
                level: i32,
            } => cmd_get_compressed_tex_image, Immediate, inside: false, reply: true;
            BindBuffer {
                target: u32,
                buffer: u32,
            } => cmd_bind_buffer, Immediate, inside: false, reply: false;
            GenBuffers { n: i32 } => cmd_gen_buffers, Immediate, inside: false, reply: true;
            DeleteBuffers {
                buffers: Vec<u32>,
            } => cmd_delete_buffers, Immediate, inside: false, reply: false;
            IsBuffer { buffer: u32 } => cmd_is_buffer, Immediate, inside: false, reply: true;
            BufferData {
                target: u32,
                size: i64,
                data: Option<Vec<u8>>,
                usage: u32,
            } => cmd_buffer_data, Immediate, inside: false, reply: false;
            BufferSubData {
                target: u32,
                offset: i64,
                data: Vec<u8>,
            } => cmd_buffer_sub_data, Immediate, inside: false, reply: false;
            GetBufferSubData {
                target: u32,
                offset: i64,
                size: i64,
            } => cmd_get_buffer_sub_data, Immediate, inside: false, reply: true;
            MapBuffer { target: u32, access: u32 } => cmd_map_buffer, Immediate, inside: false, reply: true;
            UnmapBuffer { target: u32 } => cmd_unmap_buffer, Immediate, inside: false, reply: true;
            /// Not a GL command: the C ABI sends it just before UnmapBuffer with the contents of its
            /// mapped copy (when the map's access allowed writing); it replaces the contents of the
            /// buffer mapped on `target` (INVALID_OPERATION if none is mapped). Added by pixel.
            WriteMappedBuffer {
                target: u32,
                data: Vec<u8>,
            } => cmd_write_mapped_buffer, Immediate, inside: false, reply: false;
            GetBufferParameter {
                target: u32,
                pname: u32,
            } => cmd_get_buffer_parameter, Immediate, inside: false, reply: true;
            GetBufferPointer {
                target: u32,
                pname: u32,
            } => cmd_get_buffer_pointer, Immediate, inside: false, reply: true;
            GenQueries { n: i32 } => cmd_gen_queries, Immediate, inside: false, reply: true;
            DeleteQueries { ids: Vec<u32> } => cmd_delete_queries, Immediate, inside: false, reply: false;
            IsQuery { id: u32 } => cmd_is_query, Immediate, inside: false, reply: true;
            BeginQuery { target: u32, id: u32 } => cmd_begin_query, Compiled, inside: false, reply: false;
            EndQuery { target: u32 } => cmd_end_query, Compiled, inside: false, reply: false;
            GetQuery { target: u32, pname: u32 } => cmd_get_query, Immediate, inside: false, reply: true;
            GetQueryObject {
                id: u32,
                pname: u32,
            } => cmd_get_query_object, Immediate, inside: false, reply: true;
        }
    };
}

pub(crate) use for_each_command;
