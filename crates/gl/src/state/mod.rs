//! All GL 1.5 state (spec chapter 6, tables 6.x), one module per attribute group.
//! Owner: state. Initial values follow the tables; setters validate and raise the spec's errors.

mod cmds;

#[derive(Clone, Debug, Default)]
pub struct State {
    /// glPixelStore PACK_* modes (spec 4.3.2, table 4.4). Added by pixel; type in `pixel`.
    pub(crate) pack: crate::pixel::PixelStoreModes,
    /// glPixelStore UNPACK_* modes (spec 3.6.1, table 3.1). Added by pixel.
    pub(crate) unpack: crate::pixel::PixelStoreModes,
    /// glPixelTransfer state (spec 3.6.3, table 3.2). Added by pixel.
    pub(crate) pixel_transfer: crate::pixel::PixelTransferModes,
    /// glPixelMap tables (spec 3.6.3, table 3.3). Added by pixel.
    pub(crate) pixel_maps: crate::pixel::PixelMaps,
}

impl State {
    /// Sets viewport and scissor box to the window size (first make-current).
    pub(crate) fn set_window_size(&mut self, w: i32, h: i32) {
        let _ = (w, h);
    }
}
