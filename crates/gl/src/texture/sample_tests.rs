//! The sampler, completeness and environments against hand-computed texels (spec 3.8.6-3.8.15),
//! and sampling through the whole pipeline with deferred drawing.

use super::complete;
use super::env;
use super::format::{BaseFormat, Kind};
use super::image::{TexImage, Texels};
use super::params::TexParams;
use super::sample::Sampler;
use super::TextureObject;
use crate::enums::*;
use crate::state::texture_unit::TexEnv;
use std::sync::Arc;

/// An RGBA8 image of `w` x `h` x `d` texels (border included) from texel bytes.
fn image(size: [usize; 3], border: usize, base: BaseFormat, texels: Vec<[u8; 4]>) -> Arc<TexImage> {
    assert_eq!(texels.len(), size[0] * size[1] * size[2]);
    Arc::new(TexImage {
        width: size[0],
        height: size[1],
        depth: size[2],
        border,
        internal_format: GL_RGBA as i32,
        base,
        texels: Texels::Rgba8(texels.concat()),
        stencil: Vec::new(),
    })
}

fn grey(v: u8) -> [u8; 4] {
    [v, v, v, 255]
}

fn params(min: u32, mag: u32, wrap: u32) -> TexParams {
    TexParams {
        min_filter: min,
        mag_filter: mag,
        wrap: [wrap; 3],
        ..Default::default()
    }
}

fn sampler(levels: Vec<Arc<TexImage>>, dims: usize, p: &TexParams) -> Sampler {
    Sampler::new(vec![levels], dims, false, p, 0.0).expect("a sampler")
}

/// Samples 1D/2D/3D at (s, t, r) with q = 1 and no derivatives (magnification).
fn at(s: &Sampler, c: [f32; 3]) -> [f32; 4] {
    s.sample([c[0], c[1], c[2], 1.0], [0.0; 4], [0.0; 4])
}

fn close(a: [f32; 4], b: [f32; 4]) {
    for i in 0..4 {
        assert!((a[i] - b[i]).abs() < 1e-4, "{a:?} != {b:?}");
    }
}

/// A 1D row of 4 texels 0, 85, 170, 255 (0, 1/3, 2/3, 1).
fn ramp() -> Arc<TexImage> {
    image(
        [4, 1, 1],
        0,
        BaseFormat::Rgba,
        vec![grey(0), grey(85), grey(170), grey(255)],
    )
}

#[test]
fn nearest_wrap_modes() {
    let t = |wrap, s: f32| {
        at(
            &sampler(vec![ramp()], 1, &params(GL_NEAREST, GL_NEAREST, wrap)),
            [s, 0.0, 0.0],
        )[0]
    };
    // REPEAT uses the fraction: 1.3 -> 0.3 -> texel 1; -0.1 -> 0.9 -> texel 3.
    assert_eq!(t(GL_REPEAT, 1.3), 85.0 / 255.0);
    assert_eq!(t(GL_REPEAT, -0.1), 1.0);
    // CLAMP and CLAMP_TO_EDGE: the edge texels; s = 1 is texel 2^n - 1 (eq. 3.19).
    assert_eq!(t(GL_CLAMP, 1.0), 1.0);
    assert_eq!(t(GL_CLAMP, -5.0), 0.0);
    assert_eq!(t(GL_CLAMP_TO_EDGE, 7.0), 1.0);
    // MIRRORED_REPEAT: 1.1 -> 0.9 -> texel 3; 1.8 -> 0.2 -> texel 0; -0.3 -> 0.3 -> texel 1.
    assert_eq!(t(GL_MIRRORED_REPEAT, 1.1), 1.0);
    assert_eq!(t(GL_MIRRORED_REPEAT, 1.8), 0.0);
    assert_eq!(t(GL_MIRRORED_REPEAT, -0.3), 85.0 / 255.0);
    // CLAMP_TO_BORDER: beyond [0, 1] the border colour (0 here; alpha 0 too).
    let mut p = params(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_BORDER);
    p.border_color = [0.25, 0.5, 0.75, 1.0];
    let b = sampler(vec![ramp()], 1, &p);
    close(at(&b, [1.2, 0.0, 0.0]), [0.25, 0.5, 0.75, 1.0]);
    close(at(&b, [-0.01, 0.0, 0.0]), [0.25, 0.5, 0.75, 1.0]);
    close(at(&b, [0.01, 0.0, 0.0]), [0.0, 0.0, 0.0, 1.0]);
}

