//! Parameter blocks that several units declare alike, so that, for example, the flatness
//! transform and the plant's aerodynamics read the same model from the same variables.
//!
//! A plain library (no `fmi2*` symbols): each block declares its variables from a base value
//! reference and reads them back into the model type.

use fmu_export::model::Builder;
use fmu_export::{Error, ModelInfo, Setup, Values, Vr, boolean, integer, real, string};
use nalgebra::{Matrix3, Vector3};
use vtol_controllers::trajectory::{Trajectory, TrajectoryError};
use vtol_models::honghu;
use vtol_models::limits::{self, Range};
use vtol_models::propulsion::{
    ModelKind, MotorParams, PropellerParams, PropulsionModel, PropulsionParams,
};
use vtol_models::rigid_body::RigidBodyParams;
use vtol_models::tailsitter_aero::{AeroError, AeroParams, AeroTable, TailsitterAero};

const NED: &[&str] = &["north", "east", "down"];

/// Declares a variable's physical range: `min`/`max` in modelDescription.xml, which the export
/// layer checks at every set, from a range of `vtol_models::limits` (the one the model's own
/// validation accepts) or of a controller.
pub trait Ranged {
    fn range(self, range: &Range) -> Self;
}

impl Ranged for Builder {
    fn range(self, range: &Range) -> Self {
        self.min(*range.start()).max(*range.end())
    }
}

/// Largest file a unit reads (a coefficient table, a trajectory), bytes. The shipped ones are
/// ≤ 200 kB and a 1° × 1° table over the whole envelope ~6 MB; the bound keeps a wrong path
/// (`/dev/zero`, a disk image) from exhausting memory or never ending.
pub const MAX_FILE_BYTES: u64 = 64 << 20;

/// `<parameter>: <file>:<line>:<column>: expected <what>`, the form of every error in the
/// contents of a file (which is never quoted).
fn file_error(
    parameter: &str,
    path: &std::path::Path,
    line: usize,
    column: usize,
    expected: &str,
) -> Error {
    Error::new(format!(
        "{parameter}: {}:{line}:{column}: expected {expected}",
        path.display()
    ))
}

