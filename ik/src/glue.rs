//! glam's methods as traits, for the code written once over [`Real`](crate::Real): glam has
//! no traits over its types, so each method a generic solver calls is delegated here, one
//! line each, for both precisions' types (`Vec3A` and `DVec3`, `Vec4` and `DVec4`, …). The
//! delegations are inlined, so the generic code compiles to glam's own calls.
//!
//! Crate-private: the traits are `pub` in a private module, so that [`Real`](crate::Real)'s
//! associated types can be bounded by them, but no user can name or implement them.

use core::ops::{Add, BitAnd, Div, Mul, MulAssign, Neg, Sub};

use glam::{BVec3, BVec3A, BVec4, BVec4A, DMat4, DQuat, DVec3, DVec4, Mat4, Quat, Vec3, Vec3A, Vec4};

/// A comparison's result, one bool per lane (glam's `BVec*`).
pub trait Mask: Copy + BitAnd<Output = Self> {
    /// glam's `all`.
    fn all(self) -> bool;
}

/// A 3-vector of scalar `S`: `Vec3`, `Vec3A`, `DVec3`.
pub trait Vector3<S>:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Neg<Output = Self>
    + Mul<Output = Self>
    + Mul<S, Output = Self>
    + Div<Output = Self>
    + Div<S, Output = Self>
    + MulAssign<S>
    + PartialEq
{
    /// The comparisons' result.
    type Mask: Mask;
    /// glam's `ZERO`.
    const ZERO: Self;
    /// glam's `Z`.
    const Z: Self;
    /// glam's `splat`.
    fn splat(s: S) -> Self;
    /// The `x` field.
    fn x(self) -> S;
    /// The `y` field.
    fn y(self) -> S;
    /// The `z` field.
    fn z(self) -> S;
    /// glam's `dot`.
    fn dot(self, other: Self) -> S;
    /// glam's `cross`.
    fn cross(self, other: Self) -> Self;
    /// glam's `length`.
    fn length(self) -> S;
    /// glam's `length_squared`.
    fn length_squared(self) -> S;
    /// glam's `normalize`.
    fn normalize(self) -> Self;
    /// glam's `try_normalize`.
    fn try_normalize(self) -> Option<Self>;
    /// glam's `any_orthonormal_vector`.
    fn any_orthonormal_vector(self) -> Self;
    /// glam's `reject_from_normalized`.
    fn reject_from_normalized(self, rhs: Self) -> Self;
    /// glam's `sqrt`.
    fn sqrt(self) -> Self;
    /// glam's `cmpge`.
    fn cmpge(self, other: Self) -> Self::Mask;
    /// glam's `cmple`.
    fn cmple(self, other: Self) -> Self::Mask;
}

/// A 4-vector of scalar `S` whose first three components are a `V3`: `Vec4`, `DVec4`.
pub trait Vector4<S, V3>: Copy + Add<Output = Self> + Mul<S, Output = Self> {
    /// The comparisons' result.
    type Mask: Mask;
    /// glam's `ZERO`.
    const ZERO: Self;
    /// glam's `new`.
    fn new(x: S, y: S, z: S, w: S) -> Self;
    /// glam's `from_array`.
    fn from_array(a: [S; 4]) -> Self;
    /// glam's `splat`.
    fn splat(s: S) -> Self;
    /// glam's `cmpeq`.
    fn cmpeq(self, other: Self) -> Self::Mask;
    /// glam's `cmpge`.
    fn cmpge(self, other: Self) -> Self::Mask;
    /// glam's `cmple`.
    fn cmple(self, other: Self) -> Self::Mask;
    /// glam's `select`.
    fn select(mask: Self::Mask, if_true: Self, if_false: Self) -> Self;
    /// The first three components: `Vec3A::from_vec4` (no shuffle), `DVec4::truncate`.
    fn point(self) -> V3;
}

/// A 4×4 matrix of scalar `S` with columns `V4`, transforming vectors `V3`: `Mat4`, `DMat4`.
pub trait Matrix4<S, V4, V3>: Copy + Add<Output = Self> + Mul<S, Output = Self> + PartialEq {
    /// glam's `ZERO`.
    const ZERO: Self;
    /// The `x_axis` field.
    fn x_axis(&self) -> V4;
    /// The `y_axis` field.
    fn y_axis(&self) -> V4;
    /// The `z_axis` field.
    fn z_axis(&self) -> V4;
    /// The `w_axis` field.
    fn w_axis(&self) -> V4;
    /// glam's `transform_vector3`.
    fn transform_vector3(&self, rhs: V3) -> V3;
    /// glam's `transpose`.
    fn transpose(&self) -> Self;
}