#[test]
fn linear_filter_and_wraps() {
    let t = |wrap, s: f32| {
        at(
            &sampler(vec![ramp()], 1, &params(GL_LINEAR, GL_LINEAR, wrap)),
            [s, 0.0, 0.0],
        )
    };
    // Texel centres at (i + 1/2) / 4: s = 0.25 is halfway between texels 0 and 1.
    close(t(GL_REPEAT, 0.25), [0.5 / 3.0, 0.5 / 3.0, 0.5 / 3.0, 1.0]);
    // REPEAT at s = 0 blends the last and the first texel.
    close(t(GL_REPEAT, 0.0), [0.5, 0.5, 0.5, 1.0]);
    // CLAMP_TO_EDGE at s = 0: only texel 0.
    close(t(GL_CLAMP_TO_EDGE, 0.0), [0.0, 0.0, 0.0, 1.0]);
    // CLAMP at s = 0: half texel 0, half the border colour (0,0,0,0).
    close(t(GL_CLAMP, 0.0), [0.0, 0.0, 0.0, 0.5]);
    close(t(GL_CLAMP, 1.0), [0.5, 0.5, 0.5, 0.5]);
    // MIRRORED_REPEAT at s = 1: mirror(1) = 1 (floor 1 is odd) -> the last texel only.
    close(t(GL_MIRRORED_REPEAT, 1.0), [1.0, 1.0, 1.0, 1.0]);
    // At s = 1.25: mirror = 0.75, between texels 2 and 3.
    close(
        t(GL_MIRRORED_REPEAT, 1.25),
        [5.0 / 6.0, 5.0 / 6.0, 5.0 / 6.0, 1.0],
    );
}

#[test]
fn border_texels_are_used_by_clamp_not_by_clamp_to_edge() {
    // Width 2 + 2 border texels: border 200, inner 0 and 100.
    let img = image(
        [4, 1, 1],
        1,
        BaseFormat::Rgba,
        vec![grey(200), grey(0), grey(100), grey(200)],
    );
    let t = |wrap, s: f32| {
        at(
            &sampler(vec![img.clone()], 1, &params(GL_LINEAR, GL_LINEAR, wrap)),
            [s, 0.0, 0.0],
        )[0]
    };
    assert!((t(GL_CLAMP, 0.0) - 100.0 / 255.0).abs() < 1e-5);
    assert_eq!(t(GL_CLAMP_TO_EDGE, 0.0), 0.0);
    // CLAMP_TO_BORDER far outside: the border texel, never the border colour.
    assert!((t(GL_CLAMP_TO_BORDER, -3.0) - 200.0 / 255.0).abs() < 1e-5);
    // REPEAT never reads the border: s = 0 blends texels 1 and 0.
    assert!((t(GL_REPEAT, 0.0) - 50.0 / 255.0).abs() < 1e-5);
}

#[test]
fn two_d_bilinear_weights() {
    // 2x2: (0,0)=0, (1,0)=255, (0,1)=0, (1,1)=255 in red; alpha encodes the row.
    let img = image(
        [2, 2, 1],
        0,
        BaseFormat::Rgba,
        vec![
            [0, 0, 0, 0],
            [255, 0, 0, 0],
            [0, 0, 0, 255],
            [255, 0, 0, 255],
        ],
    );
    let s = sampler(
        vec![img],
        2,
        &params(GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE),
    );
    // (0.375, 0.625): u - 1/2 = 0.25, v - 1/2 = 0.75.
    close(at(&s, [0.375, 0.625, 0.0]), [0.25, 0.0, 0.0, 0.75]);
    // Projective: (s, t, q) = (0.75, 1.25, 2.5) is (0.3, 0.5).
    let v = s.sample([0.75, 1.25, 0.0, 2.5], [0.0; 4], [0.0; 4]);
    close(v, [0.1, 0.0, 0.0, 0.5]);
}

