//! Transformation state (spec 2.11, 2.12; table 6.9): the matrix stacks, the matrix mode,
//! user clip planes, GL_NORMALIZE and GL_RESCALE_NORMAL. Also `Mat4`, the column-major 4x4
//! matrix helper that the vertex stage reuses.
//!
//! The matrix stacks are not part of any attribute group (glPushAttrib(GL_TRANSFORM_BIT)
//! saves only `TransformState`), so they live in their own struct, `Matrices`.

use crate::limits::{
    MAX_CLIP_PLANES, MAX_MODELVIEW_STACK_DEPTH, MAX_PROJECTION_STACK_DEPTH,
    MAX_TEXTURE_STACK_DEPTH, MAX_TEXTURE_UNITS,
};

/// m (column-major) times the column vector v, element r summed as
/// m_r0 v_0 + m_r1 v_1 + m_r2 v_2 + m_r3 v_3: the one matrix product of the library (vertex
/// transformation, `Mat4::transform` and, column by column, `Mat4::mul`).
#[inline(always)]
pub(crate) fn mat_mul(m: &[f32; 16], v: &[f32; 4]) -> [f32; 4] {
    [
        m[0] * v[0] + m[4] * v[1] + m[8] * v[2] + m[12] * v[3],
        m[1] * v[0] + m[5] * v[1] + m[9] * v[2] + m[13] * v[3],
        m[2] * v[0] + m[6] * v[1] + m[10] * v[2] + m[14] * v[3],
        m[3] * v[0] + m[7] * v[1] + m[11] * v[2] + m[15] * v[3],
    ]
}

/// The cofactor of element (row `r`, column `c`) of the column-major 4x4 matrix `m`: the
/// determinant of the 3x3 minor without that row and column, expanded along the minor's first
/// row, times (-1)^(r + c), as six signed products summed from the first (the order of the
/// classic unrolled cofactor inverse, so its bits too: negating a factor, a product or a
/// subtrahend is exact).
fn cofactor(m: &[f64; 16], r: usize, c: usize) -> f64 {
    let others = |x: usize| {
        let mut o = [0; 3];
        for (k, v) in o.iter_mut().enumerate() {
            *v = k + (k >= x) as usize;
        }
        o
    };
    let ([r1, r2, r3], [ca, cb, cc]) = (others(r), others(c));
    let at = |row: usize, col: usize| m[col * 4 + row];
    let mut terms = [0f64; 6];
    let firsts = [(ca, cb, cc), (cb, ca, cc), (cc, ca, cb)];
    for (k, (f, p, q)) in firsts.into_iter().enumerate() {
        let sign = if (r + c + k).is_multiple_of(2) {
            1.0
        } else {
            -1.0
        };
        terms[2 * k] = sign * at(r1, f) * at(r2, p) * at(r3, q);
        terms[2 * k + 1] = -sign * at(r1, f) * at(r3, p) * at(r2, q);
    }
    terms[1..].iter().fold(terms[0], |s, t| s + t)
}

/// A 4x4 matrix stored column-major, as glLoadMatrix takes it: element (row r, column c) is
/// `self.0[c * 4 + r]` (spec 2.11.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mat4(pub [f32; 16]);

impl Default for Mat4 {
    fn default() -> Self {
        Mat4::IDENTITY
    }
}

impl Mat4 {
    pub const IDENTITY: Mat4 = Mat4([
        1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ]);

    /// Element at row `r`, column `c`.
    pub fn at(&self, r: usize, c: usize) -> f32 {
        self.0[c * 4 + r]
    }

    /// The matrix product `self * rhs` (what glMultMatrix computes: C = C * M): each column
    /// is `self` times that column of `rhs` (`mat_mul`), so every element is
    /// a_r0 b_0c + a_r1 b_1c + a_r2 b_2c + a_r3 b_3c in that order, as Mesa's `matmul4` sums
    /// it; the modelview-projection product that vertices are transformed by is this one.
    pub fn mul(&self, rhs: &Mat4) -> Mat4 {
        let mut out = [0.0f32; 16];
        for (o, col) in out.chunks_exact_mut(4).zip(rhs.0.chunks_exact(4)) {
            let Ok(col) = <&[f32; 4]>::try_from(col) else {
                unreachable!("chunks of 4");
            };
            o.copy_from_slice(&mat_mul(&self.0, col));
        }
        Mat4(out)
    }

    pub fn transpose(&self) -> Mat4 {
        let mut out = [0.0f32; 16];
        for c in 0..4 {
            for r in 0..4 {
                out[r * 4 + c] = self.0[c * 4 + r];
            }
        }
        Mat4(out)
    }

    /// `self * v` for a column vector v.
    pub fn transform(&self, v: [f32; 4]) -> [f32; 4] {
        mat_mul(&self.0, &v)
    }

    /// `v * self` for a row vector v (how planes are transformed: spec 2.11.1 / 2.12, the
    /// plane (p1 p2 p3 p4) becomes (p1 p2 p3 p4) M^-1).
    pub fn transform_row(&self, v: [f64; 4]) -> [f64; 4] {
        let m = &self.0;
        let mut out = [0.0f64; 4];
        for (c, o) in out.iter_mut().enumerate() {
            *o = (0..4).map(|r| v[r] * m[c * 4 + r] as f64).sum();
        }
        out
    }

