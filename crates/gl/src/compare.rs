//! The comparison functions shared by the alpha, stencil and depth tests (spec 4.1.4-4.1.6)
//! and the depth-texture comparison (spec 3.8.14, ARB_shadow's TEXTURE_COMPARE_FUNC):
//! GL_NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS. An unknown value never
//! reaches here (the state setters reject it); it behaves as GL_ALWAYS. `compare` decides one
//! comparison; `CompareMask` is the same function taken apart once, so that lane loops test
//! without branching. A leaf module: the texture sampler and the fragment stage both use it.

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

/// A comparison function as its results for incoming less than, equal to and greater than
/// stored, each all ones or zero.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CompareMask {
    lt: u32,
    eq: u32,
    gt: u32,
}

impl CompareMask {
    #[inline(always)]
    pub fn new(func: u32) -> Self {
        // GL_NEVER..GL_ALWAYS are 0x200 | less | equal << 1 | greater << 2.
        let k = func.wrapping_sub(GL_NEVER);
        let k = if k < 8 { k } else { GL_ALWAYS - GL_NEVER };
        let bit = |i: u32| 0u32.wrapping_sub((k >> i) & 1);
        CompareMask {
            lt: bit(0),
            eq: bit(1),
            gt: bit(2),
        }
    }

    /// All ones when `compare(func, incoming, stored)` holds, else zero.
    #[inline(always)]
    pub fn test<T: PartialOrd>(self, incoming: T, stored: T) -> u32 {
        let m = |c: bool| 0u32.wrapping_sub(c as u32);
        (m(incoming < stored) & self.lt)
            | (m(incoming == stored) & self.eq)
            | (m(incoming > stored) & self.gt)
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

    #[test]
    fn masks_are_compare() {
        for f in (GL_NEVER..=GL_ALWAYS).chain([0, 0x1234, !0]) {
            let m = CompareMask::new(f);
            for (a, b) in [(1u32, 2u32), (2, 2), (3, 2), (0, !0), (!0, 0)] {
                let want = if compare(f, a, b) { !0 } else { 0 };
                assert_eq!(m.test(a, b), want, "{f:#x} {a} {b}");
            }
        }
    }
}
