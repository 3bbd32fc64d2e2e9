//! GLX drawables: windows, pixmaps, pbuffers (GLX 1.4 sections 3.3.4-3.3.6). Owner: glxdraw helper.
