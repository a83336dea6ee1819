//! Directional derivatives of the seven physical units' maps (state + input → state derivative
//! and outputs), as the FMU layer will form them with one forward-mode dual-number pass.
//!
//! Each map below mirrors the `evaluate` of its unit under `fmu/units/` twice: once on the f64
//! API the unit calls today, and once on the generic (`DualScalar`) functions. The tests check
//!
//! 1. that the f64 outputs are bit-for-bit those of the code before the generic rewrite (digests
//!    recorded from that code, over random points and the edge cases: zero airspeed, clamped
//!    commands, stopped rotors, the zero quaternion);
//! 2. that the generic functions at `T = f64` give the f64 API's outputs bit for bit;
//! 3. that the dual-number Jacobian columns agree with central finite differences at 100
//!    random points per map.

use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector4};
use num_dual::Dual64;
use rand::Rng;
use rand_pcg::Pcg64;
use vtol_models::annular::{self, AnnularInput, AnnularParams, AnnularState, WingCoefficientNoise};
use vtol_models::dual::{self, DualScalar};
use vtol_models::honghu;
use vtol_models::jacobian::jacobian;
use vtol_models::propulsion::{self, PropulsionModel};
use vtol_models::rigid_body::{self, BodyWrench, RigidBodyParams};
use vtol_models::tailsitter_aero::TailsitterAero;
use vtol_models::wind::{W20_MODERATE, WindField, WindParams};

// ---------------------------------------------------------------------------------------------
// Sampling
// ---------------------------------------------------------------------------------------------

fn rng(stream: u128) -> Pcg64 {
    Pcg64::new(0x5eed_d1a1_5eed_d1a1_5eed_d1a1_5eed_d1a1, stream)
}

fn uniform(r: &mut Pcg64, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * r.random::<f64>()
}

fn push_uniform(x: &mut Vec<f64>, r: &mut Pcg64, n: usize, lo: f64, hi: f64) {
    for _ in 0..n {
        x.push(uniform(r, lo, hi));
    }
}

/// A raw (not unit) attitude quaternion: random direction, norm in [0.5, 1.5], as an ODE
/// solver or a connected unit may hand it over.
fn push_quaternion(x: &mut Vec<f64>, r: &mut Pcg64) {
    let q: [f64; 4] = std::array::from_fn(|_| uniform(r, -1.0, 1.0));
    let n = q.iter().map(|v| v * v).sum::<f64>().sqrt().max(0.1);
    let s = uniform(r, 0.5, 1.5) / n;
    x.extend(q.iter().map(|v| v * s));
}

/// The FMU layer's reading of an attitude input (`unit_params::attitude_input`): normalised,
/// the identity below a norm of 1e-9.
fn attitude_input(q: &[f64]) -> UnitQuaternion<f64> {
    let q = Quaternion::new(q[0], q[1], q[2], q[3]);
    if q.norm() > 1e-9 {
        UnitQuaternion::from_quaternion(q)
    } else {
        UnitQuaternion::identity()
    }
}

fn v3(x: &[f64]) -> Vector3<f64> {
    Vector3::new(x[0], x[1], x[2])
}

// ---------------------------------------------------------------------------------------------
// The maps on the f64 API (what the units call today)
// ---------------------------------------------------------------------------------------------

fn rigid_body_params() -> RigidBodyParams {
    RigidBodyParams {
        mass: honghu::MASS,
        inertia: honghu::inertia(),
        gravity: Vector3::new(0.0, 0.0, honghu::GRAVITY),
    }
}

/// `tailsitter_dynamics`: x(13) = p v q ω, u(10) = thrust, torque, aero force, aero moment →
/// der(x)(13), specific force(3).
fn tailsitter_dynamics_f64(p: &RigidBodyParams, x: &[f64]) -> Vec<f64> {
    let s: [f64; 13] = x[..13].try_into().unwrap();
    let u = BodyWrench {
        thrust: x[13],
        torque: v3(&x[14..]),
        aero_force: v3(&x[17..]),
        aero_moment: v3(&x[20..]),
    };
    let mut out = rigid_body::derivatives(p, &s, &u).to_vec();
    out.extend(rigid_body::specific_force(p, &u).iter());
    out
}

fn sample_tailsitter_dynamics(r: &mut Pcg64) -> Vec<f64> {
    let mut x = Vec::new();
    push_uniform(&mut x, r, 3, -100.0, 100.0);
    push_uniform(&mut x, r, 3, -30.0, 30.0);
    push_quaternion(&mut x, r);
    push_uniform(&mut x, r, 3, -5.0, 5.0);
    x.push(uniform(r, 0.0, 60.0));
    push_uniform(&mut x, r, 3, -3.0, 3.0);
    push_uniform(&mut x, r, 3, -20.0, 20.0);
    push_uniform(&mut x, r, 3, -2.0, 2.0);
    x
}

/// `tailsitter_aero`: velocity(3), attitude(4), angular velocity(3), wind(3) → aero force(3),
/// moment(3), airspeed, angle of attack, sideslip.
fn tailsitter_aero_f64(m: &TailsitterAero, x: &[f64]) -> Vec<f64> {
    let out = m.evaluate(
        &v3(x),
        &attitude_input(&x[3..7]),
        &v3(&x[7..]),
        &v3(&x[10..]),
    );
    let mut y: Vec<f64> = out
        .force_body
        .iter()
        .chain(out.moment_body.iter())
        .copied()
        .collect();
    y.extend([out.air.airspeed, out.air.angle_of_attack, out.air.sideslip]);
    y
}

