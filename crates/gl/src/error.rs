//! GL errors (spec 2.5). Each command that fails records its error in the context's error flag
//! (only the first one is kept until glGetError reads it) and otherwise has no effect.

use crate::enums::*;

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum GlError {
    InvalidEnum,
    InvalidValue,
    InvalidOperation,
    StackOverflow,
    StackUnderflow,
    OutOfMemory,
    TableTooLarge,
}

impl GlError {
    pub fn code(self) -> u32 {
        match self {
            GlError::InvalidEnum => GL_INVALID_ENUM,
            GlError::InvalidValue => GL_INVALID_VALUE,
            GlError::InvalidOperation => GL_INVALID_OPERATION,
            GlError::StackOverflow => GL_STACK_OVERFLOW,
            GlError::StackUnderflow => GL_STACK_UNDERFLOW,
            GlError::OutOfMemory => GL_OUT_OF_MEMORY,
            GlError::TableTooLarge => GL_TABLE_TOO_LARGE,
        }
    }
}

/// Result type of internal helpers: `Err` is recorded with `Context::set_error`.
pub type GlResult<T = ()> = Result<T, GlError>;
