//! Tests of the state machine driven through `Context::execute`, as applications drive it.

mod attrib_stacks;
mod errors;
mod initial_values;
mod mesa_initial;
mod mesa_script;
mod queries;
mod random_commands;

use crate::command::Command;
use crate::context::Context;
use crate::enums::*;
use crate::framebuffer::{Framebuffer, FramebufferConfig};
use crate::types::{Params, Reply};

/// A context bound to a 64x32 double-buffered framebuffer.
pub(super) fn ctx() -> Context {
    let mut c = Context::new();
    let cfg = FramebufferConfig {
        width: 64,
        height: 32,
        double_buffered: true,
        ..FramebufferConfig::default()
    };
    c.make_current(Some(Framebuffer::shared(cfg)));
    c
}

/// A context bound to a 64x32 single-buffered framebuffer (what the Mesa dumps use).
pub(super) fn single_buffered_ctx() -> Context {
    let mut c = Context::new();
    let cfg = FramebufferConfig {
        width: 64,
        height: 32,
        ..FramebufferConfig::default()
    };
    c.make_current(Some(Framebuffer::shared(cfg)));
    c
}

pub(super) fn run(c: &mut Context, cmd: Command) -> Reply {
    c.execute(cmd)
}

/// glGetMap of `query` for evaluator `target`.
pub(super) fn get_map(c: &mut Context, target: u32, query: u32) -> Reply {
    run(c, Command::GetMap { target, query })
}

pub(super) fn error(c: &mut Context) -> u32 {
    match c.execute(Command::GetError) {
        Reply::Uint(e) => e,
        r => panic!("GetError replied {r:?}"),
    }
}

pub(super) fn ints(c: &mut Context, pname: u32) -> Vec<i32> {
    match c.execute(Command::GetIntegerv { pname }) {
        Reply::Ints(v) => v,
        r => panic!("GetIntegerv replied {r:?}"),
    }
}

pub(super) fn floats(c: &mut Context, pname: u32) -> Vec<f32> {
    match c.execute(Command::GetFloatv { pname }) {
        Reply::Floats(v) => v,
        r => panic!("GetFloatv replied {r:?}"),
    }
}

pub(super) fn doubles(c: &mut Context, pname: u32) -> Vec<f64> {
    match c.execute(Command::GetDoublev { pname }) {
        Reply::Doubles(v) => v,
        r => panic!("GetDoublev replied {r:?}"),
    }
}

pub(super) fn bools(c: &mut Context, pname: u32) -> Vec<bool> {
    match c.execute(Command::GetBooleanv { pname }) {
        Reply::Bools(v) => v,
        r => panic!("GetBooleanv replied {r:?}"),
    }
}

pub(super) fn enabled(c: &mut Context, cap: u32) -> bool {
    match c.execute(Command::IsEnabled { cap }) {
        Reply::Bool(b) => b,
        r => panic!("IsEnabled replied {r:?}"),
    }
}

pub(super) fn pf(v: [f32; 4]) -> Params {
    Params::F(v)
}

/// Asserts that `cmd` raises `err` (and clears it).
pub(super) fn expect_error(c: &mut Context, cmd: Command, err: u32) {
    let name = cmd.name();
    run(c, cmd);
    assert_eq!(error(c), err, "{name}");
}

/// Asserts that no error is pending.
pub(super) fn no_error(c: &mut Context) {
    assert_eq!(error(c), GL_NO_ERROR);
}

/// Equal within float precision (Mesa's dumps print 9 significant digits).
pub(super) fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 2e-6 * b.abs().max(1.0)
}

/// Same words, numbers equal within float precision (`close`).
pub(super) fn same_values(a: &str, b: &str) -> bool {
    let (xs, ys): (Vec<&str>, Vec<&str>) = (
        a.split_whitespace().collect(),
        b.split_whitespace().collect(),
    );
    xs.len() == ys.len()
        && xs.iter().zip(&ys).all(|(p, q)| {
            p == q
                || match (p.parse::<f64>(), q.parse::<f64>()) {
                    (Ok(p), Ok(q)) => close(p, q),
                    _ => false,
                }
        })
}
