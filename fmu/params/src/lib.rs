//! Parameter blocks that several units declare alike, so that, for example, the flatness
//! transform and the plant's aerodynamics read the same model from the same variables.
//!
//! A plain library (no `fmi2*` symbols): each block declares its variables from a base value
//! reference and reads them back into the model type.

use fmu_export::{Error, ModelInfo, Place, Setup, Values};
use nalgebra::{Matrix3, Vector3};
use vtol_controllers::trajectory::{Trajectory, TrajectoryError};

use vtol_models::propulsion::{
    ModelKind, MotorParams, PropellerParams, PropulsionModel, PropulsionParams,
};
use vtol_models::rigid_body::RigidBodyParams;
use vtol_models::tailsitter_aero::{AeroError, AeroParams, AeroTable, TailsitterAero};

const NED: &[&str] = &["north", "east", "down"];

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
    pub use vars::VARIABLES;

    /// The block's variables, from value reference 0; a unit places them at its block.
    #[fmu_export::variables]
    pub mod vars {
        use fmu_export::declare::{Var, real};
        use vtol_models::{honghu, limits};

        /// Total mass m (Hong Hu: 2.4 kg, Lu et al. 8.1)
        pub const MASS: Var = real("mass", "kg")
            .parameter()
            .start(honghu::MASS)
            .range(&limits::MASS);
        /// Principal moments of inertia, body frame (estimated from the geometry,
        /// models/src/honghu.rs)
        pub const INERTIA: Var = real("inertia", "kg.m2")
            .parameter()
            .starts(&[honghu::INERTIA_XX, honghu::INERTIA_YY, honghu::INERTIA_ZZ])
            .range(&limits::INERTIA)
            .components(&["Jxx", "Jyy", "Jzz"]);
        /// Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]; J must be
        /// positive definite)
        pub const INERTIA_PRODUCTS: Var = real("inertia_products", "kg.m2")
            .parameter()
            .vector(3)
            .range(&limits::INERTIA_PRODUCT)
            .components(&["Jxy", "Jxz", "Jyz"]);
        /// Gravity vector g, world NED
        pub const GRAVITY: Var = real("gravity", "m/s2")
            .parameter()
            .starts(&[0.0, 0.0, honghu::GRAVITY])
            .range(&limits::GRAVITY)
            .components(super::NED);
    }
    use vars::*;

    /// The block's variables placed at `at` (the unit's `block(VARIABLES)`).
    pub fn declare(info: ModelInfo, at: impl Place) -> ModelInfo {
        VARIABLES
            .iter()
            .fold(info, |info, v| info.var(v.offset(at.vr())))
    }

    /// The validated parameters; an error names the offending one.
    pub fn read(v: &Values, at: impl Place) -> Result<RigidBodyParams, Error> {
        let base = at.vr();
        let j = v.array::<3>(base + INERTIA.vr);
        let p = v.array::<3>(base + INERTIA_PRODUCTS.vr);
        let params = RigidBodyParams {
            mass: v.real(base + MASS.vr),
            inertia: Matrix3::new(j[0], p[0], p[1], p[0], j[1], p[2], p[1], p[2], j[2]),
            gravity: Vector3::from(v.array::<3>(base + GRAVITY.vr)),
        };
        params.validate().map_err(|e| Error::new(e.to_string()))?;
        Ok(params)
    }
}

/// The aerodynamic model of Lu et al. eq. (3)–(11): reference geometry, damping derivatives,
/// coefficient scales and the coefficient table file.
pub mod aero {
    use super::*;
    pub use vars::VARIABLES;

    pub const DEFAULT_TABLE: &str = "honghu_aero.csv";

    /// The block's variables, from value reference 0; a unit places them at its block.
    #[fmu_export::variables]
    pub mod vars {
        use fmu_export::declare::{Var, real, string};
        use vtol_models::limits;

