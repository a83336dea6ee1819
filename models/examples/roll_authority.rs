//! Roll torque about `x_b` available at the level-flight trim thrust, for the ideal
//! (first-order lag, `Q/T = k_m/k_f`) and the physical (MN5006 KV450 + APC 13×10E in axial
//! flow) propulsion models of Hong Hu, and the thrust error of the linear throttle map
//! `thr = k_T a_T` (Lu et al. §8.1) with the physical model.
//!
//! For each airspeed: the trim of `vtol_models::trim` (hover at 0 m/s, level flight
//! otherwise), the axial airspeed `V cos α`, each model's per-rotor speed and throttle at the
//! trim thrust, and the largest |τ_x| the rotors give in steady state while the total thrust
//! stays at the trim value and every throttle within [0, 1] (the two counter-rotating pairs at
//! different throttles; pitch and yaw torques stay zero by symmetry).
//!
//! `cargo run --release -p vtol-models --example roll_authority`

use nalgebra::Vector3;
use vtol_models::honghu;
use vtol_models::propulsion::{self, PropulsionModel, PropulsionParams, rotor_speed_for_thrust};
use vtol_models::tailsitter_aero::TailsitterAero;
use vtol_models::trim;

const RPM: f64 = 60.0 / std::f64::consts::TAU;

/// Steady thrust and torque of one rotor at throttle `u`.
fn steady(m: &PropulsionModel, u: f64, v: f64) -> (f64, f64) {
    m.rotor_loads(m.steady_state_speed(u, v), v)
}

/// The throttle at which one rotor gives `thrust` in steady state (None outside [0, 1]).
fn throttle_for(m: &PropulsionModel, thrust: f64, v: f64) -> Option<f64> {
    if thrust < steady(m, 0.0, v).0 || thrust > steady(m, 1.0, v).0 {
        return None;
    }
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if steady(m, mid, v).0 < thrust {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// Largest steady |τ_x| with the pairs (0, 1) and (2, 3) at two throttles whose thrusts sum to
/// `total`: a scan of the first pair's throttle.
fn max_roll(m: &PropulsionModel, total: f64, v: f64) -> f64 {
    let mut best = 0.0_f64;
    for k in 0..=2000 {
        let ua = k as f64 / 2000.0;
        let (ta, qa) = steady(m, ua, v);
        if let Some(ub) = throttle_for(m, total / 2.0 - ta, v) {
            let (_, qb) = steady(m, ub, v);
            best = best.max((2.0 * (qb - qa)).abs());
        }
    }
    best
}

fn main() {
    let aero = TailsitterAero::honghu();
    let g = Vector3::new(0.0, 0.0, honghu::GRAVITY);
    let ideal_params = PropulsionParams::honghu();
    let ideal = PropulsionModel::honghu_ideal(ideal_params.time_constant);
    let physical = PropulsionModel::honghu();
    println!(
        "| V [m/s] | α [deg] | trim T [N] | V_ax [m/s] | ideal: rpm, thr, max|τx| [N·m] | physical: rpm, thr, J, max|τx| [N·m] |"
    );
    println!("|---:|---:|---:|---:|---|---|");
    for v in [0.0, 5.0, 10.0, 15.0, 18.0, 20.0] {
        let t = if v == 0.0 {
            trim::hover(honghu::MASS, &g, 0.0)
        } else {
            trim::level_flight(&aero, honghu::MASS, &g, v, 0.0).expect("level trim")
        };
        let v_ax = v * t.angle_of_attack.cos();
        let per_rotor = t.thrust / 4.0;
        let w_old = rotor_speed_for_thrust(&ideal, per_rotor, v_ax);
        let u_old = per_rotor / propulsion::max_rotor_thrust(&ideal_params);
        let tau_old = propulsion::torque_authority(&ideal_params, t.thrust).x;
        let w_new = rotor_speed_for_thrust(&physical, per_rotor, v_ax);
        let u_new = throttle_for(&physical, per_rotor, v_ax).unwrap_or(f64::NAN);
        let j = propulsion::propeller::advance_ratio(&physical.propeller, w_new, v_ax);
        let tau_new = max_roll(&physical, t.thrust, v_ax);
        println!(
            "| {v:.0} | {:.1} | {:.2} | {v_ax:.2} | {:.0}, {u_old:.3}, {tau_old:.3} | {:.0}, {u_new:.3}, {j:.3}, {tau_new:.3} |",
            t.angle_of_attack.to_degrees(),
            t.thrust,
            w_old * RPM,
            w_new * RPM,
        );
    }

    // thr = k_T a_T at 18 m/s: the throttle the rate loop commands for the trim a_T, and the
    // a_T the physical model then produces in steady level flight.
    let t = trim::level_flight(&aero, honghu::MASS, &g, 18.0, 0.0).expect("level trim");
    let v_ax = 18.0 * t.angle_of_attack.cos();
    let a_cmd = t.thrust / honghu::MASS;
    let thr = honghu::HOVER_THROTTLE / honghu::GRAVITY * a_cmd;
    let produced = 4.0 * steady(&physical, thr, v_ax).0 / honghu::MASS;
    println!();
    println!(
        "18 m/s level flight: commanded a_T = {a_cmd:.3} m/s² -> thr = k_T a_T = {thr:.4}; \
         produced a_T = {produced:.3} m/s² ({:+.1} %); the trim needs thr = {:.4}",
        100.0 * (produced / a_cmd - 1.0),
        throttle_for(&physical, t.thrust / 4.0, v_ax).unwrap_or(f64::NAN)
    );
}
