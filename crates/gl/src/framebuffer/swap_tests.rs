//! Deferred clears and deferred swap copies against an eager model: random sequences of
//! clears (whole, partial, masked; front, back, both), pixel writes and swaps must leave both
//! colour buffers, depth and stencil reading exactly as if every clear and every swap copy
//! (Mesa's: the back buffer keeps its contents) had been written at once.

use super::access::pack_rgba8;
use super::clear::ClearValues;
use super::{ColorBuffer, Framebuffer, FramebufferConfig};
use proptest::prelude::*;

const W: u32 = 150;
const H: u32 = 70;

/// The eager model: every buffer as plain pixels, rows from the bottom.
#[derive(Clone)]
struct Model {
    color: [Vec<u32>; 2],
    depth: Vec<u32>,
    stencil: Vec<u8>,
}

#[derive(Clone, Debug)]
enum Op {
    /// Rectangle, colour, colour writemask, buffers (front, back), depth, stencil and mask.
    Clear([i32; 4], u8, u32, [bool; 2], Option<u32>, Option<(u8, u8)>),
    /// Writes a rectangle of `buffer` with a pattern seeded by the byte.
    Write(ColorBuffer, [i32; 4], u8),
    Swap,
}

fn rect() -> impl Strategy<Value = [i32; 4]> {
    prop_oneof![
        Just([0, 0, W as i32, H as i32]),
        Just([0, 0, 64, 64]),
        (0..W as i32, 0..H as i32, 1..80i32, 1..80i32).prop_map(|(x, y, w, h)| [
            x,
            y,
            x + w,
            y + h
        ]),
    ]
}

fn op() -> impl Strategy<Value = Op> {
    let bufs = prop_oneof![Just([true, false]), Just([false, true]), Just([true, true])];
    let mask = prop_oneof![Just(!0u32), Just(0x00ff_00ffu32)];
    let depth = proptest::option::of(0..1000u32);
    let stencil = proptest::option::of((any::<u8>(), prop_oneof![Just(0xffu8), Just(0x0f)]));
    let buffer = prop_oneof![Just(ColorBuffer::Front), Just(ColorBuffer::Back)];
    prop_oneof![
        (rect(), any::<u8>(), mask, bufs, depth, stencil)
            .prop_map(|(r, c, m, b, d, s)| Op::Clear(r, c, m, b, d, s)),
        (buffer, rect(), any::<u8>()).prop_map(|(b, r, s)| Op::Write(b, r, s)),
        Just(Op::Swap),
    ]
}

fn pattern(seed: u8, x: i32, y: i32) -> [u8; 4] {
    [seed, x as u8, y as u8, seed ^ (x + y) as u8]
}

fn clip(r: [i32; 4]) -> [i32; 4] {
    [r[0], r[1], r[2].min(W as i32), r[3].min(H as i32)]
}

fn apply(fb: &mut Framebuffer, m: &mut Model, op: &Op) {
    let idx = |x: i32, y: i32| (y * W as i32 + x) as usize;
    match *op {
        Op::Clear(r, c, mask, bufs, depth, stencil) => {
            let color = pack_rgba8([c, c.wrapping_mul(3), 7, c ^ 0x55]);
            fb.clear(
                r,
                &ClearValues {
                    color: Some((color, mask, bufs)),
                    depth,
                    stencil,
                    accum: None,
                },
            );
            let r = clip(r);
            for y in r[1]..r[3] {
                for x in r[0]..r[2] {
                    for (buf, on) in m.color.iter_mut().zip(bufs) {
                        if on {
                            let p = &mut buf[idx(x, y)];
                            *p = (*p & !mask) | (color & mask);
                        }
                    }
                    if let Some(d) = depth {
                        m.depth[idx(x, y)] = d;
                    }
                    if let Some((s, sm)) = stencil {
                        let p = &mut m.stencil[idx(x, y)];
                        *p = (*p & !sm) | (s & sm);
                    }
                }
            }
        }
        Op::Write(buffer, r, seed) => {
            let r = clip(r);
            let (w, h) = ((r[2] - r[0]) as u32, (r[3] - r[1]) as u32);
            let mut data = Vec::new();
            for y in r[1]..r[3] {
                for x in r[0]..r[2] {
                    let p = pattern(seed, x, y);
                    data.extend_from_slice(&p);
                    m.color[buffer.index()][idx(x, y)] = pack_rgba8(p);
                }
            }
            fb.write_rgba8(buffer, r[0], r[1], w, h, &data, w as usize * 4);
        }
        Op::Swap => {
            fb.swap_buffers();
            m.color[0] = m.color[1].clone();
        }
    }
}