        /// Air density rho (ISA sea level 1.225)
        pub const AIR_DENSITY: Var = real("air_density", "kg/m3")
            .parameter()
            .range(&limits::AIR_DENSITY);
        /// Reference (wing) area S
        pub const WING_AREA: Var = real("wing_area", "m2").parameter().range(&limits::AREA);
        /// Mean aerodynamic chord c (pitch reference length)
        pub const MEAN_CHORD: Var = real("mean_chord", "m").parameter().range(&limits::LENGTH);
        /// Wing span b (roll and yaw reference length)
        pub const SPAN: Var = real("span", "m").parameter().range(&limits::LENGTH);
        /// Roll damping derivative C_lp (per unit p b / 2V), <= 0
        pub const ROLL_DAMPING: Var = real("roll_damping", "1")
            .parameter()
            .range(&limits::DAMPING_DERIVATIVE);
        /// Pitch damping derivative C_mq (per unit q c / 2V), <= 0
        pub const PITCH_DAMPING: Var = real("pitch_damping", "1")
            .parameter()
            .range(&limits::DAMPING_DERIVATIVE);
        /// Yaw damping derivative C_nr (per unit r b / 2V), <= 0
        pub const YAW_DAMPING: Var = real("yaw_damping", "1")
            .parameter()
            .range(&limits::DAMPING_DERIVATIVE);
        /// Factor on every C_L of the table (model mismatch; the nominal profile's plant: 1.10)
        pub const LIFT_SCALE: Var = real("lift_scale", "1")
            .parameter()
            .start(1.0)
            .range(&limits::COEFFICIENT_SCALE);
        /// Factor on every C_D of the table (model mismatch; the nominal profile's plant: 1.15)
        pub const DRAG_SCALE: Var = real("drag_scale", "1")
            .parameter()
            .start(1.0)
            .range(&limits::COEFFICIENT_SCALE);
        /// Coefficient table CSV (alpha_deg,beta_deg,CL,CD,CY,Cl,Cm,Cn): a file in resources/,
        /// an absolute path or a file:// URI
        #[vr(10)]
        pub const COEFFICIENT_TABLE: Var = string("coefficient_table", super::DEFAULT_TABLE);
    }
    use vars::*;

    /// The block's variables placed at `at` (the unit's `block(VARIABLES)`), the Hong Hu
    /// geometry and damping as defaults, the table shipped in `resources/`.
    pub fn declare(info: ModelInfo, at: impl Place) -> ModelInfo {
        let p = AeroParams::honghu();
        let base = at.vr();
        info.vars_at(VARIABLES, base)
            .set_start(base + AIR_DENSITY.vr, p.air_density)
            .set_start(base + WING_AREA.vr, p.wing_area)
            .set_start(base + MEAN_CHORD.vr, p.mean_chord)
            .set_start(base + SPAN.vr, p.span)
            .set_start(base + ROLL_DAMPING.vr, p.roll_damping)
            .set_start(base + PITCH_DAMPING.vr, p.pitch_damping)
            .set_start(base + YAW_DAMPING.vr, p.yaw_damping)
            .resource(
                DEFAULT_TABLE,
                vtol_models::tailsitter_aero::HONGHU_TABLE_CSV.as_bytes(),
            )
    }