/// A quaternion of scalar `S`, with glam's vectors `V3` (its `xyz`, its rotations' arcs),
/// `V3A` (rotated by it) and `V4` (its components): `Quat`, `DQuat`.
pub trait Quaternion<S, V3, V3A, V4>:
    Copy + Mul<Output = Self> + Mul<V3A, Output = V3A> + Mul<S, Output = Self>
{
    /// glam's `IDENTITY`.
    const IDENTITY: Self;
    /// glam's `from_xyzw`.
    fn from_xyzw(x: S, y: S, z: S, w: S) -> Self;
    /// glam's `from_array`.
    fn from_array(a: [S; 4]) -> Self;
    /// glam's `from_vec4`.
    fn from_vec4(v: V4) -> Self;
    /// glam's `from_rotation_arc`.
    fn from_rotation_arc(from: V3, to: V3) -> Self;
    /// The `x` field.
    fn x(self) -> S;
    /// The `w` field.
    fn w(self) -> S;
    /// glam's `xyz`.
    fn xyz(self) -> V3;
    /// glam's `length`.
    fn length(self) -> S;
    /// glam's `normalize`.
    fn normalize(self) -> Self;
    /// glam's `inverse`.
    fn inverse(self) -> Self;
    /// glam's `conjugate`.
    fn conjugate(self) -> Self;
    /// glam's `is_finite`.
    fn is_finite(self) -> bool;
    /// glam's `lerp`.
    fn lerp(self, end: Self, s: S) -> Self;
}

macro_rules! mask {
    ($($Mask:ident),*) => {$(
        impl Mask for $Mask {
            #[inline(always)]
            fn all(self) -> bool {
                $Mask::all(self)
            }
        }
    )*};
}

macro_rules! vector3 {
    ($V:ident, $t:ident, $Mask:ident) => {
        impl Vector3<$t> for $V {
            type Mask = $Mask;
            const ZERO: $V = $V::ZERO;
            const Z: $V = $V::Z;
            #[inline(always)]
            fn splat(s: $t) -> $V {
                $V::splat(s)
            }
            #[inline(always)]
            fn x(self) -> $t {
                self.x
            }
            #[inline(always)]
            fn y(self) -> $t {
                self.y
            }
            #[inline(always)]
            fn z(self) -> $t {
                self.z
            }
            #[inline(always)]
            fn dot(self, other: $V) -> $t {
                $V::dot(self, other)
            }
            #[inline(always)]
            fn cross(self, other: $V) -> $V {
                $V::cross(self, other)
            }
            #[inline(always)]
            fn length(self) -> $t {
                $V::length(self)
            }
            #[inline(always)]
            fn length_squared(self) -> $t {
                $V::length_squared(self)
            }
            #[inline(always)]
            fn normalize(self) -> $V {
                $V::normalize(self)
            }
            #[inline(always)]
            fn try_normalize(self) -> Option<$V> {
                $V::try_normalize(self)
            }
            #[inline(always)]
            fn any_orthonormal_vector(self) -> $V {
                // Through a reference: glam takes `self` by reference before 0.32 and by value after,
                // and the inherent method wins in both.
                (&self).any_orthonormal_vector()
            }
            #[inline(always)]
            fn reject_from_normalized(self, rhs: $V) -> $V {
                $V::reject_from_normalized(self, rhs)
            }
            #[inline(always)]
            fn sqrt(self) -> $V {
                // Lane by lane: glam's vector `sqrt` is newer than the oldest glam supported.
                self.map(crate::float::Float::sqrt)
            }
            #[inline(always)]
            fn cmpge(self, other: $V) -> $Mask {
                $V::cmpge(self, other)
            }
            #[inline(always)]
            fn cmple(self, other: $V) -> $Mask {
                $V::cmple(self, other)
            }
        }
    };
}