/// The text of the file `parameter` names: at most [`MAX_FILE_BYTES`], UTF-8 (a binary file
/// is reported at the line and column of its first invalid byte, without its content).
pub fn read_text(parameter: &str, path: &std::path::Path) -> Result<String, Error> {
    use std::io::Read as _;
    let io = |e: std::io::Error| Error::new(format!("{parameter} '{}': {e}", path.display()));
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .map_err(io)?
        .take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(Error::new(format!(
            "{parameter} '{}': expected a file of at most {} MiB",
            path.display(),
            MAX_FILE_BYTES >> 20
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        let valid = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        // Valid UTF-8 up to here, so the column counts characters.
        let text = std::str::from_utf8(valid).unwrap_or_default();
        let line = text.matches('\n').count() + 1;
        let column = text.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        file_error(parameter, path, line, column, "UTF-8 text")
    })
}

/// Mass properties and gravity of Lu et al. eq. (1): `mass`, `inertia[3]`,
/// `inertia_products[3]`, `gravity[3]` at `base`, `base+1`, `base+4`, `base+7`.
pub mod rigid_body {
    use super::*;

    pub fn declare(info: ModelInfo, base: Vr) -> ModelInfo {
        info.var(real("mass", base, "kg").parameter().start(honghu::MASS).range(&limits::MASS).describe("Total mass m (Hong Hu: 2.4 kg, Lu et al. 8.1)"))
            .var(real("inertia", base + 1, "kg.m2").parameter().starts(&[honghu::INERTIA_XX, honghu::INERTIA_YY, honghu::INERTIA_ZZ]).range(&limits::INERTIA).components(&["Jxx", "Jyy", "Jzz"]).describe("Principal moments of inertia, body frame (estimated from the geometry, models/src/honghu.rs)"))
            .var(real("inertia_products", base + 4, "kg.m2").parameter().vector(3).range(&limits::INERTIA_PRODUCT).components(&["Jxy", "Jxz", "Jyz"]).describe("Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]; J must be positive definite)"))
            .var(real("gravity", base + 7, "m/s2").parameter().starts(&[0.0, 0.0, honghu::GRAVITY]).range(&limits::GRAVITY).components(NED).describe("Gravity vector g, world NED"))
    }

    /// The validated parameters; an error names the offending one.
    pub fn read(v: &Values, base: Vr) -> Result<RigidBodyParams, Error> {
        let j = v.array::<3>(base + 1);
        let p = v.array::<3>(base + 4);
        let params = RigidBodyParams {
            mass: v.real(base),
            inertia: Matrix3::new(j[0], p[0], p[1], p[0], j[1], p[2], p[1], p[2], j[2]),
            gravity: Vector3::from(v.array::<3>(base + 7)),
        };
        params.validate().map_err(|e| Error::new(e.to_string()))?;
        Ok(params)
    }
}

/// The aerodynamic model of Lu et al. eq. (3)–(11): reference geometry, damping derivatives
/// at `base..base+7` and the coefficient table file at `base + 10`.
pub mod aero {
    use super::*;

    pub const DEFAULT_TABLE: &str = "honghu_aero.csv";

    pub fn declare(info: ModelInfo, base: Vr) -> ModelInfo {
        let p = AeroParams::honghu();
        info.var(real("air_density", base, "kg/m3").parameter().start(p.air_density).range(&limits::AIR_DENSITY).describe("Air density rho (ISA sea level 1.225)"))
            .var(real("wing_area", base + 1, "m2").parameter().start(p.wing_area).range(&limits::AREA).describe("Reference (wing) area S"))
            .var(real("mean_chord", base + 2, "m").parameter().start(p.mean_chord).range(&limits::LENGTH).describe("Mean aerodynamic chord c (pitch reference length)"))
            .var(real("span", base + 3, "m").parameter().start(p.span).range(&limits::LENGTH).describe("Wing span b (roll and yaw reference length)"))
            .var(real("roll_damping", base + 4, "1").parameter().start(p.roll_damping).range(&limits::DAMPING_DERIVATIVE).describe("Roll damping derivative C_lp (per unit p b / 2V), <= 0"))
            .var(real("pitch_damping", base + 5, "1").parameter().start(p.pitch_damping).range(&limits::DAMPING_DERIVATIVE).describe("Pitch damping derivative C_mq (per unit q c / 2V), <= 0"))
            .var(real("yaw_damping", base + 6, "1").parameter().start(p.yaw_damping).range(&limits::DAMPING_DERIVATIVE).describe("Yaw damping derivative C_nr (per unit r b / 2V), <= 0"))
            .var(real("lift_scale", base + 7, "1").parameter().start(1.0).range(&limits::COEFFICIENT_SCALE).describe("Factor on every C_L of the table (model mismatch; the nominal profile's plant: 1.10)"))
            .var(real("drag_scale", base + 8, "1").parameter().start(1.0).range(&limits::COEFFICIENT_SCALE).describe("Factor on every C_D of the table (model mismatch; the nominal profile's plant: 1.15)"))
            .var(string("coefficient_table", base + 10, DEFAULT_TABLE).describe("Coefficient table CSV (alpha_deg,beta_deg,CL,CD,CY,Cl,Cm,Cn): a file in resources/, an absolute path or a file:// URI"))
            .resource(DEFAULT_TABLE, vtol_models::tailsitter_aero::HONGHU_TABLE_CSV.as_bytes())
    }

    /// The model with its table read from the file parameter; errors name the file and line.
    pub fn load(setup: &Setup<'_>, base: Vr) -> Result<TailsitterAero, Error> {
        let v = setup.values;
        let params = AeroParams {
            air_density: v.real(base),
            wing_area: v.real(base + 1),
            mean_chord: v.real(base + 2),
            span: v.real(base + 3),
            roll_damping: v.real(base + 4),
            pitch_damping: v.real(base + 5),
            yaw_damping: v.real(base + 6),
        };
        params.validate().map_err(|e| Error::new(e.to_string()))?;
        let path = setup.resolve_file("coefficient_table", v.string(base + 10))?;
        let text = read_text("coefficient_table", &path)?;
        let table = AeroTable::from_csv(&text).map_err(|e| match e {
            AeroError::Csv {
                line,
                column,
                expected,
            } => file_error("coefficient_table", &path, line, column, &expected),
            other => Error::new(format!("coefficient_table '{}': {other}", path.display())),
        })?;
        let (lift, drag) = (v.real(base + 7), v.real(base + 8));
        let table = if (lift, drag) == (1.0, 1.0) {
            table
        } else {
            table
                .scaled(lift, drag)
                .map_err(|e| Error::new(format!("lift_scale/drag_scale: {e}")))?
        };
        Ok(TailsitterAero { params, table })
    }
}

/// A flat-output trajectory file (`vtol-fmu/flat-output-trajectory` JSON) at `vr`, with the
/// example trajectories shipped in `resources/`.
pub mod trajectory {
    use super::*;

    /// examples/trajectories/, shipped in every unit that plays a trajectory (the hand-built
    /// catalog, then the optimized plans of examples/plans/).
    pub const SHIPPED: [(&str, &str); 31] = [
        (
            "transition_18ms.json",
            include_str!("../../../examples/trajectories/transition_18ms.json"),
        ),
        (
            "hover.json",
            include_str!("../../../examples/trajectories/hover.json"),
        ),
        (
            "vertical_climb.json",
            include_str!("../../../examples/trajectories/vertical_climb.json"),
        ),
        (
            "vertical_descent.json",
            include_str!("../../../examples/trajectories/vertical_descent.json"),
        ),
        (
            "banked_turn.json",
            include_str!("../../../examples/trajectories/banked_turn.json"),
        ),
        (
            "inverted_transition.json",
            include_str!("../../../examples/trajectories/inverted_transition.json"),
        ),
        (
            "loop.json",
            include_str!("../../../examples/trajectories/loop.json"),
        ),
        (
            "level_5ms.json",
            include_str!("../../../examples/trajectories/level_5ms.json"),
        ),
        (
            "level_8ms.json",
            include_str!("../../../examples/trajectories/level_8ms.json"),
        ),
        (
            "level_12ms.json",
            include_str!("../../../examples/trajectories/level_12ms.json"),
        ),
        (
            "level_15ms.json",
            include_str!("../../../examples/trajectories/level_15ms.json"),
        ),
        (
            "level_18ms.json",
            include_str!("../../../examples/trajectories/level_18ms.json"),
        ),
        (
            "level_20ms.json",
            include_str!("../../../examples/trajectories/level_20ms.json"),
        ),
        (
            "loiter_8ms.json",
            include_str!("../../../examples/trajectories/loiter_8ms.json"),
        ),
        (
            "loiter_12ms.json",
            include_str!("../../../examples/trajectories/loiter_12ms.json"),
        ),
        (
            "loiter_18ms.json",
            include_str!("../../../examples/trajectories/loiter_18ms.json"),
        ),
        (
            "window_single.json",
            include_str!("../../../examples/trajectories/window_single.json"),
        ),
        (
            "window_double.json",
            include_str!("../../../examples/trajectories/window_double.json"),
        ),
        (
            "aerobatic_loop.json",
            include_str!("../../../examples/trajectories/aerobatic_loop.json"),
        ),
        (
            "aerobatic_cuban_eight.json",
            include_str!("../../../examples/trajectories/aerobatic_cuban_eight.json"),
        ),
        (
            "aerobatic_vertical_eight.json",
            include_str!("../../../examples/trajectories/aerobatic_vertical_eight.json"),
        ),
        (
            "aerobatic_wingover.json",
            include_str!("../../../examples/trajectories/aerobatic_wingover.json"),
        ),
        (
            "window_0deg_8ms.json",
            include_str!("../../../examples/trajectories/window_0deg_8ms.json"),
        ),
        (
            "window_20deg_10ms.json",
            include_str!("../../../examples/trajectories/window_20deg_10ms.json"),
        ),
        (
            "window_20deg_3ms.json",
            include_str!("../../../examples/trajectories/window_20deg_3ms.json"),
        ),
        (
            "window_20deg_5ms.json",
            include_str!("../../../examples/trajectories/window_20deg_5ms.json"),
        ),
        (
            "window_20deg_8ms.json",
            include_str!("../../../examples/trajectories/window_20deg_8ms.json"),
        ),
        (
            "window_40deg_8ms.json",
            include_str!("../../../examples/trajectories/window_40deg_8ms.json"),
        ),
        (
            "window_double_0deg_20deg_8ms.json",
            include_str!("../../../examples/trajectories/window_double_0deg_20deg_8ms.json"),
        ),
        (
            "window_double_20deg_m20deg_8ms.json",
            include_str!("../../../examples/trajectories/window_double_20deg_m20deg_8ms.json"),
        ),
        (
            "window_double_40deg_20deg_8ms.json",
            include_str!("../../../examples/trajectories/window_double_40deg_20deg_8ms.json"),
        ),
    ];

    pub fn declare(info: ModelInfo, vr: Vr) -> ModelInfo {
        let mut info = info.var(string("trajectory_file", vr, SHIPPED[0].0).describe(
            "Trajectory JSON (format vtol-fmu/flat-output-trajectory): the name of a file in resources/ (every file of examples/trajectories/ is shipped there), an absolute path or a file:// URI",
        ));
        for (name, text) in SHIPPED {
            info = info.resource(name, text.as_bytes());
        }
        info
    }

    /// Read and parse the file; errors name the file and what is wrong in it.
    pub fn load(setup: &Setup<'_>, vr: Vr) -> Result<Trajectory, Error> {
        let path = setup.resolve_file("trajectory_file", setup.values.string(vr))?;
        let text = read_text("trajectory_file", &path)?;
        Trajectory::from_json(&text).map_err(|e| match e {
            TrajectoryError::Json {
                line,
                column,
                expected,
            } => file_error("trajectory_file", &path, line, column, &expected),
            other => Error::new(format!("trajectory_file '{}': {other}", path.display())),
        })
    }
}

/// The four motors and propellers (`vtol_models::propulsion`): `time_constant`,
/// `max_rotor_speed`, `thrust_coefficient`, `torque_coefficient` at `base..base+3`,
/// `rotor_position[4,3]` at `base+4`, `spin[4]` at `base+16`.
pub mod propulsion {
    use super::*;

    pub fn declare(info: ModelInfo, base: Vr) -> ModelInfo {
        let p = PropulsionParams::honghu();
        let positions: Vec<f64> = p
            .rotor_positions
            .iter()
            .flat_map(|r| [r.x, r.y, r.z])
            .collect();
        info.var(
            real("time_constant", base, "s")
                .parameter()
                .start(p.time_constant)
                .range(&limits::MOTOR_TIME_CONSTANT)
                .describe("Motor speed time constant tau_m (nominal profile 30 ms, ideal 5 ms); at least 1 ms, the Co-Simulation substep, for which RK4 is stable"),
        )
        .var(
            real("max_rotor_speed", base + 1, "rad/s")
                .parameter()
                .start(p.max_rotor_speed)
                .range(&limits::MAX_ROTOR_SPEED)
                .display_unit("rpm")
                .describe("Rotor speed at full throttle (steady state): thrust = T_max throttle"),
        )
        .var(
            real("thrust_coefficient", base + 2, "N.s2")
                .parameter()
                .start(p.thrust_coefficient)
                .range(&limits::THRUST_COEFFICIENT)
                .describe("k_f in T = k_f w^2 (APC 13x10 static data), N s^2/rad^2"),
        )
        .var(
            real("torque_coefficient", base + 3, "N.m.s2")
                .parameter()
                .start(p.torque_coefficient)
                .range(&limits::TORQUE_COEFFICIENT)
                .describe("k_m in Q = k_m w^2 (APC 13x10 static data), N m s^2/rad^2"),
        )
        .var(
            real("rotor_position", base + 4, "m")
                .parameter()
                .matrix(4, 3)
                .starts(&positions)
                .range(&limits::OFFSET)
                .components(&["x", "y", "z"])
                .describe("Rotor hub positions from the centre of mass, body FRD (row = rotor)"),
        )
        .var(
            real("spin", base + 16, "1")
                .parameter()
                .starts(&p.spin)
                .min(-1.0)
                .max(1.0)
                .describe("Sign of each rotor's reaction torque along x_b (+1 or -1)"),
        )
    }

    pub fn read(v: &Values, base: Vr) -> Result<PropulsionParams, Error> {
        let pos = v.array::<12>(base + 4);
        let params = PropulsionParams {
            time_constant: v.real(base),
            max_rotor_speed: v.real(base + 1),
            thrust_coefficient: v.real(base + 2),
            torque_coefficient: v.real(base + 3),
            rotor_positions: std::array::from_fn(|i| {
                Vector3::new(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2])
            }),
            spin: v.array::<4>(base + 16),
        };
        params.validate().map_err(|e| Error::new(e.to_string()))?;
        Ok(params)
    }
}

