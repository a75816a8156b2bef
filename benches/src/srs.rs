//! The SRS rows: `ik::Srs` on a KUKA iiwa 7, and the peer a robotics user would pick, the `k`
//! crate's Jacobian IK (`k::JacobianIkSolver`) on the same arm's URDF (`ik/tests/data/iiwa7.urdf`).
//!
//! | name | what it times |
//! |---|---|
//! | `srs_solve` | `Srs::solve` at a given arm angle and configuration |
//! | `srs_feasible_arm_angles` | `Srs::feasible_arm_angles` for one configuration |
//! | `srs_solve_nearest` | `Srs::solve_nearest` from a previous joint vector |
//! | `k_jacobian` | `k::JacobianIkSolver::solve` started from the same previous joints |
//!
//! Two input sets: [`random`] (random joints inside the limits, each target started from the
//! previous target's joints) and [`trajectory`] (a smooth path, each step started from the
//! last step's joints). A solve that fails writes NaN joints; [`success`] counts the closed
//! ones.

use glam::{DAffine3, DMat3, DVec3};
use ik::{ArmAngles, Configuration, Srs};
use k::nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use k::InverseKinematicsSolver;

use crate::timing::{per_target, Visitor};
use crate::SplitMix64;

/// The iiwa 7's URDF, the `k` peer's input (the file `ik`'s tests read).
pub const URDF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../ik/tests/data/iiwa7.urdf");

/// The `k` peer's tolerances: 1e-6 m and 1e-6 rad, at most 100 steps.
const K_TOLERANCE: f64 = 1e-6;

/// Poses to solve, with the joints that made them and the previous joints each solve starts
/// from.
#[derive(Clone, Debug)]
pub struct Inputs {
    /// The flange poses.
    pub poses: Vec<DAffine3>,
    /// The joints whose forward kinematics each pose is.
    pub joints: Vec<[f64; 7]>,
    /// The joints each solve starts from: the previous pose's.
    pub previous: Vec<[f64; 7]>,
}

impl Inputs {
    fn from_joints(joints: Vec<[f64; 7]>, first_previous: [f64; 7]) -> Inputs {
        let arm = Srs::kuka_iiwa7();
        let poses = joints.iter().map(|q| arm.forward(q)).collect();
        let mut previous = vec![first_previous];
        previous.extend_from_slice(&joints[..joints.len() - 1]);
        Inputs { poses, joints, previous }
    }
}

/// `count` random joint vectors inside the iiwa 7's limits (5° inside each), their poses, and
/// each started from the previous one's joints.
///
/// ```
/// let inputs = benches::srs::random(16);
/// assert_eq!(inputs.poses.len(), 16);
/// assert_eq!(inputs.previous[5], inputs.joints[4]);
/// ```
pub fn random(count: usize) -> Inputs {
    let limits = Srs::kuka_iiwa7().limits;
    let mut random = SplitMix64(2008);
    let joints: Vec<[f64; 7]> = (0..count)
        .map(|_| {
            core::array::from_fn(|i| {
                let (lo, hi) = (limits[i].0 + 0.09, limits[i].1 - 0.09);
                lo + (hi - lo) * random.next_f64()
            })
        })
        .collect();
    Inputs::from_joints(joints, [0.0, 0.5, 0.0, 1.0, 0.0, 0.5, 0.0])
}

/// `count` steps of a smooth path through the workspace (each joint a slow sinusoid), each
/// started from the last step's joints.
///
/// ```
/// let inputs = benches::srs::trajectory(1000);
/// let step = inputs.joints[1].iter().zip(&inputs.joints[0]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
/// assert!(step < 0.01);
/// ```
pub fn trajectory(count: usize) -> Inputs {
    let joints = (0..count).map(|i| path(6.0 * i as f64 / count as f64)).collect();
    Inputs::from_joints(joints, path(0.0))
}

/// The trajectory's joints at time `t`.
///
/// ```
/// assert_eq!(benches::srs::path(0.0)[3], 1.2);
/// ```
pub fn path(t: f64) -> [f64; 7] {
    [
        0.8 * t.sin(),
        0.6 + 0.4 * (1.3 * t).cos(),
        0.5 * (0.7 * t).sin(),
        1.2 + 0.5 * t.sin(),
        0.3 * t.cos(),
        0.8 * (0.9 * t).sin() - 0.1,
        0.4 * t,
    ]
}

/// A glam pose as nalgebra's.
fn isometry(pose: &DAffine3) -> Isometry3<f64> {
    let m = pose.matrix3;
    let rotation = Rotation3::from_matrix_unchecked(Matrix3::from_column_slice(&m.to_cols_array()));
    let t = pose.translation;
    Isometry3::from_parts(Translation3::new(t.x, t.y, t.z), UnitQuaternion::from_rotation_matrix(&rotation))
}

/// nalgebra's pose as glam's.
fn affine(pose: &Isometry3<f64>) -> DAffine3 {
    let m = pose.rotation.to_rotation_matrix();
    let v: Vector3<f64> = pose.translation.vector;
    DAffine3 { matrix3: DMat3::from_cols_slice(m.matrix().as_slice()), translation: DVec3::new(v.x, v.y, v.z) }
}

/// The `k` peer: the URDF's chain from the base to the flange link, and the solver.
pub struct KPeer {
    arm: k::SerialChain<f64>,
    solver: k::JacobianIkSolver<f64>,
}