#[test]
fn three_d_linear_between_slices() {
    // 1x1x2 would be valid too; 2x2x2 with slice 0 black and slice 1 white.
    let mut t = vec![grey(0); 4];
    t.extend(vec![grey(255); 4]);
    let img = image([2, 2, 2], 0, BaseFormat::Rgb, t);
    let s = sampler(
        vec![img.clone()],
        3,
        &params(GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE),
    );
    close(at(&s, [0.5, 0.5, 0.5]), [0.5, 0.5, 0.5, 1.0]);
    close(at(&s, [0.5, 0.5, 0.625]), [0.75, 0.75, 0.75, 1.0]);
    // NEAREST with REPEAT along r: 1.6 -> 0.6 -> slice 1.
    let n = sampler(vec![img], 3, &params(GL_NEAREST, GL_NEAREST, GL_REPEAT));
    close(at(&n, [0.5, 0.5, 1.6]), [1.0, 1.0, 1.0, 1.0]);
    close(at(&n, [0.5, 0.5, 1.4]), [0.0, 0.0, 0.0, 1.0]);
}

/// Levels 4x4 red, 2x2 green, 1x1 blue.
fn mip_levels() -> Vec<Arc<TexImage>> {
    vec![
        image([4, 4, 1], 0, BaseFormat::Rgb, vec![[255, 0, 0, 255]; 16]),
        image([2, 2, 1], 0, BaseFormat::Rgb, vec![[0, 255, 0, 255]; 4]),
        image([1, 1, 1], 0, BaseFormat::Rgb, vec![[0, 0, 255, 255]]),
    ]
}

/// Samples at the centre with ds/dx = dt/dy = `d` (texels per pixel: 4 d).
fn lod(s: &Sampler, d: f32) -> [f32; 4] {
    s.sample([0.5, 0.5, 0.0, 1.0], [d, 0.0, 0.0, 0.0], [0.0, d, 0.0, 0.0])
}

#[test]
fn level_of_detail_selects_mipmaps() {
    let red = [1.0, 0.0, 0.0, 1.0];
    let green = [0.0, 1.0, 0.0, 1.0];
    let blue = [0.0, 0.0, 1.0, 1.0];
    let nn = sampler(
        mip_levels(),
        2,
        &params(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, GL_REPEAT),
    );
    // ρ = 1 (λ = 0): base level; ρ = 2 (λ = 1): level 1; ρ = 4: level 2; beyond: q.
    close(lod(&nn, 0.25), red);
    close(lod(&nn, 0.5), green);
    close(lod(&nn, 1.0), blue);
    close(lod(&nn, 64.0), blue);
    // λ = log2(1.5) = 0.58 > 1/2: d = ceil(λ + 1/2) - 1 = 1.
    close(lod(&nn, 0.375), green);
    // λ = log2(1.4) = 0.49: level 0.
    close(lod(&nn, 0.35), red);
    // LINEAR_MIPMAP_LINEAR at λ = 1.5 (ρ = 2^1.5): half green, half blue.
    let ll = sampler(
        mip_levels(),
        2,
        &params(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT),
    );
    let d = 2f32.powf(1.5) / 4.0;
    close(lod(&ll, d), [0.0, 0.5, 0.5, 1.0]);
    // λ = 0.25: 3/4 red, 1/4 green.
    close(lod(&ll, 2f32.powf(0.25) / 4.0), [0.75, 0.25, 0.0, 1.0]);
}

#[test]
fn lod_bias_and_clamps() {
    let mut p = params(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, GL_REPEAT);
    p.lod_bias = 0.5;
    // Object bias 0.5 + unit bias 0.5 moves λ = 0 to 1: green.
    let s = Sampler::new(vec![mip_levels()], 2, false, &p, 0.5).unwrap();
    close(lod(&s, 0.25), [0.0, 1.0, 0.0, 1.0]);
    // MIN_LOD 2 forces the last level even when magnified by the derivatives.
    let mut p = params(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, GL_REPEAT);
    p.min_lod = 2.0;
    close(
        lod(&sampler(mip_levels(), 2, &p), 0.01),
        [0.0, 0.0, 1.0, 1.0],
    );
    // MAX_LOD 1 keeps a strong minification on level 1.
    let mut p = params(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, GL_REPEAT);
    p.max_lod = 1.0;
    close(
        lod(&sampler(mip_levels(), 2, &p), 16.0),
        [0.0, 1.0, 0.0, 1.0],
    );
}

