//! The TECS baseline (`tailsitter::tecs`, `tailsitter::l1`): the energy-rate split against a
//! hand computation, the signs PX4 documents for altitude and airspeed steps, L1 bringing a
//! point mass onto the circle, the trim defaults against the model, bad parameters by name.

use nalgebra::{UnitQuaternion, Vector3};
use vtol_controllers::tailsitter::attitude::pitch_of;
use vtol_controllers::tailsitter::l1::{self, L1Params, Loiter};
use vtol_controllers::tailsitter::tecs::{
    EnergyInput, EnergyRates, NavState, Tecs, TecsConfig, TecsController, TecsParams,
};
use vtol_models::honghu;
use vtol_models::tailsitter_aero::TailsitterAero;
use vtol_models::trim;

const DT: f64 = 0.01;

fn level(altitude: f64, airspeed: f64) -> EnergyInput {
    EnergyInput {
        altitude,
        height_rate: 0.0,
        airspeed,
        bank: 0.0,
    }
}

#[test]
fn energy_rates_split_as_computed_by_hand() {
    // ḣ = 2 m/s, V = 18 m/s, V̇ = 0.5 m/s²: SPE' = 19.62, SKE' = 9.
    let r = EnergyRates::new(9.81, 2.0, 18.0, 0.5);
    assert!((r.potential - 19.62).abs() < 1e-12);
    assert!((r.kinetic - 9.0).abs() < 1e-12);
    assert!((r.total() - 28.62).abs() < 1e-12);
    // Speed weight 1: both weights 1, SEB' = 10.62; 0.5: (1, 0.5); 2: (0, 1).
    assert!((r.balance((1.0, 1.0)) - 10.62).abs() < 1e-12);
    let w = |s| {
        TecsParams {
            speed_weight: s,
            ..TecsParams::default()
        }
        .weights()
    };
    assert_eq!(w(1.0), (1.0, 1.0));
    assert_eq!(w(0.5), (1.0, 0.5));
    assert_eq!(w(2.0), (0.0, 1.0));
    assert!((r.balance(w(0.5)) - (19.62 - 4.5)).abs() < 1e-12);
}

#[test]
fn first_sample_of_a_height_error_matches_the_hand_computation() {
    // At the set-point airspeed, 1 m below the (already reached) altitude reference: the
    // reference slews by climb_rate_max dt at most, so start it at the set-point.
    let p = TecsParams::default();
    let mut tecs = Tecs::new(p).unwrap();
    let cmd = tecs.step(DT, &level(49.0, 18.0), 49.0, 18.0);
    assert!(
        (cmd.thrust_accel - p.thrust_trim).abs() < 1e-9,
        "at trim: {cmd:?}"
    );
    let mut tecs = Tecs::new(p).unwrap();
    tecs.step(DT, &level(50.0, 18.0), 50.0, 18.0);
    let cmd = tecs.step(DT, &level(49.0, 18.0), 50.0, 18.0);
    // ḣ_sp = 1/τ; SPE'_sp = g/τ; e_T = e_B = g/τ (nothing moves yet).
    let g = p.gravity;
    let spe = g / p.time_constant;
    assert!((cmd.setpoint.potential - spe).abs() < 1e-9);
    assert!((cmd.total_rate_error - spe).abs() < 1e-9);
    assert!((cmd.balance_rate_error - spe).abs() < 1e-9);
    let i_t = p.integrator_gain_throttle * spe * DT / 18.0;
    let a = p.thrust_trim + (spe + p.throttle_damping * spe) / 18.0 + i_t;
    assert!(
        (cmd.thrust_accel - a).abs() < 1e-9,
        "{} vs {a}",
        cmd.thrust_accel
    );
    let i_b = p.integrator_gain_pitch * spe * DT / (g * 18.0);
    let theta = p.pitch_trim + (spe + p.pitch_damping * spe) / (g * 18.0) + i_b;
    assert!((cmd.pitch - theta).abs() < 1e-9);
}

/// Thrust and pitch after 1 s of a held error, and their trim values.
fn respond(altitude: f64, airspeed: f64, altitude_sp: f64, airspeed_sp: f64) -> (f64, f64) {
    let mut tecs = Tecs::new(TecsParams::default()).unwrap();
    let mut cmd = tecs.step(DT, &level(altitude, airspeed), altitude_sp, airspeed_sp);
    for _ in 0..100 {
        cmd = tecs.step(DT, &level(altitude, airspeed), altitude_sp, airspeed_sp);
    }
    (cmd.thrust_accel, cmd.pitch)
}

