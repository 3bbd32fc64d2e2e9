//! The scene table: every scene of `tests/scenes`, with the tolerance its image is compared
//! with and whether softgl is expected to render it right yet.
//!
//! A scene in the table with [`Expect::Fail`] is one whose features are not implemented yet:
//! the image test asserts that it still fails, and when it starts passing the test fails and
//! asks for it to be moved to [`Expect::Pass`]. Every `.c` file must have an entry.

use crate::compare::{Comparison, Tolerance};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expect {
    Pass,
    /// Not rendered right yet; the text says what is missing.
    Fail(&'static str),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneSpec {
    pub name: &'static str,
    pub tolerance: Tolerance,
    pub expect: Expect,
}

const fn scene(name: &'static str, expect: Expect) -> SceneSpec {
    SceneSpec {
        name,
        tolerance: Tolerance::DEFAULT,
        expect,
    }
}

/// A scene whose images may differ more than the default: `channel` levels, `percent` % pixels.
const fn loose(name: &'static str, channel: u8, percent: f64, expect: Expect) -> SceneSpec {
    SceneSpec {
        name,
        tolerance: Tolerance {
            channel,
            max_fraction: percent / 100.0,
        },
        expect,
    }
}

const NO_RENDERING: Expect = Expect::Fail("softgl renders nothing yet");

/// The C scenes (`tests/scenes/<name>.c`, reference `tests/refs/<name>.png`).
pub const SCENES: &[SceneSpec] = &[
    scene("alpha_test", NO_RENDERING),
    scene("begin_modes", NO_RENDERING),
    scene("blend", NO_RENDERING),
    scene("clear_mask_scissor", NO_RENDERING),
    scene("clipping", NO_RENDERING),
    scene("cull_frontface", NO_RENDERING),
    scene("depth_funcs", NO_RENDERING),
    scene("display_lists", NO_RENDERING),
    scene("lines_stipple", NO_RENDERING),
    scene("logic_op", NO_RENDERING),
    scene("matrix_stack", NO_RENDERING),
    scene("perspective_quad", NO_RENDERING),
    scene("points_sizes", NO_RENDERING),
    scene("polygon_mode_edgeflag", NO_RENDERING),
    // The minimum resolvable depth difference r is implementation-dependent (spec 3.5.5).
    loose("polygon_offset", 2, 2.0, NO_RENDERING),
    scene("polygon_stipple", NO_RENDERING),
    scene("read_depth", NO_RENDERING),
    scene("rect", NO_RENDERING),
    scene("shading_flat_smooth", NO_RENDERING),
    scene("smooth_triangle", NO_RENDERING),
    scene("stencil", NO_RENDERING),
    scene("vertex_arrays", NO_RENDERING),
    scene("wire_cube", NO_RENDERING),
];

/// Rust scenes drawn through `gl::offscreen`, compared with the reference of the C scene of the
/// same name (crates/imagetest/tests/offscreen_scenes.rs).
pub const RUST_SCENES: &[SceneSpec] = &[
    scene("clear_mask_scissor", NO_RENDERING),
    scene("smooth_triangle", NO_RENDERING),
];

/// Judges the outcome of rendering a scene against its table entry: `Ok` with a report line
/// when it is as expected (passes, or fails while listed as an expected failure), `Err` with
/// what to do otherwise.
pub fn judge(spec: &SceneSpec, outcome: &Result<Comparison, String>) -> Result<String, String> {
    match (spec.expect, outcome) {
        (Expect::Pass, Ok(c)) => Ok(format!(
            "ok     {} ({} pixels differ)",
            spec.name, c.differing
        )),
        (Expect::Pass, Err(e)) => Err(format!("FAILED {}: {e}", spec.name)),
        (Expect::Fail(why), Err(e)) => {
            let first_line = e.lines().next().unwrap_or("");
            Ok(format!("xfail  {} ({why}): {first_line}", spec.name))
        }
        (Expect::Fail(_), Ok(_)) => Err(format!(
            "PASSES {}: it is listed as an expected failure but now matches its reference; \
             move it to Expect::Pass in crates/imagetest/src/scenes.rs",
            spec.name
        )),
    }
}

/// The table entry of scene `name`.
pub fn find(table: &[SceneSpec], name: &str) -> Option<SceneSpec> {
    table.iter().copied().find(|s| s.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_sorted() {
        for table in [SCENES, RUST_SCENES] {
            for w in table.windows(2) {
                assert!(w[0].name < w[1].name, "{} / {}", w[0].name, w[1].name);
            }
        }
    }

    #[test]
    fn tolerances_are_sane() {
        for s in SCENES.iter().chain(RUST_SCENES) {
            assert!((0.0..0.2).contains(&s.tolerance.max_fraction), "{}", s.name);
        }
        assert!(find(SCENES, "smooth_triangle").is_some());
        assert!(find(SCENES, "no_such_scene").is_none());
    }

    #[test]
    fn judge_flags_unexpected_passes_and_failures() {
        let pass = scene("a", Expect::Pass);
        let xfail = scene("b", Expect::Fail("later"));
        let ok = Ok(Comparison {
            size_mismatch: false,
            total: 4,
            differing: 0,
            max_delta: 0,
            first: None,
        });
        let bad: Result<Comparison, String> = Err("differs".into());
        assert!(judge(&pass, &ok).is_ok());
        assert!(judge(&pass, &bad).unwrap_err().contains("differs"));
        assert!(judge(&xfail, &bad).unwrap().contains("later"));
        assert!(judge(&xfail, &ok)
            .unwrap_err()
            .contains("move it to Expect::Pass"));
    }
}
