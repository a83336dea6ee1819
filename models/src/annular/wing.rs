//! Annular-wing aerodynamics: air frame eq. (2), angle of attack eq. (16), loads eq. (11)–(15)
//! with the coefficient fits eq. (19)–(22) (Table 2) and the colored noise of eq. (17).
//!
//! The loads include the fuselage: Table 2's coefficients were measured on the whole vehicle
//! without propellers (§2.2.1) and are referred to the centre of mass (the quarter chord).
//! Hysteresis is ignored, as in the paper.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use super::noise::WingCoefficientNoise;
use super::params::{AnnularParams, WingFit};
use crate::dual::{DualScalar, acos, clamp, norm, sin, with_value};

/// Below this airspeed (m/s) the air frame is undefined in practice: [`wing_loads`] returns
/// zero loads and α = 0.
///
/// At hover the airspeed is rounding noise whose direction, and so α, is arbitrary (anything
/// in [0, π] from one master to the next). The loads scale with V²: ½ρV²S = 5.2e-8 N per unit
/// coefficient at 1e-3 m/s (white wing, sea level), 8e-9 of the weight, so dropping them is
/// not felt; the threshold is far above rounding noise and far below the airspeeds the
/// cascade acts on.
pub const AIRSPEED_EPSILON: f64 = 1e-3;

/// Lift, drag and pitching-moment coefficients `C_WL`, `C_WD`, `C_WP` (reference area S,
/// reference length c).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WingCoefficients<T = f64> {
    pub lift: T,
    pub drag: T,
    pub moment: T,
}

/// Wraps α into (−π, π].
#[inline]
fn wrap(alpha: f64) -> f64 {
    let a = alpha.rem_euclid(TAU);
    if a > PI { a - TAU } else { a }
}

/// Eq. (19) on `[0, π]` (generic: the slope of the piece the real part is in).
fn lift_half<T: DualScalar>(f: &WingFit, a: T) -> T {
    let ar = a.re();
    if ar <= f.alpha_l0 {
        a * f.cl_slope_0
    } else if ar <= f.alpha_l1 {
        a * f.cl_slope_1 + f.cl_offset_1
    } else if ar <= PI - f.alpha_l1 {
        a * f.cl_slope_2 + f.cl_offset_2
    } else if ar <= PI - f.alpha_l0 {
        -((-a + PI) * f.cl_slope_1 + f.cl_offset_1)
    } else {
        (-a + PI) * -f.cl_slope_0
    }
}

/// d(eq. (19))/dα on `[0, π]`, left derivative at the knots.
fn lift_half_slope(f: &WingFit, a: f64) -> f64 {
    if a <= f.alpha_l0 {
        f.cl_slope_0
    } else if a <= f.alpha_l1 {
        f.cl_slope_1
    } else if a <= PI - f.alpha_l1 {
        f.cl_slope_2
    } else if a <= PI - f.alpha_l0 {
        f.cl_slope_1
    } else {
        f.cl_slope_0
    }
}

/// Eq. (20) on `[0, π]` (generic: the slope of the piece the real part is in).
fn drag_half<T: DualScalar>(f: &WingFit, a: T) -> T {
    let ar = a.re();
    if ar <= f.alpha_d0 {
        a * f.cd_slope_0 + f.cd_offset_0
    } else if ar <= FRAC_PI_2 {
        a * f.cd_slope_1 + f.cd_offset_1
    } else if ar <= PI - f.alpha_d0 {
        (-a + PI) * f.cd_slope_1 + f.cd_offset_1
    } else {
        (-a + PI) * f.cd_slope_0 + f.cd_offset_0
    }
}

/// d(eq. (20))/dα on `[0, π]`, left derivative at the knots.
fn drag_half_slope(f: &WingFit, a: f64) -> f64 {
    if a <= f.alpha_d0 {
        f.cd_slope_0
    } else if a <= FRAC_PI_2 {
        f.cd_slope_1
    } else if a <= PI - f.alpha_d0 {
        -f.cd_slope_1
    } else {
        -f.cd_slope_0
    }
}

