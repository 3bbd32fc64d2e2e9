//! The gl*Pointer commands and glInterleavedArrays (spec 2.8, 2.9.1): they record each
//! array's layout and address, and the GL_ARRAY_BUFFER binding current at the call as the
//! array's buffer binding (then the address is an offset into that buffer).

use super::arrays::{type_size, ArrayPointer};
use crate::command::Command;
use crate::context::Context;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::types::ArrayKind;

impl Context {
    /// Validates and stores one array's layout (spec 2.8, `pointer_error`).
    fn set_pointer(&mut self, kind: ArrayKind, size: i32, ty: u32, stride: i32, offset: u64) {
        if let Some(e) = pointer_error(kind, size, ty, stride) {
            return self.set_error(e);
        }
        let buffer = self.state.arrays.array_buffer;
        let a = self.state.arrays.get_mut(kind);
        a.size = size;
        a.ty = ty;
        a.stride = stride;
        a.offset = offset;
        a.buffer = buffer;
    }

    fn client_tex_kind(&self) -> ArrayKind {
        ArrayKind::TexCoord(self.state.arrays.client_active as u8)
    }

    pub(crate) fn cmd_vertex_pointer(&mut self, size: i32, ty: u32, stride: i32, offset: u64) {
        self.set_pointer(ArrayKind::Vertex, size, ty, stride, offset);
    }
    pub(crate) fn cmd_normal_pointer(&mut self, ty: u32, stride: i32, offset: u64) {
        self.set_pointer(ArrayKind::Normal, 3, ty, stride, offset);
    }
    pub(crate) fn cmd_color_pointer(&mut self, size: i32, ty: u32, stride: i32, offset: u64) {
        self.set_pointer(ArrayKind::Color, size, ty, stride, offset);
    }
    pub(crate) fn cmd_secondary_color_pointer(
        &mut self,
        size: i32,
        ty: u32,
        stride: i32,
        offset: u64,
    ) {
        self.set_pointer(ArrayKind::SecondaryColor, size, ty, stride, offset);
    }
    pub(crate) fn cmd_index_pointer(&mut self, ty: u32, stride: i32, offset: u64) {
        self.set_pointer(ArrayKind::Index, 1, ty, stride, offset);
    }
    pub(crate) fn cmd_tex_coord_pointer(&mut self, size: i32, ty: u32, stride: i32, offset: u64) {
        let k = self.client_tex_kind();
        self.set_pointer(k, size, ty, stride, offset);
    }
    pub(crate) fn cmd_fog_coord_pointer(&mut self, ty: u32, stride: i32, offset: u64) {
        self.set_pointer(ArrayKind::FogCoord, 1, ty, stride, offset);
    }
    pub(crate) fn cmd_edge_flag_pointer(&mut self, stride: i32, offset: u64) {
        self.set_pointer(ArrayKind::EdgeFlag, 1, GL_UNSIGNED_BYTE, stride, offset);
    }

    /// The arrays whose pointers `cmd` (a gl*Pointer command or glInterleavedArrays) sets when
    /// executed now: none when it fails (inside Begin/End, or an error of spec 2.8). The C ABI
    /// records the client address of exactly these (client state it keeps itself).
    pub fn pointer_targets(&self, cmd: &Command) -> Vec<ArrayKind> {
        use Command as C;
        if self.vertex.in_begin_end() {
            return Vec::new();
        }
        let one = |kind: ArrayKind, size: i32, ty: u32, stride: i32| {
            if pointer_error(kind, size, ty, stride).is_none() {
                vec![kind]
            } else {
                Vec::new()
            }
        };
        match *cmd {
            C::VertexPointer {
                size, ty, stride, ..
            } => one(ArrayKind::Vertex, size, ty, stride),
            C::NormalPointer { ty, stride, .. } => one(ArrayKind::Normal, 3, ty, stride),
            C::ColorPointer {
                size, ty, stride, ..
            } => one(ArrayKind::Color, size, ty, stride),
            C::SecondaryColorPointer {
                size, ty, stride, ..
            } => one(ArrayKind::SecondaryColor, size, ty, stride),
            C::IndexPointer { ty, stride, .. } => one(ArrayKind::Index, 1, ty, stride),
            C::TexCoordPointer {
                size, ty, stride, ..
            } => one(self.client_tex_kind(), size, ty, stride),
            C::FogCoordPointer { ty, stride, .. } => one(ArrayKind::FogCoord, 1, ty, stride),
            C::EdgeFlagPointer { stride, .. } => {
                one(ArrayKind::EdgeFlag, 1, GL_UNSIGNED_BYTE, stride)
            }
            C::InterleavedArrays { format, stride, .. } => match interleaved_layout(format) {
                Some(l) if stride >= 0 => {
                    let mut kinds = vec![ArrayKind::Vertex];
                    kinds.extend(l.st.map(|_| self.client_tex_kind()));
                    kinds.extend(l.sc.map(|_| ArrayKind::Color));
                    kinds.extend(l.en.then_some(ArrayKind::Normal));
                    kinds
                }
                _ => Vec::new(),
            },
            _ => Vec::new(),
        }
    }

    /// Spec 2.8, table 2.5: sets up to three arrays and the vertex array from one interleaved
    /// block; the edge flag, index, secondary colour and fog coordinate arrays are disabled.
    pub(crate) fn cmd_interleaved_arrays(&mut self, format: u32, stride: i32, offset: u64) {
        self.run(|c| c.interleaved_arrays(format, stride, offset))
    }

