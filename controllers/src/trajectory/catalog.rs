//! The example trajectories of `examples/trajectories/` (Lu et al. §8.3–§8.4 scenarios for
//! "Hong Hu": 2.4 kg, cruise 18 m/s), built here so that a test can check the committed files
//! against their generator (`cargo run -p vtol-controllers --example gen_trajectories`).
//!
//! All fly at 50 m altitude (`z = −50` m, NED) from the origin toward north. Starts from hover
//! carry `initial_body_z` (`z_b^fix`, Lu §4.3.2); starts in level flight toward north carry
//! `[1,0,0]` too, the hover attitude that flight would be entered from (upright), which seeds
//! the sign choice of eq. (16) (`y_b^prev = z_b^fix × up` = east). Kinematic bounds are checked
//! with the proxy `‖v̇ − g‖` for the thrust acceleration (Lu's planner keeps
//! `a_T ∈ [6, 16]` m/s² for windows; aerodynamic lift makes `a_T < ‖v̇ − g‖` in wing-borne
//! flight), see [`summarize`].

use super::{
    CircularArc, FlatOutput, Piece, Trajectory, TrajectoryError, Waypoint, constant_velocity,
    min_snap,
};
use crate::flatness::{Flatness, FlatnessError};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use std::f64::consts::PI;
use vtol_models::honghu::{GRAVITY, MASS};
use vtol_models::tailsitter_aero::TailsitterAero;

/// Altitude of every example, as the NED `z` coordinate, m (50 m above the origin).
pub const ALTITUDE_Z: f64 = -50.0;
/// Hover time before and after the manoeuvre of the trajectories that start at rest, s.
pub const HOVER_HOLD: f64 = 2.0;
/// Straight level flight before and after a turn or loop, s.
pub const STRAIGHT_HOLD: f64 = 2.0;
/// Polynomial-piece sweep used for the arcs, rad (radius error 4e-13·r: 2e-11 m for r = 50 m).
pub const CATALOG_ARC_SWEEP: f64 = PI / 6.0;

/// One example: its file stem, the trajectory, and the circular arcs it contains (absolute
/// start time, arc) so that tests can check radius and speed on them.
#[derive(Clone, Debug)]
pub struct CatalogEntry {
    /// File name without `.json`.
    pub name: &'static str,
    /// The trajectory.
    pub trajectory: Trajectory,
    /// `(absolute start time, arc)` of every circular arc in it.
    pub arcs: Vec<(f64, CircularArc)>,
}

/// Every example, in file order.
pub fn catalog() -> Result<Vec<CatalogEntry>, TrajectoryError> {
    Ok(vec![
        hover()?,
        transition_18ms()?,
        vertical_climb()?,
        vertical_descent()?,
        banked_turn()?,
        inverted_transition()?,
        loop_manoeuvre()?,
        level(5.0)?,
        level(8.0)?,
        level(12.0)?,
        level(15.0)?,
        level(18.0)?,
        level(20.0)?,
        window_single()?,
        window_double()?,
    ])
}

fn origin() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, ALTITUDE_Z)
}

/// `hover.json`: 10 s at rest, `z_b^fix = [1,0,0]`.
pub fn hover() -> Result<CatalogEntry, TrajectoryError> {
    let trajectory = Trajectory::hover(
        origin(),
        0.0,
        10.0,
        Some([1.0, 0.0, 0.0]),
        "Hover 10 s at the origin, 50 m altitude (z = -50 m NED). initial_body_z [1,0,0]: belly \
         toward north.",
    )?;
    Ok(CatalogEntry {
        name: "hover",
        trajectory,
        arcs: vec![],
    })
}

