//! The scene pipeline: full scenes are drawn tile by tile by render threads, and by the
//! calling thread whenever it would otherwise wait, while the calling thread keeps binning
//! into the next scene (as llvmpipe's scene queue does, without its fork-join per scene).
//!
//! Why tiles as jobs: drawing each scene with a parallel pass over its tiles made every scene
//! a fork-join: a futex wake and sleep per scene, threads idle at each scene's end while the
//! last tiles were drawn (a sphere band touches few tiles), and one more runnable thread than
//! cores. Here the unit of work is a tile: a thread claims a tile and draws that tile's bins
//! of every scene queued, oldest first, then gives it back. A tile is claimed by one thread
//! at a time and draws scene N+1 only after scene N (`BinState::next`), so every tile still
//! sees every primitive in submission order (spec 2.1, 4.1) and the image is the same as with
//! one scene per flush, for any number of threads; scenes need no barrier between them.
//!
//! Threads: `Renderer::workers` render threads (the cores but one, so with the calling
//! thread there is one runnable thread per core), started by the first scene handed off. The
//! calling thread draws tiles too when it has to wait: when `MAX_IN_FLIGHT` scenes are queued
//! (back-pressure) and at a flush. A thread with nothing to do spins briefly on an event
//! counter before it sleeps, and a thread is woken only when it sleeps, so a steady stream
//! of scenes costs no futex calls.
//!
//! The framebuffer: while there is work, the first render thread to find it locks the
//! framebuffer, takes its tiles out (`Framebuffer::lend_tiles`) into the queue and holds the
//! lock (a *session*); when no tile is left to draw and none is claimed it puts them back and
//! unlocks. So other users of the framebuffer (another context, the window system) never see
//! it without its tiles, and nothing waits on the lock for long: a session ends as soon as
//! the work does. `Renderer::flush` (every reader of the framebuffer, glFinish, make-current)
//! helps draw until every scene sent is drawn and the session is closed. Drawn scenes come
//! back emptied for reuse, so steady-state drawing does not allocate.
//!
//! Panics: a panic while drawing a tile, on any thread, is caught there (the tile is given
//! back and counts as drawn) and resumed on the calling thread when its current wait ends,
//! where the C ABI turns it into GL_OUT_OF_MEMORY as for any other panic. If no thread can be
//! started, scenes are drawn on the calling thread.

use super::scene::Scene;
use crate::framebuffer::Tile;
use std::any::Any;
use std::collections::VecDeque;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;

/// Scenes queued and not yet drawn, at most; the calling thread helps draw beyond that.
pub(super) const MAX_IN_FLIGHT: usize = 4;

/// Checks of the event counter a thread with nothing to do spins through before it sleeps
/// (a few microseconds: about the time the calling thread takes to bin a few triangles).
const SPINS: u32 = 400;

/// What is left to draw in one bin (a tile of the scenes' grid).
#[derive(Clone, Copy, Debug, Default)]
struct BinState {
    /// Scenes in flight with entries here that are not drawn yet.
    pending: u32,
    /// Sequence number of the first scene not drawn here yet.
    next: u64,
    /// A thread is drawing this tile.
    claimed: bool,
    /// In `Queue::ready`.
    queued: bool,
}

/// Whether the framebuffer's tiles are in the queue.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Session {
    /// In the framebuffer; unlocked by the pipeline.
    Closed,
    /// A render thread is locking the framebuffer to take them, or putting them back.
    Changing,
    /// In `Queue::tiles`, the framebuffer locked by the render thread that took them.
    Open,
}

/// A claimed tile: its bin, the tile (None when the framebuffer has no such tile, after a
/// resize behind the renderer's back), and the scenes `[from, end)` it draws (those of them
/// with entries in the bin are in the claiming thread's buffer, oldest first).
struct Job {
    bin: usize,
    tile: Option<Tile>,
    from: u64,
    end: u64,
}

/// The shared state, behind `Shared::queue`.
struct Queue {
    /// Scenes in flight, oldest first, each with the number of its bins not drawn yet;
    /// `first` is the sequence number of the oldest.
    scenes: VecDeque<(Arc<Scene>, usize)>,
    first: u64,
    /// Per bin of the scenes' grid (`tiles_x` bins a row).
    bins: Vec<BinState>,
    tiles_x: u32,
    /// Bins with something to draw and not claimed, in the order their work arrived.
    ready: VecDeque<usize>,
    session: Session,
    /// The framebuffer's tiles while the session is open (None: claimed), and its grid.
    tiles: Vec<Option<Tile>>,
    grid: (u32, u32),
    /// Tiles claimed.
    claimed: usize,
    /// Fragments that passed the depth test, not yet collected by the calling thread.
    passed: u64,
    /// Drawn scenes, not yet collected.
    retired: Vec<Arc<Scene>>,
    /// The first panic while drawing, not yet resumed.
    panic: Option<Box<dyn Any + Send>>,
    /// The render threads end once everything queued is drawn.
    stop: bool,
    workers_waiting: usize,
    caller_waiting: bool,
}