#[test]
fn altitude_step_raises_thrust_and_pitch() {
    let (a0, t0) = respond(50.0, 18.0, 50.0, 18.0);
    let (a, t) = respond(50.0, 18.0, 60.0, 18.0);
    assert!(
        a > a0 + 0.5 && t > t0 + 0.02,
        "thrust {a0} -> {a}, pitch {t0} -> {t}"
    );
    let (a, t) = respond(50.0, 18.0, 40.0, 18.0);
    assert!(
        a < a0 - 0.5 && t < t0 - 0.02,
        "thrust {a0} -> {a}, pitch {t0} -> {t}"
    );
}

#[test]
fn airspeed_step_raises_thrust_and_lowers_pitch() {
    let (a0, t0) = respond(50.0, 18.0, 50.0, 18.0);
    let (a, t) = respond(50.0, 18.0, 50.0, 20.0);
    assert!(
        a > a0 + 0.3 && t < t0 - 0.01,
        "thrust {a0} -> {a}, pitch {t0} -> {t}"
    );
    // Speed weight 0 (altitude only): the pitch ignores the airspeed error.
    let p = TecsParams {
        speed_weight: 0.0,
        ..TecsParams::default()
    };
    let mut tecs = Tecs::new(p).unwrap();
    let mut cmd = tecs.step(DT, &level(50.0, 18.0), 50.0, 20.0);
    for _ in 0..100 {
        cmd = tecs.step(DT, &level(50.0, 18.0), 50.0, 20.0);
    }
    assert!((cmd.pitch - p.pitch_trim).abs() < 1e-9, "{}", cmd.pitch);
}

#[test]
fn integrators_do_not_wind_up_beyond_the_limits() {
    let p = TecsParams::default();
    let mut tecs = Tecs::new(p).unwrap();
    // 100 m below for 60 s: the commands sit at their limits, the integrators stay bounded.
    let mut cmd = tecs.step(DT, &level(0.0, 18.0), 100.0, 18.0);
    for _ in 0..6000 {
        cmd = tecs.step(DT, &level(0.0, 18.0), 100.0, 18.0);
    }
    assert_eq!(cmd.thrust_accel, p.thrust_max);
    let (i_t, i_b) = tecs.integrators();
    assert!(i_t <= p.thrust_max - p.thrust_trim + 1e-9, "{i_t}");
    assert!(i_b <= p.pitch_max - p.pitch_trim + 1e-9, "{i_b}");
    // Back at the set-point the thrust leaves the limit at once.
    let back = tecs.step(DT, &level(cmd.altitude_ref, 18.0), cmd.altitude_ref, 18.0);
    assert!(back.thrust_accel < p.thrust_max, "{back:?}");
}

#[test]
fn default_trim_is_the_models_level_flight_at_18_ms() {
    let g = Vector3::new(0.0, 0.0, honghu::GRAVITY);
    let t = trim::level_flight(&TailsitterAero::honghu(), honghu::MASS, &g, 18.0, 0.0).unwrap();
    let p = TecsParams::default();
    // The thrust trim is the command of level flight, which the rate loop's map turns into
    // far less thrust at 18 m/s (propeller inflow): above the model's physical trim, with room
    // below the limit for the climbs.
    let a_t = t.thrust / honghu::MASS;
    assert!(
        p.thrust_trim > 2.0 * a_t,
        "trim a_T {a_t}, command {}",
        p.thrust_trim
    );
    assert!(p.thrust_trim < p.thrust_max - 3.0, "{}", p.thrust_trim);
    assert!(
        (t.pitch - p.pitch_trim).abs() < 2f64.to_radians(),
        "trim pitch {}",
        t.pitch
    );
}

