//! The immediate-mode attribute commands — glVertex, glColor, glNormal, glTexCoord, most of a
//! remote immediate-mode stream — encoded and decoded by hand, byte for byte as postcard does
//! (`docs/WIRE.md`: the variant index as a varint, then the fields in order; an f32 as its four
//! little-endian bytes, a u32 as a varint). serde's generic path over the 184-variant `Command`
//! costs several times more per command on both sides (a third of a remote immediate-mode
//! client's time, and of the server's). The tests below check every byte against postcard.

use std::sync::OnceLock;

use gl::command::COMMAND_NAMES;
use gl::Command;

/// One attribute command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Attrib {
    Vertex([f32; 4]),
    Color([f32; 4]),
    Normal([f32; 3]),
    TexCoord(u32, [f32; 4]),
}

impl Attrib {
    /// The command it is.
    pub fn command(self) -> Command {
        match self {
            Attrib::Vertex(v) => Command::Vertex { v },
            Attrib::Color(c) => Command::Color { c },
            Attrib::Normal(n) => Command::Normal { n },
            Attrib::TexCoord(unit, t) => Command::TexCoord { unit, t },
        }
    }
}

/// The variant indices, each one varint byte (None, and no fast path, if one were not).
struct Tags {
    vertex: u8,
    color: u8,
    normal: u8,
    tex_coord: u8,
}

#[inline]
fn tags() -> Option<&'static Tags> {
    static TAGS: OnceLock<Option<Tags>> = OnceLock::new();
    TAGS.get_or_init(|| {
        let tag = |name: &str| {
            let i = COMMAND_NAMES.iter().position(|n| *n == name)?;
            u8::try_from(i).ok().filter(|&i| i < 0x80)
        };
        Some(Tags {
            vertex: tag("Vertex")?,
            color: tag("Color")?,
            normal: tag("Normal")?,
            tex_coord: tag("TexCoord")?,
        })
    })
    .as_ref()
}

/// Writes the floats of `v` at `buf[at..]`; the index after them.
#[inline(always)]
fn put_floats<const N: usize>(buf: &mut [u8; 22], at: usize, v: &[f32; N]) -> usize {
    for (i, f) in v.iter().enumerate() {
        buf[at + 4 * i..at + 4 * i + 4].copy_from_slice(&f.to_le_bytes());
    }
    at + 4 * N
}

/// Appends `tag` and the (at most 4) floats `v`: the bytes are put together in two registers
/// and appended as 24, the unused tail cut off again. Two stores of constant size, where
/// assembling the bytes in a stack buffer at odd offsets and copying it out (memmove of a
/// variable length, or a wide load of narrow stores, which the CPU cannot forward) took most
/// of a remote immediate-mode client's time per command.
#[inline(always)]
fn put_tagged<const N: usize>(out: &mut Vec<u8>, tag: u8, v: &[f32; N]) {
    let (mut lo, mut hi) = (u128::from(tag), 0u64);
    for (i, f) in v.iter().enumerate() {
        let shift = 8 + 32 * i as u32;
        lo |= u128::from(f.to_bits()) << shift;
        if shift > 96 {
            hi |= u64::from(f.to_bits() >> (128 - shift));
        }
    }
    let mut b = [0u8; 24];
    b[..16].copy_from_slice(&lo.to_le_bytes());
    b[16..].copy_from_slice(&hi.to_le_bytes());
    out.extend_from_slice(&b);
    out.truncate(out.len() - (24 - (1 + 4 * N)));
}

