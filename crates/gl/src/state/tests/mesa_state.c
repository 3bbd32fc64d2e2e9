/* Prints, as Mesa's OSMesa (llvmpipe) reports them, every glGet value softgl's state module
 * answers in the initial state (section "== initial", see mesa_initial.rs); then runs a script
 * of state commands (the same as `mesa_script.rs`), printing the error after each step, and
 * prints every glGet value and the enumerated queries again:
 *   cc mesa_state.c -o /tmp/mesa_state -lOSMesa -lGL && /tmp/mesa_state > mesa_state.txt
 * Drawable: 64x32 RGBA, 24 depth, 8 stencil, 16 accum bits, single-buffered. */
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <limits.h>
#include <stdio.h>

static int step = 0;
static void check(void) { printf("step %d error 0x%x\n", step++, glGetError()); }

static void vals(const char *name, const double *v, int n) {
    printf("%s", name);
    for (int i = 0; i < n; i++) printf(" %.9g", v[i]);
    printf("\n");
}

static void dumpi(const char *name, GLenum pname);

static void dump(const char *name, GLenum pname) {
    GLdouble v[32];
    int n = 0;
    for (int i = 0; i < 32; i++) v[i] = -123456.0;
    glGetDoublev(pname, v);
    if (glGetError() != GL_NO_ERROR) { printf("%s error\n", name); return; }
    while (n < 32 && v[n] != -123456.0) n++;
    vals(name, v, n);
}

static void dumpi(const char *name, GLenum pname) {
    GLint v[32];
    int n = 0;
    for (int i = 0; i < 32; i++) v[i] = -123456;
    glGetIntegerv(pname, v);
    if (glGetError() != GL_NO_ERROR) { printf("int %s error\n", name); return; }
    while (n < 32 && v[n] != -123456) n++;
    printf("int %s", name);
    for (int i = 0; i < n; i++) printf(" %d", v[i]);
    printf("\n");
}

static void fv(const char *name, const GLfloat *f, int n) {
    double d[16];
    for (int i = 0; i < n; i++) d[i] = f[i];
    vals(name, d, n);
}

static void dumpb(const char *name, GLenum pname) {
    GLboolean v[32];
    int n = 0;
    for (int i = 0; i < 32; i++) v[i] = 77;
    glGetBooleanv(pname, v);
    if (glGetError() != GL_NO_ERROR) { printf("bool %s error\n", name); return; }
    while (n < 32 && v[n] != 77) n++;
    printf("bool %s", name);
    for (int i = 0; i < n; i++) printf(" %d", v[i]);
    printf("\n");
}

static void dump_both(const char *name, GLenum pname) {
    dump(name, pname);
    dumpi(name, pname);
    dumpb(name, pname);
}