fn sample_tailsitter_aero(r: &mut Pcg64) -> Vec<f64> {
    let mut x = Vec::new();
    push_uniform(&mut x, r, 3, -30.0, 30.0);
    push_quaternion(&mut x, r);
    push_uniform(&mut x, r, 3, -5.0, 5.0);
    push_uniform(&mut x, r, 3, -10.0, 10.0);
    x
}

/// `tailsitter_propulsion`: rotor speed(4), motor command(4), velocity(3), wind(3),
/// attitude(4) → der(rotor speed)(4), thrust, torque(3), rotor thrust(4), rotor torque(4),
/// advance ratio(4), motor current(4), axial airspeed.
fn tailsitter_propulsion_f64(m: &PropulsionModel, x: &[f64]) -> Vec<f64> {
    let speed: [f64; 4] = x[..4].try_into().unwrap();
    let command: [f64; 4] = x[4..8].try_into().unwrap();
    let v_axial =
        propulsion::axial_airspeed(&attitude_input(&x[14..18]), &v3(&x[8..]), &v3(&x[11..]));
    let out = m.evaluate(&speed, &command, v_axial);
    let mut y = out.acceleration.to_vec();
    y.push(out.thrust);
    y.extend(out.torque.iter());
    for a in [
        out.rotor_thrust,
        out.rotor_torque,
        out.advance_ratio,
        out.current,
    ] {
        y.extend(a);
    }
    y.push(v_axial);
    y
}

fn sample_tailsitter_propulsion(r: &mut Pcg64) -> Vec<f64> {
    let mut x = Vec::new();
    push_uniform(&mut x, r, 4, 50.0, 900.0);
    push_uniform(&mut x, r, 4, 0.02, 0.98);
    push_uniform(&mut x, r, 3, -30.0, 30.0);
    push_uniform(&mut x, r, 3, -10.0, 10.0);
    push_quaternion(&mut x, r);
    x
}

fn wind_field() -> WindField {
    WindField::new(&WindParams {
        mean_wind: Vector3::new(4.0, -3.0, 0.5),
        turbulence_w20: W20_MODERATE,
        turbulence_airspeed: 12.0,
        seed: 7,
        components: 64,
        gust_amplitude: Vector3::new(2.0, 1.0, -0.5),
        gust_start: 3.0,
        gust_duration: 4.0,
    })
    .unwrap()
}

/// `wind`: position(3), time → wind(3). Time is not a variable of the directional
/// derivatives; it is part of the sample.
fn wind_f64(f: &WindField, x: &[f64]) -> Vec<f64> {
    f.velocity(x[3], &v3(x)).iter().copied().collect()
}

fn sample_wind(r: &mut Pcg64) -> Vec<f64> {
    let mut x = Vec::new();
    push_uniform(&mut x, r, 2, -500.0, 500.0);
    // Altitude 4 m … 290 m: inside the [10, 1000] ft law.
    x.push(uniform(r, -290.0, -4.0));
    x.push(uniform(r, 0.0, 20.0));
    x
}

/// `annular_dynamics`: x(17) = p v q ω w, u = voltage(4), force(3), moment(3), rotor
/// torque(4), wing force(3), wing moment(3) → der(x)(17), tilt.
fn annular_dynamics_f64(p: &AnnularParams, x: &[f64]) -> Vec<f64> {
    let s_raw: [f64; 17] = x[..17].try_into().unwrap();
    let u = &x[17..];
    let input = AnnularInput {
        motor_input: Vector4::new(u[0], u[1], u[2], u[3]),
        force_body: v3(&u[4..]) + v3(&u[14..]),
        moment_body: v3(&u[7..]) + v3(&u[17..]),
        rotor_torque: Vector4::new(u[10], u[11], u[12], u[13]),
    };
    let s = AnnularState::from_array(&s_raw);
    let mut d = annular::derivatives(p, &s, &input);
    d.attitude =
        Quaternion::new(x[6], x[7], x[8], x[9]) * Quaternion::from_imag(s.angular_velocity) * 0.5;
    let mut y = d.to_array().to_vec();
    let k_b = s.attitude.transform_vector(&Vector3::z());
    y.push((-k_b.z).clamp(-1.0, 1.0).acos());
    y
}

fn sample_annular_dynamics(r: &mut Pcg64) -> Vec<f64> {
    let mut x = Vec::new();
    push_uniform(&mut x, r, 3, -100.0, 100.0);
    push_uniform(&mut x, r, 3, -20.0, 20.0);
    push_quaternion(&mut x, r);
    push_uniform(&mut x, r, 3, -5.0, 5.0);
    push_uniform(&mut x, r, 4, 100.0, 1100.0);
    push_uniform(&mut x, r, 4, 0.2, 10.9);
    push_uniform(&mut x, r, 3, -10.0, 10.0);
    push_uniform(&mut x, r, 3, -1.0, 1.0);
    push_uniform(&mut x, r, 4, -0.01, 0.05);
    push_uniform(&mut x, r, 3, -5.0, 5.0);
    push_uniform(&mut x, r, 3, -0.5, 0.5);
    x
}