    /// The inverse (computed in f64 by cofactors: the adjugate over the determinant), or
    /// None if the matrix is singular.
    pub fn inverse(&self) -> Option<Mat4> {
        let m: [f64; 16] = self.0.map(|x| x as f64);
        // Element (row r, column c) of the adjugate is the cofactor of element (c, r).
        let inv: [f64; 16] = std::array::from_fn(|k| cofactor(&m, k / 4, k % 4));
        let det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let r = 1.0 / det;
        Some(Mat4(inv.map(|x| (x * r) as f32)))
    }

    /// The inverse, or the identity when singular (what plane transforms fall back to).
    pub fn inverse_or_identity(&self) -> Mat4 {
        self.inverse().unwrap_or(Mat4::IDENTITY)
    }

    /// Upper-left 3x3 inverse transpose, row-major rows, for transforming normals (spec 2.11.3).
    pub fn normal_matrix(&self) -> [[f32; 3]; 3] {
        let inv = self.inverse_or_identity();
        // (M^-1)^T: row r of the result is column r of M^-1.
        let mut out = [[0.0f32; 3]; 3];
        for (r, row) in out.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v = inv.at(c, r);
            }
        }
        out
    }

    pub fn translate(x: f32, y: f32, z: f32) -> Mat4 {
        let mut m = Mat4::IDENTITY;
        m.0[12] = x;
        m.0[13] = y;
        m.0[14] = z;
        m
    }

    pub fn scale(x: f32, y: f32, z: f32) -> Mat4 {
        let mut m = Mat4::IDENTITY;
        m.0[0] = x;
        m.0[5] = y;
        m.0[10] = z;
        m
    }

    /// glRotate's matrix (spec 2.11.2): `angle` degrees about (x, y, z), which is normalised.
    /// A zero axis gives the identity.
    pub fn rotate(angle: f32, x: f32, y: f32, z: f32) -> Mat4 {
        let (x, y, z) = (x as f64, y as f64, z as f64);
        let len = (x * x + y * y + z * z).sqrt();
        if len == 0.0 || !len.is_finite() {
            return Mat4::IDENTITY;
        }
        let (x, y, z) = (x / len, y / len, z / len);
        let a = (angle as f64).to_radians();
        let (s, c) = a.sin_cos();
        let t = 1.0 - c;
        let m = [
            x * x * t + c,
            y * x * t + z * s,
            z * x * t - y * s,
            0.0,
            x * y * t - z * s,
            y * y * t + c,
            z * y * t + x * s,
            0.0,
            x * z * t + y * s,
            y * z * t - x * s,
            z * z * t + c,
            0.0,
            0.0,
            0.0,
            0.0,
            1.0,
        ];
        Mat4(m.map(|v| v as f32))
    }

    /// glFrustum's matrix (spec 2.11.2). Arguments must already be validated.
    pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Mat4 {
        let m = [
            2.0 * n / (r - l),
            0.0,
            0.0,
            0.0,
            0.0,
            2.0 * n / (t - b),
            0.0,
            0.0,
            (r + l) / (r - l),
            (t + b) / (t - b),
            -(f + n) / (f - n),
            -1.0,
            0.0,
            0.0,
            -2.0 * f * n / (f - n),
            0.0,
        ];
        Mat4(m.map(|v| v as f32))
    }

    /// glOrtho's matrix (spec 2.11.2). Arguments must already be validated.
    pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Mat4 {
        let m = [
            2.0 / (r - l),
            0.0,
            0.0,
            0.0,
            0.0,
            2.0 / (t - b),
            0.0,
            0.0,
            0.0,
            0.0,
            -2.0 / (f - n),
            0.0,
            -(r + l) / (r - l),
            -(t + b) / (t - b),
            -(f + n) / (f - n),
            1.0,
        ];
        Mat4(m.map(|v| v as f32))
    }
}

/// A matrix stack (spec 2.11.2): never empty; the last element is the current matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct MatrixStack {
    stack: Vec<Mat4>,
    max_depth: usize,
}

impl MatrixStack {
    pub fn new(max_depth: usize) -> Self {
        MatrixStack {
            stack: vec![Mat4::IDENTITY],
            max_depth,
        }
    }
    /// The current (top) matrix.
    pub fn top(&self) -> &Mat4 {
        // The stack always holds at least one matrix (push/pop keep that invariant).
        &self.stack[self.stack.len() - 1]
    }
    pub fn top_mut(&mut self) -> &mut Mat4 {
        let n = self.stack.len() - 1;
        &mut self.stack[n]
    }
    /// Number of matrices on the stack (GL_*_STACK_DEPTH), initially 1.
    pub fn depth(&self) -> usize {
        self.stack.len()
    }
    pub fn max_depth(&self) -> usize {
        self.max_depth
    }
    /// glPushMatrix; false (GL_STACK_OVERFLOW) when full.
    pub fn push(&mut self) -> bool {
        if self.stack.len() >= self.max_depth {
            return false;
        }
        let top = *self.top();
        self.stack.push(top);
        true
    }
    /// glPopMatrix; false (GL_STACK_UNDERFLOW) when only one matrix is left.
    pub fn pop(&mut self) -> bool {
        if self.stack.len() <= 1 {
            return false;
        }
        self.stack.pop();
        true
    }
}