static void dump_all(void) {
    dump_both("GL_CURRENT_COLOR", GL_CURRENT_COLOR);
    dump_both("GL_CURRENT_SECONDARY_COLOR", GL_CURRENT_SECONDARY_COLOR);
    dump_both("GL_CURRENT_INDEX", GL_CURRENT_INDEX);
    dump_both("GL_CURRENT_TEXTURE_COORDS", GL_CURRENT_TEXTURE_COORDS);
    dump_both("GL_CURRENT_NORMAL", GL_CURRENT_NORMAL);
    dump_both("GL_CURRENT_FOG_COORD", GL_CURRENT_FOG_COORD);
    dump_both("GL_CURRENT_RASTER_POSITION", GL_CURRENT_RASTER_POSITION);
    dump_both("GL_CURRENT_RASTER_DISTANCE", GL_CURRENT_RASTER_DISTANCE);
    dump_both("GL_CURRENT_RASTER_COLOR", GL_CURRENT_RASTER_COLOR);
    dump_both("GL_CURRENT_RASTER_INDEX", GL_CURRENT_RASTER_INDEX);
    dump_both("GL_CURRENT_RASTER_TEXTURE_COORDS", GL_CURRENT_RASTER_TEXTURE_COORDS);
    dump_both("GL_CURRENT_RASTER_POSITION_VALID", GL_CURRENT_RASTER_POSITION_VALID);
    dump_both("GL_EDGE_FLAG", GL_EDGE_FLAG);
    dump_both("GL_CLIENT_ACTIVE_TEXTURE", GL_CLIENT_ACTIVE_TEXTURE);
    dump_both("GL_VERTEX_ARRAY_SIZE", GL_VERTEX_ARRAY_SIZE);
    dump_both("GL_VERTEX_ARRAY_TYPE", GL_VERTEX_ARRAY_TYPE);
    dump_both("GL_VERTEX_ARRAY_STRIDE", GL_VERTEX_ARRAY_STRIDE);
    dump_both("GL_VERTEX_ARRAY_BUFFER_BINDING", GL_VERTEX_ARRAY_BUFFER_BINDING);
    dump_both("GL_NORMAL_ARRAY_TYPE", GL_NORMAL_ARRAY_TYPE);
    dump_both("GL_NORMAL_ARRAY_STRIDE", GL_NORMAL_ARRAY_STRIDE);
    dump_both("GL_NORMAL_ARRAY_BUFFER_BINDING", GL_NORMAL_ARRAY_BUFFER_BINDING);
    dump_both("GL_FOG_COORD_ARRAY_TYPE", GL_FOG_COORD_ARRAY_TYPE);
    dump_both("GL_FOG_COORD_ARRAY_STRIDE", GL_FOG_COORD_ARRAY_STRIDE);
    dump_both("GL_FOG_COORD_ARRAY_BUFFER_BINDING", GL_FOG_COORD_ARRAY_BUFFER_BINDING);
    dump_both("GL_COLOR_ARRAY_SIZE", GL_COLOR_ARRAY_SIZE);
    dump_both("GL_COLOR_ARRAY_TYPE", GL_COLOR_ARRAY_TYPE);
    dump_both("GL_COLOR_ARRAY_STRIDE", GL_COLOR_ARRAY_STRIDE);
    dump_both("GL_COLOR_ARRAY_BUFFER_BINDING", GL_COLOR_ARRAY_BUFFER_BINDING);
    dump_both("GL_SECONDARY_COLOR_ARRAY_SIZE", GL_SECONDARY_COLOR_ARRAY_SIZE);
    dump_both("GL_SECONDARY_COLOR_ARRAY_TYPE", GL_SECONDARY_COLOR_ARRAY_TYPE);
    dump_both("GL_SECONDARY_COLOR_ARRAY_STRIDE", GL_SECONDARY_COLOR_ARRAY_STRIDE);
    dump_both("GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING", GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING);
    dump_both("GL_INDEX_ARRAY_TYPE", GL_INDEX_ARRAY_TYPE);
    dump_both("GL_INDEX_ARRAY_STRIDE", GL_INDEX_ARRAY_STRIDE);
    dump_both("GL_INDEX_ARRAY_BUFFER_BINDING", GL_INDEX_ARRAY_BUFFER_BINDING);
    dump_both("GL_TEXTURE_COORD_ARRAY_SIZE", GL_TEXTURE_COORD_ARRAY_SIZE);
    dump_both("GL_TEXTURE_COORD_ARRAY_TYPE", GL_TEXTURE_COORD_ARRAY_TYPE);
    dump_both("GL_TEXTURE_COORD_ARRAY_STRIDE", GL_TEXTURE_COORD_ARRAY_STRIDE);
    dump_both("GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING", GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING);
    dump_both("GL_EDGE_FLAG_ARRAY_STRIDE", GL_EDGE_FLAG_ARRAY_STRIDE);
    dump_both("GL_EDGE_FLAG_ARRAY_BUFFER_BINDING", GL_EDGE_FLAG_ARRAY_BUFFER_BINDING);
    dump_both("GL_ARRAY_BUFFER_BINDING", GL_ARRAY_BUFFER_BINDING);
    dump_both("GL_ELEMENT_ARRAY_BUFFER_BINDING", GL_ELEMENT_ARRAY_BUFFER_BINDING);
    dump_both("GL_MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX);
    dump_both("GL_PROJECTION_MATRIX", GL_PROJECTION_MATRIX);
    dump_both("GL_TEXTURE_MATRIX", GL_TEXTURE_MATRIX);
    dump_both("GL_TRANSPOSE_MODELVIEW_MATRIX", GL_TRANSPOSE_MODELVIEW_MATRIX);
    dump_both("GL_TRANSPOSE_PROJECTION_MATRIX", GL_TRANSPOSE_PROJECTION_MATRIX);
    dump_both("GL_TRANSPOSE_TEXTURE_MATRIX", GL_TRANSPOSE_TEXTURE_MATRIX);
    dump_both("GL_VIEWPORT", GL_VIEWPORT);
    dump_both("GL_DEPTH_RANGE", GL_DEPTH_RANGE);
    dump_both("GL_MODELVIEW_STACK_DEPTH", GL_MODELVIEW_STACK_DEPTH);
    dump_both("GL_PROJECTION_STACK_DEPTH", GL_PROJECTION_STACK_DEPTH);
    dump_both("GL_TEXTURE_STACK_DEPTH", GL_TEXTURE_STACK_DEPTH);
    dump_both("GL_MATRIX_MODE", GL_MATRIX_MODE);
    dump_both("GL_FOG_COLOR", GL_FOG_COLOR);
    dump_both("GL_FOG_INDEX", GL_FOG_INDEX);
    dump_both("GL_FOG_DENSITY", GL_FOG_DENSITY);
    dump_both("GL_FOG_START", GL_FOG_START);
    dump_both("GL_FOG_END", GL_FOG_END);
    dump_both("GL_FOG_MODE", GL_FOG_MODE);
    dump_both("GL_FOG_COORD_SRC", GL_FOG_COORD_SRC);
    dump_both("GL_SHADE_MODEL", GL_SHADE_MODEL);
    dump_both("GL_COLOR_MATERIAL_PARAMETER", GL_COLOR_MATERIAL_PARAMETER);
    dump_both("GL_COLOR_MATERIAL_FACE", GL_COLOR_MATERIAL_FACE);
    dump_both("GL_LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT);
    dump_both("GL_LIGHT_MODEL_LOCAL_VIEWER", GL_LIGHT_MODEL_LOCAL_VIEWER);
    dump_both("GL_LIGHT_MODEL_TWO_SIDE", GL_LIGHT_MODEL_TWO_SIDE);
    dump_both("GL_LIGHT_MODEL_COLOR_CONTROL", GL_LIGHT_MODEL_COLOR_CONTROL);
    dump_both("GL_POINT_SIZE", GL_POINT_SIZE);
    dump_both("GL_POINT_SIZE_MIN", GL_POINT_SIZE_MIN);
    dump_both("GL_POINT_SIZE_MAX", GL_POINT_SIZE_MAX);
    dump_both("GL_POINT_FADE_THRESHOLD_SIZE", GL_POINT_FADE_THRESHOLD_SIZE);
    dump_both("GL_POINT_DISTANCE_ATTENUATION", GL_POINT_DISTANCE_ATTENUATION);
    dump_both("GL_LINE_WIDTH", GL_LINE_WIDTH);
    dump_both("GL_LINE_STIPPLE_PATTERN", GL_LINE_STIPPLE_PATTERN);
    dump_both("GL_LINE_STIPPLE_REPEAT", GL_LINE_STIPPLE_REPEAT);
    dump_both("GL_CULL_FACE_MODE", GL_CULL_FACE_MODE);
    dump_both("GL_FRONT_FACE", GL_FRONT_FACE);
    dump_both("GL_POLYGON_MODE", GL_POLYGON_MODE);
    dump_both("GL_POLYGON_OFFSET_FACTOR", GL_POLYGON_OFFSET_FACTOR);
    dump_both("GL_POLYGON_OFFSET_UNITS", GL_POLYGON_OFFSET_UNITS);
    dump_both("GL_SAMPLE_COVERAGE_VALUE", GL_SAMPLE_COVERAGE_VALUE);
    dump_both("GL_SAMPLE_COVERAGE_INVERT", GL_SAMPLE_COVERAGE_INVERT);
    dump_both("GL_TEXTURE_BINDING_1D", GL_TEXTURE_BINDING_1D);
    dump_both("GL_TEXTURE_BINDING_2D", GL_TEXTURE_BINDING_2D);
    dump_both("GL_TEXTURE_BINDING_3D", GL_TEXTURE_BINDING_3D);
    dump_both("GL_TEXTURE_BINDING_CUBE_MAP", GL_TEXTURE_BINDING_CUBE_MAP);
    dump_both("GL_ACTIVE_TEXTURE", GL_ACTIVE_TEXTURE);
    dump_both("GL_SCISSOR_BOX", GL_SCISSOR_BOX);
    dump_both("GL_ALPHA_TEST_FUNC", GL_ALPHA_TEST_FUNC);
    dump_both("GL_ALPHA_TEST_REF", GL_ALPHA_TEST_REF);
    dump_both("GL_STENCIL_FUNC", GL_STENCIL_FUNC);
    dump_both("GL_STENCIL_VALUE_MASK", GL_STENCIL_VALUE_MASK);
    dump_both("GL_STENCIL_REF", GL_STENCIL_REF);
    dump_both("GL_STENCIL_FAIL", GL_STENCIL_FAIL);
    dump_both("GL_STENCIL_PASS_DEPTH_FAIL", GL_STENCIL_PASS_DEPTH_FAIL);
    dump_both("GL_STENCIL_PASS_DEPTH_PASS", GL_STENCIL_PASS_DEPTH_PASS);
    dump_both("GL_DEPTH_FUNC", GL_DEPTH_FUNC);
    dump_both("GL_BLEND_SRC", GL_BLEND_SRC);
    dump_both("GL_BLEND_SRC_RGB", GL_BLEND_SRC_RGB);
    dump_both("GL_BLEND_DST", GL_BLEND_DST);
    dump_both("GL_BLEND_DST_RGB", GL_BLEND_DST_RGB);
    dump_both("GL_BLEND_SRC_ALPHA", GL_BLEND_SRC_ALPHA);
    dump_both("GL_BLEND_DST_ALPHA", GL_BLEND_DST_ALPHA);
    dump_both("GL_BLEND_EQUATION", GL_BLEND_EQUATION);
    dump_both("GL_BLEND_COLOR", GL_BLEND_COLOR);
    dump_both("GL_LOGIC_OP_MODE", GL_LOGIC_OP_MODE);
    dump_both("GL_DRAW_BUFFER", GL_DRAW_BUFFER);
    dump_both("GL_INDEX_WRITEMASK", GL_INDEX_WRITEMASK);
    dump_both("GL_COLOR_WRITEMASK", GL_COLOR_WRITEMASK);
    dump_both("GL_DEPTH_WRITEMASK", GL_DEPTH_WRITEMASK);
    dump_both("GL_STENCIL_WRITEMASK", GL_STENCIL_WRITEMASK);
    dump_both("GL_COLOR_CLEAR_VALUE", GL_COLOR_CLEAR_VALUE);
    dump_both("GL_INDEX_CLEAR_VALUE", GL_INDEX_CLEAR_VALUE);
    dump_both("GL_DEPTH_CLEAR_VALUE", GL_DEPTH_CLEAR_VALUE);
    dump_both("GL_STENCIL_CLEAR_VALUE", GL_STENCIL_CLEAR_VALUE);
    dump_both("GL_ACCUM_CLEAR_VALUE", GL_ACCUM_CLEAR_VALUE);
    dump_both("GL_ZOOM_X", GL_ZOOM_X);
    dump_both("GL_ZOOM_Y", GL_ZOOM_Y);
    dump_both("GL_READ_BUFFER", GL_READ_BUFFER);
    dump_both("GL_MAP_COLOR", GL_MAP_COLOR);
    dump_both("GL_MAP_STENCIL", GL_MAP_STENCIL);
    dump_both("GL_INDEX_SHIFT", GL_INDEX_SHIFT);
    dump_both("GL_INDEX_OFFSET", GL_INDEX_OFFSET);
    dump_both("GL_PACK_SWAP_BYTES", GL_PACK_SWAP_BYTES);
    dump_both("GL_PACK_LSB_FIRST", GL_PACK_LSB_FIRST);
    dump_both("GL_UNPACK_SWAP_BYTES", GL_UNPACK_SWAP_BYTES);
    dump_both("GL_UNPACK_LSB_FIRST", GL_UNPACK_LSB_FIRST);
    dump_both("GL_MAP1_GRID_DOMAIN", GL_MAP1_GRID_DOMAIN);
    dump_both("GL_MAP2_GRID_DOMAIN", GL_MAP2_GRID_DOMAIN);
    dump_both("GL_MAP1_GRID_SEGMENTS", GL_MAP1_GRID_SEGMENTS);
    dump_both("GL_MAP2_GRID_SEGMENTS", GL_MAP2_GRID_SEGMENTS);
    dump_both("GL_PERSPECTIVE_CORRECTION_HINT", GL_PERSPECTIVE_CORRECTION_HINT);
    dump_both("GL_POINT_SMOOTH_HINT", GL_POINT_SMOOTH_HINT);
    dump_both("GL_LINE_SMOOTH_HINT", GL_LINE_SMOOTH_HINT);
    dump_both("GL_POLYGON_SMOOTH_HINT", GL_POLYGON_SMOOTH_HINT);
    dump_both("GL_FOG_HINT", GL_FOG_HINT);
    dump_both("GL_GENERATE_MIPMAP_HINT", GL_GENERATE_MIPMAP_HINT);
    dump_both("GL_TEXTURE_COMPRESSION_HINT", GL_TEXTURE_COMPRESSION_HINT);
    dump_both("GL_MAX_LIGHTS", GL_MAX_LIGHTS);
    dump_both("GL_MAX_CLIP_PLANES", GL_MAX_CLIP_PLANES);
    dump_both("GL_MAX_MODELVIEW_STACK_DEPTH", GL_MAX_MODELVIEW_STACK_DEPTH);
    dump_both("GL_MAX_PROJECTION_STACK_DEPTH", GL_MAX_PROJECTION_STACK_DEPTH);
    dump_both("GL_MAX_TEXTURE_STACK_DEPTH", GL_MAX_TEXTURE_STACK_DEPTH);
    dump_both("GL_SUBPIXEL_BITS", GL_SUBPIXEL_BITS);
    dump_both("GL_MAX_3D_TEXTURE_SIZE", GL_MAX_3D_TEXTURE_SIZE);
    dump_both("GL_MAX_TEXTURE_SIZE", GL_MAX_TEXTURE_SIZE);
    dump_both("GL_MAX_TEXTURE_LOD_BIAS", GL_MAX_TEXTURE_LOD_BIAS);
    dump_both("GL_MAX_CUBE_MAP_TEXTURE_SIZE", GL_MAX_CUBE_MAP_TEXTURE_SIZE);
    dump_both("GL_MAX_PIXEL_MAP_TABLE", GL_MAX_PIXEL_MAP_TABLE);
    dump_both("GL_MAX_NAME_STACK_DEPTH", GL_MAX_NAME_STACK_DEPTH);
    dump_both("GL_MAX_LIST_NESTING", GL_MAX_LIST_NESTING);
    dump_both("GL_MAX_EVAL_ORDER", GL_MAX_EVAL_ORDER);
    dump_both("GL_MAX_VIEWPORT_DIMS", GL_MAX_VIEWPORT_DIMS);
    dump_both("GL_MAX_ATTRIB_STACK_DEPTH", GL_MAX_ATTRIB_STACK_DEPTH);
    dump_both("GL_MAX_CLIENT_ATTRIB_STACK_DEPTH", GL_MAX_CLIENT_ATTRIB_STACK_DEPTH);
    dump_both("GL_AUX_BUFFERS", GL_AUX_BUFFERS);
    dump_both("GL_RGBA_MODE", GL_RGBA_MODE);
    dump_both("GL_INDEX_MODE", GL_INDEX_MODE);
    dump_both("GL_DOUBLEBUFFER", GL_DOUBLEBUFFER);
    dump_both("GL_STEREO", GL_STEREO);
    dump_both("GL_ALIASED_POINT_SIZE_RANGE", GL_ALIASED_POINT_SIZE_RANGE);
    dump_both("GL_SMOOTH_POINT_SIZE_RANGE", GL_SMOOTH_POINT_SIZE_RANGE);
    dump_both("GL_SMOOTH_POINT_SIZE_GRANULARITY", GL_SMOOTH_POINT_SIZE_GRANULARITY);
    dump_both("GL_ALIASED_LINE_WIDTH_RANGE", GL_ALIASED_LINE_WIDTH_RANGE);
    dump_both("GL_SMOOTH_LINE_WIDTH_RANGE", GL_SMOOTH_LINE_WIDTH_RANGE);
    dump_both("GL_SMOOTH_LINE_WIDTH_GRANULARITY", GL_SMOOTH_LINE_WIDTH_GRANULARITY);
    dump_both("GL_MAX_ELEMENTS_INDICES", GL_MAX_ELEMENTS_INDICES);
    dump_both("GL_MAX_ELEMENTS_VERTICES", GL_MAX_ELEMENTS_VERTICES);
    dump_both("GL_MAX_TEXTURE_UNITS", GL_MAX_TEXTURE_UNITS);
    dump_both("GL_SAMPLE_BUFFERS", GL_SAMPLE_BUFFERS);
    dump_both("GL_SAMPLES", GL_SAMPLES);
    dump_both("GL_NUM_COMPRESSED_TEXTURE_FORMATS", GL_NUM_COMPRESSED_TEXTURE_FORMATS);
    dump_both("GL_COMPRESSED_TEXTURE_FORMATS", GL_COMPRESSED_TEXTURE_FORMATS);
    dump_both("GL_RED_BITS", GL_RED_BITS);
    dump_both("GL_GREEN_BITS", GL_GREEN_BITS);
    dump_both("GL_BLUE_BITS", GL_BLUE_BITS);
    dump_both("GL_ALPHA_BITS", GL_ALPHA_BITS);
    dump_both("GL_INDEX_BITS", GL_INDEX_BITS);
    dump_both("GL_DEPTH_BITS", GL_DEPTH_BITS);
    dump_both("GL_STENCIL_BITS", GL_STENCIL_BITS);
    dump_both("GL_ACCUM_RED_BITS", GL_ACCUM_RED_BITS);
    dump_both("GL_ACCUM_GREEN_BITS", GL_ACCUM_GREEN_BITS);
    dump_both("GL_ACCUM_BLUE_BITS", GL_ACCUM_BLUE_BITS);
    dump_both("GL_ACCUM_ALPHA_BITS", GL_ACCUM_ALPHA_BITS);
    dump_both("GL_ATTRIB_STACK_DEPTH", GL_ATTRIB_STACK_DEPTH);
    dump_both("GL_CLIENT_ATTRIB_STACK_DEPTH", GL_CLIENT_ATTRIB_STACK_DEPTH);
    dump_both("GL_LIST_BASE", GL_LIST_BASE);
    dump_both("GL_LIST_INDEX", GL_LIST_INDEX);
    dump_both("GL_LIST_MODE", GL_LIST_MODE);
    dump_both("GL_NAME_STACK_DEPTH", GL_NAME_STACK_DEPTH);
    dump_both("GL_RENDER_MODE", GL_RENDER_MODE);
    dump_both("GL_SELECTION_BUFFER_SIZE", GL_SELECTION_BUFFER_SIZE);
    dump_both("GL_FEEDBACK_BUFFER_SIZE", GL_FEEDBACK_BUFFER_SIZE);
    dump_both("GL_FEEDBACK_BUFFER_TYPE", GL_FEEDBACK_BUFFER_TYPE);
    dump_both("GL_ALPHA_TEST", GL_ALPHA_TEST);
    dump_both("GL_AUTO_NORMAL", GL_AUTO_NORMAL);
    dump_both("GL_BLEND", GL_BLEND);
    dump_both("GL_CLIP_PLANE0", GL_CLIP_PLANE0);
    dump_both("GL_COLOR_LOGIC_OP", GL_COLOR_LOGIC_OP);
    dump_both("GL_INDEX_LOGIC_OP", GL_INDEX_LOGIC_OP);
    dump_both("GL_COLOR_MATERIAL", GL_COLOR_MATERIAL);
    dump_both("GL_CULL_FACE", GL_CULL_FACE);
    dump_both("GL_DEPTH_TEST", GL_DEPTH_TEST);
    dump_both("GL_DITHER", GL_DITHER);
    dump_both("GL_FOG", GL_FOG);
    dump_both("GL_COLOR_SUM", GL_COLOR_SUM);
    dump_both("GL_LIGHT0", GL_LIGHT0);
    dump_both("GL_LIGHTING", GL_LIGHTING);
    dump_both("GL_LINE_SMOOTH", GL_LINE_SMOOTH);
    dump_both("GL_LINE_STIPPLE", GL_LINE_STIPPLE);
    dump_both("GL_MULTISAMPLE", GL_MULTISAMPLE);
    dump_both("GL_SAMPLE_ALPHA_TO_COVERAGE", GL_SAMPLE_ALPHA_TO_COVERAGE);
    dump_both("GL_SAMPLE_ALPHA_TO_ONE", GL_SAMPLE_ALPHA_TO_ONE);
    dump_both("GL_SAMPLE_COVERAGE", GL_SAMPLE_COVERAGE);
    dump_both("GL_NORMALIZE", GL_NORMALIZE);
    dump_both("GL_RESCALE_NORMAL", GL_RESCALE_NORMAL);
    dump_both("GL_POINT_SMOOTH", GL_POINT_SMOOTH);
    dump_both("GL_POLYGON_OFFSET_FILL", GL_POLYGON_OFFSET_FILL);
    dump_both("GL_POLYGON_OFFSET_LINE", GL_POLYGON_OFFSET_LINE);
    dump_both("GL_POLYGON_OFFSET_POINT", GL_POLYGON_OFFSET_POINT);
    dump_both("GL_POLYGON_SMOOTH", GL_POLYGON_SMOOTH);
    dump_both("GL_POLYGON_STIPPLE", GL_POLYGON_STIPPLE);
    dump_both("GL_SCISSOR_TEST", GL_SCISSOR_TEST);
    dump_both("GL_STENCIL_TEST", GL_STENCIL_TEST);
    dump_both("GL_TEXTURE_1D", GL_TEXTURE_1D);
    dump_both("GL_TEXTURE_2D", GL_TEXTURE_2D);
    dump_both("GL_TEXTURE_3D", GL_TEXTURE_3D);
    dump_both("GL_TEXTURE_CUBE_MAP", GL_TEXTURE_CUBE_MAP);
    dump_both("GL_TEXTURE_GEN_S", GL_TEXTURE_GEN_S);
    dump_both("GL_TEXTURE_GEN_T", GL_TEXTURE_GEN_T);
    dump_both("GL_TEXTURE_GEN_R", GL_TEXTURE_GEN_R);
    dump_both("GL_TEXTURE_GEN_Q", GL_TEXTURE_GEN_Q);
    dump_both("GL_TEXTURE_COORD_ARRAY", GL_TEXTURE_COORD_ARRAY);
    dump_both("GL_VERTEX_ARRAY", GL_VERTEX_ARRAY);
    dump_both("GL_NORMAL_ARRAY", GL_NORMAL_ARRAY);
    dump_both("GL_COLOR_ARRAY", GL_COLOR_ARRAY);
    dump_both("GL_SECONDARY_COLOR_ARRAY", GL_SECONDARY_COLOR_ARRAY);
    dump_both("GL_INDEX_ARRAY", GL_INDEX_ARRAY);
    dump_both("GL_FOG_COORD_ARRAY", GL_FOG_COORD_ARRAY);
    dump_both("GL_EDGE_FLAG_ARRAY", GL_EDGE_FLAG_ARRAY);
    dump_both("GL_LIGHT1", GL_LIGHT1);
    dump_both("GL_LIGHT2", GL_LIGHT2);
    dump_both("GL_LIGHT3", GL_LIGHT3);
    dump_both("GL_LIGHT4", GL_LIGHT4);
    dump_both("GL_LIGHT5", GL_LIGHT5);
    dump_both("GL_LIGHT6", GL_LIGHT6);
    dump_both("GL_LIGHT7", GL_LIGHT7);
    dump_both("GL_CLIP_PLANE1", GL_CLIP_PLANE1);
    dump_both("GL_CLIP_PLANE2", GL_CLIP_PLANE2);
    dump_both("GL_CLIP_PLANE3", GL_CLIP_PLANE3);
    dump_both("GL_CLIP_PLANE4", GL_CLIP_PLANE4);
    dump_both("GL_CLIP_PLANE5", GL_CLIP_PLANE5);
    dump_both("GL_MAP1_COLOR_4", GL_MAP1_COLOR_4);
    dump_both("GL_MAP2_COLOR_4", GL_MAP2_COLOR_4);
    dump_both("GL_MAP1_INDEX", GL_MAP1_INDEX);
    dump_both("GL_MAP2_INDEX", GL_MAP2_INDEX);
    dump_both("GL_MAP1_NORMAL", GL_MAP1_NORMAL);
    dump_both("GL_MAP2_NORMAL", GL_MAP2_NORMAL);
    dump_both("GL_MAP1_TEXTURE_COORD_1", GL_MAP1_TEXTURE_COORD_1);
    dump_both("GL_MAP2_TEXTURE_COORD_1", GL_MAP2_TEXTURE_COORD_1);
    dump_both("GL_MAP1_TEXTURE_COORD_2", GL_MAP1_TEXTURE_COORD_2);
    dump_both("GL_MAP2_TEXTURE_COORD_2", GL_MAP2_TEXTURE_COORD_2);
    dump_both("GL_MAP1_TEXTURE_COORD_3", GL_MAP1_TEXTURE_COORD_3);
    dump_both("GL_MAP2_TEXTURE_COORD_3", GL_MAP2_TEXTURE_COORD_3);
    dump_both("GL_MAP1_TEXTURE_COORD_4", GL_MAP1_TEXTURE_COORD_4);
    dump_both("GL_MAP2_TEXTURE_COORD_4", GL_MAP2_TEXTURE_COORD_4);
    dump_both("GL_MAP1_VERTEX_3", GL_MAP1_VERTEX_3);
    dump_both("GL_MAP2_VERTEX_3", GL_MAP2_VERTEX_3);
    dump_both("GL_MAP1_VERTEX_4", GL_MAP1_VERTEX_4);
    dump_both("GL_MAP2_VERTEX_4", GL_MAP2_VERTEX_4);
    dump_both("GL_PACK_ROW_LENGTH", GL_PACK_ROW_LENGTH);
    dump_both("GL_PACK_IMAGE_HEIGHT", GL_PACK_IMAGE_HEIGHT);
    dump_both("GL_PACK_SKIP_ROWS", GL_PACK_SKIP_ROWS);
    dump_both("GL_PACK_SKIP_PIXELS", GL_PACK_SKIP_PIXELS);
    dump_both("GL_PACK_SKIP_IMAGES", GL_PACK_SKIP_IMAGES);
    dump_both("GL_PACK_ALIGNMENT", GL_PACK_ALIGNMENT);
    dump_both("GL_UNPACK_ROW_LENGTH", GL_UNPACK_ROW_LENGTH);
    dump_both("GL_UNPACK_IMAGE_HEIGHT", GL_UNPACK_IMAGE_HEIGHT);
    dump_both("GL_UNPACK_SKIP_ROWS", GL_UNPACK_SKIP_ROWS);
    dump_both("GL_UNPACK_SKIP_PIXELS", GL_UNPACK_SKIP_PIXELS);
    dump_both("GL_UNPACK_SKIP_IMAGES", GL_UNPACK_SKIP_IMAGES);
    dump_both("GL_UNPACK_ALIGNMENT", GL_UNPACK_ALIGNMENT);
    dump_both("GL_RED_SCALE", GL_RED_SCALE);
    dump_both("GL_GREEN_SCALE", GL_GREEN_SCALE);
    dump_both("GL_BLUE_SCALE", GL_BLUE_SCALE);
    dump_both("GL_ALPHA_SCALE", GL_ALPHA_SCALE);
    dump_both("GL_RED_BIAS", GL_RED_BIAS);
    dump_both("GL_GREEN_BIAS", GL_GREEN_BIAS);
    dump_both("GL_BLUE_BIAS", GL_BLUE_BIAS);
    dump_both("GL_ALPHA_BIAS", GL_ALPHA_BIAS);
    dump_both("GL_DEPTH_SCALE", GL_DEPTH_SCALE);
    dump_both("GL_DEPTH_BIAS", GL_DEPTH_BIAS);
    dump_both("GL_PIXEL_MAP_I_TO_I_SIZE", GL_PIXEL_MAP_I_TO_I_SIZE);
    dump_both("GL_PIXEL_MAP_S_TO_S_SIZE", GL_PIXEL_MAP_S_TO_S_SIZE);
    dump_both("GL_PIXEL_MAP_I_TO_R_SIZE", GL_PIXEL_MAP_I_TO_R_SIZE);
    dump_both("GL_PIXEL_MAP_I_TO_G_SIZE", GL_PIXEL_MAP_I_TO_G_SIZE);
    dump_both("GL_PIXEL_MAP_I_TO_B_SIZE", GL_PIXEL_MAP_I_TO_B_SIZE);
    dump_both("GL_PIXEL_MAP_I_TO_A_SIZE", GL_PIXEL_MAP_I_TO_A_SIZE);
    dump_both("GL_PIXEL_MAP_R_TO_R_SIZE", GL_PIXEL_MAP_R_TO_R_SIZE);
    dump_both("GL_PIXEL_MAP_G_TO_G_SIZE", GL_PIXEL_MAP_G_TO_G_SIZE);
    dump_both("GL_PIXEL_MAP_B_TO_B_SIZE", GL_PIXEL_MAP_B_TO_B_SIZE);
    dump_both("GL_PIXEL_MAP_A_TO_A_SIZE", GL_PIXEL_MAP_A_TO_A_SIZE);
}

int main(void) {
    static unsigned char buf[64 * 32 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 64, 32)) return 1;
    printf("== initial\n");
    dump_all();
    printf("== script\n");
    const GLfloat pos[4] = {1, 2, 3, 1}, dir[4] = {0, 0, -1, 0}, plane4[4] = {1, 2, 3, 4};
    const GLdouble eq[4] = {1, 2, 3, 4};
    const GLint icol[4] = {INT_MAX, INT_MAX / 2, 0, -INT_MAX};
    const GLint iamb[4] = {INT_MAX / 4, 0, INT_MAX, INT_MAX};
    const GLfloat att[3] = {1, 2, 3};
    const GLfloat map3[6] = {1, 2, 3, 4, 5, 6};
    const GLfloat pmap[3] = {0, 0.5f, 1};

    glTranslatef(1, 2, 3); glRotatef(30, 0, 1, 0); check();
    glLightfv(GL_LIGHT1, GL_POSITION, pos); check();
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, dir); check();
    glLightiv(GL_LIGHT1, GL_DIFFUSE, icol); check();
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45); check();
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 129); check();
    glClipPlane(GL_CLIP_PLANE2, eq); check();
    glTexGenfv(GL_S, GL_EYE_PLANE, plane4); check();
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP); check();
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP); check();
    glMaterialiv(GL_FRONT, GL_AMBIENT, iamb); check();
    glMaterialf(GL_BACK, GL_SHININESS, 200); check();
    glMaterialf(GL_BACK, GL_SHININESS, 20); check();
    glFogi(GL_FOG_MODE, GL_LINEAR); check();
    glFogiv(GL_FOG_COLOR, icol); check();
    glFogf(GL_FOG_DENSITY, -1); check();
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR); check();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 5); check();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE); check();
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA); check();
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB); check();
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3); check();
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 4); check();
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR); check();
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_ONE_MINUS_SRC_COLOR); check();
    glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, iamb); check();
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 2.5f); check();
    glLineStipple(0, 0xAAAA); check();
    glLineWidth(0); check();
    glPointSize(-1); check();
    glDepthRange(-1, 0.5); check();
    glClearDepth(3); check();
    glAlphaFunc(GL_GREATER, -1); check();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 3); check();
    glPixelStoref(GL_PACK_ROW_LENGTH, 2.6f); check();
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, pmap); check();
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, pmap); check();
    glPixelTransferf(GL_INDEX_SHIFT, 2.4f); check();
    glPixelZoom(2, -3); check();
    glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE); check();
    glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE); check();
    glBlendEquation(GL_MIN); check();
    glBlendColor(2, 0.5f, -1, 0.25f); check();
    glStencilFunc(GL_LEQUAL, -5, 0x0F); check();
    glStencilOp(GL_INCR_WRAP, GL_DECR, GL_INVERT); check();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT); check();
    glPolygonMode(GL_BACK, GL_LINE); check();
    glCullFace(GL_FRONT_AND_BACK); check();
    glFrontFace(GL_CW); check();
    glPolygonOffset(1.5f, -2); check();
    glViewport(1, 2, 100000, -1); check();
    glViewport(1, 2, 100000, 7); check();
    glScissor(-1, -2, 3, 4); check();
    glColor4f(0.1f, 0.2f, 0.3f, 0.4f); check();
    glColorMaterial(GL_BACK, GL_SPECULAR); check();
    glEnable(GL_COLOR_MATERIAL); check();
    glPointParameterf(GL_POINT_SIZE_MIN, -1); check();
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att); check();
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 3); check();
    glFrustum(-1, 1, -1, 1, 0, 1); check();
    glOrtho(0, 1, 0, 1, 2, 2); check();
    glMatrixMode(GL_PROJECTION); glFrustum(-1, 1, -2, 2, 1, 10); check();
    glPopMatrix(); check();
    glMatrixMode(GL_TEXTURE); glScalef(2, 3, 4); check();
    glMatrixMode(GL_MODELVIEW); check();
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, map3); check();
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, map3); check();
    glMapGrid1f(0, 0, 1); check();
    glMapGrid2f(3, 0, 1, 4, -1, 1); check();
    glSampleCoverage(2, GL_TRUE); check();
    glHint(GL_FOG_HINT, GL_NICEST); check();
    glHint(GL_GENERATE_MIPMAP_HINT, GL_FASTEST); check();
    glClientActiveTexture(GL_TEXTURE1); check();
    glTexCoordPointer(2, GL_SHORT, 4, 0); check();
    glTexCoordPointer(2, GL_UNSIGNED_BYTE, 4, 0); check();
    glInterleavedArrays(GL_T2F_N3F_V3F, 0, 0); check();
    glClientActiveTexture(GL_TEXTURE0); check();
    glColorPointer(2, GL_FLOAT, 0, 0); check();
    glEnableClientState(GL_FOG_COORD_ARRAY); check();
    glFogCoordPointer(GL_DOUBLE, 16, 0); check();
    glDrawBuffer(GL_FRONT_AND_BACK); check();
    glReadBuffer(GL_FRONT_LEFT); check();
    glLogicOp(GL_NAND); check();
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE); check();
    glClearColor(0.25f, 2, -1, 0.5f); check();
    glClearAccum(-2, 0.5f, 2, 0); check();
    glClearStencil(7); check();
    glClearIndex(3.6f); check();
    glEnable(GL_LIGHT1); glEnable(GL_NORMALIZE); glEnable(GL_CLIP_PLANE5); check();
    glEnable(GL_TEXTURE_GEN_Q); glEnable(GL_MAP2_TEXTURE_COORD_2); check();
    glPushAttrib(GL_ENABLE_BIT | GL_FOG_BIT); check();
    glDisable(GL_LIGHT1); glFogf(GL_FOG_START, 5); glShadeModel(GL_FLAT); check();
    glPushAttrib(GL_POLYGON_BIT); glPolygonMode(GL_FRONT, GL_FILL); check();
    glPopAttrib(); check();
    glPopAttrib(); check();
    glPopAttrib(); check();
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT); glPixelStorei(GL_PACK_ALIGNMENT, 1); check();
    glPopClientAttrib(); check();

    dump_all();

    static const GLenum lp[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION,
        GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
        GL_QUADRATIC_ATTENUATION};
    static const int ln[] = {4, 4, 4, 4, 3, 1, 1, 1, 1, 1};
    for (int l = 0; l < 2; l++)
        for (int i = 0; i < 10; i++) {
            GLfloat f[4];
            char name[32];
            glGetLightfv(GL_LIGHT0 + l, lp[i], f);
            snprintf(name, sizeof name, "light%d.%d", l, i);
            fv(name, f, ln[i]);
        }
    static const GLenum mp[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS};
    static const int mn[] = {4, 4, 4, 4, 1};
    for (int face = 0; face < 2; face++)
        for (int i = 0; i < 5; i++) {
            GLfloat f[4];
            char name[32];
            glGetMaterialfv(face ? GL_BACK : GL_FRONT, mp[i], f);
            snprintf(name, sizeof name, "material%d.%d", face, i);
            fv(name, f, mn[i]);
        }
    GLdouble cp[4];
    glGetClipPlane(GL_CLIP_PLANE2, cp);
    vals("clip2", cp, 4);
    for (int k = 0; k < 4; k++) {
        GLfloat f[4];
        char name[32];
        glGetTexGenfv(GL_S + k, GL_EYE_PLANE, f);
        snprintf(name, sizeof name, "eyeplane%d", k);
        fv(name, f, 4);
        glGetTexGenfv(GL_S + k, GL_TEXTURE_GEN_MODE, f);
        snprintf(name, sizeof name, "genmode%d", k);
        fv(name, f, 1);
    }
    static const GLenum ep[] = {GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB, GL_COMBINE_ALPHA, GL_RGB_SCALE,
        GL_ALPHA_SCALE, GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB, GL_SOURCE0_ALPHA,
        GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA, GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB,
        GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA, GL_TEXTURE_ENV_COLOR};
    for (int i = 0; i < 18; i++) {
        GLfloat f[4];
        char name[32];
        glGetTexEnvfv(GL_TEXTURE_ENV, ep[i], f);
        snprintf(name, sizeof name, "env%d", i);
        fv(name, f, i == 17 ? 4 : 1);
    }
    GLfloat bias;
    glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &bias);
    fv("lodbias", &bias, 1);
    GLdouble coeff[6];
    glGetMapdv(GL_MAP1_VERTEX_3, GL_COEFF, coeff);
    vals("map1coeff", coeff, 6);
    GLint li[4];
    glGetLightiv(GL_LIGHT1, GL_DIFFUSE, li);
    printf("light1.diffuse.iv %d %d %d %d\n", li[0], li[1], li[2], li[3]);
    glGetLightiv(GL_LIGHT1, GL_POSITION, li);
    printf("light1.position.iv %d %d %d %d\n", li[0], li[1], li[2], li[3]);
    printf("final error 0x%x\n", glGetError());
    return 0;
}
