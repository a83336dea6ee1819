//! Physical ranges of the model parameters and of the quantities the units exchange.
//!
//! One place for both sides: each model's `validate` accepts exactly these ranges, and each FMU
//! declares them as `min`/`max` in its modelDescription.xml, where the export layer checks every
//! value at set time. The ranges are generous (from a gram-scale micro air vehicle to a
//! tonne-scale aircraft, from the stratosphere to dense cold air), so a real vehicle always
//! fits; what they refuse is what has no physical meaning or would overflow: a strictly
//! positive quantity has a small positive minimum, never 0 or a denormal that a model divides
//! by, and every range is finite, so that squares and products of in-range values stay finite.

use std::ops::RangeInclusive;

/// A closed range of a real quantity, in its SI unit.
pub type Range = RangeInclusive<f64>;

/// Vehicle mass, kg: a 1 g micro air vehicle to a 1 t aircraft.
pub const MASS: Range = 1e-3..=1e3;
/// Principal moment of inertia, kg·m²: 1 g at 1 mm (1e-9) to 1 t at 3 m radius (1e4).
pub const INERTIA: Range = 1e-9..=1e4;
/// Product of inertia, kg·m² (positive definiteness is checked on the whole tensor).
pub const INERTIA_PRODUCT: Range = -1e4..=1e4;
/// One component of the gravity vector, m/s² (Earth 9.81, Jupiter's cloud tops 24.8).
pub const GRAVITY: Range = -100.0..=100.0;
/// Air density, kg/m³: sea level 1.225; 0.01 is ≈ 30 km altitude (Mars' surface 0.02), 5 is
/// four times the densest air on Earth's surface (≈ 1.5 at −50 °C).
pub const AIR_DENSITY: Range = 0.01..=5.0;
/// A reference length of an airframe (span, chord, ring diameter, propeller radius), m.
pub const LENGTH: Range = 1e-3..=100.0;
/// A reference (wing) area, m².
pub const AREA: Range = 1e-6..=1e4;
/// One component of the position of a part (a rotor hub) relative to the centre of mass, m.
pub const OFFSET: Range = -100.0..=100.0;
/// A dimensionless rate-damping derivative (C_lp, C_mq, C_nr), ≤ 0: typical values are −0.05
/// to −1; −100 leaves room for any airframe.
pub const DAMPING_DERIVATIVE: Range = -100.0..=0.0;
/// A factor on a coefficient table (model mismatch), 0 (the force removed) to 10.
pub const COEFFICIENT_SCALE: Range = 0.0..=10.0;
/// A dimensionless aerodynamic coefficient of a fit, or its slope per rad (a flat plate's lift
/// slope is 2π).
pub const COEFFICIENT: Range = -100.0..=100.0;
/// A knot angle of a piecewise fit in α, rad: strictly inside (0, π/2).
pub const KNOT_ANGLE: Range = 1e-6..=(std::f64::consts::FRAC_PI_2 - 1e-6);
/// A constant of a normalized propeller model (Gill & D'Andrea Table 3: |c| ≤ 0.31).
pub const ROTOR_COEFFICIENT: Range = -10.0..=10.0;
/// The static thrust or torque coefficient of a normalized propeller model, > 0 (Table 3:
/// 0.0368 and 0.00483).
pub const STATIC_ROTOR_COEFFICIENT: Range = 1e-6..=10.0;
/// Rotor speed magnitude, rad/s: up to 1e4 (95 000 rpm; small racing props turn at ≤ 5000).
pub const ROTOR_SPEED: Range = 0.0..=1e4;
/// A rotor speed input, rad/s: as [`ROTOR_SPEED`], with the sign an integrator may leave on a
/// stopped rotor.
pub const SIGNED_ROTOR_SPEED: Range = -1e4..=1e4;
/// Rotor speed at full throttle, rad/s: at least 1 (a thrust model divides by it).
pub const MAX_ROTOR_SPEED: Range = 1.0..=1e4;
/// Rotor thrust coefficient k_f of T = k_f ω², N·s²/rad²: a 2 cm propeller ≈ 1e-9, the
/// APC 13×10 4e-5, a 1 m rotor ≈ 1e-2.
pub const THRUST_COEFFICIENT: Range = 1e-10..=1.0;
/// Rotor torque coefficient k_m of Q = k_m ω², N·m·s²/rad² (APC 13×10: 8.6e-7).
pub const TORQUE_COEFFICIENT: Range = 1e-13..=1.0;
/// Motor speed time constant of a first-order lag, s: 1 ms (the Co-Simulation RK4 substep is
/// 1 ms, stable for h/τ ≤ 2.78) to 10 s; real motors take 5–100 ms.
pub const MOTOR_TIME_CONSTANT: Range = 1e-3..=10.0;
/// Axial moment of inertia of one rotor (propeller and motor bell), kg·m² (8 in prop: 1.5e-5).
pub const ROTOR_INERTIA: Range = 1e-8..=1.0;
/// Motor torque / back-EMF constant, N·m/A = V·s/rad (20 000 rpm/V: 4.8e-4; 10 rpm/V: 0.95).
pub const MOTOR_CONSTANT: Range = 1e-4..=10.0;
/// Motor winding resistance, Ω.
pub const MOTOR_RESISTANCE: Range = 1e-4..=100.0;
/// A current that may be zero (a motor's no-load current), A.
pub const CURRENT: Range = 0.0..=1e4;
/// A current limit, A: at least 1 mA (a motor that can turn at all).
pub const CURRENT_LIMIT: Range = 1e-3..=1e4;
/// A total thrust given as a parameter (an initial thrust), N; 0 = none.
pub const THRUST: Range = 0.0..=1e7;
/// Supply (battery) voltage, V: a 1S cell is 3.7 V, large aircraft motors run on ≤ 1000 V.
pub const SUPPLY_VOLTAGE: Range = 0.1..=1e4;
/// Mean wind or gust, per component, m/s: the strongest gust on record is 113 m/s.
pub const WIND: Range = -150.0..=150.0;
/// MIL-F-8785C wind speed at 20 ft, m/s: "severe" is 23.2; 50 is twice that. The turbulence σ
/// is 0.1·W20 and its power ∝ W20², so an unbounded W20 overflows the wind.
pub const TURBULENCE_W20: Range = 0.0..=50.0;
/// Nominal airspeed converting the Dryden spatial spectra to time, m/s (used as ≥ 1).
pub const TURBULENCE_AIRSPEED: Range = 0.0..=1e3;
/// A time instant given as a parameter (a gust onset, a departure time), s: ±31 years.
pub const TIME: Range = -1e9..=1e9;
/// A duration given as a parameter (a gust length, a dwell), s; 0 = none.
pub const DURATION: Range = 0.0..=1e6;
/// A sample period, s: 1 µs to 10 s.
pub const SAMPLE_PERIOD: Range = 1e-6..=10.0;
/// A noise or filter time constant, s, where it must be positive (a model divides by it).
pub const TIME_CONSTANT: Range = 1e-6..=1e3;
/// A filter time constant or correlation time, s, where 0 means "none" (no filter, white
/// noise).
pub const FILTER_TIME_CONSTANT: Range = 0.0..=1e3;
/// A measurement noise standard deviation (m, m/s, rad or rad/s), ≥ 0 (0 = none).
pub const NOISE_STD: Range = 0.0..=1e3;
/// The standard deviation of a noise on a dimensionless aerodynamic coefficient, ≥ 0.
pub const COEFFICIENT_NOISE_STD: Range = 0.0..=10.0;