impl KPeer {
    /// The iiwa 7's chain from [`URDF`].
    ///
    /// ```
    /// let peer = benches::srs::KPeer::new();
    /// let q = [0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2];
    /// let pose = ik::Srs::kuka_iiwa7().forward(&q);
    /// assert!(peer.forward(&q).translation.distance(pose.translation) < 1e-12);
    /// ```
    pub fn new() -> KPeer {
        let chain = k::Chain::<f64>::from_urdf_file(URDF).expect("the iiwa 7's URDF");
        let end = chain.find("iiwa_joint_ee").expect("the flange joint");
        let arm = k::SerialChain::from_end(end);
        KPeer { arm, solver: k::JacobianIkSolver::new(K_TOLERANCE, K_TOLERANCE, 0.5, 100) }
    }

    /// The flange pose by `k`'s forward kinematics.
    ///
    /// ```
    /// let peer = benches::srs::KPeer::new();
    /// assert!((peer.forward(&[0.0; 7]).translation.z - 1.266).abs() < 1e-12);
    /// ```
    pub fn forward(&self, q: &[f64; 7]) -> DAffine3 {
        self.arm.set_joint_positions(q).expect("joints inside the limits");
        affine(self.arm.update_transforms().last().expect("a link"))
    }

    /// `k`'s Jacobian IK for `pose` from `previous`; NaN joints where it fails.
    ///
    /// ```
    /// let peer = benches::srs::KPeer::new();
    /// let q = [0.3, 0.5, -0.4, 1.2, 0.7, -0.6, 0.2];
    /// let mut start = q;
    /// start[0] += 0.05;
    /// let solved = peer.solve(&peer.forward(&q), &start);
    /// assert!(peer.forward(&solved).translation.distance(peer.forward(&q).translation) < 1e-5);
    /// ```
    pub fn solve(&self, pose: &DAffine3, previous: &[f64; 7]) -> [f64; 7] {
        self.arm.set_joint_positions_clamped(previous);
        match self.solver.solve(&self.arm, &isometry(pose)) {
            Ok(()) => {
                let q = self.arm.joint_positions();
                core::array::from_fn(|i| q[i])
            }
            Err(_) => [f64::NAN; 7],
        }
    }
}

impl Default for KPeer {
    fn default() -> Self {
        KPeer::new()
    }
}

/// `srs_solve`: each pose at its own joints' arm angle and configuration (inputs: pose,
/// (arm angle, configuration)).
pub fn each_solve(arm: &Srs, visitor: &mut impl Visitor<DAffine3, (f64, Configuration), [f64; 7]>) {
    visitor.visit("srs_solve", per_target(|pose, (psi, config)| arm.solve(pose, psi, config).unwrap_or([f64::NAN; 7])));
}

/// `srs_feasible_arm_angles` (inputs: pose, configuration).
pub fn each_feasible(arm: &Srs, visitor: &mut impl Visitor<DAffine3, Configuration, Option<ArmAngles>>) {
    visitor.visit("srs_feasible_arm_angles", per_target(|pose, config| arm.feasible_arm_angles(pose, config).ok()));
}

/// `srs_solve_nearest` and `k_jacobian`, each from the previous joints (inputs: pose,
/// previous joints).
pub fn each_nearest(arm: &Srs, peer: &KPeer, visitor: &mut impl Visitor<DAffine3, [f64; 7], [f64; 7]>) {
    visitor.visit(
        "srs_solve_nearest",
        per_target(|pose, previous: [f64; 7]| arm.solve_nearest(pose, &previous).unwrap_or([f64::NAN; 7])),
    );
    visitor.visit("k_jacobian", per_target(|pose: DAffine3, previous: [f64; 7]| peer.solve(&pose, &previous)));
}

/// How many of `joints` put the flange at `poses` (to 1e-6 m and 1e-5 rad, `k`'s tolerance
/// with room) and are inside the limits.
///
/// ```
/// let arm = ik::Srs::kuka_iiwa7();
/// let inputs = benches::srs::random(4);
/// assert_eq!(benches::srs::success(&arm, &inputs.poses, &inputs.joints), 4);
/// assert_eq!(benches::srs::success(&arm, &inputs.poses, &[[f64::NAN; 7]; 4]), 0);
/// ```
pub fn success(arm: &Srs, poses: &[DAffine3], joints: &[[f64; 7]]) -> usize {
    let inside = |q: &[f64; 7]| q.iter().zip(&arm.limits).all(|(x, &(lo, hi))| lo - 1e-9 <= *x && *x <= hi + 1e-9);
    poses
        .iter()
        .zip(joints)
        .filter(|(pose, q)| {
            let reached = arm.forward(q);
            let r = reached.matrix3.transpose() * pose.matrix3;
            let angle = (0.5 * (r.x_axis.x + r.y_axis.y + r.z_axis.z - 1.0)).clamp(-1.0, 1.0).acos();
            inside(q) && reached.translation.distance(pose.translation) < 1e-6 && angle < 1e-5
        })
        .count()
}

/// A [`Visitor`] that solves the inputs once with each implementation and records how many
/// of its solutions close ([`success`]): the success-rate column beside the times.
pub struct SuccessRates<'i> {
    /// The arm the solutions are checked on.
    pub arm: Srs,
    /// The inputs.
    pub inputs: &'i Inputs,
    /// Each implementation's name, its closed solutions, its answers (solutions not NaN) and
    /// the number of inputs.
    pub rates: Vec<(&'static str, usize, usize, usize)>,
}

impl Visitor<DAffine3, [f64; 7], [f64; 7]> for SuccessRates<'_> {
    fn visit(&mut self, name: &'static str, mut solve_all: impl FnMut(&[DAffine3], &[[f64; 7]], &mut [[f64; 7]])) {
        let mut out = vec![[f64::NAN; 7]; self.inputs.poses.len()];
        solve_all(&self.inputs.poses, &self.inputs.previous, &mut out);
        let answered = out.iter().filter(|q| q.iter().all(|x| !x.is_nan())).count();
        self.rates.push((name, success(&self.arm, &self.inputs.poses, &out), answered, out.len()));
    }
}
