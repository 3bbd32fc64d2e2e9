//! glXUseXFont (GLX 1.4 section 3.6.1): bitmap display lists from an X font. Owner: glxdraw helper.