/// Position, per component of a world NED vector, m: 10 000 km, beyond any local frame.
pub const POSITION: Range = -1e7..=1e7;
/// Velocity (of the vehicle, of the air), per component, m/s: Mach 30.
pub const VELOCITY: Range = -1e4..=1e4;
/// Acceleration, per component, m/s²: 1000 g.
pub const ACCELERATION: Range = -1e4..=1e4;
/// Jerk, snap and higher derivatives of a trajectory, per component, SI.
pub const TRAJECTORY_DERIVATIVE: Range = -1e6..=1e6;
/// Body angular velocity, per component, rad/s (100 revolutions a second is 628).
pub const ANGULAR_VELOCITY: Range = -1e4..=1e4;
/// Body angular acceleration, per component, rad/s².
pub const ANGULAR_ACCELERATION: Range = -1e6..=1e6;
/// One component of an attitude quaternion: a unit quaternion's lie in [−1, 1]; the slack
/// admits an integrator's unnormalized ones (the units normalize), and the bound keeps the norm
/// from overflowing.
pub const QUATERNION: Range = -2.0..=2.0;
/// A heading angle, rad, unwrapped (≈ 160 000 turns either way).
pub const HEADING: Range = -1e6..=1e6;
/// A force on the body, per component, N.
pub const FORCE: Range = -1e7..=1e7;
/// A moment or torque on the body, per component, N·m.
pub const MOMENT: Range = -1e7..=1e7;

/// `Ok` if `value` lies in `range` (so is finite); else the reason, for the model's error
/// (e.g. "must be in [0.001, 1000] kg").
pub fn check(value: f64, range: &Range, unit: &str) -> Result<(), String> {
    if range.contains(&value) {
        Ok(())
    } else {
        Err(format!(
            "must be in [{}, {}]{}{unit}",
            show(*range.start()),
            show(*range.end()),
            if unit.is_empty() { "" } else { " " }
        ))
    }
}

/// A parameter outside its range: the field, the value and why. The error type of the models
/// written since the per-model ones, which it is meant to replace.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("invalid parameter `{field}` = {value}: {reason}")]
pub struct ParameterError {
    /// The parameter's name, as the model (and its FMU variable) spells it.
    pub field: &'static str,
    /// The value given.
    pub value: String,
    /// Why it was refused.
    pub reason: String,
}

/// [`check`] for a named field.
pub fn check_field(
    field: &'static str,
    value: f64,
    range: &Range,
    unit: &str,
) -> Result<(), ParameterError> {
    check(value, range, unit).map_err(|reason| ParameterError {
        field,
        value: value.to_string(),
        reason,
    })
}

/// A bound as people write it: 0.001 and 1000, but 1e-9 and 1e7.
fn show(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn check_names_the_range() {
        assert_eq!(check(2.4, &MASS, "kg"), Ok(()));
        assert_eq!(
            check(0.0, &MASS, "kg"),
            Err("must be in [0.001, 1000] kg".into())
        );
        assert_eq!(
            check(f64::NAN, &INERTIA, "kg·m²"),
            Err("must be in [1e-9, 10000] kg·m²".into())
        );
        assert_eq!(
            check(-2.0, &COEFFICIENT_SCALE, ""),
            Err("must be in [0, 10]".into())
        );
    }
}
