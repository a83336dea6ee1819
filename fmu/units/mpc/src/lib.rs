//! `mpc`: stage two of Lu et al. (§7), the on-manifold MPC (`vtol_controllers::mpc`). At each
//! sample (100 Hz) it linearizes the error dynamics (59)–(60) along the `flatness` preview,
//! solves the QP (61) — the Riccati optimum when no bound binds, clarabel when one does — and
//! holds the command (62) `u = u_d,0 − δu_0*` until the next sample.
//!
//! The preview inputs carry the same names and value references as the `flatness` outputs,
//! row j = k + 1 holding the reference at `t + k·period`. A preview that is not yet there
//! (all zero, as a master that starts every connector at 0.0 sends first, ARCHITECTURE.md §4.8) or
//! not finite is not an error: the unit holds its last command (hover at the start) and
//! reports `solver_status` 7 (with a warning, once, after the start time). A failed solve falls back to `u_d,0` clamped to the bounds
//! with a warning; the command is never NaN.

use fmu_export::{
    DefaultExperiment, Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, export_fmi2,
    integer, real,
};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_controllers::mpc::{
    MAX_HORIZON, Mpc, MpcParams, NU, NX, PreviewPoint, QpPath, SolverStatus, State,
};
use vtol_models::limits;

const POSITION: Vr = 0;
const VELOCITY: Vr = 3;
const ATTITUDE: Vr = 6;
const WIND_ESTIMATE: Vr = 10;
const THRUST_ACCEL_CMD: Vr = 20;
const ANGULAR_VELOCITY_CMD: Vr = 21;
const SOLVE_TIME: Vr = 24;
const SOLVER_STATUS: Vr = 25;
const ITERATIONS: Vr = 26;
const QP_PATH: Vr = 27;
/// Preview rows, as the `flatness` unit writes them (same value references).
const ROWS: usize = MAX_HORIZON + 1;
const PREVIEW_POSITION: Vr = 100;
const PREVIEW_VELOCITY: Vr = 140;
const PREVIEW_ATTITUDE: Vr = 180;
const PREVIEW_THRUST_ACCEL: Vr = 240;
const PREVIEW_ANGULAR_VELOCITY: Vr = 260;
const HORIZON: Vr = 400;
const PERIOD: Vr = 401;
const MAX_ITER: Vr = 402;
const Q_DIAG: Vr = 410;
const R_DIAG: Vr = 420;
const P_DIAG: Vr = 425;
const THRUST_ACCEL_MIN: Vr = 435;
const THRUST_ACCEL_MAX: Vr = 436;
const ANGULAR_VELOCITY_MAX: Vr = 437;
const RIGID_BODY: Vr = 450;
const AERO: Vr = 480;

const XYZ: &[&str] = &["x", "y", "z"];
const NED: &[&str] = &["north", "east", "down"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];
const ERROR_STATE: &[&str] = &[
    "position north",
    "position east",
    "position down",
    "velocity north",
    "velocity east",
    "velocity down",
    "attitude x",
    "attitude y",
    "attitude z",
];
const INPUT: &[&str] = &["thrust_accel", "rate x", "rate y", "rate z"];

#[derive(Clone, Serialize, Deserialize)]
pub struct MpcUnit {
    mpc: Mpc,
    clock: SampleClock,
    /// Scratch space, refilled from the inputs at every sample.
    #[serde(skip)]
    preview: Vec<PreviewPoint>,
    start_time: f64,
    /// The start sample found no preview (the master had not propagated it yet): sample again
    /// at each evaluation until the time moves on.
    start_retry: bool,
    warned_attitude: bool,
    warned_preview: bool,
    warned_solve: bool,
}