#[test]
fn switch_over_point_c() {
    // MAG LINEAR with MIN NEAREST_MIPMAP_*: c = 0.5, so λ = 0.4 is still magnification (the
    // linear filter of the base level: at the centre of the 2x2-texel checker, a blend).
    let checker = image(
        [2, 2, 1],
        0,
        BaseFormat::Rgb,
        vec![grey(0), grey(255), grey(255), grey(0)],
    );
    let lv = vec![checker, image([1, 1, 1], 0, BaseFormat::Rgb, vec![grey(0)])];
    let s = sampler(
        lv.clone(),
        2,
        &params(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, GL_REPEAT),
    );
    let d = 2f32.powf(0.4) / 2.0;
    close(lod(&s, d), [0.5, 0.5, 0.5, 1.0]);
    // With MIN LINEAR_MIPMAP_NEAREST c = 0: λ = 0.4 minifies with NEAREST_MIPMAP d = 0 ...
    // through the min filter, which is LINEAR here as well: same blend. With min NEAREST
    // (no mipmap) λ = 0.4 > 0 picks the nearest texel.
    let n = sampler(lv, 2, &params(GL_NEAREST, GL_LINEAR, GL_REPEAT));
    close(lod(&n, d), [0.0, 0.0, 0.0, 1.0]);
    close(lod(&n, 0.1), [0.5, 0.5, 0.5, 1.0]);
}

#[test]
fn formats_become_source_colours() {
    let one = |base, t: [u8; 4]| {
        let s = sampler(
            vec![image([1, 1, 1], 0, base, vec![t])],
            2,
            &params(GL_NEAREST, GL_NEAREST, GL_REPEAT),
        );
        at(&s, [0.5, 0.5, 0.0])
    };
    // Slots as TexImage stores them (table 6.1): L and I in red.
    close(
        one(BaseFormat::Luminance, [51, 0, 0, 255]),
        [0.2, 0.2, 0.2, 1.0],
    );
    close(
        one(BaseFormat::LuminanceAlpha, [51, 0, 0, 102]),
        [0.2, 0.2, 0.2, 0.4],
    );
    close(one(BaseFormat::Intensity, [51, 0, 0, 255]), [0.2; 4]);
    close(one(BaseFormat::Alpha, [0, 0, 0, 102]), [0.0, 0.0, 0.0, 0.4]);
    close(
        one(BaseFormat::Rgb, [51, 102, 153, 255]),
        [0.2, 0.4, 0.6, 1.0],
    );
    // A luminance border colour is its red component.
    let mut p = params(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_BORDER);
    p.border_color = [0.6, 0.1, 0.1, 0.3];
    let l = sampler(
        vec![image(
            [1, 1, 1],
            0,
            BaseFormat::LuminanceAlpha,
            vec![[0; 4]],
        )],
        2,
        &p,
    );
    close(at(&l, [2.0, 0.5, 0.0]), [0.6, 0.6, 0.6, 0.3]);
}

fn depth_image(v: f32) -> Arc<TexImage> {
    Arc::new(TexImage {
        width: 1,
        height: 1,
        depth: 1,
        border: 0,
        internal_format: GL_DEPTH_COMPONENT as i32,
        base: BaseFormat::Depth,
        texels: Texels::Depth(vec![v]),
        stencil: Vec::new(),
    })
}

#[test]
fn depth_textures_compare_r() {
    let mut p = params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
    let s = sampler(vec![depth_image(0.5)], 2, &p);
    // No comparison: the depth as luminance.
    close(at(&s, [0.5, 0.5, 0.9]), [0.5, 0.5, 0.5, 1.0]);
    p.compare_mode = GL_COMPARE_R_TO_TEXTURE;
    let s = sampler(vec![depth_image(0.5)], 2, &p);
    close(at(&s, [0.5, 0.5, 0.4]), [1.0, 1.0, 1.0, 1.0]);
    close(at(&s, [0.5, 0.5, 0.6]), [0.0, 0.0, 0.0, 1.0]);
    // R is clamped to [0, 1]: r = 7 compares as 1 > 0.5.
    close(at(&s, [0.5, 0.5, 7.0]), [0.0, 0.0, 0.0, 1.0]);
    p.compare_func = GL_GREATER;
    p.depth_texture_mode = GL_ALPHA;
    let s = sampler(vec![depth_image(0.5)], 2, &p);
    close(at(&s, [0.5, 0.5, 0.6]), [0.0, 0.0, 0.0, 1.0]);
    p.depth_texture_mode = GL_INTENSITY;
    let s = sampler(vec![depth_image(0.5)], 2, &p);
    close(at(&s, [0.5, 0.5, 0.4]), [0.0; 4]);
}

