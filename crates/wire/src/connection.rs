//! The client's side of a connection: handshake, then contexts, batches, requests and frames.
//! Blocking, one connection per `Connection`; it is `Send`, so a thread-safe wrapper (the C
//! libraries' remote mode) can keep it behind a mutex. Replies are matched to requests by
//! sequence number; an `Error` from the server ends the connection as a `WireError::Remote`.

use std::collections::HashMap;
use std::io::{BufReader, Write};

use gl::{Command, Reply};

use crate::addr::{Address, Stream};
use crate::error::{Result, WireError};
use crate::frame_codec::{apply_frame, Rect};
use crate::framing::{decode, encode, read_payload_into, read_server_message};
use crate::handshake::{client_handshake, ClientHello};
use crate::message::{
    ClientMessage, ContextConfig, FrameBuffer, ServerMessage, MAX_BATCH_COMMANDS,
};
use crate::tiles::Image;

/// A frame as `read_frame` returns it: the full image and how many tiles came.
#[derive(Debug)]
pub struct FrameRead<'a> {
    pub image: &'a Image,
    pub tiles: usize,
    /// The rectangles of the tiles that came (the rest of `image` is as in the last frame).
    pub changed: &'a [Rect],
}

pub struct Connection {
    /// The stream, read through a buffer and written through `get_mut` (one object, as a
    /// TLS stream must be).
    reader: BufReader<Stream>,
    features: u64,
    next_seq: u32,
    /// The last frame of each context, which the next frame's tiles update.
    frames: HashMap<u32, Image>,
    /// The last frame of each surface.
    surface_frames: HashMap<u32, Image>,
    /// Bytes `queue_frame` keeps for the next write.
    queued: Vec<u8>,
    /// The tiles the last frame brought.
    changed: Vec<Rect>,
    /// The last answer's payload (`answer_payload`), kept for the next one's bytes.
    payload: Vec<u8>,
    stats: LinkStats,
}

/// Counts of a connection's traffic (`SOFTGL_REMOTE_STATS`, `bench/remote.sh`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LinkStats {
    /// Answers waited for (requests and frames): each one round trip.
    pub round_trips: u64,
    /// Bytes written, framing included.
    pub bytes_sent: u64,
    /// Bytes of answers read, framing included.
    pub bytes_received: u64,
}

impl Connection {
    /// Connects to `addr` ("unix:PATH" or "tcp:HOST:PORT") and does the handshake, asking for
    /// raw tiles (`features::RAW_TILES`) when the server is on this machine, with the
    /// environment's token (`SOFTGL_TOKEN` / `SOFTGL_TOKEN_FILE`) if it has one.
    pub fn connect(addr: &str) -> Result<Connection> {
        let stream = Stream::connect(&Address::parse(addr)?)?;
        let features = if stream.is_local() {
            crate::handshake::features::RAW_TILES
        } else {
            0
        };
        Self::handshake(stream, &crate::handshake::hello_from_env(features)?)
    }

    /// [`Connection::connect`] with a hello of the caller's.
    pub fn connect_with(addr: &str, hello: &ClientHello) -> Result<Connection> {
        Self::handshake(Stream::connect(&Address::parse(addr)?)?, hello)
    }

    /// [`Connection::connect_with`] over TLS with `tls` (for a TCP address).
    pub fn connect_tls(
        addr: &str,
        hello: &ClientHello,
        tls: std::sync::Arc<rustls::ClientConfig>,
    ) -> Result<Connection> {
        Self::handshake(
            Stream::connect_tls(&Address::parse(addr)?, Some(tls))?,
            hello,
        )
    }

    fn handshake(mut stream: Stream, hello: &ClientHello) -> Result<Connection> {
        let features = client_handshake(&mut stream, hello)?;
        Ok(Connection {
            reader: BufReader::new(stream),
            features,
            next_seq: 0,
            frames: HashMap::new(),
            surface_frames: HashMap::new(),
            queued: Vec::new(),
            changed: Vec::new(),
            payload: Vec::new(),
            stats: LinkStats::default(),
        })
    }

    /// Gives up on a read or write that waits longer than `t` (None: wait forever, the
    /// default): the call fails with an I/O error of kind WouldBlock or TimedOut.
    pub fn set_timeout(&mut self, t: Option<std::time::Duration>) -> Result<()> {
        self.reader.get_ref().set_read_timeout(t)?;
        self.reader.get_ref().set_write_timeout(t)?;
        Ok(())
    }

    /// The features the server accepted.
    pub fn features(&self) -> u64 {
        self.features
    }

