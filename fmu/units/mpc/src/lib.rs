//! `mpc`: stage two of Lu et al. (§7), the on-manifold MPC (`vtol_controllers::mpc`). At each
//! sample (100 Hz) it linearizes the error dynamics (59)–(60) along the `flatness` preview,
//! solves the QP (61) — the Riccati optimum when no bound binds, clarabel when one does — and
//! holds the command (62) `u = u_d,0 − δu_0*` until the next sample.
//!
//! The preview inputs carry the same names and value references as the `flatness` outputs (one
//! layout, [`preview`]), row j = k + 1 holding the reference at `t + k·period`. A preview that
//! is not yet there (all zero, as a master that starts every connector at 0.0 sends first,
//! ARCHITECTURE.md §4.8) or not finite is not an error: the unit holds its last command (hover
//! at the start) and reports `solver_status` 7 (with a warning, once, after the start time). A
//! failed solve falls back to `u_d,0` clamped to the bounds with a warning; the command is
//! never NaN.

use fmu_export::{
    DefaultExperiment, Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, export_fmi2,
};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
pub use vars::*;
use vtol_controllers::mpc::{Mpc, MpcParams, NU, NX, PreviewPoint, SolverStatus, State};

/// The preview layout, the file of the `flatness` crate (compiled here: depending on that crate
/// would link its `fmi2*` symbols into this library).
#[path = "../../flatness/src/preview.rs"]
pub mod preview;