/// `annular_wing_aero`: velocity(3), wind(3), attitude(4) → force(3), moment(3), airspeed,
/// angle of attack, lift, drag and moment coefficients. The coefficient noise is a sampled
/// (discrete) state, held: a constant of the map.
fn annular_wing_f64(p: &AnnularParams, noise: &WingCoefficientNoise, x: &[f64]) -> Vec<f64> {
    let attitude = attitude_input(&x[6..10]);
    let air = attitude.inverse_transform_vector(&(v3(&x[3..]) - v3(x)));
    let loads = annular::wing_loads(p, air, noise);
    let mean = annular::coefficients(&p.wing, loads.angle_of_attack);
    let mut y: Vec<f64> = loads
        .force_body
        .iter()
        .chain(loads.moment_body.iter())
        .copied()
        .collect();
    y.extend([
        air.norm(),
        loads.angle_of_attack,
        mean.lift + noise.lift,
        mean.drag + noise.drag,
        mean.moment + noise.moment,
    ]);
    y
}

fn sample_annular_wing(r: &mut Pcg64) -> Vec<f64> {
    let mut x = Vec::new();
    push_uniform(&mut x, r, 3, -20.0, 20.0);
    push_uniform(&mut x, r, 3, -8.0, 8.0);
    push_quaternion(&mut x, r);
    x
}

/// `annular_propellers`: velocity(3), wind(3), attitude(4), angular velocity(3), rotor
/// speed(4) → force(3), moment(3), thrust(4), drag torque(4).
fn annular_propellers_f64(p: &AnnularParams, x: &[f64]) -> Vec<f64> {
    let attitude = attitude_input(&x[6..10]);
    let air = attitude.inverse_transform_vector(&(v3(&x[3..]) - v3(x)));
    let omega = v3(&x[10..]);
    let (mut force, mut moment) = (Vector3::zeros(), Vector3::zeros());
    let (mut thrust, mut torque) = ([0.0; 4], [0.0; 4]);
    for i in 0..4 {
        let l = annular::rotor_loads(p, i, x[13 + i], air, omega);
        force += l.force_body;
        moment += l.moment_body;
        thrust[i] = l.thrust;
        torque[i] = l.drag_torque;
    }
    let mut y: Vec<f64> = force.iter().chain(moment.iter()).copied().collect();
    y.extend(thrust);
    y.extend(torque);
    y
}

fn sample_annular_propellers(r: &mut Pcg64) -> Vec<f64> {
    let mut x = Vec::new();
    push_uniform(&mut x, r, 3, -20.0, 20.0);
    push_uniform(&mut x, r, 3, -8.0, 8.0);
    push_quaternion(&mut x, r);
    push_uniform(&mut x, r, 3, -5.0, 5.0);
    push_uniform(&mut x, r, 4, 100.0, 1100.0);
    x
}

// ---------------------------------------------------------------------------------------------
// Bit identity of the f64 outputs
// ---------------------------------------------------------------------------------------------