/// Hover → straight level flight toward north at `speed` → hover (Lu Fig. 15, phases I–IV).
///
/// Each transition is the single order-9 piece from rest to `speed` with a, j, s = 0 at both
/// ends over `accel_time`, covering `speed·accel_time/2` (its velocity is then the 7th-order
/// smoothstep, peak acceleration `2.1875·speed/accel_time`). The backward transition is the
/// same over `decel_time`.
#[allow(clippy::too_many_arguments)]
fn straight_transition(
    name: &'static str,
    speed: f64,
    accel_time: f64,
    cruise_time: f64,
    decel_time: f64,
    body_z: [f64; 3],
    description: String,
) -> Result<CatalogEntry, TrajectoryError> {
    let p0 = origin();
    let north = Vector3::x();
    let d = 0.5 * speed * accel_time;
    let t1 = HOVER_HOLD;
    let t2 = t1 + accel_time;
    let t3 = t2 + cruise_time;
    let t4 = t3 + decel_time;
    let t5 = t4 + HOVER_HOLD;
    let cruise_start = p0 + d * north;
    let cruise_end = cruise_start + speed * cruise_time * north;
    let p_end = cruise_end + 0.5 * speed * decel_time * north;
    let mut trajectory = min_snap(&[
        Waypoint::hover(0.0, p0),
        Waypoint::hover(t1, p0),
        Waypoint::from_state(
            t2,
            &FlatOutput::constant_velocity(cruise_start, speed * north),
        ),
        Waypoint::from_state(
            t3,
            &FlatOutput::constant_velocity(cruise_end, speed * north),
        ),
        Waypoint::hover(t4, p_end),
        Waypoint::hover(t5, p_end),
    ])?;
    trajectory.initial_body_z = Some(body_z);
    trajectory.description = description;
    Ok(CatalogEntry {
        name,
        trajectory,
        arcs: vec![],
    })
}

/// `transition_18ms.json`: hover 2 s, forward transition to 18 m/s in 7 s, 6 s cruise at
/// 18 m/s, backward transition 7 s, hover 2 s; level, upright (`z_b^fix = [1,0,0]`).
pub fn transition_18ms() -> Result<CatalogEntry, TrajectoryError> {
    straight_transition(
        "transition_18ms",
        18.0,
        7.0,
        6.0,
        7.0,
        [1.0, 0.0, 0.0],
        "Lu et al. Fig. 15 phases I-IV: hover 2 s at the origin, forward transition toward north \
         to 18 m/s in 7 s (63 m), level cruise at 18 m/s for 6 s (108 m), backward transition \
         to hover in 7 s (63 m), hover 2 s. Altitude 50 m (z = -50 m) throughout. \
         initial_body_z [1,0,0] (belly toward north): upright level flight."
            .into(),
    )
}

/// `inverted_transition.json`: as the forward transition but to 12 m/s in 6 s, 5 s cruise,
/// with `z_b^fix = [-1,0,0]`: inverted level flight (Lu Fig. 14–15, phases V–VII).
pub fn inverted_transition() -> Result<CatalogEntry, TrajectoryError> {
    straight_transition(
        "inverted_transition",
        12.0,
        6.0,
        5.0,
        6.0,
        [-1.0, 0.0, 0.0],
        "Inverted straight line (Lu et al. Fig. 14, 15 phases V-VII): hover 2 s at the origin, \
         transition toward north to 12 m/s in 6 s (36 m), level cruise at 12 m/s for 5 s \
         (60 m), backward transition to hover in 6 s (36 m), hover 2 s. Altitude 50 m \
         throughout. initial_body_z [-1,0,0] (back toward north): pitching over toward north \
         gives inverted flight."
            .into(),
    )
}

/// Hover 2 s → vertical move by `dz` (NED, negative = climb) in `move_time` → hover 2 s.
fn vertical(
    name: &'static str,
    dz: f64,
    move_time: f64,
    description: String,
) -> Result<CatalogEntry, TrajectoryError> {
    let p0 = origin();
    let p1 = p0 + Vector3::new(0.0, 0.0, dz);
    let t1 = HOVER_HOLD;
    let t2 = t1 + move_time;
    let mut trajectory = min_snap(&[
        Waypoint::hover(0.0, p0),
        Waypoint::hover(t1, p0),
        Waypoint::hover(t2, p1),
        Waypoint::hover(t2 + HOVER_HOLD, p1),
    ])?;
    trajectory.initial_body_z = Some([1.0, 0.0, 0.0]);
    trajectory.description = description;
    Ok(CatalogEntry {
        name,
        trajectory,
        arcs: vec![],
    })
}

/// `vertical_climb.json`: hover, climb 10 m in 6 s, hover (v_a ∥ v̇ − g: γ ∈ Γ and
/// `‖v_a‖ < v_min` branches of Algorithm 1).
pub fn vertical_climb() -> Result<CatalogEntry, TrajectoryError> {
    vertical(
        "vertical_climb",
        -10.0,
        6.0,
        "Vertical climb: hover 2 s at 50 m altitude, climb 10 m to 60 m in 6 s (rest to rest, \
         order-9 smoothstep, peak 4.1 m/s), hover 2 s. Velocity parallel to v' - g throughout \
         (Lu §4.3.3, gamma in Gamma). initial_body_z [1,0,0]."
            .into(),
    )
}

