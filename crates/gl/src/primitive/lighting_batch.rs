//! Lighting a whole batch (spec 2.14.1) in straight passes over its columns.
//!
//! Why: lighting vertex by vertex re-derives every light's constants, clones the material
//! and calls `powf` for each vertex. The common case — only infinite lights without spots,
//! an infinite viewer and no colour material varying in the batch — makes every per-light
//! term except the two dot products constant: the light's unit direction VP and half vector
//! h, the products a_cm a_cl (folded into one base colour with e_cm + a_cm a_cs), d_cm d_cl
//! and s_cm s_cl. [`FastLights`] holds those, computed once per state snapshot, and
//! [`Lighting::light_batch`] evaluates chunks of 16 vertices as structure-of-arrays f32 loops,
//! compiled once per SIMD level (`simd::Kernel`, run at `Lighting::level`) so that LLVM
//! vectorizes them at that level's width, with a branch-free polynomial `pow` accurate to
//! about 1e-6 relative (far inside the 1/255 the lighting proptest asks of every path). The
//! same operations run in the same order at every level, so the colours are bit-identical. Every other state goes through the
//! per-vertex evaluation [`Lighting::shade`]. Vertices that were lit before a glMaterial
//! inside Begin/End (`Context::cmd_material`) keep the colours they got then.

use super::lighting::{normalized, Lighting};
use super::Batch;

/// Front and back lit colours of one vertex: `[face][primary, secondary]`.
pub(crate) type LitPair = [[f32; 4]; 2];

/// An infinite light without a spot: direction, ambient, diffuse, specular.
pub(crate) type FastLight = ([f32; 3], [f32; 3], [f32; 3], [f32; 3]);

/// A face's material: ambient, diffuse, specular, emission, shininess.
pub(crate) type FaceMaterial = ([f32; 4], [f32; 4], [f32; 4], [f32; 4], f32);

/// Vertices per structure-of-arrays chunk: 16 f32 lanes are one AVX-512 vector, two AVX2
/// ones, four SSE2 ones.
const CHUNK: usize = 16;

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
    // max/min rather than clamp: a NaN becomes -125 (a result of 0), and the conversion
    // below needs no NaN or overflow fix-up, so it vectorizes to one instruction.
    #[allow(clippy::manual_clamp)] // clamp would keep NaN
    let z = (y * l).max(-125.0).min(126.0);
    let i = simd::f32_to_i32(z + if z < 0.0 { -0.5 } else { 0.5 });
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

impl Lighting {
    /// Lights every vertex of `b` (eye positions `eye`): appends the front colours to
    /// `front` and, with two-sided lighting, the back colours to `back`.
    pub(crate) fn light_batch(
        &self,
        b: &Batch,
        eye: &[[f32; 4]],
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
            Some(f) => self.light_fast(f, b, pre, front, back),
            None => {
                // Without eye coordinates (`needs_eye` is false) `shade` does not read them.
                for i in pre..n {
                    let e = &eye.get(i).copied().unwrap_or([0.0, 0.0, 0.0, 1.0]);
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
        // The varying normals, lit by the kernel compiled for the SIMD level, appended after
        // the vertices lit before a material change.
        self.level.dispatch(LightRun {
            l: self,
            f,
            normals: &b.normal.per_vertex[from..n],
            front,
            back,
        });
    }
}

/// The fast case's per-level kernel: eye normals (spec 2.11.3) and lit colours of CHUNK
/// vertices at a time, as structure-of-arrays loops LLVM vectorizes at the level's width.
/// Every level runs the same f32 operations in the same order, so the colours are the same
/// bits at every level (tested).
struct LightRun<'a> {
    l: &'a Lighting,
    f: &'a FastLights,
    /// Object normals of the vertices to light.
    normals: &'a [[f32; 3]],
    /// Where their colours are appended; `back` only with two-sided lighting.
    front: &'a mut Vec<LitPair>,
    back: &'a mut Vec<LitPair>,
}

impl simd::Kernel for LightRun<'_> {
    type Output = ();

