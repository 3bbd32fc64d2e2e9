//! Primitive assembly for the ten Begin modes (spec 2.6.1): which batch vertices form each
//! point, segment, triangle or polygon, and which one is the provoking vertex (table 2.12:
//! the last vertex of each primitive, the first for POLYGON).

use super::setup::Setup;
use super::{Pipe, Target};
use crate::enums::*;
use crate::vertex::Batch;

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
}

impl Pipe {
    /// Transforms and draws the batch `b` of mode `mode`. `last` is set at glEnd (closes line
    /// loops); otherwise the caller keeps the vertices later primitives still need.
    pub(crate) fn run(
        &mut self,
        s: &Setup,
        b: &Batch,
        mode: u32,
        carry: &mut Carry,
        last: bool,
        t: &mut Target,
    ) {
        let n = b.obj.len();
        self.transform(s, b);
        match mode {
            GL_POINTS => {
                for i in 0..n {
                    self.point(i, t);
                }
            }
            GL_LINES => {
                for k in 0..n / 2 {
                    self.line(s, 2 * k, 2 * k + 1, true, t);
                }
            }
            GL_LINE_STRIP | GL_LINE_LOOP => {
                let start = usize::from(mode == GL_LINE_LOOP && carry.loop_carried);
                for i in start..n.saturating_sub(1) {
                    let reset = std::mem::take(&mut carry.reset);
                    self.line(s, i, i + 1, reset, t);
                }
                if mode == GL_LINE_LOOP && last && n >= 2 {
                    let reset = std::mem::take(&mut carry.reset);
                    self.line(s, n - 1, 0, reset, t);
                }
            }
            GL_TRIANGLES => {
                for k in 0..n / 3 {
                    let i = 3 * k;
                    self.triangle(s, b, [i, i + 1, i + 2], true, i + 2, t);
                }
            }
            GL_TRIANGLE_STRIP => {
                for j in 0..n.saturating_sub(2) {
                    let tri = if (j % 2 == 1) != carry.odd {
                        [j + 1, j, j + 2]
                    } else {
                        [j, j + 1, j + 2]
                    };
                    self.triangle(s, b, tri, false, j + 2, t);
                }
            }
            GL_TRIANGLE_FAN => {
                for j in 1..n.saturating_sub(1) {
                    self.triangle(s, b, [0, j, j + 1], false, j + 1, t);
                }
            }
            GL_QUADS => {
                for k in 0..n / 4 {
                    let i = 4 * k;
                    self.polygon(s, b, &[i, i + 1, i + 2, i + 3], true, i + 3, t);
                }
            }
            GL_QUAD_STRIP => {
                for k in 0..n.saturating_sub(2) / 2 {
                    let i = 2 * k;
                    self.polygon(s, b, &[i, i + 1, i + 3, i + 2], false, i + 3, t);
                }
            }
            GL_POLYGON if n >= 3 => {
                let mut idx = std::mem::take(&mut self.idx);
                idx.clear();
                idx.extend(0..n);
                self.polygon(s, b, &idx, true, 0, t);
                self.idx = idx;
            }
            _ => {}
        }
    }
}
