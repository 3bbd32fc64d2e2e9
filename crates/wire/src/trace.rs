//! Trace files: a program's command stream recorded (`SOFTGL_TRACE=FILE`) in the wire
//! encoding, so that `softgl replay` re-renders it on the same server logic as `softgl serve`.
//! A trace is the client's half of a connection without the handshake: a 12-byte header
//! ([`TRACE_MAGIC`], trace version, wire protocol [`VERSION`]), then frames exactly as
//! `framing.rs` writes them, each one [`ClientMessage`], until the end of the file. Nothing
//! marks the end: a program that crashed leaves a trace that just stops, which reads as a
//! clean end when it stops between frames, and as an error when it stops inside one.
//! Byte for byte in `docs/WIRE.md`, "Trace files".

use std::io::{self, Read, Write};

use gl::Command;

use crate::error::{Result, WireError};
use crate::framing::{decode, encode, read_payload};
use crate::handshake::VERSION;
use crate::message::{ClientMessage, MAX_BATCH_COMMANDS};

/// The first 8 bytes of a trace.
pub const TRACE_MAGIC: [u8; 8] = *b"SOFTGLT\0";

/// The trace format's own version (the header's second field).
pub const TRACE_VERSION: u16 = 1;

/// Bytes before the first frame.
pub const TRACE_HEADER_LEN: u64 = 12;

/// Writes a trace: the header at once, then one frame per [`TraceWriter::write`]. It does not
/// buffer or flush by itself (give it a `BufWriter` and call [`TraceWriter::flush`] at frame
/// boundaries and at exit).
pub struct TraceWriter<W: Write> {
    w: W,
}

impl<W: Write> TraceWriter<W> {
    /// Writes the header.
    pub fn new(mut w: W) -> Result<Self> {
        let mut header = [0u8; TRACE_HEADER_LEN as usize];
        header[..8].copy_from_slice(&TRACE_MAGIC);
        header[8..10].copy_from_slice(&TRACE_VERSION.to_le_bytes());
        header[10..12].copy_from_slice(&VERSION.to_le_bytes());
        w.write_all(&header)?;
        Ok(TraceWriter { w })
    }

    /// Writes `msg` as one frame (no flush). A message above `MAX_MESSAGE` is an error and
    /// writes nothing; use [`TraceWriter::write_batch`] for batches.
    pub fn write(&mut self, msg: &ClientMessage) -> Result<()> {
        self.w.write_all(&encode(msg)?)?;
        Ok(())
    }

    /// Writes `commands` for context `ctx` as one `Batch` or, when they exceed
    /// `MAX_BATCH_COMMANDS` or their encoding exceeds `MAX_MESSAGE`, as several in order
    /// (halving until each fits). Nothing is written for no commands. A single command whose
    /// encoding alone exceeds the limit is an error (`TooLarge`), after the batches before it
    /// were written.
    pub fn write_batch(&mut self, ctx: u32, mut commands: Vec<Command>) -> Result<()> {
        while !commands.is_empty() {
            let rest = commands.split_off(commands.len().min(MAX_BATCH_COMMANDS));
            self.write_fitting(ctx, commands)?;
            commands = rest;
        }
        Ok(())
    }

    /// Writes at most `MAX_BATCH_COMMANDS` commands, halved while too large.
    fn write_fitting(&mut self, ctx: u32, commands: Vec<Command>) -> Result<()> {
        let msg = ClientMessage::Batch { ctx, commands };
        match encode(&msg) {
            Ok(bytes) => {
                self.w.write_all(&bytes)?;
                Ok(())
            }
            Err(e @ WireError::TooLarge(_)) => {
                let ClientMessage::Batch { mut commands, .. } = msg else {
                    unreachable!("msg is the batch built above")
                };
                if commands.len() <= 1 {
                    return Err(e);
                }
                let second = commands.split_off(commands.len() / 2);
                self.write_fitting(ctx, commands)?;
                self.write_fitting(ctx, second)
            }
            Err(e) => Err(e),
        }
    }

