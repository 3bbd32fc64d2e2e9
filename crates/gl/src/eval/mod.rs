//! Evaluators (spec 5.1). Owner: eval. The map state is in `crate::state::eval`.
//!
//! `cmds` defines maps and grids, `bezier` evaluates the Bernstein polynomials, `evaluate`
//! turns the enabled maps at a domain point into one vertex (glEvalCoord), and `mesh` walks
//! the grid (glEvalPoint, glEvalMesh). Evaluated vertices enter the vertex stage like glVertex
//! with their own attributes; display lists store the eval commands themselves (spec 5.4),
//! with the control points glMap copied when it was called.

mod bezier;
mod cmds;
mod evaluate;
mod mesh;
#[cfg(test)]
mod tests;