/// The physical propulsion model (`vtol_models::propulsion::{motor, propeller}`) and the model
/// selector: `model` (Integer) at `base`, `torque_constant`, `motor_resistance`,
/// `no_load_current`, `rotor_inertia`, `supply_voltage`, `current_limit` at `base+1..base+6`,
/// `regenerative_braking` (Boolean) at `base+7`, `propeller_diameter`, `air_density` at
/// `base+8`, `base+9`.
pub mod motor_propeller {
    use super::*;

    pub fn declare(info: ModelInfo, base: Vr) -> ModelInfo {
        let m = MotorParams::honghu();
        let p = PropellerParams::honghu();
        info.var(integer("model", base, 1).min(0.0).max(1.0).describe("Propulsion model: 0 ideal (first-order lag time_constant, thrust linear in throttle, T = k_f w^2, Q = k_m w^2, no inflow; the ideal profile), 1 motor_propeller (DC motor on the battery driving the APC 13x10E in axial flow: C_T(J), C_P(J) of APC's data continued into windmilling)"))
            .var(real("torque_constant", base + 1, "N.m/A").parameter().start(m.torque_constant).range(&limits::MOTOR_CONSTANT).describe("Motor torque constant K_t = back-EMF constant K_e = 60/(2 pi KV) (MN5006 KV450: 0.02122); model 1"))
            .var(real("motor_resistance", base + 2, "Ohm").parameter().start(m.resistance).range(&limits::MOTOR_RESISTANCE).describe("Total resistance of the motor circuit (winding 0.060, ESC, wiring, pack): 0.22 from T-MOTOR's full-throttle test; model 1"))
            .var(real("no_load_current", base + 3, "A").parameter().start(m.no_load_current).range(&limits::CURRENT).describe("No-load current I_0 (friction and iron losses as the torque K_t I_0; MN5006: 0.9 A); model 1"))
            .var(real("rotor_inertia", base + 4, "kg.m2").parameter().start(m.rotor_inertia).range(&limits::ROTOR_INERTIA).describe("Axial inertia of propeller and motor bell J_r (APC 13x10E 1.51e-4 + bell 2.3e-5, estimated); J_r R / K_t^2 must be >= 1 ms; model 1"))
            .var(real("supply_voltage", base + 5, "V").parameter().start(m.supply_voltage).range(&limits::SUPPLY_VOLTAGE).describe("Loaded battery voltage, V_m = throttle V_bat (6S; 22.42 V hovers at the paper's 43 %); model 1"))
            .var(real("current_limit", base + 6, "A").parameter().start(m.current_limit).range(&limits::CURRENT_LIMIT).describe("Motor current limit (MN5006: 26 A for 180 s); model 1"))
            .var(boolean("regenerative_braking", base + 7, m.regenerative_braking).describe("ESC lets the current reverse (active freewheeling): a throttle cut brakes the rotor; false: current >= 0, the propeller freewheels; model 1"))
            .var(real("propeller_diameter", base + 8, "m").parameter().start(p.diameter).range(&limits::LENGTH).describe("Reference diameter of the APC 13x10E coefficients (12.95 in, APC's normalisation); model 1"))
            .var(real("air_density", base + 9, "kg/m3").parameter().start(p.air_density).range(&limits::AIR_DENSITY).describe("Air density rho of the propeller loads; model 1"))
    }