/// The glue of one precision: its 4-vector, matrix and quaternion (the 3-vectors and masks
/// are listed above, as `f32` has two 3-vectors and `f64` one).
macro_rules! glue {
    ($t:ident, $V3:ident, $V3A:ident, $V4:ident, $Mat4:ident, $Quat:ident, $Mask4:ident, point: $point:path) => {
        impl Vector4<$t, $V3A> for $V4 {
            type Mask = $Mask4;
            const ZERO: $V4 = $V4::ZERO;
            #[inline(always)]
            fn new(x: $t, y: $t, z: $t, w: $t) -> $V4 {
                $V4::new(x, y, z, w)
            }
            #[inline(always)]
            fn from_array(a: [$t; 4]) -> $V4 {
                $V4::from_array(a)
            }
            #[inline(always)]
            fn splat(s: $t) -> $V4 {
                $V4::splat(s)
            }
            #[inline(always)]
            fn cmpeq(self, other: $V4) -> $Mask4 {
                $V4::cmpeq(self, other)
            }
            #[inline(always)]
            fn cmpge(self, other: $V4) -> $Mask4 {
                $V4::cmpge(self, other)
            }
            #[inline(always)]
            fn cmple(self, other: $V4) -> $Mask4 {
                $V4::cmple(self, other)
            }
            #[inline(always)]
            fn select(mask: $Mask4, if_true: $V4, if_false: $V4) -> $V4 {
                $V4::select(mask, if_true, if_false)
            }
            #[inline(always)]
            fn point(self) -> $V3A {
                $point(self)
            }
        }

        impl Matrix4<$t, $V4, $V3> for $Mat4 {
            const ZERO: $Mat4 = $Mat4::ZERO;
            #[inline(always)]
            fn x_axis(&self) -> $V4 {
                self.x_axis
            }
            #[inline(always)]
            fn y_axis(&self) -> $V4 {
                self.y_axis
            }
            #[inline(always)]
            fn z_axis(&self) -> $V4 {
                self.z_axis
            }
            #[inline(always)]
            fn w_axis(&self) -> $V4 {
                self.w_axis
            }
            #[inline(always)]
            fn transform_vector3(&self, rhs: $V3) -> $V3 {
                $Mat4::transform_vector3(self, rhs)
            }
            #[inline(always)]
            fn transpose(&self) -> $Mat4 {
                $Mat4::transpose(self)
            }
        }

        impl Quaternion<$t, $V3, $V3A, $V4> for $Quat {
            const IDENTITY: $Quat = $Quat::IDENTITY;
            #[inline(always)]
            fn from_xyzw(x: $t, y: $t, z: $t, w: $t) -> $Quat {
                $Quat::from_xyzw(x, y, z, w)
            }
            #[inline(always)]
            fn from_array(a: [$t; 4]) -> $Quat {
                $Quat::from_array(a)
            }
            #[inline(always)]
            fn from_vec4(v: $V4) -> $Quat {
                $Quat::from_vec4(v)
            }
            #[inline(always)]
            fn from_rotation_arc(from: $V3, to: $V3) -> $Quat {
                $Quat::from_rotation_arc(from, to)
            }
            #[inline(always)]
            fn x(self) -> $t {
                self.x
            }
            #[inline(always)]
            fn w(self) -> $t {
                self.w
            }
            #[inline(always)]
            fn xyz(self) -> $V3 {
                $Quat::xyz(self)
            }
            #[inline(always)]
            fn length(self) -> $t {
                $Quat::length(self)
            }
            #[inline(always)]
            fn normalize(self) -> $Quat {
                $Quat::normalize(self)
            }
            #[inline(always)]
            fn inverse(self) -> $Quat {
                $Quat::inverse(self)
            }
            #[inline(always)]
            fn conjugate(self) -> $Quat {
                $Quat::conjugate(self)
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                $Quat::is_finite(self)
            }
            #[inline(always)]
            fn lerp(self, end: $Quat, s: $t) -> $Quat {
                $Quat::lerp(self, end, s)
            }
        }
    };
}

mask!(BVec3, BVec3A, BVec4, BVec4A);
vector3!(Vec3, f32, BVec3);
vector3!(Vec3A, f32, BVec3A);
vector3!(DVec3, f64, BVec3);
// `f32`'s joints are read into `Vec3A` (SIMD) and `Vec4`, `f64`'s into `DVec3` and `DVec4`.
glue!(f32, Vec3, Vec3A, Vec4, Mat4, Quat, BVec4A, point: Vec3A::from_vec4);
glue!(f64, DVec3, DVec3, DVec4, DMat4, DQuat, BVec4, point: DVec4::truncate);
