//! The direct pixel-rectangle path (`draw`, `words`) against the general path it replaced:
//! every fragment of DrawPixels, CopyPixels and Bitmap built as a `Fragment` and binned
//! through the renderer (kept here as the reference). Random framebuffers, contents,
//! fragment states, pixel store and transfer modes, zooms, formats and positions; the
//! colour, depth and stencil buffers and the samples-passed count must be identical.

use super::format::PixelDesc;
use super::pipeline::transfer;
use super::rect::raster_fragment;
use super::store::Layout;
use super::unpack::Groups;
use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::framebuffer::{Framebuffer, FramebufferConfig};
use crate::raster::Fragment;
use crate::types::{Params, PixelStoreModes, Pixels};
use proptest::prelude::*;

/// The reference: the general path as it was before the direct one.
impl Context {
    fn draw_groups_reference(&mut self, w: usize, h: usize, groups: Groups) {
        let base = raster_fragment(self);
        let mut frags = Vec::new();
        match &groups {
            Groups::Color(colors) => self.for_each_zoomed(w, h, |x, y, g| {
                let c = colors[g].map(|v| v.clamp(0.0, 1.0));
                frags.push(Fragment {
                    x,
                    y,
                    color: c,
                    ..base
                });
            }),
            Groups::Depth(depths) => self.for_each_zoomed(w, h, |x, y, g| {
                frags.push(Fragment {
                    x,
                    y,
                    z: depths[g].clamp(0.0, 1.0),
                    ..base
                });
            }),
            Groups::Index(_) => panic!("stencil groups take the same path in both"),
        }
        if !frags.is_empty() {
            let st = self.render_state();
            self.renderer.fragments(&st, frags);
        }
    }

    fn draw_pixels_reference(&mut self, w: i32, h: i32, format: u32, ty: u32, data: &[u8]) {
        let desc = PixelDesc::new(format, ty).expect("valid pair");
        let g = self
            .unpack_transfer(&self.state.unpack, desc, [w, h, 1], false, Some(data))
            .expect("unpacked");
        self.draw_groups_reference(w as usize, h as usize, g);
    }

    fn copy_pixels_reference(&mut self, x: i32, y: i32, w: i32, h: i32, ty: u32) {
        let kind = match ty {
            GL_COLOR => super::format::GroupKind::Color,
            _ => super::format::GroupKind::Depth,
        };
        let g = self
            .read_groups(kind, x, y, w as usize, h as usize)
            .expect("read");
        let g = transfer(&self.state.pixel_transfer, &self.state.pixel_maps, kind, g);
        self.draw_groups_reference(w as usize, h as usize, g);
    }

    fn bitmap_reference(&mut self, w: i32, h: i32, xorig: f32, yorig: f32, bits: &[u8]) {
        let (ww, wh) = self.window_size();
        let desc = PixelDesc::new(GL_COLOR_INDEX, GL_BITMAP).expect("valid pair");
        let lay = Layout::new(&self.state.unpack, desc, w, h, 1, false).expect("layout");
        let pos = self.state.current.raster_pos;
        let x0 = (pos[0] - xorig + 1e-4).floor() as i64;
        let y0 = (pos[1] - yorig + 1e-4).floor() as i64;
        let base = raster_fragment(self);
        let mut frags = Vec::new();
        for j in 0..lay.h {
            for i in 0..lay.w {
                let (x, y) = (x0 + i as i64, y0 + j as i64);
                if x < 0 || y < 0 || x >= ww as i64 || y >= wh as i64 {
                    continue;
                }
                let (byte, mask) = lay.bit(i, j, 0);
                if bits.get(byte).is_some_and(|b| b & mask != 0) {
                    frags.push(Fragment {
                        x: x as i32,
                        y: y as i32,
                        ..base
                    });
                }
            }
        }
        if !frags.is_empty() {
            let st = self.render_state();
            self.renderer.fragments(&st, frags);
        }
    }
}

/// A small deterministic generator for the random cases (seeded by proptest).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        // xorshift64*
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn int(&mut self, lo: i32, hi: i32) -> i32 {
        lo + self.below((hi - lo + 1) as u64) as i32
    }
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn chance(&mut self, percent: u64) -> bool {
        self.below(100) < percent
    }
    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.below(v.len() as u64) as usize]
    }
    fn bytes(&mut self, n: usize) -> Vec<u8> {
        (0..n).map(|_| self.next() as u8).collect()
    }
}