    /// The validated model with the geometry and ideal constants `rotors`; an error names the
    /// parameter.
    pub fn read(v: &Values, base: Vr, rotors: PropulsionParams) -> Result<PropulsionModel, Error> {
        let model = PropulsionModel {
            kind: ModelKind::from_index(v.integer(base)).map_err(|e| Error::new(e.to_string()))?,
            rotors,
            motor: MotorParams {
                torque_constant: v.real(base + 1),
                resistance: v.real(base + 2),
                no_load_current: v.real(base + 3),
                rotor_inertia: v.real(base + 4),
                supply_voltage: v.real(base + 5),
                current_limit: v.real(base + 6),
                regenerative_braking: v.boolean(base + 7),
            },
            propeller: PropellerParams {
                diameter: v.real(base + 8),
                air_density: v.real(base + 9),
            },
        };
        model.validate().map_err(|e| Error::new(e.to_string()))?;
        Ok(model)
    }
}

/// The `sample_period` parameter at `vr`, s: an error naming it unless finite and > 0.
pub fn sample_period(v: &Values, vr: Vr) -> Result<f64, Error> {
    let period = v.real(vr);
    if period.is_finite() && period > 0.0 {
        Ok(period)
    } else {
        Err(Error::new(format!(
            "parameter 'sample_period' = {period}: must be finite and > 0 (s)"
        )))
    }
}

