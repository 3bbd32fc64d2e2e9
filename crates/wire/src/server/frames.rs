//! Frames going out: per context or surface, the last frame sent (what the client's image
//! holds), and the next frame as the tiles that changed since, encoded straight into the
//! framed `ServerMessage::Frame` (`frame_codec`). The two images are kept and swapped, so a
//! frame reuses the memory of the one before the last (no allocation and page faults of a
//! whole frame each time).

use gl::framebuffer::ColorBuffer;
use gl::SharedFramebuffer;

use super::contexts::Refusal;
use crate::error::WireError;
use crate::frame_codec::encode_frame;
use crate::message::{error_code, FrameBuffer, ServerMessage};
use crate::tiles::Image;

/// An answer on its way to the client: a message, or one encoded already (a frame).
#[derive(Debug)]
pub(crate) enum Outgoing {
    Message(ServerMessage),
    Encoded(Vec<u8>),
}

/// The last frame sent, and the memory of the one before it.
#[derive(Debug, Default)]
pub(crate) struct FrameState {
    last: Option<Image>,
    spare: Image,
}

impl FrameState {
    /// Forgets the last frame: the next one sends every tile (a new size or framebuffer).
    pub(crate) fn reset(&mut self) {
        if let Some(l) = self.last.take() {
            self.spare = l;
        }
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
        let mut img = std::mem::take(&mut self.spare);
        read_fb_into(fb, buffer, &mut img);
        let framed = encode_frame(seq, self.last.as_ref(), &img, raw);
        if let Some(l) = self.last.replace(img) {
            self.spare = l;
        }
        match framed {
            Ok(bytes) => Ok(Outgoing::Encoded(bytes)),
            Err(WireError::TooLarge(n)) => Err((
                error_code::SERVER,
                format!("answer of {n} bytes exceeds the message limit"),
            )),
            Err(e) => Err((error_code::SERVER, e.to_string())),
        }
    }
}

/// Reads `buffer` of `fb` (with no rendering pending) into `img` as RGBA8, rows bottom to top,
/// reusing `img`'s memory.
pub(crate) fn read_fb_into(fb: &SharedFramebuffer, buffer: FrameBuffer, img: &mut Image) {
    let fb = fb.lock().unwrap_or_else(|e| e.into_inner());
    let (width, height) = (fb.width(), fb.height());
    let stride = width as usize * 4;
    img.width = width;
    img.height = height;
    img.pixels.resize(stride * height as usize, 0);
    let which = match buffer {
        FrameBuffer::Front => ColorBuffer::Front,
        FrameBuffer::Back => ColorBuffer::Back,
    };
    fb.read_rgba8(which, 0, 0, width, height, &mut img.pixels, stride);
}
