//! Closed-loop flights of the annular-wing cascade (`vtol_controllers::annular::cascade`)
//! against the plant of `vtol_models::annular`: the §5 manoeuvres of Gill & D'Andrea (2020)
//! (60 m straight line to 10 m/s, circle of radius 10 m at 10 m/s), ideal and in the §5
//! conditions (2 m/s wind, gusts to 5 m/s, wing noise on), and the Fig. 14 comparison of the
//! hover allocation Ω_H with Algorithm 1. Plant by RK4 at 1 ms, controller at 500 Hz.
//!
//! The figures measured are printed (`cargo test -- --nocapture`).

use nalgebra::Vector3;
use vtol_controllers::annular::cascade::{
    AllocationMode, Cascade, Disturbances, FlightStats, Sample, simulate,
};
use vtol_controllers::annular::trajectory::{HarmonicJerkTrajectory, MotionLimits, Waypoint};
use vtol_controllers::annular::wind_sweep::{Manoeuvre, Path};
use vtol_models::annular::params::AnnularParams;

const DT: f64 = 1e-3;

fn start() -> Vector3<f64> {
    Manoeuvre::start()
}

/// 60 m north and back, harmonic jerk (70) to 10 m/s, 3 s dwell at each end; 31 s.
fn straight_line() -> (Path, f64) {
    Manoeuvre::Line.path().unwrap()
}

/// One forward pass of the line (Fig. 14's manoeuvre).
fn forward_pass() -> (HarmonicJerkTrajectory, f64) {
    let p0 = start();
    let t = HarmonicJerkTrajectory::new(
        1.0,
        p0,
        &[Waypoint {
            position: p0 + Vector3::new(60.0, 0.0, 0.0),
            dwell: 0.0,
        }],
        &MotionLimits::straight_line(),
    )
    .unwrap();
    let d = t.end_time() + 3.0;
    (t, d)
}

/// Two laps of radius 10 m at 10 m/s (harmonic-jerk speed ramp along the arc).
fn circle() -> (Path, f64) {
    Manoeuvre::Circle.path().unwrap()
}

/// §5: 2 m/s mean wind along the line (a headwind outbound, a tailwind back: the two passes
/// differ, as Fig. 19 notes), 2 s 1-cosine gusts raising it to 5 m/s at `gusts` (s), wing
/// noise on.
fn section5_wind(gusts: &[f64]) -> Disturbances {
    Disturbances::section5(Vector3::new(-1.0, 0.0, 0.0), gusts, 7)
}

/// Gust onsets: at top speed on each pass of the line; on the circle, one while accelerating
/// into the first lap and one at cruise in the second (cruise at 10 m/s is t ≈ 7–13.6 s).
/// Every direction and onset is flown by `tests/annular_wind_sweep.rs`.
const LINE_GUSTS: [f64; 2] = [6.0, 21.0];
const CIRCLE_GUSTS: [f64; 2] = [5.0, 11.0];

fn fly<F: Fn(f64) -> vtol_controllers::annular::trajectory::SetPoint>(
    mode: AllocationMode,
    traj: F,
    dist: &Disturbances,
    duration: f64,
) -> Vec<Sample> {
    let p = AnnularParams::white();
    let mut c = Cascade::for_vehicle(p.clone(), mode).unwrap();
    simulate(&p, &mut c, traj, dist, duration, DT).unwrap()
}

fn report(name: &str, s: &FlightStats) {
    eprintln!(
        "{name}: rms {:.4} m, max {:.4} m, tilt {:.1}–{:.1}°, speed max {:.2} (ref {:.2}) m/s, \
         iterations max {} mean {:.2}, residual max {:.1e} (feasible steps), saturated steps {}, \
         out of reach {}",
        s.position_rms,
        s.position_max,
        s.tilt_min.to_degrees(),
        s.tilt_max.to_degrees(),
        s.speed_max,
        s.speed_ref_max,
        s.max_iterations,
        s.mean_iterations,
        s.max_residual,
        s.saturated_steps,
        s.out_of_reach_steps
    );
}

#[test]
fn annular_straight_line_ideal_tracks_within_3cm() {
    let (t, d) = straight_line();
    let s = FlightStats::of(&fly(
        AllocationMode::Algorithm1,
        |x| t.evaluate(x),
        &Disturbances::ideal(),
        d,
    ));
    report("straight line, ideal", &s);
    assert!(s.speed_ref_max > 9.99 && s.speed_max > 9.9, "{s:?}");
    assert!(s.position_rms <= 0.03, "{s:?}");
    assert!(
        s.tilt_min < 1e-3 && s.tilt_max > 70f64.to_radians(),
        "{s:?}"
    );
}

#[test]
fn annular_circle_ideal_tracks_within_3cm() {
    let (c, d) = circle();
    let s = FlightStats::of(&fly(
        AllocationMode::Algorithm1,
        |x| c.evaluate(x),
        &Disturbances::ideal(),
        d,
    ));
    report("circle, ideal", &s);
    assert!(s.speed_ref_max > 9.99 && s.speed_max > 9.9, "{s:?}");
    assert!(s.position_rms <= 0.03, "{s:?}");
}