    /// The model with its table read from the file parameter; errors name the file and line.
    pub fn load(setup: &Setup<'_>, at: impl Place) -> Result<TailsitterAero, Error> {
        let v = setup.values;
        let at = |var: fmu_export::declare::Var| at.vr() + var.vr;
        let params = AeroParams {
            air_density: v.real(at(AIR_DENSITY)),
            wing_area: v.real(at(WING_AREA)),
            mean_chord: v.real(at(MEAN_CHORD)),
            span: v.real(at(SPAN)),
            roll_damping: v.real(at(ROLL_DAMPING)),
            pitch_damping: v.real(at(PITCH_DAMPING)),
            yaw_damping: v.real(at(YAW_DAMPING)),
        };
        params.validate().map_err(|e| Error::new(e.to_string()))?;
        let path = setup.resolve_file("coefficient_table", v.string(at(COEFFICIENT_TABLE)))?;
        let text = read_text("coefficient_table", &path)?;
        let table = AeroTable::from_csv(&text).map_err(|e| match e {
            AeroError::Csv {
                line,
                column,
                expected,
            } => file_error("coefficient_table", &path, line, column, &expected),
            other => Error::new(format!("coefficient_table '{}': {other}", path.display())),
        })?;
        let (lift, drag) = (v.real(at(LIFT_SCALE)), v.real(at(DRAG_SCALE)));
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

    /// The file parameter, declared here for every unit that plays a trajectory.
    #[fmu_export::variables]
    pub mod vars {
        use fmu_export::declare::{Var, string};

        /// Trajectory JSON (format vtol-fmu/flat-output-trajectory): the name of a file in
        /// resources/ (every file of examples/trajectories/ is shipped there), an absolute path
        /// or a file:// URI
        pub const TRAJECTORY_FILE: Var = string("trajectory_file", super::SHIPPED[0].0);
    }
    pub use vars::VARIABLES;

    /// The file parameter at `at`, with every shipped trajectory in `resources/`.
    pub fn declare(info: ModelInfo, at: impl Place) -> ModelInfo {
        let mut info = info.vars_at(VARIABLES, at);
        for (name, text) in SHIPPED {
            info = info.resource(name, text.as_bytes());
        }
        info
    }

    /// Read and parse the file; errors name the file and what is wrong in it.
    pub fn load(setup: &Setup<'_>, at: impl Place) -> Result<Trajectory, Error> {
        let path = setup.resolve_file("trajectory_file", setup.values.string(at))?;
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

/// The four motors and propellers (`vtol_models::propulsion`): time constant, top speed,
/// rotor coefficients, rotor positions and spins.
pub mod propulsion {
    use super::*;
    pub use vars::VARIABLES;

    /// The block's variables, from value reference 0; a unit places them at its block.
    #[fmu_export::variables]
    pub mod vars {
        use fmu_export::declare::{Var, real};
        use vtol_models::limits;

        /// Motor speed time constant tau_m (nominal profile 30 ms, ideal 5 ms); at least 1 ms,
        /// the Co-Simulation substep, for which RK4 is stable
        pub const TIME_CONSTANT: Var = real("time_constant", "s")
            .parameter()
            .range(&limits::MOTOR_TIME_CONSTANT);
        /// Rotor speed at full throttle (steady state): thrust = T_max throttle
        pub const MAX_ROTOR_SPEED: Var = real("max_rotor_speed", "rad/s")
            .parameter()
            .range(&limits::MAX_ROTOR_SPEED)
            .display_unit("rpm");
        /// k_f in T = k_f w^2 (APC 13x10 static data), N s^2/rad^2
        pub const THRUST_COEFFICIENT: Var = real("thrust_coefficient", "N.s2")
            .parameter()
            .range(&limits::THRUST_COEFFICIENT);
        /// k_m in Q = k_m w^2 (APC 13x10 static data), N m s^2/rad^2
        pub const TORQUE_COEFFICIENT: Var = real("torque_coefficient", "N.m.s2")
            .parameter()
            .range(&limits::TORQUE_COEFFICIENT);
        /// Rotor hub positions from the centre of mass, body FRD (row = rotor)
        pub const ROTOR_POSITION: Var = real("rotor_position", "m")
            .parameter()
            .matrix(4, 3)
            .range(&limits::OFFSET)
            .components(&["x", "y", "z"]);
        /// Sign of each rotor's reaction torque along x_b (+1 or -1)
        pub const SPIN: Var = real("spin", "1").parameter().vector(4).min(-1.0).max(1.0);
    }
    use vars::*;

    /// The block's variables placed at `at`, the Hong Hu rotors as defaults.
    pub fn declare(info: ModelInfo, at: impl Place) -> ModelInfo {
        let p = PropulsionParams::honghu();
        let base = at.vr();
        let positions: Vec<f64> = p
            .rotor_positions
            .iter()
            .flat_map(|r| [r.x, r.y, r.z])
            .collect();
        info.vars_at(VARIABLES, base)
            .set_start(base + TIME_CONSTANT.vr, p.time_constant)
            .set_start(base + MAX_ROTOR_SPEED.vr, p.max_rotor_speed)
            .set_start(base + THRUST_COEFFICIENT.vr, p.thrust_coefficient)
            .set_start(base + TORQUE_COEFFICIENT.vr, p.torque_coefficient)
            .set_starts(base + ROTOR_POSITION.vr, &positions)
            .set_starts(base + SPIN.vr, &p.spin)
    }

    pub fn read(v: &Values, at: impl Place) -> Result<PropulsionParams, Error> {
        let at = |var: fmu_export::declare::Var| at.vr() + var.vr;
        let pos = v.array::<12>(at(ROTOR_POSITION));
        let params = PropulsionParams {
            time_constant: v.real(at(TIME_CONSTANT)),
            max_rotor_speed: v.real(at(MAX_ROTOR_SPEED)),
            thrust_coefficient: v.real(at(THRUST_COEFFICIENT)),
            torque_coefficient: v.real(at(TORQUE_COEFFICIENT)),
            rotor_positions: std::array::from_fn(|i| {
                Vector3::new(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2])
            }),
            spin: v.array::<4>(at(SPIN)),
        };
        params.validate().map_err(|e| Error::new(e.to_string()))?;
        Ok(params)
    }
}

/// The physical propulsion model (`vtol_models::propulsion::{motor, propeller}`) and the model
/// selector.
pub mod motor_propeller {
    use super::*;
    pub use vars::VARIABLES;

    /// The block's variables, from value reference 0; a unit places them at its block.
    #[fmu_export::variables]
    pub mod vars {
        use fmu_export::declare::{Var, boolean, integer, real};
        use vtol_models::limits;

        /// Propulsion model: 0 ideal (first-order lag time_constant, thrust linear in throttle,
        /// T = k_f w^2, Q = k_m w^2, no inflow; the ideal profile), 1 motor_propeller (DC motor
        /// on the battery driving the APC 13x10E in axial flow: C_T(J), C_P(J) of APC's data
        /// continued into windmilling)
        pub const MODEL: Var = integer("model", 1).min(0.0).max(1.0);
        /// Motor torque constant K_t = back-EMF constant K_e = 60/(2 pi KV) (MN5006 KV450:
        /// 0.02122); model 1
        pub const TORQUE_CONSTANT: Var = real("torque_constant", "N.m/A")
            .parameter()
            .range(&limits::MOTOR_CONSTANT);
        /// Total resistance of the motor circuit (winding 0.060, ESC, wiring, pack): 0.22 from
        /// T-MOTOR's full-throttle test; model 1
        pub const MOTOR_RESISTANCE: Var = real("motor_resistance", "Ohm")
            .parameter()
            .range(&limits::MOTOR_RESISTANCE);
        /// No-load current I_0 (friction and iron losses as the torque K_t I_0; MN5006: 0.9 A);
        /// model 1
        pub const NO_LOAD_CURRENT: Var = real("no_load_current", "A")
            .parameter()
            .range(&limits::CURRENT);
        /// Axial inertia of propeller and motor bell J_r (APC 13x10E 1.51e-4 + bell 2.3e-5,
        /// estimated); J_r R / K_t^2 must be >= 1 ms; model 1
        pub const ROTOR_INERTIA: Var = real("rotor_inertia", "kg.m2")
            .parameter()
            .range(&limits::ROTOR_INERTIA);
        /// Loaded battery voltage, V_m = throttle V_bat (6S; 22.42 V hovers at the paper's 43 %);
        /// model 1
        pub const SUPPLY_VOLTAGE: Var = real("supply_voltage", "V")
            .parameter()
            .range(&limits::SUPPLY_VOLTAGE);
        /// Motor current limit (MN5006: 26 A for 180 s); model 1
        pub const CURRENT_LIMIT: Var = real("current_limit", "A")
            .parameter()
            .range(&limits::CURRENT_LIMIT);
        /// ESC lets the current reverse (active freewheeling): a throttle cut brakes the rotor;
        /// false: current >= 0, the propeller freewheels; model 1
        pub const REGENERATIVE_BRAKING: Var = boolean("regenerative_braking", false);
        /// Reference diameter of the APC 13x10E coefficients (12.95 in, APC's normalisation);
        /// model 1
        pub const PROPELLER_DIAMETER: Var = real("propeller_diameter", "m")
            .parameter()
            .range(&limits::LENGTH);
        /// Air density rho of the propeller loads; model 1
        pub const AIR_DENSITY: Var = real("air_density", "kg/m3")
            .parameter()
            .range(&limits::AIR_DENSITY);
    }
    use vars::*;

    /// The block's variables placed at `at`, the MN5006 and APC 13x10E as defaults.
    pub fn declare(info: ModelInfo, at: impl Place) -> ModelInfo {
        let (m, p) = (MotorParams::honghu(), PropellerParams::honghu());
        let base = at.vr();
        info.vars_at(VARIABLES, base)
            .set_start(base + TORQUE_CONSTANT.vr, m.torque_constant)
            .set_start(base + MOTOR_RESISTANCE.vr, m.resistance)
            .set_start(base + NO_LOAD_CURRENT.vr, m.no_load_current)
            .set_start(base + ROTOR_INERTIA.vr, m.rotor_inertia)
            .set_start(base + SUPPLY_VOLTAGE.vr, m.supply_voltage)
            .set_start(base + CURRENT_LIMIT.vr, m.current_limit)
            .set_start(
                base + REGENERATIVE_BRAKING.vr,
                f64::from(u8::from(m.regenerative_braking)),
            )
            .set_start(base + PROPELLER_DIAMETER.vr, p.diameter)
            .set_start(base + AIR_DENSITY.vr, p.air_density)
    }

    /// The validated model with the geometry and ideal constants `rotors`; an error names the
    /// parameter.
    pub fn read(
        v: &Values,
        at: impl Place,
        rotors: PropulsionParams,
    ) -> Result<PropulsionModel, Error> {
        let at = |var: fmu_export::declare::Var| at.vr() + var.vr;
        let model = PropulsionModel {
            kind: ModelKind::from_index(v.integer(at(MODEL)))
                .map_err(|e| Error::new(e.to_string()))?,
            rotors,
            motor: MotorParams {
                torque_constant: v.real(at(TORQUE_CONSTANT)),
                resistance: v.real(at(MOTOR_RESISTANCE)),
                no_load_current: v.real(at(NO_LOAD_CURRENT)),
                rotor_inertia: v.real(at(ROTOR_INERTIA)),
                supply_voltage: v.real(at(SUPPLY_VOLTAGE)),
                current_limit: v.real(at(CURRENT_LIMIT)),
                regenerative_braking: v.boolean(at(REGENERATIVE_BRAKING)),
            },
            propeller: PropellerParams {
                diameter: v.real(at(PROPELLER_DIAMETER)),
                air_density: v.real(at(AIR_DENSITY)),
            },
        };
        model.validate().map_err(|e| Error::new(e.to_string()))?;
        Ok(model)
    }
}

/// The `sample_period` parameter at `at`, s: an error naming it unless finite and > 0.
pub fn sample_period(v: &Values, at: impl Place) -> Result<f64, Error> {
    let period = v.real(at);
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

/// A quaternion input `(w, x, y, z)`, normalized. A zero quaternion — what a master that
/// starts every connector at 0 sends on its first step (ARCHITECTURE.md §4.8) — reads as the
/// identity with one warning per instance naming the input (`warned` remembers it).
pub fn attitude_input(
    v: &Values,
    input: fmu_export::declare::Var,
    warned: &mut bool,
    log: &fmu_export::Log,
) -> nalgebra::UnitQuaternion<f64> {
    if let Some(q) = quaternion_of(v, input) {
        q
    } else {
        if !*warned {
            log.warning(&format!(
                "input '{}' is the zero quaternion; using the identity attitude",
                input.name
            ));
            *warned = true;
        }
        nalgebra::UnitQuaternion::identity()
    }
}

/// A quaternion state's start value must not be the zero quaternion (it has no attitude to
/// normalize to): the error names the variable.
pub fn nonzero_quaternion_start(v: &Values, state: fmu_export::declare::Var) -> Result<(), Error> {
    let q = v.array::<4>(state);
    if q.iter().map(|x| x * x).sum::<f64>() < 1e-12 {
        return Err(Error::new(format!(
            "start value of '{}' is the zero quaternion: give a unit quaternion (w, x, y, z)",
            state.name
        )));
    }
    Ok(())
}

/// The quaternion input `(w, x, y, z)` normalized, on f64 or dual numbers (its normalization
/// differentiated too); `None` for the zero quaternion, which [`attitude_input`] reads as the
/// identity with a warning.
pub fn quaternion_of<S: fmu_export::Store>(
    v: &S,
    input: fmu_export::declare::Var,
) -> Option<nalgebra::UnitQuaternion<S::Scalar>> {
    use num_dual::DualStruct;
    let [w, x, y, z] = v.array::<4>(input);
    let q = nalgebra::Quaternion::new(w, x, y, z);
    (q.norm().re() > 1e-9).then(|| nalgebra::UnitQuaternion::from_quaternion(q))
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

    /// The vehicle selected at `vehicle` with the air density at `air_density`, validated.
    pub fn vehicle_in_air(
        v: &Values,
        vehicle: impl Place,
        air_density: impl Place,
    ) -> Result<AnnularParams, Error> {
        let mut p = self::vehicle(v.integer(vehicle))?;
        p.air_density = v.real(air_density);
        p.validate().map_err(param_error)?;
        Ok(p)
    }
}
