//! glAccum's buffer operations (spec 4.2.4) on the accumulation buffer, limited to a
//! rectangle (the scissor box): ACCUM and LOAD read the read buffer's colours, MULT and ADD
//! change the accumulation buffer alone, RETURN writes value * accum into the draw buffers
//! under the colour writemask. Values are in [-1,1], stored as signed 16-bit fixed point
//! (results outside the range are undefined by the spec; we clamp them).

use super::{Framebuffer, TILE_SIZE};

/// One glAccum operation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AccumOp {
    /// Accum += value * colour of the buffer (0 front, 1 back).
    Accum(usize),
    /// Accum = value * colour of the buffer.
    Load(usize),
    /// Accum *= value.
    Mult,
    /// Accum += value.
    Add,
    /// Colour = value * accum into the buffers (front, back), under the writemask bits.
    Return([bool; 2], u32),
}

#[inline]
fn to_fixed(v: f32) -> i16 {
    (v.clamp(-1.0, 1.0) * 32767.0).round() as i16
}

impl Framebuffer {
    /// Applies `op` with `value` inside `rect` (x0, y0, x1, y1 exclusive).
    pub fn accum(&mut self, rect: [i32; 4], op: AccumOp, value: f32) {
        if self.config.accum_bits == 0 {
            return;
        }
        let fill = self.alpha_fill();
        self.par_tiles_in(rect, move |t, x0, y0, x1, y1| {
            for y in y0..y1 {
                for i in y * TILE_SIZE + x0..y * TILE_SIZE + x1 {
                    let a = t.accum[i];
                    match op {
                        AccumOp::Accum(b) | AccumOp::Load(b) => {
                            if t.color[b].is_empty() {
                                continue;
                            }
                            let c = (t.color[b][i] | fill).to_le_bytes();
                            let load = matches!(op, AccumOp::Load(_));
                            for ch in 0..4 {
                                let v = value * (c[ch] as f32 / 255.0);
                                let base = if load { 0.0 } else { a[ch] as f32 / 32767.0 };
                                t.accum[i][ch] = to_fixed(base + v);
                            }
                        }
                        AccumOp::Mult => {
                            t.accum[i] = a.map(|v| to_fixed(v as f32 / 32767.0 * value));
                        }
                        AccumOp::Add => {
                            t.accum[i] = a.map(|v| to_fixed(v as f32 / 32767.0 + value));
                        }
                        AccumOp::Return(bufs, mask) => {
                            let c = a.map(|v| {
                                let f = (v as f32 / 32767.0 * value).clamp(0.0, 1.0);
                                (f * 255.0 + 0.5) as u8
                            });
                            let c = u32::from_le_bytes(c);
                            for (b, on) in bufs.iter().enumerate() {
                                if *on && !t.color[b].is_empty() {
                                    let p = &mut t.color[b][i];
                                    *p = (*p & !mask) | (c & mask);
                                }
                            }
                        }
                    }
                }
            }
        });
    }
}
