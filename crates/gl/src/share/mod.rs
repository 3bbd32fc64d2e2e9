//! Share groups: the objects that contexts created with a share list have in common.
//!
//! GLX 1.4 sections 2.4 and 2.5 (and glXCreateContext, 3.3.7): contexts that share share their
//! display lists (and which list names are allocated) and their texture objects except the
//! ones named 0; ARB_vertex_buffer_object / spec 2.9 shares buffer objects the same way.
//! Everything else, query objects included, stays per context: the list base, the list being
//! compiled, the default textures (name 0), the proxy textures and every binding.
//!
//! Each shared namespace has its own lock, so that contexts current in different threads can
//! use one group at once (`Context` stays `Send`; a `ShareGroup` is `Send + Sync`):
//! - display lists: a `Mutex` around the name → `Arc<[Item]>` map, held only to look a list up,
//!   insert it (glEndList) or remove it (glDeleteLists), which makes those atomic as GLX
//!   requires. glCallList clones the list's `Arc` out and runs it without the lock, so a list
//!   deleted or redefined while it runs (by itself or by another thread) keeps running its
//!   copy, and nested glCallList never locks twice.
//! - texture objects: a `Mutex` around the name → `Arc<RwLock<TextureObject>>` map, held only
//!   to look a name up, create or remove it; the object's own `RwLock` is taken after the map
//!   lock is released (never the other way round), so the two locks cannot deadlock.
//! - buffer objects: an `RwLock` around the buffers (draw calls read them for the whole call,
//!   so several threads can draw from shared buffers at once; glBufferData writes).
//!
//! A single context locks each uncontended lock once per command that touches the namespace,
//! which costs a few nanoseconds; per-vertex commands touch none.

use std::sync::{Arc, Mutex, RwLock};

use crate::lists::ListStore;
use crate::objects::Buffers;
use crate::texture::TextureStore;

/// The shared namespaces of a group of contexts (cheap to clone: three `Arc`s).
#[derive(Clone, Debug, Default)]
pub struct ShareGroup {
    pub(crate) lists: Arc<Mutex<ListStore>>,
    pub(crate) textures: Arc<Mutex<TextureStore>>,
    pub(crate) buffers: Arc<RwLock<Buffers>>,
}

impl ShareGroup {
    /// A new group with no objects (what a context created without a share list has).
    pub fn new() -> ShareGroup {
        ShareGroup::default()
    }

    /// Whether `self` and `other` are the same group.
    pub fn same_as(&self, other: &ShareGroup) -> bool {
        Arc::ptr_eq(&self.lists, &other.lists)
    }
}

#[cfg(test)]
mod tests;
