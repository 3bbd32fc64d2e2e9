//! `ServerMessage::Frame` encoded straight from the images and decoded straight into the
//! client's image, byte for byte as postcard does (`docs/WIRE.md`: the variant index and the
//! integers as varints, a tile's data as its length and the bytes). A frame is most of what a
//! remote GLX program receives (a 300x300 glxgears frame is about 240 KB of changed tiles);
//! the generic path copied every tile's bytes twice more on each side (into a `Tile` of its
//! own, then into the message or out of it), and allocated each tile. Here the server writes a
//! changed tile's rows once, into the framed message, and the client copies them once, from
//! the payload into its image. The tests check the bytes against postcard and that both
//! decoders accept and refuse the same payloads.

use crate::error::{Result, WireError};
use crate::framing::MAX_MESSAGE;
use crate::message::TileEncoding;
use crate::tiles::{apply_tile, prepare, rects, tile_rows, Image};

/// `ServerMessage::Frame`'s variant index (checked against postcard by the tests).
pub(crate) const FRAME_TAG: u8 = 1;

fn put_varint(out: &mut Vec<u8>, mut v: u32) {
    while v >= 0x80 {
        out.push(v as u8 | 0x80);
        v >>= 7;
    }
    out.push(v as u8);
}

/// Writes one framed `ServerMessage::Frame`: the head, then each tile (its rectangle, its
/// encoding and its bytes, raw or LZ4-compressed), then the length prefix.
pub(crate) struct FrameWriter {
    out: Vec<u8>,
    raw: bool,
    scratch: Vec<u8>,
}

impl FrameWriter {
    /// A frame of `size` answering `seq` with `count` tiles holding `data` bytes in all.
    pub(crate) fn new(seq: u32, size: (u32, u32), count: usize, raw: bool, data: usize) -> Self {
        // Raw tiles take exactly their bytes and at most 13 of header; LZ4 ones usually less.
        let mut out = Vec::with_capacity(24 + if raw { data + 13 * count } else { 0 });
        out.extend_from_slice(&[0; 4]);
        out.push(FRAME_TAG);
        for v in [seq, size.0, size.1, count as u32] {
            put_varint(&mut out, v);
        }
        FrameWriter {
            out,
            raw,
            scratch: Vec::new(),
        }
    }

    /// Appends the tile (x, y, w, h), whose `w * h * 4` bytes `bytes` appends to the vector
    /// it is given.
    pub(crate) fn tile(
        &mut self,
        (x, y, w, h): (u32, u32, u32, u32),
        bytes: impl FnOnce(&mut Vec<u8>),
    ) {
        for v in [x, y, w, h] {
            put_varint(&mut self.out, v);
        }
        if self.raw {
            self.out.push(TileEncoding::Raw as u8);
            put_varint(&mut self.out, w * h * 4);
            bytes(&mut self.out);
        } else {
            self.scratch.clear();
            bytes(&mut self.scratch);
            let packed = lz4_flex::block::compress(&self.scratch);
            self.out.push(TileEncoding::Lz4 as u8);
            put_varint(&mut self.out, packed.len() as u32);
            self.out.extend_from_slice(&packed);
        }
    }

    /// The framed message; an error when the payload exceeds MAX_MESSAGE.
    pub(crate) fn finish(mut self) -> Result<Vec<u8>> {
        let len = self.out.len() - 4;
        if len > MAX_MESSAGE as usize {
            return Err(WireError::TooLarge(len as u64));
        }
        self.out[..4].copy_from_slice(&(len as u32).to_le_bytes());
        Ok(self.out)
    }
}