    #[inline(always)]
    fn run(self) {
        let LightRun {
            l,
            f,
            normals,
            front,
            back,
        } = self;
        let nm = &l.normals;
        let m = &nm.matrix;
        let (two_side, separate) = (l.two_side, l.separate_specular);
        let mut out = [[0.0f32; CHUNK]; 6];
        for objs in normals.chunks(CHUNK) {
            let (mut nx, mut ny, mut nz) = ([0.0f32; CHUNK], [0.0f32; CHUNK], [0.0f32; CHUNK]);
            for (k, o) in objs.iter().enumerate() {
                nx[k] = m[0][0] * o[0] + m[0][1] * o[1] + m[0][2] * o[2];
                ny[k] = m[1][0] * o[0] + m[1][1] * o[1] + m[1][2] * o[2];
                nz[k] = m[2][0] * o[0] + m[2][1] * o[1] + m[2][2] * o[2];
            }
            if nm.normalize {
                for k in 0..CHUNK {
                    let len = (nx[k] * nx[k] + ny[k] * ny[k] + nz[k] * nz[k]).sqrt();
                    let r = if len > 0.0 { 1.0 / len } else { 1.0 };
                    nx[k] *= r;
                    ny[k] *= r;
                    nz[k] *= r;
                }
            } else if nm.rescale != 1.0 {
                for k in 0..CHUNK {
                    nx[k] *= nm.rescale;
                    ny[k] *= nm.rescale;
                    nz[k] *= nm.rescale;
                }
            }
            chunk(f, &f.faces[0], 1.0, &nx, &ny, &nz, &mut out);
            finish_chunk(&f.faces[0], &out, separate, objs.len(), front);
            if two_side {
                chunk(f, &f.faces[1], -1.0, &nx, &ny, &nz, &mut out);
                finish_chunk(&f.faces[1], &out, separate, objs.len(), back);
            }
        }
    }
}

/// Appends the colours of the first `len` vertices of a lit chunk `o`.
#[inline(always)]
fn finish_chunk(
    face: &FastFace,
    o: &[[f32; CHUNK]; 6],
    separate: bool,
    len: usize,
    out: &mut Vec<LitPair>,
) {
    let lanes = finish_lanes(face, o, separate);
    out.extend((0..len.min(CHUNK)).map(|j| lit_pair(face, &lanes, j)));
}

/// Primary and secondary r, g, b of a lit chunk, lane-wise: the base colour added and
/// clamped, the specular term in the primary colour or (separate specular) on its own.
#[inline(always)]
fn finish_lanes(face: &FastFace, o: &[[f32; CHUNK]; 6], separate: bool) -> [[[f32; CHUNK]; 3]; 2] {
    let cl = |x: f32| x.clamp(0.0, 1.0);
    let mut p = [[0.0f32; CHUNK]; 3];
    let mut s = [[0.0f32; CHUNK]; 3];
    if separate {
        for k in 0..3 {
            for j in 0..CHUNK {
                p[k][j] = cl(face.base[k] + o[k][j]);
                s[k][j] = cl(o[3 + k][j]);
            }
        }
    } else {
        for k in 0..3 {
            for j in 0..CHUNK {
                p[k][j] = cl(face.base[k] + o[k][j] + o[3 + k][j]);
            }
        }
    }
    [p, s]
}

