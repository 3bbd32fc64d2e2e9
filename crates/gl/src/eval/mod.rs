//! Evaluators (spec 5.1). Owner: eval.

mod cmds;