/// FNV-1a over the bits of every output.
fn digest(outputs: impl IntoIterator<Item = Vec<f64>>) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut dump = String::new();
    for y in outputs {
        dump.push_str(&format!(
            "{:?}\n",
            y.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
        ));
        for v in y {
            for b in v.to_bits().to_le_bytes() {
                h ^= u64::from(b);
                h = h.wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
    h
}

/// Random points plus edge cases: the sampler's points with entries overwritten by `edges`
/// (index, value) lists, one list per extra point.
fn golden_points(
    stream: u128,
    n: usize,
    sample: fn(&mut Pcg64) -> Vec<f64>,
    edges: &[&[(usize, f64)]],
) -> Vec<Vec<f64>> {
    let mut r = rng(stream);
    let mut pts: Vec<Vec<f64>> = (0..n).map(|_| sample(&mut r)).collect();
    for e in edges {
        let mut x = sample(&mut r);
        for &(i, v) in *e {
            x[i] = v;
        }
        pts.push(x);
    }
    pts
}

/// Hover in still air for the velocity/wind maps: velocity = wind (indices `v`, `w`).
fn still_air(v: usize, w: usize) -> Vec<(usize, f64)> {
    (0..3)
        .flat_map(|k| [(v + k, 1.25 * k as f64), (w + k, 1.25 * k as f64)])
        .collect()
}

struct Golden {
    name: &'static str,
    digest: u64,
}

fn golden_digests() -> Vec<Golden> {
    let rb = rigid_body_params();
    let aero = TailsitterAero::honghu();
    let mp = PropulsionModel::honghu();
    let ideal = PropulsionModel::honghu_ideal(0.03);
    let wf = wind_field();
    let white = AnnularParams::white();
    let mut blue = AnnularParams::blue();
    blue.exact_rotor_inflow = true;
    let noise = WingCoefficientNoise {
        lift: 0.021,
        drag: -0.013,
        moment: 0.007,
    };
    let zero_q: &[(usize, f64)] = &[(6, 0.0), (7, 0.0), (8, 0.0), (9, 0.0)];
    let calm = still_air(0, 10);
    let tiny: Vec<(usize, f64)> = (0..3)
        .map(|k| (k, 1e-4 * k as f64))
        .chain((10..13).map(|k| (k, 0.0)))
        .collect();
    let zero_q_aero: &[(usize, f64)] = &[(3, 0.0), (4, 0.0), (5, 0.0), (6, 0.0)];
    let prop_edges: &[&[(usize, f64)]] = &[
        &[
            (0, 0.0),
            (1, -40.0),
            (2, 1e-9),
            (4, -0.3),
            (5, 1.7),
            (6, f64::NAN),
            (8, 0.0),
            (9, 0.0),
            (10, 0.0),
            (11, 0.0),
            (12, 0.0),
            (13, 0.0),
        ],
        &[
            (0, 0.0),
            (1, 3.0),
            (8, 40.0),
            (11, -10.0),
            (14, 1.0),
            (15, 0.0),
            (16, 0.0),
            (17, 0.0),
        ],
        &[
            (4, 0.0),
            (5, 1.0),
            (8, -25.0),
            (14, 1.0),
            (15, 0.0),
            (16, 0.0),
            (17, 0.0),
        ],
    ];
    let calm_annular = still_air(0, 3);
    let axial: &[(usize, f64)] = &[
        (0, 0.0),
        (1, 0.0),
        (2, 5.0),
        (3, 0.0),
        (4, 0.0),
        (5, 0.0),
        (6, 1.0),
        (7, 0.0),
        (8, 0.0),
        (9, 0.0),
    ];
    let edgewise: &[(usize, f64)] = &[
        (0, 3.0),
        (1, 4.0),
        (2, 0.0),
        (3, 0.0),
        (4, 0.0),
        (5, 0.0),
        (6, 1.0),
        (7, 0.0),
        (8, 0.0),
        (9, 0.0),
    ];
    let stopped: &[(usize, f64)] = &[(13, 0.0), (14, -50.0), (15, 0.0), (16, 1e-12)];
    let volts: &[(usize, f64)] = &[
        (17, -1.0),
        (18, 20.0),
        (19, f64::NAN),
        (20, 11.1),
        (13, 0.0),
    ];
    let hover_q: &[(usize, f64)] = &[(6, 0.0), (7, 1.0), (8, 0.0), (9, 0.0)];
    let n = 300;
    let mut out = vec![
        Golden {
            name: "tailsitter_dynamics",
            digest: digest(
                golden_points(1, n, sample_tailsitter_dynamics, &[zero_q])
                    .iter()
                    .map(|x| tailsitter_dynamics_f64(&rb, x)),
            ),
        },
        Golden {
            name: "tailsitter_aero",
            digest: digest(
                golden_points(2, n, sample_tailsitter_aero, &[&calm, &tiny, zero_q_aero])
                    .iter()
                    .map(|x| tailsitter_aero_f64(&aero, x)),
            ),
        },
    ];
    for (name, m, stream) in [
        ("tailsitter_propulsion", &mp, 3),
        ("tailsitter_propulsion_ideal", &ideal, 4),
    ] {
        out.push(Golden {
            name,
            digest: digest(
                golden_points(stream, n, sample_tailsitter_propulsion, prop_edges)
                    .iter()
                    .map(|x| tailsitter_propulsion_f64(m, x)),
            ),
        });
    }
    out.push(Golden {
        name: "wind",
        digest: digest(
            golden_points(
                5,
                n,
                sample_wind,
                &[
                    &[(2, 1.0)],
                    &[(2, -2000.0)],
                    &[(2, f64::NAN)],
                    &[(3, 3.0)],
                    &[(3, 7.0)],
                ],
            )
            .iter()
            .map(|x| wind_f64(&wf, x)),
        ),
    });
    for (name, p, stream) in [
        ("annular_dynamics", &white, 6),
        ("annular_dynamics_blue", &blue, 7),
    ] {
        out.push(Golden {
            name,
            digest: digest(
                golden_points(
                    stream,
                    n,
                    sample_annular_dynamics,
                    &[zero_q, stopped, volts, hover_q],
                )
                .iter()
                .map(|x| annular_dynamics_f64(p, x)),
            ),
        });
    }
    for (name, p, stream) in [
        ("annular_wing_aero", &white, 8),
        ("annular_wing_aero_blue", &blue, 9),
    ] {
        out.push(Golden {
            name,
            digest: digest(
                golden_points(
                    stream,
                    n,
                    sample_annular_wing,
                    &[&calm_annular, axial, edgewise],
                )
                .iter()
                .map(|x| annular_wing_f64(p, &noise, x)),
            ),
        });
    }
    for (name, p, stream) in [
        ("annular_propellers", &white, 10),
        ("annular_propellers_exact_inflow", &blue, 11),
    ] {
        out.push(Golden {
            name,
            digest: digest(
                golden_points(
                    stream,
                    n,
                    sample_annular_propellers,
                    &[&calm_annular, axial, edgewise, stopped],
                )
                .iter()
                .map(|x| annular_propellers_f64(p, x)),
            ),
        });
    }
    out
}

/// Digests of the f64 outputs recorded from the code before the generic rewrite.
const RECORDED: &[(&str, u64)] = &[
    ("tailsitter_dynamics", 0x79ae87fd5aeca9ea),
    ("tailsitter_aero", 0x12b96f071759ab98),
    ("tailsitter_propulsion", 0x5c566be780690b72),
    ("tailsitter_propulsion_ideal", 0x94f93fd58aff94c0),
    ("wind", 0x15e99ef1a2c50061),
    ("annular_dynamics", 0x2f5d45aacda26b77),
    ("annular_dynamics_blue", 0xab0b741333ff1958),
    ("annular_wing_aero", 0x0e7d55448c0411e9),
    ("annular_wing_aero_blue", 0x5bc3c02e7ccb9cad),
    ("annular_propellers", 0x38304e18ebe0492e),
    ("annular_propellers_exact_inflow", 0x90f85806d8ed5d11),
];

#[test]
fn f64_outputs_are_bit_identical_to_the_recorded_ones() {
    let got = golden_digests();
    for g in &got {
        println!("(\"{}\", 0x{:016x}),", g.name, g.digest);
    }
    for (name, d) in RECORDED {
        let g = got.iter().find(|g| g.name == *name).expect("map recorded");
        assert_eq!(g.digest, *d, "{name}: f64 outputs changed");
    }
    assert_eq!(RECORDED.len(), got.len());
}

// ---------------------------------------------------------------------------------------------
// The same maps on the generic functions
// ---------------------------------------------------------------------------------------------

fn gv3<T: DualScalar>(x: &[T]) -> Vector3<T> {
    Vector3::new(x[0], x[1], x[2])
}

fn arr<T: DualScalar, const N: usize>(x: &[T]) -> [T; N] {
    std::array::from_fn(|i| x[i])
}

/// `attitude_input` in any scalar (the same operations at `T = f64`).
fn attitude_input_generic<T: DualScalar>(q: &[T]) -> UnitQuaternion<T> {
    let q = Quaternion::new(q[0], q[1], q[2], q[3]);
    if q.norm().re() > 1e-9 {
        UnitQuaternion::from_quaternion(q)
    } else {
        UnitQuaternion::identity()
    }
}

fn tailsitter_dynamics_generic<T: DualScalar>(p: &RigidBodyParams, x: &[T]) -> Vec<T> {
    let u: [T; 10] = arr(&x[13..]);
    let mut y = rigid_body::derivatives_generic(p, &arr(x), &u).to_vec();
    y.extend(rigid_body::specific_force_generic(p, &u).iter());
    y
}

fn tailsitter_aero_generic<T: DualScalar>(m: &TailsitterAero, x: &[T]) -> Vec<T> {
    let att = attitude_input_generic(&x[3..7]);
    let out = m.evaluate_generic(&gv3(x), &att, &gv3(&x[7..]), &gv3(&x[10..]));
    let mut y: Vec<T> = out
        .force_body
        .iter()
        .chain(out.moment_body.iter())
        .copied()
        .collect();
    y.extend([out.air.airspeed, out.air.angle_of_attack, out.air.sideslip]);
    y
}

fn tailsitter_propulsion_generic<T: DualScalar>(m: &PropulsionModel, x: &[T]) -> Vec<T> {
    let att = attitude_input_generic(&x[14..18]);
    let v_axial = propulsion::axial_airspeed_generic(&att, &gv3(&x[8..]), &gv3(&x[11..]));
    let out = m.evaluate_generic(&arr(x), &arr(&x[4..]), v_axial);
    let mut y = out.acceleration.to_vec();
    y.push(out.thrust);
    y.extend(out.torque.iter());
    for a in [
        out.rotor_thrust,
        out.rotor_torque,
        out.advance_ratio,
        out.current,
    ] {
        y.extend(a);
    }
    y.push(v_axial);
    y
}

fn wind_generic<T: DualScalar>(f: &WindField, x: &[T]) -> Vec<T> {
    f.velocity_generic(x[3].re(), &gv3(x))
        .iter()
        .copied()
        .collect()
}

fn annular_dynamics_generic<T: DualScalar>(p: &AnnularParams, x: &[T]) -> Vec<T> {
    let u = &x[17..];
    let input: [T; 14] = std::array::from_fn(|k| match k {
        0..4 => u[k],
        4..10 => u[k] + u[k + 10],
        _ => u[k],
    });
    let mut y = annular::derivatives_generic(p, &arr(x), &input).to_vec();
    let q = Quaternion::new(x[6], x[7], x[8], x[9]);
    let n = q.norm();
    let att = if n.re() > 0.0 && n.re().is_finite() {
        UnitQuaternion::new_unchecked(q / n)
    } else {
        UnitQuaternion::identity()
    };
    y.push(annular::dynamics::tilt_generic(&att));
    y
}

fn annular_wing_generic<T: DualScalar>(
    p: &AnnularParams,
    noise: &WingCoefficientNoise,
    x: &[T],
) -> Vec<T> {
    let att = attitude_input_generic(&x[6..10]);
    let air = att.inverse_transform_vector(&(gv3(&x[3..]) - gv3(x)));
    let loads = annular::wing::wing_loads_generic(p, air, noise);
    let mean = annular::wing::coefficients_generic(&p.wing, loads.angle_of_attack);
    let mut y: Vec<T> = loads
        .force_body
        .iter()
        .chain(loads.moment_body.iter())
        .copied()
        .collect();
    y.extend([
        dual::norm(&air),
        loads.angle_of_attack,
        mean.lift + noise.lift,
        mean.drag + noise.drag,
        mean.moment + noise.moment,
    ]);
    y
}

fn annular_propellers_generic<T: DualScalar>(p: &AnnularParams, x: &[T]) -> Vec<T> {
    let att = attitude_input_generic(&x[6..10]);
    let air = att.inverse_transform_vector(&(gv3(&x[3..]) - gv3(x)));
    let omega = gv3(&x[10..]);
    let (mut force, mut moment) = (Vector3::zeros(), Vector3::zeros());
    let (mut thrust, mut torque) = ([T::zero(); 4], [T::zero(); 4]);
    for i in 0..4 {
        let l = annular::propeller::rotor_loads_generic(p, i, x[13 + i], air, omega);
        force += l.force_body;
        moment += l.moment_body;
        thrust[i] = l.thrust;
        torque[i] = l.drag_torque;
    }
    let mut y: Vec<T> = force.iter().chain(moment.iter()).copied().collect();
    y.extend(thrust);
    y.extend(torque);
    y
}

// ---------------------------------------------------------------------------------------------
// The maps as test cases
// ---------------------------------------------------------------------------------------------

/// One unit map: its f64 API form, its generic form at f64 and at Dual64, the sampler, the
/// scale of each input (sets the finite-difference step) and the inputs that are not
/// differentiated (the wind's time).
type Map<T> = Box<dyn Fn(&[T]) -> Vec<T>>;

struct Case {
    name: &'static str,
    stream: u128,
    api: Map<f64>,
    generic_f64: Map<f64>,
    dual: Map<Dual64>,
    sample: fn(&mut Pcg64) -> Vec<f64>,
    scale: Vec<f64>,
    fixed: Vec<usize>,
}

/// `n` copies of `s`, for the input scales.
fn rep(n: usize, s: f64) -> Vec<f64> {
    vec![s; n]
}

fn scales(parts: &[(usize, f64)]) -> Vec<f64> {
    parts.iter().flat_map(|&(n, s)| rep(n, s)).collect()
}

macro_rules! case {
    ($name:expr, $stream:expr, $model:expr, $api:ident, $generic:ident, $sample:ident, $scale:expr, $fixed:expr) => {{
        let (m1, m2, m3) = ($model, $model, $model);
        Case {
            name: $name,
            stream: $stream,
            api: Box::new(move |x| $api(&m1, x)),
            generic_f64: Box::new(move |x| $generic::<f64>(&m2, x)),
            dual: Box::new(move |x| $generic::<Dual64>(&m3, x)),
            sample: $sample,
            scale: $scale,
            fixed: $fixed,
        }
    }};
}

fn cases() -> Vec<Case> {
    let quat = (4, 1.0);
    let mut blue = AnnularParams::blue();
    blue.exact_rotor_inflow = true;
    let noise = WingCoefficientNoise {
        lift: 0.021,
        drag: -0.013,
        moment: 0.007,
    };
    let wing_api = move |p: &AnnularParams, x: &[f64]| annular_wing_f64(p, &noise, x);
    let wing_gen = move |p: &AnnularParams, x: &[Dual64]| annular_wing_generic(p, &noise, x);
    let wing_gen_f64 = move |p: &AnnularParams, x: &[f64]| annular_wing_generic(p, &noise, x);
    let wing_case = |name: &'static str, stream: u128, p: AnnularParams| {
        let (p1, p2, p3) = (p.clone(), p.clone(), p);
        Case {
            name,
            stream,
            api: Box::new(move |x| wing_api(&p1, x)),
            generic_f64: Box::new(move |x| wing_gen_f64(&p2, x)),
            dual: Box::new(move |x| wing_gen(&p3, x)),
            sample: sample_annular_wing,
            scale: scales(&[(3, 10.0), (3, 10.0), quat]),
            fixed: vec![],
        }
    };
    vec![
        case!(
            "tailsitter_dynamics",
            21,
            rigid_body_params(),
            tailsitter_dynamics_f64,
            tailsitter_dynamics_generic,
            sample_tailsitter_dynamics,
            scales(&[
                (3, 100.0),
                (3, 10.0),
                quat,
                (3, 1.0),
                (1, 10.0),
                (3, 1.0),
                (3, 10.0),
                (3, 1.0)
            ]),
            vec![]
        ),
        case!(
            "tailsitter_aero",
            22,
            TailsitterAero::honghu(),
            tailsitter_aero_f64,
            tailsitter_aero_generic,
            sample_tailsitter_aero,
            scales(&[(3, 10.0), quat, (3, 1.0), (3, 10.0)]),
            vec![]
        ),
        case!(
            "tailsitter_propulsion",
            23,
            PropulsionModel::honghu(),
            tailsitter_propulsion_f64,
            tailsitter_propulsion_generic,
            sample_tailsitter_propulsion,
            scales(&[(4, 100.0), (4, 0.1), (3, 10.0), (3, 10.0), quat]),
            vec![]
        ),
        case!(
            "tailsitter_propulsion_ideal",
            24,
            PropulsionModel::honghu_ideal(0.03),
            tailsitter_propulsion_f64,
            tailsitter_propulsion_generic,
            sample_tailsitter_propulsion,
            scales(&[(4, 100.0), (4, 0.1), (3, 10.0), (3, 10.0), quat]),
            vec![]
        ),
        case!(
            "wind",
            25,
            wind_field(),
            wind_f64,
            wind_generic,
            sample_wind,
            scales(&[(3, 10.0), (1, 1.0)]),
            vec![3]
        ),
        case!(
            "annular_dynamics",
            26,
            AnnularParams::white(),
            annular_dynamics_f64,
            annular_dynamics_generic,
            sample_annular_dynamics,
            scales(&[
                (3, 100.0),
                (3, 10.0),
                quat,
                (3, 1.0),
                (4, 100.0),
                (4, 1.0),
                (3, 1.0),
                (3, 0.1),
                (4, 0.01),
                (3, 1.0),
                (3, 0.1)
            ]),
            vec![]
        ),
        case!(
            "annular_dynamics_blue",
            27,
            blue.clone(),
            annular_dynamics_f64,
            annular_dynamics_generic,
            sample_annular_dynamics,
            scales(&[
                (3, 100.0),
                (3, 10.0),
                quat,
                (3, 1.0),
                (4, 100.0),
                (4, 1.0),
                (3, 1.0),
                (3, 0.1),
                (4, 0.01),
                (3, 1.0),
                (3, 0.1)
            ]),
            vec![]
        ),
        wing_case("annular_wing_aero", 28, AnnularParams::white()),
        wing_case("annular_wing_aero_blue", 29, AnnularParams::blue()),
        case!(
            "annular_propellers",
            30,
            AnnularParams::white(),
            annular_propellers_f64,
            annular_propellers_generic,
            sample_annular_propellers,
            scales(&[(3, 10.0), (3, 10.0), quat, (3, 1.0), (4, 100.0)]),
            vec![]
        ),
        case!(
            "annular_propellers_exact_inflow",
            31,
            blue.clone(),
            annular_propellers_f64,
            annular_propellers_generic,
            sample_annular_propellers,
            scales(&[(3, 10.0), (3, 10.0), quat, (3, 1.0), (4, 100.0)]),
            vec![]
        ),
    ]
}

/// Equal to rounding: `|a − b| ≤ 1e-10 max(1, |b|)`, or both NaN.
fn close(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| (x.is_nan() && y.is_nan()) || (x - y).abs() <= 1e-10 * y.abs().max(1.0))
}

