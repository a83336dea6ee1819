//! Naming the eigenvalues of a linearized vehicle the way flight dynamics does.
//!
//! The eigenvector is first expressed as body-axis perturbations ([`Perturbation`]), because
//! the states are world-frame velocity and a quaternion while the classical modes are defined in
//! body axes (Etkin & Reid, *Dynamics of Flight*, ch. 6 and 8):
//!
//! - body velocity `δv_b = R₀ᵀ δv_w + v_b0 × δθ` (from `v_b = R(q)ᵀ v_w` with
//!   `R = R₀ Exp(δθ)`), given as `δu/V, β = δv/V, α = δw/V` when the airspeed V ≥ 1 m/s, else
//!   in m/s;
//! - the three small body angles `δθ = 2·vec(q₀⁻¹ ⊗ δq)` (roll, pitch, yaw about `x_b, y_b,
//!   z_b`) and the quaternion's norm direction `scalar(q₀⁻¹ ⊗ δq)`;
//! - the body rates `p, q, r`, the position, and the heading `(R₀ δθ)·down`.
//!
//! For the tail-sitter the nose is `x_b` and the wing spans `y_b` (Lu et al. 2023 Fig. 2), so the
//! plane of symmetry is `x_b–z_b`: **longitudinal** is `u, w (α), q, pitch`, **lateral** is
//! `v (β), p, r, roll, yaw`. The same split is applied to the annular wing's body axes, which
//! have no plane of symmetry (the names are then only a hint).
//!
//! Rules, in order, on the squared magnitudes `|·|²` (shares of the total):
//! 1. quaternion norm ≥ ½ → **quaternion norm** (a constraint direction, not a motion);
//! 2. rotor or motor states (names with `rotor` or `motor`) ≥ ½ → **rotor/motor lag**;
//! 3. λ = 0: position dominant → **kinematic (position)**; attitude dominant with the heading
//!    at least half of it → **neutral (heading)**; else **neutral (<group>)**;
//! 4. otherwise, without position (a slow mode's position is just its integrated velocity):
//!    when the rigid-body share is below ½, the mode is named after its dominant state;
//!    longitudinal (share ≥ lateral): `q² + α²` ≥ `u² + pitch²` → **short period** (an
//!    oscillatory pair, or its two real roots when heavily damped), else **phugoid**;
//!    lateral: oscillatory → **dutch roll**; real with `p²` ≥ `roll² + yaw²` and ≥ `β²` →
//!    **roll subsidence**, real with `roll² + yaw²` ≥ `β²` → **spiral**, else **sideslip
//!    subsidence**.
//!
//! At a hover (airspeed below 1 m/s) rule 4 is replaced by gravity's axis: heave subsidence,
//! hover oscillation, translation subsidence, tilt subsidence ([`hover_mode`]).
//!
//! The speed of a mode is not a rule of its own: in an eigenvector the rate is λ times the
//! angle, so a fast real roll mode is rate dominated and a slow one angle dominated.

use nalgebra::{Complex, DVector, Quaternion, UnitQuaternion, Vector3};

/// Where a rigid body's states sit in the state vector, and its state at the operating point.
#[derive(Debug, Clone, PartialEq)]
pub struct RigidBody {
    /// The component prefix of the state names (`"dynamics."`, or empty for one FMU).
    pub prefix: String,
    pub position: Option<[usize; 3]>,
    pub velocity: [usize; 3],
    pub attitude: [usize; 4],
    pub angular_velocity: [usize; 3],
    /// World velocity at the point, m/s.
    pub velocity_world: Vector3<f64>,
    /// Body-to-world attitude at the point.
    pub attitude_q: UnitQuaternion<f64>,
}

