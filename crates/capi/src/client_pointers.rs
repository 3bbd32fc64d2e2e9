//! The client addresses of the vertex arrays (spec 2.8): client state that only the client
//! side knows. Commands carry no host address (`gl::Command`): a gl*Pointer call sends the
//! array's layout and, when an ARRAY_BUFFER is bound, its offset into that buffer; with no
//! buffer bound it sends offset 0 and the address stays here, so that a draw can copy the
//! elements it uses (`draw::copy_arrays`) and glGetPointerv can answer it. For each array the
//! server's offset is relative to the address recorded here (0, or the component offset of
//! glInterleavedArrays, which sets several arrays from one address).
//!
//! An address is recorded only for the arrays the call really sets (`Context::pointer_targets`:
//! none when it fails), and glPushClientAttrib / glPopClientAttrib save and restore the
//! addresses in step with the server's client attribute stack (GL_CLIENT_VERTEX_ARRAY_BIT,
//! spec 6.1.14).

use gl::enums::*;
use gl::{ArrayKind, Command, Reply};

use crate::current::CapiContext;

/// The recorded addresses, by array, and the stack glPushClientAttrib saves them on.
#[derive(Debug, Default)]
pub struct ClientPointers {
    base: Vec<(ArrayKind, usize)>,
    /// One frame per server client-attribute frame: its mask and the addresses then.
    stack: Vec<(u32, Vec<(ArrayKind, usize)>)>,
}

impl ClientPointers {
    /// The address recorded for `kind` (0: none, a null pointer).
    pub fn base(&self, kind: ArrayKind) -> usize {
        self.base
            .iter()
            .find(|(k, _)| *k == kind)
            .map_or(0, |&(_, a)| a)
    }

    /// After glPushClientAttrib (`mask`) or glPopClientAttrib (None) moved the server's client
    /// attribute stack from depth `before` to `after`: the addresses follow (a frame is pushed
    /// or popped exactly when the server's depth changed).
    pub fn track_client_attrib(&mut self, mask: Option<u32>, before: usize, after: usize) {
        if after > before {
            self.stack.push((mask.unwrap_or(0), self.base.clone()));
        } else if after < before {
            if let Some((mask, base)) = self.stack.pop() {
                if mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0 {
                    self.base = base;
                }
            }
        }
    }

    fn set(&mut self, kind: ArrayKind, addr: usize) {
        match self.base.iter_mut().find(|(k, _)| *k == kind) {
            Some(e) => e.1 = addr,
            None => self.base.push((kind, addr)),
        }
    }
}

/// The address of array `kind`'s element 0 in client memory: the recorded address plus the
/// server's offset (None for arrays sourced from a buffer object).
pub fn client_address(cx: &CapiContext, kind: ArrayKind, offset: u64) -> usize {
    cx.pointers
        .base(kind)
        .wrapping_add(usize::try_from(offset).unwrap_or(usize::MAX))
}

impl CapiContext {
    /// Runs a gl*Pointer / glInterleavedArrays call: `make` builds its command from the
    /// offset it sends (the pointer with a buffer bound, else 0), and the address is
    /// recorded for the arrays the call sets.
    pub fn set_pointer(&mut self, pointer: usize, make: impl FnOnce(u64) -> Command) {
        let buffer = self.gl.array_buffer_binding() != 0;
        let cmd = make(if buffer { pointer as u64 } else { 0 });
        let kinds = self.gl.pointer_targets(&cmd);
        self.execute(cmd);
        for kind in kinds {
            self.pointers.set(kind, if buffer { 0 } else { pointer });
        }
    }

    /// glGetPointerv: the server's answer, plus the recorded address for the vertex arrays
    /// that live in client memory.
    pub fn get_pointer(&mut self, pname: u32) -> Reply {
        let reply = self.execute(Command::GetPointerv { pname });
        let kind = match pname {
            GL_VERTEX_ARRAY_POINTER => ArrayKind::Vertex,
            GL_NORMAL_ARRAY_POINTER => ArrayKind::Normal,
            GL_COLOR_ARRAY_POINTER => ArrayKind::Color,
            GL_SECONDARY_COLOR_ARRAY_POINTER => ArrayKind::SecondaryColor,
            GL_INDEX_ARRAY_POINTER => ArrayKind::Index,
            GL_FOG_COORD_ARRAY_POINTER => ArrayKind::FogCoord,
            GL_EDGE_FLAG_ARRAY_POINTER => ArrayKind::EdgeFlag,
            GL_TEXTURE_COORD_ARRAY_POINTER => {
                let unit = self.get_int(GL_CLIENT_ACTIVE_TEXTURE) as u32;
                ArrayKind::TexCoord(unit.wrapping_sub(GL_TEXTURE0) as u8)
            }
            _ => return reply,
        };
        match reply {
            Reply::Pointer(offset) if !self.gl.array_in_buffer(kind) => {
                Reply::Pointer(client_address(self, kind, offset) as u64)
            }
            other => other,
        }
    }
}