impl Queue {
    fn new() -> Self {
        Queue {
            scenes: VecDeque::new(),
            first: 0,
            bins: Vec::new(),
            tiles_x: 0,
            ready: VecDeque::new(),
            session: Session::Closed,
            tiles: Vec::new(),
            grid: (0, 0),
            claimed: 0,
            passed: 0,
            retired: Vec::new(),
            panic: None,
            stop: false,
            workers_waiting: 0,
            caller_waiting: false,
        }
    }

    /// The framebuffer tile of bin `b`, when the framebuffer has one.
    fn tile_index(&self, b: usize) -> Option<usize> {
        let tiles_x = self.tiles_x.max(1) as usize;
        let (tx, ty) = (b % tiles_x, b / tiles_x);
        let (fx, fy) = (self.grid.0 as usize, self.grid.1 as usize);
        (tx < fx && ty < fy).then_some(ty * fx + tx)
    }

    /// Queues a scene after those in flight.
    fn push(&mut self, scene: Scene) {
        let n = scene.bins.len();
        if self.scenes.is_empty() && self.claimed == 0 {
            // Nothing in flight: the grid may be new.
            self.bins.clear();
            self.bins.resize(n, BinState::default());
            self.tiles_x = scene.tiles_x;
            self.ready.clear();
        }
        debug_assert_eq!(n, self.bins.len(), "scenes in flight share a tile grid");
        let mut work = 0;
        for (b, st) in self.bins.iter_mut().enumerate() {
            if !scene.has_work(b) {
                continue;
            }
            work += 1;
            st.pending += 1;
            if !st.claimed && !st.queued {
                st.queued = true;
                self.ready.push_back(b);
            }
        }
        self.scenes.push_back((Arc::new(scene), work));
        self.retire();
    }

    /// Moves the drawn scenes at the front to `retired`.
    fn retire(&mut self) {
        while self.scenes.front().is_some_and(|s| s.1 == 0) {
            if let Some((s, _)) = self.scenes.pop_front() {
                self.retired.push(s);
            }
            self.first += 1;
        }
    }

    /// Claims the oldest ready tile (session open); `buf` gets the scenes to draw in it.
    fn claim(&mut self, buf: &mut Vec<Arc<Scene>>) -> Option<Job> {
        if self.session != Session::Open {
            return None;
        }
        let bin = self.ready.pop_front()?;
        let st = &mut self.bins[bin];
        st.queued = false;
        st.claimed = true;
        let from = st.next.max(self.first);
        let end = self.first + self.scenes.len() as u64;
        buf.clear();
        let lo = (from - self.first) as usize;
        buf.extend(
            self.scenes
                .range(lo..)
                .filter(|s| s.0.has_work(bin))
                .map(|s| s.0.clone()),
        );
        let tile = self.tile_index(bin).and_then(|i| self.tiles[i].take());
        self.claimed += 1;
        Some(Job {
            bin,
            tile,
            from,
            end,
        })
    }

    /// Gives a drawn tile back: counts its scenes' bins as drawn and queues it again when
    /// scenes that arrived meanwhile have work in it.
    fn release(&mut self, job: Job, result: Result<u64, Box<dyn Any + Send>>) {
        if let (Some(t), Some(i)) = (job.tile, self.tile_index(job.bin)) {
            self.tiles[i] = Some(t);
        }
        // Scenes before `first` are retired: none of them had work here still to draw.
        let lo = (job.from.max(self.first) - self.first) as usize;
        let hi = (job.end.max(self.first) - self.first) as usize;
        let mut drawn = 0;
        for s in self.scenes.range_mut(lo..hi) {
            if s.0.has_work(job.bin) {
                s.1 -= 1;
                drawn += 1;
            }
        }
        let st = &mut self.bins[job.bin];
        st.claimed = false;
        st.next = job.end;
        st.pending -= drawn;
        if st.pending > 0 {
            st.queued = true;
            self.ready.push_back(job.bin);
        }
        self.claimed -= 1;
        match result {
            Ok(passed) => self.passed += passed,
            Err(p) => {
                self.panic.get_or_insert(p);
            }
        }
        self.retire();
    }

    /// Everything sent is drawn and the tiles are back in the framebuffer.
    fn idle(&self) -> bool {
        self.scenes.is_empty() && self.session == Session::Closed
    }
}

