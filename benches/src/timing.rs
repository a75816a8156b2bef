//! The one way anything is timed here: every implementation solves a whole slice of targets
//! into a slice of poses, and every timed run hands all of those poses to `black_box`.
//!
//! Why: the solvers are `#[inline]`, so a loop that reads one component of each pose (say
//! `pose.shoulder.w`) lets LLVM delete the work behind the other seven. Here no timing loop is
//! written anywhere else: `benches/ik.rs`, `examples/min_time.rs` and
//! `examples/profile_solve.rs` only choose which [`Visitor`] to hand to
//! [`crate::peers`], and `tests/agree.rs` checks, through the same [`Visitor`] interface,
//! every pose that each listed implementation writes (and that none of those files
//! has a timing loop of its own).
//!
//! Every timed run also gets the same inputs in a fresh order ([`Shuffled`]): run after run
//! over one fixed sequence, the branch predictor learns the sequence's outcomes, and every
//! implementation with data-dependent branches looks faster than it is for a caller whose
//! targets are new (1024 targets in one order: `cga` 29 ns, `conventional` 44; 32 768
//! distinct targets in one order: 44 and 75 — a user's rig solves new targets every frame).

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::measurement::WallTime;
use criterion::BenchmarkGroup;
use rand::rngs::SmallRng;
use rand::seq::SliceRandom;
use rand::SeedableRng;

/// Receives every implementation of one precision, one after the other, each as a function
/// that solves `targets[i]`, `swivels[i]` into `poses[i]` for every `i`.
pub trait Visitor<V, S, P> {
    /// One implementation, called `name` in the tables.
    fn visit(&mut self, name: &'static str, solve_all: impl FnMut(&[V], &[S], &mut [P]));
}

/// A one-target solver as a whole-slice one: every pose is written to memory, and each input
/// is loaded from its slice, as a user's loop loads it ([`run_once`] hands the slices through
/// `black_box`, so nothing about their contents is known to the optimiser). Not each value
/// through `black_box`: that copies it to the stack first, and where LLVM then reads the copy
/// at another width (a `Vec3`'s y and z as one 8-byte load), the failed store forwarding
/// stalls every solve (benches/README.md has the measurement).
///
/// ```
/// let mut solve_all = benches::timing::per_target(|t: f32, s: f32| t + s);
/// let mut out = [0.0; 2];
/// solve_all(&[1.0, 2.0], &[10.0, 20.0], &mut out);
/// assert_eq!(out, [11.0, 22.0]);
/// ```
#[inline(always)]
pub fn per_target<V: Copy, S: Copy, P>(solve: impl Fn(V, S) -> P) -> impl FnMut(&[V], &[S], &mut [P]) {
    move |targets, swivels, poses| {
        for ((pose, &target), &swivel) in poses.iter_mut().zip(targets).zip(swivels) {
            *pose = solve(target, swivel);
        }
    }
}

/// [`per_target`] for inputs too large to copy per call, such as a two-bone job (240 bytes):
/// `solve` takes each by reference, as a caller iterating over its jobs does. Passed by value,
/// each job is copied through the stack (a `memcpy` call per job), a cost of the harness, not
/// of the solve (benches/README.md has the measurement).
///
/// ```
/// let mut solve_all = benches::timing::per_job(|job: &[f32; 64], s: f32| job[63] + s);
/// let mut out = [0.0; 1];
/// solve_all(&[[1.0; 64]], &[10.0], &mut out);
/// assert_eq!(out, [11.0]);
/// ```
#[inline(always)]
pub fn per_job<V, S: Copy, P>(solve: impl Fn(&V, S) -> P) -> impl FnMut(&[V], &[S], &mut [P]) {
    move |jobs, swivels, poses| {
        for ((pose, job), &swivel) in poses.iter_mut().zip(jobs).zip(swivels) {
            *pose = solve(job, swivel);
        }
    }
}

/// One timed run: every target solved, then every pose given to `black_box` (so none of them
/// can be left uncomputed).
///
/// ```
/// let mut out = [0u32; 3];
/// benches::timing::run_once(&mut |t: &[u32], s: &[u32], p: &mut [u32]| p.copy_from_slice(t), &[1, 2, 3], &[0; 3], &mut out);
/// assert_eq!(out, [1, 2, 3]);
/// ```
#[inline(always)]
pub fn run_once<V, S, P>(
    solve_all: &mut impl FnMut(&[V], &[S], &mut [P]),
    targets: &[V],
    swivels: &[S],
    poses: &mut [P],
) {
    solve_all(black_box(targets), black_box(swivels), poses);
    black_box(&*poses);
}

/// From this many pairs on, [`Shuffled`] keeps the inputs' own order: one pass is then more
/// branch outcomes than a predictor holds (32 768 targets in one order already time as 100 000
/// do), and rewriting that many inputs before each run would only move them between the
/// cores' caches (the parallel rows' 100 000 targets: 2 threads 5.4 instead of 3.1 ns per
/// target, the inputs dirty in the other core's cache).
pub const UNLEARNT: usize = 65_536;

/// The targets and swivels of a timed run, the same pairs in a new order each run, from a
/// fixed seed (the same orders on every machine), below [`UNLEARNT`] pairs. The reordering
/// is not timed.
///
/// ```
/// let (targets, swivels) = ([1, 2, 3, 4, 5, 6, 7, 8], [10, 20, 30, 40, 50, 60, 70, 80]);
/// let mut inputs = benches::timing::Shuffled::new(&targets, &swivels);
/// let (first_targets, first_swivels) = {
///     let (t, s) = inputs.next_order();
///     (t.to_vec(), s.to_vec())
/// };
/// // Every pair kept, each target with its swivel.
/// assert!(first_targets.iter().zip(&first_swivels).all(|(t, s)| *s == 10 * t));
/// let mut sorted = first_targets.clone();
/// sorted.sort();
/// assert_eq!(sorted, targets);
/// // The next run's order is another one.
/// assert_ne!(inputs.next_order().0, &first_targets[..]);
/// ```
pub struct Shuffled<'i, V, S> {
    targets: &'i [V],
    swivels: &'i [S],
    /// The order and the reordered copies, below [`UNLEARNT`] pairs.
    reordered: Option<Reordered<V, S>>,
}