/// `vertical_descent.json`: hover, descend 10 m in 6 s, hover.
pub fn vertical_descent() -> Result<CatalogEntry, TrajectoryError> {
    vertical(
        "vertical_descent",
        10.0,
        6.0,
        "Vertical descent: hover 2 s at 50 m altitude, descend 10 m to 40 m in 6 s (rest to \
         rest, order-9 smoothstep, peak 4.1 m/s), hover 2 s. Velocity parallel to v' - g \
         throughout (Lu §4.3.3, gamma in Gamma). initial_body_z [1,0,0]."
            .into(),
    )
}

/// Geometry of a curvature ramp from a straight line into a circle of radius `r` over the arc
/// length `l` (a clothoid, curvature linear in arc length): the circle's tangent point lies
/// `along` ahead of the ramp start and `offset` closer to the centre than the line, and the ramp
/// ends on the circle at the angle `angle = l/(2r)` past the tangent point.
struct Ramp {
    along: f64,
    offset: f64,
    angle: f64,
}

fn clothoid_ramp(r: f64, l: f64) -> Ramp {
    let n = 2000;
    let h = l / n as f64;
    let (mut x, mut y) = (0.0, 0.0);
    for i in 0..=n {
        let s = i as f64 * h;
        let th = s * s / (2.0 * r * l);
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        x += w * th.cos();
        y += w * th.sin();
    }
    x *= h / 3.0;
    y *= h / 3.0;
    let angle = l / (2.0 * r);
    Ramp {
        along: x - r * angle.sin(),
        offset: y - r * (1.0 - angle.cos()),
        angle,
    }
}

/// Straight level line → circle → straight line, all at `speed`:
/// `STRAIGHT_HOLD` s straight along `e_t` from `start`, an order-9 ramp piece of `ramp_time`
/// into the circle of `radius` turning toward `e_n`, the circle for `sweep` of heading (the
/// ramps included), the mirrored ramp out, `STRAIGHT_HOLD` s straight.
///
/// The ramps are Hermite pieces between the line state and the exact circle state placed by
/// the clothoid geometry of the same length, so the ramp's curvature grows smoothly from 0 to
/// `1/radius` (its speed stays within a fraction of a per cent of `speed`).
fn line_circle_line(
    start: Vector3<f64>,
    e_t: Vector3<f64>,
    e_n: Vector3<f64>,
    speed: f64,
    radius: f64,
    sweep: f64,
    ramp_time: f64,
) -> Result<(Vec<Piece>, f64, CircularArc), TrajectoryError> {
    let ramp = clothoid_ramp(radius, speed * ramp_time);
    let p0 = start + speed * STRAIGHT_HOLD * e_t;
    let center = p0 + ramp.along * e_t + (ramp.offset + radius) * e_n;
    let omega = speed / radius;
    let arc_sweep = sweep - 2.0 * ramp.angle;
    let arc = CircularArc {
        center,
        radius,
        u: -e_n,
        v: e_t,
        start_angle: ramp.angle,
        angular_rate: omega,
        duration: arc_sweep / omega,
    };
    // Exit line: tangent to the circle at heading change `sweep`, shifted out like the entry.
    let tangent_point = center + radius * (sweep.cos() * arc.u + sweep.sin() * arc.v);
    let e_t_out = -sweep.sin() * arc.u + sweep.cos() * arc.v;
    let e_n_out = (center - tangent_point) / radius;
    let p1 = tangent_point + ramp.along * e_t_out - ramp.offset * e_n_out;
    let line_in = FlatOutput::constant_velocity(p0, speed * e_t);
    let line_out = FlatOutput::constant_velocity(p1, speed * e_t_out);

    let mut pieces = vec![
        constant_velocity(start, speed * e_t, STRAIGHT_HOLD),
        Piece::hermite(ramp_time, &line_in, &arc.flat_output(0.0)),
    ];
    pieces.extend(arc.pieces(CATALOG_ARC_SWEEP));
    pieces.push(Piece::hermite(
        ramp_time,
        &arc.flat_output(arc.duration),
        &line_out,
    ));
    pieces.push(constant_velocity(p1, speed * e_t_out, STRAIGHT_HOLD));
    Ok((pieces, STRAIGHT_HOLD + ramp_time, arc))
}

