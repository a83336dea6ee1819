//! The APC 13×10E propeller in axial flow: thrust and shaft torque from the advance ratio
//! `J = V/(nD)` through APC's coefficients `C_T(J)`, `C_P(J)` ([`honghu::APC_13X10E`]),
//! continued past zero thrust into windmilling by a blade-element estimate
//! ([`honghu::APC_13X10E_WINDMILL_ESTIMATE`]).
//!
//! `T = C_T ρ n² D⁴`, `Q = P/ω = C_P ρ n² D⁵ / (2π)`, n in rev/s, V the airspeed component
//! along the thrust axis `x_b` (positive when the air comes from ahead of the propeller).
//!
//! The curve, continuous in J everywhere (piecewise linear between its knots):
//! * `J < 0` (the rotor descends into its own slipstream, vortex-ring territory for which no
//!   data exist): held at the static `J = 0` values;
//! * `0 ≤ J ≤ 0.9283`: APC's table, to APC's zero-thrust row;
//! * `0.9283 < J ≤ 3`: the blade-element estimate, shifted by its misfit at the end of the data
//!   so that it joins APC's last row (`C_T` and `C_P` keep falling with nearly the last
//!   interval's slope, then flatten where the outboard sections reach negative stall);
//! * `J > 3`: `C(J) = C(3) (J/3)²`, the stalled, nearly stopped rotor whose thrust and torque
//!   are the blade drag `∝ ρ V² D²`. Written in that form (`T = C_T(3)/9 · ρ V² D²`), the loads
//!   stay finite and continuous as n → 0: a stopped rotor in a wind has drag and is driven
//!   round (windmilling).
//!
//! A reversed rotor (n < 0, which the motor never drives) adds the static coefficients with
//! the signed square `n|n|` to the stopped-rotor loads, so the loads stay continuous through
//! n = 0 and oppose the reversed rotation.

use serde::{Deserialize, Serialize};

use crate::dual::{DualScalar, abs, max_c};
use crate::honghu;
use crate::limits;

use super::{PropulsionError, invalid};

const N_DATA: usize = honghu::APC_13X10E.len();
const N_EXT: usize = honghu::APC_13X10E_WINDMILL_ESTIMATE.len();

/// The knots `[J, C_T, C_P]` of the whole curve: APC's table, then the windmill estimate
/// shifted to join it.
const KNOTS: [[f64; 3]; N_DATA + N_EXT] = knots();

const fn knots() -> [[f64; 3]; N_DATA + N_EXT] {
    let mut k = [[0.0; 3]; N_DATA + N_EXT];
    let mut i = 0;
    while i < N_DATA {
        k[i] = honghu::APC_13X10E[i];
        i += 1;
    }
    let end = honghu::APC_13X10E[N_DATA - 1];
    let est = honghu::PROPELLER_ESTIMATE_AT_DATA_END;
    let mut j = 0;
    while j < N_EXT {
        let e = honghu::APC_13X10E_WINDMILL_ESTIMATE[j];
        k[N_DATA + j] = [e[0], e[1] + end[1] - est[1], e[2] + end[2] - est[2]];
        j += 1;
    }
    k
}

/// The last knot, beyond which `C ∝ J²`.
const LAST: [f64; 3] = KNOTS[N_DATA + N_EXT - 1];

/// Largest advance ratio reported by [`advance_ratio`] (a stopped rotor in a wind).
pub const MAX_REPORTED_ADVANCE_RATIO: f64 = 100.0;

/// Diameter and air density of the propeller model.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PropellerParams {
    /// Reference diameter D of the coefficients, m.
    pub diameter: f64,
    /// Air density ρ, kg/m³.
    pub air_density: f64,
}

impl PropellerParams {
    /// The APC 13×10E at ISA sea level: D = [`honghu::APC_13X10E_DIAMETER`] (12.95 in, the
    /// diameter APC's coefficients are normalised with), ρ = 1.225 kg/m³.
    pub fn honghu() -> Self {
        Self {
            diameter: honghu::APC_13X10E_DIAMETER,
            air_density: honghu::AIR_DENSITY,
        }
    }

    /// `diameter` in [`limits::LENGTH`], `air_density` in [`limits::AIR_DENSITY`].
    pub fn validate(&self) -> Result<(), PropulsionError> {
        limits::check(self.diameter, &limits::LENGTH, "m")
            .map_err(|r| invalid("propeller_diameter", self.diameter.to_string(), r))?;
        limits::check(self.air_density, &limits::AIR_DENSITY, "kg/m³")
            .map_err(|r| invalid("air_density", self.air_density.to_string(), r))
    }
}

/// `(C_T, C_P)` at advance ratio `j` (the curve of the module docs; NaN gives NaN).
pub fn coefficients(j: f64) -> (f64, f64) {
    coefficients_generic(j)
}

