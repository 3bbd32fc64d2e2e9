//! GL_EXTENSIONS (spec 6.1.11): the 1.x-era extensions whose functionality is core in
//! OpenGL 1.5, so that programs probing for them find them. GL_ARB_imaging is not exposed
//! (the imaging subset is not implemented). The C ABI exports the matching entry points.

/// The advertised extensions, in the order glGetString(GL_EXTENSIONS) lists them.
pub const EXTENSIONS: &[&str] = &[
    "GL_ARB_depth_texture",
    "GL_ARB_multisample",
    "GL_ARB_multitexture",
    "GL_ARB_occlusion_query",
    "GL_ARB_point_parameters",
    "GL_ARB_shadow",
    "GL_ARB_texture_border_clamp",
    "GL_ARB_texture_compression",
    "GL_ARB_texture_cube_map",
    "GL_ARB_texture_env_add",
    "GL_ARB_texture_env_combine",
    "GL_ARB_texture_env_crossbar",
    "GL_ARB_texture_env_dot3",
    "GL_ARB_texture_mirrored_repeat",
    "GL_ARB_transpose_matrix",
    "GL_ARB_vertex_buffer_object",
    "GL_ARB_window_pos",
    "GL_EXT_bgra",
    "GL_EXT_blend_color",
    "GL_EXT_blend_func_separate",
    "GL_EXT_blend_logic_op",
    "GL_EXT_blend_minmax",
    "GL_EXT_blend_subtract",
    "GL_EXT_copy_texture",
    "GL_EXT_draw_range_elements",
    "GL_EXT_fog_coord",
    "GL_EXT_multi_draw_arrays",
    "GL_EXT_packed_pixels",
    "GL_EXT_point_parameters",
    "GL_EXT_polygon_offset",
    "GL_EXT_rescale_normal",
    "GL_EXT_secondary_color",
    "GL_EXT_separate_specular_color",
    "GL_EXT_shadow_funcs",
    "GL_EXT_stencil_wrap",
    "GL_EXT_subtexture",
    "GL_EXT_texture",
    "GL_EXT_texture3D",
    "GL_EXT_texture_cube_map",
    "GL_EXT_texture_edge_clamp",
    "GL_EXT_texture_env_add",
    "GL_EXT_texture_env_combine",
    "GL_EXT_texture_env_dot3",
    "GL_EXT_texture_lod_bias",
    "GL_EXT_texture_object",
    "GL_EXT_vertex_array",
    "GL_IBM_texture_mirrored_repeat",
    "GL_NV_blend_square",
    "GL_SGIS_generate_mipmap",
    "GL_SGIS_texture_border_clamp",
    "GL_SGIS_texture_edge_clamp",
    "GL_SGIS_texture_lod",
];

#[cfg(test)]
mod tests {
    #[test]
    fn matches_the_oracle_list_without_imaging() {
        let path = "/work/shared/oracle/tools/gl1x-extensions.txt";
        let Ok(text) = std::fs::read_to_string(path) else {
            return; // the oracle list is only present on the build machine
        };
        let want: Vec<&str> = text
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with('#') && *l != "GL_ARB_imaging")
            .collect();
        assert_eq!(super::EXTENSIONS, want.as_slice());
    }
}
