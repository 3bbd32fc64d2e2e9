//! Object name allocation shared by textures, buffers and queries (spec 3.8.12, 2.9, 4.1.7):
//! glGen* returns previously unused names and marks them used; glDelete* makes them unused.

use std::collections::BTreeSet;

use crate::error::{GlError, GlResult};

/// The most names one glGen* call hands out (each costs a set entry).
pub const MAX_GENERATE: usize = 1 << 24;

/// The set of names in use for one kind of object (0 is never a name).
#[derive(Clone, Debug, Default)]
pub struct Names {
    used: BTreeSet<u32>,
}

impl Names {
    /// glGen*: `n` names not in use, lowest first, marked used. n < 0: INVALID_VALUE; more
    /// than `MAX_GENERATE` names at once: GL_OUT_OF_MEMORY.
    pub fn generate(&mut self, n: i32) -> GlResult<Vec<u32>> {
        if n < 0 {
            return Err(GlError::InvalidValue);
        }
        if n as usize > MAX_GENERATE {
            return Err(GlError::OutOfMemory);
        }
        let mut out = Vec::new();
        out.try_reserve_exact(n as usize)
            .map_err(|_| GlError::OutOfMemory)?;
        let mut candidate = 1u32;
        while out.len() < n as usize {
            if !self.used.contains(&candidate) {
                out.push(candidate);
            }
            candidate = candidate.checked_add(1).ok_or(GlError::OutOfMemory)?;
        }
        self.used.extend(out.iter().copied());
        Ok(out)
    }

    /// Marks a name used (binding an unused name creates the object, spec 3.8.12).
    pub fn mark(&mut self, name: u32) {
        if name != 0 {
            self.used.insert(name);
        }
    }

    pub fn release(&mut self, name: u32) {
        self.used.remove(&name);
    }

    pub fn is_used(&self, name: u32) -> bool {
        self.used.contains(&name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generates_unused_names() {
        let mut n = Names::default();
        n.mark(2);
        assert_eq!(n.generate(3).unwrap(), vec![1, 3, 4]);
        n.release(3);
        assert_eq!(n.generate(2).unwrap(), vec![3, 5]);
        assert_eq!(n.generate(-1), Err(GlError::InvalidValue));
        assert_eq!(n.generate(0).unwrap(), Vec::<u32>::new());
        assert_eq!(n.generate(i32::MAX), Err(GlError::OutOfMemory));
    }
}
