//! The gl*Pointer commands and glInterleavedArrays (spec 2.8, 2.9.1): they record each
//! array's layout and address, and the GL_ARRAY_BUFFER binding current at the call as the
//! array's buffer binding (then the address is an offset into that buffer).

use super::arrays::{type_size, ArrayPointer};
use crate::context::Context;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::types::ArrayKind;

impl Context {
    /// Validates and stores one array's layout: sizes not in `sizes` are INVALID_VALUE,
    /// types not in `types` INVALID_ENUM, negative strides INVALID_VALUE.
    fn set_pointer(
        &mut self,
        kind: ArrayKind,
        (size, sizes): (i32, &[i32]),
        (ty, types): (u32, &[u32]),
        stride: i32,
        ptr: usize,
    ) {
        self.run(|c| {
            if stride < 0 || !sizes.contains(&size) {
                return Err(GlError::InvalidValue);
            }
            if !types.contains(&ty) {
                return Err(GlError::InvalidEnum);
            }
            let buffer = c.state.arrays.array_buffer;
            let a = c.state.arrays.get_mut(kind);
            a.size = size;
            a.ty = ty;
            a.stride = stride;
            a.ptr = ptr;
            a.buffer = buffer;
            Ok(())
        })
    }

    fn client_tex_kind(&self) -> ArrayKind {
        ArrayKind::TexCoord(self.state.arrays.client_active as u8)
    }

    pub(crate) fn cmd_vertex_pointer(&mut self, size: i32, ty: u32, stride: i32, ptr: usize) {
        const T: &[u32] = &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE];
        self.set_pointer(ArrayKind::Vertex, (size, &[2, 3, 4]), (ty, T), stride, ptr);
    }
    pub(crate) fn cmd_normal_pointer(&mut self, ty: u32, stride: i32, ptr: usize) {
        const T: &[u32] = &[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE];
        self.set_pointer(ArrayKind::Normal, (3, &[3]), (ty, T), stride, ptr);
    }
    pub(crate) fn cmd_color_pointer(&mut self, size: i32, ty: u32, stride: i32, ptr: usize) {
        let k = ArrayKind::Color;
        self.set_pointer(k, (size, &[3, 4]), (ty, COLOR_TYPES), stride, ptr);
    }
    pub(crate) fn cmd_secondary_color_pointer(
        &mut self,
        size: i32,
        ty: u32,
        stride: i32,
        ptr: usize,
    ) {
        let k = ArrayKind::SecondaryColor;
        self.set_pointer(k, (size, &[3]), (ty, COLOR_TYPES), stride, ptr);
    }
    pub(crate) fn cmd_index_pointer(&mut self, ty: u32, stride: i32, ptr: usize) {
        const T: &[u32] = &[GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE];
        self.set_pointer(ArrayKind::Index, (1, &[1]), (ty, T), stride, ptr);
    }
    pub(crate) fn cmd_tex_coord_pointer(&mut self, size: i32, ty: u32, stride: i32, ptr: usize) {
        const T: &[u32] = &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE];
        let k = self.client_tex_kind();
        self.set_pointer(k, (size, &[1, 2, 3, 4]), (ty, T), stride, ptr);
    }
    pub(crate) fn cmd_fog_coord_pointer(&mut self, ty: u32, stride: i32, ptr: usize) {
        const T: &[u32] = &[GL_FLOAT, GL_DOUBLE];
        self.set_pointer(ArrayKind::FogCoord, (1, &[1]), (ty, T), stride, ptr);
    }
    pub(crate) fn cmd_edge_flag_pointer(&mut self, stride: i32, ptr: usize) {
        const T: &[u32] = &[GL_UNSIGNED_BYTE];
        let ty = GL_UNSIGNED_BYTE;
        self.set_pointer(ArrayKind::EdgeFlag, (1, &[1]), (ty, T), stride, ptr);
    }

    /// Spec 2.8, table 2.5: sets up to three arrays and the vertex array from one interleaved
    /// block; the edge flag, index, secondary colour and fog coordinate arrays are disabled.
    pub(crate) fn cmd_interleaved_arrays(&mut self, format: u32, stride: i32, ptr: usize) {
        self.run(|c| c.interleaved_arrays(format, stride, ptr))
    }

    fn interleaved_arrays(&mut self, format: u32, stride: i32, ptr: usize) -> GlResult {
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
                ptr: ptr.wrapping_add(off),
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
