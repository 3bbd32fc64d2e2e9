//! Where assembled primitives go: the renderer (GL_RENDER), the feedback array
//! (GL_FEEDBACK) or the selection hit recorder (GL_SELECT), see spec 5.2, 5.3.
//! Polygon offset (`dz`) is only applied when rendering: feedback and selection report the
//! z values without it.

use std::sync::Arc;

use super::feedback::Feedback;
use super::select::Select;
use crate::enums::*;
use crate::raster::{RasterVertex, Renderer};
use crate::render_state::RenderState;

/// What reached the renderer, recorded by tests.
#[cfg(test)]
#[derive(Clone, Debug, Default)]
pub(crate) struct Probe {
    pub points: Vec<RasterVertex>,
    /// (v0, v1, stipple counter in).
    pub lines: Vec<(RasterVertex, RasterVertex, u32)>,
    pub triangles: Vec<[RasterVertex; 3]>,
}

pub(crate) enum Target<'a> {
    Render {
        r: &'a mut Renderer,
        st: &'a Arc<RenderState>,
    },
    Feedback(&'a mut Feedback),
    Select(&'a mut Select),
    #[cfg(test)]
    Probe(&'a mut Probe),
}

#[inline]
fn offset(v: &RasterVertex, dz: f32) -> RasterVertex {
    let mut o = *v;
    o.win[2] = (o.win[2] + dz).clamp(0.0, 1.0);
    o
}

impl Target<'_> {
    pub fn is_select(&self) -> bool {
        matches!(self, Target::Select(_))
    }

    /// A point (after clipping), window z raised by `dz`.
    pub fn point(&mut self, v: &RasterVertex, dz: f32) {
        match self {
            Target::Render { r, st } => {
                if dz != 0.0 {
                    r.point(st, &offset(v, dz))
                } else {
                    r.point(st, v)
                }
            }
            Target::Feedback(f) => {
                f.token(GL_POINT_TOKEN);
                f.vertex(v);
            }
            Target::Select(s) => s.hit_z(v.win[2]),
            #[cfg(test)]
            Target::Probe(p) => p.points.push(offset(v, dz)),
        }
    }

    /// A line segment starting with stipple counter `counter` (`reset`: the counter was just
    /// reset, reported as GL_LINE_RESET_TOKEN). Returns the counter after the segment.
    pub fn line(
        &mut self,
        a: &RasterVertex,
        b: &RasterVertex,
        counter: u32,
        reset: bool,
        dz: f32,
    ) -> u32 {
        match self {
            Target::Render { r, st } => {
                if dz != 0.0 {
                    r.line(st, &offset(a, dz), &offset(b, dz), counter)
                } else {
                    r.line(st, a, b, counter)
                }
            }
            Target::Feedback(f) => {
                f.token(if reset {
                    GL_LINE_RESET_TOKEN
                } else {
                    GL_LINE_TOKEN
                });
                f.vertex(a);
                f.vertex(b);
                counter
            }
            Target::Select(s) => {
                s.hit_z(a.win[2]);
                s.hit_z(b.win[2]);
                counter
            }
            #[cfg(test)]
            Target::Probe(p) => {
                p.lines.push((offset(a, dz), offset(b, dz), counter));
                let d = (b.win[0] - a.win[0]).abs().max((b.win[1] - a.win[1]).abs());
                counter + d.round() as u32
            }
        }
    }

    /// A filled triangle without offset (the fast path).
    pub fn triangle(&mut self, a: &RasterVertex, b: &RasterVertex, c: &RasterVertex) {
        match self {
            Target::Render { r, st } => r.triangle(st, a, b, c),
            _ => self.fill(&[*a, *b, *c], 0.0),
        }
    }

    /// A filled convex polygon (after clipping, culling and polygon mode); rendered as a fan.
    pub fn fill(&mut self, verts: &[RasterVertex], dz: f32) {
        match self {
            Target::Render { r, st } => {
                let v0 = offset(&verts[0], dz);
                for w in verts[1..].windows(2) {
                    r.triangle(st, &v0, &offset(&w[0], dz), &offset(&w[1], dz));
                }
            }
            Target::Feedback(f) => {
                f.token(GL_POLYGON_TOKEN);
                f.value(verts.len() as f32);
                for v in verts {
                    f.vertex(v);
                }
            }
            Target::Select(s) => {
                for v in verts {
                    s.hit_z(v.win[2]);
                }
            }
            #[cfg(test)]
            Target::Probe(p) => {
                let v0 = offset(&verts[0], dz);
                for w in verts[1..].windows(2) {
                    p.triangles.push([v0, offset(&w[0], dz), offset(&w[1], dz)]);
                }
            }
        }
    }
}