fn bits_equal(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

#[test]
fn generic_maps_at_f64_are_bit_identical_to_the_f64_api() {
    for c in cases() {
        let mut r = rng(c.stream + 100);
        for k in 0..200 {
            let x = (c.sample)(&mut r);
            let (a, g) = ((c.api)(&x), (c.generic_f64)(&x));
            assert!(bits_equal(&a, &g), "{} point {k}: {a:?} vs {g:?}", c.name);
            let d: Vec<f64> = (c.dual)(&x.iter().map(|&v| Dual64::from(v)).collect::<Vec<_>>())
                .iter()
                .map(|d| d.re)
                .collect();
            // num-dual divides by multiplying with the reciprocal, so the real parts of a dual
            // pass agree with the f64 values to rounding only: the values come from the f64 pass.
            assert!(
                close(&a, &d),
                "{} point {k}: dual real parts {d:?} vs {a:?}",
                c.name
            );
        }
    }
}

/// Central differences with one Richardson step, `(4 D(h/2) − D(h))/3`, and the two plain
/// estimates (their disagreement flags a non-smooth point inside the stencil).
fn central_difference(
    f: &dyn Fn(&[f64]) -> Vec<f64>,
    x: &[f64],
    j: usize,
    h: f64,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let d = |h: f64| {
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[j] += h;
        xm[j] -= h;
        let (fp, fm) = (f(&xp), f(&xm));
        fp.iter()
            .zip(&fm)
            .map(|(a, b)| (a - b) / (2.0 * h))
            .collect::<Vec<f64>>()
    };
    let (d1, d2) = (d(h), d(h / 2.0));
    let rich = d1
        .iter()
        .zip(&d2)
        .map(|(a, b)| (4.0 * b - a) / 3.0)
        .collect();
    (rich, d1, d2)
}

/// Relative error `|a − b| / max(1, |b|)`.
fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1.0)
}

