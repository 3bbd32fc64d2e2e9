//! Selection mode (spec 5.2): the name stack, hit detection with the minimum and maximum
//! window z of the clipped primitives, and hit records written to the selection array.

/// Maximum depth of the name stack (GL_MAX_NAME_STACK_DEPTH).
pub(crate) const MAX_NAME_STACK_DEPTH: usize = crate::limits::MAX_NAME_STACK_DEPTH as usize;

#[derive(Clone, Debug, Default)]
pub(crate) struct Select {
    /// glSelectBuffer has been called.
    pub set: bool,
    /// Maximum number of values (n).
    pub size: usize,
    pub data: Vec<u32>,
    pub names: Vec<u32>,
    /// A hit has occurred since the last record.
    pub hit: bool,
    pub min_z: f32,
    pub max_z: f32,
    pub hits: i32,
    pub overflow: bool,
}

/// A depth in [0,1] scaled to 2^32-1 and rounded (spec 5.2).
fn scale_depth(z: f32) -> u32 {
    (z.clamp(0.0, 1.0) as f64 * 4_294_967_295.0).round() as u32
}

impl Select {
    /// Starts selection mode.
    pub fn begin(&mut self) {
        self.data.clear();
        self.names.clear();
        self.hit = false;
        self.hits = 0;
        self.overflow = false;
    }

    /// Leaves selection mode: writes the pending record, returns (hits or -1, values).
    pub fn end(&mut self) -> (i32, Vec<u32>) {
        self.flush_hit();
        let count = if self.overflow { -1 } else { self.hits };
        let data = std::mem::take(&mut self.data);
        self.names.clear();
        self.hits = 0;
        self.overflow = false;
        (count, data)
    }

    /// Records a hit at window depth z.
    pub fn hit_z(&mut self, z: f32) {
        if self.hit {
            self.min_z = self.min_z.min(z);
            self.max_z = self.max_z.max(z);
        } else {
            self.hit = true;
            self.min_z = z;
            self.max_z = z;
        }
    }

    /// Writes the hit record if there has been a hit (called before each name-stack change).
    pub fn flush_hit(&mut self) {
        if !self.hit {
            return;
        }
        self.hit = false;
        self.hits += 1;
        let record = [
            self.names.len() as u32,
            scale_depth(self.min_z),
            scale_depth(self.max_z),
        ];
        for v in record.into_iter().chain(self.names.iter().copied()) {
            if self.data.len() < self.size {
                self.data.push(v);
            } else {
                self.overflow = true;
            }
        }
    }
}