#[test]
fn l1_brings_a_point_mass_onto_the_circle() {
    let params = L1Params::default();
    for direction in [1.0, -1.0] {
        let circle = Loiter {
            center: Vector3::new(60.0, 50.0, -50.0),
            radius: 50.0,
            direction,
        };
        // Start 30 m outside the circle's west point, along the loiter direction at 18 m/s
        // (north for clockwise, south for counter-clockwise).
        let mut p = Vector3::new(60.0, -30.0, -50.0);
        let mut v = Vector3::new(18.0 * direction, 0.0, 0.0);
        let mut worst_late = 0.0_f64;
        for k in 0..6000 {
            let c = l1::loiter(&params, &circle, &p, &v, 9.81);
            // Coordinated turn at the bank: a = g tan φ to the right of the track.
            let right = Vector3::new(-v.y, v.x, 0.0) / v.norm();
            v += right * 9.81 * c.bank.tan() * DT;
            v *= 18.0 / v.norm();
            p += v * DT;
            if k > 3000 {
                worst_late = worst_late.max(c.cross_track_error.abs());
            }
        }
        assert!(
            worst_late < 1.0,
            "direction {direction}: {worst_late} m off the circle"
        );
        // And it goes round the right way: r × v along +z (down) for clockwise.
        let r = p - circle.center;
        assert!(
            direction * (r.x * v.y - r.y * v.x) > 0.0,
            "direction {direction}"
        );
    }
}

#[test]
fn controller_outputs_the_circle_reference_and_the_trim_attitude() {
    let mut c = TecsController::new(TecsConfig::default()).unwrap();
    // On the circle's west point, level at 18 m/s heading north, at trim pitch.
    let pitch = TecsParams::default().pitch_trim;
    let state = NavState {
        position: Vector3::new(60.0, 0.0, -50.0),
        velocity: Vector3::new(18.0, 0.0, 0.0),
        attitude: UnitQuaternion::from_euler_angles(0.0, pitch, 0.0),
    };
    let out = c.step(DT, &state, 18.0 * pitch.cos());
    let d = out.diagnostics;
    assert!((d.position_ref - state.position).norm() < 1e-9);
    assert!((pitch_of(&d.attitude_ref) - pitch).abs() < 1e-3);
    // Right-hand circle: bank right, so from wings level the loop rolls right about the nose,
    // with the coordinated turn's yaw (body z) to the right.
    assert!(d.guidance.bank > 20f64.to_radians(), "{}", d.guidance.bank);
    assert!(out.angular_velocity.x > 0.0, "{:?}", out.angular_velocity);
    assert!(out.angular_velocity.z > 0.0, "{:?}", out.angular_velocity);
    assert!((out.thrust_accel - TecsParams::default().thrust_trim).abs() < 0.5);
}

#[test]
fn bad_parameters_are_refused_by_name() {
    let bad = |f: fn(&mut TecsConfig), name: &str| {
        let mut c = TecsConfig::default();
        f(&mut c);
        let e = TecsController::new(c).unwrap_err();
        assert_eq!(e.field, name, "{e}");
    };
    bad(|c| c.tecs.time_constant = 0.0, "time_constant");
    bad(|c| c.tecs.throttle_damping = -1.0, "throttle_damping");
    bad(
        |c| c.tecs.integrator_gain_pitch = f64::NAN,
        "integrator_gain_pitch",
    );
    bad(|c| c.tecs.speed_weight = 2.5, "speed_weight");
    bad(|c| c.tecs.thrust_max = 0.1, "thrust_max");
    bad(|c| c.tecs.thrust_trim = 50.0, "thrust_trim");
    bad(|c| c.tecs.pitch_max = -0.5, "pitch_max");
    bad(|c| c.l1.period = 0.0, "l1_period");
    bad(|c| c.l1.bank_max = 2.0, "bank_max");
    bad(|c| c.loiter.radius = 0.0, "radius");
    bad(|c| c.loiter.direction = 0.5, "direction");
    bad(|c| c.loiter.center.z = f64::INFINITY, "center[3]");
    bad(|c| c.airspeed_setpoint = 0.0, "airspeed_setpoint");
    bad(|c| c.attitude.gain.y = -1.0, "attitude_gain[2]");
}

/// On the circle's west point, level at 50 m, 18 m/s north, nose at the trim pitch.
fn on_circle() -> NavState {
    NavState {
        position: Vector3::new(60.0, 0.0, -50.0),
        velocity: Vector3::new(18.0, 0.0, 0.0),
        attitude: UnitQuaternion::from_euler_angles(0.0, 13f64.to_radians(), 0.0),
    }
}

