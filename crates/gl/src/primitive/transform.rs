//! Vertex transformation (spec 2.11): object → eye → clip coordinates for a whole batch in
//! straight loops LLVM vectorizes, clip codes against the view volume and the user planes
//! (spec 2.12), perspective division and the viewport/depth-range transformation.

use super::setup::Setup;
use super::texgen::generate;
use super::Batch;
use super::Pipe;
use crate::limits::MAX_TEXTURE_UNITS;
use crate::raster::RasterVertex;

pub(crate) use crate::state::transform::mat_mul;

#[inline(always)]
pub(crate) fn dot4(a: &[f32; 4], b: &[f32; 4]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

#[inline(always)]
pub(crate) fn clamp01(c: [f32; 4]) -> [f32; 4] {
    c.map(|x| x.clamp(0.0, 1.0))
}

/// Bits 0-5: outside the view-volume planes -x, +x, -y, +y, -z, +z; bit 6+k: outside the
/// k-th enabled user clip plane.
#[inline(always)]
pub(crate) fn view_code(c: &[f32; 4]) -> u32 {
    let w = c[3];
    (c[0] < -w) as u32
        | ((c[0] > w) as u32) << 1
        | ((c[1] < -w) as u32) << 2
        | ((c[1] > w) as u32) << 3
        | ((c[2] < -w) as u32) << 4
        | ((c[2] > w) as u32) << 5
}

/// Signed distance of a vertex to clip plane `k` (inside when >= 0), see [`view_code`].
#[inline]
pub(crate) fn plane_dist(s: &Setup, k: usize, clip: &[f32; 4], eye: &[f32; 4]) -> f32 {
    let w = clip[3];
    match k {
        0 => w + clip[0],
        1 => w - clip[0],
        2 => w + clip[1],
        3 => w - clip[1],
        4 => w + clip[2],
        5 => w - clip[2],
        _ => dot4(&s.planes[k - 6].1, eye),
    }
}

/// Full clip code of a vertex (view volume and user planes).
#[inline]
pub(crate) fn clip_code(s: &Setup, clip: &[f32; 4], eye: &[f32; 4]) -> u32 {
    let mut code = view_code(clip);
    for (k, (_, p)) in s.planes.iter().enumerate() {
        code |= ((dot4(p, eye) < 0.0) as u32) << (6 + k);
    }
    code
}

/// Perspective division and viewport transformation (spec 2.11.1); w becomes 1/w_clip.
#[inline(always)]
pub(crate) fn to_window(s: &Setup, c: &[f32; 4]) -> [f32; 4] {
    to_window_inv(s, c, 1.0 / c[3])
}

/// `to_window` given `iw` = 1 / c[3].
#[inline(always)]
fn to_window_inv(s: &Setup, c: &[f32; 4], iw: f32) -> [f32; 4] {
    let [vx, vy, vw, vh] = s.viewport;
    let [n, f] = s.depth_range;
    [
        (c[0] * iw + 1.0) * 0.5 * vw + vx,
        (c[1] * iw + 1.0) * 0.5 * vh + vy,
        c[2] * iw * ((f - n) * 0.5) + (n + f) * 0.5,
        iw,
    ]
}

impl Pipe {
    /// Transforms the whole batch: clip coordinates (object → clip with the premultiplied
    /// projection × modelview unless eye coordinates are needed for user clip planes, the fog
    /// distance, point attenuation, lighting or texgen), clip codes, and a window-space
    /// `RasterVertex` with all attributes for every vertex (window coordinates are only
    /// meaningful for vertices with code 0). Each stage is one straight loop over the batch.
    pub(crate) fn transform(&mut self, s: &Setup, b: &Batch) {
        self.clip.clear();
        self.codes.clear();
        self.rv.clear();
        self.eye.clear();
        self.back.clear();
        if s.need_eye() {
            self.eye
                .extend(b.obj.iter().map(|o| mat_mul(&s.modelview, o)));
            self.clip
                .extend(self.eye.iter().map(|e| mat_mul(&s.projection, e)));
        } else {
            self.clip.extend(b.obj.iter().map(|o| mat_mul(&s.mvp, o)));
        }
        // The divisions in a loop of their own, which vectorizes: inside the loops that
        // build the raster vertices, each vertex waited for its division.
        self.inv_w.clear();
        self.inv_w.extend(self.clip.iter().map(|c| 1.0 / c[3]));
        if s.planes.is_empty() {
            self.codes.extend(self.clip.iter().map(view_code));
        } else {
            self.codes.extend(
                self.clip
                    .iter()
                    .zip(&self.eye)
                    .map(|(c, e)| clip_code(s, c, e)),
            );
        }
        let simple = s.texgen.is_empty()
            && s.tex_matrix.iter().all(Option::is_none)
            && s.point.atten.is_none();
        if simple {
            self.attributes_simple(s, b);
        } else {
            self.attributes(s, b);
        }
    }

    /// The window coordinates of vertex `i` (zero when it is outside the view volume).
    #[inline(always)]
    fn win(&self, s: &Setup, i: usize) -> [f32; 4] {
        if self.codes[i] == 0 {
            to_window_inv(s, &self.clip[i], self.inv_w[i])
        } else {
            [0.0; 4]
        }
    }

    /// The raster vertices when texture coordinates and point sizes pass through unchanged
    /// (no texgen, texture matrices or point attenuation): colours as specified or lit, the
    /// fog coordinate or eye distance (as `attributes`). One straight loop per case: the
    /// window position and colours first (texture coordinates shared by the batch written
    /// with them), then, only when they vary or are used, the texture coordinates and the
    /// fog value in passes of their own, so that no loop tests a loop-invariant case per
    /// vertex.
    fn attributes_simple(&mut self, s: &Setup, b: &Batch) {
        let n = b.obj.len();
        if let Some(l) = s.lighting.as_deref() {
            l.light_batch(b, &self.eye, &mut self.lit, &mut self.back);
        }
        let shared_tex = b.tex.iter().all(|t| !t.varying);
        let tex: [[f32; 4]; MAX_TEXTURE_UNITS] = std::array::from_fn(|u| b.tex[u].value);
        let point_size = s.point.size;
        let mut rv = std::mem::take(&mut self.rv);
        rv.reserve(n);
        let at = self.clip[..n]
            .iter()
            .zip(&self.codes[..n])
            .zip(&self.inv_w[..n]);
        let win = |((c, &code), &iw): ((&[f32; 4], &u32), &f32)| {
            if code == 0 {
                to_window_inv(s, c, iw)
            } else {
                [0.0; 4]
            }
        };
        if s.lighting.is_some() {
            rv.extend(at.zip(&self.lit[..n]).map(|(w, c)| RasterVertex {
                win: win(w),
                color: c[0],
                secondary: c[1],
                tex,
                fog: 0.0,
                point_size,
            }));
        } else {
            let secondary = clamp01(b.secondary.value);
            rv.extend(at.enumerate().map(|(i, w)| RasterVertex {
                win: win(w),
                color: clamp01(b.color.get(i)),
                secondary: if b.secondary.varying {
                    clamp01(b.secondary.per_vertex[i])
                } else {
                    secondary
                },
                tex,
                fog: 0.0,
                point_size,
            }));
        }
        if !shared_tex {
            for (i, r) in rv.iter_mut().enumerate() {
                r.tex = std::array::from_fn(|u| b.tex[u].get(i));
            }
        }
        // |c| per vertex, interpolated: see `fragment::fog` (as Mesa does); 0 when there are
        // no eye coordinates (fog is then off).
        if s.fog_coord_source {
            for (i, r) in rv.iter_mut().enumerate() {
                r.fog = b.fog.get(i).abs();
            }
        } else if !self.eye.is_empty() {
            for (r, e) in rv.iter_mut().zip(&self.eye) {
                r.fog = e[2].abs();
            }
        }
        self.rv = rv;
    }

    /// The raster vertices in the general case: lighting (spec 2.14), texgen (2.11.4),
    /// texture matrices, fog distance and derived point sizes.
    fn attributes(&mut self, s: &Setup, b: &Batch) {
        let n = b.obj.len();
        let lit = s.lighting.as_deref();
        if let Some(l) = lit {
            l.light_batch(b, &self.eye, &mut self.lit, &mut self.back);
        }
        self.rv.reserve(n);
        for i in 0..n {
            let obj = &b.obj[i];
            let eye = self.eye.get(i).copied().unwrap_or_default();
            let (color, secondary) = match lit {
                None => (clamp01(b.color.get(i)), clamp01(b.secondary.get(i))),
                Some(_) => (self.lit[i][0], self.lit[i][1]),
            };
            let mut tex = std::array::from_fn(|u| b.tex[u].get(i));
            if !s.texgen.is_empty() {
                generate(s, &mut tex, obj, &eye, &b.normal.get(i));
            }
            for (t, m) in tex.iter_mut().zip(&s.tex_matrix).take(MAX_TEXTURE_UNITS) {
                if let Some(m) = m {
                    *t = mat_mul(m, t);
                }
            }
            // |c| per vertex, interpolated: see `fragment::fog` (as Mesa does).
            let fog = if s.fog_coord_source {
                b.fog.get(i).abs()
            } else {
                eye[2].abs()
            };
            let point_size = if s.point.atten.is_some() {
                // The distance is |z_e|, as Mesa computes it (and piglit's point-attenuation
                // expects), not the Euclidean eye distance of spec 3.3: see ARCHITECTURE.md.
                s.point.derived(eye[2].abs())
            } else {
                s.point.size
            };
            let win = self.win(s, i);
            self.rv.push(RasterVertex {
                win,
                color,
                secondary,
                tex,
                fog,
                point_size,
            });
        }
    }
}
