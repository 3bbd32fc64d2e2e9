//! Lighting a whole batch (spec 2.14.1) in straight passes over its columns.
//!
//! Why: lighting vertex by vertex re-derives every light's constants, clones the material
//! and calls `powf` for each vertex. The common case — only infinite lights without spots,
//! an infinite viewer and no colour material varying in the batch — makes every per-light
//! term except the two dot products constant: the light's unit direction VP and half vector
//! h, the products a_cm a_cl (folded into one base colour with e_cm + a_cm a_cs), d_cm d_cl
//! and s_cm s_cl. [`FastLights`] holds those, computed once per state snapshot, and
//! [`Lighting::light_batch`] evaluates chunks of vertices as structure-of-arrays f32 loops
//! that LLVM vectorizes, with a polynomial `pow` accurate to about 1e-6 relative (far inside
//! the 1/255 the lighting proptest asks of every path). Every other state goes through the
//! per-vertex evaluation [`Lighting::shade`]. Vertices that were lit before a glMaterial
//! inside Begin/End (`Context::cmd_material`) keep the colours they got then.

use super::lighting::{normalized, Lighting};
use crate::vertex::Batch;

/// Front and back lit colours of one vertex: `[face][primary, secondary]`.
pub(crate) type LitPair = [[f32; 4]; 2];

/// An infinite light without a spot: direction, ambient, diffuse, specular.
pub(crate) type FastLight = ([f32; 3], [f32; 3], [f32; 3], [f32; 3]);

/// A face's material: ambient, diffuse, specular, emission, shininess.
pub(crate) type FaceMaterial = ([f32; 4], [f32; 4], [f32; 4], [f32; 4], f32);

/// Vertices per structure-of-arrays chunk.
const CHUNK: usize = 8;

/// One face's constants in the fast case.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct FastFace {
    /// e_cm + a_cm a_cs + sum of a_cm a_cl.
    base: [f32; 3],
    /// d_cm's alpha, clamped.
    alpha: f32,
    /// Per light: d_cm d_cl and s_cm s_cl.
    diffuse: Vec<[f32; 3]>,
    specular: Vec<[f32; 3]>,
    shininess: f32,
}

/// The per-light constants of the fast case (spec eq. 2.2-2.3 with att = spot = 1).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct FastLights {
    /// Per light: the unit direction VP and the unit half vector h = VP + (0, 0, 1).
    vp: Vec<[f32; 3]>,
    h: Vec<[f32; 3]>,
    faces: [FastFace; 2],
}

impl FastLights {
    /// The constants for `lights` (per light: direction of an infinite light, ambient,
    /// diffuse, specular) and the two materials `mats` (ambient, diffuse, specular,
    /// emission, shininess).
    pub(crate) fn new(
        lights: &[FastLight],
        mats: [FaceMaterial; 2],
        model_ambient: &[f32; 4],
    ) -> Self {
        let vp: Vec<[f32; 3]> = lights.iter().map(|l| normalized(l.0)).collect();
        let h = vp
            .iter()
            .map(|v| normalized([v[0], v[1], v[2] + 1.0]))
            .collect();
        let faces = mats.map(|(a, d, s, e, shininess)| {
            let mut base: [f32; 3] = std::array::from_fn(|k| e[k] + a[k] * model_ambient[k]);
            for l in lights {
                for k in 0..3 {
                    base[k] += a[k] * l.1[k];
                }
            }
            FastFace {
                base,
                alpha: d[3].clamp(0.0, 1.0),
                diffuse: lights
                    .iter()
                    .map(|l| std::array::from_fn(|k| d[k] * l.2[k]))
                    .collect(),
                specular: lights
                    .iter()
                    .map(|l| std::array::from_fn(|k| s[k] * l.3[k]))
                    .collect(),
                shininess,
            }
        });
        FastLights { vp, h, faces }
    }
}

/// x^y for x >= 0 and y in [0, 128] (0^0 = 1; results above 2^126 saturate there), as
/// exp2(y log2 x) with polynomials; branch-free so that loops over it vectorize.
#[inline(always)]
pub(crate) fn powf_fast(x: f32, y: f32) -> f32 {
    // log2 x = e + log2 m with m in [sqrt(1/2), sqrt 2): log2 m = 2/ln2 atanh(t), t = (m-1)/(m+1).
    let bits = x.max(1e-30).to_bits();
    let mut e = ((bits >> 23) as i32 - 127) as f32;
    let mut m = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    let big = m > std::f32::consts::SQRT_2;
    m = if big { m * 0.5 } else { m };
    e += if big { 1.0 } else { 0.0 };
    let t = (m - 1.0) / (m + 1.0);
    let t2 = t * t;
    let atanh = t * (1.0 + t2 * (1.0 / 3.0 + t2 * (1.0 / 5.0 + t2 * (1.0 / 7.0))));
    let l = e + atanh * (2.0 / std::f32::consts::LN_2);
    // exp2 of z = y l: z = i + f with i an integer and f in [-0.5, 0.5].
    let z = (y * l).clamp(-125.0, 126.0);
    let i = (z + if z < 0.0 { -0.5 } else { 0.5 }) as i32;
    let f = (z - i as f32) * std::f32::consts::LN_2;
    let p = 1.0
        + f * (1.0
            + f * (0.5
                + f * (1.0 / 6.0 + f * (1.0 / 24.0 + f * (1.0 / 120.0 + f * (1.0 / 720.0))))));
    let r = p * f32::from_bits(((i + 127) as u32) << 23);
    if x <= 0.0 && y > 0.0 || z <= -125.0 {
        0.0
    } else {
        r
    }
}

