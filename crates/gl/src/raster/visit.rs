//! Finishing the rendering with a look at every tile: `Context::finish_visiting` draws what
//! is binned and then calls a visitor on each tile of a framebuffer, in the same parallel
//! pass over the tiles when it can, so that the visitor reads a tile's pixels while they are
//! still in the cache of the core that drew them.
//!
//! Why: glXSwapBuffers converts the whole back buffer into the window system's image (3 MB at
//! 1024x768). As a pass of its own after the drawing, that conversion read every tile back
//! from memory (the frame's colour and depth do not fit in a core's cache) and was one more
//! fork-join of the worker threads per frame. Done as each tile is drawn, it costs neither.
//!
//! The visitor sees the tile after every primitive sent before the call is drawn (spec 5.1:
//! glFinish's guarantee), with its deferred clears still deferred (read it through
//! `Tile::color_view` and friends). Each tile is visited exactly once, on any thread.

use super::Renderer;
use crate::framebuffer::{SharedFramebuffer, Tile};
use rayon::prelude::*;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::Arc;

/// What `finish_visiting` calls for every tile: its index in `Framebuffer::tiles` and the tile.
type TileVisitor<'a> = &'a (dyn Fn(usize, &Tile) + Sync);

impl Renderer {
    /// Draws everything binned so far (as `flush`) and visits every tile of `fb`.
    pub(super) fn finish_visiting(&mut self, fb: &SharedFramebuffer, visit: TileVisitor<'_>) {
        let fused = self.pipeline.as_ref().is_none_or(|p| p.in_flight() == 0)
            && self.scene.fb.as_ref().is_none_or(|f| Arc::ptr_eq(f, fb));
        if !fused {
            self.flush();
        }
        let scene = &self.scene;
        let mut guard = fb.lock().unwrap_or_else(|e| e.into_inner());
        let (fbx, _) = guard.tile_grid();
        let draw = fused && scene.entries > 0 && scene.fb.is_some();
        // A panic is resumed once the lock is released, so that it does not poison it.
        let passed = catch_unwind(AssertUnwindSafe(|| {
            guard
                .tiles_mut_deferred()
                .par_iter_mut()
                .enumerate()
                .map(|(i, t)| {
                    let (tx, ty) = (i as u32 % fbx, i as u32 / fbx);
                    let passed = if draw && tx < scene.tiles_x && ty < scene.tiles_y {
                        scene.draw_tile((ty * scene.tiles_x + tx) as usize, t)
                    } else {
                        0
                    };
                    visit(i, t);
                    passed
                })
                .sum::<u64>()
        }));
        drop(guard);
        if fused {
            self.scene.reset();
        }
        self.samples_passed += passed.unwrap_or_else(|p| resume_unwind(p));
    }
}

impl crate::context::Context {
    /// Completes all rendering (as `finish`) and calls `visit` on every tile of `fb` (the
    /// draw framebuffer, normally), each once, possibly on several threads at a time: see
    /// the module docs.
    pub fn finish_visiting(
        &mut self,
        fb: &SharedFramebuffer,
        visit: &(dyn Fn(usize, &Tile) + Sync),
    ) {
        self.renderer.finish_visiting(fb, visit);
    }
}
