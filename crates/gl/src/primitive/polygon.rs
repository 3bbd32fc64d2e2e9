//! Points, lines and polygons after assembly (spec 3.3-3.5): clipping, flat shading from the
//! provoking vertex (spec 2.14.7), facing from the window-space signed area (3.5.1), culling,
//! polygon mode with edge flags (3.5.4) and polygon offset (3.5.5).

use super::clip::{clip_line, clip_polygon};
use super::setup::Setup;
use super::transform::to_window;
use super::Batch;
use super::{ClipVertex, Pipe, Target};
use crate::enums::*;
use crate::raster::RasterVertex;

/// Twice the signed area of a window-space polygon (spec 3.5.1 eq. 3.6).
pub(crate) fn signed_area2(v: &[RasterVertex]) -> f32 {
    let n = v.len();
    let mut a = 0.0;
    for i in 0..n {
        let (p, q) = (&v[i].win, &v[(i + 1) % n].win);
        a += p[0] * q[1] - q[0] * p[1];
    }
    a
}

/// Front facing for a signed area under glFrontFace.
#[inline]
fn is_front(s: &Setup, area2: f32) -> bool {
    if s.front_ccw {
        area2 > 0.0
    } else {
        area2 < 0.0
    }
}

#[inline]
fn culled(s: &Setup, front: bool) -> bool {
    match s.cull {
        None => false,
        Some(GL_FRONT) => front,
        Some(GL_BACK) => !front,
        Some(_) => true,
    }
}

/// The polygon offset of spec 3.5.5: factor * m + units * r, with m the maximum depth slope
/// max(|dz/dx|, |dz/dy|) of the polygon's plane (Newell's normal in window coordinates).
pub(crate) fn offset_dz(s: &Setup, v: &[RasterVertex]) -> f32 {
    let n = v.len();
    let (mut nx, mut ny, mut nz) = (0.0f32, 0.0f32, 0.0f32);
    for i in 0..n {
        let (p, q) = (&v[i].win, &v[(i + 1) % n].win);
        nx += (p[1] - q[1]) * (p[2] + q[2]);
        ny += (p[2] - q[2]) * (p[0] + q[0]);
        nz += (p[0] - q[0]) * (p[1] + q[1]);
    }
    let m = if nz != 0.0 {
        (nx / nz).abs().max((ny / nz).abs())
    } else {
        0.0
    };
    s.offset.factor * m + s.offset.units * s.depth_r
}

#[inline]
fn flat_from(v: &mut RasterVertex, p: &RasterVertex) {
    v.color = p.color;
    v.secondary = p.secondary;
}

impl Pipe {
    /// Batch vertex `i` as a point (spec 2.12: clipped when outside the clip volume).
    pub(crate) fn point(&mut self, i: usize, t: &mut Target) {
        if self.codes[i] == 0 {
            t.point(&self.rv[i], 0.0);
        }
    }

    /// The segment i-j of batch vertices, j being the provoking vertex; `reset` restarts the
    /// stipple counter.
    pub(crate) fn line(&mut self, s: &Setup, i: usize, j: usize, reset: bool, t: &mut Target) {
        let (ci, cj) = (self.codes[i], self.codes[j]);
        if ci & cj != 0 {
            return;
        }
        let (mut a, mut b) = if ci | cj == 0 {
            (self.rv[i], self.rv[j])
        } else {
            let va = self.clip_vertex(i, true);
            let vb = self.clip_vertex(j, true);
            let Some((mut na, mut nb)) = clip_line(s, &va, &vb, ci | cj) else {
                return;
            };
            na.rv.win = to_window(s, &na.clip);
            nb.rv.win = to_window(s, &nb.clip);
            (na.rv, nb.rv)
        };
        if s.flat {
            let p = self.rv[j];
            flat_from(&mut a, &p);
            flat_from(&mut b, &p);
        }
        let counter = if reset { 0 } else { self.stipple };
        self.stipple = t.line(&a, &b, counter, reset, 0.0);
    }