/// The queue and what its threads wait on.
struct Shared {
    queue: Mutex<Queue>,
    /// Render threads wait here, the calling thread there.
    workers: Condvar,
    caller: Condvar,
    /// Bumped (under the queue's lock) at every change a waiting thread may care about;
    /// spinning threads watch it.
    events: AtomicU64,
}

impl Shared {
    fn lock(&self) -> MutexGuard<'_, Queue> {
        self.queue.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Tells waiting threads that `q` changed (call with the lock held).
    fn changed(&self, q: &Queue) {
        self.events.fetch_add(1, Ordering::Release);
        if q.caller_waiting {
            self.caller.notify_one();
        }
        // Render threads wait for ready tiles, for the last claimed tile to come back (to
        // close the session), or to stop.
        if q.workers_waiting > 0 && (!q.ready.is_empty() || q.claimed == 0 || q.stop) {
            self.workers.notify_all();
        }
    }

    /// Waits for a change: spins on the event counter, then sleeps until woken.
    fn wait<'a>(&'a self, q: MutexGuard<'a, Queue>, caller: bool) -> MutexGuard<'a, Queue> {
        let seen = self.events.load(Ordering::Acquire);
        drop(q);
        for _ in 0..SPINS {
            if self.events.load(Ordering::Acquire) != seen {
                return self.lock();
            }
            std::hint::spin_loop();
        }
        let mut q = self.lock();
        if self.events.load(Ordering::Acquire) != seen {
            return q;
        }
        if caller {
            q.caller_waiting = true;
            q = self.caller.wait(q).unwrap_or_else(|e| e.into_inner());
            q.caller_waiting = false;
        } else {
            q.workers_waiting += 1;
            q = self.workers.wait(q).unwrap_or_else(|e| e.into_inner());
            q.workers_waiting -= 1;
        }
        q
    }

    /// Draws a claimed tile with the lock released; returns with it held again.
    fn run<'a>(
        &'a self,
        q: MutexGuard<'a, Queue>,
        mut job: Job,
        buf: &mut Vec<Arc<Scene>>,
    ) -> MutexGuard<'a, Queue> {
        drop(q);
        let bin = job.bin;
        let result = match job.tile.as_mut() {
            Some(t) => catch_unwind(AssertUnwindSafe(|| {
                buf.iter().map(|s| s.draw_tile(bin, t)).sum::<u64>()
            })),
            None => Ok(0),
        };
        // The scenes' references go before the report, so that a retired scene is unique.
        buf.clear();
        let mut q = self.lock();
        q.release(job, result);
        self.changed(&q);
        q
    }

    /// A render thread: draws tiles while there are any, opening a session when needed.
    fn work(&self) {
        let mut buf = Vec::new();
        let mut q = self.lock();
        loop {
            if let Some(job) = q.claim(&mut buf) {
                q = self.run(q, job, &mut buf);
                continue;
            }
            if q.session == Session::Closed {
                if !q.ready.is_empty() {
                    q = self.session(q, &mut buf);
                    continue;
                }
                if q.stop {
                    return;
                }
            }
            q = self.wait(q, false);
        }
    }

    /// Opens a session on the oldest scene's framebuffer, draws until no tile is ready or
    /// claimed, and closes it.
    fn session<'a>(
        &'a self,
        mut q: MutexGuard<'a, Queue>,
        buf: &mut Vec<Arc<Scene>>,
    ) -> MutexGuard<'a, Queue> {
        let fb = q.scenes.front().and_then(|s| s.0.fb.clone());
        q.session = Session::Changing;
        drop(q);
        // Scenes in flight all bin into one framebuffer (the renderer flushes before it
        // binns for another), so one lock covers the whole session.
        let mut guard = fb
            .as_ref()
            .map(|f| f.lock().unwrap_or_else(|e| e.into_inner()));
        let (tiles, grid) = match guard.as_mut() {
            Some(g) => (g.lend_tiles(), g.tile_grid()),
            None => (Vec::new(), (0, 0)),
        };
        q = self.lock();
        q.tiles.clear();
        q.tiles.extend(tiles.into_iter().map(Some));
        q.grid = grid;
        q.session = Session::Open;
        self.changed(&q);
        loop {
            if let Some(job) = q.claim(buf) {
                q = self.run(q, job, buf);
            } else if q.claimed == 0 {
                break;
            } else {
                q = self.wait(q, false);
            }
        }
        q.session = Session::Changing;
        let tiles: Vec<Tile> = q.tiles.drain(..).flatten().collect();
        drop(q);
        if let Some(g) = guard.as_mut() {
            g.return_tiles(tiles);
        }
        drop(guard);
        q = self.lock();
        q.session = Session::Closed;
        self.changed(&q);
        q
    }
}