/// Logs `message` as a warning the first time only (`warned` remembers it, per instance and
/// per kind of event): a sampled unit that meets the same condition every sample reports it
/// once, with "(reported once)" appended.
pub fn warn_once(warned: &mut bool, log: &fmu_export::Log, message: &str) {
    if !*warned {
        log.warning(&format!("{message} (reported once)"));
        *warned = true;
    }
}

/// An attitude quaternion input `(w, x, y, z)` at `vr`, normalized. A zero quaternion — what a
/// master that starts every connector at 0 sends on its first step (ARCHITECTURE.md §4.8) — reads
/// as the identity with one warning per instance (`warned` remembers it).
pub fn attitude_input(
    v: &Values,
    vr: Vr,
    warned: &mut bool,
    log: &fmu_export::Log,
) -> nalgebra::UnitQuaternion<f64> {
    let [w, x, y, z] = v.array::<4>(vr);
    let q = nalgebra::Quaternion::new(w, x, y, z);
    if q.norm() > 1e-9 {
        nalgebra::UnitQuaternion::from_quaternion(q)
    } else {
        if !*warned {
            log.warning("input 'attitude' is the zero quaternion; using the identity attitude");
            *warned = true;
        }
        nalgebra::UnitQuaternion::identity()
    }
}

/// The annular-wing vehicle of Gill & D'Andrea (2020) as its units read it: the `vehicle`
/// selector (0 white, 1 blue wing) and the library's parameter errors.
pub mod annular {
    use super::*;
    use vtol_controllers::annular::AnnularError;
    use vtol_models::annular::{AnnularParams, ParamError};