/// [`coefficients`] over any [`DualScalar`]: piecewise linear in J between the knots (the
/// dual part is the slope of the segment the real part lies in; at a knot the segment above
/// it), constant for J ≤ 0, `∝ J²` beyond the last knot.
pub fn coefficients_generic<T: DualScalar>(j: T) -> (T, T) {
    if j.re().is_nan() {
        return (T::from(f64::NAN), T::from(f64::NAN));
    }
    if j.re() <= 0.0 {
        return (T::from(KNOTS[0][1]), T::from(KNOTS[0][2]));
    }
    if j.re() >= LAST[0] {
        let s = (j / LAST[0]) * (j / LAST[0]);
        return (s * LAST[1], s * LAST[2]);
    }
    // First knot strictly above j; j > 0 = KNOTS[0][0], so i ≥ 1.
    let i = KNOTS.partition_point(|k| k[0] <= j.re());
    let (a, b) = (KNOTS[i - 1], KNOTS[i]);
    let t = (j - a[0]) / (b[0] - a[0]);
    (t * (b[1] - a[1]) + a[1], t * (b[2] - a[2]) + a[2])
}

/// The advance ratio `V/(nD)` of a rotor at `omega` (rad/s) in the axial airspeed `v_axial`
/// (m/s), for output: 0 for `V ≤ 0` (where the curve holds its static values), capped at
/// [`MAX_REPORTED_ADVANCE_RATIO`] (a stopped rotor in a wind).
pub fn advance_ratio(p: &PropellerParams, omega: f64, v_axial: f64) -> f64 {
    advance_ratio_generic(p, omega, v_axial)
}

/// [`advance_ratio`] over any [`DualScalar`]; the 0 and capped branches are constants.
pub fn advance_ratio_generic<T: DualScalar>(p: &PropellerParams, omega: T, v_axial: T) -> T {
    if v_axial.re() <= 0.0 {
        return T::zero();
    }
    let nd = abs(omega) / std::f64::consts::TAU * p.diameter;
    if (nd * MAX_REPORTED_ADVANCE_RATIO).re() <= v_axial.re() {
        T::from(MAX_REPORTED_ADVANCE_RATIO)
    } else {
        v_axial / nd
    }
}

/// Thrust along the rotor axis (N) and aerodynamic shaft torque opposing the rotation (N·m)
/// of the propeller at `omega` (rad/s, positive in its sense of rotation) in the axial airspeed
/// `v_axial` (m/s). A negative torque drives the rotor (windmilling). Continuous in both
/// arguments, finite for finite ones.
pub fn loads(p: &PropellerParams, omega: f64, v_axial: f64) -> (f64, f64) {
    loads_generic(p, omega, v_axial)
}

/// [`loads`] over any [`DualScalar`]. Continuous but only piecewise smooth: the dual part is
/// the derivative of the branch taken (the knot segment of `coefficients_generic`, the stopped-
/// rotor form `∝ V²` for `nD·J_last ≤ V`, the static values for `V ≤ 0`, the reversed-rotor
/// term for `n < 0`), one-sided at the switching points.
pub fn loads_generic<T: DualScalar>(p: &PropellerParams, omega: T, v_axial: T) -> (T, T) {
    let (rho, d) = (p.air_density, p.diameter);
    let n = omega / std::f64::consts::TAU;
    let forward = max_c(n, 0.0);
    // Stopped-rotor (J > LAST) form, ρ V² D² C/J², free of the division by n.
    let stalled = |c: f64| T::from(c / (LAST[0] * LAST[0]) * rho) * v_axial * v_axial * d * d;
    let (mut thrust, mut torque) =
        if v_axial.re() > 0.0 && (forward * d * LAST[0]).re() <= v_axial.re() {
            (
                stalled(LAST[1]),
                stalled(LAST[2]) * d / std::f64::consts::TAU,
            )
        } else {
            let j = if v_axial.re() > 0.0 {
                v_axial / (forward * d)
            } else {
                T::zero()
            };
            let (ct, cp) = coefficients_generic(j);
            let q = T::from(rho) * forward * forward * d.powi(4);
            (ct * q, cp * q * d / std::f64::consts::TAU)
        };
    if n.re() < 0.0 {
        let q = T::from(rho) * n * abs(n) * d.powi(4);
        thrust += q * KNOTS[0][1];
        torque += q * KNOTS[0][2] * d / std::f64::consts::TAU;
    }
    (thrust, torque)
}

/// The advance ratio at which the thrust vanishes (APC's last row), for solvers.
pub const ZERO_THRUST_ADVANCE_RATIO: f64 = honghu::APC_13X10E[N_DATA - 1][0];
