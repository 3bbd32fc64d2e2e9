//! The `eval` commands: entry points called by `Context::dispatch`.

use crate::context::Context;
#[allow(unused_imports)]
use crate::types::*;

impl Context {
    pub(crate) fn cmd_map1(&mut self, target: u32, u1: f64, u2: f64, order: i32, points: Vec<f64>) {
        let _ = (target, u1, u2, order, points);
        // TODO(owner: eval)
    }
    pub(crate) fn cmd_map2(
        &mut self,
        target: u32,
        u1: f64,
        u2: f64,
        uorder: i32,
        v1: f64,
        v2: f64,
        vorder: i32,
        points: Vec<f64>,
    ) {
        let _ = (target, u1, u2, uorder, v1, v2, vorder, points);
        // TODO(owner: eval)
    }
    pub(crate) fn cmd_map_grid1(&mut self, n: i32, u1: f64, u2: f64) {
        let _ = (n, u1, u2);
        // TODO(owner: eval)
    }
    pub(crate) fn cmd_map_grid2(&mut self, un: i32, u1: f64, u2: f64, vn: i32, v1: f64, v2: f64) {
        let _ = (un, u1, u2, vn, v1, v2);
        // TODO(owner: eval)
    }
    pub(crate) fn cmd_eval_coord1(&mut self, u: f64) {
        let _ = (u,);
        // TODO(owner: eval)
    }
    pub(crate) fn cmd_eval_coord2(&mut self, u: f64, v: f64) {
        let _ = (u, v);
        // TODO(owner: eval)
    }
    pub(crate) fn cmd_eval_point1(&mut self, i: i32) {
        let _ = (i,);
        // TODO(owner: eval)
    }
    pub(crate) fn cmd_eval_point2(&mut self, i: i32, j: i32) {
        let _ = (i, j);
        // TODO(owner: eval)
    }
    pub(crate) fn cmd_eval_mesh1(&mut self, mode: u32, i1: i32, i2: i32) {
        let _ = (mode, i1, i2);
        // TODO(owner: eval)
    }
    pub(crate) fn cmd_eval_mesh2(&mut self, mode: u32, i1: i32, i2: i32, j1: i32, j2: i32) {
        let _ = (mode, i1, i2, j1, j2);
        // TODO(owner: eval)
    }
    pub(crate) fn cmd_get_map(&mut self, target: u32, query: u32) -> Reply {
        let _ = (target, query);
        // TODO(owner: eval)
        Reply::None
    }
}
