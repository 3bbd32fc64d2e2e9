//! Viewport and depth range (spec 2.11.1; table 6.9): the GL_VIEWPORT_BIT attribute group.

#[derive(Clone, Debug, PartialEq)]
pub struct ViewportState {
    /// GL_VIEWPORT x, y, width, height: 0,0 and the window size at first make-current.
    pub viewport: [i32; 4],
    /// GL_DEPTH_RANGE near, far: 0, 1 (clamped to [0,1] by glDepthRange).
    pub depth_range: [f64; 2],
}

impl Default for ViewportState {
    fn default() -> Self {
        ViewportState {
            viewport: [0, 0, 0, 0],
            depth_range: [0.0, 1.0],
        }
    }
}
