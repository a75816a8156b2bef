//! SRS arms (spherical shoulder, revolute elbow, spherical wrist: seven revolute joints, as the
//! KUKA LBR iiwa): the arm type, its forward kinematics, the arm angle and the configuration.
//! The solve is in `solve.rs`, the feasible arm angles in `arm_angles.rs`, the nearest solution
//! in `nearest.rs`, the URDF reader in `urdf.rs`.

mod arm_angles;
mod elbow;
mod error;
mod nearest;
mod solve;
#[cfg(feature = "urdf")]
mod urdf;

use core::f64::consts::FRAC_PI_2;

#[cfg(not(any(feature = "std", test)))]
use crate::float::Float as _;
use glam::{DAffine3, DMat3, DVec3};

pub use arm_angles::ArmAngles;
pub use error::SrsError;
#[cfg(feature = "urdf")]
pub use error::UrdfError;
pub use nearest::SrsBatchError;

/// A 7-DOF SRS arm in the standard Denavit–Hartenberg convention: joint `i` is
/// `Rz(θi) · Tz(di) · Rx(αi)` with `α = (−π/2, π/2, π/2, −π/2, −π/2, π/2, 0)` and
/// `d = (d_bs, 0, d_se, 0, d_ew, 0, d_wf)`. At all zeros the arm stands straight up the base's
/// `+Z` and the flange frame is the base frame moved up by `d_bs + d_se + d_ew + d_wf`.
///
/// The fields are public; every method checks them on entry (a length zero, negative or not
/// finite is [`SrsError::InvalidLength`], limits not finite or reversed
/// [`SrsError::InvalidLimits`]), so an arm made by a struct literal is checked as one made by
/// [`Srs::new`] and [`Srs::with_limits`]. [`Srs::forward`] is the one exception: it is the
/// definition the solvers are tested against and computes whatever the fields say.
///
/// ```
/// use glam::DVec3;
/// let arm = ik::Srs::kuka_iiwa7();
/// let flange = arm.forward(&[0.0; 7]);
/// assert!(flange.translation.abs_diff_eq(DVec3::new(0.0, 0.0, 1.266), 1e-15));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Srs {
    /// `d_bs`: from the base to the shoulder (joints 1–3 meet there), along the base's `+Z`.
    pub base_shoulder: f64,
    /// `d_se`: from the shoulder to the elbow (joint 4).
    pub shoulder_elbow: f64,
    /// `d_ew`: from the elbow to the wrist centre (joints 5–7 meet there).
    pub elbow_wrist: f64,
    /// `d_wf`: from the wrist centre to the flange.
    pub wrist_flange: f64,
    /// `(min, max)` of each joint, radians. A joint's solved angle is in (−π, π] and is
    /// inside when `min ≤ θ ≤ max`.
    pub limits: [(f64, f64); 7],
    /// The tool frame in the flange's frame: with one, poses are the tool's (`flange · tool`).
    /// Its rotation must be orthonormal (checked by every solve).
    pub tool: Option<DAffine3>,
}

/// Which of the (up to) eight solutions of a pose at one arm angle: the signs of θ2 (the
/// shoulder), θ4 (the elbow) and θ6 (the wrist), `true` for a non-negative angle.
///
/// ```
/// let c = ik::Configuration::new(true, false, true);
/// assert!(c.shoulder && !c.elbow && c.wrist);
/// assert_eq!(ik::Configuration::ALL.iter().filter(|&&x| x == c).count(), 1);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Configuration {
    /// θ2 ≥ 0.
    pub shoulder: bool,
    /// θ4 ≥ 0.
    pub elbow: bool,
    /// θ6 ≥ 0.
    pub wrist: bool,
}

impl Configuration {
    /// The configuration of the signs of θ2, θ4 and θ6 (`true`: non-negative).
    ///
    /// ```
    /// let c = ik::Configuration::new(false, true, false);
    /// assert_eq!((c.shoulder, c.elbow, c.wrist), (false, true, false));
    /// ```
    pub const fn new(shoulder: bool, elbow: bool, wrist: bool) -> Self {
        Configuration { shoulder, elbow, wrist }
    }

    /// All eight, in the order of [`Srs::solve_all`]'s results: index `i` has
    /// `shoulder = i & 1 == 0`, `elbow = i & 2 == 0`, `wrist = i & 4 == 0`.
    ///
    /// ```
    /// let all = ik::Configuration::ALL;
    /// assert_eq!(all[0], ik::Configuration::new(true, true, true));
    /// assert_eq!(all[7], ik::Configuration::new(false, false, false));
    /// ```
    pub const ALL: [Configuration; 8] = {
        let mut all = [Configuration::new(true, true, true); 8];
        let mut i = 0;
        while i < 8 {
            all[i] = Configuration::new(i & 1 == 0, i & 2 == 0, i & 4 == 0);
            i += 1;
        }
        all
    };

