//! Plain data carried by commands and replies. Shared by every module, the C ABI and the wire:
//! owned values only (heap payloads of commands that display lists store are `Arc` slices, so
//! a list runs its commands without copying them), no host addresses.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

/// Bytes of client memory copied by the C ABI (shared: cloning a command does not copy them).
pub type Bytes = Arc<[u8]>;

/// A shared slice of values a stored command holds (glCallLists names, evaluator control
/// points, pixel maps, texture priorities).
pub type Shared<T> = Arc<[T]>;

/// Client pixel data (glDrawPixels, glBitmap, glTexImage, glTexSubImage, glPolygonStipple) with
/// the unpack modes current when the C ABI copied it (spec 3.6.1): the command decodes it by
/// these, not by the server's pixel-store state, so a display list keeps its compile-time
/// layout (spec 5.4: client state applies when a command is compiled).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pixels {
    pub unpack: PixelStoreModes,
    pub bytes: Bytes,
}

/// One set of pixel storage modes: `State` holds one for PACK and one for UNPACK
/// (`State::pack`, `State::unpack`). Initial values per table 6.17.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct PixelStoreModes {
    pub swap_bytes: bool,
    pub lsb_first: bool,
    pub row_length: i32,
    pub image_height: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub skip_images: i32,
    /// 1, 2, 4 or 8.
    pub alignment: i32,
}

impl Default for PixelStoreModes {
    fn default() -> Self {
        PixelStoreModes {
            swap_bytes: false,
            lsb_first: false,
            row_length: 0,
            image_height: 0,
            skip_rows: 0,
            skip_pixels: 0,
            skip_images: 0,
            alignment: 4,
        }
    }
}

/// Up to four parameter values of a `glLight`/`glMaterial`/`glFog`/`glTexParameter`/... call,
/// in the type the application used, so the server can apply the spec's conversions
/// (table 2.9 / section 6.1.2): integer colours map linearly to [-1,1], other integers do not.
/// Only the first `count(pname)` values are meaningful; the rest are zero.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Params {
    I([i32; 4]),
    F([f32; 4]),
    D([f64; 4]),
}

impl Params {
    /// The values as f64, without any colour normalisation.
    pub fn as_f64(&self) -> [f64; 4] {
        match *self {
            Params::I(v) => v.map(|x| x as f64),
            Params::F(v) => v.map(|x| x as f64),
            Params::D(v) => v,
        }
    }
    /// The values as f32, without any colour normalisation.
    pub fn as_f32(&self) -> [f32; 4] {
        self.as_f64().map(|x| x as f32)
    }
}

/// Which client-side vertex array a block of copied bytes belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum ArrayKind {
    Vertex,
    Normal,
    Color,
    SecondaryColor,
    Index,
    FogCoord,
    EdgeFlag,
    /// Texture coordinate array of texture unit N (0-based).
    TexCoord(u8),
}

/// Client memory of vertex arrays (spec 2.8), copied by the C ABI at the draw call for the
/// elements the draw uses, each block with its own layout. Arrays sourced from a buffer
/// object are not copied by the C ABI: the server reads them itself, except in a display
/// list, whose compiled draws hold every enabled array (`complete`), buffer data included
/// (spec 5.4: buffer data is dereferenced at compile time).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ClientArrays {
    /// Index of the first element present in every block.
    pub first: i32,
    /// Number of elements present in every block.
    pub count: i32,
    pub blocks: Shared<ArrayBlock>,
    /// The blocks are every enabled array of the draw: the server's array state is not read.
    pub complete: bool,
}

/// One array's copied elements and their layout (as its gl*Pointer call gave it).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArrayBlock {
    pub kind: ArrayKind,
    /// Components per element (GL_*_ARRAY_SIZE).
    pub size: i32,
    /// Component type (GL_*_ARRAY_TYPE).
    pub ty: u32,
    /// Bytes from one element to the next in `bytes` (the effective stride).
    pub stride: u32,
    /// Element `first` starts at byte 0.
    pub bytes: Bytes,
}

impl ClientArrays {
    pub fn block(&self, kind: ArrayKind) -> Option<&ArrayBlock> {
        self.blocks.iter().find(|b| b.kind == kind)
    }
}

/// The indices of a glDrawElements / glDrawRangeElements call.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Indices {
    /// Copied from client memory and widened to u32.
    Client(Shared<u32>),
    /// Read by the server from the bound ELEMENT_ARRAY_BUFFER: `ty` is GL_UNSIGNED_BYTE/SHORT/INT.
    Buffer { ty: u32, offset: u64 },
}

/// What a command returns to its caller. Commands that return nothing give `Reply::None`.
/// Serde: the wire's replies to requests (`crates/wire`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Reply {
    None,
    Bool(bool),
    Int(i32),
    Uint(u32),
    Bools(Vec<bool>),
    Ints(Vec<i32>),
    Uints(Vec<u32>),
    Floats(Vec<f32>),
    Doubles(Vec<f64>),
    Bytes(Vec<u8>),
    Str(String),
    /// glGetPointerv: a buffer offset, or the offset of a client array in the block its pointer
    /// command named (the C ABI adds the client address it keeps, `capi::client_pointers`).
    Pointer(u64),
    /// glRenderMode leaving GL_FEEDBACK: the value count (negative on overflow) and the values.
    Feedback {
        count: i32,
        data: Vec<f32>,
    },
    /// glRenderMode leaving GL_SELECT: the hit count (negative on overflow) and the buffer words.
    Select {
        count: i32,
        data: Vec<u32>,
    },
}

impl Reply {
    pub fn as_int(&self) -> i32 {
        match self {
            Reply::Bool(b) => *b as i32,
            Reply::Int(i) => *i,
            Reply::Uint(u) => *u as i32,
            Reply::Feedback { count, .. } | Reply::Select { count, .. } => *count,
            _ => 0,
        }
    }
}
