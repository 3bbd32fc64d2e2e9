//! All GL 1.5 state (spec chapter 6, tables 6.x), one module per attribute group.
//! Owner: state. Initial values follow the tables; setters validate and raise the spec's errors.

mod cmds;

#[derive(Clone, Debug, Default)]
pub struct State {}

impl State {
    /// Sets viewport and scissor box to the window size (first make-current).
    pub(crate) fn set_window_size(&mut self, w: i32, h: i32) {
        let _ = (w, h);
    }
}