/// The render threads and the calling thread's end of the queue.
pub(super) struct Pipeline {
    shared: Arc<Shared>,
    threads: Vec<JoinHandle<()>>,
    /// The calling thread's scenes of the tile it draws, and of the scenes drawn.
    buf: Vec<Arc<Scene>>,
    retired: Vec<Arc<Scene>>,
    /// Scenes sent and not seen drawn (at most: updated whenever the calling thread looks).
    in_flight: usize,
}

impl std::fmt::Debug for Pipeline {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Pipeline")
            .field("threads", &self.threads.len())
            .field("in_flight", &self.in_flight)
            .finish_non_exhaustive()
    }
}

impl Pipeline {
    /// Starts `workers` render threads (at least one); None when the system cannot.
    pub(super) fn start(workers: usize) -> Option<Pipeline> {
        let shared = Arc::new(Shared {
            queue: Mutex::new(Queue::new()),
            workers: Condvar::new(),
            caller: Condvar::new(),
            events: AtomicU64::new(0),
        });
        let mut threads = Vec::new();
        for i in 0..workers.max(1) {
            let sh = shared.clone();
            match std::thread::Builder::new()
                .name(format!("softgl-render{i}"))
                .spawn(move || sh.work())
            {
                Ok(t) => threads.push(t),
                Err(_) => break,
            }
        }
        if threads.is_empty() {
            return None;
        }
        Some(Pipeline {
            shared,
            threads,
            buf: Vec::new(),
            retired: Vec::new(),
            in_flight: 0,
        })
    }

    /// Scenes sent and not known to be drawn.
    pub(super) fn in_flight(&self) -> usize {
        self.in_flight
    }

    /// Queues a scene to be drawn after those sent before, first helping to draw while
    /// `MAX_IN_FLIGHT` are queued. Drawn scenes are emptied into `spare`; returns the
    /// fragments they passed, and resumes a panic that happened while drawing.
    pub(super) fn send(&mut self, scene: Scene, spare: &mut Vec<Scene>) -> u64 {
        let shared = self.shared.clone();
        let mut q = help_until(&shared, &mut self.buf, |q| q.scenes.len() < MAX_IN_FLIGHT);
        q.push(scene);
        shared.changed(&q);
        self.collect(q, spare)
    }

    /// Helps draw until every scene sent is drawn and the framebuffer has its tiles back;
    /// as `send` for the drawn scenes, the count and panics.
    pub(super) fn finish(&mut self, spare: &mut Vec<Scene>) -> u64 {
        let shared = self.shared.clone();
        let q = help_until(&shared, &mut self.buf, Queue::idle);
        self.collect(q, spare)
    }

    /// Takes the drawn scenes (emptied, into `spare`) and the passed count out of the queue,
    /// and resumes a panic that happened while drawing.
    fn collect(&mut self, mut q: MutexGuard<'_, Queue>, spare: &mut Vec<Scene>) -> u64 {
        let passed = std::mem::take(&mut q.passed);
        let panic = q.panic.take();
        std::mem::swap(&mut q.retired, &mut self.retired);
        self.in_flight = q.scenes.len();
        drop(q);
        for s in self.retired.drain(..) {
            // Unique: the threads drop their references before a scene can retire.
            if let Ok(mut s) = Arc::try_unwrap(s) {
                s.reset();
                spare.push(s);
            }
        }
        if let Some(p) = panic {
            resume_unwind(p);
        }
        passed
    }
}

/// Draws tiles on the calling thread (or waits) until `done`; returns with the lock held.
fn help_until<'a>(
    sh: &'a Shared,
    buf: &mut Vec<Arc<Scene>>,
    done: impl Fn(&Queue) -> bool,
) -> MutexGuard<'a, Queue> {
    let mut q = sh.lock();
    loop {
        if done(&q) {
            return q;
        }
        if let Some(job) = q.claim(buf) {
            q = sh.run(q, job, buf);
        } else {
            q = sh.wait(q, true);
        }
    }
}

impl Drop for Pipeline {
    /// Lets the render threads draw what they were sent, then ends them.
    fn drop(&mut self) {
        {
            let mut q = self.shared.lock();
            q.stop = true;
            self.shared.changed(&q);
        }
        for t in self.threads.drain(..) {
            let _ = t.join();
        }
    }
}

/// Draws a scene on the calling thread (no render thread, or nothing in flight); returns
/// the passed-fragment count and leaves the scene empty, also when a panic propagates.
pub(super) fn draw_here(scene: &mut Scene) -> u64 {
    let drawn = catch_unwind(AssertUnwindSafe(|| scene.draw()));
    scene.reset();
    drawn.unwrap_or_else(|p| resume_unwind(p))
}