/// Floats in [-0.25, 1.25] as client bytes (some outside [0,1], to test clamping).
fn float_bytes(r: &mut Rng, n: usize) -> Vec<u8> {
    (0..n.div_ceil(4))
        .flat_map(|_| (r.unit() * 1.5 - 0.25).to_ne_bytes())
        .take(n)
        .collect()
}

fn image(r: &mut Rng, ctx: &Context, w: i32, h: i32, format: u32, ty: u32) -> Vec<u8> {
    let n = ctx
        .unpack_image_size(w, h, 1, format, ty)
        .expect("valid image");
    if ty == GL_FLOAT {
        float_bytes(r, n)
    } else {
        r.bytes(n)
    }
}

/// Client pixels under the unpack modes `setup` sets first (GL_UNPACK_ALIGNMENT 1).
fn align1(bytes: Vec<u8>) -> Pixels {
    Pixels {
        unpack: PixelStoreModes {
            alignment: 1,
            ..Default::default()
        },
        bytes: bytes.into(),
    }
}

/// Buffers, contents and fragment state, the same in two contexts.
fn setup(r: &mut Rng) -> (Vec<C>, FramebufferConfig) {
    let cfg = FramebufferConfig {
        width: r.int(40, 200) as u32,
        height: r.int(30, 140) as u32,
        depth_bits: r.pick(&[0, 16, 24]),
        stencil_bits: r.pick(&[0, 8]),
        accum_bits: 0,
        alpha_bits: r.pick(&[0, 8]),
        double_buffered: r.chance(50),
    };
    let (w, h) = (cfg.width as i32, cfg.height as i32);
    let mut c = vec![
        C::PixelStore {
            pname: GL_UNPACK_ALIGNMENT,
            param: 1.0,
        },
        C::ClearColor {
            c: [r.unit(), r.unit(), r.unit(), r.unit()],
        },
        C::ClearDepth { d: r.unit() as f64 },
        C::ClearStencil { s: r.int(0, 255) },
        C::Clear {
            mask: GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT,
        },
        C::WindowPos { v: [0.0, 0.0, 0.0] },
    ];
    // Varied contents: colour, depth and stencil images over part of the window.
    let (bw, bh) = (r.int(1, w), r.int(1, h));
    c.push(C::DrawPixels {
        w: bw,
        h: bh,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        data: Some(align1(r.bytes((bw * bh * 4) as usize))),
    });
    if cfg.depth_bits > 0 {
        c.push(C::Enable { cap: GL_DEPTH_TEST });
        c.push(C::DepthFunc { func: GL_ALWAYS });
        c.push(C::DrawPixels {
            w,
            h,
            format: GL_DEPTH_COMPONENT,
            ty: GL_FLOAT,
            data: Some(align1(float_bytes(r, (w * h * 4) as usize))),
        });
        c.push(C::Disable { cap: GL_DEPTH_TEST });
    }
    if cfg.stencil_bits > 0 {
        c.push(C::DrawPixels {
            w,
            h,
            format: GL_STENCIL_INDEX,
            ty: GL_UNSIGNED_BYTE,
            data: Some(align1(r.bytes((w * h) as usize))),
        });
    }
    // The fragment state.
    let funcs = [
        GL_NEVER,
        GL_LESS,
        GL_EQUAL,
        GL_LEQUAL,
        GL_GREATER,
        GL_NOTEQUAL,
        GL_GEQUAL,
        GL_ALWAYS,
    ];
    if r.chance(25) {
        c.push(C::Enable {
            cap: GL_SCISSOR_TEST,
        });
        c.push(C::Scissor {
            x: r.int(-10, w),
            y: r.int(-10, h),
            w: r.int(0, w),
            h: r.int(0, h),
        });
    }
    if r.chance(30) {
        let f = [
            GL_ZERO,
            GL_ONE,
            GL_SRC_ALPHA,
            GL_ONE_MINUS_SRC_ALPHA,
            GL_DST_COLOR,
            GL_ONE_MINUS_DST_ALPHA,
            GL_CONSTANT_COLOR,
            GL_SRC_ALPHA_SATURATE,
        ];
        c.push(C::Enable { cap: GL_BLEND });
        c.push(C::BlendFunc {
            src: r.pick(&f),
            dst: r.pick(&f[..7]),
        });
        c.push(C::BlendEquation {
            mode: r.pick(&[
                GL_FUNC_ADD,
                GL_FUNC_SUBTRACT,
                GL_FUNC_REVERSE_SUBTRACT,
                GL_MIN,
                GL_MAX,
            ]),
        });
        c.push(C::BlendColor {
            c: [r.unit(), r.unit(), r.unit(), r.unit()],
        });
    }
    if r.chance(20) {
        c.push(C::Enable { cap: GL_ALPHA_TEST });
        c.push(C::AlphaFunc {
            func: r.pick(&funcs),
            reference: r.unit(),
        });
    }
    if r.chance(30) {
        c.push(C::Enable { cap: GL_DEPTH_TEST });
        c.push(C::DepthFunc {
            func: r.pick(&funcs),
        });
        c.push(C::DepthMask { flag: r.chance(70) });
    }
    if r.chance(25) {
        let ops = [GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT];
        c.push(C::Enable {
            cap: GL_STENCIL_TEST,
        });
        c.push(C::StencilFunc {
            func: r.pick(&funcs),
            reference: r.int(0, 255),
            mask: r.int(0, 255) as u32,
        });
        c.push(C::StencilOp {
            sfail: r.pick(&ops),
            dpfail: r.pick(&ops),
            dppass: r.pick(&ops),
        });
        c.push(C::StencilMask {
            mask: r.int(0, 255) as u32,
        });
    }
    if r.chance(10) {
        c.push(C::Enable {
            cap: GL_COLOR_LOGIC_OP,
        });
        c.push(C::LogicOp {
            op: GL_CLEAR + r.below(16) as u32,
        });
    }
    if r.chance(20) {
        c.push(C::ColorMask {
            r: r.chance(50),
            g: r.chance(50),
            b: r.chance(50),
            a: r.chance(50),
        });
    }
    if r.chance(15) {
        c.push(C::Enable { cap: GL_FOG });
        c.push(C::Fog {
            pname: GL_FOG_MODE,
            params: Params::I([r.pick(&[GL_LINEAR, GL_EXP, GL_EXP2]) as i32, 0, 0, 0]),
        });
        c.push(C::Fog {
            pname: GL_FOG_COLOR,
            params: Params::F([r.unit(), r.unit(), r.unit(), r.unit()]),
        });
    }
    if r.chance(10) {
        c.push(C::Enable { cap: GL_COLOR_SUM });
    }
    if r.chance(10) {
        c.push(C::BindTexture {
            target: GL_TEXTURE_2D,
            texture: 1,
        });
        c.push(C::TexParameter {
            target: GL_TEXTURE_2D,
            pname: GL_TEXTURE_MIN_FILTER,
            params: Params::I([GL_NEAREST as i32, 0, 0, 0]),
        });
        c.push(C::TexImage {
            target: GL_TEXTURE_2D,
            level: 0,
            internalformat: GL_RGBA as i32,
            w: 2,
            h: 2,
            d: 1,
            border: 0,
            format: GL_RGBA,
            ty: GL_UNSIGNED_BYTE,
            data: Some(align1(r.bytes(16))),
        });
        c.push(C::Enable { cap: GL_TEXTURE_2D });
        c.push(C::TexCoord {
            unit: 0,
            t: [r.unit(), r.unit(), 0.0, 1.0],
        });
    }
    if cfg.double_buffered && r.chance(50) {
        c.push(C::DrawBuffer {
            buf: r.pick(&[GL_FRONT, GL_BACK, GL_FRONT_AND_BACK]),
        });
    }
    if r.chance(40) {
        let z = [1.0, 2.0, 0.5, -1.0, 1.5, -0.7, 3.0, 0.3];
        c.push(C::PixelZoom {
            x: r.pick(&z),
            y: r.pick(&z),
        });
    }
    if r.chance(15) {
        c.push(C::PixelTransfer {
            pname: r.pick(&[GL_RED_SCALE, GL_GREEN_BIAS, GL_ALPHA_SCALE, GL_DEPTH_BIAS]),
            param: r.unit() * 1.5 - 0.25,
        });
    }
    if r.chance(40) {
        c.push(C::PixelStore {
            pname: GL_UNPACK_ROW_LENGTH,
            param: r.int(0, 120) as f32,
        });
        c.push(C::PixelStore {
            pname: GL_UNPACK_SKIP_PIXELS,
            param: r.int(0, 5) as f32,
        });
        c.push(C::PixelStore {
            pname: GL_UNPACK_SKIP_ROWS,
            param: r.int(0, 5) as f32,
        });
        c.push(C::PixelStore {
            pname: GL_UNPACK_ALIGNMENT,
            param: r.pick(&[1.0, 2.0, 4.0, 8.0]),
        });
        c.push(C::PixelStore {
            pname: GL_UNPACK_SWAP_BYTES,
            param: r.below(2) as f32,
        });
        c.push(C::PixelStore {
            pname: GL_UNPACK_LSB_FIRST,
            param: r.below(2) as f32,
        });
    }
    c.push(C::Color {
        c: [r.unit(), r.unit(), r.unit(), r.unit()],
    });
    c.push(C::WindowPos {
        v: [
            r.int(-40, w + 5) as f32 + r.pick(&[0.0, 0.25, 0.5, 0.9]),
            r.int(-40, h + 5) as f32 + r.pick(&[0.0, 0.5, 0.75]),
            r.unit(),
        ],
    });
    (c, cfg)
}

