//! GLX contexts and make-current (GLX 1.4 sections 3.3.7, 3.3.8). Owner: glx helper.
