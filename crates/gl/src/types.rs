//! Plain data carried by commands and replies. Shared by every module, the C ABI and the wire.

/// Up to four parameter values of a `glLight`/`glMaterial`/`glFog`/`glTexParameter`/... call,
/// in the type the application used, so the server can apply the spec's conversions
/// (table 2.9 / section 6.1.2): integer colours map linearly to [-1,1], other integers do not.
/// Only the first `count(pname)` values are meaningful; the rest are zero.
#[derive(Clone, Copy, Debug, PartialEq)]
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
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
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

/// Client memory of the enabled client-side arrays (those with no buffer object bound), copied
/// by the C ABI at the time of the draw call. Each block keeps the array's own layout (size, type
/// and effective stride come from the server's array state) and starts at element `first`.
/// Arrays sourced from a buffer object are not copied: the server reads them itself.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ClientArrays {
    /// Index of the first element present in every block.
    pub first: i32,
    /// Number of elements present in every block.
    pub count: i32,
    pub blocks: Vec<(ArrayKind, Vec<u8>)>,
}

impl ClientArrays {
    pub fn block(&self, kind: ArrayKind) -> Option<&[u8]> {
        self.blocks
            .iter()
            .find(|(k, _)| *k == kind)
            .map(|(_, b)| b.as_slice())
    }
}

/// The indices of a glDrawElements / glDrawRangeElements call.
#[derive(Clone, Debug, PartialEq)]
pub enum Indices {
    /// Copied from client memory and widened to u32.
    Client(Vec<u32>),
    /// Read by the server from the bound ELEMENT_ARRAY_BUFFER: `ty` is GL_UNSIGNED_BYTE/SHORT/INT.
    Buffer { ty: u32, offset: usize },
}

/// What a command returns to its caller. Commands that return nothing give `Reply::None`.
#[derive(Clone, Debug, PartialEq)]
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
    /// An address previously given by the client (glGetPointerv).
    Pointer(usize),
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
