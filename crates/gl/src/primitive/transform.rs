//! Vertex transformation (spec 2.11): object → eye → clip coordinates for a whole batch in
//! straight loops LLVM vectorizes, clip codes against the view volume and the user planes
//! (spec 2.12), perspective division and the viewport/depth-range transformation.

use super::setup::Setup;
use super::texgen::generate;
use super::Pipe;
use crate::raster::{RasterVertex, MAX_TEXTURE_UNITS};
use crate::vertex::Batch;

/// m (column-major) times v.
#[inline(always)]
pub(crate) fn mat_mul(m: &[f32; 16], v: &[f32; 4]) -> [f32; 4] {
    [
        m[0] * v[0] + m[4] * v[1] + m[8] * v[2] + m[12] * v[3],
        m[1] * v[0] + m[5] * v[1] + m[9] * v[2] + m[13] * v[3],
        m[2] * v[0] + m[6] * v[1] + m[10] * v[2] + m[14] * v[3],
        m[3] * v[0] + m[7] * v[1] + m[11] * v[2] + m[15] * v[3],
    ]
}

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
    let iw = 1.0 / c[3];
    let [vx, vy, vw, vh] = s.viewport;
    let [n, f] = s.depth_range;
    [
        (c[0] * iw + 1.0) * 0.5 * vw + vx,
        (c[1] * iw + 1.0) * 0.5 * vh + vy,
        c[2] * iw * ((f - n) * 0.5) + (n + f) * 0.5,
        iw,
    ]
}

/// The colours a vertex carries into rasterization without lighting: (primary, secondary),
/// the current colours (spec 2.14); with lighting `Pipe::transform` uses `Lighting::shade`.
#[inline(always)]
pub(crate) fn vertex_colors(b: &Batch, i: usize) -> ([f32; 4], [f32; 4]) {
    (clamp01(b.color[i]), clamp01(b.secondary[i]))
}

impl Pipe {
    /// Transforms the whole batch in one pass: clip coordinates (object → clip with the
    /// premultiplied projection × modelview unless eye coordinates are needed for user clip
    /// planes, the fog distance or point attenuation), clip codes, and a window-space
    /// `RasterVertex` with all attributes for every vertex (window coordinates are only
    /// meaningful for vertices with code 0).
    pub(crate) fn transform(&mut self, s: &Setup, b: &Batch) {
        let n = b.obj.len();
        self.clip.clear();
        self.codes.clear();
        self.rv.clear();
        self.eye.clear();
        self.back.clear();
        let lit = s.lighting.as_deref();
        self.clip.reserve(n);
        self.codes.reserve(n);
        self.rv.reserve(n);
        let need_eye = s.need_eye();
        if need_eye {
            self.eye.reserve(n);
        }
        let any_tex_matrix = s.tex_matrix.iter().any(Option::is_some);
        for i in 0..n {
            let obj = &b.obj[i];
            let (clip, eye) = if need_eye {
                let eye = mat_mul(&s.modelview, obj);
                (mat_mul(&s.projection, &eye), eye)
            } else {
                (mat_mul(&s.mvp, obj), [0.0; 4])
            };
            let code = if s.planes.is_empty() {
                view_code(&clip)
            } else {
                clip_code(s, &clip, &eye)
            };
            let (color, secondary) = match lit {
                None => vertex_colors(b, i),
                Some(l) => {
                    let n = l.eye_normal(&b.normal[i]);
                    if l.two_side {
                        let (p, q) = l.shade(&eye, &n, &b.color[i], 1);
                        self.back.push([p, q]);
                    }
                    l.shade(&eye, &n, &b.color[i], 0)
                }
            };
            let mut tex = b.tex[i];
            if !s.texgen.is_empty() {
                generate(s, &mut tex, obj, &eye, &b.normal[i]);
            }
            if any_tex_matrix {
                for (u, t) in tex.iter_mut().enumerate().take(MAX_TEXTURE_UNITS) {
                    if let Some(m) = &s.tex_matrix[u] {
                        *t = mat_mul(m, t);
                    }
                }
            }
            let fog = if s.fog_coord_source {
                b.fog[i]
            } else {
                eye[2].abs()
            };
            let point_size = if s.point.atten.is_some() {
                let d = (eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]).sqrt();
                s.point.derived(d)
            } else {
                s.point.size
            };
            let win = if code == 0 {
                to_window(s, &clip)
            } else {
                [0.0; 4]
            };
            self.clip.push(clip);
            self.codes.push(code);
            if need_eye {
                self.eye.push(eye);
            }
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