impl RigidBody {
    /// The first rigid body among `names` (`<prefix>velocity[1..3]`, `attitude[1..4]`,
    /// `angular_velocity[1..3]`, optionally `position[1..3]`) with its state from `values`.
    pub fn find(names: &[String], values: &[f64]) -> Option<RigidBody> {
        let index = |n: &str| names.iter().position(|s| s == n);
        for name in names {
            let Some(prefix) = name.strip_suffix("attitude[1]") else {
                continue;
            };
            let get = |base: &str, i: usize| index(&format!("{prefix}{base}[{i}]"));
            let three = |base: &str| -> Option<[usize; 3]> {
                Some([get(base, 1)?, get(base, 2)?, get(base, 3)?])
            };
            let (Some(velocity), Some(angular_velocity)) =
                (three("velocity"), three("angular_velocity"))
            else {
                continue;
            };
            let attitude = [1, 2, 3, 4].map(|i| get("attitude", i));
            let Some(attitude) = attitude.iter().copied().collect::<Option<Vec<_>>>() else {
                continue;
            };
            let attitude = [attitude[0], attitude[1], attitude[2], attitude[3]];
            let [w, x, y, z] = attitude.map(|i| values[i]);
            let q = Quaternion::new(w, x, y, z);
            if q.norm() == 0.0 {
                continue;
            }
            return Some(RigidBody {
                prefix: prefix.to_owned(),
                position: three("position"),
                velocity,
                attitude,
                angular_velocity,
                velocity_world: Vector3::from(velocity.map(|i| values[i])),
                attitude_q: UnitQuaternion::from_quaternion(q),
            });
        }
        None
    }

    /// Indices of all its states.
    fn indices(&self) -> Vec<usize> {
        let mut v: Vec<usize> = self.position.map(|p| p.to_vec()).unwrap_or_default();
        v.extend(self.velocity);
        v.extend(self.attitude);
        v.extend(self.angular_velocity);
        v
    }
}

/// Magnitudes of an eigenvector's components in body-axis terms (module docs).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Perturbation {
    /// |δp|, m.
    pub position: f64,
    /// Body velocity along x_b, y_b, z_b: δu/V, β, α when V ≥ 1 m/s, else m/s.
    pub u: f64,
    pub v: f64,
    pub w: f64,
    /// Body rates p, q, r, rad/s.
    pub p: f64,
    pub q: f64,
    pub r: f64,
    /// Small body angles about x_b, y_b, z_b, rad.
    pub roll: f64,
    pub pitch: f64,
    pub yaw: f64,
    /// Rotation about the world vertical, rad.
    pub heading: f64,
    /// The quaternion's norm direction.
    pub quaternion_norm: f64,
    /// Rotor and motor states (root of the sum of squares).
    pub rotor: f64,
    /// Any other state: the largest, with its name.
    pub other: f64,
    pub other_name: Option<String>,
    /// The operating point is a hover (airspeed below 1 m/s): no aerodynamic axes.
    pub hover: bool,
    /// |δv| along the world vertical and in the horizontal plane, m/s.
    pub vertical: f64,
    pub horizontal: f64,
}

/// A complex 3-vector as real and imaginary parts.
type C3 = (Vector3<f64>, Vector3<f64>);

/// The eigenvector `x` (in the order of `names`) as body-axis perturbations of `body` (or, with
/// no rigid body, only rotor and other states).
pub fn perturbation(
    x: &DVector<Complex<f64>>,
    names: &[String],
    body: Option<&RigidBody>,
) -> Perturbation {
    let mut out = Perturbation::default();
    let mut taken = vec![false; x.len()];
    if let Some(b) = body {
        rigid_body_part(x, b, &mut out);
        for i in b.indices() {
            taken[i] = true;
        }
    }
    let mut rotor2 = 0.0;
    for (i, name) in names.iter().enumerate().filter(|(i, _)| !taken[*i]) {
        let m = x[i].norm();
        if is_rotor(name) {
            rotor2 += m * m;
        } else if m > out.other {
            out.other = m;
            out.other_name = Some(name.clone());
        }
    }
    out.rotor = rotor2.sqrt();
    out
}

fn is_rotor(name: &str) -> bool {
    let bare = name.rsplit('.').next().unwrap_or(name);
    bare.contains("rotor") || bare.contains("motor")
}

