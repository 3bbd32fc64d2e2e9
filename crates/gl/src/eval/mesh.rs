//! glEvalPoint1/2 and glEvalMesh1/2 (spec 5.1): evaluation on the grid that glMapGrid
//! defined. Each command is exactly the EvalCoord sequence the spec gives: grid value
//! `i Δu + u1` with `Δu = (u2 - u1) / n`, except that `i = n` gives u2 itself (the spec's
//! requirement that both ends are exact); EvalMesh1 is one Begin(POINTS or LINE_STRIP)/End,
//! EvalMesh2 FILL one QUAD_STRIP per grid row (row i pairs the points of v_i and v_{i+1}),
//! LINE the LINE_STRIPs of every row and then of every column, POINT one POINTS pair over
//! rows and columns. The mode's error comes first; then, as for every evaluation command,
//! nothing happens when no vertex map of the dimension is enabled.

use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::state::eval::EvalState;

/// The domain value of grid position `i` of a grid of `n` partitions of [a, b].
pub(crate) fn grid_value(i: i32, n: i32, a: f64, b: f64) -> f64 {
    if i == n {
        b
    } else {
        f64::from(i) * ((b - a) / f64::from(n)) + a
    }
}

fn grid1(st: &EvalState, i: i32) -> f64 {
    let [u1, u2] = st.grid1_domain;
    grid_value(i, st.grid1_segments, u1, u2)
}

fn grid2(st: &EvalState, i: i32, j: i32) -> (f64, f64) {
    let [u1, u2, v1, v2] = st.grid2_domain;
    let [nu, nv] = st.grid2_segments;
    (grid_value(i, nu, u1, u2), grid_value(j, nv, v1, v2))
}

/// True when MAP*_VERTEX_3 or MAP*_VERTEX_4 is enabled (indices 7, 8 of the target lists).
fn has_vertex_map(enabled: &[bool; 9]) -> bool {
    enabled[7] || enabled[8]
}

impl Context {
    /// glEvalPoint1: glEvalCoord1 of grid position `i`.
    pub(crate) fn cmd_eval_point1(&mut self, i: i32) {
        let u = grid1(&self.state.eval, i);
        self.cmd_eval_coord1(u);
    }

    /// glEvalPoint2: glEvalCoord2 of grid position (`i`, `j`).
    pub(crate) fn cmd_eval_point2(&mut self, i: i32, j: i32) {
        let (u, v) = grid2(&self.state.eval, i, j);
        self.cmd_eval_coord2(u, v);
    }

    /// glEvalMesh1: GL_POINT or GL_LINE over grid positions `i1..=i2`.
    pub(crate) fn cmd_eval_mesh1(&mut self, mode: u32, i1: i32, i2: i32) {
        let prim = match mode {
            GL_POINT => GL_POINTS,
            GL_LINE => GL_LINE_STRIP,
            _ => return self.set_error(GlError::InvalidEnum),
        };
        if !has_vertex_map(&self.state.eval.map1_enabled) {
            return;
        }
        self.cmd_begin(prim);
        for i in i1..=i2 {
            self.cmd_eval_point1(i);
        }
        self.cmd_end();
    }

    /// glEvalMesh2: GL_POINT, GL_LINE or GL_FILL over grid positions `i1..=i2` (u) by
    /// `j1..=j2` (v).
    pub(crate) fn cmd_eval_mesh2(&mut self, mode: u32, i1: i32, i2: i32, j1: i32, j2: i32) {
        if !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
            return self.set_error(GlError::InvalidEnum);
        }
        if !has_vertex_map(&self.state.eval.map2_enabled) {
            return;
        }
        match mode {
            GL_FILL => {
                for j in j1..j2 {
                    self.cmd_begin(GL_QUAD_STRIP);
                    for i in i1..=i2 {
                        self.cmd_eval_point2(i, j);
                        self.cmd_eval_point2(i, j + 1);
                    }
                    self.cmd_end();
                }
            }
            GL_LINE => {
                for j in j1..=j2 {
                    self.cmd_begin(GL_LINE_STRIP);
                    for i in i1..=i2 {
                        self.cmd_eval_point2(i, j);
                    }
                    self.cmd_end();
                }
                for i in i1..=i2 {
                    self.cmd_begin(GL_LINE_STRIP);
                    for j in j1..=j2 {
                        self.cmd_eval_point2(i, j);
                    }
                    self.cmd_end();
                }
            }
            _ => {
                self.cmd_begin(GL_POINTS);
                for j in j1..=j2 {
                    for i in i1..=i2 {
                        self.cmd_eval_point2(i, j);
                    }
                }
                self.cmd_end();
            }
        }
    }
}