/// Mean coefficients `C̄_WL`, `C̄_WD`, `C̄_WP` at angle of attack `alpha` (rad), eq. (19),
/// (20), (22).
///
/// The paper writes the fits for `α ∈ [0, π]`, the range of eq. (16), and states lift odd
/// and drag even in α; the fits are extended that way (`C_L(−α) = −C_L(α)`,
/// `C_D(−α) = C_D(α)`, and eq. (22) is odd by itself) and 2π-periodically, so the function is
/// defined and continuous for every real α (a Newton solver on eq. (42) may step to α < 0).
/// Eq. (19)–(20) also mirror about π/2: `C_L(π − α) = −C_L(α)`, `C_D(π − α) = C_D(α)`.
pub fn coefficients(fit: &WingFit, alpha: f64) -> WingCoefficients {
    coefficients_generic(fit, alpha)
}

/// [`coefficients`] over any [`DualScalar`]: the fits are piecewise linear, so the dual part
/// is the slope of the piece the real part lies in (at a knot the piece of smaller |α| for
/// α > 0, as [`coefficient_slopes`]); the moment `c_{p,α} sin α` is smooth.
pub fn coefficients_generic<T: DualScalar>(fit: &WingFit, alpha: T) -> WingCoefficients<T> {
    let a = with_value(wrap(alpha.re()), alpha);
    let (lift, drag) = if a.re() < 0.0 {
        (-lift_half(fit, -a), drag_half(fit, -a))
    } else {
        (lift_half(fit, a), drag_half(fit, a))
    };
    WingCoefficients {
        lift,
        drag,
        moment: sin(alpha) * fit.cp_amplitude,
    }
}

/// `dC̄/dα` of [`coefficients`], 1/rad (for Newton's method on eq. (42)). The fits are only
/// piecewise differentiable: at a knot this is the derivative of the piece on the side of
/// smaller |α| for α > 0 (the left derivative).
pub fn coefficient_slopes(fit: &WingFit, alpha: f64) -> WingCoefficients {
    let a = wrap(alpha);
    // Lift odd → slope even; drag even → slope odd.
    let (lift, drag) = if a < 0.0 {
        (lift_half_slope(fit, -a), -drag_half_slope(fit, -a))
    } else {
        (lift_half_slope(fit, a), drag_half_slope(fit, a))
    };
    WingCoefficients {
        lift,
        drag,
        moment: fit.cp_amplitude * alpha.cos(),
    }
}

/// Angle of attack eq. (16), `α = arccos(−v_z / V∞)` ∈ [0, π], of the air velocity relative to
/// the body `v_{A/B}^B`: α = 0 when the air comes head-on along `−k_B` (the vehicle flying
/// along its thrust axis), π/2 in pure edgewise flow. Returns 0 below [`AIRSPEED_EPSILON`].
pub fn angle_of_attack(air_velocity_body: Vector3<f64>) -> f64 {
    angle_of_attack_generic(air_velocity_body)
}

/// [`angle_of_attack`] over any [`DualScalar`]. In purely axial flow (α = 0 or π, where α
/// behaves as the cone `V_h/V∞` and has no derivative) and below [`AIRSPEED_EPSILON`] the dual
/// part is 0.
pub fn angle_of_attack_generic<T: DualScalar>(air_velocity_body: Vector3<T>) -> T {
    let v = norm(&air_velocity_body);
    if v.re().is_nan() {
        return T::from(f64::NAN);
    }
    if v.re() < AIRSPEED_EPSILON {
        return T::zero();
    }
    // Clamp: rounding can push the ratio a hair outside [−1, 1].
    acos(clamp(-air_velocity_body.z / v, -1.0, 1.0))
}