/// `banked_turn.json`: level flight north at 12 m/s (already in motion), a level right turn of
/// radius 50 m through 180° of heading (2 s ramps in and out), level flight south.
pub fn banked_turn() -> Result<CatalogEntry, TrajectoryError> {
    let (pieces, arc_start, arc) =
        line_circle_line(origin(), Vector3::x(), Vector3::y(), 12.0, 50.0, PI, 2.0)?;
    let trajectory = Trajectory::new(
        0.0,
        pieces,
        Some([1.0, 0.0, 0.0]),
        "Banked turn (Lu et al. §8.3.2 loiter radius): starts in level flight toward north at \
         12 m/s at the origin, 50 m altitude; 2 s straight, 2 s curvature ramp, right turn of \
         radius 50 m (0.24 rad/s, centripetal 2.88 m/s^2, 152.5 deg), 2 s ramp out, 2 s \
         straight toward south; 180 deg of heading in all, level (z = -50 m) throughout. \
         initial_body_z [1,0,0]: upright (the hover attitude this flight is entered from; y_b east).",
    )?;
    Ok(CatalogEntry {
        name: "banked_turn",
        trajectory,
        arcs: vec![(arc_start, arc)],
    })
}

/// `loop.json`: level flight north at 15 m/s, an inside vertical loop of radius 15 m
/// (Lu §8.4, Fig. 24/29) at constant speed, back to level flight north at 50 m.
pub fn loop_manoeuvre() -> Result<CatalogEntry, TrajectoryError> {
    let up = -Vector3::z();
    let (pieces, arc_start, arc) =
        line_circle_line(origin(), Vector3::x(), up, 15.0, 15.0, 2.0 * PI, 1.5)?;
    let trajectory = Trajectory::new(
        0.0,
        pieces,
        Some([1.0, 0.0, 0.0]),
        "Loop (Lu et al. §8.4, Fig. 24 and 29): starts in level flight toward north at 15 m/s at \
         the origin, 50 m altitude; 2 s straight, 1.5 s pull-up ramp, inside vertical loop of \
         radius 15 m at constant 15 m/s (1 rad/s; top at about 81 m altitude), 1.5 s ramp \
         out, 2 s level flight toward north at 50 m. Peak |v' - g| 23.4 m/s^2 where the arc \
         begins and ends (Lu reports 25.5 m/s^2 for his Loop), 5.2 m/s^2 inverted at the top. initial_body_z [1,0,0]: \
         upright at the start (the hover attitude this flight is entered from; y_b east).",
    )?;
    Ok(CatalogEntry {
        name: "loop",
        trajectory,
        arcs: vec![(arc_start, arc)],
    })
}

/// Forward transition time of the level and loiter examples for cruise speed
/// `speed`: `max(4, 2.1875·speed/4)` s, so that the peak acceleration `2.1875·speed/T` of the
/// order-9 transition piece is at most 4 m/s².
pub fn transition_time(speed: f64) -> f64 {
    (2.1875 * speed / 4.0).max(4.0)
}

/// Backward transition time of the level examples: `max(4, 2.1875·speed/2.5)` s (peak
/// deceleration 2.5 m/s²): drag alone decelerates the Hong Hu by about 4 m/s² at 20 m/s, so
/// with 4 m/s² the reference `a_T` drops below zero there, and with 3 m/s² to 0.4 m/s²,
/// under the MPC's lower bound of 0.5 m/s².
pub fn backward_transition_time(speed: f64) -> f64 {
    (2.1875 * speed / 2.5).max(4.0)
}

/// Level cruise time of the `level_*` examples, s (Lu §8.3.1: 4–5 s of constant velocity).
pub const LEVEL_CRUISE: f64 = 6.0;

/// `level_<V>ms.json`: hover 2 s, forward transition toward north to `speed` in
/// [`transition_time`], [`LEVEL_CRUISE`] s level cruise, backward transition, hover 2 s
/// (Lu §8.3.1, Fig. 15 phases I–IV, the speed set of Fig. 16). Upright, `z_b^fix = [1,0,0]`.
pub fn level(speed: f64) -> Result<CatalogEntry, TrajectoryError> {
    let name = match speed as u32 {
        5 => "level_5ms",
        8 => "level_8ms",
        12 => "level_12ms",
        15 => "level_15ms",
        18 => "level_18ms",
        20 => "level_20ms",
        _ => {
            return Err(TrajectoryError::MinSnap(format!(
                "no level example for {speed} m/s"
            )));
        }
    };
    let t = transition_time(speed);
    let tb = backward_transition_time(speed);
    let d = 0.5 * speed * t;
    let db = 0.5 * speed * tb;
    let cruise = speed * LEVEL_CRUISE;
    straight_transition(
        name,
        speed,
        t,
        LEVEL_CRUISE,
        tb,
        [1.0, 0.0, 0.0],
        format!(
            "Straight-line level flight at {speed} m/s (Lu et al. §8.3.1, Fig. 15 phases I-IV; \
             one of the speeds of Fig. 16): hover 2 s at the origin, forward transition toward \
             north to {speed} m/s in {t} s ({d:.2} m, peak acceleration {a:.2} m/s^2), level \
             cruise at {speed} m/s for {LEVEL_CRUISE} s ({cruise:.0} m), backward transition to \
             hover in {tb} s ({db:.2} m, peak deceleration {b:.2} m/s^2), hover 2 s; {total:.2} \
             m north in {dur:.3} s. Altitude 50 m (z = -50 m) throughout. initial_body_z \
             [1,0,0] (belly toward north): upright level flight.",
            a = 2.1875 * speed / t,
            b = 2.1875 * speed / tb,
            total = d + cruise + db,
            dur = 2.0 * HOVER_HOLD + t + tb + LEVEL_CRUISE,
        ),
    )
}