/// The unit's variables, one declaration each; value references follow the order. The weights'
/// and bounds' defaults (`MpcParams::honghu()`) are set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use super::preview;
    use fmu_export::declare::{Span, Var, block, integer, real};
    use vtol_controllers::mpc::{MAX_HORIZON, MpcParams, NU, NX};
    use vtol_models::limits;

    const XYZ: &[&str] = &["x", "y", "z"];
    const NED: &[&str] = &["north", "east", "down"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    const HOVER: f64 = std::f64::consts::FRAC_1_SQRT_2;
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
    /// Every input: each step reads the state, the wind and the preview.
    const INPUTS: &[Span] = &[
        POSITION.span(),
        VELOCITY.span(),
        ATTITUDE.span(),
        WIND_ESTIMATE.span(),
        PREVIEW_POSITION.span(),
        PREVIEW_VELOCITY.span(),
        PREVIEW_ATTITUDE.span(),
        PREVIEW_THRUST_ACCEL.span(),
        PREVIEW_ANGULAR_VELOCITY.span(),
    ];
    /// A held output of the step.
    const fn out(name: &'static str, unit: &'static str) -> Var {
        real(name, unit).discrete_output().depends_on(INPUTS)
    }

    /// Measured position p, world NED
    pub const POSITION: Var = real("position", "m")
        .input()
        .starts(&[0.0, 0.0, -50.0])
        .range(&limits::POSITION)
        .components(NED);
    /// Measured velocity v, world NED
    pub const VELOCITY: Var = real("velocity", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Measured attitude R as a quaternion (w, x, y, z), body to world
    pub const ATTITUDE: Var = real("attitude", "1")
        .input()
        .starts(&[HOVER, 0.0, HOVER, 0.0])
        .range(&limits::QUATERNION)
        .components(WXYZ);
    /// Surrogate wind w_bar of the preview (the same value as flatness.wind_estimate)
    pub const WIND_ESTIMATE: Var = real("wind_estimate", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Commanded thrust acceleration a_T, eq. (62)
    #[vr(20)]
    pub const THRUST_ACCEL_CMD: Var =
        out("thrust_accel_cmd", "m/s2").start(vtol_models::honghu::GRAVITY);
    /// Commanded body rates omega, eq. (62)
    pub const ANGULAR_VELOCITY_CMD: Var = out("angular_velocity_cmd", "rad/s")
        .vector(3)
        .components(XYZ);
    /// Wall time of the last step (linearize, build, solve, command): a measurement, which varies
    /// with the machine and its load; no other output depends on it (the unit sets no wall-clock
    /// limit, clarabel stops on max_iter only)
    pub const SOLVE_TIME: Var = out("solve_time", "s");
    /// 0 solved, 1 almost solved (both used); fallbacks: 2 iteration limit, 3 time limit (not
    /// with this unit, which sets none), 4 solver failed, 5 non-finite solution, 6 non-finite
    /// state, 7 preview missing or invalid
    pub const SOLVER_STATUS: Var = integer("solver_status", 0)
        .discrete_output()
        .depends_on(INPUTS);
    /// clarabel interior-point iterations of the last step (0 on the Riccati path)
    pub const ITERATIONS: Var = integer("iterations", 0)
        .discrete_output()
        .depends_on(INPUTS);
    /// 0 Riccati (no bound active: the exact QP optimum), 1 clarabel (a bound active), 2 no QP
    /// (fallback)
    pub const QP_PATH: Var = integer("qp_path", 0).discrete_output().depends_on(INPUTS);
    /// Preview from flatness: row j is p_d at t + (j-1) period
    #[vr(preview::POSITION.vr)]
    pub const PREVIEW_POSITION: Var = preview::POSITION.input().range(&limits::POSITION);
    /// Preview from flatness: row j is v_d at t + (j-1) period
    #[vr(preview::VELOCITY.vr)]
    pub const PREVIEW_VELOCITY: Var = preview::VELOCITY.input().range(&limits::VELOCITY);
    /// Preview from flatness: row j is R_d as a quaternion at t + (j-1) period
    #[vr(preview::ATTITUDE.vr)]
    pub const PREVIEW_ATTITUDE: Var = preview::ATTITUDE.input().range(&limits::QUATERNION);
    /// Preview from flatness: entry j is a_T,d at t + (j-1) period
    #[vr(preview::THRUST_ACCEL.vr)]
    pub const PREVIEW_THRUST_ACCEL: Var =
        preview::THRUST_ACCEL.input().range(&limits::ACCELERATION);
    /// Preview from flatness: row j is omega_d at t + (j-1) period
    #[vr(preview::ANGULAR_VELOCITY.vr)]
    pub const PREVIEW_ANGULAR_VELOCITY: Var = preview::ANGULAR_VELOCITY
        .input()
        .range(&limits::ANGULAR_VELOCITY);
    const _: () = assert!(
        preview::is_layout(&[
            PREVIEW_POSITION,
            PREVIEW_VELOCITY,
            PREVIEW_ATTITUDE,
            PREVIEW_THRUST_ACCEL,
            PREVIEW_ANGULAR_VELOCITY,
        ]),
        "the preview inputs are not at the value references of the preview layout"
    );
    /// Horizon N (paper: 12); uses preview rows 1..N
    #[vr(400)]
    pub const HORIZON: Var = integer("horizon", 0).min(1.0).max(MAX_HORIZON as f64);
    /// Sample period and step of the discretization (61) (paper: 0.01 s); must equal
    /// flatness.preview_step
    pub const PERIOD: Var = real("period", "s")
        .parameter()
        .range(&limits::SAMPLE_PERIOD);
    /// clarabel iteration limit; beyond it the command falls back to the reference input
    pub const MAX_ITER: Var = integer("max_iter", 0)
        .min(1.0)
        .max(*MpcParams::MAX_ITER.end() as f64);
    /// Diagonal of the stage weight Q on (dp, dv, dtheta), sec. 8.1
    #[vr(410)]
    pub const Q_DIAG: Var = real("q_diag", "1")
        .parameter()
        .vector(NX as u32)
        .range(&MpcParams::WEIGHT)
        .components(ERROR_STATE);
    /// Diagonal of the input weight R on (da_T, domega), sec. 8.1; > 0
    #[vr(420)]
    pub const R_DIAG: Var = real("r_diag", "1")
        .parameter()
        .vector(NU as u32)
        .range(&MpcParams::INPUT_WEIGHT)
        .components(INPUT);
    /// Diagonal of the terminal weight P_N (paper: P_N = Q)
    #[vr(425)]
    pub const P_DIAG: Var = real("p_diag", "1")
        .parameter()
        .vector(NX as u32)
        .range(&MpcParams::WEIGHT)
        .components(ERROR_STATE);
    /// Lower bound on the a_T command; must be < thrust_accel_max
    #[vr(435)]
    pub const THRUST_ACCEL_MIN: Var = real("thrust_accel_min", "m/s2")
        .parameter()
        .range(&limits::ACCELERATION);
    /// Upper bound on the a_T command (full throttle: g / hover throttle)
    pub const THRUST_ACCEL_MAX: Var = real("thrust_accel_max", "m/s2")
        .parameter()
        .range(&limits::ACCELERATION);
    /// Bound on each body-rate command, |omega_i| <= max
    pub const ANGULAR_VELOCITY_MAX: Var = real("angular_velocity_max", "rad/s")
        .parameter()
        .vector(3)
        .min(1e-3)
        .max(*limits::ANGULAR_VELOCITY.end())
        .components(XYZ)
        .display_unit("deg/s");
    /// mass, inertia[3], inertia_products[3], gravity[3] (unit_params::rigid_body)
    #[vr(450)]
    pub const RIGID_BODY: Var = block(unit_params::rigid_body::VARIABLES);
    /// air_density … drag_scale, coefficient_table at +10 (unit_params::aero)
    #[vr(480)]
    pub const AERO: Var = block(unit_params::aero::VARIABLES);
}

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

impl Unit for MpcUnit {
    fn model_info() -> ModelInfo {
        let p = MpcParams::honghu();
        let info = ModelInfo::new(
            "mpc",
            "On-manifold MPC of the tail-sitter (Lu et al. 2023, sec. 7, eq. (54)-(62)): thrust acceleration and body-rate commands from the state and the flatness preview, 100 Hz",
        )
        .vars(VARIABLES)
        .set_start(HORIZON, p.horizon as f64)
        .set_start(PERIOD, p.dt)
        .set_start(MAX_ITER, f64::from(p.max_iter))
        .set_starts(Q_DIAG, &p.q_diag)
        .set_starts(R_DIAG, &p.r_diag)
        .set_starts(P_DIAG, &p.p_diag)
        .set_start(THRUST_ACCEL_MIN, p.u_min[0])
        .set_start(THRUST_ACCEL_MAX, p.u_max[0])
        .set_starts(ANGULAR_VELOCITY_MAX, &p.u_max[1..])
        .experiment(DefaultExperiment {
            stop_time: 10.0,
            ..Default::default()
        });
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
            preview: Vec::with_capacity(preview::ROWS as usize),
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
        for j in 0..self.mpc.params().horizon as u32 {
            let Some(attitude) = preview_attitude(v, PREVIEW_ATTITUDE.row(j)) else {
                self.preview.clear();
                return;
            };
            self.preview.push(PreviewPoint {
                position: Vector3::from(v.array::<3>(PREVIEW_POSITION.row(j))),
                velocity: Vector3::from(v.array::<3>(PREVIEW_VELOCITY.row(j))),
                attitude,
                thrust_accel: v.real(PREVIEW_THRUST_ACCEL.at_index(j)),
                angular_velocity: Vector3::from(v.array::<3>(PREVIEW_ANGULAR_VELOCITY.row(j))),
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
                let message = format!(
                    "preview missing, zero or not finite at t = {t} s; holding the last command"
                );
                unit_params::warn_once(&mut self.warned_preview, log, &message);
            }
            status => {
                let message =
                    format!("MPC step at t = {t} s: {status:?}; commanding the reference input");
                unit_params::warn_once(&mut self.warned_solve, log, &message);
            }
        }
        v.set_real(THRUST_ACCEL_CMD, cmd.thrust_accel);
        v.set_array(ANGULAR_VELOCITY_CMD, cmd.angular_velocity.as_slice());
        v.set_real(SOLVE_TIME, cmd.solve_time_s);
        v.set_integer(SOLVER_STATUS, cmd.status as i32);
        v.set_integer(ITERATIONS, cmd.iterations as i32);
        v.set_integer(QP_PATH, cmd.path as i32);
    }
}

export_fmi2!(MpcUnit);