fn context(cfg: FramebufferConfig, cmds: &[C]) -> Context {
    let mut ctx = Context::new();
    ctx.make_current(Some(Framebuffer::shared(cfg)));
    for c in cmds {
        ctx.execute(c.clone());
        assert_eq!(ctx.error.take(), None, "{c:?}");
    }
    ctx
}

/// Every buffer's pixels and the samples-passed count.
fn contents(ctx: &mut Context) -> (Vec<u32>, Vec<u32>, Vec<u8>, u64) {
    ctx.flush_rendering();
    let fb = ctx.fb.as_ref().expect("framebuffer").clone();
    let mut fb = fb.lock().expect("lock");
    fb.materialize();
    let (mut color, mut depth, mut stencil) = (Vec::new(), Vec::new(), Vec::new());
    for t in fb.tiles() {
        color.extend_from_slice(&t.color[0]);
        color.extend_from_slice(&t.color[1]);
        depth.extend_from_slice(&t.depth);
        stencil.extend_from_slice(&t.stencil);
    }
    (color, depth, stencil, ctx.renderer.samples_passed())
}

/// What is drawn after the setup: by the direct path in `fast`, by the reference in `slow`.
fn draw_both(r: &mut Rng, fast: &mut Context, slow: &mut Context, cfg: &FramebufferConfig) {
    match r.below(10) {
        0 => {
            let (w, h) = (r.int(0, 40), r.int(0, 20));
            let n = fast.unpack_image_size(w, h, 1, GL_COLOR_INDEX, GL_BITMAP);
            let data = r.bytes(n.expect("valid bitmap"));
            let (xo, yo) = (r.int(-3, 3) as f32, r.int(-3, 3) as f32);
            fast.execute(C::Bitmap {
                w,
                h,
                xorig: xo,
                yorig: yo,
                xmove: 0.0,
                ymove: 0.0,
                data: Some(fast.client_pixels(data.clone())),
            });
            slow.bitmap_reference(w, h, xo, yo, &data);
        }
        1 => {
            let ty = if cfg.depth_bits > 0 && r.chance(30) {
                GL_DEPTH
            } else {
                GL_COLOR
            };
            let (x, y) = (r.int(-10, cfg.width as i32), r.int(-10, cfg.height as i32));
            let (w, h) = (r.int(0, 90), r.int(0, 70));
            fast.execute(C::CopyPixels { x, y, w, h, ty });
            slow.copy_pixels_reference(x, y, w, h, ty);
        }
        _ => {
            let mut kinds = vec![
                (GL_RGBA, GL_UNSIGNED_BYTE),
                (GL_RGBA, GL_UNSIGNED_BYTE),
                (GL_BGRA, GL_UNSIGNED_BYTE),
                (GL_RGB, GL_UNSIGNED_BYTE),
                (GL_BGR, GL_UNSIGNED_BYTE),
                (GL_ABGR_EXT, GL_UNSIGNED_BYTE),
                (GL_LUMINANCE, GL_UNSIGNED_BYTE),
                (GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE),
                (GL_ALPHA, GL_UNSIGNED_BYTE),
                (GL_GREEN, GL_UNSIGNED_BYTE),
                (GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV),
                (GL_RGBA, GL_UNSIGNED_INT_8_8_8_8),
                (GL_ABGR_EXT, GL_UNSIGNED_INT_8_8_8_8_REV),
                (GL_RGBA, GL_FLOAT),
                (GL_RGB, GL_UNSIGNED_SHORT_5_6_5),
                (GL_RGBA, GL_UNSIGNED_SHORT),
                (GL_LUMINANCE, GL_BYTE),
            ];
            if cfg.depth_bits > 0 {
                kinds.push((GL_DEPTH_COMPONENT, GL_FLOAT));
                kinds.push((GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT));
            }
            let (format, ty) = r.pick(&kinds);
            let (w, h) = (r.int(0, 130), r.int(0, 90));
            let data = image(r, fast, w, h, format, ty);
            fast.execute(C::DrawPixels {
                w,
                h,
                format,
                ty,
                data: Some(fast.client_pixels(data.clone())),
            });
            slow.draw_pixels_reference(w, h, format, ty, &data);
        }
    }
    assert_eq!(fast.error.take(), None);
    assert_eq!(slow.error.take(), None);
}