    fn send(&mut self, msg: &ClientMessage) -> Result<()> {
        let bytes = encode(msg)?;
        self.write(&bytes)
    }

    /// What this connection sent and received so far.
    pub fn stats(&self) -> LinkStats {
        self.stats
    }

    /// Writes `bytes` after what `queue_frame` kept, in one write.
    fn write(&mut self, bytes: &[u8]) -> Result<()> {
        self.stats.bytes_sent += (self.queued.len() + bytes.len()) as u64;
        if self.queued.is_empty() {
            self.reader.get_mut().write_all(bytes)?;
        } else {
            self.queued.extend_from_slice(bytes);
            let r = self.reader.get_mut().write_all(&self.queued);
            self.queued.clear();
            r?;
        }
        Ok(())
    }

    /// Sends one whole frame that the caller encoded (a `BatchEncoder` frame).
    pub fn send_frame(&mut self, frame: &[u8]) -> Result<()> {
        self.write(frame)
    }

    /// Keeps one whole frame that the caller encoded, to be sent in the same write as the next
    /// message (a batch followed by the request that waits for it: one wake-up of the server
    /// instead of two). Call a sending method next.
    pub fn queue_frame(&mut self, frame: &[u8]) {
        self.queued.extend_from_slice(frame);
    }

    fn seq(&mut self) -> u32 {
        self.next_seq = self.next_seq.wrapping_add(1);
        self.next_seq
    }

    /// Reads the next message's payload, the answer to a request (counted as a round trip),
    /// into `self.payload`: its length there.
    fn answer_payload(&mut self) -> Result<usize> {
        self.stats.round_trips += 1;
        if self.payload.len() > crate::framing::KEEP_BUFFER {
            self.payload = Vec::new();
        }
        let len = read_payload_into(&mut self.reader, &mut self.payload)?;
        self.stats.bytes_received += len.map_or(0, |n| 4 + n as u64);
        len.ok_or_else(|| {
            WireError::Io(std::io::Error::new(
                std::io::ErrorKind::UnexpectedEof,
                "the server closed the connection",
            ))
        })
    }

    /// The next message, which must answer `seq`.
    fn answer(&mut self, seq: u32) -> Result<ServerMessage> {
        let len = self.answer_payload()?;
        checked(decode::<ServerMessage>(&self.payload[..len])?, seq)
    }

