//! Evaluators (spec 5.1). Owner: state. The map state is in `crate::state::eval`.

mod cmds;
