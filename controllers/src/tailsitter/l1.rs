//! Lateral guidance of the TECS baseline onto a loiter circle: the L1 guidance law of PX4's
//! fixed-wing position controller (`ECL_L1_Pos_Controller::navigate_loiter`, after Park,
//! Deyst & How 2004), as the PX4 documentation describes it and its parameters
//! `FW_L1_PERIOD` and `FW_L1_DAMPING` mean.
//!
//! With period `T` and damping `ζ`, `ω = 2π/T`, the L1 distance is `L1 = ζ T V_g / π` and the
//! L1 gain `K_L1 = 4 ζ²`. Two lateral accelerations (to the right of the ground track, m/s²)
//! are computed, as PX4 does:
//!
//! - **circle tracking**: `a = dir (ω² e + 2 ζ ω ė + V_t² / max(r/2, d))`, with `d` the
//!   horizontal distance from the centre, `e = d − r` the cross-track error (outside positive),
//!   `ė` the outward velocity, `V_t` the tangential ground speed and `dir` +1 for a clockwise
//!   circle seen from above (a right-hand turn in NED), −1 counter-clockwise;
//! - **capture**: the L1 law pointed at the centre, `a = K_L1 V_g² / L1 · sin η`, `η` the angle
//!   from the ground velocity to the line towards the centre, clamped to ±90°.
//!
//! Outside the circle the capture command is used while it turns harder in the loiter
//! direction than the circle command (PX4's rule), else the circle command. The bank
//! set-point of a coordinated turn is `φ = atan(a / g)`, clamped to `±bank_max` (PX4's
//! `FW_R_LIM`).

use nalgebra::{Vector2, Vector3};
use serde::{Deserialize, Serialize};
use vtol_models::limits::{self, ParameterError, Range};

/// Gains and limits of the L1 loiter guidance.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct L1Params {
    /// L1 period `T`, s (PX4 `FW_L1_PERIOD`; PX4 default 20 s).
    pub period: f64,
    /// L1 damping `ζ` (PX4 `FW_L1_DAMPING`; PX4 default 0.75).
    pub damping: f64,
    /// Largest bank set-point, rad (PX4 `FW_R_LIM`, default 50°).
    pub bank_max: f64,
}

impl Default for L1Params {
    /// Tuned here for the 50 m loiter at 18 m/s (tecs module doc): a period of 8 s gives an L1
    /// distance of 34 m, within the circle; PX4's 20 s (86 m) is sized for larger aircraft
    /// and wider circles. Damping and bank limit are PX4's defaults rounded: 0.75 and 45°,
    /// which leaves 10° above the 33° the 18 m/s, 50 m circle needs.
    fn default() -> Self {
        Self {
            period: 8.0,
            damping: 0.75,
            bank_max: 45f64.to_radians(),
        }
    }
}

impl L1Params {
    /// Range of the period, s.
    pub const PERIOD: Range = 0.1..=1000.0;
    /// Range of the damping.
    pub const DAMPING: Range = 0.1..=2.0;
    /// Range of the bank limit, rad (below 90°, where `tan` diverges).
    pub const BANK_MAX: Range = 0.0..=1.5;

    /// Every field in its range, or the first that is not, by name.
    pub fn validate(&self) -> Result<(), ParameterError> {
        limits::check_field("l1_period", self.period, &Self::PERIOD, "s")?;
        limits::check_field("l1_damping", self.damping, &Self::DAMPING, "")?;
        limits::check_field("bank_max", self.bank_max, &Self::BANK_MAX, "rad")
    }
}

/// A horizontal loiter circle at the altitude of its centre.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Loiter {
    /// Centre, world NED, m; its `z` is the commanded altitude (`h = −z`).
    pub center: Vector3<f64>,
    /// Radius, m.
    pub radius: f64,
    /// +1 clockwise seen from above (right-hand turn), −1 counter-clockwise.
    pub direction: f64,
}

impl Loiter {
    /// Range of the radius, m.
    pub const RADIUS: Range = 1.0..=1e5;

    /// Centre and radius in range, direction ±1; the error names the field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        const CENTER: [&str; 3] = ["center[1]", "center[2]", "center[3]"];
        for (name, c) in CENTER.iter().zip(self.center.iter()) {
            limits::check_field(name, *c, &limits::POSITION, "m")?;
        }
        limits::check_field("radius", self.radius, &Self::RADIUS, "m")?;
        if self.direction == 1.0 || self.direction == -1.0 {
            Ok(())
        } else {
            Err(ParameterError {
                field: "direction",
                value: self.direction.to_string(),
                reason: "must be 1 (clockwise seen from above) or -1".into(),
            })
        }
    }

    /// The point of the circle closest to `position` (horizontally), at the circle's altitude.
    /// At the centre itself, the circle's north point.
    pub fn closest_point(&self, position: &Vector3<f64>) -> Vector3<f64> {
        let out = Vector2::new(position.x - self.center.x, position.y - self.center.y);
        let u = out.try_normalize(1e-9).unwrap_or_else(Vector2::x);
        Vector3::new(
            self.center.x + self.radius * u.x,
            self.center.y + self.radius * u.y,
            self.center.z,
        )
    }
}

/// What the guidance commands at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct L1Command {
    /// Lateral acceleration to the right of the ground track, m/s² (before the bank clamp).
    pub lateral_accel: f64,
    /// Bank set-point `atan(a / g)`, clamped, rad.
    pub bank: f64,
    /// Cross-track error `d − r`, m (outside positive).
    pub cross_track_error: f64,
    /// The circle-tracking law was used (false: capture).
    pub circle_mode: bool,
}

/// The L1 loiter command for a vehicle at `position` with ground velocity `velocity` (NED).
/// `gravity` is `|g|`, m/s².
pub fn loiter(
    params: &L1Params,
    circle: &Loiter,
    position: &Vector3<f64>,
    velocity: &Vector3<f64>,
    gravity: f64,
) -> L1Command {
    let v = Vector2::new(velocity.x, velocity.y);
    let out = Vector2::new(position.x - circle.center.x, position.y - circle.center.y);
    let d = out.norm();
    let u = out.try_normalize(1e-9).unwrap_or_else(Vector2::x);
    let speed = v.norm().max(0.1);
    let omega = 2.0 * std::f64::consts::PI / params.period;
    let dir = circle.direction;
    // Circle tracking: PD on the cross-track error plus the centripetal acceleration.
    let e = d - circle.radius;
    let e_dot = v.dot(&u);
    let v_t = cross(&u, &v);
    let centripetal = v_t * v_t / (0.5 * circle.radius).max(d);
    let a_circle = dir * (omega * omega * e + 2.0 * params.damping * omega * e_dot + centripetal);
    // Capture: L1 towards the centre.
    let l1_distance = params.damping * params.period * speed / std::f64::consts::PI;
    let k_l1 = 4.0 * params.damping * params.damping;
    let eta = cross(&v, &(-u)).atan2(v.dot(&(-u)));
    let eta = eta.clamp(-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2);
    let a_center = k_l1 * speed * speed / l1_distance * eta.sin();
    let capture = e > 0.0 && dir * a_center > dir * a_circle;
    let lateral_accel = if capture { a_center } else { a_circle };
    let bank = (lateral_accel / gravity)
        .atan()
        .clamp(-params.bank_max, params.bank_max);
    L1Command {
        lateral_accel,
        bank,
        cross_track_error: e,
        circle_mode: !capture,
    }
}

/// `a × b` of horizontal NED vectors, positive when `b` is to the right of `a` (clockwise
/// seen from above).
fn cross(a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}