fn check(fb: &Framebuffer, m: &Model) -> Result<(), TestCaseError> {
    for b in [ColorBuffer::Front, ColorBuffer::Back] {
        let mut got = vec![0u8; (W * H * 4) as usize];
        fb.read_rgba8(b, 0, 0, W, H, &mut got, W as usize * 4);
        let want: Vec<u8> = m.color[b.index()]
            .iter()
            .flat_map(|p| p.to_le_bytes())
            .collect();
        prop_assert!(got == want, "{b:?} differs");
    }
    let mut d = vec![0u32; (W * H) as usize];
    fb.read_depth_u32(0, 0, W, H, &mut d);
    let want: Vec<u32> = m
        .depth
        .iter()
        .map(|&v| super::access::widen_depth(v, 24))
        .collect();
    prop_assert!(d == want, "depth differs");
    let mut s = vec![0u8; (W * H) as usize];
    fb.read_stencil(0, 0, W, H, &mut s);
    prop_assert!(s == m.stencil, "stencil differs");
    Ok(())
}

fn new() -> (Framebuffer, Model) {
    let fb = Framebuffer::new(FramebufferConfig {
        width: W,
        height: H,
        double_buffered: true,
        ..Default::default()
    });
    let n = (W * H) as usize;
    let m = Model {
        color: [vec![0; n], vec![0; n]],
        depth: vec![0; n],
        stencil: vec![0; n],
    };
    (fb, m)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn deferred_clears_and_swaps_read_like_eager_ones(ops in proptest::collection::vec(op(), 1..12)) {
        let (mut fb, mut m) = new();
        for op in &ops {
            apply(&mut fb, &mut m, op);
            check(&fb, &m)?;
        }
        // Writing every deferred value gives the same pixels.
        fb.materialize();
        check(&fb, &m)?;
    }
}

#[test]
fn swap_keeps_the_back_buffer_and_copies_only_when_drawn_before_a_clear() {
    let (mut fb, mut m) = new();
    let ops = [
        Op::Write(ColorBuffer::Back, [0, 0, W as i32, H as i32], 9),
        Op::Swap,
    ];
    for op in &ops {
        apply(&mut fb, &mut m, op);
    }
    // Both buffers read as the old back buffer; no tile copied it yet.
    check(&fb, &m).unwrap();
    assert!(fb.tiles().iter().all(|t| t.pending().back_is_front));
    // A write into the front buffer copies first: the back buffer keeps the swapped frame.
    apply(
        &mut fb,
        &mut m,
        &Op::Write(ColorBuffer::Front, [1, 1, 2, 2], 200),
    );
    check(&fb, &m).unwrap();
    assert!(!fb.tiles()[0].pending().back_is_front);
    assert!(fb.tiles()[1].pending().back_is_front);
    // A full clear of the back buffer ends the copy without writing it.
    let c = Op::Clear([0, 0, W as i32, H as i32], 3, !0, [false, true], None, None);
    apply(&mut fb, &mut m, &c);
    check(&fb, &m).unwrap();
    assert!(fb.tiles().iter().all(|t| !t.pending().back_is_front));
}