/// The whole framed message (length prefix and payload) of `ServerMessage::Frame { seq,
/// width, height, tiles }` with `tiles = tiles::changed_tiles(last, new, raw)`, the bytes
/// `framing::encode` makes of it (the server sends frames made from its framebuffer's tiles,
/// `server/frames.rs`, which its tests check against this).
pub fn encode_frame(seq: u32, last: Option<&Image>, new: &Image, raw: bool) -> Result<Vec<u8>> {
    let last = last.filter(|l| l.width == new.width && l.height == new.height);
    let changed: Vec<_> = rects(new.width, new.height)
        .filter(|&(x, y, w, h)| {
            !last.is_some_and(|l| tile_rows(l, x, y, w, h).eq(tile_rows(new, x, y, w, h)))
        })
        .collect();
    let data: usize = changed
        .iter()
        .map(|&(_, _, w, h)| (w * h * 4) as usize)
        .sum();
    let mut frame = FrameWriter::new(seq, (new.width, new.height), changed.len(), raw, data);
    for (x, y, w, h) in changed {
        frame.tile((x, y, w, h), |out| {
            tile_rows(new, x, y, w, h).for_each(|r| out.extend_from_slice(r))
        });
    }
    frame.finish()
}

/// A payload being read: what is left of it.
struct Cursor<'a>(&'a [u8]);

impl<'a> Cursor<'a> {
    fn malformed() -> WireError {
        WireError::Protocol("malformed frame message".into())
    }

    /// A u32 varint, as postcard reads one (at most 5 bytes, no value above u32::MAX).
    fn varint(&mut self) -> Result<u32> {
        let mut v: u64 = 0;
        for i in 0..5 {
            let (&byte, rest) = self.0.split_first().ok_or_else(Self::malformed)?;
            self.0 = rest;
            v |= u64::from(byte & 0x7F) << (7 * i);
            if byte & 0x80 == 0 {
                return u32::try_from(v).map_err(|_| Self::malformed());
            }
        }
        Err(Self::malformed())
    }

    fn bytes(&mut self, n: usize) -> Result<&'a [u8]> {
        if n > self.0.len() {
            return Err(Self::malformed());
        }
        let (b, rest) = self.0.split_at(n);
        self.0 = rest;
        Ok(b)
    }
}

/// A tile's rectangle: x, y (from the bottom), width, height.
pub type Rect = (u32, u32, u32, u32);

