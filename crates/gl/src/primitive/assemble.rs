//! Primitive assembly for the ten Begin modes (spec 2.6.1): which batch vertices form each
//! point, segment, triangle or polygon, and which one is the provoking vertex (table 2.12:
//! the last vertex of each primitive, the first for POLYGON).

use super::setup::Setup;
use super::Batch;
use super::{Pipe, Target};
use crate::enums::*;

/// Assembly state carried across partial flushes of one Begin/End pair.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Carry {
    /// Triangle strips: the next triangle has odd index (its first two vertices swap).
    pub odd: bool,
    /// Line loops: vertex 0 is the loop's first vertex kept from an earlier flush and vertex
    /// 1 the last one drawn, so no segment joins them.
    pub loop_carried: bool,
    /// Line strips/loops: the stipple counter restarts at the next segment (spec 3.4.2).
    pub reset: bool,
    /// Quads: split along q1-q3 however the draw is clipped (display-list replays: Mesa
    /// draws compiled quads as indexed triangles; see `Pipe::quad`).
    pub split_13: bool,
}

impl Pipe {
    /// Transforms and draws the batch `b` of mode `mode`. `last` is set at glEnd (closes line
    /// loops); otherwise the caller keeps the vertices later primitives still need. With
    /// `idx`, the primitives' vertices are `b`'s vertices at those indices (DrawElements),
    /// each transformed once however often it is used.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn run(
        &mut self,
        s: &Setup,
        b: &Batch,
        idx: Option<&[u32]>,
        mode: u32,
        carry: &mut Carry,
        last: bool,
        t: &mut Target,
    ) {
        self.transform(s, b);
        let n = idx.map_or(b.obj.len(), <[u32]>::len);
        let at = |k: usize| idx.map_or(k, |ix| ix[k] as usize);
        match mode {
            GL_POINTS => {
                for i in 0..n {
                    self.point(at(i), t);
                }
            }
            GL_LINES => {
                for k in 0..n / 2 {
                    self.line(s, at(2 * k), at(2 * k + 1), true, t);
                }
            }
            GL_LINE_STRIP | GL_LINE_LOOP => {
                let start = usize::from(mode == GL_LINE_LOOP && carry.loop_carried);
                for i in start..n.saturating_sub(1) {
                    let reset = std::mem::take(&mut carry.reset);
                    self.line(s, at(i), at(i + 1), reset, t);
                }
                if mode == GL_LINE_LOOP && last && n >= 2 {
                    let reset = std::mem::take(&mut carry.reset);
                    self.line(s, at(n - 1), at(0), reset, t);
                }
            }
            GL_TRIANGLES if s.plain_fill() && !s.flat && !s.two_sided() && !t.is_select() => {
                // The common case decided once for the batch: filled, smooth, one-sided.
                for k in 0..n / 3 {
                    let i = 3 * k;
                    self.smooth_triangle(s, b, [at(i), at(i + 1), at(i + 2)], t);
                }
            }
            GL_TRIANGLES => {
                for k in 0..n / 3 {
                    let i = 3 * k;
                    let tri = [at(i), at(i + 1), at(i + 2)];
                    self.triangle(s, b, tri, true, tri[2], t);
                }
            }
            GL_TRIANGLE_STRIP => {
                for j in 0..n.saturating_sub(2) {
                    let tri = if (j % 2 == 1) != carry.odd {
                        [at(j + 1), at(j), at(j + 2)]
                    } else {
                        [at(j), at(j + 1), at(j + 2)]
                    };
                    self.triangle(s, b, tri, false, tri[2], t);
                }
            }
            GL_TRIANGLE_FAN => {
                for j in 1..n.saturating_sub(1) {
                    let tri = [at(0), at(j), at(j + 1)];
                    self.triangle(s, b, tri, false, tri[2], t);
                }
            }
            GL_QUADS => {
                // Mesa splits every filled quad of a draw along q1 q3 when the draw is
                // indexed (display lists too) or any of its vertices needs clipping, else
                // along q0 q2 (see `Pipe::quad`); the split decides the colours inside (spec 2.6.1 leaves it
                // open), so softgl follows it to give Mesa's images.
                let split_13 =
                    carry.split_13 || idx.is_some() || self.codes.iter().take(n).any(|&c| c != 0);
                for k in 0..n / 4 {
                    let i = 4 * k;
                    let q = [at(i), at(i + 1), at(i + 2), at(i + 3)];
                    self.quad(s, b, q, split_13, q[3], t);
                }
            }
            GL_QUAD_STRIP => {
                for k in 0..n.saturating_sub(2) / 2 {
                    let i = 2 * k;
                    let q = [at(i), at(i + 1), at(i + 3), at(i + 2)];
                    self.polygon(s, b, &q, false, q[2], t);
                }
            }
            GL_POLYGON if n >= 3 => {
                let mut poly = std::mem::take(&mut self.idx);
                poly.clear();
                poly.extend((0..n).map(at));
                let first = poly[0];
                self.polygon(s, b, &poly, true, first, t);
                self.idx = poly;
            }
            _ => {}
        }
    }
}