    /// A `vtol_controllers::annular` error as an FMU error. A parameter error names the FMU
    /// variable: `renames` maps the library's field names to the unit's, `(library, fmu)`.
    pub fn controller_error(e: &AnnularError, renames: &[(&str, &str)]) -> Error {
        if let AnnularError::InvalidParameter {
            name,
            value,
            reason,
        } = e
        {
            let fmu = renames
                .iter()
                .find(|(lib, _)| lib == name)
                .map_or(*name, |(_, fmu)| fmu);
            return Error::new(format!("parameter '{fmu}' = {value}: {reason}"));
        }
        Error::new(e.to_string().replace('`', "'"))
    }

    /// A `vtol_models::annular` parameter error as an FMU error naming the variable.
    pub fn param_error(e: ParamError) -> Error {
        let ParamError::InvalidParameter {
            field,
            value,
            reason,
        } = e;
        Error::new(format!("parameter '{field}' = {value}: {reason}"))
    }

    /// The vehicle selected by the Integer parameter `vehicle`: 0 white, 1 blue.
    pub fn vehicle(index: i32) -> Result<AnnularParams, Error> {
        match index {
            0 => Ok(AnnularParams::white()),
            1 => Ok(AnnularParams::blue()),
            other => Err(Error::new(format!(
                "parameter 'vehicle' = {other}: must be 0 (white) or 1 (blue)"
            ))),
        }
    }

    /// The vehicle at `vehicle_vr` with the air density at `air_density_vr`, validated.
    pub fn vehicle_in_air(
        v: &Values,
        vehicle_vr: Vr,
        air_density_vr: Vr,
    ) -> Result<AnnularParams, Error> {
        let mut p = vehicle(v.integer(vehicle_vr))?;
        p.air_density = v.real(air_density_vr);
        p.validate().map_err(param_error)?;
        Ok(p)
    }
}