struct Comparison {
    max_error: f64,
    worst: String,
    skipped: usize,
    compared: usize,
}

/// Compares the dual Jacobian with finite differences at `points`; `corrupt` flips the sign
/// of the largest entry of the dual Jacobian (to show that the comparison can fail).
fn compare(c: &Case, points: &[Vec<f64>], corrupt: bool) -> Comparison {
    let mut out = Comparison {
        max_error: 0.0,
        worst: String::new(),
        skipped: 0,
        compared: 0,
    };
    for (k, x) in points.iter().enumerate() {
        let (y, mut jac) = jacobian(&c.dual, x);
        assert!(close(&y, &(c.api)(x)), "{}: value", c.name);
        if corrupt {
            let (mut bi, mut bj, mut big) = (0, 0, 0.0);
            for ((i, j), v) in jac
                .iter()
                .enumerate()
                .map(|(n, v)| ((n % jac.nrows(), n / jac.nrows()), v))
            {
                if v.abs() > big {
                    (bi, bj, big) = (i, j, v.abs());
                }
            }
            jac[(bi, bj)] = -jac[(bi, bj)];
        }
        for j in (0..x.len()).filter(|j| !c.fixed.contains(j)) {
            let h = 2e-5 * c.scale[j];
            let (fd, d1, d2) = central_difference(&*c.api, x, j, h);
            for i in 0..y.len() {
                assert!(
                    jac[(i, j)].is_finite(),
                    "{}: ∂y{i}/∂x{j} not finite at {x:?}",
                    c.name
                );
                // A kink or jump inside [x − h, x + h]: the two plain estimates disagree.
                if rel(d1[i], d2[i]) > 1e-3 {
                    out.skipped += 1;
                    continue;
                }
                out.compared += 1;
                let e = rel(jac[(i, j)], fd[i]);
                if e > out.max_error {
                    out.max_error = e;
                    out.worst =
                        format!("point {k}, ∂y{i}/∂x{j}: dual {} fd {}", jac[(i, j)], fd[i]);
                }
            }
        }
    }
    out
}