/// The air frame `R_A^B = [i_A j_A k_A]` of eq. (2): `i_A = n(v_{A/B}^B)`,
/// `j_A = n(k_B × i_A)`, `k_A = i_A × j_A`. Drag acts along `i_A` (downstream), lift along
/// `k_A` (the part of `k_B` normal to the flow), the pitching moment about `j_A` (positive =
/// nose up, toward larger α).
///
/// Where eq. (2) leaves the frame arbitrary we choose: `i_A = i_B` at zero airspeed, and
/// `j_A = j_B` in purely axial flow (α = 0 or π, where `k_B × i_A` vanishes and the mean lift
/// and moment are zero anyway).
pub fn air_frame(air_velocity_body: Vector3<f64>) -> Matrix3<f64> {
    air_frame_generic(air_velocity_body)
}

/// [`air_frame`] over any [`DualScalar`]; the chosen frames of the degenerate cases are
/// constants.
pub fn air_frame_generic<T: DualScalar>(air_velocity_body: Vector3<T>) -> Matrix3<T> {
    let v = norm(&air_velocity_body);
    let i_a = if v.re() < AIRSPEED_EPSILON || v.re().is_nan() {
        Vector3::x()
    } else {
        air_velocity_body / v
    };
    // k_B × i_A = (−i_y, i_x, 0), of norm sin α.
    let cross = Vector3::new(-i_a.y, i_a.x, T::zero());
    let s = norm(&cross);
    let j_a = if s.re() > 1e-12 {
        cross / s
    } else {
        Vector3::y()
    };
    let k_a = i_a.cross(&j_a);
    Matrix3::from_columns(&[i_a, j_a, k_a])
}

/// Aerodynamic loads of the wing (and fuselage) at one instant, in f64 or any [`DualScalar`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound(
    serialize = "T: nalgebra::Scalar + Serialize",
    deserialize = "T: nalgebra::Scalar + Deserialize<'de>"
))]
pub struct WingLoads<T = f64> {
    /// `F_W^B` eq. (11), N, body frame.
    pub force_body: Vector3<T>,
    /// `M_W^B` eq. (12), N·m, body frame, about the centre of mass (quarter chord).
    pub moment_body: Vector3<T>,
    /// α eq. (16), rad, in [0, π].
    pub angle_of_attack: T,
    /// V∞ = |v_{A/B}|, m/s.
    pub airspeed: T,
    /// `F_WL` eq. (13), N (along `k_A`).
    pub lift: T,
    /// `F_WD` eq. (14), N (along `i_A`).
    pub drag: T,
    /// `M_WP` eq. (15), N·m (about `j_A`).
    pub pitching_moment: T,
    /// The coefficients used, noise included (eq. (17)).
    pub coefficients: WingCoefficients<T>,
}

impl<T: DualScalar> WingLoads<T> {
    /// No loads, α = 0 (below [`AIRSPEED_EPSILON`]).
    fn zero() -> Self {
        let z = T::zero();
        Self {
            force_body: Vector3::zeros(),
            moment_body: Vector3::zeros(),
            angle_of_attack: z,
            airspeed: z,
            lift: z,
            drag: z,
            pitching_moment: z,
            coefficients: WingCoefficients {
                lift: z,
                drag: z,
                moment: z,
            },
        }
    }
}

impl Default for WingLoads {
    fn default() -> Self {
        Self::zero()
    }
}

/// Wing loads eq. (11)–(15) for the air velocity **relative to the body**,
/// `v_{A/B}^B = R^T (v_{A/I} − v_{B/I})` (eq. (1), body axes; e.g. `(0, 0, −10)` m/s when
/// flying at 10 m/s along `k_B` in still air), with the coefficient noise `noise` added as in
/// eq. (17) (pass `&WingCoefficientNoise::default()` for the mean model `F̄_W`, `M̄_W` of
/// eq. (37) and (49)).
///
/// Below [`AIRSPEED_EPSILON`] the loads are zero and α = 0.
pub fn wing_loads(
    p: &AnnularParams,
    air_velocity_body: Vector3<f64>,
    noise: &WingCoefficientNoise,
) -> WingLoads {
    wing_loads_generic(p, air_velocity_body, noise)
}

