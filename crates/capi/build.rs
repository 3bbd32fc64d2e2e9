//! Gives the cdylib the SONAME libGL.so.1, so that a program (or libGLU via libOpenGL.so.0)
//! that later dlopens "libGL.so.1" gets the copy of softgl that is already loaded.
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libGL.so.1");
    println!("cargo:rerun-if-changed=build.rs");
}
