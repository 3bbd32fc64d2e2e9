//! Frames going out: per context or surface, what the client's image holds of each 64x64
//! tile (the last frame sent), and the next frame as the tiles that changed since, encoded
//! straight into the framed `ServerMessage::Frame` — the bytes `frame_codec::encode_frame`
//! makes of the whole image read back (`Framebuffer::read_rgba8`) and the last one, which the
//! tests check.
//!
//! Why per tile, from the framebuffer's own tiles (which are the frame's tiles: 64x64 from
//! the lower-left corner, in the same order): a tile still holding a deferred clear
//! (`tile::Run::Fill`, a frame's background) of the value the client has is neither read nor
//! compared, and a drawn tile is compared and copied from its own storage, once, without a
//! read-back of the whole frame into an image first.

use gl::framebuffer::{ColorBuffer, Run, Tile, TILE_SIZE};
use gl::{Framebuffer, SharedFramebuffer};

use super::contexts::Refusal;
use crate::error::WireError;
use crate::frame_codec::FrameWriter;
use crate::message::{error_code, FrameBuffer, ServerMessage};

/// An answer on its way to the client: a message, or one encoded already (a frame).
#[derive(Debug)]
pub(crate) enum Outgoing {
    Message(ServerMessage),
    Encoded(Vec<u8>),
}

/// What the client holds of one tile: framebuffer words with the alpha fill applied (as
/// `read_rgba8` gives them).
#[derive(Debug)]
enum Shown {
    /// Nothing known (never sent).
    Unknown,
    /// Every pixel is this word.
    Fill(u32),
    /// The tile's `w * h` words, rows bottom to top.
    Data(Vec<u32>),
}

/// The tiles of the last frame sent, for a framebuffer of `size`.
#[derive(Debug, Default)]
pub(crate) struct FrameState {
    size: (u32, u32),
    shown: Vec<Shown>,
}

impl FrameState {
    /// Forgets the last frame: the next one sends every tile (a new size or framebuffer).
    pub(crate) fn reset(&mut self) {
        self.shown.clear();
    }

    /// The frame of `buffer` of `fb` (its rendering finished) answering `seq`, as the tiles
    /// that changed since the last one (raw ones when `raw`); it becomes the last frame.
    pub(crate) fn next(
        &mut self,
        fb: &SharedFramebuffer,
        buffer: FrameBuffer,
        seq: u32,
        raw: bool,
    ) -> Result<Outgoing, Refusal> {
        let fb = fb.lock().unwrap_or_else(|e| e.into_inner());
        match self.encode(&fb, buffer, seq, raw) {
            Ok(bytes) => Ok(Outgoing::Encoded(bytes)),
            Err(WireError::TooLarge(n)) => Err((
                error_code::SERVER,
                format!("answer of {n} bytes exceeds the message limit"),
            )),
            Err(e) => Err((error_code::SERVER, e.to_string())),
        }
    }

    fn encode(
        &mut self,
        fb: &Framebuffer,
        buffer: FrameBuffer,
        seq: u32,
        raw: bool,
    ) -> crate::Result<Vec<u8>> {
        let b = match buffer {
            FrameBuffer::Front => ColorBuffer::Front,
            FrameBuffer::Back => ColorBuffer::Back,
        }
        .index();
        let size = (fb.width(), fb.height());
        let tiles = fb.tiles();
        if self.size != size || self.shown.len() != tiles.len() {
            self.size = size;
            self.shown.clear();
            self.shown.resize_with(tiles.len(), || Shown::Unknown);
        }
        let fill = fb.alpha_fill();
        let changed: Vec<usize> = tiles
            .iter()
            .zip(&mut self.shown)
            .enumerate()
            .filter_map(|(i, (t, shown))| update(shown, t, b, fill).then_some(i))
            .collect();
        let data: usize = changed
            .iter()
            .map(|&i| (tiles[i].w * tiles[i].h * 4) as usize)
            .sum();
        let mut frame = FrameWriter::new(seq, size, changed.len(), raw, data);
        for i in changed {
            let t = &tiles[i];
            let n = (t.w * t.h * 4) as usize;
            let rect = (t.x0 as u32, t.y0 as u32, t.w, t.h);
            frame.tile(rect, |out| put_words(out, &self.shown[i], n));
        }
        frame.finish().inspect_err(|_| self.reset())
    }
}

/// Appends the bytes of what `shown` holds (`n` bytes: its `w * h` words).
fn put_words(out: &mut Vec<u8>, shown: &Shown, n: usize) {
    match shown {
        Shown::Fill(v) => {
            let px = v.to_le_bytes();
            out.extend(std::iter::repeat_n(px, n / 4).flatten());
        }
        Shown::Data(words) => {
            let mut row = [0u8; 4 * TILE_SIZE];
            for chunk in words.chunks(TILE_SIZE) {
                for (c, w) in row.chunks_exact_mut(4).zip(chunk) {
                    c.copy_from_slice(&w.to_le_bytes());
                }
                out.extend_from_slice(&row[..4 * chunk.len()]);
            }
        }
        Shown::Unknown => {}
    }
}

/// The `h` rows of `w` words of a tile's storage `d` (rows TILE_SIZE apart).
fn rows(d: &[u32], w: usize, h: usize) -> impl Iterator<Item = &[u32]> {
    d.chunks(TILE_SIZE)
        .take(h)
        .map(move |r| &r[..w.min(r.len())])
}