/// If `payload` is a `ServerMessage::Frame`: writes its tiles into `img` as
/// `tiles::apply` does, their rectangles into `changed` (cleared first), and returns its
/// sequence number and how many tiles it had. Ok(None):
/// another message, for postcard to decode. A payload postcard would refuse, or whose tiles
/// `apply` would, is an error here too (`img` is then part-written: the connection is over).
pub fn apply_frame(
    payload: &[u8],
    img: &mut Image,
    changed: &mut Vec<Rect>,
) -> Result<Option<(u32, usize)>> {
    changed.clear();
    let mut c = Cursor(payload);
    if c.varint().ok() != Some(FRAME_TAG.into()) {
        return Ok(None);
    }
    let seq = c.varint()?;
    let (width, height) = (c.varint()?, c.varint()?);
    let count = c.varint()? as usize;
    let mut tiles = Vec::with_capacity(count.min(payload.len() / 7));
    for _ in 0..count {
        let rect = (c.varint()?, c.varint()?, c.varint()?, c.varint()?);
        let encoding = match c.varint()? {
            0 => TileEncoding::Lz4,
            1 => TileEncoding::Raw,
            _ => return Err(Cursor::malformed()),
        };
        let len = c.varint()? as usize;
        tiles.push((rect, encoding, c.bytes(len)?));
    }
    if !c.0.is_empty() {
        return Err(WireError::TrailingBytes(c.0.len()));
    }
    prepare(img, width, height)?;
    let mut scratch = Vec::new();
    for (rect, encoding, data) in tiles {
        apply_tile(img, rect, encoding, data, &mut scratch)?;
        changed.push(rect);
    }
    Ok(Some((seq, count)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framing::{decode, encode};
    use crate::message::{ServerMessage, Tile};
    use crate::tiles::{apply, changed_tiles};
    use gl::Reply;
    use proptest::prelude::*;

    /// An image whose pixels come from `seed`.
    fn image(w: u32, h: u32, seed: u8) -> Image {
        let pixels = (0..w * h * 4)
            .map(|i| (i as u8).wrapping_mul(seed | 1).wrapping_add(seed))
            .collect();
        Image {
            width: w,
            height: h,
            pixels,
        }
    }

    fn postcard_frame(seq: u32, last: Option<&Image>, new: &Image, raw: bool) -> Vec<u8> {
        encode(&ServerMessage::Frame {
            seq,
            width: new.width,
            height: new.height,
            tiles: changed_tiles(last, new, raw),
        })
        .unwrap()
    }

    /// What postcard's decoder and `tiles::apply` make of `payload`: the image and (seq,
    /// tiles), or None for an error, or Some(None) for another message.
    fn generic(payload: &[u8], img: &Image) -> Option<Option<(Image, u32, usize)>> {
        match decode::<ServerMessage>(payload) {
            Ok(ServerMessage::Frame {
                seq,
                width,
                height,
                tiles,
            }) => {
                let mut img = img.clone();
                apply(&mut img, width, height, &tiles).ok()?;
                Some(Some((img, seq, tiles.len())))
            }
            Ok(_) => Some(None),
            Err(_) => None,
        }
    }

    fn in_place(payload: &[u8], img: &Image) -> Option<Option<(Image, u32, usize)>> {
        let mut img = img.clone();
        match apply_frame(payload, &mut img, &mut Vec::new()) {
            Ok(Some((seq, n))) => Some(Some((img, seq, n))),
            Ok(None) => match decode::<ServerMessage>(payload) {
                Ok(_) => Some(None),
                Err(_) => None,
            },
            Err(_) => None,
        }
    }

    #[test]
    fn the_tag_is_postcards() {
        let m = ServerMessage::Frame {
            seq: 0,
            width: 1,
            height: 1,
            tiles: Vec::<Tile>::new(),
        };
        assert_eq!(encode(&m).unwrap()[4], FRAME_TAG);
        assert_eq!(TileEncoding::Raw as u8, 1);
    }

    #[test]
    fn other_messages_are_left_to_postcard() {
        let reply = encode(&ServerMessage::Reply {
            seq: 3,
            reply: Reply::None,
        })
        .unwrap();
        assert_eq!(
            apply_frame(&reply[4..], &mut Image::default(), &mut vec![(1, 2, 3, 4)]).unwrap(),
            None
        );
    }

    proptest! {
        #[test]
        fn frames_are_postcards_and_apply_the_same(
            w in 1u32..200, h in 1u32..140, seq: u32, raw: bool,
            last_kind in 0u8..3, seed: u8, changed_tile in 0usize..12,
        ) {
            let new = image(w, h, seed);
            // No last frame, one of another size, or the new one with one tile changed.
            let last = match last_kind {
                0 => None,
                1 => Some(image(w + 1, h, seed)),
                _ => {
                    let mut l = new.clone();
                    let (x, y, tw, th) = rects(w, h).nth(changed_tile % rects(w, h).count()).unwrap();
                    let i = ((y + th / 2) * w + x + tw / 2) as usize * 4;
                    l.pixels[i] ^= 0x5a;
                    Some(l)
                }
            };
            let ours = encode_frame(seq, last.as_ref(), &new, raw).unwrap();
            prop_assert_eq!(&ours, &postcard_frame(seq, last.as_ref(), &new, raw));
            let base = last.clone().unwrap_or_default();
            let got = in_place(&ours[4..], &base);
            prop_assert_eq!(&got, &generic(&ours[4..], &base));
            prop_assert_eq!(got.flatten().map(|(img, s, _)| (img, s)), Some((new, seq)));
        }

        #[test]
        fn damaged_frames_are_refused_alike(
            w in 1u32..100, h in 1u32..100, raw: bool, at in 0usize..4096, byte: u8,
            cut in 0usize..64,
        ) {
            let new = image(w, h, 7);
            let mut bytes = encode_frame(9, None, &new, raw).unwrap().split_off(4);
            let at = at % bytes.len();
            bytes[at] = byte;
            let cut = bytes.len() - cut.min(bytes.len());
            for payload in [&bytes[..], &bytes[..cut]] {
                prop_assert_eq!(in_place(payload, &Image::default()),
                    generic(payload, &Image::default()));
            }
        }
    }
}