/// Thrust-acceleration bounds of eq. (64) for the window states, m/s² (Lu §8.2).
pub const WINDOW_THRUST_BOUNDS: (f64, f64) = (6.0, 16.0);

/// The boundary state at a window centre (Lu §8.2, Fig. 9, eq. (63)–(64)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindowState {
    /// Window centre, m (NED).
    pub position: Vector3<f64>,
    /// Traverse velocity `v_t` (normal to the window plane), m/s.
    pub velocity: Vector3<f64>,
    /// `R_t = [x_b y_b z_b]`: `y_b` along the window's long edge, `x_b` at α from `v_t`.
    pub rotation: Matrix3<f64>,
    /// Unit vector along the window's long edge (= `y_b`).
    pub long_edge: Vector3<f64>,
    /// `a_T*` of eq. (64), m/s².
    pub thrust_accel: f64,
    /// `a_t = g + R_t (a_T* e₁ + f_a/m)`, m/s².
    pub acceleration: Vector3<f64>,
}

/// Window state for a window centred at `position` traversed at `velocity` (level), with the
/// window rolled by `roll` about `velocity` (positive: its long edge rolled from the right, the
/// level `y_b`, toward down — right wing low) and the angle of attack `alpha` at the window
/// (`x_b` pitched up from `v_t` about `y_b`). `a_T*` minimises `‖a_t‖` within
/// [`WINDOW_THRUST_BOUNDS`] (64); `f_a` is the Hong Hu model at that attitude and airspeed, no
/// wind.
pub fn window_state(
    position: Vector3<f64>,
    velocity: Vector3<f64>,
    roll: f64,
    alpha: f64,
) -> WindowState {
    let x0 = velocity.normalize();
    let down = Vector3::z();
    let y_level = down.cross(&x0).normalize();
    let z_level = x0.cross(&y_level);
    let (sr, cr) = roll.sin_cos();
    let y_b = cr * y_level + sr * z_level;
    let z0 = x0.cross(&y_b);
    let (sa, ca) = alpha.sin_cos();
    let x_b = ca * x0 - sa * z0;
    let z_b = sa * x0 + ca * z0;
    let rotation = Matrix3::from_columns(&[x_b, y_b, z_b]);
    let attitude =
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(rotation));
    let aero = TailsitterAero::honghu().evaluate(
        &velocity,
        &attitude,
        &Vector3::zeros(),
        &Vector3::zeros(),
    );
    let g = Vector3::new(0.0, 0.0, GRAVITY);
    let f = aero.force_body / MASS;
    let unconstrained = -(rotation.transpose() * g + f).x;
    let thrust_accel = unconstrained.clamp(WINDOW_THRUST_BOUNDS.0, WINDOW_THRUST_BOUNDS.1);
    let acceleration = g + rotation * (thrust_accel * Vector3::x() + f);
    WindowState {
        position,
        velocity,
        rotation,
        long_edge: y_b,
        thrust_accel,
        acceleration,
    }
}

impl WindowState {
    /// The window as an interior min-snap waypoint at `time`: position, velocity and
    /// acceleration fixed, jerk and snap free.
    pub fn waypoint(&self, time: f64) -> Waypoint {
        Waypoint::new(time, self.position)
            .with_velocity(self.velocity)
            .with_acceleration(self.acceleration)
    }
}

/// Hover time at both ends of the window examples, s.
pub const WINDOW_HOVER: f64 = 1.0;
/// Angle of attack at every window, rad (Lu §8.2: θ = 30°).
pub const WINDOW_ALPHA: f64 = 30.0 * PI / 180.0;

