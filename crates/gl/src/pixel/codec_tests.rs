//! Unpack/pack of formats x types against hand-computed bytes (spec 3.6.4, 4.3.2).
#![allow(clippy::unusual_byte_groupings)] // literals grouped by packed bitfield

use super::format::PixelDesc;
use super::pack::pack;
use super::store::{Layout, PixelStoreModes};
use super::unpack::{unpack, Groups};
use crate::enums::*;

fn modes1() -> PixelStoreModes {
    PixelStoreModes {
        alignment: 1,
        ..Default::default()
    }
}

fn lay(m: &PixelStoreModes, f: u32, t: u32, w: i32, h: i32) -> Layout {
    Layout::new(m, PixelDesc::new(f, t).unwrap(), w, h, 1, false).unwrap()
}

fn colors(f: u32, t: u32, data: &[u8]) -> Vec<[f32; 4]> {
    let l = lay(&modes1(), f, t, 1, 1);
    match unpack(&l, data).unwrap() {
        Groups::Color(c) => c,
        g => panic!("{g:?}"),
    }
}

fn packed(f: u32, t: u32, c: [f32; 4], n: usize) -> Vec<u8> {
    let l = lay(&modes1(), f, t, 1, 1);
    let mut out = vec![0xAA; n];
    pack(&l, &mut out, &Groups::Color(vec![c]));
    out
}

fn close(a: [f32; 4], b: [f32; 4]) -> bool {
    a.iter().zip(b.iter()).all(|(x, y)| (x - y).abs() < 1e-6)
}

#[test]
fn unpack_unsigned_and_signed_types() {
    assert_eq!(
        colors(GL_RGB, GL_UNSIGNED_BYTE, &[255, 0, 51]),
        vec![[1.0, 0.0, 0.2, 1.0]]
    );
    assert_eq!(
        colors(GL_BGRA, GL_UNSIGNED_BYTE, &[255, 0, 51, 0]),
        vec![[0.2, 0.0, 1.0, 0.0]]
    );
    assert_eq!(
        colors(GL_ABGR_EXT, GL_UNSIGNED_BYTE, &[255, 0, 51, 0]),
        vec![[0.0, 0.2, 0.0, 1.0]]
    );
    // BYTE: (2c+1)/255 (table 2.9).
    assert_eq!(
        colors(GL_RGB, GL_BYTE, &[127, 0x80, 0]),
        vec![[1.0, -1.0, 1.0 / 255.0, 1.0]]
    );
    let us = [0xffffu16.to_ne_bytes(), 0u16.to_ne_bytes()].concat();
    assert_eq!(
        colors(GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT, &us),
        vec![[1.0, 1.0, 1.0, 0.0]]
    );
    let s = [(-32768i16).to_ne_bytes(), 32767i16.to_ne_bytes()].concat();
    assert_eq!(
        colors(GL_LUMINANCE_ALPHA, GL_SHORT, &s),
        vec![[-1.0, -1.0, -1.0, 1.0]]
    );
    let ui = u32::MAX.to_ne_bytes();
    assert_eq!(
        colors(GL_ALPHA, GL_UNSIGNED_INT, &ui),
        vec![[0.0, 0.0, 0.0, 1.0]]
    );
    assert_eq!(
        colors(GL_GREEN, GL_INT, &i32::MAX.to_ne_bytes()),
        vec![[0.0, 1.0, 0.0, 1.0]]
    );
    assert_eq!(
        colors(GL_BLUE, GL_FLOAT, &0.5f32.to_ne_bytes()),
        vec![[0.0, 0.0, 0.5, 1.0]]
    );
    assert_eq!(
        colors(GL_RED, GL_FLOAT, &2.5f32.to_ne_bytes()),
        vec![[2.5, 0.0, 0.0, 1.0]]
    );
    assert_eq!(
        colors(GL_LUMINANCE, GL_UNSIGNED_BYTE, &[102]),
        vec![[0.4, 0.4, 0.4, 1.0]]
    );
}