    pub fn flush(&mut self) -> Result<()> {
        self.w.flush()?;
        Ok(())
    }

    /// The underlying writer (not flushed).
    pub fn into_inner(self) -> W {
        self.w
    }
}

/// Reads a trace: [`TraceReader::new`] checks the header; then it is an iterator of messages.
/// A clean end of file between frames ends it; a frame cut short, or one that does not
/// decode, is one `Err` item, after which the iterator ends.
pub struct TraceReader<R: Read> {
    r: R,
    /// Bytes consumed so far (header included).
    offset: u64,
    failed: bool,
}

fn early_end(what: &str) -> WireError {
    WireError::Io(io::Error::new(
        io::ErrorKind::UnexpectedEof,
        format!("trace ends inside {what}"),
    ))
}

impl<R: Read> TraceReader<R> {
    /// Reads and checks the header: the magic, trace version 1, and this crate's wire
    /// protocol version (the command encoding changes with it).
    pub fn new(mut r: R) -> Result<Self> {
        let mut header = [0u8; TRACE_HEADER_LEN as usize];
        let mut got = 0;
        while got < header.len() {
            match r.read(&mut header[got..]) {
                Ok(0) => {
                    return Err(if got == 0 {
                        WireError::Protocol("empty file: not a softgl trace".into())
                    } else {
                        early_end("its 12-byte header")
                    })
                }
                Ok(n) => got += n,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
                Err(e) => return Err(e.into()),
            }
        }
        if header[..8] != TRACE_MAGIC {
            return Err(WireError::Protocol(format!(
                "not a softgl trace: magic {:02x?}, expected {:02x?} (\"SOFTGLT\\0\")",
                &header[..8],
                TRACE_MAGIC
            )));
        }
        let trace_version = u16::from_le_bytes([header[8], header[9]]);
        if trace_version != TRACE_VERSION {
            return Err(WireError::Protocol(format!(
                "trace format version {trace_version}; this softgl reads version {TRACE_VERSION}"
            )));
        }
        let wire_version = u16::from_le_bytes([header[10], header[11]]);
        if wire_version != VERSION {
            return Err(WireError::Protocol(format!(
                "trace of wire protocol version {wire_version}; this softgl speaks version {VERSION}"
            )));
        }
        Ok(TraceReader {
            r,
            offset: TRACE_HEADER_LEN,
            failed: false,
        })
    }

    /// Bytes read so far, the header included: after a message, the offset of the next frame;
    /// after an error, where the failing frame starts.
    pub fn offset(&self) -> u64 {
        self.offset
    }

    /// The next frame's payload, unparsed: `Ok(None)` at a clean end.
    pub fn next_payload(&mut self) -> Result<Option<Vec<u8>>> {
        if self.failed {
            return Ok(None);
        }
        match read_payload(&mut self.r) {
            Ok(Some(p)) => {
                self.offset += 4 + p.len() as u64;
                Ok(Some(p))
            }
            Ok(None) => Ok(None),
            Err(WireError::Io(e)) if e.kind() == io::ErrorKind::UnexpectedEof => {
                self.failed = true;
                Err(early_end("a frame"))
            }
            Err(e) => {
                self.failed = true;
                Err(e)
            }
        }
    }

    /// The next message and the bytes its frame took (length prefix included), or `Ok(None)`
    /// at a clean end.
    pub fn next_message(&mut self) -> Result<Option<(ClientMessage, u64)>> {
        let start = self.offset;
        let Some(payload) = self.next_payload()? else {
            return Ok(None);
        };
        match decode(&payload) {
            Ok(m) => Ok(Some((m, 4 + payload.len() as u64))),
            Err(e) => {
                self.failed = true;
                self.offset = start;
                Err(e)
            }
        }
    }
}

impl<R: Read> Iterator for TraceReader<R> {
    type Item = Result<ClientMessage>;

