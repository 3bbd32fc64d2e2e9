//! The exported glX* entry points (GLX 1.4 chapter 3). Owner: glx helper.
