//! libX11 and libXext loaded at run time (x11-dl), X error trapping. Owner: glxdraw helper.