#[test]
fn unpack_packed_types() {
    let (b, s, i) = (
        |v: u8| vec![v],
        |v: u16| v.to_ne_bytes().to_vec(),
        |v: u32| v.to_ne_bytes().to_vec(),
    );
    // One case a row: type, pixel, format, the colour it unpacks to.
    #[rustfmt::skip]
    let cases = [
        (GL_UNSIGNED_BYTE_3_3_2, b(0b111_000_01), GL_RGB, [1.0, 0.0, 1.0 / 3.0, 1.0]),
        (GL_UNSIGNED_BYTE_2_3_3_REV, b(0b01_000_111), GL_RGB, [1.0, 0.0, 1.0 / 3.0, 1.0]),
        (GL_UNSIGNED_SHORT_5_6_5, s(0xF800), GL_RGB, [1.0, 0.0, 0.0, 1.0]),
        (GL_UNSIGNED_SHORT_5_6_5_REV, s(0xF800), GL_RGB, [0.0, 0.0, 1.0, 1.0]),
        (GL_UNSIGNED_SHORT_4_4_4_4, s(0xF00F), GL_RGBA, [1.0, 0.0, 0.0, 1.0]),
        (GL_UNSIGNED_SHORT_4_4_4_4_REV, s(0x0F0F), GL_RGBA, [1.0, 0.0, 1.0, 0.0]),
        (GL_UNSIGNED_SHORT_5_5_5_1, s(0x0001), GL_BGRA, [0.0, 0.0, 0.0, 1.0]),
        (GL_UNSIGNED_SHORT_1_5_5_5_REV, s(0x801F), GL_BGRA, [0.0, 0.0, 1.0, 1.0]),
        (GL_UNSIGNED_INT_8_8_8_8, i(0xFF000033), GL_RGBA, [1.0, 0.0, 0.0, 0.2]),
        (GL_UNSIGNED_INT_8_8_8_8_REV, i(0xFF000033), GL_RGBA, [0.2, 0.0, 0.0, 1.0]),
        (GL_UNSIGNED_INT_10_10_10_2, i(0xFFC00003), GL_RGBA, [1.0, 0.0, 0.0, 1.0]),
        (GL_UNSIGNED_INT_2_10_10_10_REV, i(0xC00003FF), GL_BGRA, [0.0, 0.0, 1.0, 1.0]),
    ];
    for (ty, raw, format, want) in cases {
        assert_eq!(colors(format, ty, &raw)[0], want, "type {ty:#x}");
    }
}