/// The colours of vertex `j` of `finish_lanes`' result.
#[inline(always)]
fn lit_pair(face: &FastFace, [p, s]: &[[[f32; CHUNK]; 3]; 2], j: usize) -> LitPair {
    [
        [p[0][j], p[1][j], p[2][j], face.alpha],
        [s[0][j], s[1][j], s[2][j], 1.0],
    ]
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

/// Front and back colours of one eye normal in the fast case.
fn one_vertex(f: &FastLights, n: [f32; 3], two_side: bool, separate: bool) -> (LitPair, LitPair) {
    let mut nx = [0.0; CHUNK];
    let mut ny = [0.0; CHUNK];
    let mut nz = [0.0; CHUNK];
    (nx[0], ny[0], nz[0]) = (n[0], n[1], n[2]);
    let mut o = [[0.0; CHUNK]; 6];
    chunk(f, &f.faces[0], 1.0, &nx, &ny, &nz, &mut o);
    let fr = lit_pair(&f.faces[0], &finish_lanes(&f.faces[0], &o, separate), 0);
    if !two_side {
        return (fr, fr);
    }
    chunk(f, &f.faces[1], -1.0, &nx, &ny, &nz, &mut o);
    let bk = lit_pair(&f.faces[1], &finish_lanes(&f.faces[1], &o, separate), 0);
    (fr, bk)
}

#[cfg(test)]
mod tests {
    use super::powf_fast;
    use crate::primitive::lighting::{Lighting, NormalXform};
    use crate::primitive::{Batch, VertexAttribs};
    use crate::state::LightingState;

    /// The batch kernel gives bit-identical colours at every SIMD level, one- and two-sided,
    /// with single and separate specular colour, under GL_NORMALIZE, GL_RESCALE_NORMAL or
    /// neither, for a batch that is not a multiple of the chunk size; and the same as the
    /// per-vertex path (`Lighting::shade`) to 1e-5 (the polynomial pow).
    #[test]
    fn batch_lighting_is_identical_at_every_level() {
        let mut st = LightingState::default();
        st.lights[0].enabled = true;
        st.lights[0].position = [0.5, 0.7, 1.0, 0.0];
        st.lights[2].enabled = true;
        st.lights[2].position = [-0.3, 0.2, 0.4, 0.0];
        st.lights[2].diffuse = [0.2, 0.6, 0.9, 1.0];
        st.lights[2].specular = [0.5, 0.4, 0.3, 1.0];
        for m in &mut st.materials {
            m.specular = [0.9, 0.8, 0.7, 1.0];
            m.shininess = 27.5;
        }
        st.materials[1].diffuse = [0.1, 0.9, 0.3, 0.6];
        let mut b = Batch::default();
        for i in 0..53 {
            let t = i as f32 * 0.37;
            let a = VertexAttribs {
                normal: [t.sin(), (t * 1.3).cos(), 0.5 - (i % 5) as f32 * 0.25],
                ..VertexAttribs::default()
            };
            assert!(b.push([0.0, 0.0, 0.0, 1.0], &a));
        }
        let matrix = [[0.9, 0.1, -0.2], [0.05, 1.7, 0.3], [0.2, -0.1, 0.6]];
        for (two_side, separate, normalize, rescale) in [
            (false, false, true, false),
            (true, true, false, true),
            (true, false, false, false),
        ] {
            st.two_side = two_side;
            st.color_control = if separate {
                crate::enums::GL_SEPARATE_SPECULAR_COLOR
            } else {
                crate::enums::GL_SINGLE_COLOR
            };
            let mut l = Lighting::new(&st, NormalXform::new(matrix, normalize, rescale));
            let bits = |v: &Vec<super::LitPair>| -> Vec<u32> {
                v.iter().flatten().flatten().map(|x| x.to_bits()).collect()
            };
            let mut first = None;
            for level in simd::Level::available() {
                l.level = level;
                let (mut front, mut back) = (Vec::new(), Vec::new());
                l.light_batch(&b, &[], &mut front, &mut back);
                assert_eq!(front.len(), b.len());
                assert_eq!(back.len(), if two_side { b.len() } else { 0 });
                let got = (bits(&front), bits(&back));
                match &first {
                    None => {
                        for (i, c) in front.iter().enumerate() {
                            let nrm = l.eye_normal(&b.normal.get(i));
                            let (p, s) = l.shade(&[0.0; 4], &nrm, &[1.0; 4], 0);
                            for (x, y) in c[0].iter().chain(&c[1]).zip(p.iter().chain(&s)) {
                                assert!((x - y).abs() < 1e-5, "vertex {i}: {c:?} vs {p:?} {s:?}");
                            }
                        }
                        first = Some(got);
                    }
                    Some(want) => assert!(*want == got, "level {level:?}"),
                }
            }
        }
    }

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
