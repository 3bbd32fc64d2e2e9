//! The compiled form of a vertex-array draw (spec 5.4): "GL commands that source data from
//! buffer objects dereference the buffer object data in question at display list compile
//! time". A glDrawArrays, glDrawElements or glArrayElement stored in a list holds every array
//! enabled at compile time as a block of its own (`ClientArrays::complete`), buffer data
//! copied, and its indices as values, so that the stored command depends on nothing but
//! itself: later pointer, enable and buffer changes (client state, not compiled) leave the
//! list alone, and the stored command is what the wire carries.

use std::ops::Range;

use crate::command::Command;
use crate::context::Context;
use crate::enums::*;
use crate::state::ArrayState;
use crate::types::{ArrayBlock, ClientArrays, Indices};

impl Context {
    /// `cmd` as a list stores it: draws self-contained, every other command unchanged. A draw
    /// that sources a mapped buffer, or whose element indices cannot be read, stays as it is
    /// and raises its error when the list runs.
    pub(crate) fn compiled_draw(&self, cmd: Command) -> Command {
        if self.sources_mapped_buffer(matches!(
            cmd,
            Command::DrawElements {
                indices: Indices::Buffer { .. },
                ..
            }
        )) {
            return cmd;
        }
        match cmd {
            Command::DrawArrays {
                mode,
                first,
                count,
                arrays,
            } => {
                let range = first.max(0) as u64..first.max(0) as u64 + count.max(0) as u64;
                Command::DrawArrays {
                    mode,
                    first,
                    count,
                    arrays: self.complete_arrays(arrays, range),
                }
            }
            Command::ArrayElement { i, arrays } => {
                let range = i.max(0) as u64..i.max(0) as u64 + 1;
                Command::ArrayElement {
                    i,
                    arrays: self.complete_arrays(arrays, range),
                }
            }
            Command::DrawElements {
                mode,
                count,
                indices,
                arrays,
            } => {
                let values = match &indices {
                    Indices::Client(v) => v.clone(),
                    Indices::Buffer { ty, offset } => {
                        match self.read_buffer_indices(*ty, *offset, count.max(0) as usize) {
                            Ok(v) => v.into(),
                            Err(_) => {
                                return Command::DrawElements {
                                    mode,
                                    count,
                                    indices,
                                    arrays,
                                }
                            }
                        }
                    }
                };
                let n = (count.max(0) as usize).min(values.len());
                let range = values[..n]
                    .iter()
                    .fold(None, |r: Option<(u32, u32)>, &i| {
                        Some(r.map_or((i, i), |(lo, hi)| (lo.min(i), hi.max(i))))
                    })
                    .map_or(0..0, |(lo, hi)| lo as u64..hi as u64 + 1);
                Command::DrawElements {
                    mode,
                    count,
                    indices: Indices::Client(values),
                    arrays: self.complete_arrays(arrays, range),
                }
            }
            other => other,
        }
    }

    /// Every enabled array of the draw as a block: the client blocks the command holds, and
    /// elements `range` of the arrays sourced from buffer objects, read now. The client
    /// blocks already cover the range the C ABI computed from the same arguments, so every
    /// block starts at the same element.
    fn complete_arrays(&self, arrays: ClientArrays, range: Range<u64>) -> ClientArrays {
        if arrays.complete {
            return arrays;
        }
        let (first, count) = if arrays.blocks.is_empty() {
            let first = range.start.min(i32::MAX as u64);
            let count = (range.end - range.start.min(range.end)).min(i32::MAX as u64);
            (first as i32, count as i32)
        } else {
            (arrays.first, arrays.count)
        };
        let st = &self.state.arrays;
        let mut blocks = Vec::new();
        for kind in ArrayState::kinds() {
            let p = st.get(kind);
            if !p.enabled {
                continue;
            }
            if p.buffer == 0 {
                if let Some(b) = arrays.block(kind) {
                    blocks.push(b.clone());
                }
                continue;
            }
            let stride = p.effective_stride();
            let elem = p.element_size();
            let bytes = self.with_buffer_data(p.buffer, |data| {
                let data = data.unwrap_or(&[]);
                let start = (p.offset as usize)
                    .saturating_add((first.max(0) as usize).saturating_mul(stride));
                let len = match count.max(0) as usize {
                    0 => 0,
                    n => (n - 1).saturating_mul(stride).saturating_add(elem),
                };
                let end = start.saturating_add(len).min(data.len());
                data.get(start..end).unwrap_or(&[]).to_vec()
            });
            blocks.push(ArrayBlock {
                kind,
                size: p.size,
                ty: if kind == crate::types::ArrayKind::EdgeFlag {
                    GL_UNSIGNED_BYTE
                } else {
                    p.ty
                },
                stride: stride as u32,
                bytes: bytes.into(),
            });
        }
        ClientArrays {
            first,
            count,
            blocks: blocks.into(),
            complete: true,
        }
    }
}
