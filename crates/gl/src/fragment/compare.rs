//! The comparison functions shared by the alpha, stencil and depth tests (spec 4.1.4-4.1.6):
//! GL_NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS. An unknown value never
//! reaches here (the state setters reject it); it behaves as GL_ALWAYS.

use crate::enums::*;

/// Whether `incoming func stored` holds.
#[inline(always)]
pub fn compare<T: PartialOrd>(func: u32, incoming: T, stored: T) -> bool {
    match func {
        GL_NEVER => false,
        GL_LESS => incoming < stored,
        GL_EQUAL => incoming == stored,
        GL_LEQUAL => incoming <= stored,
        GL_GREATER => incoming > stored,
        GL_NOTEQUAL => incoming != stored,
        GL_GEQUAL => incoming >= stored,
        _ => true,
    }
}

/// Each function's result for incoming less than, equal to and greater than stored.
#[cfg(test)]
pub const TRUTH_TABLE: [(u32, [bool; 3]); 8] = [
    (GL_NEVER, [false, false, false]),
    (GL_LESS, [true, false, false]),
    (GL_EQUAL, [false, true, false]),
    (GL_LEQUAL, [true, true, false]),
    (GL_GREATER, [false, false, true]),
    (GL_NOTEQUAL, [true, false, true]),
    (GL_GEQUAL, [false, true, true]),
    (GL_ALWAYS, [true, true, true]),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function() {
        for (f, want) in TRUTH_TABLE {
            assert_eq!(
                [compare(f, 1, 2), compare(f, 2, 2), compare(f, 3, 2)],
                want,
                "{f:#x}"
            );
        }
    }
}