fn rigid_body_part(x: &DVector<Complex<f64>>, b: &RigidBody, out: &mut Perturbation) {
    let pick3 = |idx: [usize; 3]| -> C3 {
        (
            Vector3::from(idx.map(|i| x[i].re)),
            Vector3::from(idx.map(|i| x[i].im)),
        )
    };
    let norm = |c: &C3| (c.0.norm_squared() + c.1.norm_squared()).sqrt();
    if let Some(p) = b.position {
        out.position = norm(&pick3(p));
    }
    // δθ = 2 vec(q₀⁻¹ ⊗ δq), norm direction = scalar(q₀⁻¹ ⊗ δq), for the real and imaginary parts.
    let q0inv = b.attitude_q.quaternion().conjugate();
    let [w, xi, yj, zk] = b.attitude;
    let part = |f: fn(&Complex<f64>) -> f64| {
        let dq = Quaternion::new(f(&x[w]), f(&x[xi]), f(&x[yj]), f(&x[zk]));
        let e = q0inv * dq;
        (2.0 * e.imag(), e.scalar())
    };
    let (th_re, s_re) = part(|c| c.re);
    let (th_im, s_im) = part(|c| c.im);
    out.quaternion_norm = s_re.hypot(s_im);
    let mag = |re: f64, im: f64| re.hypot(im);
    out.roll = mag(th_re.x, th_im.x);
    out.pitch = mag(th_re.y, th_im.y);
    out.yaw = mag(th_re.z, th_im.z);
    let down = |t: Vector3<f64>| (b.attitude_q * t).z;
    out.heading = mag(down(th_re), down(th_im));
    // δv_b = R₀ᵀ δv_w + v_b0 × δθ.
    let r0t = b.attitude_q.inverse();
    let vb0 = r0t * b.velocity_world;
    let (dv_re, dv_im) = pick3(b.velocity);
    let vb_re = r0t * dv_re + vb0.cross(&th_re);
    let vb_im = r0t * dv_im + vb0.cross(&th_im);
    let speed = vb0.norm();
    let unit = if speed >= 1.0 { speed } else { 1.0 };
    out.hover = speed < 1.0;
    out.vertical = mag(dv_re.z, dv_im.z);
    out.horizontal = (dv_re.xy().norm_squared() + dv_im.xy().norm_squared()).sqrt();
    out.u = mag(vb_re.x, vb_im.x) / unit;
    out.v = mag(vb_re.y, vb_im.y) / unit;
    out.w = mag(vb_re.z, vb_im.z) / unit;
    let (om_re, om_im) = pick3(b.angular_velocity);
    out.p = mag(om_re.x, om_im.x);
    out.q = mag(om_re.y, om_im.y);
    out.r = mag(om_re.z, om_im.z);
}

/// The flight-dynamics name of a mode.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ModeKind {
    ShortPeriod,
    Phugoid,
    RollSubsidence,
    Spiral,
    DutchRoll,
    SideslipSubsidence,
    /// λ = 0 along the position.
    Kinematic,
    /// λ = 0 about the world vertical.
    Heading,
    /// The quaternion's norm direction.
    QuaternionNorm,
    RotorLag,
    /// Hover: vertical velocity (and the rotor speeds that carry it).
    HeaveSubsidence,
    /// Hover: oscillatory horizontal velocity and tilt (the rotorcraft's pendulum mode).
    HoverOscillation,
    /// Hover: real, horizontal velocity.
    TranslationSubsidence,
    /// Hover: real, body rates and angles.
    TiltSubsidence,
    /// λ = 0 along some other group of states.
    Neutral(String),
    /// Dominated by a state outside the rigid body (a wind filter, say).
    Other(String),
}

impl std::fmt::Display for ModeKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModeKind::ShortPeriod => f.write_str("short period"),
            ModeKind::Phugoid => f.write_str("phugoid"),
            ModeKind::RollSubsidence => f.write_str("roll subsidence"),
            ModeKind::Spiral => f.write_str("spiral"),
            ModeKind::DutchRoll => f.write_str("dutch roll"),
            ModeKind::SideslipSubsidence => f.write_str("sideslip subsidence"),
            ModeKind::Kinematic => f.write_str("kinematic (position)"),
            ModeKind::Heading => f.write_str("neutral (heading)"),
            ModeKind::QuaternionNorm => f.write_str("quaternion norm (constraint)"),
            ModeKind::RotorLag => f.write_str("rotor/motor lag"),
            ModeKind::HeaveSubsidence => f.write_str("heave subsidence"),
            ModeKind::HoverOscillation => f.write_str("hover oscillation"),
            ModeKind::TranslationSubsidence => f.write_str("translation subsidence"),
            ModeKind::TiltSubsidence => f.write_str("tilt subsidence"),
            ModeKind::Neutral(what) => write!(f, "neutral ({what})"),
            ModeKind::Other(what) => write!(f, "{what} mode"),
        }
    }
}

/// |λ| below which an eigenvalue is treated as zero (the decomposition snaps clusters at zero
/// to exactly 0).
pub const ZERO_EIGENVALUE: f64 = 1e-9;