/// Brings `shown` up to date with colour buffer `b` of tile `t` (words or'ed with `fill`);
/// true when it changed (the tile is to be sent).
fn update(shown: &mut Shown, t: &Tile, b: usize, fill: u32) -> bool {
    let (w, h) = (t.w as usize, t.h as usize);
    let rows = |d| rows(d, w, h);
    match (t.color_view(b), &mut *shown) {
        (Run::Fill(v, _), Shown::Fill(s)) if v | fill == *s => false,
        (Run::Fill(v, _), Shown::Data(d)) if d.iter().all(|&x| x == v | fill) => {
            *shown = Shown::Fill(v | fill);
            false
        }
        (Run::Fill(v, _), _) => {
            *shown = Shown::Fill(v | fill);
            true
        }
        (Run::Data(d), Shown::Fill(s)) if rows(d).flatten().all(|&x| x | fill == *s) => false,
        (Run::Data(d), Shown::Data(last)) if last.len() == w * h => {
            // Or-ed differences over each row: no early exit, so it vectorises.
            let same = rows(d).zip(last.chunks(w.max(1))).all(|(r, l)| {
                r.iter()
                    .zip(l)
                    .fold(0, |acc, (&a, &b)| acc | ((a | fill) ^ b))
                    == 0
            });
            if !same {
                for (r, l) in rows(d).zip(last.chunks_mut(w.max(1))) {
                    for (o, &a) in l.iter_mut().zip(r) {
                        *o = a | fill;
                    }
                }
            }
            !same
        }
        (Run::Data(d), _) => {
            *shown = Shown::Data(rows(d).flatten().map(|&a| a | fill).collect());
            true
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame_codec::encode_frame;
    use crate::tiles::Image;
    use gl::framebuffer::clear::ClearValues;
    use gl::FramebufferConfig;
    use proptest::prelude::*;

    /// The whole image as the old path read it.
    fn read(fb: &Framebuffer, b: ColorBuffer) -> Image {
        let (w, h) = (fb.width(), fb.height());
        let mut pixels = vec![0; (w * h * 4) as usize];
        fb.read_rgba8(b, 0, 0, w, h, &mut pixels, w as usize * 4);
        Image {
            width: w,
            height: h,
            pixels,
        }
    }

    #[derive(Clone, Debug)]
    enum Op {
        /// Clear a rectangle to a colour.
        Clear([i32; 4], u32),
        /// Write a rectangle of one colour.
        Paint(i32, i32, u32, u32, [u8; 4]),
        Swap,
        Resize(u32, u32),
    }

    fn op() -> impl Strategy<Value = Op> {
        prop_oneof![
            (0i32..200, 0i32..150, 1i32..220, 1i32..160, any::<u32>())
                .prop_map(|(x, y, w, h, c)| Op::Clear([x, y, x + w, y + h], c)),
            // Most clears are of the whole frame, to one of two colours.
            (0u32..2).prop_map(|c| Op::Clear([0, 0, 1 << 14, 1 << 14], 0x11223344 * (c + 1))),
            (0i32..200, 0i32..150, 1u32..70, 1u32..70, any::<[u8; 4]>())
                .prop_map(|(x, y, w, h, c)| Op::Paint(x, y, w, h, c)),
            Just(Op::Swap),
            (1u32..200, 1u32..150).prop_map(|(w, h)| Op::Resize(w, h)),
        ]
    }

    proptest! {
        #[test]
        fn frames_from_tiles_are_the_frames_of_the_read_image(
            ops in proptest::collection::vec((op(), any::<bool>()), 1..24),
            alpha: bool, double: bool, raw: bool, back: bool,
        ) {
            let mut fb = Framebuffer::new(FramebufferConfig {
                width: 150,
                height: 130,
                alpha_bits: if alpha { 8 } else { 0 },
                double_buffered: double,
                ..FramebufferConfig::default()
            });
            let buffer = if back && double { FrameBuffer::Back } else { FrameBuffer::Front };
            let which = if back && double { ColorBuffer::Back } else { ColorBuffer::Front };
            let mut state = FrameState::default();
            let mut last: Option<Image> = None;
            for (seq, (op, frame)) in ops.into_iter().enumerate() {
                match op {
                    Op::Clear(rect, c) => fb.clear(rect, &ClearValues {
                        color: Some((c, u32::MAX, [true, double])),
                        ..ClearValues::default()
                    }),
                    Op::Paint(x, y, w, h, c) => {
                        let px: Vec<u8> = std::iter::repeat_n(c, (w * h) as usize).flatten().collect();
                        fb.write_rgba8(which, x, y, w, h, &px, w as usize * 4);
                    }
                    Op::Swap if double => fb.swap_buffers(),
                    Op::Swap => {}
                    Op::Resize(w, h) => {
                        fb.resize(w, h);
                        state.reset();
                        last = None;
                    }
                }
                if !frame {
                    continue;
                }
                let img = read(&fb, which);
                let want = encode_frame(seq as u32, last.as_ref(), &img, raw).unwrap();
                let got = state.encode(&fb, buffer, seq as u32, raw).unwrap();
                prop_assert_eq!(got, want);
                last = Some(img);
            }
        }
    }
}