/// Appends the encoding of `a` (what `postcard` gives for `a.command()`), built on the stack
/// and appended at once.
#[inline]
pub fn encode(out: &mut Vec<u8>, a: Attrib) {
    let Some(t) = tags() else {
        // Unreachable with today's table (checked by a test); correct anyway.
        let _ = postcard::serialize_with_flavor(&a.command(), crate::batch::Append(out));
        return;
    };
    match a {
        Attrib::Vertex(v) => put_tagged(out, t.vertex, &v),
        Attrib::Color(c) => put_tagged(out, t.color, &c),
        Attrib::Normal(n) => put_tagged(out, t.normal, &n),
        Attrib::TexCoord(mut unit, tc) => {
            // Tag (1) + unit varint (at most 5) + 4 floats (16), built on the stack.
            let mut buf = [0u8; 22];
            buf[0] = t.tex_coord;
            let mut at = 1;
            while unit >= 0x80 {
                buf[at] = (unit as u8) | 0x80;
                unit >>= 7;
                at += 1;
            }
            buf[at] = unit as u8;
            let n = put_floats(&mut buf, at + 1, &tc);
            out.extend_from_slice(&buf);
            out.truncate(out.len() - (buf.len() - n));
        }
    }
}

fn read_floats<const N: usize>(b: &[u8]) -> Option<[f32; N]> {
    let b = b.get(..4 * N)?;
    let mut v = [0.0; N];
    for (f, c) in v.iter_mut().zip(b.chunks_exact(4)) {
        *f = f32::from_le_bytes([c[0], c[1], c[2], c[3]]);
    }
    Some(v)
}

/// A u32 varint at the start of `b`, and its length (None: not a valid u32 varint).
fn read_varint(b: &[u8]) -> Option<(u32, usize)> {
    let mut v: u64 = 0;
    for (i, &byte) in b.iter().enumerate().take(5) {
        v |= u64::from(byte & 0x7F) << (7 * i);
        if byte & 0x80 == 0 {
            return u32::try_from(v).ok().map(|v| (v, i + 1));
        }
    }
    None
}

/// The attribute command `b` starts with, and the bytes it took; None when `b` starts with
/// another command (or a malformed one, which the generic decoder then reports).
#[inline]
pub fn decode(b: &[u8]) -> Option<(Attrib, usize)> {
    let t = tags()?;
    let (&tag, rest) = b.split_first()?;
    if tag == t.vertex {
        Some((Attrib::Vertex(read_floats(rest)?), 17))
    } else if tag == t.color {
        Some((Attrib::Color(read_floats(rest)?), 17))
    } else if tag == t.normal {
        Some((Attrib::Normal(read_floats(rest)?), 13))
    } else if tag == t.tex_coord {
        let (unit, n) = read_varint(rest)?;
        Some((Attrib::TexCoord(unit, read_floats(&rest[n..])?), 1 + n + 16))
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn attrib() -> impl Strategy<Value = Attrib> {
        let f = any::<f32>();
        prop_oneof![
            prop::array::uniform4(f).prop_map(Attrib::Vertex),
            prop::array::uniform4(f).prop_map(Attrib::Color),
            prop::array::uniform3(f).prop_map(Attrib::Normal),
            (any::<u32>(), prop::array::uniform4(f)).prop_map(|(u, t)| Attrib::TexCoord(u, t)),
        ]
    }

    #[test]
    fn the_table_has_one_byte_tags() {
        assert!(tags().is_some());
    }

    proptest! {
        #[test]
        fn encodings_are_postcards_and_decode_back(a in attrib()) {
            let mut out = Vec::new();
            encode(&mut out, a);
            prop_assert_eq!(&out, &postcard::to_allocvec(&a.command()).unwrap());
            let (back, used) = decode(&out).unwrap();
            prop_assert_eq!(used, out.len());
            let mut again = Vec::new();
            encode(&mut again, back);
            prop_assert_eq!(again, out.clone());
            // Truncated: not decoded here (the generic decoder reports it).
            prop_assert!(decode(&out[..out.len() - 1]).is_none());
        }
    }

    #[test]
    fn other_commands_are_left_to_postcard() {
        let other = postcard::to_allocvec(&Command::Enable { cap: 0x0B71 }).unwrap();
        assert!(decode(&other).is_none());
        assert!(decode(&[]).is_none());
    }
}
