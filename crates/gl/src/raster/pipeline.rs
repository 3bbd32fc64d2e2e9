//! The scene pipeline: full scenes are drawn by a render thread while the calling thread
//! keeps binning into the next one (as llvmpipe's scene queue does).
//!
//! Why: before, the calling thread binned a whole frame and then waited at the flush while
//! the tile workers set it up and drew it, so vertex work and rendering never overlapped.
//! Now a scene that reaches `Renderer::scene_tris` triangles is sent to the context's render
//! thread, which draws scenes one after another in the order they were sent (each with
//! rayon's workers, exactly as a flush draws one). A tile therefore still sees every
//! primitive in submission order, and the image is the same as with one scene per flush, for
//! any thread count. At most `MAX_IN_FLIGHT` scenes are queued; drawn scenes come back for
//! reuse, so steady-state drawing does not allocate. `Renderer::flush` (every reader of the
//! framebuffer, glFinish, make-current) waits until every sent scene is drawn.
//!
//! The thread is started by the first scene that is sent, so a context that never binns a
//! large scene has none. A panic while drawing is caught on the render thread and resumed on
//! the calling thread at the next wait, where the C ABI turns it into GL_OUT_OF_MEMORY as for
//! any other panic. If no thread can be started, scenes are drawn on the calling thread.

use super::scene::Scene;
use std::any::Any;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::thread::JoinHandle;

/// Scenes sent to the render thread and not yet returned, at most.
pub(super) const MAX_IN_FLIGHT: usize = 3;

/// A scene the render thread drew, sent back.
struct Drawn {
    scene: Scene,
    /// Fragments that passed the depth test, or the panic that stopped the drawing.
    result: Result<u64, Box<dyn Any + Send>>,
}

/// The render thread and the channels to it.
#[derive(Debug)]
pub(super) struct Pipeline {
    to_thread: Option<Sender<Scene>>,
    from_thread: Receiver<Drawn>,
    thread: Option<JoinHandle<()>>,
    /// Scenes sent and not yet received back.
    in_flight: usize,
}

impl std::fmt::Debug for Drawn {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Drawn").finish_non_exhaustive()
    }
}

/// Draws a scene, catching a panic.
fn draw(scene: &mut Scene) -> Result<u64, Box<dyn Any + Send>> {
    catch_unwind(AssertUnwindSafe(|| scene.draw()))
}

impl Pipeline {
    /// Starts a render thread; None when the system cannot.
    pub(super) fn start() -> Option<Pipeline> {
        let (to_thread, scenes) = channel::<Scene>();
        let (done, from_thread) = channel::<Drawn>();
        let thread = std::thread::Builder::new()
            .name("softgl-render".into())
            .spawn(move || {
                for mut scene in scenes {
                    let result = draw(&mut scene);
                    scene.reset();
                    if done.send(Drawn { scene, result }).is_err() {
                        break;
                    }
                }
            })
            .ok()?;
        Some(Pipeline {
            to_thread: Some(to_thread),
            from_thread,
            thread: Some(thread),
            in_flight: 0,
        })
    }

    pub(super) fn in_flight(&self) -> usize {
        self.in_flight
    }

    /// Sends a scene to be drawn after those sent before; gives it back when the render
    /// thread is gone.
    pub(super) fn send(&mut self, scene: Scene) -> Option<Scene> {
        let Some(tx) = &self.to_thread else {
            return Some(scene);
        };
        if let Err(e) = tx.send(scene) {
            return Some(e.0);
        }
        self.in_flight += 1;
        None
    }

    /// Waits for the oldest scene in flight; returns it (emptied) and its passed-fragment
    /// count, and resumes a panic that happened while drawing it. None when nothing is in
    /// flight.
    pub(super) fn receive(&mut self) -> Option<(Scene, u64)> {
        if self.in_flight == 0 {
            return None;
        }
        let d = self.from_thread.recv().ok()?;
        self.in_flight -= 1;
        match d.result {
            Ok(passed) => Some((d.scene, passed)),
            Err(panic) => resume_unwind(panic),
        }
    }
}

impl Drop for Pipeline {
    /// Lets the render thread draw what it was sent, then ends it.
    fn drop(&mut self) {
        self.to_thread = None;
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// Draws a scene on the calling thread (no render thread, or nothing in flight); returns
/// the passed-fragment count and leaves the scene empty. A panic propagates as it happens.
pub(super) fn draw_here(scene: &mut Scene) -> u64 {
    let passed = scene.draw();
    scene.reset();
    passed
}
