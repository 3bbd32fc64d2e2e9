//! The map commands (spec 5.1): map and grid definition with their errors, and glGetMap
//! (spec 6.1.3). The maps live in `State::eval_maps`, enables and grids in `State::eval`.
//!
//! Contract with the C ABI: glMap1/glMap2 send the control points compacted (no stride); for
//! Map2, control point R_ij (i along u, j along v) starts at `(j * uorder + i) * k` (what
//! `crates/capi` packs). The server stores Map2 points u-major, R_ij at `(i * vorder + j) * k`,
//! which is the order Mesa's glGetMap(GL_COEFF) returns. A stride smaller than the number of
//! values in a control point is the C ABI's GL_INVALID_VALUE; `points` of the wrong length are
//! GL_INVALID_VALUE here. glGetMap replies `Reply::Doubles`.

use crate::context::Context;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::limits::MAX_EVAL_ORDER;
use crate::state::eval::{MAP1_TARGETS, MAP2_TARGETS, MAP_COMPONENTS};
use crate::types::*;

fn check_order(order: i32) -> GlResult {
    if (1..=MAX_EVAL_ORDER).contains(&order) {
        Ok(())
    } else {
        Err(GlError::InvalidValue)
    }
}

impl Context {
    /// Map definitions address texture unit 0 only (spec 5.1).
    fn check_map_unit(&self) -> GlResult {
        if self.state.texture.active != 0 {
            return Err(GlError::InvalidOperation);
        }
        Ok(())
    }

    pub(crate) fn cmd_map1(
        &mut self,
        target: u32,
        u1: f64,
        u2: f64,
        order: i32,
        points: Shared<f64>,
    ) {
        self.run(|c| {
            let i = MAP1_TARGETS
                .iter()
                .position(|&t| t == target)
                .ok_or(GlError::InvalidEnum)?;
            if u1 == u2 {
                return Err(GlError::InvalidValue);
            }
            check_order(order)?;
            if points.len() != order as usize * MAP_COMPONENTS[i] {
                return Err(GlError::InvalidValue);
            }
            c.check_map_unit()?;
            let m = &mut c.state.eval_maps.map1[i];
            m.order = order;
            m.domain = [u1, u2];
            m.points = points.to_vec();
            Ok(())
        })
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn cmd_map2(
        &mut self,
        target: u32,
        u1: f64,
        u2: f64,
        uorder: i32,
        v1: f64,
        v2: f64,
        vorder: i32,
        points: Shared<f64>,
    ) {
        self.run(|c| {
            let i = MAP2_TARGETS
                .iter()
                .position(|&t| t == target)
                .ok_or(GlError::InvalidEnum)?;
            if u1 == u2 || v1 == v2 {
                return Err(GlError::InvalidValue);
            }
            check_order(uorder)?;
            check_order(vorder)?;
            if points.len() != (uorder * vorder) as usize * MAP_COMPONENTS[i] {
                return Err(GlError::InvalidValue);
            }
            c.check_map_unit()?;
            let (k, uo, vo) = (MAP_COMPONENTS[i], uorder as usize, vorder as usize);
            let mut stored = Vec::with_capacity(points.len());
            for iu in 0..uo {
                for jv in 0..vo {
                    let at = (jv * uo + iu) * k;
                    stored.extend_from_slice(&points[at..at + k]);
                }
            }
            let m = &mut c.state.eval_maps.map2[i];
            m.order = [uorder, vorder];
            m.domain = [u1, u2, v1, v2];
            m.points = stored;
            Ok(())
        })
    }

    pub(crate) fn cmd_map_grid1(&mut self, n: i32, u1: f64, u2: f64) {
        if n <= 0 {
            return self.set_error(GlError::InvalidValue);
        }
        self.state.eval.grid1_segments = n;
        self.state.eval.grid1_domain = [u1, u2];
    }

    pub(crate) fn cmd_map_grid2(&mut self, un: i32, u1: f64, u2: f64, vn: i32, v1: f64, v2: f64) {
        if un <= 0 || vn <= 0 {
            return self.set_error(GlError::InvalidValue);
        }
        self.state.eval.grid2_segments = [un, vn];
        self.state.eval.grid2_domain = [u1, u2, v1, v2];
    }

    /// Spec 6.1.3: GL_ORDER, GL_COEFF or GL_DOMAIN of a map.
    pub(crate) fn cmd_get_map(&mut self, target: u32, query: u32) -> Reply {
        let maps = &self.state.eval_maps;
        let r = if let Some(i) = MAP1_TARGETS.iter().position(|&t| t == target) {
            let m = &maps.map1[i];
            match query {
                GL_ORDER => Some(vec![m.order as f64]),
                GL_COEFF => Some(m.points.clone()),
                GL_DOMAIN => Some(m.domain.to_vec()),
                _ => None,
            }
        } else if let Some(i) = MAP2_TARGETS.iter().position(|&t| t == target) {
            let m = &maps.map2[i];
            match query {
                GL_ORDER => Some(m.order.map(|o| o as f64).to_vec()),
                GL_COEFF => Some(m.points.clone()),
                GL_DOMAIN => Some(m.domain.to_vec()),
                _ => None,
            }
        } else {
            None
        };
        match r {
            Some(v) => Reply::Doubles(v),
            None => {
                self.set_error(GlError::InvalidEnum);
                Reply::Doubles(Vec::new())
            }
        }
    }
}