/// [`wing_loads`] over any [`DualScalar`] (Gill & D'Andrea 2020, eq. (11)–(22)), the noise held
/// (a sampled state, constant between samples). Exact away from the fits' knots and from axial
/// flow; at a knot the slope of the piece taken ([`coefficients_generic`]); in purely axial
/// flow the drag `∝ |α|` has no derivative and the dual part of α is 0
/// ([`angle_of_attack_generic`]); below [`AIRSPEED_EPSILON`] the zero loads are constant.
pub fn wing_loads_generic<T: DualScalar>(
    p: &AnnularParams,
    air_velocity_body: Vector3<T>,
    noise: &WingCoefficientNoise,
) -> WingLoads<T> {
    let v = norm(&air_velocity_body);
    if v.re() < AIRSPEED_EPSILON {
        return WingLoads::zero();
    }
    let alpha = angle_of_attack_generic(air_velocity_body);
    let mean = coefficients_generic(&p.wing, alpha);
    // Eq. (17): C(α, t) = C̄(α) + η(t).
    let c = WingCoefficients {
        lift: mean.lift + noise.lift,
        drag: mean.drag + noise.drag,
        moment: mean.moment + noise.moment,
    };
    let qs = T::from(0.5 * p.air_density) * v * v * p.wing_area;
    let lift = c.lift * qs; // (13)
    let drag = c.drag * qs; // (14)
    let pitching_moment = c.moment * qs * p.chord; // (15)
    let r = air_frame_generic(air_velocity_body);
    WingLoads {
        // (11): R_A^B (F_WD, 0, F_WL).
        force_body: r * Vector3::new(drag, T::zero(), lift),
        // (12): R_A^B (0, M_WP, 0).
        moment_body: r * Vector3::new(T::zero(), pitching_moment, T::zero()),
        angle_of_attack: alpha,
        airspeed: v,
        lift,
        drag,
        pitching_moment,
        coefficients: c,
    }
}

