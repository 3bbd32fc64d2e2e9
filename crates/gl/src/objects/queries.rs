//! Occlusion queries (spec 4.1.7, 6.1.12). The samples-passed count is the renderer's
//! `samples_passed` counter (owner: raster), read after flushing at BeginQuery and EndQuery, so
//! a result is always complete when EndQuery returns and QUERY_RESULT_AVAILABLE is TRUE.

use std::collections::HashMap;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Query {
    /// The result value: 0 when created.
    pub result: u64,
}

#[derive(Clone, Debug, Default)]
pub struct Queries {
    pub objects: HashMap<u32, Query>,
    /// The active SAMPLES_PASSED query and the renderer's counter when it began.
    pub active: Option<(u32, u64)>,
}
