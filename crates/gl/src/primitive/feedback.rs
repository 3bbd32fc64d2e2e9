//! Feedback mode (spec 5.3): primitives that would be rasterized are written to the feedback
//! array as tokens followed by vertices in the format of table 5.2.

use crate::enums::*;
use crate::raster::RasterVertex;

/// Feedback state: the array given by glFeedbackBuffer and what has been written to it.
#[derive(Clone, Debug, Default)]
pub(crate) struct Feedback {
    /// glFeedbackBuffer has been called.
    pub set: bool,
    /// Maximum number of values (n).
    pub size: usize,
    /// GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE or GL_4D_COLOR_TEXTURE.
    pub kind: u32,
    pub data: Vec<f32>,
    pub overflow: bool,
}

/// True for the five feedback types of table 5.2.
pub(crate) fn valid_kind(kind: u32) -> bool {
    matches!(
        kind,
        GL_2D | GL_3D | GL_3D_COLOR | GL_3D_COLOR_TEXTURE | GL_4D_COLOR_TEXTURE
    )
}

impl Feedback {
    /// Starts feedback mode: the array pointer goes back to the beginning.
    pub fn begin(&mut self) {
        self.data.clear();
        self.overflow = false;
    }

    /// Leaves feedback mode: (count, values), count -1 after an overflow.
    pub fn end(&mut self) -> (i32, Vec<f32>) {
        let data = std::mem::take(&mut self.data);
        let count = if self.overflow { -1 } else { data.len() as i32 };
        self.overflow = false;
        (count, data)
    }

    /// Writes one value, or sets the overflow flag when the array is full.
    pub fn value(&mut self, v: f32) {
        if self.data.len() < self.size {
            self.data.push(v);
        } else {
            self.overflow = true;
        }
    }

    pub fn token(&mut self, token: u32) {
        self.value(token as f32);
    }

    /// Writes a vertex: window x, y, z, clip w, colour and texture unit 0 as the type asks.
    pub fn vertex(&mut self, v: &RasterVertex) {
        self.value(v.win[0]);
        self.value(v.win[1]);
        if self.kind == GL_2D {
            return;
        }
        self.value(v.win[2]);
        if self.kind == GL_3D {
            return;
        }
        if self.kind == GL_4D_COLOR_TEXTURE {
            self.value(if v.win[3] != 0.0 { 1.0 / v.win[3] } else { 0.0 });
        }
        for c in v.color {
            self.value(c);
        }
        if self.kind == GL_3D_COLOR {
            return;
        }
        for t in v.tex[0] {
            self.value(t);
        }
    }
}
