//! Presentation of a framebuffer into an X drawable (MIT-SHM or XPutImage). Owner: glxdraw helper.
