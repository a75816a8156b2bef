//! Every implementation the benchmarks time, in one list per precision: the benchmarks, the
//! `min_time` and `profile_solve` examples and `tests/agree.rs` all walk these lists, so what
//! is timed is exactly what is checked.
//!
//! | name | the peer it stands for |
//! |---|---|
//! | `cga` | `ik::Arm::solve`: this project's `cga!` expansion plus input checks |
//! | `cga_batch` | `Arm::solve_many` / `DArm::solve_many`: the same expansion on SIMD lanes |
//! | `cga_par_N` | `Arm::solve_many_par` in a rayon pool of N threads (`all`: every core), on many targets |
//! | `cga_natural` | the paper's listing in `cga!` as the paper writes it, no hints (f64 only: in f32 it returns NaN for some targets) | a user of `cga!` who does not tune |
//! | `conventional` | the IKAN way (law of cosines, circle frame, matrix → quaternion): what an animation system ships |
//! | `glam_by_hand` | the same geometry as careful vector algebra with glam |
//! | `clifford_types` | the paper's algorithm on the `clifford` crate's generated CGA types: Gaigen 2's role |
//! | `dense_ga` | the same on `clifford`'s run-time 32-blade `Multivector`: a generic GA library |

use glam::{DQuat, DVec3, Quat, Vec3};
use ik::{Arm, ArmPose, DArm, DArmPose};

use crate::timing::{per_target, Visitor};
use crate::{clifford_types, conventional, dense_ga, glam_by_hand, natural};

macro_rules! peers {
    ($each:ident, $t:ident, $Vec3:ident, $Quat:ident, $Arm:ident, $Pose:ident, $precision:ident, natural: $natural:literal) => {
        /// Hands every implementation in this precision to `visitor`, for the arm `l1`, `l2`
        /// (give them through `black_box`: as constants, the baselines inlined into a timing
        /// loop would fold `L1²`, `L1·L2`, … at compile time, which `Arm`, built at run time
        /// like any user's arm, cannot).
        pub fn $each(l1: $t, l2: $t, visitor: &mut impl Visitor<$Vec3, $t, $Pose>) {
            let arm = $Arm::new(l1, l2).expect("a valid arm");
            let pose = |(shoulder, elbow): ([$t; 4], [$t; 4])| $Pose {
                shoulder: $Quat::from_array(shoulder),
                elbow: $Quat::from_array(elbow),
            };
            visitor.visit("cga", per_target(|t, s| arm.solve(t, s).expect("a reachable target")));
            visitor.visit("cga_batch", |t: &[$Vec3], s: &[$t], p: &mut [$Pose]| {
                arm.solve_many(t, s, p).expect("reachable targets")
            });
            // In f32 the paper's listing returns NaN for some targets (square roots of radicands
            // rounded below 0): f64 only.
            if $natural {
                visitor.visit("cga_natural", per_target(|t: $Vec3, s| pose(natural::solve(l1, l2, t.to_array(), s))));
            }
            visitor.visit(
                "conventional",
                per_target(|t, s| {
                    let solution = conventional::$precision::solve(l1, l2, t, s);
                    $Pose { shoulder: solution.shoulder, elbow: solution.elbow }
                }),
            );
            visitor.visit(
                "glam_by_hand",
                per_target(|t, s| {
                    let (shoulder, elbow) = glam_by_hand::$precision::solve(l1, l2, t, s);
                    $Pose { shoulder, elbow }
                }),
            );
            visitor.visit(
                "clifford_types",
                per_target(|t: $Vec3, s| pose(clifford_types::solve(l1, l2, t.to_array(), s))),
            );
            let basis = dense_ga::Basis::<$t>::new();
            visitor.visit("dense_ga", per_target(|t: $Vec3, s| pose(dense_ga::solve(&basis, l1, l2, t.to_array(), s))));
        }
    };
}

peers!(each_f32, f32, Vec3, Quat, Arm, ArmPose, single, natural: false);
peers!(each_f64, f64, DVec3, DQuat, DArm, DArmPose, double, natural: true);

/// The f32 batch on many targets: `solve_many` on one thread, then `solve_many_par` in rayon
/// pools of 1 and 2 threads and of every core (`cga_par_1`, `cga_par_2`, `cga_par_all`).
pub fn each_parallel_f32(l1: f32, l2: f32, visitor: &mut impl Visitor<Vec3, f32, ArmPose>) {
    let arm = Arm::new(l1, l2).expect("a valid arm");
    visitor.visit("cga_batch", |t: &[Vec3], s: &[f32], p: &mut [ArmPose]| {
        arm.solve_many(t, s, p).expect("reachable targets")
    });
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    for (name, threads) in [("cga_par_1", 1), ("cga_par_2", 2), ("cga_par_all", cores)] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("a thread pool");
        visitor.visit(name, |t: &[Vec3], s: &[f32], p: &mut [ArmPose]| {
            pool.install(|| arm.solve_many_par(t, s, p)).expect("reachable targets")
        });
    }
}