/// Single window of `window_single`: roll, speed, centre, time from the start of motion
/// to the window, and from the window to the hover at C, and C.
pub const WINDOW_SINGLE: WindowSpec = WindowSpec {
    roll_deg: 20.0,
    speed: 10.0,
    center: [12.0, 2.0, ALTITUDE_Z],
    time_to: 3.4,
};
/// Time from the window to the hover at C and C of `window_single`.
pub const WINDOW_SINGLE_EXIT: (f64, [f64; 3]) = (3.0, [24.0, 2.0, ALTITUDE_Z]);

/// The windows of `window_double`.
pub const WINDOW_DOUBLE: [WindowSpec; 2] = [
    WindowSpec {
        roll_deg: 20.0,
        speed: 8.0,
        center: [10.0, 0.0, ALTITUDE_Z],
        time_to: 2.2,
    },
    WindowSpec {
        roll_deg: -20.0,
        speed: 8.0,
        center: [21.0, 2.0, ALTITUDE_Z],
        time_to: 1.45,
    },
];
/// Time from the second window to the hover at C and C of `window_double`.
pub const WINDOW_DOUBLE_EXIT: (f64, [f64; 3]) = (3.0, [33.0, 2.0, ALTITUDE_Z]);

/// One window of the window examples: traversed toward north (window plane normal north).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindowSpec {
    /// Window roll φ, deg.
    pub roll_deg: f64,
    /// Traverse speed `‖v_t‖`, m/s.
    pub speed: f64,
    /// Window centre, m (NED).
    pub center: [f64; 3],
    /// Time from the previous waypoint (the start of motion or the previous window), s.
    pub time_to: f64,
}

impl WindowSpec {
    /// The boundary state (eq. (63)–(64)) of this window.
    pub fn state(&self) -> WindowState {
        window_state(
            Vector3::from(self.center),
            self.speed * Vector3::x(),
            self.roll_deg.to_radians(),
            WINDOW_ALPHA,
        )
    }
}

/// Hover → windows → hover at `exit.1`: the min-snap trajectory (order 9, jerk and snap free
/// at the windows), with the absolute time of each window.
fn windows(
    windows: &[WindowSpec],
    exit: (f64, [f64; 3]),
) -> Result<(Trajectory, Vec<f64>), TrajectoryError> {
    let a = origin();
    let c = Vector3::from(exit.1);
    let mut t = WINDOW_HOVER;
    let mut wps = vec![Waypoint::hover(0.0, a), Waypoint::hover(t, a)];
    let mut times = Vec::new();
    for w in windows {
        t += w.time_to;
        wps.push(w.state().waypoint(t));
        times.push(t);
    }
    t += exit.0;
    wps.push(Waypoint::hover(t, c));
    wps.push(Waypoint::hover(t + WINDOW_HOVER, c));
    let mut trajectory = min_snap(&wps)?;
    trajectory.initial_body_z = Some([1.0, 0.0, 0.0]);
    Ok((trajectory, times))
}

/// Absolute times at which the window examples pass their windows, s.
pub fn window_times(name: &str) -> Vec<f64> {
    let specs: &[WindowSpec] = match name {
        "window_single" => &[WINDOW_SINGLE],
        "window_double" => &WINDOW_DOUBLE,
        _ => &[],
    };
    let mut t = WINDOW_HOVER;
    specs
        .iter()
        .map(|w| {
            t += w.time_to;
            t
        })
        .collect()
}

/// `window_single.json`: Lu §8.2, Fig. 9–11. Hover 1 s at A, the window B = (12, 2, −50) m
/// 3.4 s later at 10 m/s north (roll 20°, α = 30°, `a_T* = 6` m/s², the lower bound of (64)),
/// hover at C = (24, 2, −50) m 3 s after B, hover 1 s (8.4 s in all). Hong Hu flatness
/// transform along it (1 ms from hover, no wind): `a_T ∈ [4.79, 15.51]` m/s²,
/// `‖ω‖ ≤ 3.12` rad/s (179°/s); at B α = 30.00°, `y_b` on the long edge (0° error).
pub fn window_single() -> Result<CatalogEntry, TrajectoryError> {
    let (mut trajectory, _) = windows(&[WINDOW_SINGLE], WINDOW_SINGLE_EXIT)?;
    let w = WINDOW_SINGLE.state();
    trajectory.description = format!(
        "SE(3) flight through one narrow window (Lu et al. §8.2, Fig. 9-11): hover 1 s at \
         A = (0, 0, -50) m; min-snap (order 9) to the window centre B = (12, 2, -50) m, \
         reached 3.4 s after the start of motion with v_t = 10 m/s toward north (window plane \
         normal north), window roll 20 deg (body y axis along the long edge, right wing low), \
         alpha = 30 deg (x_b pitched up from v_t), a_T* = {at:.3} m/s^2 by eq. (64) within \
         [6, 16] m/s^2 and a_t = g + R_t (a_T* e1 + f_a/m) = [{ax:.3}, {ay:.3}, {az:.3}] \
         m/s^2 with the Hong Hu aerodynamic force (no wind), jerk and snap free; then 3 s to \
         hover at C = (24, 2, -50) m, hover 1 s. initial_body_z [1,0,0]. {FEAS_SINGLE}",
        at = w.thrust_accel,
        ax = w.acceleration.x,
        ay = w.acceleration.y,
        az = w.acceleration.z,
    );
    Ok(CatalogEntry {
        name: "window_single",
        trajectory,
        arcs: vec![],
    })
}

