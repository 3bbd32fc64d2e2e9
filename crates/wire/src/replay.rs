//! Replaying a trace: its messages run, in order, through the very per-client context logic
//! `softgl serve` uses for a connection (`server::contexts`), so a replayed frame is what the
//! server would have sent for the live program, and that is what the live program showed.
//! Each `ReadFrame` becomes a [`Frame`]: the server's changed tiles applied to the previous
//! image of that context (as a remote client does), and the statistics of the messages since
//! that context's previous frame.
//!
//! What is counted, per context (messages name their context; `Goodbye` and the header count
//! only in the totals, and so does `DestroyContext`, as its context has no later frame):
//! - `commands`: the commands of `Batch`es plus one per `Request`;
//! - `bytes`: the trace bytes of the messages (frames with their 4-byte length prefix);
//! - `draw_calls`: commands that draw, as issued (a `CallList` counts once, whatever the list
//!   holds; a drawing command compiled into a list by `NewList`/`GL_COMPILE` counts too):
//!   `Begin`, `Rect`, `DrawArrays`, `DrawElements` (the C ABI turns glDrawRangeElements and
//!   glMultiDraw* into these, so each drawn range counts), `EvalMesh1`, `EvalMesh2`,
//!   `CallList`, `CallLists`, `Bitmap`, `DrawPixels`, `CopyPixels` — see [`is_draw_call`];
//! - `clears`: `Clear` commands, counted apart from draw calls.
//!
//! A trace ends at the end of its file (a program that crashed writes no `Goodbye`) or at
//! `Goodbye` (anything after it is not read). A message the server would refuse (an unknown
//! context, a bad size) is an error, as a frame cut short is; the frames before it were
//! already yielded.

use std::collections::HashMap;
use std::io::Read;
use std::panic::{catch_unwind, AssertUnwindSafe};

use gl::Command;

use crate::error::{Result, WireError};
use crate::frame_codec::apply_frame;
use crate::message::{error_code, ClientMessage, FrameBuffer};
use crate::server::contexts::Contexts;
use crate::server::frames::Outgoing;
use crate::tiles::Image;
use crate::trace::{TraceReader, TRACE_HEADER_LEN};

/// Counts of a span of a trace (see the module documentation for what each one is).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    pub commands: u64,
    pub bytes: u64,
    pub draw_calls: u64,
    pub clears: u64,
}

impl Stats {
    fn add(&mut self, o: &Stats) {
        self.commands += o.commands;
        self.bytes += o.bytes;
        self.draw_calls += o.draw_calls;
        self.clears += o.clears;
    }

    fn count(&mut self, c: &Command) {
        self.commands += 1;
        self.draw_calls += is_draw_call(c) as u64;
        self.clears += matches!(c, Command::Clear { .. }) as u64;
    }
}

/// Whether `statistics` count `c` as a draw call.
pub fn is_draw_call(c: &Command) -> bool {
    matches!(
        c,
        Command::Begin { .. }
            | Command::Rect { .. }
            | Command::DrawArrays { .. }
            | Command::DrawElements { .. }
            | Command::EvalMesh1 { .. }
            | Command::EvalMesh2 { .. }
            | Command::CallList { .. }
            | Command::CallLists { .. }
            | Command::Bitmap { .. }
            | Command::DrawPixels { .. }
            | Command::CopyPixels { .. }
    )
}

/// One replayed frame.
#[derive(Clone, Debug)]
pub struct Frame {
    pub ctx: u32,
    /// The context's frame number, from 0.
    pub number: u64,
    /// The frame's position among all frames of the trace, from 0.
    pub index: u64,
    pub buffer: FrameBuffer,
    /// RGBA8, rows bottom to top ([`Image::top_down`] for image files).
    pub image: Image,
    /// The messages of this context since its previous frame, this `ReadFrame` included.
    pub stats: Stats,
}

/// Replays a trace frame by frame; also an `Iterator<Item = Result<Frame>>` that ends after
/// its first error.
pub struct Replay<R: Read> {
    reader: TraceReader<R>,
    contexts: Contexts,
    images: HashMap<u32, Image>,
    pending: HashMap<u32, Stats>,
    numbers: HashMap<u32, u64>,
    frames: u64,
    totals: Stats,
    done: bool,
    /// Where the message that failed starts.
    failed_at: Option<u64>,
}

impl<R: Read> Replay<R> {
    /// Checks the trace's header.
    pub fn new(r: R) -> Result<Self> {
        Ok(Replay {
            reader: TraceReader::new(r)?,
            contexts: Contexts::default(),
            images: HashMap::new(),
            pending: HashMap::new(),
            numbers: HashMap::new(),
            frames: 0,
            totals: Stats {
                bytes: TRACE_HEADER_LEN,
                ..Stats::default()
            },
            done: false,
            failed_at: None,
        })
    }

    /// Frames yielded so far.
    pub fn frames(&self) -> u64 {
        self.frames
    }

