//! Lines 2–22 of Algorithm 1, generic over the scalar: R, a_T, f_a and the linear system
//! N, h of (29), for the branch, root and weight an f64 [`Plan`] chose.

use nalgebra::{Matrix3, Matrix4, RealField, Vector3, Vector4};
use num_dual::DualNum;

use super::blend::{blended_direction, regular_weight};
use super::{Branch, Core, Flatness, Plan};

/// Scalar the generic core runs on: `f64`, `Dual64`, `DualSVec64<N>`, … (num-dual with its
/// nalgebra feature).
pub trait FlatScalar: DualNum<Primitive = f64> + RealField + Copy {}
impl<T: DualNum<Primitive = f64> + RealField + Copy> FlatScalar for T {}

#[inline(always)]
pub(super) fn sin_cos<T: FlatScalar>(x: T) -> (T, T) {
    DualNum::sin_cos(&x)
}
#[inline(always)]
pub(super) fn sqrt<T: FlatScalar>(x: T) -> T {
    DualNum::sqrt(&x)
}
/// atan2 with derivatives that stay finite at `x = 0` (num-dual's is `atan(y/x)`): rotate
/// `(x, y)` by the f64 angle θ₀, then `θ₀ + atan(y′/x′)` with `x′ > 0`.
#[inline(always)]
pub(super) fn atan2<T: FlatScalar>(y: T, x: T) -> T {
    let t0 = y.re().atan2(x.re());
    let (s0, c0) = t0.sin_cos();
    let xr = x * c0 + y * s0;
    let yr = y * c0 - x * s0;
    DualNum::atan(&(yr / xr)) + t0
}
#[inline(always)]
pub(super) fn norm<T: FlatScalar>(v: &Vector3<T>) -> T {
    sqrt(v.dot(v))
}
#[inline(always)]
pub(super) fn lift<T: FlatScalar>(v: &Vector3<f64>) -> Vector3<T> {
    v.map(T::from)
}

/// `N = [N₁; x_b N₂₂]` from its first row and its lower blocks (29).
fn assemble<T: FlatScalar>(n1: [T; 4], x_b: &Vector3<T>, n22: &Matrix3<T>) -> Matrix4<T> {
    let mut n = Matrix4::zeros();
    for (k, v) in n1.into_iter().enumerate() {
        n[(0, k)] = v;
    }
    n.fixed_view_mut::<3, 1>(1, 0).copy_from(x_b);
    n.fixed_view_mut::<3, 3>(1, 1).copy_from(n22);
    n
}

/// How `y_b` is fixed: (17) about `v_a`, or `y_b ∥ u × (v̇ − g)` for a direction `u` with
/// rate `u̇` ((36): `u = z_b^fix`, `u̇ = 0`; in the blend band see [`super::blend`]).
enum YRule<T> {
    Regular,
    Held {
        u: Vector3<T>,
        u_dot: Vector3<T>,
        k: T,
    },
}

impl Flatness {
    /// Lines 2–22 of Algorithm 1 in any [`FlatScalar`], for the branch, root and weight of
    /// `plan`: `v = p⁽¹⁾`, `a = p⁽²⁾`, `j = p⁽³⁾`; the wind `w̄` is constant.
    pub fn core<T: FlatScalar>(
        &self,
        v: &Vector3<T>,
        a: &Vector3<T>,
        j: &Vector3<T>,
        wind: &Vector3<f64>,
        plan: &Plan,
    ) -> Core<T> {
        let p = &self.params;
        let va = v - lift::<T>(wind);
        let s = a - lift::<T>(&p.gravity);
        if plan.neglect_aero {
            return self.core_without_aero(&s, j, plan);
        }
        let zero = T::zero();
        // y_b (17) or y_b ∥ u × (v̇ − g); the airspeed in the plane ⊥ y_b; γ (21) about y_b.
        let (y_b, va_perp, gamma, rule) = if plan.branch == Branch::Regular {
            let n = va.cross(&s);
            let nn = norm(&n);
            let gamma = atan2(nn, s.dot(&va)) * plan.r;
            (n * (T::from(plan.r) / nn), va, gamma, YRule::Regular)
        } else {
            let (u, u_dot) = if plan.branch == Branch::Blend {
                let weight = regular_weight(p, &va, a, &s, j);
                blended_direction(&plan.z_b_fix, plan.r, &va, a, weight)
            } else {
                (lift::<T>(&plan.z_b_fix), Vector3::zeros())
            };
            let n = u.cross(&s);
            let k = norm(&n);
            let y_b = n / k;
            let va_perp = va - y_b * y_b.dot(&va);
            let gamma = atan2(va_perp.cross(&s).dot(&y_b), va_perp.dot(&s));
            (y_b, va_perp, gamma, YRule::Held { u, u_dot, k })
        };
        let (rot, a_t, f_a, n22, h2, alpha) =
            self.force_balance(&va, &va_perp, &y_b, gamma, a, j, plan);
        let z_b = rot.column(2).into_owned();
        // (30a), (30c) / (41a), (41c), the latter with ‖u × (v̇ − g)‖ ω_x = (u̇ × (v̇ − g) +
        // u × v̈) · z_b for a moving u.
        let (n1, h1) = match rule {
            YRule::Regular => {
                let vb = rot.transpose() * va;
                ([zero, -vb.z, zero, vb.x], y_b.dot(a))
            }
            YRule::Held { u, u_dot, k } => (
                [zero, k, zero, zero],
                (u_dot.cross(&s) + u.cross(j)).dot(&z_b),
            ),
        };
        let x_b = rot.column(0).into_owned();
        Core {
            rotation: rot,
            thrust_accel: a_t,
            aero_force: f_a,
            n: assemble(n1, &x_b, &n22),
            h: Vector4::new(h1, h2.x, h2.y, h2.z),
            alpha,
        }
    }

