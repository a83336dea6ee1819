//! Algorithm 1's decisions in f64 (lines 5 and 12, the sign (16), γ (21), the root of (22),
//! and the blend weight between the branches), held fixed while the core is differentiated.

use std::f64::consts::PI;

use nalgebra::Vector3;

use super::blend::{blended_direction, regular_weight};
use super::{Branch, FlatOutput, Flatness, FlatnessError, Memory, Plan};

/// Below `AERO_CUTOFF · v_min` of airspeed in the plane ⊥ `y_b` the low-airspeed branch
/// neglects f_a as (35) does; above it (and up to `v_min`) it keeps f_a in the (41) form.
/// At the cutoff `‖f_a‖/m ≤ ρ S c_max (v_min/50)² / (2m)`, 5e-6 m/s² for Hong Hu, so the
/// step there is a tilt of ≤ 1e-6 rad.
pub const AERO_CUTOFF: f64 = 1.0 / 50.0;

fn check_vec(name: &'static str, v: &Vector3<f64>) -> Result<(), FlatnessError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(FlatnessError::NonFinite {
            name,
            value: format!("[{}, {}, {}]", v.x, v.y, v.z),
        })
    }
}

fn check_inputs(
    flat: &FlatOutput,
    wind: &Vector3<f64>,
    memory: &Memory,
) -> Result<(), FlatnessError> {
    check_vec("position", &flat.position)?;
    check_vec("velocity", &flat.velocity)?;
    check_vec("acceleration", &flat.acceleration)?;
    check_vec("jerk", &flat.jerk)?;
    check_vec("snap", &flat.snap)?;
    check_vec("wind", wind)?;
    check_vec("memory.y_b_prev", &memory.y_b_prev)?;
    check_vec("memory.z_b_fix", &memory.z_b_fix)?;
    if !memory.alpha_prev.is_finite() {
        return Err(FlatnessError::NonFinite {
            name: "memory.alpha_prev",
            value: memory.alpha_prev.to_string(),
        });
    }
    Ok(())
}

/// `y_b = u × s / ‖u × s‖`, or an error naming the branch when `u ∥ s`.
fn held_axis(
    u: &Vector3<f64>,
    s: &Vector3<f64>,
    z_fix: &Vector3<f64>,
    branch: Branch,
) -> Result<Vector3<f64>, FlatnessError> {
    let n = u.cross(s);
    let k = n.norm();
    if k <= 1e-9 * s.norm() * u.norm() || k == 0.0 {
        Err(FlatnessError::ZFixParallel {
            z_b_fix: [z_fix.x, z_fix.y, z_fix.z],
            branch,
        })
    } else {
        Ok(n / k)
    }
}

/// γ (21) measured about `y_b` from the part of `v_a` ⊥ `y_b`, and that part.
fn gamma_about(y_b: &Vector3<f64>, va: &Vector3<f64>, s: &Vector3<f64>) -> (f64, Vector3<f64>) {
    let va_perp = va - y_b * y_b.dot(va);
    (va_perp.cross(s).dot(y_b).atan2(va_perp.dot(s)), va_perp)
}

impl Flatness {
    /// Algorithm 1's decisions in f64: branch (lines 5, 12, and the blend band of
    /// [`super::blend`]), r (16), γ (21) and the root of (22). Reads `memory` (does not
    /// update it).
    pub fn plan(
        &self,
        flat: &FlatOutput,
        wind: &Vector3<f64>,
        memory: &Memory,
    ) -> Result<Plan, FlatnessError> {
        check_inputs(flat, wind, memory)?;
        let p = &self.params;
        let va = flat.velocity - wind;
        let s = flat.acceleration - p.gravity;
        let s_norm = s.norm();
        if s_norm < p.min_specific_force {
            return Err(FlatnessError::FreeFall {
                specific_force: s_norm,
                min: p.min_specific_force,
            });
        }
        let z_fix = memory.z_b_fix;
        let v = va.norm();
        let mut plan = Plan {
            branch: Branch::LowAirspeed,
            r: 1.0,
            alpha: memory.alpha_prev,
            c_z: 0.0,
            df_dalpha: 0.0,
            z_b_fix: z_fix,
            h: 0.0,
            gamma: 0.0,
            sigma: 0.0,
            neglect_aero: false,
        };
        let mut alpha_guess = memory.alpha_prev;
        if v < p.v_min {
            // (36) with f_a kept ((41) form) down to the cutoff, (35) below it.
            let y_b = held_axis(&z_fix, &s, &z_fix, Branch::LowAirspeed)?;
            let (gamma, va_perp) = gamma_about(&y_b, &va, &s);
            if va_perp.norm() < AERO_CUTOFF * p.v_min {
                plan.neglect_aero = true;
                return Ok(plan);
            }
            plan.gamma = gamma;
            // At low airspeed h of (23) is large and the root is within asin(c_max/h) of γ.
            alpha_guess = gamma;
        } else {
            let n = va.cross(&s);
            let theta = n.norm().atan2(s.dot(&va));
            plan.r = if n.dot(&memory.y_b_prev) >= 0.0 {
                1.0
            } else {
                -1.0
            };
            let weight = regular_weight(p, &va, &flat.acceleration, &s, &flat.jerk).0;
            if theta < p.gamma_min || theta > PI - p.gamma_min {
                plan.branch = Branch::GammaSingular;
                let y_b = held_axis(&z_fix, &s, &z_fix, plan.branch)?;
                plan.gamma = gamma_about(&y_b, &va, &s).0;
            } else if weight >= 1.0 {
                plan.branch = Branch::Regular;
                plan.sigma = 1.0;
                plan.gamma = plan.r * theta;
            } else {
                plan.branch = Branch::Blend;
                plan.sigma = weight;
                let zero = Vector3::zeros();
                let (u, _) = blended_direction(&z_fix, plan.r, &va, &zero, (weight, 0.0));
                let y_b = held_axis(&u, &s, &z_fix, plan.branch)?;
                plan.gamma = gamma_about(&y_b, &va, &s).0;
            }
        }
        self.root(plan, s_norm, v, alpha_guess)
    }

    /// The root α of (22) for the plan's γ, with c_z and ∂F/∂α (86) there.
    fn root(&self, mut plan: Plan, s_norm: f64, v: f64, guess: f64) -> Result<Plan, FlatnessError> {
        let p = &self.params;
        let a = &self.aero.params;
        let (h, gamma) = (
            2.0 * p.mass * s_norm / (a.air_density * v * v * a.wing_area),
            plan.gamma,
        );
        let alpha = self
            .solve_alpha(h, gamma, guess)
            .ok_or(FlatnessError::NoRoot { h, gamma })?;
        let l = self.aero.table.longitudinal(alpha);
        let df_dalpha = -h * (gamma - alpha).cos() + l.dc_z;
        if df_dalpha.abs() <= 1e-9 * (h + l.dc_z.abs()) {
            return Err(FlatnessError::SingularN {
                branch: plan.branch,
                det_n: 0.0,
                df_dalpha,
            });
        }
        plan.alpha = alpha;
        plan.c_z = l.c_z;
        plan.df_dalpha = df_dalpha;
        plan.h = h;
        Ok(plan)
    }
}
