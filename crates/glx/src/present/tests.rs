//! The conversion against pixel-by-pixel expectations: row order, channel layouts, deferred
//! clears, the per-tile cache, tile-by-tile conversion in any order.

use super::*;
use gl::framebuffer::access::pack_rgba8;
use gl::framebuffer::{ColorBuffer, Framebuffer};
use gl::FramebufferConfig;

fn fb_with_pattern(w: u32, h: u32) -> Framebuffer {
    let mut fb = Framebuffer::new(FramebufferConfig {
        width: w,
        height: h,
        ..Default::default()
    });
    let mut data = Vec::new();
    for y in 0..h {
        for x in 0..w {
            data.extend_from_slice(&[x as u8, y as u8, (x ^ y) as u8, 200]);
        }
    }
    fb.write_rgba8(ColorBuffer::Front, 0, 0, w, h, &data, w as usize * 4);
    fb
}

#[test]
fn bgra_layout_flips_rows_and_swaps_channels() {
    let (w, h) = (130u32, 70u32);
    let fb = fb_with_pattern(w, h);
    let layout = PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 32, false).unwrap();
    assert!(layout.is_bgra8());
    let stride = w as usize * 4 + 8;
    let mut out = vec![0xaau8; stride * h as usize];
    convert(&fb, ColorBuffer::Front, &layout, &mut out, stride);
    for xr in 0..h as usize {
        let y = h as usize - 1 - xr;
        for x in 0..w as usize {
            let p = &out[xr * stride + x * 4..][..4];
            assert_eq!(p, [(x ^ y) as u8, y as u8, x as u8, 200], "({x},{xr})");
        }
        assert_eq!(&out[xr * stride + w as usize * 4..][..8], [0xaa; 8]);
    }
}

#[test]
fn deferred_clears_convert_like_written_pixels() {
    use gl::framebuffer::clear::ClearValues;
    let (w, h) = (200u32, 130u32);
    let make = || {
        let mut fb = Framebuffer::new(FramebufferConfig {
            width: w,
            height: h,
            double_buffered: true,
            ..Default::default()
        });
        let mut data = Vec::new();
        for y in 0..h {
            for x in 0..w {
                data.extend_from_slice(&[(x * 7) as u8, (y * 3) as u8, (x + y) as u8, 9]);
            }
        }
        fb.write_rgba8(ColorBuffer::Back, 0, 0, w, h, &data, w as usize * 4);
        // Whole tiles of the back buffer deferred, a partial one written, then a swap.
        let c = ClearValues {
            color: Some((pack_rgba8([10, 20, 30, 40]), !0, [false, true])),
            ..Default::default()
        };
        fb.clear([0, 0, 150, 100], &c);
        fb.swap_buffers();
        fb
    };
    let lazy = make();
    assert!(lazy.tiles()[0].pending().color[0].is_some(), "deferred");
    let mut eager = make();
    eager.materialize();
    assert!(eager.tiles()[0].pending().is_empty());
    for layout in [
        PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 32, false).unwrap(),
        PixelLayout::new([0xf800, 0x7e0, 0x1f], 16, 16, false).unwrap(),
        PixelLayout::new([0xff0000, 0xff00, 0xff], 32, 32, true).unwrap(),
    ] {
        let stride = w as usize * layout.bytes_per_pixel + 4;
        let mut want = vec![1u8; stride * h as usize];
        convert(&eager, ColorBuffer::Front, &layout, &mut want, stride);
        let mut got = vec![1u8; stride * h as usize];
        convert(&lazy, ColorBuffer::Front, &layout, &mut got, stride);
        assert!(got == want, "{layout:?}");
    }
    // X row 0 is GL row 129 (not cleared): the pattern; GL row 0 (X row 129) is cleared.
    let layout = PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 32, false).unwrap();
    let mut out = vec![0u8; w as usize * 4 * h as usize];
    convert(&lazy, ColorBuffer::Front, &layout, &mut out, w as usize * 4);
    let last = (h as usize - 1) * w as usize * 4;
    assert_eq!(&out[last..last + 4], [30, 20, 10, 40]);
    assert_eq!(&out[4..8], [(1 + 129) as u8, (129 * 3) as u8, 7, 9]);
}