    /// (35), (36), (24b), (39): `x_b ∥ v̇ − g`, `a_T = ‖v̇ − g‖`, f_a neglected (the
    /// low-airspeed branch below the airspeed at which f_a is kept, see [`Plan`]).
    fn core_without_aero<T: FlatScalar>(
        &self,
        s: &Vector3<T>,
        j: &Vector3<T>,
        plan: &Plan,
    ) -> Core<T> {
        let zero = T::zero();
        let z_fix = lift::<T>(&plan.z_b_fix);
        let s_norm = norm(s);
        let x_b = s / s_norm;
        let n = z_fix.cross(s);
        let k = norm(&n);
        let y_b = n / k;
        let z_b = x_b.cross(&y_b);
        // N₂ = [R e1, −a_T R[e1]] = [x_b, 0, −a_T z_b, a_T y_b].
        let n22 = Matrix3::from_columns(&[Vector3::zeros(), -z_b * s_norm, y_b * s_norm]);
        Core {
            rotation: Matrix3::from_columns(&[x_b, y_b, z_b]),
            thrust_accel: s_norm,
            aero_force: Vector3::zeros(),
            n: assemble([zero, k, zero, zero], &x_b, &n22),
            h: Vector4::new(z_fix.cross(j).dot(&z_b), j.x, j.y, j.z),
            alpha: T::from(plan.alpha),
        }
    }

    /// α (22) with its implicit derivative, R (24a), f_a (6), a_T (20a), and the lower blocks
    /// of (29): `N₂₂ = R ψ` and `h₂` ((30b), (30d) / (41b), (41d)), for `y_b` and γ given.
    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn force_balance<T: FlatScalar>(
        &self,
        va: &Vector3<T>,
        va_perp: &Vector3<T>,
        y_b: &Vector3<T>,
        gamma: T,
        a: &Vector3<T>,
        j: &Vector3<T>,
        plan: &Plan,
    ) -> (Matrix3<T>, T, Vector3<T>, Matrix3<T>, Vector3<T>, T) {
        let p = &self.params;
        let m = p.mass;
        let zero = T::zero();
        let s = a - lift::<T>(&p.gravity);
        let s_norm = norm(&s);
        let ap = &self.aero.params;
        let rho_s = ap.air_density * ap.wing_area;
        let v2 = va.dot(va);
        let speed = sqrt(v2);
        // (22)–(23): one Newton step at the f64 root carries the implicit derivative of α.
        let h_ratio = s_norm * (2.0 * m / rho_s) / v2;
        let (sg, _) = sin_cos(gamma - T::from(plan.alpha));
        let alpha = T::from(plan.alpha) - (h_ratio * sg + plan.c_z) / plan.df_dalpha;
        let (c_x, c_z, dc_x, dc_z, dc_yb) = self.aero.table.longitudinal_derivatives_generic(alpha);
        // (24a): x_b = Exp(α y_b) v_a/‖v_a‖ (v_a ⊥ y_b).
        let (sa, ca) = sin_cos(alpha);
        let e_va = va_perp / norm(va_perp);
        let x_b = e_va * ca + y_b.cross(&e_va) * sa;
        let z_b = x_b.cross(y_b);
        let rot = Matrix3::from_columns(&[x_b, *y_b, z_b]);
        // (6), (20a).
        let qs = v2 * (0.5 * rho_s);
        let f_a = Vector3::new(qs * c_x, zero, qs * c_z);
        let (_, cga) = sin_cos(gamma - alpha);
        let a_t = s_norm * cga - f_a.x / m;
        // (26): ∂f_a/∂v_a^B = ρS/2 (2 c v_aᴮᵀ + ∂c/∂α v_aᴮᵀ[e2] + V ∂c/∂β e2ᵀ).
        let vb = rot.transpose() * va;
        let half = T::from(rho_s * 0.5);
        let inv_m = T::from(1.0 / m);
        let c = Vector3::new(c_x, zero, c_z);
        let dca = Vector3::new(dc_x, zero, dc_z);
        let vbe2 = Vector3::new(-vb.z, zero, vb.x);
        let mut dfa = (c * vb.transpose() * T::from(2.0) + dca * vbe2.transpose()) * half;
        dfa[(1, 1)] += speed * dc_yb * half;
        // (30b), (30d) / (41b), (41d).
        let sf = Vector3::new(a_t, zero, zero) + f_a * inv_m;
        let psi = -sf.cross_matrix() + dfa * vb.cross_matrix() * inv_m;
        let n22 = rot * psi;
        let h2 = j - rot * (dfa * (rot.transpose() * a)) * inv_m;
        (rot, a_t, f_a, n22, h2, alpha)
    }
}
