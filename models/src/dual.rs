//! The scalar of the generic model functions, and the few elementary functions whose dual parts
//! need care.
//!
//! Every physical model that an FMU unit evaluates has a version generic over [`DualScalar`]:
//! `f64` for the simulation, `Dual64` (or any num-dual type with f64 primitives) for exact
//! directional derivatives. With `T = f64` the generic code performs the same floating-point
//! operations in the same order as the f64 functions always did, so their results are bit for
//! bit those of the f64 API (which is a thin wrapper over the generic code).
//!
//! # Non-smooth points
//! Where a model branches (clamps, `abs`, `max`, table knots, thresholds such as a zero
//! airspeed), the dual part is the derivative of the branch that the real part takes: a
//! one-sided derivative at the switching point itself. The helpers here also keep the dual part
//! finite where the textbook derivative is infinite or 0/0 but the value is well defined:
//! `sqrt` and the Euclidean norm at 0 (derivative 0), `acos`/`asin` at ±1 (derivative 0, the
//! clamped branch) and `atan2` on the axes (the `atan(y/x)` form of num-dual is 0·∞ at `x = 0`).

use nalgebra::{RealField, Vector3};
use num_dual::DualNum;

/// Scalar the generic models run on: `f64`, `Dual64`, `DualSVec64<N>`, … (num-dual with its
/// nalgebra feature), the same bound as the controllers' flatness core.
pub trait DualScalar: DualNum<Primitive = f64> + RealField + Copy {}
impl<T: DualNum<Primitive = f64> + RealField + Copy> DualScalar for T {}

/// `T` with the real part `value` and the dual parts of `carrier`: for a value that must be
/// computed by a particular f64 expression (bit identity) while its derivative is that of an
/// equivalent smooth expression. With `T = f64` this is `value` itself.
#[inline(always)]
pub fn with_value<T: DualScalar>(value: f64, carrier: T) -> T {
    if T::NDERIV == 0 {
        T::from(value)
    } else {
        // carrier − carrier.re has the real part exactly 0.
        carrier - T::from(carrier.re()) + value
    }
}

/// A constant vector in `T`.
#[inline(always)]
pub fn lift3<T: DualScalar>(v: &Vector3<f64>) -> Vector3<T> {
    v.map(T::from)
}

/// The real parts of a vector.
#[inline(always)]
pub fn re3<T: DualScalar>(v: &Vector3<T>) -> Vector3<f64> {
    v.map(|x| x.re())
}

#[inline(always)]
pub fn sin_cos<T: DualScalar>(x: T) -> (T, T) {
    DualNum::sin_cos(&x)
}

#[inline(always)]
pub fn sin<T: DualScalar>(x: T) -> T {
    DualNum::sin(&x)
}

#[inline(always)]
pub fn cos<T: DualScalar>(x: T) -> T {
    DualNum::cos(&x)
}

#[inline(always)]
pub fn atan<T: DualScalar>(x: T) -> T {
    DualNum::atan(&x)
}

#[inline(always)]
pub fn tanh<T: DualScalar>(x: T) -> T {
    DualNum::tanh(&x)
}

/// `x^n` for a constant exponent (f64 `powf` at `T = f64`).
#[inline(always)]
pub fn powf<T: DualScalar>(x: T, n: f64) -> T {
    DualNum::powf(&x, n)
}

/// `√x`; at `x = 0` the dual part is 0 instead of ∞·0 (the branch `√0 = 0` held).
#[inline(always)]
pub fn sqrt<T: DualScalar>(x: T) -> T {
    if x.re() == 0.0 {
        T::from(x.re().sqrt())
    } else {
        DualNum::sqrt(&x)
    }
}

/// The Euclidean norm as nalgebra computes it (`√(x·x)`); dual part 0 at the zero vector.
#[inline(always)]
pub fn norm<T: DualScalar>(v: &Vector3<T>) -> T {
    let n2 = v.norm_squared();
    if n2.re() == 0.0 { T::zero() } else { v.norm() }
}