#[test]
fn cube_map_face_selection() {
    // Six 1x1 faces of distinct colours.
    let faces: Vec<Vec<Arc<TexImage>>> = (0..6u8)
        .map(|f| {
            vec![image(
                [1, 1, 1],
                0,
                BaseFormat::Rgb,
                vec![[f * 40, 0, 0, 255]],
            )]
        })
        .collect();
    let s = Sampler::new(
        faces,
        2,
        true,
        &params(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE),
        0.0,
    )
    .unwrap();
    let face = |d: [f32; 3]| {
        (s.sample([d[0], d[1], d[2], 1.0], [0.0; 4], [0.0; 4])[0] * 255.0 / 40.0).round() as u8
    };
    assert_eq!(face([1.0, 0.2, -0.3]), 0);
    assert_eq!(face([-1.0, 0.2, -0.3]), 1);
    assert_eq!(face([0.1, 2.0, -0.3]), 2);
    assert_eq!(face([0.1, -2.0, -0.3]), 3);
    assert_eq!(face([0.1, 0.2, 3.0]), 4);
    assert_eq!(face([0.1, 0.2, -3.0]), 5);
    // Within a 2x2 +X face: sc = -rz, tc = -ry; (rz, ry) = (0.5, 0.5) gives s = t = 0.25.
    let quad: Vec<Vec<Arc<TexImage>>> = (0..6)
        .map(|_| {
            vec![image(
                [2, 2, 1],
                0,
                BaseFormat::Rgb,
                vec![grey(10), grey(20), grey(30), grey(40)],
            )]
        })
        .collect();
    let s = Sampler::new(
        quad,
        2,
        true,
        &params(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE),
        0.0,
    )
    .unwrap();
    let v = |d: [f32; 4]| (s.sample(d, [0.0; 4], [0.0; 4])[0] * 255.0).round() as u8;
    assert_eq!(v([1.0, 0.5, 0.5, 1.0]), 10);
    assert_eq!(v([1.0, -0.5, 0.5, 1.0]), 30);
    assert_eq!(v([1.0, 0.5, -0.5, 1.0]), 20);
}

