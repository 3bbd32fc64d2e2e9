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

/// The C scenes (`tests/scenes/<name>.c`, reference `tests/refs/<name>.png`).
pub const SCENES: &[SceneSpec] = &[
    scene("alpha_test", Expect::Pass),
    scene("begin_modes", Expect::Pass),
    scene("blend", Expect::Pass),
    scene("clear_mask_scissor", Expect::Pass),
    scene("clip_planes", Expect::Pass),
    scene("clipping", Expect::Pass),
    scene("cull_frontface", Expect::Pass),
    scene("depth_funcs", Expect::Pass),
    scene("display_lists", Expect::Pass),
    scene("eval_curve", Expect::Pass),
    scene("eval_surface_color", Expect::Pass),
    scene("eval_surface_lit", Expect::Pass),
    scene("fog_coord", Expect::Pass),
    scene("fog_modes", Expect::Pass),
    scene("fog_prims", Expect::Pass),
    scene("light_color_material", Expect::Pass),
    scene("light_many", Expect::Pass),
    scene("light_material_begin_end", Expect::Pass),
    scene("light_spot_edge", Expect::Pass),
    scene("light_two_side", Expect::Pass),
    scene("light_viewer_specular", Expect::Pass),
    scene("lines_flat", Expect::Pass),
    // Line rasterization may deviate from diamond-exit by one pixel (spec 3.4.1).
    loose("lines_stipple", 2, 2.0, Expect::Pass),
    scene("logic_op", Expect::Pass),
    scene("matrix_stack", Expect::Pass),
    scene("perspective_quad", Expect::Pass),
    scene("points_attenuation", Expect::Pass),
    scene("points_sizes", Expect::Pass),
    scene("polygon_mode_edgeflag", Expect::Pass),
    // The minimum resolvable depth difference r is implementation-dependent (spec 3.5.5).
    loose("polygon_offset", 2, 2.0, Expect::Pass),
    scene("polygon_stipple", Expect::Pass),
    scene("quads_split", Expect::Pass),
    scene("read_depth", Expect::Pass),
    scene("rect", Expect::Pass),
    scene("shading_flat_smooth", Expect::Pass),
    scene("smooth_triangle", Expect::Pass),
    scene("stencil", Expect::Pass),
    scene("tex_3d_slices", Expect::Pass),
    scene("tex_cube_map", Expect::Pass),
    scene("tex_env_modes", Expect::Pass),
    // λ may be approximated (spec 3.8.8: any f between max and sum of the derivatives);
    // llvmpipe's per-2x2-quad λ moves some mipmap band edges by a pixel row.
    loose("tex_mipmap_perspective", 2, 4.0, Expect::Pass),
    scene("tex_multitexture", Expect::Pass),
    scene("vertex_arrays", Expect::Pass),
    scene("viewport_depthrange", Expect::Pass),
    // Wide lines may deviate from Mesa's by a pixel where a column's rounding differs; the
    // antialiased lines' coverage is estimated differently (spec 3.4.3 leaves it open).
    loose("wide_lines", 8, 0.5, Expect::Pass),
    // llvmpipe draws GL_POINT_SMOOTH discs without fractional coverage at the rim, softgl
    // with the covered area (spec 3.3.1, asserted in raster::point's tests): the rims differ.
    loose("wide_points", 8, 2.0, Expect::Pass),
    scene("wire_cube", Expect::Pass),
];

/// Rust scenes drawn through `gl::offscreen`, compared with the reference of the C scene of the
/// same name (crates/imagetest/tests/offscreen_scenes.rs).
pub const RUST_SCENES: &[SceneSpec] = &[
    scene("clear_mask_scissor", Expect::Pass),
    scene("cull_frontface", Expect::Pass),
    scene("smooth_triangle", Expect::Pass),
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

/// Judges every spec of `specs` with `check`: the report lines (one per spec) and the problems
/// (the lines of those not as expected).
pub fn judge_all<'a>(
    specs: impl Iterator<Item = &'a SceneSpec>,
    check: impl Fn(&SceneSpec) -> Result<Comparison, String>,
) -> (Vec<String>, Vec<String>) {
    let mut report = Vec::new();
    let mut problems = Vec::new();
    for spec in specs {
        match judge(spec, &check(spec)) {
            Ok(line) => report.push(line),
            Err(problem) => {
                report.push(problem.clone());
                problems.push(problem);
            }
        }
    }
    (report, problems)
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
