//! Reading the GL state the vertex stage depends on: the pipeline's [`Setup`] snapshot
//! (matrices, viewport, clip planes, polygon and point state) and the current values a
//! vertex carries (spec 2.7, table 6.5).

use crate::context::Context;
use crate::enums::*;
use crate::limits::MAX_TEXTURE_UNITS;
use crate::primitive::lighting::{Lighting, NormalXform};
use crate::primitive::setup::{Offset, PointParams, IDENTITY};
use crate::primitive::texgen::TexGenUnit;
use crate::primitive::Setup;
use crate::primitive::VertexAttribs;
use crate::state::State;

impl Context {
    /// The pipeline snapshot of the current state.
    pub(crate) fn build_setup(&self) -> Setup {
        let st = &self.state;
        let tex_matrix = std::array::from_fn(|u| {
            let m = st.matrices.texture[u].top().0;
            (m != IDENTITY).then_some(m)
        });
        let planes = (0..st.transform.clip_planes.len())
            .filter(|&k| st.transform.clip_enabled[k])
            .map(|k| (k, st.transform.clip_planes[k].map(|x| x as f32)))
            .collect();
        let vp = st.viewport.viewport;
        let dr = st.viewport.depth_range;
        let pg = &st.polygon;
        let pt = &st.point;
        let atten = pt.distance_attenuation;
        let depth_bits = self
            .bound_fb_config()
            .map(|c| c.depth_bits)
            .filter(|&b| b > 0)
            .unwrap_or(24)
            .min(24);
        let normals = NormalXform::new(
            st.modelview().normal_matrix(),
            st.transform.normalize,
            st.transform.rescale_normal,
        );
        let texgen = texgen_units(st);
        Setup {
            modelview: st.modelview().0,
            projection: st.projection().0,
            mvp: st.projection().mul(st.modelview()).0,
            tex_matrix,
            planes,
            viewport: vp.map(|x| x as f32),
            depth_range: [dr[0] as f32, dr[1] as f32],
            flat: st.lighting.shade_model == GL_FLAT,
            front_ccw: pg.front_face == GL_CCW,
            cull: pg.cull.then_some(pg.cull_face),
            poly_mode: pg.mode,
            offset: Offset {
                factor: pg.offset_factor,
                units: pg.offset_units,
                fill: pg.offset_fill,
                line: pg.offset_line,
                point: pg.offset_point,
            },
            point: PointParams::new(pt.size, pt.size_min, pt.size_max, atten),
            fog_coord_source: st.fog.coord_src == GL_FOG_COORDINATE,
            fog: st.fog.enabled,
            texgen_normals: texgen
                .iter()
                .flat_map(|(_, g)| g.iter().flatten())
                .any(|(mode, _)| *mode != GL_OBJECT_LINEAR && *mode != GL_EYE_LINEAR)
                .then(|| normals.clone()),
            texgen,
            // Three depth-buffer steps: window z is computed and interpolated in f32, whose
            // spacing in [0.5, 1) is 2^-24, so the smallest depth difference the pipeline
            // always resolves is a little over two 24-bit steps (piglit gl-1.4-polygon-offset
            // measures 2.1 at the far plane); spec 3.5.5 asks r to be guaranteed resolvable.
            depth_r: 3.0 / (1u32 << depth_bits) as f32,
            lighting: st
                .lighting
                .enabled
                .then(|| Box::new(Lighting::new(&st.lighting, normals.clone()))),
        }
    }

    /// The current values a vertex specified now carries.
    #[inline]
    pub(crate) fn current_attribs(&self) -> VertexAttribs {
        let c = &self.state.current;
        VertexAttribs {
            color: c.color,
            secondary: c.secondary_color,
            normal: c.normal,
            tex: c.tex_coords,
            fog: c.fog_coord,
            edge: c.edge_flag,
        }
    }
}

/// Texture unit of a glMultiTexCoord target, if valid.
pub(crate) fn tex_unit(target: u32) -> Option<usize> {
    let u = target.checked_sub(GL_TEXTURE0)? as usize;
    (u < MAX_TEXTURE_UNITS).then_some(u)
}

impl Context {
    /// Writes the current values (ArrayElement).
    pub(crate) fn set_current_attribs(&mut self, a: &VertexAttribs) {
        let c = &mut self.state.current;
        c.color = a.color;
        c.secondary_color = a.secondary;
        c.normal = a.normal;
        c.tex_coords = a.tex;
        c.fog_coord = a.fog;
        c.edge_flag = a.edge;
        self.vertex.batch.stale = crate::primitive::batch::ALL;
        self.state.track_color_material();
    }
}

/// The texture units with coordinate generation enabled (spec 2.10.4).
fn texgen_units(st: &State) -> Vec<TexGenUnit> {
    st.texture
        .units
        .iter()
        .enumerate()
        .filter(|(_, u)| u.gen.iter().any(|g| g.enabled))
        .map(|(i, u)| {
            let g = std::array::from_fn(|k| {
                let g = &u.gen[k];
                g.enabled.then(|| {
                    let plane = if g.mode == GL_OBJECT_LINEAR {
                        g.object_plane
                    } else {
                        g.eye_plane
                    };
                    (g.mode, plane)
                })
            });
            (i, g)
        })
        .collect()
}