    fn clip_vertex(&self, i: usize, edge: bool) -> ClipVertex {
        ClipVertex {
            clip: self.clip[i],
            eye: self.eye.get(i).copied().unwrap_or_default(),
            rv: self.rv[i],
            edge,
            back: self.back.get(i).copied().unwrap_or_default(),
        }
    }

    /// Vertex `i` with its back-face colours.
    fn back_rv(&self, i: usize) -> RasterVertex {
        let mut v = self.rv[i];
        if let Some([p, q]) = self.back.get(i) {
            v.color = *p;
            v.secondary = *q;
        }
        v
    }

    /// The triangle a-b-c of batch vertices (provoking vertex `prov`); edge flags from the
    /// batch when `use_edges`, else all edges are boundary.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn triangle(
        &mut self,
        s: &Setup,
        batch: &Batch,
        [a, b, c]: [usize; 3],
        use_edges: bool,
        prov: usize,
        t: &mut Target,
    ) {
        if self.codes[a] | self.codes[b] | self.codes[c] == 0 && s.plain_fill() && !t.is_select() {
            let (va, vb, vc) = (&self.rv[a], &self.rv[b], &self.rv[c]);
            let area2 = (vb.win[0] - va.win[0]) * (vc.win[1] - va.win[1])
                - (vc.win[0] - va.win[0]) * (vb.win[1] - va.win[1]);
            let front = is_front(s, area2);
            if culled(s, front) {
                return;
            }
            let use_back = !front && s.two_sided();
            if s.flat || use_back {
                let (mut fa, mut fb, mut fc) = if use_back {
                    (self.back_rv(a), self.back_rv(b), self.back_rv(c))
                } else {
                    (*va, *vb, *vc)
                };
                if s.flat {
                    let p = if use_back {
                        self.back_rv(prov)
                    } else {
                        self.rv[prov]
                    };
                    flat_from(&mut fa, &p);
                    flat_from(&mut fb, &p);
                    flat_from(&mut fc, &p);
                }
                t.triangle(&fa, &fb, &fc);
            } else {
                t.triangle(va, vb, vc);
            }
            return;
        }
        self.polygon(s, batch, &[a, b, c], use_edges, prov, t);
    }

    /// `triangle` for GL_TRIANGLES when the batch is known to be filled without offset,
    /// smooth shaded, one-sided and not selected (`Pipe::run` checks that once).
    #[inline]
    pub(crate) fn smooth_triangle(
        &mut self,
        s: &Setup,
        batch: &Batch,
        [a, b, c]: [usize; 3],
        t: &mut Target,
    ) {
        if self.codes[a] | self.codes[b] | self.codes[c] != 0 {
            return self.polygon(s, batch, &[a, b, c], true, c, t);
        }
        let (va, vb, vc) = (&self.rv[a], &self.rv[b], &self.rv[c]);
        if s.cull.is_some() {
            let area2 = (vb.win[0] - va.win[0]) * (vc.win[1] - va.win[1])
                - (vc.win[0] - va.win[0]) * (vb.win[1] - va.win[1]);
            if culled(s, is_front(s, area2)) {
                return;
            }
        }
        t.triangle(va, vb, vc);
    }

    /// A quadrilateral q0 q1 q2 q3 of GL_QUADS. Filled, it is drawn as two triangles, as
    /// Mesa's llvmpipe draws it: q0 q1 q3 and q1 q2 q3 with `split_13` (Mesa's draw pipeline,
    /// which every quad of an indexed draw, of a display list, or of a draw with a vertex
    /// outside the clip volume goes through), else the fan q0 q1 q2 and q0 q2 q3 (its direct
    /// path). The two give
    /// different colours inside a smooth-shaded quad (spec 2.6.1 allows either). Unfilled
    /// quads are polygons (their outline or vertices).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn quad(
        &mut self,
        s: &Setup,
        batch: &Batch,
        q: [usize; 4],
        split_13: bool,
        prov: usize,
        t: &mut Target,
    ) {
        let use_edges = true;
        // Feedback and selection see the quad as one polygon of four vertices (spec 5.3).
        let drawn = !matches!(t, Target::Feedback(_) | Target::Select(_));
        if split_13 && drawn && s.poly_mode == [GL_FILL, GL_FILL] {
            self.polygon(s, batch, &[q[0], q[1], q[3]], use_edges, prov, t);
            self.polygon(s, batch, &[q[1], q[2], q[3]], use_edges, prov, t);
        } else {
            self.polygon(s, batch, &q, use_edges, prov, t);
        }
    }

    /// A polygon of batch vertices `idx` (provoking vertex `prov`): clip, project, then
    /// facing, culling, polygon mode and offset.
    pub(crate) fn polygon(
        &mut self,
        s: &Setup,
        batch: &Batch,
        idx: &[usize],
        use_edges: bool,
        prov: usize,
        t: &mut Target,
    ) {
        let (mut or, mut and) = (0u32, !0u32);
        for &i in idx {
            or |= self.codes[i];
            and &= self.codes[i];
        }
        if and != 0 {
            return;
        }
        if or != 0 && idx.len() > 3 && s.poly_mode == [GL_FILL, GL_FILL] {
            // Filled polygons that need clipping are clipped as the triangles of their fan
            // from the first vertex, as Mesa does, so colours inside match its images.
            for k in 1..idx.len() - 1 {
                self.polygon(s, batch, &[idx[0], idx[k], idx[k + 1]], use_edges, prov, t);
            }
            return;
        }
        let mut poly = std::mem::take(&mut self.poly_a);
        poly.clear();
        for &i in idx {
            poly.push(self.clip_vertex(i, !use_edges || batch.edge.get(i)));
        }
        if s.flat {
            let p = self.rv[prov];
            let pb = self.back.get(prov).copied().unwrap_or_default();
            for v in poly.iter_mut() {
                flat_from(&mut v.rv, &p);
                v.back = pb;
            }
        }
        if or != 0 {
            clip_polygon(s, &mut poly, &mut self.poly_b, or);
            for v in poly.iter_mut() {
                v.rv.win = to_window(s, &v.clip);
            }
        }
        self.win.clear();
        self.win_edges.clear();
        self.win_back.clear();
        for v in &poly {
            self.win.push(v.rv);
            self.win_edges.push(v.edge);
            self.win_back.push(v.back);
        }
        self.poly_a = poly;
        if self.win.len() >= 3 {
            self.emit_polygon(s, t);
        }
    }

    /// Facing, culling and polygon mode of the projected polygon in `self.win`.
    fn emit_polygon(&mut self, s: &Setup, t: &mut Target) {
        let front = is_front(s, signed_area2(&self.win));
        if culled(s, front) {
            return;
        }
        if !front && s.two_sided() {
            for (v, [p, q]) in self.win.iter_mut().zip(&self.win_back) {
                v.color = *p;
                v.secondary = *q;
            }
        }
        if t.is_select() {
            // Selection sees the polygon itself, whatever the polygon mode (spec 5.2).
            t.fill(&self.win, 0.0);
            return;
        }
        let n = self.win.len();
        match s.poly_mode[if front { 0 } else { 1 }] {
            GL_POINT => {
                let dz = if s.offset.point {
                    offset_dz(s, &self.win)
                } else {
                    0.0
                };
                for k in 0..n {
                    if self.win_edges[k] {
                        t.point(&self.win[k], dz);
                    }
                }
            }
            GL_LINE => {
                let dz = if s.offset.line {
                    offset_dz(s, &self.win)
                } else {
                    0.0
                };
                // The stipple counter restarts at the first drawn edge (spec 3.5.4).
                let mut counter = 0;
                let mut first = true;
                for k in 0..n {
                    if self.win_edges[k] {
                        counter = t.line(&self.win[k], &self.win[(k + 1) % n], counter, first, dz);
                        first = false;
                    }
                }
            }
            _ => {
                let dz = if s.offset.fill {
                    offset_dz(s, &self.win)
                } else {
                    0.0
                };
                t.fill(&self.win, dz);
            }
        }
    }
}