    /// Everything read so far (the header, and messages after the last frame, included).
    pub fn totals(&self) -> Stats {
        self.totals
    }

    /// Trace bytes read so far; after an error, the offset where the failing message starts.
    pub fn offset(&self) -> u64 {
        self.failed_at.unwrap_or(self.reader.offset())
    }

    /// Runs messages up to the next `ReadFrame` and returns its frame; `Ok(None)` at the end.
    pub fn next_frame(&mut self) -> Result<Option<Frame>> {
        let start = self.reader.offset();
        let r = self.run_to_frame();
        if r.is_err() {
            self.done = true;
            self.failed_at.get_or_insert(start);
        }
        r
    }

    fn run_to_frame(&mut self) -> Result<Option<Frame>> {
        while !self.done {
            let start = self.reader.offset();
            let Some((msg, size)) = self.reader.next_message().inspect_err(|_| {
                self.failed_at = Some(start);
            })?
            else {
                self.done = true;
                break;
            };
            let mut stats = Stats {
                bytes: size,
                ..Stats::default()
            };
            let ctx = match &msg {
                ClientMessage::CreateContext { id, .. } | ClientMessage::MakeCurrent { id, .. } => {
                    Some(*id)
                }
                ClientMessage::Batch { ctx, commands } => {
                    commands.iter().for_each(|c| stats.count(c));
                    Some(*ctx)
                }
                ClientMessage::Request { ctx, command, .. } => {
                    stats.count(command);
                    Some(*ctx)
                }
                ClientMessage::ReadFrame { ctx, .. } => Some(*ctx),
                ClientMessage::DestroyContext { id } => {
                    self.images.remove(id);
                    self.pending.remove(id);
                    None
                }
                ClientMessage::Goodbye => {
                    self.done = true;
                    None
                }
                ClientMessage::BindSurfaces { ctx, .. } => Some(*ctx),
                // Executed, but their frames are not written: softgl's capture records
                // contexts' frames (`ReadFrame`) only.
                ClientMessage::CreateSurface { .. }
                | ClientMessage::ResizeSurface { .. }
                | ClientMessage::DestroySurface { .. }
                | ClientMessage::ReadSurface { .. }
                | ClientMessage::SwapSurface { .. } => None,
            };
            self.totals.add(&stats);
            if let Some(ctx) = ctx {
                self.pending.entry(ctx).or_default().add(&stats);
            }
            let frame_of = match &msg {
                ClientMessage::ReadFrame { ctx, buffer, .. } => Some((*ctx, *buffer)),
                _ => None,
            };
            // As in a server session: a panic outside the GL commands (which `handle` contains
            // itself) is an internal error, not a crash.
            let contexts = &mut self.contexts;
            let answer = catch_unwind(AssertUnwindSafe(|| contexts.handle(msg)))
                .unwrap_or_else(|_| Err((error_code::SERVER, "internal server error".into())))
                .map_err(|(code, text)| {
                    self.failed_at = Some(start);
                    WireError::Protocol(format!(
                        "message refused (server error code {code}): {text}"
                    ))
                })?;
            if let (Some((ctx, buffer)), Some(Outgoing::Encoded(framed))) = (frame_of, answer) {
                let image = self.images.entry(ctx).or_default();
                let applied = apply_frame(&framed[4..], image, &mut Vec::new())
                    .inspect_err(|_| self.failed_at = Some(start))?;
                if applied.is_none() {
                    self.failed_at = Some(start);
                    return Err(WireError::Protocol(
                        "a frame answer that is no frame".into(),
                    ));
                }
                let number = self.numbers.entry(ctx).or_default();
                let frame = Frame {
                    ctx,
                    number: *number,
                    index: self.frames,
                    buffer,
                    image: image.clone(),
                    stats: self.pending.remove(&ctx).unwrap_or_default(),
                };
                *number += 1;
                self.frames += 1;
                return Ok(Some(frame));
            }
        }
        Ok(None)
    }
}

impl<R: Read> Iterator for Replay<R> {
    type Item = Result<Frame>;

    fn next(&mut self) -> Option<Result<Frame>> {
        self.next_frame().transpose()
    }
}

/// The ids of the contexts a trace creates, in order, read without rendering (only
/// `CreateContext` messages are decoded), up to its end or its first unreadable frame (the
/// replay reports that one); an error only for a bad header.
pub fn context_ids(r: impl Read) -> Result<Vec<u32>> {
    let mut reader = TraceReader::new(r)?;
    let mut ids = Vec::new();
    // CreateContext is variant 0: its payload starts with a zero byte.
    while let Ok(Some(p)) = reader.next_payload() {
        if p.first() != Some(&0) {
            continue;
        }
        match crate::framing::decode(&p) {
            Ok(ClientMessage::CreateContext { id, .. }) if !ids.contains(&id) => ids.push(id),
            Ok(_) => {}
            Err(_) => break,
        }
    }
    Ok(ids)
}