const TOLERANCE: f64 = 1e-6;

#[test]
fn dual_jacobians_match_finite_differences() {
    let mut failures = Vec::new();
    for c in cases() {
        let mut r = rng(c.stream);
        let points: Vec<Vec<f64>> = (0..100).map(|_| (c.sample)(&mut r)).collect();
        let cmp = compare(&c, &points, false);
        println!(
            "{:32} max relative error {:.2e} over {} entries, {} skipped (non-smooth within the stencil); worst {}",
            c.name, cmp.max_error, cmp.compared, cmp.skipped, cmp.worst
        );
        // Non-smooth points are rare at random points: at most 1 % of the entries.
        if cmp.max_error > TOLERANCE || cmp.skipped * 100 > cmp.compared {
            failures.push(c.name);
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

#[test]
fn the_comparison_catches_a_wrong_sign() {
    for c in cases() {
        let mut r = rng(c.stream);
        let points: Vec<Vec<f64>> = (0..3).map(|_| (c.sample)(&mut r)).collect();
        let cmp = compare(&c, &points, true);
        assert!(
            cmp.max_error > 1e-3,
            "{}: corrupted Jacobian accepted",
            c.name
        );
    }
}

/// The hover points of the two vehicles, where the loads have their cone points (zero
/// airspeed, zero tilt, throttle 0, stopped rotors): the dual Jacobians are finite, and where
/// the map is smooth there (the annular propellers in still air, whose in-plane loads are
/// polynomials in the edgewise air velocity) they match finite differences.
#[test]
fn hover_points_have_finite_and_exact_jacobians() {
    let all = cases();
    let case = |name: &str| all.iter().find(|c| c.name == name).unwrap();
    let hover_tailsitter = std::f64::consts::FRAC_1_SQRT_2;
    let mut aero = vec![0.0; 13];
    aero[3..7].copy_from_slice(&[hover_tailsitter, 0.0, hover_tailsitter, 0.0]);
    aero[7..10].copy_from_slice(&[0.3, -0.2, 0.1]);
    let mut prop = vec![0.0; 18];
    prop[..4].copy_from_slice(&[0.0, 300.0, 520.0, 520.0]);
    prop[4..8].copy_from_slice(&[0.0, 0.2, 0.43, 1.0]);
    prop[14..18].copy_from_slice(&[hover_tailsitter, 0.0, hover_tailsitter, 0.0]);
    // k_B up (a half turn about x), still air, hover speeds.
    let annular_air = |w: f64| {
        let mut x = vec![0.0; 17];
        x[7] = 1.0;
        x[10..13].copy_from_slice(&[0.4, -0.3, 0.2]);
        x[13..17].copy_from_slice(&[w, w + 5.0, w - 5.0, w]);
        x
    };
    let mut dynamics = vec![0.0; 37];
    dynamics[7] = 1.0;
    dynamics[13..17].copy_from_slice(&[480.0; 4]);
    dynamics[17..21].copy_from_slice(&[3.79, 0.0, 11.1, 12.0]);
    let points: [(&str, Vec<f64>); 6] = [
        ("tailsitter_aero", aero),
        ("tailsitter_propulsion", prop.clone()),
        ("tailsitter_propulsion_ideal", prop),
        ("annular_dynamics", dynamics),
        ("annular_wing_aero", annular_air(0.0)[..10].to_vec()),
        ("annular_propellers", annular_air(480.0)),
    ];
    for (name, x) in &points {
        let (_, jac) = jacobian(&case(name).dual, x);
        assert!(jac.iter().all(|v| v.is_finite()), "{name}: {jac}");
    }
    for name in ["annular_propellers", "annular_propellers_exact_inflow"] {
        let cmp = compare(case(name), &[annular_air(480.0)], false);
        assert!(
            cmp.max_error < TOLERANCE && cmp.skipped == 0,
            "{name}: {}",
            cmp.worst
        );
        println!(
            "{name} at hover in still air: max relative error {:.2e}",
            cmp.max_error
        );
    }
}