    /// The position of this configuration in [`Configuration::ALL`].
    ///
    /// ```
    /// for (i, c) in ik::Configuration::ALL.iter().enumerate() {
    ///     assert_eq!(c.index(), i);
    /// }
    /// ```
    pub const fn index(self) -> usize {
        (!self.shoulder as usize) | (!self.elbow as usize) << 1 | (!self.wrist as usize) << 2
    }
}

/// ±1 for a sign bit.
#[inline(always)]
pub(crate) fn sign(positive: bool) -> f64 {
    if positive {
        1.0
    } else {
        -1.0
    }
}

/// The DH twists α.
const ALPHA: [f64; 7] = [-FRAC_PI_2, FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2, 0.0];

/// The largest deviation from orthonormality a pose's rotation may have.
pub(crate) const ORTHONORMAL_TOLERANCE: f64 = 1e-9;

/// The largest of `|RᵀR − I|`'s entries and `|det R − 1|`.
pub(crate) fn orthonormal_deviation(r: DMat3) -> f64 {
    let g = r.transpose() * r - DMat3::IDENTITY;
    let cols = [g.x_axis, g.y_axis, g.z_axis];
    let entries = cols.iter().map(|c| c.abs().max_element()).fold(0.0, f64::max);
    entries.max((r.determinant() - 1.0).abs())
}

/// Whether every coordinate of the affine transform is finite.
pub(crate) fn affine_is_finite(a: &DAffine3) -> bool {
    a.matrix3.is_finite() && a.translation.is_finite()
}

/// `a⁻¹` for a rigid transform (rotation transposed).
pub(crate) fn rigid_inverse(a: &DAffine3) -> DAffine3 {
    let r = a.matrix3.transpose();
    DAffine3 { matrix3: r, translation: -(r * a.translation) }
}

impl Srs {
    /// An arm of the four DH offsets in metres (`d_bs`, `d_se`, `d_ew`, `d_wf`), with no joint
    /// limits (each ±π) and no tool. The lengths are checked by every solve.
    ///
    /// ```
    /// let arm = ik::Srs::new(0.34, 0.4, 0.4, 0.126);
    /// assert_eq!(arm.shoulder_elbow, 0.4);
    /// assert_eq!(arm.limits[0], (-std::f64::consts::PI, std::f64::consts::PI));
    /// ```
    pub const fn new(d_bs: f64, d_se: f64, d_ew: f64, d_wf: f64) -> Self {
        use core::f64::consts::PI;
        Srs {
            base_shoulder: d_bs,
            shoulder_elbow: d_se,
            elbow_wrist: d_ew,
            wrist_flange: d_wf,
            limits: [(-PI, PI); 7],
            tool: None,
        }
    }

    /// The same arm with these joint limits, `(min, max)` radians per joint; limits not finite
    /// or with `min > max` are [`SrsError::InvalidLimits`].
    ///
    /// ```
    /// let arm = ik::Srs::new(0.34, 0.4, 0.4, 0.126).with_limits([(-1.0, 1.0); 7])?;
    /// assert_eq!(arm.limits[6], (-1.0, 1.0));
    /// let mut bad = [(-1.0, 1.0); 7];
    /// bad[2] = (1.0, -1.0);
    /// assert_eq!(arm.with_limits(bad), Err(ik::SrsError::InvalidLimits { joint: 3 }));
    /// # Ok::<(), ik::SrsError>(())
    /// ```
    pub fn with_limits(self, limits: [(f64, f64); 7]) -> Result<Srs, SrsError> {
        check_limits(&limits)?;
        Ok(Srs { limits, ..self })
    }

    /// The same arm with a tool: `tool` is the tool frame in the flange frame. Then
    /// [`Srs::forward`] returns the tool's pose and every solve takes one.
    ///
    /// ```
    /// use glam::{DAffine3, DVec3};
    /// let tool = DAffine3::from_translation(DVec3::new(0.0, 0.0, 0.1));
    /// let arm = ik::Srs::kuka_iiwa7().with_tool(tool);
    /// assert!((arm.forward(&[0.0; 7]).translation.z - 1.366).abs() < 1e-15);
    /// ```
    pub fn with_tool(self, tool: DAffine3) -> Srs {
        Srs { tool: Some(tool), ..self }
    }

    /// The KUKA LBR iiwa 7 R800: offsets 0.340, 0.400, 0.400, 0.126 m; limits ±170°, ±120°,
    /// ±170°, ±120°, ±170°, ±120°, ±175°.
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa7();
    /// assert_eq!((arm.base_shoulder, arm.wrist_flange), (0.34, 0.126));
    /// assert!((arm.limits[6].1 - 175f64.to_radians()).abs() < 1e-15);
    /// ```
    pub fn kuka_iiwa7() -> Srs {
        Srs { limits: iiwa_limits(), ..Srs::new(0.340, 0.400, 0.400, 0.126) }
    }