#[test]
fn depth_cube_maps_read_each_face_as_luminance() {
    // Depth cube maps (accepted as Mesa does, texture::cmds): face f holds depth f / 8.
    let faces: Vec<Vec<Arc<TexImage>>> =
        (0..6).map(|f| vec![depth_image(f as f32 / 8.0)]).collect();
    let p = params(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
    let s = Sampler::new(faces, 2, true, &p, 0.0).unwrap();
    let dirs = [
        [1.0, 0.2, -0.3],
        [-1.0, 0.2, -0.3],
        [0.1, 2.0, -0.3],
        [0.1, -2.0, -0.3],
        [0.1, 0.2, 3.0],
        [0.1, 0.2, -3.0],
    ];
    for (f, d) in dirs.iter().enumerate() {
        let v = f as f32 / 8.0;
        close(
            s.sample([d[0], d[1], d[2], 1.0], [0.0; 4], [0.0; 4]),
            [v, v, v, 1.0],
        );
    }
}

#[test]
fn non_power_of_two_sizes_repeat_and_complete() {
    // 3 texels 0, 1/3 (85), 2/3 (170).
    let row = image(
        [3, 1, 1],
        0,
        BaseFormat::Rgba,
        vec![grey(0), grey(85), grey(170)],
    );
    let t = |min, wrap, s: f32| {
        let p = params(min, min, wrap);
        at(&sampler(vec![row.clone()], 1, &p), [s, 0.0, 0.0])[0] * 255.0
    };
    // REPEAT is the Euclidean remainder: s = 1.5 -> 4.5 -> texel 4 mod 3 = 1; s = -0.1 ->
    // -0.3 -> texel -1 mod 3 = 2.
    assert!((t(GL_NEAREST, GL_REPEAT, 1.5) - 85.0).abs() < 1e-3);
    assert!((t(GL_NEAREST, GL_REPEAT, -0.1) - 170.0).abs() < 1e-3);
    // LINEAR between the last texel and the first: s = 1.0 -> u = 2.5 -> texels 2 and 0.
    assert!((t(GL_LINEAR, GL_REPEAT, 1.0) - 85.0).abs() < 1e-3);
    // s = 2/3 -> u = 1.5 -> texels 1 and 2 at 1/2.
    assert!((t(GL_LINEAR, GL_REPEAT, 2.0 / 3.0) - 127.5).abs() < 1e-3);
    assert!((t(GL_NEAREST, GL_MIRRORED_REPEAT, 1.1) - 170.0).abs() < 1e-3);
    assert!((t(GL_NEAREST, GL_CLAMP_TO_EDGE, 0.99) - 170.0).abs() < 1e-3);
    // A 5x3 base level's mipmap: 2x1, then 1x1 (each level floor(size / 2)).
    let levels = vec![
        image([5, 3, 1], 0, BaseFormat::Rgb, vec![grey(10); 15]),
        image([2, 1, 1], 0, BaseFormat::Rgb, vec![grey(20); 2]),
        image([1, 1, 1], 0, BaseFormat::Rgb, vec![grey(30)]),
    ];
    let mip = params(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, GL_REPEAT);
    let got = complete::levels(&object(levels.clone(), mip.clone()), Kind::T2D).unwrap();
    assert_eq!(got[0].len(), 3);
    let wrong = vec![levels[0].clone(), levels[2].clone(), levels[2].clone()];
    assert!(complete::levels(&object(wrong, mip), Kind::T2D).is_none());
}

fn object(levels: Vec<Arc<TexImage>>, p: TexParams) -> TextureObject {
    TextureObject {
        kind: Some(Kind::T2D),
        params: p,
        faces: vec![levels.into_iter().map(Some).collect()],
    }
}

#[test]
fn completeness() {
    let lv = mip_levels();
    let mip = params(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, GL_REPEAT);
    assert_eq!(
        complete::levels(&object(lv.clone(), mip.clone()), Kind::T2D).unwrap()[0].len(),
        3
    );
    // A missing level makes a mipmapped texture incomplete but not a NEAREST one.
    let missing = vec![lv[0].clone(), lv[1].clone()];
    assert!(complete::levels(&object(missing.clone(), mip.clone()), Kind::T2D).is_none());
    let near = params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
    assert_eq!(
        complete::levels(&object(missing.clone(), near), Kind::T2D).unwrap()[0].len(),
        1
    );
    // MAX_LEVEL 1 needs only levels 0 and 1.
    let mut m1 = mip.clone();
    m1.max_level = 1;
    assert_eq!(
        complete::levels(&object(missing, m1), Kind::T2D).unwrap()[0].len(),
        2
    );
    // A level of the wrong size.
    let wrong = vec![lv[0].clone(), lv[2].clone(), lv[2].clone()];
    assert!(complete::levels(&object(wrong, mip.clone()), Kind::T2D).is_none());
    // BASE_LEVEL 1: levels 1 and 2 make a complete 2x2 mipmap.
    let mut b1 = mip.clone();
    b1.base_level = 1;
    assert_eq!(
        complete::levels(&object(lv.clone(), b1.clone()), Kind::T2D).unwrap()[0].len(),
        2
    );
    b1.max_level = 0;
    assert!(complete::levels(&object(lv, b1), Kind::T2D).is_none());
    // No base image at all.
    assert!(complete::levels(&object(vec![], mip), Kind::T2D).is_none());
}

fn env_with(mode: u32) -> TexEnv {
    TexEnv {
        mode,
        color: [0.2, 0.4, 0.6, 0.8],
        ..Default::default()
    }
}

#[test]
fn classic_texture_functions() {
    let cf = [0.5, 0.5, 0.5, 0.5];
    let cs = [[0.2, 0.4, 0.8, 0.25]];
    let f = |mode, base| env::apply(&env_with(mode), base, 0, cf, cf, &cs);
    close(f(GL_REPLACE, BaseFormat::Rgb), [0.2, 0.4, 0.8, 0.5]);
    close(f(GL_REPLACE, BaseFormat::Alpha), [0.5, 0.5, 0.5, 0.25]);
    close(f(GL_MODULATE, BaseFormat::Rgba), [0.1, 0.2, 0.4, 0.125]);
    close(f(GL_MODULATE, BaseFormat::Luminance), [0.1, 0.2, 0.4, 0.5]);
    // DECAL RGBA: Cf (1 - As) + Cs As.
    close(f(GL_DECAL, BaseFormat::Rgba), [0.425, 0.475, 0.575, 0.5]);
    close(f(GL_DECAL, BaseFormat::Rgb), [0.2, 0.4, 0.8, 0.5]);
    // BLEND: Cf (1 - Cs) + Cc Cs; intensity alpha Af (1 - As) + Ac As.
    close(f(GL_BLEND, BaseFormat::Rgba), [0.44, 0.46, 0.58, 0.125]);
    close(
        f(GL_BLEND, BaseFormat::Intensity),
        [0.44, 0.46, 0.58, 0.575],
    );
    // ADD clamps; intensity adds alpha.
    close(f(GL_ADD, BaseFormat::Intensity), [0.7, 0.9, 1.0, 0.75]);
    close(f(GL_ADD, BaseFormat::Rgb), [0.7, 0.9, 1.0, 0.5]);
}

#[test]
fn combine_functions_sources_operands_scales() {
    let cf = [0.5, 0.25, 1.0, 0.5];
    let cp = [1.0, 0.5, 0.0, 1.0];
    let cs = [[0.2, 0.4, 0.8, 0.25], [0.6, 0.6, 0.6, 0.75]];
    let mut e = env_with(GL_COMBINE);
    // INTERPOLATE(Texture, Previous, Constant alpha 0.8) with scale 2, clamped.
    e.combine_rgb = GL_INTERPOLATE;
    e.src_rgb = [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT];
    e.operand_rgb = [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA];
    e.rgb_scale = 2.0;
    e.combine_alpha = GL_SUBTRACT;
    e.src_alpha = [GL_PRIMARY_COLOR, GL_TEXTURE1, GL_CONSTANT];
    e.operand_alpha = [GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA];
    let v = env::apply(&e, BaseFormat::Rgba, 0, cf, cp, &cs);
    // rgb: 2 (0.8 Cs + 0.2 Cp) = 2 (0.36, 0.42, 0.64); alpha: (1 - 0.5) - 0.75 < 0 -> 0.
    close(v, [0.72, 0.84, 1.0, 0.0]);
    // DOT3_RGBA of (1 - Cs) and Cf: 4 ((0.3)(0) + (0.1)(-0.25) + (-0.3)(0.5)) < 0 -> 0 ...
    e.combine_rgb = GL_DOT3_RGBA;
    e.src_rgb = [GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT];
    e.operand_rgb = [GL_ONE_MINUS_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA];
    e.rgb_scale = 1.0;
    close(env::apply(&e, BaseFormat::Rgba, 0, cf, cp, &cs), [0.0; 4]);
    // ... and of Texture1 with itself: 4 * 3 * 0.01 = 0.12, in every component.
    e.src_rgb = [GL_TEXTURE1, GL_TEXTURE1, GL_CONSTANT];
    e.operand_rgb = [GL_SRC_COLOR; 3];
    close(env::apply(&e, BaseFormat::Rgba, 0, cf, cp, &cs), [0.12; 4]);
    // ADD_SIGNED of Previous and 1 - Constant alpha (0.2), alpha scale 4 on REPLACE Ap.
    e.combine_rgb = GL_ADD_SIGNED;
    e.src_rgb = [GL_PREVIOUS, GL_CONSTANT, GL_CONSTANT];
    e.operand_rgb = [GL_SRC_COLOR, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA];
    e.combine_alpha = GL_REPLACE;
    e.src_alpha = [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT];
    e.operand_alpha = [GL_SRC_ALPHA; 3];
    e.alpha_scale = 4.0;
    close(
        env::apply(&e, BaseFormat::Rgba, 0, cf, cp, &cs),
        [0.7, 0.2, 0.0, 1.0],
    );
}

mod pipeline {
    //! Textured primitives drawn through `Context::execute`.

    use crate::command::Command as C;
    use crate::enums::*;
    use crate::framebuffer::{ColorBuffer, Framebuffer, FramebufferConfig, SharedFramebuffer};
    use crate::texture::tests::rgba8_texel_at;
    use crate::types::Params;
    use crate::Context;

    fn setup() -> (Context, SharedFramebuffer) {
        let fb = Framebuffer::shared(FramebufferConfig {
            width: 32,
            height: 32,
            ..Default::default()
        });
        let mut c = Context::new();
        c.make_current(Some(fb.clone()));
        c.execute(C::MatrixMode {
            mode: GL_PROJECTION,
        });
        c.execute(C::LoadIdentity);
        c.execute(C::Ortho {
            l: 0.0,
            r: 32.0,
            b: 0.0,
            t: 32.0,
            n: -1.0,
            f: 1.0,
        });
        c.execute(C::MatrixMode { mode: GL_MODELVIEW });
        c.execute(C::LoadIdentity);
        (c, fb)
    }

    fn pixel(fb: &SharedFramebuffer, x: i32, y: i32) -> [u8; 4] {
        let mut p = [0u8; 4];
        fb.lock()
            .unwrap()
            .read_rgba8(ColorBuffer::Front, x, y, 1, 1, &mut p, 4);
        p
    }

    fn param(c: &mut Context, pname: u32, v: u32) {
        c.execute(C::TexParameter {
            target: GL_TEXTURE_2D,
            pname,
            params: Params::I([v as i32, 0, 0, 0]),
        });
    }

    /// A 2x2 texture: red, green / blue, white, NEAREST.
    fn texture(c: &mut Context) {
        let data = vec![
            255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255,
        ];
        crate::texture::tests::tex2d(c, GL_RGBA, 2, 2, GL_RGBA, data);
        param(c, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        param(c, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }

    fn quad(c: &mut Context) {
        c.execute(C::Begin { mode: GL_QUADS });
        for (x, y) in [(0.0, 0.0), (32.0, 0.0), (32.0, 32.0), (0.0, 32.0)] {
            c.execute(C::TexCoord {
                unit: 0,
                t: [x / 32.0, y / 32.0, 0.0, 1.0],
            });
            c.execute(C::Vertex {
                v: [x, y, 0.0, 1.0],
            });
        }
        c.execute(C::End);
    }

    #[test]
    fn textured_quad_modulates_and_is_deferred() {
        let (mut c, fb) = setup();
        texture(&mut c);
        c.execute(C::Enable { cap: GL_TEXTURE_2D });
        c.execute(C::Color {
            c: [1.0, 0.5, 1.0, 1.0],
        });
        quad(&mut c);
        // Changed before the binned quad is drawn: the draw keeps the old texels.
        c.execute(rgba8_texel_at(0, 0, [0, 0, 0, 0]));
        c.execute(C::Finish);
        assert_eq!(pixel(&fb, 4, 4), [255, 0, 0, 255]);
        assert_eq!(pixel(&fb, 28, 4), [0, 128, 0, 255]);
        assert_eq!(pixel(&fb, 4, 28), [0, 0, 255, 255]);
        assert_eq!(pixel(&fb, 28, 28), [255, 128, 255, 255]);
        // Drawn again, the new texel shows.
        quad(&mut c);
        c.execute(C::Finish);
        assert_eq!(pixel(&fb, 4, 4), [0, 0, 0, 0]);
    }

    #[test]
    fn incomplete_texture_disables_the_unit() {
        let (mut c, fb) = setup();
        texture(&mut c);
        // The default min filter needs mipmaps the texture lacks.
        param(&mut c, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR);
        c.execute(C::Enable { cap: GL_TEXTURE_2D });
        c.execute(C::Color {
            c: [0.0, 0.5, 1.0, 1.0],
        });
        quad(&mut c);
        c.execute(C::Finish);
        assert_eq!(pixel(&fb, 4, 4), [0, 128, 255, 255]);
        param(&mut c, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        c.execute(C::TexEnv {
            target: GL_TEXTURE_ENV,
            pname: GL_TEXTURE_ENV_MODE,
            params: Params::I([GL_REPLACE as i32, 0, 0, 0]),
        });
        quad(&mut c);
        c.execute(C::Finish);
        assert_eq!(pixel(&fb, 4, 28), [0, 0, 255, 255]);
    }
}