/// What a co-simulation master shows a sampled unit at its start sample: the inputs' start
/// values (origin, at rest, identity attitude), not the plant's start state.
fn start_values() -> NavState {
    NavState {
        position: Vector3::zeros(),
        velocity: Vector3::zeros(),
        attitude: UnitQuaternion::identity(),
    }
}

#[test]
fn a_start_sample_from_start_values_does_not_seed_the_loops() {
    let mut c = TecsController::new(TecsConfig::default()).unwrap();
    let pristine = c.clone();
    let bogus = c.preview(DT, &start_values(), 18.0);
    assert_eq!(c, pristine, "preview touched the memory");
    // The same commands as a step would give.
    assert_eq!(
        bogus.thrust_accel,
        pristine
            .clone()
            .step(DT, &start_values(), 18.0)
            .thrust_accel
    );
    let out = c.step(DT, &on_circle(), 18.0);
    let e = out.diagnostics.energy;
    assert!(
        (e.altitude_ref - 50.0).abs() < 1e-9,
        "h_ref {}",
        e.altitude_ref
    );
    assert!(
        (e.pitch - 13f64.to_radians()).abs() < 5f64.to_radians(),
        "pitch {} deg",
        e.pitch.to_degrees()
    );
    // Seeding from the start values instead: the reference starts 50 m low and the pitch
    // loop dives (what the first flight did).
    let mut seeded = TecsController::new(TecsConfig::default()).unwrap();
    seeded.step(DT, &start_values(), 18.0);
    let e = seeded.step(DT, &on_circle(), 18.0).diagnostics.energy;
    assert!(e.altitude_ref < 1.0, "h_ref {}", e.altitude_ref);
    assert!(e.pitch < 0.0, "pitch {}", e.pitch);
}

#[test]
fn on_the_circle_the_bank_turns_towards_the_centre() {
    // Clockwise from the west point heading north: the centre is to the right, so the bank is
    // positive (right wing down) and about the coordinated-turn bank atan(V²/(g r)) = 33.4°;
    // counter-clockwise from the east point heading north, left (negative).
    let mut c = TecsController::new(TecsConfig::default()).unwrap();
    let out = c.step(DT, &on_circle(), 18.0);
    let bank = out.diagnostics.guidance.bank.to_degrees();
    assert!((bank - 33.4).abs() < 1.0, "bank {bank}");
    // The set-point's right wing points down: y_b has a positive world z (NED).
    let wing = out.diagnostics.attitude_ref * Vector3::y();
    assert!(wing.z > 0.5, "wing {wing:?}");
    // At the set-point attitude the body rates are the coordinated-turn feed-forward, in body
    // axes: a right turn about world down at g tan φ / V.
    let mut banked = on_circle();
    banked.attitude = out.diagnostics.attitude_ref;
    let out = c.step(DT, &banked, 18.0);
    let world = out.diagnostics.attitude_ref * out.angular_velocity;
    let want = 9.81 * out.diagnostics.guidance.bank.tan() / 18.5;
    assert!(
        (world.z - want).abs() < 0.05,
        "world rate {world:?}, want {want}"
    );
    assert!(world.x.hypot(world.y) < 0.05, "world rate {world:?}");
    let mut config = TecsConfig::default();
    config.loiter.direction = -1.0;
    let mut ccw = TecsController::new(config).unwrap();
    let mut state = on_circle();
    state.position.y = 100.0;
    let bank = ccw
        .step(DT, &state, 18.0)
        .diagnostics
        .guidance
        .bank
        .to_degrees();
    assert!((bank + 33.4).abs() < 1.0, "bank {bank}");
}

#[test]
fn in_a_crosswind_the_heading_set_point_is_the_nose_not_the_ground_track() {
    // Crabbed 9.6° left of a northward ground track (3 m/s from the west at 18 m/s): the
    // set-point keeps the nose's heading, so the attitude loop does not yaw it into sideslip.
    let mut c = TecsController::new(TecsConfig::default()).unwrap();
    let crab = -(3.0f64 / 18.0).asin();
    let mut state = on_circle();
    state.attitude = UnitQuaternion::from_euler_angles(0.0, 13f64.to_radians(), crab);
    let out = c.step(DT, &state, 18.0);
    assert!(
        (out.diagnostics.heading - crab).abs() < 1e-9,
        "heading {}",
        out.diagnostics.heading
    );
}