#[test]
fn unpack_swap_bytes_and_scalar_groups() {
    let m = PixelStoreModes {
        swap_bytes: true,
        ..modes1()
    };
    let l = lay(&m, GL_RED, GL_UNSIGNED_SHORT, 1, 1);
    // Memory holds [0xFF, 0x00]; with SWAP_BYTES the element is read from [0x00, 0xFF].
    let Some(Groups::Color(c)) = unpack(&l, &[0xFF, 0x00]) else {
        panic!()
    };
    let expect = u16::from_ne_bytes([0x00, 0xFF]) as f32 / 65535.0;
    assert_eq!(c[0][0], expect);
    let l = lay(&modes1(), GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 2, 1);
    let data = [u32::MAX.to_ne_bytes(), 0u32.to_ne_bytes()].concat();
    assert_eq!(unpack(&l, &data), Some(Groups::Depth(vec![1.0, 0.0])));
    let l = lay(&modes1(), GL_STENCIL_INDEX, GL_BYTE, 2, 1);
    assert_eq!(unpack(&l, &[0xFF, 7]), Some(Groups::Index(vec![-1.0, 7.0])));
    let l = lay(&modes1(), GL_COLOR_INDEX, GL_BITMAP, 10, 1);
    let Groups::Index(b) = unpack(&l, &[0b1010_0000, 0b0100_0000]).unwrap() else {
        panic!()
    };
    assert_eq!(b, vec![1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
}

#[test]
fn pack_types_per_table_4_6() {
    let c = [1.0, 0.0, 0.2, 0.5];
    assert_eq!(
        packed(GL_RGBA, GL_UNSIGNED_BYTE, c, 5),
        vec![255, 0, 51, 128, 0xAA]
    );
    assert_eq!(
        packed(GL_BGR, GL_UNSIGNED_BYTE, c, 4),
        vec![51, 0, 255, 0xAA]
    );
    assert_eq!(packed(GL_RGBA, GL_BYTE, c, 4), vec![127, 0, 25, 63]);
    // L = R + G + B, clamped.
    assert_eq!(packed(GL_LUMINANCE, GL_UNSIGNED_BYTE, c, 1), vec![255]);
    assert_eq!(
        packed(
            GL_LUMINANCE_ALPHA,
            GL_UNSIGNED_BYTE,
            [0.1, 0.1, 0.2, 0.0],
            2
        ),
        vec![102, 0]
    );
    assert_eq!(
        packed(GL_ALPHA, GL_UNSIGNED_SHORT, c, 2),
        32768u16.to_ne_bytes().to_vec()
    );
    assert_eq!(
        packed(GL_RED, GL_UNSIGNED_INT, c, 4),
        u32::MAX.to_ne_bytes().to_vec()
    );
    assert_eq!(
        packed(GL_RED, GL_INT, c, 4),
        i32::MAX.to_ne_bytes().to_vec()
    );
    assert_eq!(
        packed(GL_RED, GL_SHORT, c, 2),
        32767i16.to_ne_bytes().to_vec()
    );
    assert_eq!(
        packed(GL_BLUE, GL_FLOAT, [0.0, 0.0, 3.0, 0.0], 4),
        1.0f32.to_ne_bytes().to_vec()
    );
    assert_eq!(
        packed(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, c, 2),
        0xF806u16.to_ne_bytes().to_vec()
    );
    assert_eq!(
        packed(GL_RGB, GL_UNSIGNED_BYTE_3_3_2, c, 1),
        vec![0b111_000_01]
    );
    assert_eq!(
        packed(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, c, 4),
        0x80FF0033u32.to_ne_bytes().to_vec()
    );
    assert_eq!(
        packed(GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, c, 2),
        (0x8000u16 | 0x1800 | 31).to_ne_bytes().to_vec()
    );
}

#[test]
fn pack_unpack_round_trip_every_valid_pair() {
    let formats = [
        GL_RED,
        GL_GREEN,
        GL_BLUE,
        GL_ALPHA,
        GL_RGB,
        GL_RGBA,
        GL_BGR,
        GL_BGRA,
        GL_LUMINANCE,
        GL_LUMINANCE_ALPHA,
        GL_ABGR_EXT,
    ];
    let types = [
        GL_UNSIGNED_BYTE,
        GL_BYTE,
        GL_UNSIGNED_SHORT,
        GL_SHORT,
        GL_UNSIGNED_INT,
        GL_INT,
        GL_FLOAT,
        GL_UNSIGNED_BYTE_3_3_2,
        GL_UNSIGNED_BYTE_2_3_3_REV,
        GL_UNSIGNED_SHORT_5_6_5,
        GL_UNSIGNED_SHORT_5_6_5_REV,
        GL_UNSIGNED_SHORT_4_4_4_4,
        GL_UNSIGNED_SHORT_4_4_4_4_REV,
        GL_UNSIGNED_SHORT_5_5_5_1,
        GL_UNSIGNED_SHORT_1_5_5_5_REV,
        GL_UNSIGNED_INT_8_8_8_8,
        GL_UNSIGNED_INT_8_8_8_8_REV,
        GL_UNSIGNED_INT_10_10_10_2,
        GL_UNSIGNED_INT_2_10_10_10_REV,
    ];
    let mut checked = 0;
    for &f in &formats {
        for &t in &types {
            let Ok(desc) = PixelDesc::new(f, t) else {
                continue;
            };
            for swap in [false, true] {
                let m = PixelStoreModes {
                    swap_bytes: swap,
                    alignment: 8,
                    ..Default::default()
                };
                let l = Layout::new(&m, desc, 3, 2, 1, false).unwrap();
                // Values exactly representable in 1 bit per channel: 0 or 1 (L: 0 or 1/3s).
                let src: Vec<[f32; 4]> = (0..6)
                    .map(|i| [(i & 1) as f32, 0.0, ((i >> 1) & 1) as f32, 1.0])
                    .collect();
                let mut buf = vec![0u8; l.size()];
                pack(&l, &mut buf, &Groups::Color(src.clone()));
                let Groups::Color(back) = unpack(&l, &buf).unwrap() else {
                    panic!()
                };
                for (s, b) in src.iter().zip(&back) {
                    let mut want = [0.0, 0.0, 0.0, 1.0];
                    for &ch in desc.format.channels() {
                        if ch == super::format::LUM {
                            let l = (s[0] + s[1] + s[2]).min(1.0);
                            want[0] = l;
                            want[1] = l;
                            want[2] = l;
                        } else {
                            want[ch as usize] = s[ch as usize];
                        }
                    }
                    // Signed types cannot hold exactly 0 ((2c+1)/255); allow their step.
                    let tol = if matches!(t, GL_BYTE) { 0.005 } else { 1e-4 };
                    assert!(
                        want.iter().zip(b).all(|(w, g)| (w - g).abs() < tol),
                        "{f:#x} {t:#x} swap {swap}: {s:?} -> {b:?}"
                    );
                }
                checked += 1;
            }
        }
    }
    // 11 formats x 7 plain types, 4 RGB packed types, 8 RGBA/BGRA packed types x 2, and 4
    // 4_4_4_4/8_8_8_8 types with ABGR.
    assert_eq!(checked, 2 * (11 * 7 + 4 + 8 * 2 + 4));
    assert!(close(
        colors(GL_RGB, GL_UNSIGNED_BYTE, &[0, 0, 0])[0],
        [0.0, 0.0, 0.0, 1.0]
    ));
}

#[test]
fn pack_indices_and_depth() {
    let l = lay(&modes1(), GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, 2, 1);
    let mut out = vec![0u8; 2];
    pack(&l, &mut out, &Groups::Index(vec![257.0, 3.0]));
    assert_eq!(out, vec![1, 3]);
    let l = lay(&modes1(), GL_STENCIL_INDEX, GL_BITMAP, 3, 1);
    let mut out = vec![0xFFu8];
    pack(&l, &mut out, &Groups::Index(vec![1.0, 0.0, 1.0]));
    assert_eq!(out, vec![0b1011_1111]);
    let l = lay(&modes1(), GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, 2, 1);
    let mut out = vec![0u8; 4];
    pack(&l, &mut out, &Groups::Depth(vec![1.5, 0.5]));
    assert_eq!(
        out,
        [65535u16.to_ne_bytes(), 32768u16.to_ne_bytes()].concat()
    );
}