/// The theoretical lift coefficient of Appendix A, eq. (A1)–(A7), used in §2.1 to size the
/// chord: the section polar (A6) with `c_{dwL,α} = 4` and the stall sigmoid (A7)
/// (`stall_angle` α₀, rad, and `stall_sharpness` M, 1/rad; the paper does not print its
/// values), integrated around the ring by (A5), `C_WL = (1/S) ∫ C_dwL(α_dw) c (D/2) dθ`
/// `= ½ ∫₀^{2π} C_dwL(α_dw) dθ` with `S = D c`. For `α ∈ [0, π/2]`.
///
/// (A4) as printed, `atan2(v_0, v_2)`, gives angles near ±π for small α; the meant local angle
/// is that of the in-plane flow to the chord, `α_dw = atan2(sin α |cos θ|, cos α)`, taken
/// positive on both halves of the ring since both push the same way (a signed angle would
/// cancel in (A5)). (A5) adds section lift coefficients without projecting them onto the
/// vehicle's lift direction; kept as printed, its small-α slope is `½ · 4 · ∫|cos θ| dθ = 8`,
/// close to the measured 7.45–8.78 of Table 2.
pub fn appendix_a_lift_coefficient(alpha: f64, stall_angle: f64, stall_sharpness: f64) -> f64 {
    const N: usize = 720;
    let section = |a: f64| {
        // (A7), rewritten: σ = 1 − e^{2Mα₀} / ((1 + e^{−M(α−α₀)})(1 + e^{M(α+α₀)})).
        let m = stall_sharpness;
        let l1 = 1.0 / (1.0 + (-m * (a - stall_angle)).exp());
        let l2 = 1.0 / (1.0 + (m * (a + stall_angle)).exp());
        let sigma = 1.0 - (2.0 * m * stall_angle).exp() * l1 * l2;
        // (A6).
        4.0 * a * (1.0 - sigma) + 2.0 * sigma * a.sin() * a.cos()
    };
    let (s, c) = alpha.sin_cos();
    let dtheta = TAU / N as f64;
    // Midpoint rule: exact to O(Δθ²) for the smooth integrand (|cos θ| kinks at the nodes'
    // midpoints are integrable and converge at the same rate).
    let sum: f64 = (0..N)
        .map(|k| {
            let theta = (k as f64 + 0.5) * dtheta;
            section((s * theta.cos().abs()).atan2(c))
        })
        .sum();
    0.5 * sum * dtheta
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::annular::params::{
        SIZING_AIRSPEED, SIZING_ANGLE_OF_ATTACK, SIZING_LIFT, TABLE2_BLUE, TABLE2_WHITE,
    };
    use approx::assert_relative_eq;

    fn fits() -> [WingFit; 2] {
        [WingFit::white(), WingFit::blue()]
    }

    fn knots(f: &WingFit) -> Vec<f64> {
        vec![
            f.alpha_l0,
            f.alpha_l1,
            PI - f.alpha_l1,
            PI - f.alpha_l0,
            f.alpha_d0,
            FRAC_PI_2,
            PI - f.alpha_d0,
            0.0,
            PI,
            -f.alpha_l0,
            -f.alpha_d0,
        ]
    }

    #[test]
    fn coefficients_are_continuous_at_every_knot() {
        let h = 1e-10;
        for f in fits() {
            for k in knots(&f) {
                let lo = coefficients(&f, k - h);
                let hi = coefficients(&f, k + h);
                // Largest slope is c_{l,α,0} < 9, so 2h·9 bounds a continuous jump.
                assert!(
                    (lo.lift - hi.lift).abs() < 1e-8,
                    "lift at {k}: {lo:?} {hi:?}"
                );
                assert!(
                    (lo.drag - hi.drag).abs() < 1e-8,
                    "drag at {k}: {lo:?} {hi:?}"
                );
                assert!((lo.moment - hi.moment).abs() < 1e-8);
            }
        }
    }

    #[test]
    fn printed_table_2_is_discontinuous_which_is_why_it_is_reconciled() {
        // Documents the reason for `WingFit::reconciled`: the rounded values leave gaps.
        let f = TABLE2_WHITE;
        let gap = coefficients(&f, f.alpha_d0 + 1e-12).drag - coefficients(&f, f.alpha_d0).drag;
        assert!(gap.abs() > 5e-3, "{gap}");
        let f = TABLE2_BLUE;
        let gap = coefficients(&f, f.alpha_l1 + 1e-12).lift - coefficients(&f, f.alpha_l1).lift;
        assert!(gap.abs() > 5e-3, "{gap}");
    }

    #[test]
    fn lift_is_odd_drag_even_and_both_mirror_about_90_degrees() {
        for f in fits() {
            for k in 0..=200 {
                let a = PI * k as f64 / 200.0;
                let c = coefficients(&f, a);
                let n = coefficients(&f, -a);
                assert_relative_eq!(n.lift, -c.lift, epsilon = 1e-12);
                assert_relative_eq!(n.drag, c.drag, epsilon = 1e-12);
                assert_relative_eq!(n.moment, -c.moment, epsilon = 1e-12);
                let m = coefficients(&f, PI - a);
                assert_relative_eq!(m.lift, -c.lift, epsilon = 1e-12);
                assert_relative_eq!(m.drag, c.drag, epsilon = 1e-12);
                assert_relative_eq!(m.moment, c.moment, epsilon = 1e-12);
                // 2π-periodic.
                let w = coefficients(&f, a + TAU);
                assert_relative_eq!(w.lift, c.lift, epsilon = 1e-12);
            }
            assert_eq!(coefficients(&f, 0.0).lift, 0.0);
            assert!(coefficients(&f, PI).lift.abs() < 1e-12);
            assert!(coefficients(&f, FRAC_PI_2).lift.abs() < 1e-12);
        }
    }

    #[test]
    fn coefficients_match_table_2_pieces() {
        let f = WingFit::white();
        assert_relative_eq!(coefficients(&f, 0.1).lift, 0.878, epsilon = 1e-12);
        assert_relative_eq!(coefficients(&f, 0.1).drag, 0.19 + 0.31, epsilon = 1e-12);
        assert_relative_eq!(
            coefficients(&f, 1.0).moment,
            f.cp_amplitude * 1.0_f64.sin(),
            epsilon = 1e-15
        );
        let b = WingFit::blue();
        assert_relative_eq!(coefficients(&b, 0.1).lift, 0.745, epsilon = 1e-12);
    }

    #[test]
    fn slopes_match_finite_differences_away_from_knots() {
        for f in fits() {
            let ks = knots(&f);
            for k in 0..400 {
                let a = -4.0 + 8.0 * (k as f64 + 0.37) / 400.0;
                if ks.iter().any(|&kn| (wrap(a).abs() - kn.abs()).abs() < 1e-3) {
                    continue;
                }
                let h = 1e-6;
                let p = coefficients(&f, a + h);
                let m = coefficients(&f, a - h);
                let s = coefficient_slopes(&f, a);
                assert_relative_eq!(s.lift, (p.lift - m.lift) / (2.0 * h), epsilon = 1e-6);
                assert_relative_eq!(s.drag, (p.drag - m.drag) / (2.0 * h), epsilon = 1e-6);
                assert_relative_eq!(s.moment, (p.moment - m.moment) / (2.0 * h), epsilon = 1e-6);
            }
        }
    }

    #[test]
    fn angle_of_attack_follows_eq_16() {
        assert_eq!(angle_of_attack(Vector3::new(0.0, 0.0, -5.0)), 0.0);
        assert_relative_eq!(angle_of_attack(Vector3::new(3.0, -4.0, 0.0)), FRAC_PI_2);
        assert_relative_eq!(angle_of_attack(Vector3::new(0.0, 0.0, 2.0)), PI);
        let a = 0.3_f64;
        let v = 7.0 * Vector3::new(-a.sin(), 0.0, -a.cos());
        assert_relative_eq!(angle_of_attack(v), a, epsilon = 1e-12);
        assert_eq!(angle_of_attack(Vector3::zeros()), 0.0);
    }

    #[test]
    fn air_frame_is_a_rotation_with_i_along_the_flow() {
        for v in [
            Vector3::new(1.0, 2.0, -3.0),
            Vector3::new(0.0, 0.0, -1.0),
            Vector3::new(0.0, 0.0, 4.0),
            Vector3::zeros(),
            Vector3::new(-1e-3, 0.0, 1.0),
        ] {
            let r = air_frame(v);
            assert_relative_eq!(r.transpose() * r, Matrix3::identity(), epsilon = 1e-12);
            assert_relative_eq!(r.determinant(), 1.0, epsilon = 1e-12);
            if v.norm() > 0.0 {
                assert_relative_eq!(r.column(0).into_owned(), v.normalize(), epsilon = 1e-12);
            }
            // j_A ⊥ k_B (eq. (2)): the lift is in the plane of the flow and k_B.
            assert!(r[(2, 1)].abs() < 1e-12);
        }
    }

    #[test]
    fn loads_are_finite_and_zero_at_zero_airspeed() {
        let p = AnnularParams::white();
        let noise = WingCoefficientNoise {
            lift: 0.05,
            drag: -0.03,
            moment: 0.01,
        };
        for v in [Vector3::zeros(), Vector3::new(0.0, 0.0, 1e-12)] {
            let l = wing_loads(&p, v, &noise);
            assert_eq!(l.force_body, Vector3::zeros());
            assert_eq!(l.moment_body, Vector3::zeros());
            assert_eq!(l.angle_of_attack, 0.0);
        }
        // Just above the threshold: finite, tiny.
        for v in [Vector3::new(0.0, 0.0, 2e-9), Vector3::new(1e-8, -1e-8, 0.0)] {
            let l = wing_loads(&p, v, &noise);
            assert!(
                l.force_body
                    .iter()
                    .all(|x| x.is_finite() && x.abs() < 1e-15)
            );
            assert!(l.angle_of_attack.is_finite());
        }
    }

    #[test]
    fn blue_wing_lifts_7_newton_at_the_sizing_point() {
        // §2.1: 7 N at 10 m/s and 12° (the chord was sized on the blue wing, params.rs).
        let p = AnnularParams::blue();
        let a = SIZING_ANGLE_OF_ATTACK;
        let v = SIZING_AIRSPEED * Vector3::new(-a.sin(), 0.0, -a.cos());
        let l = wing_loads(&p, v, &WingCoefficientNoise::default());
        assert_relative_eq!(l.angle_of_attack, a, epsilon = 1e-12);
        assert_relative_eq!(l.lift, SIZING_LIFT, epsilon = 1e-9);
        let k_a = air_frame(v).column(2).into_owned();
        assert_relative_eq!(l.force_body.dot(&k_a), SIZING_LIFT, epsilon = 1e-9);
        // The resultant adds the drag (C̄_WD = 0.558 → 2.89 N).
        let mag = l.force_body.norm();
        assert!(mag > 7.0 && mag < 7.7, "{mag}");
        // The white wing, same chord, same point: C̄_WL = 1.2166 → 6.30 N.
        let w = wing_loads(&AnnularParams::white(), v, &WingCoefficientNoise::default());
        assert_relative_eq!(w.lift, 6.30, epsilon = 0.01);
    }

    #[test]
    fn force_directions_follow_the_air_frame() {
        // Flying along +i_B-ish with k_B tilted: air from +k_B/+i_B side.
        let p = AnnularParams::white();
        let a = 0.2_f64;
        let v = 10.0 * Vector3::new(-a.sin(), 0.0, -a.cos());
        let l = wing_loads(&p, v, &WingCoefficientNoise::default());
        // Drag is along the flow: positive component along v.
        assert!(l.force_body.dot(&v) > 0.0);
        // Lift points along the part of k_B normal to the flow: (−cos α, 0, sin α).
        let lift_dir = Vector3::new(-a.cos(), 0.0, a.sin());
        assert_relative_eq!(l.force_body.dot(&lift_dir), l.lift, epsilon = 1e-12);
        assert!(l.lift > 0.0);
        // Negative c_{p,α}: nose-down, i.e. a moment that reduces α. j_A = −j_B here, so the
        // moment has a positive j_B component.
        assert!(l.pitching_moment < 0.0);
        assert!(l.moment_body.y > 0.0);
        // Lift is invariant to the twist about k_B (the symmetry §3.5 relies on).
        let rz = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), 1.1);
        let l2 = wing_loads(&p, rz * v, &WingCoefficientNoise::default());
        assert_relative_eq!(l2.force_body, rz * l.force_body, epsilon = 1e-12);
        assert_relative_eq!(l2.moment_body, rz * l.moment_body, epsilon = 1e-12);
    }

    #[test]
    fn appendix_a_small_angle_slope_is_8_per_rad() {
        // Stall far away: the section is linear, (A5) gives 8α for small α.
        let a = 1e-3;
        let c = appendix_a_lift_coefficient(a, 0.5, 30.0);
        assert_relative_eq!(c / a, 8.0, epsilon = 0.01);
        assert_eq!(appendix_a_lift_coefficient(0.0, 0.2, 30.0), 0.0);
        // Stall rounds the curve off below the linear value.
        let lin = appendix_a_lift_coefficient(0.21, 1.0, 30.0);
        let stalled = appendix_a_lift_coefficient(0.21, 0.15, 30.0);
        assert!(stalled < lin);
    }
}