    fn interleaved_arrays(&mut self, format: u32, stride: i32, offset: u64) -> GlResult {
        let l = interleaved_layout(format).ok_or(GlError::InvalidEnum)?;
        if stride < 0 {
            return Err(GlError::InvalidValue);
        }
        let str = if stride == 0 { l.s } else { stride as usize };
        let str = i32::try_from(str).map_err(|_| GlError::InvalidValue)?;
        let buffer = self.state.arrays.array_buffer;
        let tex = self.client_tex_kind();
        let a = &mut self.state.arrays;
        for k in [
            ArrayKind::EdgeFlag,
            ArrayKind::Index,
            ArrayKind::SecondaryColor,
            ArrayKind::FogCoord,
        ] {
            a.get_mut(k).enabled = false;
        }
        let set = |p: &mut ArrayPointer, size: i32, ty: u32, off: usize| {
            *p = ArrayPointer {
                enabled: true,
                size,
                ty,
                stride: str,
                offset: offset.wrapping_add(off as u64),
                buffer,
            };
        };
        match l.st {
            Some(st) => set(a.get_mut(tex), st, GL_FLOAT, 0),
            None => a.get_mut(tex).enabled = false,
        }
        match l.sc {
            Some((sc, tc)) => set(&mut a.color, sc, tc, l.pc),
            None => a.color.enabled = false,
        }
        if l.en {
            set(&mut a.normal, 3, GL_FLOAT, l.pn);
        } else {
            a.normal.enabled = false;
        }
        set(&mut a.vertex, l.sv, GL_FLOAT, l.pv);
        Ok(())
    }
}

/// The error of a gl*Pointer call for array `kind` (spec 2.8, table 2.4): a size the array
/// does not take or a negative stride is INVALID_VALUE, a type it does not take INVALID_ENUM.
pub fn pointer_error(kind: ArrayKind, size: i32, ty: u32, stride: i32) -> Option<GlError> {
    const COORDS: &[u32] = &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE];
    let (sizes, types): (&[i32], &[u32]) = match kind {
        ArrayKind::Vertex => (&[2, 3, 4], COORDS),
        ArrayKind::Normal => (&[3], &[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
        ArrayKind::Color => (&[3, 4], COLOR_TYPES),
        ArrayKind::SecondaryColor => (&[3], COLOR_TYPES),
        ArrayKind::Index => (
            &[1],
            &[GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE],
        ),
        ArrayKind::TexCoord(_) => (&[1, 2, 3, 4], COORDS),
        ArrayKind::FogCoord => (&[1], &[GL_FLOAT, GL_DOUBLE]),
        ArrayKind::EdgeFlag => (&[1], &[GL_UNSIGNED_BYTE]),
    };
    if stride < 0 || !sizes.contains(&size) {
        Some(GlError::InvalidValue)
    } else if !types.contains(&ty) {
        Some(GlError::InvalidEnum)
    } else {
        None
    }
}

/// Colour array types (spec 2.8, table 2.4).
const COLOR_TYPES: &[u32] = &[
    GL_BYTE,
    GL_UNSIGNED_BYTE,
    GL_SHORT,
    GL_UNSIGNED_SHORT,
    GL_INT,
    GL_UNSIGNED_INT,
    GL_FLOAT,
    GL_DOUBLE,
];

/// One row of table 2.5.
struct Interleaved {
    /// Texture coordinate size (et true).
    st: Option<i32>,
    /// Colour size and type (ec true).
    sc: Option<(i32, u32)>,
    /// Normal present.
    en: bool,
    sv: i32,
    pc: usize,
    pn: usize,
    pv: usize,
    s: usize,
}

fn interleaved_layout(format: u32) -> Option<Interleaved> {
    let f = type_size(GL_FLOAT);
    // c: 4 unsigned bytes rounded up to a multiple of f.
    let c = 4usize.div_ceil(f) * f;
    let ub = GL_UNSIGNED_BYTE;
    let fl = GL_FLOAT;
    let row = |st, sc, en, sv, pc, pn, pv, s| Interleaved {
        st,
        sc,
        en,
        sv,
        pc,
        pn,
        pv,
        s,
    };
    Some(match format {
        GL_V2F => row(None, None, false, 2, 0, 0, 0, 2 * f),
        GL_V3F => row(None, None, false, 3, 0, 0, 0, 3 * f),
        GL_C4UB_V2F => row(None, Some((4, ub)), false, 2, 0, 0, c, c + 2 * f),
        GL_C4UB_V3F => row(None, Some((4, ub)), false, 3, 0, 0, c, c + 3 * f),
        GL_C3F_V3F => row(None, Some((3, fl)), false, 3, 0, 0, 3 * f, 6 * f),
        GL_N3F_V3F => row(None, None, true, 3, 0, 0, 3 * f, 6 * f),
        GL_C4F_N3F_V3F => row(None, Some((4, fl)), true, 3, 0, 4 * f, 7 * f, 10 * f),
        GL_T2F_V3F => row(Some(2), None, false, 3, 0, 0, 2 * f, 5 * f),
        GL_T4F_V4F => row(Some(4), None, false, 4, 0, 0, 4 * f, 8 * f),
        GL_T2F_C4UB_V3F => row(
            Some(2),
            Some((4, ub)),
            false,
            3,
            2 * f,
            0,
            c + 2 * f,
            c + 5 * f,
        ),
        GL_T2F_C3F_V3F => row(Some(2), Some((3, fl)), false, 3, 2 * f, 0, 5 * f, 8 * f),
        GL_T2F_N3F_V3F => row(Some(2), None, true, 3, 0, 2 * f, 5 * f, 8 * f),
        GL_T2F_C4F_N3F_V3F => row(Some(2), Some((4, fl)), true, 3, 2 * f, 6 * f, 9 * f, 12 * f),
        GL_T4F_C4F_N3F_V4F => row(
            Some(4),
            Some((4, fl)),
            true,
            4,
            4 * f,
            8 * f,
            11 * f,
            15 * f,
        ),
        _ => return None,
    })
}