fn check_case(seed: u64) {
    let mut r = Rng(seed | 1);
    let (cmds, cfg) = setup(&mut r);
    let mut fast = context(cfg, &cmds);
    let mut slow = context(cfg, &cmds);
    draw_both(&mut r, &mut fast, &mut slow, &cfg);
    draw_both(&mut r, &mut fast, &mut slow, &cfg);
    let (a, b) = (contents(&mut fast), contents(&mut slow));
    assert!(a.0 == b.0, "colour differs (seed {seed}, {cmds:?})");
    assert!(a.1 == b.1, "depth differs (seed {seed})");
    assert!(a.2 == b.2, "stencil differs (seed {seed})");
    assert_eq!(a.3, b.3, "samples passed (seed {seed})");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    #[test]
    fn direct_pixel_rectangles_equal_binned_fragments(seed in any::<u64>()) {
        check_case(seed);
    }
}

/// A u8 component unpacked to a float and stored gives itself back: the premise of `words`.
#[test]
fn bytes_survive_the_float_round_trip() {
    for b in 0..=255u8 {
        let c = crate::fragment::pack([b as f32 / 255.0; 4]);
        assert_eq!(c, u32::from_le_bytes([b; 4]));
        assert_eq!(crate::fragment::unpack(c), [b as f32 / 255.0; 4]);
    }
}

