//! Texture objects and images (spec 3.8). Owner: texture.

mod cmds;

#[derive(Debug, Default)]
pub struct Textures {}