/// Classify the mode of eigenvalue `lambda` with body-axis perturbation `d` (rules in the
/// module docs).
pub fn classify(lambda: Complex<f64>, d: &Perturbation) -> ModeKind {
    let sq = |x: f64| x * x;
    let attitude = sq(d.roll) + sq(d.pitch) + sq(d.yaw);
    let lon = sq(d.u) + sq(d.w) + sq(d.q) + sq(d.pitch);
    let lat = sq(d.v) + sq(d.p) + sq(d.r) + sq(d.roll) + sq(d.yaw);
    let (qn, rotor, other, position) = (
        sq(d.quaternion_norm),
        sq(d.rotor),
        sq(d.other),
        sq(d.position),
    );
    let total = lon + lat + qn + rotor + other + position;
    if total == 0.0 {
        return ModeKind::Other("empty".into());
    }
    if qn >= 0.5 * total {
        return ModeKind::QuaternionNorm;
    }
    if rotor >= 0.5 * total {
        return ModeKind::RotorLag;
    }
    let other_name = || d.other_name.clone().unwrap_or_else(|| "other".into());
    if lambda.norm() <= ZERO_EIGENVALUE {
        return zero_mode(d, position, attitude, total, other, other_name);
    }
    if d.hover {
        return hover_mode(lambda, d);
    }
    let rigid = lon + lat;
    if rigid < 0.5 * (rigid + qn + rotor + other) {
        return ModeKind::Other(other_name());
    }
    if lon >= lat {
        if sq(d.q) + sq(d.w) >= sq(d.u) + sq(d.pitch) {
            ModeKind::ShortPeriod
        } else {
            ModeKind::Phugoid
        }
    } else if lambda.im != 0.0 {
        ModeKind::DutchRoll
    } else {
        let angles = sq(d.roll) + sq(d.yaw);
        if sq(d.p) >= angles && sq(d.p) >= sq(d.v) {
            ModeKind::RollSubsidence
        } else if angles >= sq(d.v) {
            ModeKind::Spiral
        } else {
            ModeKind::SideslipSubsidence
        }
    }
}

/// A hovering vehicle has no plane of symmetry to split by, but gravity's axis: **heave
/// subsidence** (vertical velocity, with the rotor speeds that carry it), **hover oscillation**
/// (an oscillatory coupling of horizontal velocity and tilt: the pendulum mode of a rotorcraft
/// in hover, Padfield, *Helicopter Flight Dynamics*, ch. 4), **translation subsidence** (real,
/// horizontal velocity dominant), **tilt subsidence** (real, rates and angles dominant).
fn hover_mode(lambda: Complex<f64>, d: &Perturbation) -> ModeKind {
    let sq = |x: f64| x * x;
    let tilt = sq(d.p) + sq(d.q) + sq(d.r) + sq(d.roll) + sq(d.pitch) + sq(d.yaw);
    if sq(d.vertical) >= sq(d.horizontal) && sq(d.vertical) >= tilt {
        ModeKind::HeaveSubsidence
    } else if lambda.im != 0.0 {
        ModeKind::HoverOscillation
    } else if sq(d.horizontal) >= tilt {
        ModeKind::TranslationSubsidence
    } else {
        ModeKind::TiltSubsidence
    }
}

fn zero_mode(
    d: &Perturbation,
    position: f64,
    attitude: f64,
    total: f64,
    other: f64,
    other_name: impl Fn() -> String,
) -> ModeKind {
    let sq = |x: f64| x * x;
    let velocity = sq(d.u) + sq(d.v) + sq(d.w);
    let rates = sq(d.p) + sq(d.q) + sq(d.r);
    let groups = [position, velocity, attitude, rates, other];
    let largest = groups.iter().copied().fold(0.0, f64::max);
    if position == largest && position >= 0.25 * total {
        ModeKind::Kinematic
    } else if attitude == largest && sq(d.heading) >= 0.5 * attitude {
        ModeKind::Heading
    } else if velocity == largest {
        ModeKind::Neutral("velocity".into())
    } else if attitude == largest {
        ModeKind::Neutral("attitude".into())
    } else if rates == largest {
        ModeKind::Neutral("body rates".into())
    } else if other == largest {
        ModeKind::Neutral(other_name())
    } else {
        ModeKind::Kinematic
    }
}