/// Scratch columns for [`Lighting::light_batch`], kept between batches.
#[derive(Debug, Default)]
pub(crate) struct LightScratch {
    nx: Vec<f32>,
    ny: Vec<f32>,
    nz: Vec<f32>,
}

impl Lighting {
    /// Lights every vertex of `b` (eye positions `eye`): appends the front colours to
    /// `front` and, with two-sided lighting, the back colours to `back`.
    pub(crate) fn light_batch(
        &self,
        b: &Batch,
        eye: &[[f32; 4]],
        scratch: &mut LightScratch,
        front: &mut Vec<LitPair>,
        back: &mut Vec<LitPair>,
    ) {
        let n = b.len();
        front.clear();
        back.clear();
        front.reserve(n);
        if self.two_side {
            back.reserve(n);
        }
        // Vertices lit before a material change inside Begin/End.
        let pre = b.lit.len().min(n);
        for l in &b.lit[..pre] {
            front.push(l[0]);
            if self.two_side {
                back.push(l[1]);
            }
        }
        let with_color;
        let fast = match (&self.fast, self.color_material) {
            (Some(f), None) => Some(f),
            // Colour material with one colour for the whole batch: a constant material too.
            (Some(_), Some(_)) if !b.color.varying => {
                with_color = self.fast_lights(&b.color.value);
                Some(&with_color)
            }
            _ => None,
        };
        match fast {
            Some(f) => self.light_fast(f, b, pre, scratch, front, back),
            None => {
                for (i, e) in eye.iter().enumerate().take(n).skip(pre) {
                    let nrm = self.eye_normal(&b.normal.get(i));
                    let c = b.color.get(i);
                    front.push(pair(self.shade(e, &nrm, &c, 0)));
                    if self.two_side {
                        back.push(pair(self.shade(e, &nrm, &c, 1)));
                    }
                }
            }
        }
    }

    /// The fast case for vertices `from..` of `b`.
    fn light_fast(
        &self,
        f: &FastLights,
        b: &Batch,
        from: usize,
        s: &mut LightScratch,
        front: &mut Vec<LitPair>,
        back: &mut Vec<LitPair>,
    ) {
        let n = b.len();
        if from >= n {
            return;
        }
        if !b.normal.varying {
            // One normal: every vertex has the same colours.
            let nrm = self.eye_normal(&b.normal.value);
            let (fr, bk) = one_vertex(f, nrm, self.two_side, self.separate_specular);
            front.resize(n, fr);
            if self.two_side {
                back.resize(n, bk);
            }
            return;
        }
        let count = n - from;
        for v in [&mut s.nx, &mut s.ny, &mut s.nz] {
            v.clear();
            v.resize(count.next_multiple_of(CHUNK), 0.0);
        }
        // Eye normals (spec 2.11.3) in straight passes: the matrix, then the scaling.
        let nm = &self.normals;
        let m = &nm.matrix;
        for (k, o) in b.normal.per_vertex[from..n].iter().enumerate() {
            s.nx[k] = m[0][0] * o[0] + m[0][1] * o[1] + m[0][2] * o[2];
            s.ny[k] = m[1][0] * o[0] + m[1][1] * o[1] + m[1][2] * o[2];
            s.nz[k] = m[2][0] * o[0] + m[2][1] * o[1] + m[2][2] * o[2];
        }
        if nm.normalize {
            for k in 0..count {
                let l = (s.nx[k] * s.nx[k] + s.ny[k] * s.ny[k] + s.nz[k] * s.nz[k]).sqrt();
                let r = if l > 0.0 { 1.0 / l } else { 1.0 };
                s.nx[k] *= r;
                s.ny[k] *= r;
                s.nz[k] *= r;
            }
        } else if nm.rescale != 1.0 {
            for k in 0..count {
                s.nx[k] *= nm.rescale;
                s.ny[k] *= nm.rescale;
                s.nz[k] *= nm.rescale;
            }
        }
        let faces_lit = if self.two_side { 2 } else { 1 };
        let mut out = [[[0.0f32; CHUNK]; 6]; 2];
        for c0 in (0..count).step_by(CHUNK) {
            let nx: &[f32; CHUNK] = s.nx[c0..c0 + CHUNK].try_into().unwrap_or(&[0.0; CHUNK]);
            let ny: &[f32; CHUNK] = s.ny[c0..c0 + CHUNK].try_into().unwrap_or(&[0.0; CHUNK]);
            let nz: &[f32; CHUNK] = s.nz[c0..c0 + CHUNK].try_into().unwrap_or(&[0.0; CHUNK]);
            for (face, o) in out.iter_mut().enumerate().take(faces_lit) {
                let sign = if face == 0 { 1.0 } else { -1.0 };
                chunk(f, &f.faces[face], sign, nx, ny, nz, o);
            }
            let len = CHUNK.min(count - c0);
            for j in 0..len {
                let fr = finish(&f.faces[0], &out[0], j, self.separate_specular);
                front.push(fr);
                if self.two_side {
                    back.push(finish(&f.faces[1], &out[1], j, self.separate_specular));
                }
            }
        }
    }
}

