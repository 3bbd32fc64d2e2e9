//! Locking that ignores poisoning, for the share group's namespaces (`share`) and everything
//! else behind a lock. A panic while a lock was held (which the C ABI contains and reports as
//! GL_OUT_OF_MEMORY) leaves it poisoned; the data is still consistent enough to go on, as for
//! the rest of the context's state. A leaf module: the lists, texture and buffer namespaces
//! lock with it, and `share` holds those namespaces.

use std::sync::{Mutex, MutexGuard, RwLock, RwLockReadGuard, RwLockWriteGuard};

/// Locks `m`, poisoning ignored.
pub(crate) fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// Read-locks `l` (poisoning ignored, as in [`lock`]).
pub(crate) fn read<T>(l: &RwLock<T>) -> RwLockReadGuard<'_, T> {
    l.read().unwrap_or_else(|e| e.into_inner())
}

/// Write-locks `l` (poisoning ignored, as in [`lock`]).
pub(crate) fn write<T>(l: &RwLock<T>) -> RwLockWriteGuard<'_, T> {
    l.write().unwrap_or_else(|e| e.into_inner())
}