/// The plain path at zoom 1: an RGBA image lands byte for byte, clipped to the window and
/// the scissor box, and only under the colour mask.
#[test]
fn plain_rgba_copy_clips_and_masks() {
    let cfg = FramebufferConfig {
        width: 100,
        height: 80,
        ..Default::default()
    };
    let img: Vec<u8> = (0..70 * 50 * 4).map(|i| (i * 7 % 251) as u8).collect();
    let mut ctx = context(
        cfg,
        &[
            C::Enable {
                cap: GL_SCISSOR_TEST,
            },
            C::Scissor {
                x: 0,
                y: 0,
                w: 90,
                h: 80,
            },
            C::ColorMask {
                r: true,
                g: false,
                b: true,
                a: true,
            },
            C::WindowPos {
                v: [40.0, 50.0, 0.0],
            },
            C::DrawPixels {
                w: 70,
                h: 50,
                format: GL_RGBA,
                ty: GL_UNSIGNED_BYTE,
                data: Some(Pixels {
                    unpack: PixelStoreModes::default(),
                    bytes: img.clone().into(),
                }),
            },
        ],
    );
    contents(&mut ctx);
    let fb = ctx.fb.as_ref().expect("fb").clone();
    let fb = fb.lock().expect("lock");
    let mut out = vec![0u8; 100 * 80 * 4];
    fb.read_rgba8(
        crate::framebuffer::ColorBuffer::Front,
        0,
        0,
        100,
        80,
        &mut out,
        400,
    );
    for y in 0..80 {
        for x in 0..100 {
            let p = &out[(y * 100 + x) * 4..][..4];
            let inside = (40..90).contains(&x) && (50..80).contains(&y);
            if inside {
                let s = &img[((y - 50) * 70 + x - 40) * 4..][..4];
                assert_eq!(p, &[s[0], 0, s[2], s[3]], "({x}, {y})");
            } else {
                assert_eq!(p, &[0, 0, 0, 0], "({x}, {y})");
            }
        }
    }
}