fn pair(c: ([f32; 4], [f32; 4])) -> LitPair {
    [c.0, c.1]
}

/// Lights CHUNK normals (`sign` -1 for the back face) into `o`: diffuse r, g, b, then
/// specular r, g, b, unclamped and without the base colour.
#[inline(always)]
fn chunk(
    f: &FastLights,
    face: &FastFace,
    sign: f32,
    nx: &[f32; CHUNK],
    ny: &[f32; CHUNK],
    nz: &[f32; CHUNK],
    o: &mut [[f32; CHUNK]; 6],
) {
    *o = [[0.0; CHUNK]; 6];
    for (l, (vp, h)) in f.vp.iter().zip(&f.h).enumerate() {
        let d = face.diffuse[l];
        let sp = face.specular[l];
        for j in 0..CHUNK {
            let ndl = sign * (nx[j] * vp[0] + ny[j] * vp[1] + nz[j] * vp[2]);
            let nh = (sign * (nx[j] * h[0] + ny[j] * h[1] + nz[j] * h[2])).max(0.0);
            let diff = ndl.max(0.0);
            // f_i of eq. 2.2, as a select so that the loop vectorizes.
            let lit = if ndl > 0.0 { 1.0 } else { 0.0 };
            let spec = lit * powf_fast(nh, face.shininess);
            for k in 0..3 {
                o[k][j] += diff * d[k];
                o[3 + k][j] += spec * sp[k];
            }
        }
    }
}

/// The colours of vertex `j` of a lit chunk.
#[inline(always)]
fn finish(face: &FastFace, o: &[[f32; CHUNK]; 6], j: usize, separate: bool) -> LitPair {
    let cl = |x: f32| x.clamp(0.0, 1.0);
    let c: [f32; 3] = std::array::from_fn(|k| face.base[k] + o[k][j]);
    let s: [f32; 3] = std::array::from_fn(|k| o[3 + k][j]);
    if separate {
        [
            [cl(c[0]), cl(c[1]), cl(c[2]), face.alpha],
            [cl(s[0]), cl(s[1]), cl(s[2]), 1.0],
        ]
    } else {
        [
            [
                cl(c[0] + s[0]),
                cl(c[1] + s[1]),
                cl(c[2] + s[2]),
                face.alpha,
            ],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }
}

/// Front and back colours of one eye normal in the fast case.
fn one_vertex(f: &FastLights, n: [f32; 3], two_side: bool, separate: bool) -> (LitPair, LitPair) {
    let mut nx = [0.0; CHUNK];
    let mut ny = [0.0; CHUNK];
    let mut nz = [0.0; CHUNK];
    (nx[0], ny[0], nz[0]) = (n[0], n[1], n[2]);
    let mut o = [[0.0; CHUNK]; 6];
    chunk(f, &f.faces[0], 1.0, &nx, &ny, &nz, &mut o);
    let fr = finish(&f.faces[0], &o, 0, separate);
    if !two_side {
        return (fr, fr);
    }
    chunk(f, &f.faces[1], -1.0, &nx, &ny, &nz, &mut o);
    (fr, finish(&f.faces[1], &o, 0, separate))
}

#[cfg(test)]
mod tests {
    use super::powf_fast;

    /// The polynomial pow is within 2e-6 of f64's for x <= 1 (results in [0, 1]) and within
    /// 5e-5 relative above (where lighting clamps the result anyway).
    #[test]
    fn powf_fast_matches_powf() {
        let mut worst = 0.0f64;
        for i in 0..=1500 {
            let x = i as f32 / 1000.0;
            for y in [0.0f32, 0.3, 1.0, 2.5, 10.0, 37.7, 64.0, 100.0, 128.0] {
                let want = if y == 0.0 {
                    1.0
                } else {
                    (x as f64).powf(y as f64)
                };
                let err = (powf_fast(x, y) as f64 - want).abs();
                if x <= 1.0 {
                    worst = worst.max(err);
                } else if want < 1e30 {
                    worst = worst.max(err / want / 25.0);
                }
            }
        }
        assert!(worst < 2e-6, "worst error {worst}");
        assert_eq!(powf_fast(0.0, 0.0), 1.0);
        assert_eq!(powf_fast(0.0, 5.0), 0.0);
    }
}