/// [`Shuffled`]'s working state.
struct Reordered<V, S> {
    order: Vec<usize>,
    targets: Vec<V>,
    swivels: Vec<S>,
    random: SmallRng,
}

impl<'i, V: Clone, S: Clone> Shuffled<'i, V, S> {
    /// The pairs `(targets[i], swivels[i])`, to be reordered before each run.
    ///
    /// # Panics
    ///
    /// When the slices' lengths differ.
    pub fn new(targets: &'i [V], swivels: &'i [S]) -> Self {
        assert_eq!(targets.len(), swivels.len(), "a swivel per target");
        let reordered = (targets.len() < UNLEARNT).then(|| Reordered {
            order: (0..targets.len()).collect(),
            targets: targets.to_vec(),
            swivels: swivels.to_vec(),
            random: SmallRng::seed_from_u64(2006),
        });
        Shuffled { targets, swivels, reordered }
    }

    /// The next run's inputs: the same pairs, freshly shuffled — or in their own order from
    /// [`UNLEARNT`] pairs on.
    pub fn next_order(&mut self) -> (&[V], &[S]) {
        let Some(run) = &mut self.reordered else { return (self.targets, self.swivels) };
        run.order.shuffle(&mut run.random);
        for ((target, swivel), &i) in run.targets.iter_mut().zip(&mut run.swivels).zip(&run.order) {
            *target = self.targets[i].clone();
            *swivel = self.swivels[i].clone();
        }
        (&run.targets, &run.swivels)
    }
}

