//! The current raster position (spec 2.13): glRasterPos transforms and clips a point like a
//! vertex and records its window coordinates, colour, texture coordinates and eye distance;
//! glWindowPos sets window coordinates directly. In selection mode both cause a hit (5.2).

use crate::context::Context;
use crate::enums::*;
use crate::limits::MAX_TEXTURE_UNITS;
use crate::primitive::transform::{clamp01, clip_code, mat_mul, to_window};

impl Context {
    pub(crate) fn raster_pos(&mut self, v: [f32; 4]) {
        self.refresh_setup();
        let s = &self.vertex.setup;
        let eye = mat_mul(&s.modelview, &v);
        let clip = mat_mul(&s.projection, &eye);
        if clip_code(s, &clip, &eye) != 0 {
            self.state.current.raster_valid = false;
            return;
        }
        let win = to_window(s, &clip);
        let mut tex = self.state.current.tex_coords;
        for (u, t) in tex.iter_mut().enumerate().take(MAX_TEXTURE_UNITS) {
            if let Some(m) = &s.tex_matrix[u] {
                *t = mat_mul(m, t);
            }
        }
        let distance = if s.fog_coord_source {
            self.state.current.fog_coord
        } else {
            (eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]).sqrt()
        };
        let cur = &self.state.current;
        let colors = match s.lighting.as_deref() {
            Some(l) => l.shade(&eye, &l.eye_normal(&cur.normal), &cur.color, 0),
            None => (clamp01(cur.color), clamp01(cur.secondary_color)),
        };
        self.set_raster([win[0], win[1], win[2], clip[3]], tex, distance, colors);
    }

    pub(crate) fn window_pos(&mut self, v: [f32; 3]) {
        let [n, f] = self.state.viewport.depth_range;
        let z = (n + v[2].clamp(0.0, 1.0) as f64 * (f - n)) as f32;
        let distance = if self.state.fog.coord_src == GL_FOG_COORDINATE {
            self.state.current.fog_coord
        } else {
            0.0
        };
        let cur = &self.state.current;
        let tex = cur.tex_coords;
        let colors = (clamp01(cur.color), clamp01(cur.secondary_color));
        self.set_raster([v[0], v[1], z, 1.0], tex, distance, colors);
    }

    /// A valid raster position with its (primary, secondary) colours.
    fn set_raster(
        &mut self,
        pos: [f32; 4],
        tex: [[f32; 4]; MAX_TEXTURE_UNITS],
        distance: f32,
        (color, secondary): ([f32; 4], [f32; 4]),
    ) {
        let c = &mut self.state.current;
        c.raster_pos = pos;
        c.raster_valid = true;
        c.raster_color = color;
        c.raster_secondary_color = secondary;
        c.raster_index = c.index;
        c.raster_tex_coords = tex;
        c.raster_distance = distance;
        if self.vertex.render_mode == GL_SELECT {
            self.vertex.select.hit_z(pos[2]);
        }
    }

    /// Feedback and selection for glBitmap (GL_BITMAP_TOKEN), glDrawPixels
    /// (GL_DRAW_PIXEL_TOKEN) and glCopyPixels (GL_COPY_PIXEL_TOKEN) outside GL_RENDER mode
    /// (spec 5.2, 5.3): with a valid raster position, feedback writes the token and the raster
    /// position as a vertex, selection records a hit. The pixel commands call this (and draw
    /// nothing) when `self.vertex.render_mode() != GL_RENDER`.
    pub fn raster_feedback(&mut self, token: u32) {
        let c = &self.state.current;
        if !c.raster_valid {
            return;
        }
        let v = crate::raster::RasterVertex {
            win: [
                c.raster_pos[0],
                c.raster_pos[1],
                c.raster_pos[2],
                if c.raster_pos[3] != 0.0 {
                    1.0 / c.raster_pos[3]
                } else {
                    1.0
                },
            ],
            color: c.raster_color,
            secondary: c.raster_secondary_color,
            tex: c.raster_tex_coords,
            fog: c.raster_distance,
            point_size: 1.0,
        };
        match self.vertex.render_mode {
            GL_FEEDBACK => {
                self.vertex.feedback.token(token);
                self.vertex.feedback.vertex(&v);
            }
            GL_SELECT => self.vertex.select.hit_z(v.win[2]),
            _ => {}
        }
    }
}