#[test]
fn cached_conversion_equals_a_fresh_one_frame_after_frame() {
    use gl::framebuffer::clear::ClearValues;
    let (w, h) = (200u32, 130u32);
    let mut fb = Framebuffer::new(FramebufferConfig {
        width: w,
        height: h,
        double_buffered: true,
        alpha_bits: 0,
        ..Default::default()
    });
    let layout = PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 32, false).unwrap();
    let stride = w as usize * 4;
    let mut image = vec![0u8; stride * h as usize];
    let mut shown = Vec::new();
    let clear = |fb: &mut Framebuffer, c: [u8; 4], rect: [i32; 4]| {
        let v = ClearValues {
            color: Some((pack_rgba8(c), !0, [false, true])),
            ..Default::default()
        };
        fb.clear(rect, &v);
    };
    let all = [0, 0, w as i32, h as i32];
    // Frames: the same clear (skipped tiles), drawn tiles, a new clear colour, a partial
    // clear, a swap without a clear (the back buffer stays a copy).
    let frames: [&dyn Fn(&mut Framebuffer); 7] = [
        &|fb| clear(fb, [1, 2, 3, 4], all),
        &|fb| clear(fb, [1, 2, 3, 4], all),
        &|fb| {
            clear(fb, [1, 2, 3, 4], all);
            fb.write_rgba8(ColorBuffer::Back, 60, 10, 2, 1, &[9; 8], 8);
        },
        &|fb| clear(fb, [1, 2, 3, 4], all),
        &|fb| clear(fb, [5, 6, 7, 8], all),
        &|fb| clear(fb, [0, 0, 0, 0], [0, 0, 100, 100]),
        &|_| {},
    ];
    for (i, frame) in frames.iter().enumerate() {
        frame(&mut fb);
        fb.swap_buffers();
        convert_cached(
            &fb,
            ColorBuffer::Front,
            &layout,
            &mut image,
            stride,
            &mut shown,
        );
        let mut fresh = vec![0xeeu8; image.len()];
        convert(&fb, ColorBuffer::Front, &layout, &mut fresh, stride);
        assert!(image == fresh, "frame {i}");
        // Every tile is whole-cleared except in frame 2 (tile 0 drawn into).
        let fill = pack_rgba8([1, 2, 3, 0xff]);
        if i < 4 {
            assert_eq!(shown[0], (i != 2).then_some(fill), "frame {i}");
            assert_eq!(shown[1], Some(fill), "frame {i}");
        }
    }
}

/// A conversion tile by tile, in any order (as `finish_visiting` hands tiles over), gives
/// the image `convert` gives; a tile that is not the one of its index (after a resize) is
/// ignored, and `fits` tells the framebuffer changed.
#[test]
fn tile_by_tile_conversion_in_any_order_equals_convert() {
    let (w, h) = (200u32, 130u32);
    let fb = fb_with_pattern(w, h);
    for layout in [
        PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 32, false).unwrap(),
        PixelLayout::new([0xf800, 0x7e0, 0x1f], 16, 16, false).unwrap(),
    ] {
        let stride = w as usize * layout.bytes_per_pixel + 12;
        let mut want = vec![3u8; stride * h as usize];
        convert(&fb, ColorBuffer::Front, &layout, &mut want, stride);
        // The image one row short: the bottom X row is left alone.
        let mut got = vec![3u8; stride * (h as usize - 1)];
        let mut shown = Vec::new();
        let c = FrameConversion::new(
            &fb,
            ColorBuffer::Front,
            &layout,
            &mut got,
            stride,
            &mut shown,
        )
        .unwrap();
        let tiles = fb.tiles();
        for i in (0..tiles.len()).rev() {
            c.convert(i, &tiles[i]);
            // Another tile under this index is not this conversion's.
            c.convert(i, &tiles[(i + 1) % tiles.len()]);
        }
        assert!(c.fits(&fb));
        assert!(!c.fits(&fb_with_pattern(w, h + 1)));
        drop(c);
        assert!(got[..] == want[..got.len()], "{layout:?}");
    }
}

#[test]
fn generic_layouts_565_msb_and_argb() {
    let fb = fb_with_pattern(3, 2);
    let l565 = PixelLayout::new([0xf800, 0x7e0, 0x1f], 16, 16, false).unwrap();
    let mut one = Framebuffer::new(FramebufferConfig {
        width: 2,
        height: 1,
        ..Default::default()
    });
    one.write_rgba8(
        ColorBuffer::Front,
        0,
        0,
        2,
        1,
        &[255, 0x84, 0x40, 255, 0, 255, 7, 0],
        8,
    );
    let mut out = vec![0u8; 4];
    convert(&one, ColorBuffer::Front, &l565, &mut out, 4);
    assert_eq!(u16::from_le_bytes([out[0], out[1]]), 31 << 11 | 33 << 5 | 8);
    assert_eq!(u16::from_le_bytes([out[2], out[3]]), 63 << 5);
    let msb = PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 32, true).unwrap();
    assert!(!msb.is_bgra8());
    let mut out = vec![0u8; 24];
    convert(&fb, ColorBuffer::Front, &msb, &mut out, 12);
    assert_eq!(&out[12 + 4..12 + 8], [0, 1, 0, 1]); // GL (1,0): r=1 g=0 b=1
    let argb = PixelLayout::new([0xff0000, 0xff00, 0xff], 32, 32, false).unwrap();
    assert_eq!(argb.pixel(pack_rgba8([1, 2, 3, 4])), 0x0401_0203);
    let rgb10 = PixelLayout::new([0x3ff00000, 0xffc00, 0x3ff], 30, 32, false).unwrap();
    assert_eq!(
        rgb10.pixel(pack_rgba8([255, 0, 128, 0])),
        0x3ff0_0000 | 0x202
    );
    assert!(PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 24, false).is_none());
    assert!(PixelLayout::new([0xf0f000, 0xff00, 0xff], 24, 32, false).is_none());
}

#[test]
fn missing_alpha_reads_as_opaque() {
    let mut fb = Framebuffer::new(FramebufferConfig {
        width: 1,
        height: 1,
        alpha_bits: 0,
        ..Default::default()
    });
    fb.write_rgba8(ColorBuffer::Front, 0, 0, 1, 1, &[1, 2, 3, 0], 4);
    let argb = PixelLayout::new([0xff0000, 0xff00, 0xff], 32, 32, false).unwrap();
    let mut out = [0u8; 4];
    convert(&fb, ColorBuffer::Front, &argb, &mut out, 4);
    assert_eq!(u32::from_le_bytes(out), 0xff01_0203);
}