#[test]
fn annular_straight_line_in_section5_wind() {
    let (t, d) = straight_line();
    let s = FlightStats::of(&fly(
        AllocationMode::Algorithm1,
        |x| t.evaluate(x),
        &section5_wind(&LINE_GUSTS),
        d,
    ));
    report("straight line, §5 wind + gusts + noise", &s);
    assert!(s.position_rms <= 0.3, "{s:?}");
    assert!(s.position_max <= 1.0, "{s:?}");
    // Fig. 19: 0–80°.
    assert!(s.tilt_min < 10f64.to_radians(), "{s:?}");
    assert!(s.tilt_max > 70f64.to_radians(), "{s:?}");
}

#[test]
fn annular_circle_in_section5_wind() {
    let (c, d) = circle();
    let s = FlightStats::of(&fly(
        AllocationMode::Algorithm1,
        |x| c.evaluate(x),
        &section5_wind(&CIRCLE_GUSTS),
        d,
    ));
    report("circle, §5 wind + gusts + noise", &s);
    assert!(s.position_rms <= 0.3, "{s:?}");
    assert!(s.position_max <= 1.0, "{s:?}");
}

#[test]
fn annular_fig14_hover_allocation_falls_short() {
    let (t, d) = forward_pass();
    let ideal = Disturbances::ideal();
    let hover = FlightStats::of(&fly(AllocationMode::Hover, |x| t.evaluate(x), &ideal, d));
    let alg1 = FlightStats::of(&fly(
        AllocationMode::Algorithm1,
        |x| t.evaluate(x),
        &ideal,
        d,
    ));
    report("Fig. 14 hover Ω_H", &hover);
    report("Fig. 14 Algorithm 1", &alg1);
    // Same gains. With Ω_H the rotors turn too slowly in the axial flow; the PID makes up
    // part of it, but the vehicle never reaches 10 m/s and lags the reference by decimetres
    // (the paper: "fails to even hit the target reference speed of 10 m/s").
    assert!(hover.speed_max < 9.95, "{hover:?}");
    assert!(
        hover.position_max > 10.0 * alg1.position_max,
        "{hover:?} vs {alg1:?}"
    );
    assert!(
        alg1.speed_max > 9.97 && alg1.position_rms <= 0.03,
        "{alg1:?}"
    );
}

#[test]
fn annular_warm_started_algorithm1_iterations_per_step() {
    let (t, d) = straight_line();
    let (c, dc) = circle();
    let (mut worst_calm, mut worst_wind) = (0, 0);
    let (mut saturated, mut torque_limited) = (0, 0);
    let (mut within3, mut feasible) = (0usize, 0usize);
    for (name, calm, s) in [
        (
            "line ideal",
            true,
            fly(
                AllocationMode::Algorithm1,
                |x| t.evaluate(x),
                &Disturbances::ideal(),
                d,
            ),
        ),
        (
            "circle ideal",
            true,
            fly(
                AllocationMode::Algorithm1,
                |x| c.evaluate(x),
                &Disturbances::ideal(),
                dc,
            ),
        ),
        (
            "line wind",
            false,
            fly(
                AllocationMode::Algorithm1,
                |x| t.evaluate(x),
                &section5_wind(&LINE_GUSTS),
                d,
            ),
        ),
        (
            "circle wind",
            false,
            fly(
                AllocationMode::Algorithm1,
                |x| c.evaluate(x),
                &section5_wind(&CIRCLE_GUSTS),
                dc,
            ),
        ),
    ] {
        // The first step starts from the hover solution (no warm start yet).
        let st = FlightStats::of(&s[1..]);
        report(name, &st);
        eprintln!(
            "  steps whose warm start took a second Newton step: {}",
            st.two_predictor_steps
        );
        let mut hist = [0usize; 51];
        for x in &s[1..] {
            if !x.inner_saturated {
                hist[x.inner_iterations] += 1;
            }
        }
        eprintln!(
            "  iterations histogram (feasible steps): {:?}",
            &hist[..=st.max_iterations]
        );
        assert!(st.max_residual <= 1e-6, "{name}: {st:?}");
        if calm {
            worst_calm = worst_calm.max(st.max_iterations);
            within3 += hist[..=3].iter().sum::<usize>();
            feasible += hist.iter().sum::<usize>();
        } else {
            worst_wind = worst_wind.max(st.max_iterations);
        }
        saturated += st.saturated_steps;
        torque_limited += s.iter().filter(|x| x.torque_scale < 1.0).count();
    }
    eprintln!(
        "warm-started Algorithm 1: at most {worst_calm} iterations per 2 ms step to 1e-6 in calm \
         air ({within3} of {feasible} steps within 3), {worst_wind} in the §5 wind; \
         {saturated} saturated steps, {torque_limited} with the torque scaled back"
    );
    // The target holds: warm-started (the Newton predictor of InnerAllocation) every step of
    // the calm flights needs at most 3 applications of f (measured: at most 2). In the gusts
    // a few steps ask for more torque than the rotors give at that thrust; Algorithm 1 scales
    // it back along its direction (InnerAllocation::step), so no radicand is clamped, and
    // those steps take up to 5 applications of f over every round of the scaling (measured:
    // 9 of 26 800 wind steps above 3).
    assert!(
        worst_calm <= 3,
        "{worst_calm} iterations in a calm-air step"
    );
    assert_eq!(within3, feasible);
    assert!(worst_wind <= 8, "{worst_wind} iterations in a wind step");
    assert_eq!(saturated, 0, "saturated steps");
}