    /// The next message, which must be the frame answering `seq`: applied to `img` as it is
    /// decoded (`frame_codec::apply_frame`). How many tiles it had.
    fn frame_answer(&mut self, seq: u32, img: FrameOf) -> Result<FrameRead<'_>> {
        let len = self.answer_payload()?;
        let payload = &self.payload[..len];
        let img = match img {
            FrameOf::Context(id) => self.frames.entry(id).or_default(),
            FrameOf::Surface(id) => self.surface_frames.entry(id).or_default(),
        };
        match apply_frame(payload, img, &mut self.changed)? {
            Some((s, tiles)) if s == seq => Ok(FrameRead {
                image: img,
                tiles,
                changed: &self.changed,
            }),
            Some((s, _)) => Err(WireError::Protocol(format!(
                "answer to {s} while waiting for {seq}"
            ))),
            None => {
                let m = checked(decode::<ServerMessage>(payload)?, seq)?;
                Err(WireError::Protocol(format!("expected a frame, got {m:?}")))
            }
        }
    }

    pub fn create_context(
        &mut self,
        id: u32,
        width: u32,
        height: u32,
        config: ContextConfig,
        share: Option<u32>,
    ) -> Result<()> {
        self.send(&ClientMessage::CreateContext {
            id,
            width,
            height,
            config,
            share,
        })
    }

    pub fn destroy_context(&mut self, id: u32) -> Result<()> {
        self.frames.remove(&id);
        self.send(&ClientMessage::DestroyContext { id })
    }

    pub fn make_current(&mut self, id: u32, width: u32, height: u32) -> Result<()> {
        self.send(&ClientMessage::MakeCurrent { id, width, height })
    }

    /// Sends commands without waiting (split into batches of at most MAX_BATCH_COMMANDS).
    pub fn batch(&mut self, ctx: u32, mut commands: Vec<Command>) -> Result<()> {
        while commands.len() > MAX_BATCH_COMMANDS {
            let rest = commands.split_off(MAX_BATCH_COMMANDS);
            self.send(&ClientMessage::Batch { ctx, commands })?;
            commands = rest;
        }
        if commands.is_empty() {
            return Ok(());
        }
        self.send(&ClientMessage::Batch { ctx, commands })
    }

    /// Executes `command` after everything sent before and returns its reply.
    pub fn request(&mut self, ctx: u32, command: Command) -> Result<Reply> {
        let seq = self.seq();
        self.send(&ClientMessage::Request { ctx, seq, command })?;
        match self.answer(seq)? {
            ServerMessage::Reply { reply, .. } => Ok(reply),
            m => Err(WireError::Protocol(format!("expected a reply, got {m:?}"))),
        }
    }

    /// Finishes rendering on the server and brings the frame up to date.
    pub fn read_frame(&mut self, ctx: u32, buffer: FrameBuffer) -> Result<FrameRead<'_>> {
        let seq = self.seq();
        self.send(&ClientMessage::ReadFrame { ctx, seq, buffer })?;
        self.frame_answer(seq, FrameOf::Context(ctx))
    }

    /// A surface of its own (a GLX drawable): see `ClientMessage::CreateSurface`.
    pub fn create_surface(
        &mut self,
        id: u32,
        width: u32,
        height: u32,
        config: ContextConfig,
    ) -> Result<()> {
        self.surface_frames.remove(&id);
        self.send(&ClientMessage::CreateSurface {
            id,
            width,
            height,
            config,
        })
    }

    pub fn resize_surface(&mut self, id: u32, width: u32, height: u32) -> Result<()> {
        self.send(&ClientMessage::ResizeSurface { id, width, height })
    }

    pub fn destroy_surface(&mut self, id: u32) -> Result<()> {
        self.surface_frames.remove(&id);
        self.send(&ClientMessage::DestroySurface { id })
    }

    /// Context `ctx` draws into surface `draw` and reads from `read`.
    pub fn bind_surfaces(&mut self, ctx: u32, draw: u32, read: u32) -> Result<()> {
        self.send(&ClientMessage::BindSurfaces { ctx, draw, read })
    }

    /// Surface `id`'s colour buffer `buffer`, brought up to date (one round trip).
    pub fn read_surface(&mut self, id: u32, buffer: FrameBuffer) -> Result<FrameRead<'_>> {
        let seq = self.seq();
        self.send(&ClientMessage::ReadSurface { id, seq, buffer })?;
        self.surface_frame(id, seq)
    }

    /// Swaps surface `id`'s buffers; its new front buffer, brought up to date (one round trip).
    pub fn swap_surface(&mut self, id: u32) -> Result<FrameRead<'_>> {
        let seq = self.send_swap_surface(id)?;
        self.surface_frame(id, seq)
    }

    /// The first half of `swap_surface`: sends the swap and returns its sequence number, for
    /// `swap_answer` to wait for after the caller did something else meanwhile (nothing
    /// else may be sent in between).
    pub fn send_swap_surface(&mut self, id: u32) -> Result<u32> {
        let seq = self.seq();
        self.send(&ClientMessage::SwapSurface { id, seq })?;
        Ok(seq)
    }

    /// The second half of `swap_surface`: the frame answering the swap `seq` of surface `id`.
    pub fn swap_answer(&mut self, id: u32, seq: u32) -> Result<FrameRead<'_>> {
        self.surface_frame(id, seq)
    }

    fn surface_frame(&mut self, id: u32, seq: u32) -> Result<FrameRead<'_>> {
        self.frame_answer(seq, FrameOf::Surface(id))
    }

    /// Says goodbye and closes.
    pub fn goodbye(mut self) -> Result<()> {
        self.send(&ClientMessage::Goodbye)?;
        self.reader.get_mut().flush()?;
        Ok(())
    }

    /// Sends raw bytes (tests of the server's validation).
    #[doc(hidden)]
    pub fn send_raw(&mut self, bytes: &[u8]) -> Result<()> {
        self.reader.get_mut().write_all(bytes)?;
        Ok(())
    }

    /// Reads the next message whatever it is (tests).
    #[doc(hidden)]
    pub fn next_message(&mut self) -> Result<Option<ServerMessage>> {
        read_server_message(&mut self.reader)
    }
}

/// Which image a frame updates.
#[derive(Clone, Copy)]
enum FrameOf {
    Context(u32),
    Surface(u32),
}

/// `msg`, when it may answer `seq`: a server error or an answer to another request is an
/// error.
fn checked(msg: ServerMessage, seq: u32) -> Result<ServerMessage> {
    match msg {
        ServerMessage::Error { code, message } => Err(WireError::Remote(code, message)),
        ServerMessage::Reply { seq: s, .. } | ServerMessage::Frame { seq: s, .. } if s != seq => {
            Err(WireError::Protocol(format!(
                "answer to {s} while waiting for {seq}"
            )))
        }
        m => Ok(m),
    }
}