/// `hypot(x, y)`: the value of f64 `hypot`, the derivative of `√(x² + y²)`, 0 at the origin.
#[inline(always)]
pub fn hypot<T: DualScalar>(x: T, y: T) -> T {
    let value = x.re().hypot(y.re());
    if T::NDERIV == 0 || value == 0.0 {
        return T::from(value);
    }
    with_value(value, DualNum::sqrt(&(x * x + y * y)))
}

/// `atan2(y, x)`: the value of f64 `atan2`, the derivative `(x dy − y dx)/(x² + y²)` (finite
/// on the axes, 0 at the origin). The carrier rotates `(x, y)` by the angle itself, so that
/// `atan` is taken near 0 (as the controllers' flatness core does).
#[inline(always)]
pub fn atan2<T: DualScalar>(y: T, x: T) -> T {
    let t0 = y.re().atan2(x.re());
    if T::NDERIV == 0 || (x.re() == 0.0 && y.re() == 0.0) {
        return T::from(t0);
    }
    let (s0, c0) = t0.sin_cos();
    let xr = x * c0 + y * s0;
    let yr = y * c0 - x * s0;
    with_value(t0, DualNum::atan(&(yr / xr)))
}

/// `acos` of a value already clamped to [−1, 1]: at ±1 (the clamped end, or a tangent point
/// such as zero tilt) the dual part is 0 rather than ∞.
#[inline(always)]
pub fn acos<T: DualScalar>(x: T) -> T {
    if x.re().abs() >= 1.0 {
        T::from(x.re().acos())
    } else {
        DualNum::acos(&x)
    }
}

/// `asin` of a value already clamped to [−1, 1], dual part 0 at ±1 (as [`acos`]).
#[inline(always)]
pub fn asin<T: DualScalar>(x: T) -> T {
    if x.re().abs() >= 1.0 {
        T::from(x.re().asin())
    } else {
        DualNum::asin(&x)
    }
}

/// `|x|` (f64 `abs` at `T = f64`); at 0 the derivative of `+x`.
#[inline(always)]
pub fn abs<T: DualScalar>(x: T) -> T {
    if T::NDERIV == 0 {
        T::from(x.re().abs())
    } else if x.re() < 0.0 {
        -x
    } else {
        x
    }
}

/// f64 `signum` of the real part, a constant.
#[inline(always)]
pub fn signum<T: DualScalar>(x: T) -> T {
    T::from(x.re().signum())
}

/// `x.max(c)` for a constant `c` (f64 `max` at `T = f64`, so a NaN `x` gives `c`); at a tie
/// the derivative of `x`.
#[inline(always)]
pub fn max_c<T: DualScalar>(x: T, c: f64) -> T {
    let m = x.re().max(c);
    if T::NDERIV == 0 {
        T::from(m)
    } else if x.re() >= c {
        x
    } else {
        T::from(c)
    }
}

/// `x.min(c)` for a constant `c` (f64 `min` at `T = f64`); at a tie the derivative of `x`.
#[inline(always)]
pub fn min_c<T: DualScalar>(x: T, c: f64) -> T {
    let m = x.re().min(c);
    if T::NDERIV == 0 {
        T::from(m)
    } else if x.re() <= c {
        x
    } else {
        T::from(c)
    }
}

/// `x.clamp(lo, hi)` (f64 `clamp` at `T = f64`: NaN passes through); inside and at the bounds
/// the derivative of `x`, outside 0.
#[inline(always)]
pub fn clamp<T: DualScalar>(x: T, lo: f64, hi: f64) -> T {
    if T::NDERIV == 0 {
        T::from(x.re().clamp(lo, hi))
    } else if x.re() < lo {
        T::from(lo)
    } else if x.re() > hi {
        T::from(hi)
    } else {
        x
    }
}