/// `window_double.json`: Lu §8.2, Fig. 10(b) and 12. Hover 1 s at A, window 1 at
/// (10, 0, −50) m (roll +20°) 2.2 s after the start of motion, window 2 at (21, 2, −50) m
/// (roll −20°) 1.45 s later, both at 8 m/s north with α = 30° and `a_T* = 6` m/s², hover at
/// C = (33, 2, −50) m 3 s later, hover 1 s (8.65 s in all). Lu's windows are ≈1 s apart
/// (≈8 m); at 10 m or closer this planner exceeds `a_T ≤ 16` m/s² or 200°/s, so they are
/// 11 m apart here. Flatness transform along it (1 ms from hover, no wind):
/// `a_T ∈ [4.73, 15.66]` m/s², `‖ω‖ ≤ 3.36` rad/s (193°/s); α = 30.00° at both windows.
pub fn window_double() -> Result<CatalogEntry, TrajectoryError> {
    let (mut trajectory, _) = windows(&WINDOW_DOUBLE, WINDOW_DOUBLE_EXIT)?;
    let [w1, w2] = WINDOW_DOUBLE.map(|w| w.state());
    trajectory.description = format!(
        "SE(3) flight through two consecutive narrow windows (Lu et al. §8.2, Fig. 10(b) and \
         12): hover 1 s at A = (0, 0, -50) m; min-snap (order 9) through window 1 at \
         (10, 0, -50) m, roll +20 deg, 2.2 s after the start of motion, and window 2 at \
         (21, 2, -50) m, roll -20 deg, 1.45 s later (11 m: Lu's windows are about 1 s \
         apart; 10 m or closer exceeds the a_T or rate bounds with these boundary states); both traversed at 8 m/s toward north with \
         alpha = 30 deg, a_T* by eq. (64) within [6, 16] m/s^2 ({at1:.3} and {at2:.3} \
         m/s^2), a_t = g + R_t (a_T* e1 + f_a/m) with the Hong Hu aerodynamic force (no \
         wind), jerk and snap free; then 3 s to hover at C = (33, 2, -50) m, hover 1 s. \
         initial_body_z [1,0,0]. {FEAS_DOUBLE}",
        at1 = w1.thrust_accel,
        at2 = w2.thrust_accel,
    );
    Ok(CatalogEntry {
        name: "window_double",
        trajectory,
        arcs: vec![],
    })
}

/// Feasibility figures of `window_single` (checked by the tests).
const FEAS_SINGLE: &str = "Hong Hu flatness transform (no wind, 1 ms steps from hover): a_T \
     from 4.79 m/s^2 (t = 4.61 s) to 15.51 m/s^2 (t = 5.43 s), |omega| at most 3.12 rad/s \
     (179 deg/s, t = 4.74 s), within [0.5, 16] m/s^2 and 200 deg/s; at the window (t = 4.4 s) \
     alpha = 30.00 deg, roll 20.00 deg, a_T = 6.00 m/s^2.";
/// Feasibility figures of `window_double` (checked by the tests).
const FEAS_DOUBLE: &str = "Hong Hu flatness transform (no wind, 1 ms steps from hover): a_T \
     from 4.73 m/s^2 (t = 4.87 s) to 15.66 m/s^2 (t = 5.74 s), |omega| at most 3.36 rad/s \
     (193 deg/s, t = 3.39 s), within [0.5, 16] m/s^2 and 200 deg/s; at the windows \
     (t = 3.2 s and 4.65 s) alpha = 30.00 deg, roll +20.00 and -20.00 deg, a_T = 6.00 m/s^2.";