    /// The KUKA LBR iiwa 14 R820: offsets 0.360, 0.420, 0.400, 0.126 m; limits as the iiwa 7's.
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa14();
    /// assert_eq!((arm.base_shoulder, arm.shoulder_elbow), (0.36, 0.42));
    /// ```
    pub fn kuka_iiwa14() -> Srs {
        Srs { limits: iiwa_limits(), ..Srs::new(0.360, 0.420, 0.400, 0.126) }
    }

    /// Checks the fields as every solve does.
    pub(crate) fn check(&self) -> Result<(), SrsError> {
        let lengths = [
            ("base_shoulder", self.base_shoulder),
            ("shoulder_elbow", self.shoulder_elbow),
            ("elbow_wrist", self.elbow_wrist),
            ("wrist_flange", self.wrist_flange),
        ];
        for (segment, length) in lengths {
            if !(length.is_finite() && length > 0.0) {
                return Err(SrsError::InvalidLength { segment, length });
            }
        }
        check_limits(&self.limits)
    }

    /// The flange pose for a target pose (the tool's, if a tool is set), checked: finite and
    /// orthonormal, as the tool.
    pub(crate) fn flange_of(&self, target: &DAffine3) -> Result<DAffine3, SrsError> {
        if !affine_is_finite(target) {
            return Err(SrsError::NonFinite);
        }
        let deviation = orthonormal_deviation(target.matrix3);
        if deviation.is_nan() || deviation > ORTHONORMAL_TOLERANCE {
            return Err(SrsError::NotOrthonormal { deviation });
        }
        match &self.tool {
            None => Ok(*target),
            Some(tool) => {
                if !affine_is_finite(tool) {
                    return Err(SrsError::NonFinite);
                }
                let deviation = orthonormal_deviation(tool.matrix3);
                if deviation.is_nan() || deviation > ORTHONORMAL_TOLERANCE {
                    return Err(SrsError::NotOrthonormal { deviation });
                }
                Ok(*target * rigid_inverse(tool))
            }
        }
    }

    /// The DH offsets `d` of the seven joints.
    fn offsets(&self) -> [f64; 7] {
        [self.base_shoulder, 0.0, self.shoulder_elbow, 0.0, self.elbow_wrist, 0.0, self.wrist_flange]
    }

    /// Forward kinematics: the flange pose (the tool's, with a tool) in the base frame, the
    /// product of the seven `Rz(θi) · Tz(di) · Rx(αi)`. It computes what the fields say,
    /// unchecked: non-finite joints or lengths give a non-finite pose.
    ///
    /// ```
    /// use glam::DVec3;
    /// let arm = ik::Srs::kuka_iiwa7();
    /// // θ2 = π/2 lays the arm along the base's +X.
    /// let flange = arm.forward(&[0.0, std::f64::consts::FRAC_PI_2, 0.0, 0.0, 0.0, 0.0, 0.0]);
    /// assert!(flange.translation.abs_diff_eq(DVec3::new(0.926, 0.0, 0.34), 1e-12));
    /// ```
    pub fn forward(&self, q: &[f64; 7]) -> DAffine3 {
        let d = self.offsets();
        let mut pose = DAffine3::IDENTITY;
        for i in 0..7 {
            let (s, c) = q[i].sin_cos();
            let (sa, ca) = ALPHA[i].sin_cos();
            // Rz(θ) · Tz(d) · Rx(α), written out.
            let joint = DAffine3 {
                matrix3: DMat3::from_cols(
                    DVec3::new(c, s, 0.0),
                    DVec3::new(-s * ca, c * ca, sa),
                    DVec3::new(s * sa, -c * sa, ca),
                ),
                translation: DVec3::new(0.0, 0.0, d[i]),
            };
            pose *= joint;
        }
        match &self.tool {
            Some(tool) => pose * *tool,
            None => pose,
        }
    }

    /// The configuration of a joint vector: the signs of θ2, θ4, θ6.
    ///
    /// ```
    /// let arm = ik::Srs::kuka_iiwa7();
    /// let c = arm.configuration(&[0.1, -0.5, 0.2, 1.0, -0.3, 0.0, 0.4]);
    /// assert_eq!(c, ik::Configuration::new(false, true, true));
    /// ```
    pub fn configuration(&self, q: &[f64; 7]) -> Configuration {
        Configuration::new(q[1] >= 0.0, q[3] >= 0.0, q[5] >= 0.0)
    }
}

/// ±170°, ±120°, ±170°, ±120°, ±170°, ±120°, ±175°.
fn iiwa_limits() -> [(f64, f64); 7] {
    [170.0, 120.0, 170.0, 120.0, 170.0, 120.0, 175.0].map(|d: f64| (-d.to_radians(), d.to_radians()))
}

/// Limits finite with `min ≤ max`.
fn check_limits(limits: &[(f64, f64); 7]) -> Result<(), SrsError> {
    for (i, &(lo, hi)) in limits.iter().enumerate() {
        if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
            return Err(SrsError::InvalidLimits { joint: i + 1 });
        }
    }
    Ok(())
}