/// All matrix stacks (table 6.9). Not part of any attribute group.
#[derive(Clone, Debug, PartialEq)]
pub struct Matrices {
    pub modelview: MatrixStack,
    pub projection: MatrixStack,
    /// One texture matrix stack per texture unit.
    pub texture: [MatrixStack; MAX_TEXTURE_UNITS],
}

impl Default for Matrices {
    fn default() -> Self {
        Matrices {
            modelview: MatrixStack::new(MAX_MODELVIEW_STACK_DEPTH),
            projection: MatrixStack::new(MAX_PROJECTION_STACK_DEPTH),
            texture: std::array::from_fn(|_| MatrixStack::new(MAX_TEXTURE_STACK_DEPTH)),
        }
    }
}

/// The transform attribute group (GL_TRANSFORM_BIT, table 6.9).
#[derive(Clone, Debug, PartialEq)]
pub struct TransformState {
    /// GL_MATRIX_MODE: GL_MODELVIEW initially.
    pub matrix_mode: u32,
    /// GL_CLIP_PLANEi coefficients in eye coordinates (transformed at glClipPlane), 0,0,0,0.
    pub clip_planes: [[f64; 4]; MAX_CLIP_PLANES],
    /// GL_CLIP_PLANEi enables, all false.
    pub clip_enabled: [bool; MAX_CLIP_PLANES],
    /// GL_NORMALIZE, false.
    pub normalize: bool,
    /// GL_RESCALE_NORMAL, false.
    pub rescale_normal: bool,
}

impl Default for TransformState {
    fn default() -> Self {
        TransformState {
            matrix_mode: crate::enums::GL_MODELVIEW,
            clip_planes: [[0.0; 4]; MAX_CLIP_PLANES],
            clip_enabled: [false; MAX_CLIP_PLANES],
            normalize: false,
            rescale_normal: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &Mat4, b: &Mat4) -> bool {
        a.0.iter()
            .zip(b.0.iter())
            .all(|(x, y)| (x - y).abs() < 1e-5)
    }

    #[test]
    fn inverse_times_matrix_is_identity() {
        let m = Mat4::translate(1.0, -2.0, 3.0)
            .mul(&Mat4::rotate(30.0, 1.0, 2.0, 3.0))
            .mul(&Mat4::scale(2.0, 0.5, 4.0));
        let inv = m.inverse().expect("invertible");
        assert!(close(&m.mul(&inv), &Mat4::IDENTITY));
        assert!(Mat4([0.0; 16]).inverse().is_none());
    }

    /// Each element is the four products summed in order, with no +0.0 to start from: all
    /// products -0.0 give -0.0 (the modelview-projection product has always been this sum).
    #[test]
    fn product_sums_the_four_products_in_order() {
        let a = Mat4::scale(-1.0, 1.0, 1.0);
        let mut b = Mat4::IDENTITY;
        b.0[0] = -1.0;
        b.0[1] = -0.0;
        b.0[2] = -0.0;
        b.0[3] = -0.0;
        // Row 1, column 0: 0 * -1 + 1 * -0 + 0 * -0 + 0 * -0.
        let p = a.mul(&b);
        assert!(p.at(1, 0) == 0.0 && p.at(1, 0).is_sign_negative());
        // Row 0, column 1: -1 * 0 + 0 * 1 + 0 * 0 + 0 * 0 = -0 + 0 = +0.
        assert!(p.at(0, 1) == 0.0 && p.at(0, 1).is_sign_positive());
        let m = Mat4::rotate(30.0, 1.0, 2.0, 3.0);
        let v = [0.5, -2.0, 3.0, 1.0];
        let col = m.mul(&Mat4(
            [v, [0.0; 4], [0.0; 4], [0.0; 4]]
                .concat()
                .try_into()
                .unwrap(),
        ));
        assert_eq!(col.0[..4], m.transform(v));
    }

    #[test]
    fn transform_and_transpose() {
        let m = Mat4::translate(1.0, 2.0, 3.0);
        assert_eq!(m.transform([1.0, 1.0, 1.0, 1.0]), [2.0, 3.0, 4.0, 1.0]);
        assert_eq!(m.transpose().0[3], 1.0);
        assert_eq!(m.at(0, 3), 1.0);
        let r = Mat4::rotate(90.0, 0.0, 0.0, 1.0).transform([1.0, 0.0, 0.0, 1.0]);
        assert!((r[0]).abs() < 1e-6 && (r[1] - 1.0).abs() < 1e-6);
    }

    #[test]
    fn stack_limits() {
        let mut s = MatrixStack::new(2);
        assert!(s.push());
        assert!(!s.push());
        assert_eq!(s.depth(), 2);
        assert!(s.pop());
        assert!(!s.pop());
    }
}