fn inputs() -> Vec<Vr> {
    let mut v: Vec<Vr> = (POSITION..WIND_ESTIMATE + 3).collect();
    for (base, width) in [
        (PREVIEW_POSITION, 3),
        (PREVIEW_VELOCITY, 3),
        (PREVIEW_ATTITUDE, 4),
        (PREVIEW_THRUST_ACCEL, 1),
        (PREVIEW_ANGULAR_VELOCITY, 3),
    ] {
        v.extend(base..base + (width * ROWS) as Vr);
    }
    v
}

impl Unit for MpcUnit {
    fn model_info() -> ModelInfo {
        let p = MpcParams::honghu();
        let deps = inputs();
        let info = ModelInfo::new(
            "mpc",
            "On-manifold MPC of the tail-sitter (Lu et al. 2023, sec. 7, eq. (54)-(62)): thrust acceleration and body-rate commands from the state and the flatness preview, 100 Hz",
        )
        .var(real("position", POSITION, "m").input().starts(&[0.0, 0.0, -50.0]).range(&limits::POSITION).components(NED).describe("Measured position p, world NED"))
        .var(real("velocity", VELOCITY, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Measured velocity v, world NED"))
        .var(real("attitude", ATTITUDE, "1").input().starts(&[std::f64::consts::FRAC_1_SQRT_2, 0.0, std::f64::consts::FRAC_1_SQRT_2, 0.0]).range(&limits::QUATERNION).components(WXYZ).describe("Measured attitude R as a quaternion (w, x, y, z), body to world"))
        .var(real("wind_estimate", WIND_ESTIMATE, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Surrogate wind w_bar of the preview (the same value as flatness.wind_estimate)"))
        .var(real("preview_position", PREVIEW_POSITION, "m").input().matrix(ROWS, 3).range(&limits::POSITION).components(NED).describe("Preview from flatness: row j is p_d at t + (j-1) period"))
        .var(real("preview_velocity", PREVIEW_VELOCITY, "m/s").input().matrix(ROWS, 3).range(&limits::VELOCITY).components(NED).describe("Preview from flatness: row j is v_d at t + (j-1) period"))
        .var(real("preview_attitude", PREVIEW_ATTITUDE, "1").input().matrix(ROWS, 4).range(&limits::QUATERNION).components(WXYZ).describe("Preview from flatness: row j is R_d as a quaternion at t + (j-1) period"))
        .var(real("preview_thrust_accel", PREVIEW_THRUST_ACCEL, "m/s2").input().vector(ROWS).range(&limits::ACCELERATION).describe("Preview from flatness: entry j is a_T,d at t + (j-1) period"))
        .var(real("preview_angular_velocity", PREVIEW_ANGULAR_VELOCITY, "rad/s").input().matrix(ROWS, 3).range(&limits::ANGULAR_VELOCITY).components(XYZ).describe("Preview from flatness: row j is omega_d at t + (j-1) period"))
        .var(real("thrust_accel_cmd", THRUST_ACCEL_CMD, "m/s2").discrete_output().start(vtol_models::honghu::GRAVITY).depends_on(deps.clone()).describe("Commanded thrust acceleration a_T, eq. (62)"))
        .var(real("angular_velocity_cmd", ANGULAR_VELOCITY_CMD, "rad/s").discrete_output().vector(3).components(XYZ).depends_on(deps.clone()).describe("Commanded body rates omega, eq. (62)"))
        .var(real("solve_time", SOLVE_TIME, "s").discrete_output().depends_on(deps.clone()).describe("Wall time of the last step (linearize, build, solve, command): a measurement, which varies with the machine and its load; no other output depends on it (the unit sets no wall-clock limit, clarabel stops on max_iter only)"))
        .var(integer("solver_status", SOLVER_STATUS, 0).discrete_output().depends_on(deps.clone()).describe("0 solved, 1 almost solved (both used); fallbacks: 2 iteration limit, 3 time limit (not with this unit, which sets none), 4 solver failed, 5 non-finite solution, 6 non-finite state, 7 preview missing or invalid"))
        .var(integer("iterations", ITERATIONS, 0).discrete_output().depends_on(deps.clone()).describe("clarabel interior-point iterations of the last step (0 on the Riccati path)"))
        .var(integer("qp_path", QP_PATH, 0).discrete_output().depends_on(deps).describe("0 Riccati (no bound active: the exact QP optimum), 1 clarabel (a bound active), 2 no QP (fallback)"))
        .var(integer("horizon", HORIZON, p.horizon as i32).min(1.0).max(MAX_HORIZON as f64).describe("Horizon N (paper: 12); uses preview rows 1..N"))
        .var(real("period", PERIOD, "s").parameter().start(p.dt).range(&limits::SAMPLE_PERIOD).describe("Sample period and step of the discretization (61) (paper: 0.01 s); must equal flatness.preview_step"))
        .var(integer("max_iter", MAX_ITER, p.max_iter as i32).min(1.0).max(f64::from(*MpcParams::MAX_ITER.end())).describe("clarabel iteration limit; beyond it the command falls back to the reference input"))
        .var(real("q_diag", Q_DIAG, "1").parameter().starts(&p.q_diag).range(&MpcParams::WEIGHT).components(ERROR_STATE).describe("Diagonal of the stage weight Q on (dp, dv, dtheta), sec. 8.1"))
        .var(real("r_diag", R_DIAG, "1").parameter().starts(&p.r_diag).range(&MpcParams::INPUT_WEIGHT).components(INPUT).describe("Diagonal of the input weight R on (da_T, domega), sec. 8.1; > 0"))
        .var(real("p_diag", P_DIAG, "1").parameter().starts(&p.p_diag).range(&MpcParams::WEIGHT).components(ERROR_STATE).describe("Diagonal of the terminal weight P_N (paper: P_N = Q)"))
        .var(real("thrust_accel_min", THRUST_ACCEL_MIN, "m/s2").parameter().start(p.u_min[0]).range(&limits::ACCELERATION).describe("Lower bound on the a_T command; must be < thrust_accel_max"))
        .var(real("thrust_accel_max", THRUST_ACCEL_MAX, "m/s2").parameter().start(p.u_max[0]).range(&limits::ACCELERATION).describe("Upper bound on the a_T command (full throttle: g / hover throttle)"))
        .var(real("angular_velocity_max", ANGULAR_VELOCITY_MAX, "rad/s").parameter().starts(&p.u_max[1..]).min(1e-3).max(*limits::ANGULAR_VELOCITY.end()).components(XYZ).display_unit("deg/s").describe("Bound on each body-rate command, |omega_i| <= max"))
        .experiment(DefaultExperiment { stop_time: 10.0, ..Default::default() });
        let info = unit_params::rigid_body::declare(info, RIGID_BODY);
        unit_params::aero::declare(info, AERO)
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let body = unit_params::rigid_body::read(v, RIGID_BODY)?;
        let aero = unit_params::aero::load(setup, AERO)?;
        let w_max = v.array::<3>(ANGULAR_VELOCITY_MAX);
        let params = MpcParams {
            horizon: v.integer(HORIZON).max(0) as usize,
            dt: v.real(PERIOD),
            q_diag: v.array::<NX>(Q_DIAG),
            r_diag: v.array::<NU>(R_DIAG),
            p_diag: v.array::<NX>(P_DIAG),
            u_min: [v.real(THRUST_ACCEL_MIN), -w_max[0], -w_max[1], -w_max[2]],
            u_max: [v.real(THRUST_ACCEL_MAX), w_max[0], w_max[1], w_max[2]],
            max_iter: v.integer(MAX_ITER).max(0) as u32,
            ..MpcParams::honghu()
        };
        let mpc = Mpc::new(params, aero, body.mass).map_err(|e| Error::new(e.to_string()))?;
        Ok(MpcUnit {
            mpc,
            clock: SampleClock::new(setup.start_time, params.dt),
            preview: Vec::with_capacity(ROWS),
            start_time: setup.start_time,
            start_retry: false,
            warned_attitude: false,
            warned_preview: false,
            warned_solve: false,
        })
    }

    fn evaluate(&mut self, time: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
        let retry = self.start_retry && time <= self.start_time;
        if self.clock.take_start_sample() || retry {
            self.sample(time, v, log);
        }
        Ok(())
    }

    fn next_event_time(&self) -> Option<f64> {
        Some(self.clock.next_event_time())
    }

    fn sample_clock(&mut self) -> Option<&mut SampleClock> {
        Some(&mut self.clock)
    }

    fn event_update(&mut self, _time: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
        let t = self.clock.advance();
        self.sample(t, v, log);
        Ok(())
    }
}

/// A preview quaternion, or `None` if it is (near) zero: the preview is not there yet.
fn preview_attitude(v: &Values, vr: Vr) -> Option<UnitQuaternion<f64>> {
    let [w, x, y, z] = v.array::<4>(vr);
    let q = Quaternion::new(w, x, y, z);
    (q.norm() > 1e-9).then(|| UnitQuaternion::from_quaternion(q))
}

impl MpcUnit {
    /// Reads rows 1..=N of the preview; empty if any attitude is missing.
    fn read_preview(&mut self, v: &Values) {
        self.preview.clear();
        for j in 0..self.mpc.params().horizon {
            let r = j as Vr;
            let Some(attitude) = preview_attitude(v, PREVIEW_ATTITUDE + 4 * r) else {
                self.preview.clear();
                return;
            };
            self.preview.push(PreviewPoint {
                position: Vector3::from(v.array::<3>(PREVIEW_POSITION + 3 * r)),
                velocity: Vector3::from(v.array::<3>(PREVIEW_VELOCITY + 3 * r)),
                attitude,
                thrust_accel: v.real(PREVIEW_THRUST_ACCEL + r),
                angular_velocity: Vector3::from(v.array::<3>(PREVIEW_ANGULAR_VELOCITY + 3 * r)),
            });
        }
    }

    fn sample(&mut self, t: f64, v: &mut Values, log: &Log) {
        self.read_preview(v);
        let state = State {
            position: Vector3::from(v.array::<3>(POSITION)),
            velocity: Vector3::from(v.array::<3>(VELOCITY)),
            attitude: unit_params::attitude_input(v, ATTITUDE, &mut self.warned_attitude, log),
        };
        let wind = Vector3::from(v.array::<3>(WIND_ESTIMATE));
        let cmd = self.mpc.step(&state, &self.preview, &wind);
        self.start_retry = t <= self.start_time && cmd.status == SolverStatus::InvalidPreview;
        match cmd.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {}
            SolverStatus::InvalidPreview if self.start_retry => {}
            SolverStatus::InvalidPreview => {
                if !self.warned_preview {
                    log.warning(&format!(
                        "preview missing, zero or not finite at t = {} s; holding the last command (reported once)",
                        t
                    ));
                    self.warned_preview = true;
                }
            }
            status => {
                if !self.warned_solve {
                    log.warning(&format!(
                        "MPC step at t = {} s: {status:?}; commanding the reference input (reported once)",
                        t
                    ));
                    self.warned_solve = true;
                }
            }
        }
        v.set_real(THRUST_ACCEL_CMD, cmd.thrust_accel);
        v.set_array(ANGULAR_VELOCITY_CMD, cmd.angular_velocity.as_slice());
        v.set_real(SOLVE_TIME, cmd.solve_time_s);
        v.set_integer(SOLVER_STATUS, cmd.status.code());
        v.set_integer(ITERATIONS, cmd.iterations as i32);
        v.set_integer(
            QP_PATH,
            match cmd.path {
                QpPath::Unconstrained => 0,
                QpPath::Clarabel => 1,
                QpPath::Skipped => 2,
            },
        );
    }
}

export_fmi2!(MpcUnit);