    fn next(&mut self) -> Option<Self::Item> {
        self.next_message().map(|m| m.map(|(m, _)| m)).transpose()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::message::{ContextConfig, FrameBuffer};

    fn messages() -> Vec<ClientMessage> {
        vec![
            ClientMessage::CreateContext {
                id: 3,
                width: 20,
                height: 10,
                config: ContextConfig::default(),
                share: None,
            },
            ClientMessage::Batch {
                ctx: 3,
                commands: vec![
                    Command::ClearColor {
                        c: [0.5, 0.0, 1.0, 1.0],
                    },
                    Command::Clear { mask: 0x4000 },
                    Command::GetError,
                ],
            },
            ClientMessage::ReadFrame {
                ctx: 3,
                seq: 1,
                buffer: FrameBuffer::Front,
            },
            ClientMessage::MakeCurrent {
                id: 3,
                width: 30,
                height: 10,
            },
            ClientMessage::DestroyContext { id: 3 },
            ClientMessage::Goodbye,
        ]
    }

    fn trace(msgs: &[ClientMessage]) -> Vec<u8> {
        let mut w = TraceWriter::new(Vec::new()).unwrap();
        for m in msgs {
            w.write(m).unwrap();
        }
        w.flush().unwrap();
        w.into_inner()
    }

    #[test]
    fn header_is_magic_and_versions() {
        let bytes = trace(&[]);
        assert_eq!(bytes.len(), 12);
        assert_eq!(&bytes[..8], b"SOFTGLT\0");
        assert_eq!(&bytes[8..], &[1, 0, VERSION as u8, (VERSION >> 8) as u8]);
        assert_eq!(TraceReader::new(&bytes[..]).unwrap().count(), 0);
    }

    #[test]
    fn round_trip() {
        let msgs = messages();
        let bytes = trace(&msgs);
        let got: Vec<_> = TraceReader::new(&bytes[..])
            .unwrap()
            .collect::<Result<_>>()
            .unwrap();
        assert_eq!(got, msgs);
        // The frames are framing.rs's, back to back after the header.
        let framed: Vec<u8> = msgs.iter().flat_map(|m| encode(m).unwrap()).collect();
        assert_eq!(&bytes[12..], &framed[..]);
    }

    #[test]
    fn sizes_and_offsets() {
        let msgs = messages();
        let bytes = trace(&msgs);
        let mut r = TraceReader::new(&bytes[..]).unwrap();
        let mut sum = 12;
        while let Some((m, n)) = r.next_message().unwrap() {
            assert_eq!(n, encode(&m).unwrap().len() as u64);
            sum += n;
            assert_eq!(r.offset(), sum);
        }
        assert_eq!(sum, bytes.len() as u64);
    }

    #[test]
    fn bad_header_is_refused() {
        let good = trace(&messages());
        let mut bad_magic = good.clone();
        bad_magic[6] = b'W';
        let mut bad_trace_version = good.clone();
        bad_trace_version[8] = 2;
        let mut bad_wire_version = good.clone();
        bad_wire_version[10] = VERSION as u8 + 1;
        for (bytes, want) in [
            (&bad_magic, "not a softgl trace"),
            (&bad_trace_version, "trace format version 2"),
            (&bad_wire_version, "wire protocol version"),
            (&Vec::new(), "empty file"),
        ] {
            let e = TraceReader::new(&bytes[..]).err().expect("refused");
            assert!(e.to_string().contains(want), "{e} lacks {want}");
        }
    }

    #[test]
    fn truncation_at_every_offset_is_an_error_or_a_clean_end() {
        let msgs = messages();
        let bytes = trace(&msgs);
        let mut boundaries = vec![12usize];
        for m in &msgs {
            boundaries.push(boundaries.last().unwrap() + encode(m).unwrap().len());
        }
        for cut in 0..=bytes.len() {
            let part = &bytes[..cut];
            let Ok(r) = TraceReader::new(part) else {
                assert!(cut < 12, "header refused at {cut}");
                continue;
            };
            assert!(cut >= 12);
            let items: Vec<Result<ClientMessage>> = r.collect();
            match boundaries.iter().position(|&b| b == cut) {
                Some(n) => {
                    assert_eq!(items.len(), n, "clean end at {cut}");
                    for (got, want) in items.iter().zip(&msgs) {
                        assert_eq!(got.as_ref().unwrap(), want);
                    }
                }
                None => {
                    let (last, good) = items.split_last().expect("an error item");
                    let e = last.as_ref().expect_err("cut inside a frame is an error");
                    assert!(e.to_string().contains("trace ends inside"), "{e}");
                    assert!(good.iter().all(Result::is_ok));
                    assert_eq!(
                        good.len(),
                        boundaries.iter().filter(|&&b| b < cut).count() - 1
                    );
                }
            }
        }
    }

    #[test]
    fn a_malformed_frame_ends_the_iteration_with_an_error() {
        let mut bytes = trace(&messages()[..1]);
        bytes.extend_from_slice(&[2, 0, 0, 0, 0x7f, 0x7f]);
        bytes.extend_from_slice(&encode(&ClientMessage::Goodbye).unwrap());
        let mut r = TraceReader::new(&bytes[..]).unwrap();
        assert!(r.next().unwrap().is_ok());
        let before = r.offset();
        assert!(r.next().unwrap().is_err());
        assert_eq!(r.offset(), before, "offset of the bad frame");
        assert!(r.next().is_none(), "fused after an error");
    }

    #[test]
    fn write_batch_splits_by_count_and_size() {
        let n = MAX_BATCH_COMMANDS * 2 + 5;
        let commands: Vec<Command> = (0..n)
            .map(|i| Command::ListBase { base: i as u32 })
            .collect();
        let mut w = TraceWriter::new(Vec::new()).unwrap();
        w.write_batch(9, commands.clone()).unwrap();
        w.write_batch(9, Vec::new()).unwrap();
        let bytes = w.into_inner();
        let mut got = Vec::new();
        let mut batches = 0;
        for m in TraceReader::new(&bytes[..]).unwrap() {
            let ClientMessage::Batch { ctx: 9, commands } = m.unwrap() else {
                panic!("a batch for context 9")
            };
            assert!(commands.len() <= MAX_BATCH_COMMANDS);
            batches += 1;
            got.extend(commands);
        }
        assert_eq!(batches, 3);
        assert_eq!(got, commands);

        // Three 40 MiB commands: no two fit in one 64 MiB message.
        let bytes: gl::types::Bytes = vec![7u8; 40 << 20].into();
        let big = || Command::PolygonStipple {
            pattern: gl::types::Pixels {
                unpack: Default::default(),
                bytes: bytes.clone(),
            },
        };
        let commands = vec![big(), big(), big()];
        let mut w = TraceWriter::new(Vec::new()).unwrap();
        w.write_batch(1, commands.clone()).unwrap();
        let bytes = w.into_inner();
        let batches: Vec<_> = TraceReader::new(&bytes[..])
            .unwrap()
            .collect::<Result<_>>()
            .unwrap();
        assert_eq!(batches.len(), 3);
        let got: Vec<Command> = batches
            .into_iter()
            .flat_map(|m| match m {
                ClientMessage::Batch { commands, .. } => commands,
                _ => panic!("batches only"),
            })
            .collect();
        assert_eq!(got, commands);
    }

    #[test]
    fn a_single_command_above_the_limit_is_an_error() {
        let mut w = TraceWriter::new(Vec::new()).unwrap();
        let huge = Command::PolygonStipple {
            pattern: gl::types::Pixels {
                unpack: Default::default(),
                bytes: vec![0u8; 65 << 20].into(),
            },
        };
        assert!(matches!(
            w.write_batch(1, vec![huge]),
            Err(WireError::TooLarge(_))
        ));
        assert_eq!(w.into_inner().len(), 12, "nothing written");
    }
}