/// Range of the flatness transform's inputs along a trajectory (see [`flatness_summary`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlatnessSummary {
    /// Smallest `a_T`, m/s², and when.
    pub min_thrust_accel: (f64, f64),
    /// Largest `a_T`, m/s², and when.
    pub max_thrust_accel: (f64, f64),
    /// Largest `‖ω‖`, rad/s, and when.
    pub max_angular_rate: (f64, f64),
}

/// Steps the Hong Hu flatness transform (no wind) along `trajectory` every `dt` s from its
/// [`Flatness::start_memory`] (the `flatness` unit's start), and reports the range of `a_T` and
/// `‖ω‖`. Errors with the time of the first sample the transform rejects.
pub fn flatness_summary(
    trajectory: &Trajectory,
    dt: f64,
) -> Result<FlatnessSummary, (f64, FlatnessError)> {
    let flat = Flatness::honghu();
    let wind = Vector3::zeros();
    let mut memory = flat.start_memory(trajectory, &wind);
    let t0 = trajectory.start_time;
    let t1 = trajectory.end_time();
    let n = ((t1 - t0) / dt).ceil().max(1.0) as usize;
    let mut s = FlatnessSummary {
        min_thrust_accel: (f64::INFINITY, t0),
        max_thrust_accel: (f64::NEG_INFINITY, t0),
        max_angular_rate: (0.0, t0),
    };
    for i in 0..=n {
        let t = (t0 + i as f64 * dt).min(t1);
        let r = flat
            .transform(&trajectory.evaluate(t), &wind, &mut memory)
            .map_err(|e| (t, e))?;
        if r.thrust_accel < s.min_thrust_accel.0 {
            s.min_thrust_accel = (r.thrust_accel, t);
        }
        if r.thrust_accel > s.max_thrust_accel.0 {
            s.max_thrust_accel = (r.thrust_accel, t);
        }
        let w = r.angular_velocity.norm();
        if w > s.max_angular_rate.0 {
            s.max_angular_rate = (w, t);
        }
    }
    Ok(s)
}

/// Sampled kinematics of a trajectory (for the catalog's report and tests).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KinematicSummary {
    /// `end_time − start_time`, s.
    pub duration: f64,
    /// Largest `‖v‖`, m/s.
    pub max_speed: f64,
    /// Smallest `‖v‖`, m/s.
    pub min_speed: f64,
    /// Largest `‖v̇‖`, m/s².
    pub max_acceleration: f64,
    /// Largest horizontal `‖v̇_xy‖`, m/s².
    pub max_horizontal_acceleration: f64,
    /// Largest `‖v̇ − g‖` (proxy for the thrust acceleration, Lu eq. (35)), m/s².
    pub max_specific_force: f64,
    /// Smallest `‖v̇ − g‖` (Lu eq. (50): must stay away from free fall), m/s².
    pub min_specific_force: f64,
    /// Largest `‖p⁽³⁾‖`, m/s³.
    pub max_jerk: f64,
    /// Largest `‖p⁽⁴⁾‖`, m/s⁴.
    pub max_snap: f64,
}

/// Samples `trajectory` every `dt` s over its span (ends included) with gravity
/// `g = [0, 0, 9.81]` m/s² (ARCHITECTURE.md §3).
pub fn summarize(trajectory: &Trajectory, dt: f64) -> KinematicSummary {
    let g = Vector3::new(0.0, 0.0, GRAVITY);
    let t0 = trajectory.start_time;
    let t1 = trajectory.end_time();
    let n = ((t1 - t0) / dt).ceil().max(1.0) as usize;
    let mut s = KinematicSummary {
        duration: t1 - t0,
        max_speed: 0.0,
        min_speed: f64::INFINITY,
        max_acceleration: 0.0,
        max_horizontal_acceleration: 0.0,
        max_specific_force: 0.0,
        min_specific_force: f64::INFINITY,
        max_jerk: 0.0,
        max_snap: 0.0,
    };
    for i in 0..=n {
        let t = (t0 + i as f64 * dt).min(t1);
        let f = trajectory.evaluate(t);
        let sf = (f.acceleration - g).norm();
        s.max_speed = s.max_speed.max(f.velocity.norm());
        s.min_speed = s.min_speed.min(f.velocity.norm());
        s.max_acceleration = s.max_acceleration.max(f.acceleration.norm());
        s.max_horizontal_acceleration = s
            .max_horizontal_acceleration
            .max(f.acceleration.xy().norm());
        s.max_specific_force = s.max_specific_force.max(sf);
        s.min_specific_force = s.min_specific_force.min(sf);
        s.max_jerk = s.max_jerk.max(f.jerk.norm());
        s.max_snap = s.max_snap.max(f.snap.norm());
    }
    s
}