/// One timed run on the next order of `inputs` (the reordering not timed).
#[inline(always)]
fn timed_run<V: Clone, S: Clone, P>(
    solve_all: &mut impl FnMut(&[V], &[S], &mut [P]),
    inputs: &mut Shuffled<'_, V, S>,
    poses: &mut [P],
) -> Duration {
    let (targets, swivels) = inputs.next_order();
    let start = Instant::now();
    run_once(solve_all, targets, swivels, poses);
    start.elapsed()
}

/// A [`Visitor`] that adds a criterion benchmark per implementation to `group`, over the given
/// inputs (whose count is the group's throughput).
pub struct Criterion<'g, 'c, 'i, V, S, P> {
    /// The group the benchmarks go into.
    pub group: &'g mut BenchmarkGroup<'c, WallTime>,
    /// The targets every implementation solves.
    pub targets: &'i [V],
    /// Their swivel angles.
    pub swivels: &'i [S],
    /// Where the poses go (as many as targets).
    pub poses: Vec<P>,
}

impl<V: Clone, S: Clone, P> Visitor<V, S, P> for Criterion<'_, '_, '_, V, S, P> {
    fn visit(&mut self, name: &'static str, mut solve_all: impl FnMut(&[V], &[S], &mut [P])) {
        let mut inputs = Shuffled::new(self.targets, self.swivels);
        let poses = &mut self.poses;
        self.group.bench_function(name, |b| {
            b.iter_custom(|runs| (0..runs).map(|_| timed_run(&mut solve_all, &mut inputs, poses)).sum())
        });
    }
}

/// A [`Visitor`] that keeps the fastest of `runs` timed runs of each implementation whose
/// name is in `selected` (all if it is empty): steadier than a mean on a shared machine.
pub struct MinTime<'i, V, S, P> {
    /// How many timed runs per implementation.
    pub runs: usize,
    /// The implementations to time (by name); empty for all.
    pub selected: Vec<String>,
    /// The targets.
    pub targets: &'i [V],
    /// Their swivel angles.
    pub swivels: &'i [S],
    /// Where the poses go.
    pub poses: Vec<P>,
    /// Each timed implementation's name and its fastest run, in nanoseconds per target.
    pub best: Vec<(&'static str, f64)>,
}

impl<V: Clone, S: Clone, P> Visitor<V, S, P> for MinTime<'_, V, S, P> {
    fn visit(&mut self, name: &'static str, mut solve_all: impl FnMut(&[V], &[S], &mut [P])) {
        if !self.selected.is_empty() && !self.selected.iter().any(|s| s == name) {
            return;
        }
        let mut inputs = Shuffled::new(self.targets, self.swivels);
        let best = (0..self.runs).map(|_| timed_run(&mut solve_all, &mut inputs, &mut self.poses)).min();
        let best = best.unwrap_or(Duration::ZERO);
        self.best.push((name, best.as_secs_f64() * 1e9 / self.targets.len().max(1) as f64));
    }
}

/// A [`Visitor`] that runs the implementation called `name` `runs` times and no other (for
/// `valgrind --tool=callgrind`, whose instruction counts are stable on a shared machine).
/// In one fixed order: a solve's instructions do not depend on the order, and reordering
/// would add its own to the count.
pub struct Repeat<'i, V, S, P> {
    /// The implementation to run.
    pub name: String,
    /// How many runs.
    pub runs: usize,
    /// The targets.
    pub targets: &'i [V],
    /// Their swivel angles.
    pub swivels: &'i [S],
    /// Where the poses go.
    pub poses: Vec<P>,
    /// Whether `name` was found.
    pub found: bool,
}

impl<V, S, P> Visitor<V, S, P> for Repeat<'_, V, S, P> {
    fn visit(&mut self, name: &'static str, mut solve_all: impl FnMut(&[V], &[S], &mut [P])) {
        if name == self.name {
            self.found = true;
            for _ in 0..self.runs {
                run_once(&mut solve_all, self.targets, self.swivels, &mut self.poses);
            }
        }
    }
}
