//! Buffer objects (spec 2.9) and occlusion queries (spec 4.1.6A). Owner: objects.

mod cmds;

#[derive(Debug, Default)]
pub struct Objects {}
