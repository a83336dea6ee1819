//! MPC of Lu et al. 2023 §7 (stage two): linearization (59)–(60) against finite differences of
//! the nonlinear error dynamics (56), the QP paths against closed forms and each other, input
//! saturation, fallbacks, and the closed loop on the kinematic model (46).

#![allow(clippy::needless_range_loop)]

use nalgebra::{
    DMatrix, DVector, Matrix3, Quaternion, SMatrix, SVector, UnitQuaternion, Vector3, Vector4,
};
use vtol_controllers::flatness::{Flatness, Memory, aero_force_jacobian};
use vtol_controllers::mpc::{
    ErrorState, Input, Mpc, MpcParams, PreviewPoint, QpForm, QpPath, SolveStrategy, SolverStatus,
    State, error_jacobians, error_state, preview_from_trajectory, so3_log,
};
use vtol_controllers::trajectory::Trajectory;
use vtol_models::honghu;
use vtol_models::tailsitter_aero::TailsitterAero;

const DT: f64 = 0.01;
const N: usize = 12;

fn gravity() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, honghu::GRAVITY)
}

fn trajectory(name: &str) -> Trajectory {
    let path = format!(
        "{}/../examples/trajectories/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    Trajectory::from_json(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Flatness memory at `t`: the transform run at 10 ms from the trajectory start.
fn memory_at(f: &Flatness, traj: &Trajectory, t: f64, wind: &Vector3<f64>) -> Memory {
    let mut m = Memory::hover(traj.initial_body_z_or_default());
    let steps = ((t - traj.start_time) / DT).round() as usize;
    for k in 0..steps {
        let tk = traj.start_time + k as f64 * DT;
        f.transform(&traj.evaluate(tk), wind, &mut m)
            .unwrap_or_else(|e| panic!("t = {tk}: {e}"));
    }
    m
}

/// The 13-point preview at `t` (memory marched from the start).
fn preview_at(traj: &Trajectory, t: f64, wind: &Vector3<f64>) -> Vec<PreviewPoint> {
    let f = Flatness::honghu();
    let mut m = memory_at(&f, traj, t, wind);
    let mut out = Vec::new();
    preview_from_trajectory(&f, traj, t, DT, N, wind, &mut m, &mut out).expect("preview");
    out
}

fn exp_so3(v: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_scaled_axis(*v)
}

/// State x = x_d ⊞ (−δx): p = p_d − δp, v = v_d − δv, R = R_d Exp(−δθ) (inverse of (54)).
fn state_from_error(pt: &PreviewPoint, dx: &ErrorState) -> State {
    State {
        position: pt.position - dx.fixed_rows::<3>(0),
        velocity: pt.velocity - dx.fixed_rows::<3>(3),
        attitude: pt.attitude * exp_so3(&-dx.fixed_rows::<3>(6).into_owned()),
    }
}

/// Inverse right Jacobian of SO(3): θ̇ = J_r⁻¹(θ) Ω for Exp(θ)ᵀ d/dt Exp(θ) = [Ω].
fn jr_inv(th: &Vector3<f64>) -> Matrix3<f64> {
    let t = th.norm();
    let k = th.cross_matrix();
    if t < 1e-8 {
        return Matrix3::identity() + k * 0.5 + k * k / 12.0;
    }
    Matrix3::identity() + k * 0.5 + k * k * (1.0 / (t * t) - (1.0 + t.cos()) / (2.0 * t * t.sin()))
}

/// A(θ) as printed in (58).
fn a_paper(th: &Vector3<f64>) -> Matrix3<f64> {
    let t = th.norm();
    let k = th.cross_matrix();
    Matrix3::identity() + k * ((1.0 - t.cos()) / (t * t)) + k * k * ((1.0 - t.sin() / t) / (t * t))
}

/// The nonlinear error dynamics (56) with (57), f_a from the plant model, actual wind = w̄
/// (δw = 0); (56d) with the exact J_r⁻¹(δθ) (`exact`) or the printed Aᵀ(δθ).
fn error_dynamics(
    aero: &TailsitterAero,
    pt: &PreviewPoint,
    wind: &Vector3<f64>,
    dx: &ErrorState,
    du: &Input,
    exact: bool,
) -> ErrorState {
    let m = honghu::MASS;
    let x = state_from_error(pt, dx);
    let u = pt.input() - du;
    let w = Vector3::new(u[1], u[2], u[3]);
    let rd = pt.attitude.to_rotation_matrix().into_inner();
    let r = x.attitude.to_rotation_matrix().into_inner();
    let f_ad = aero
        .evaluate(&pt.velocity, &pt.attitude, &pt.angular_velocity, wind)
        .force_body;
    let f_a = aero.evaluate(&x.velocity, &x.attitude, &w, wind).force_body;
    let dv = (rd * Vector3::x() * pt.thrust_accel + rd * f_ad / m)
        - (r * Vector3::x() * u[0] + r * f_a / m);
    let th = dx.fixed_rows::<3>(6).into_owned();
    let omega_err = pt.angular_velocity - rd.transpose() * r * w;
    let dth = if exact {
        jr_inv(&th) * omega_err
    } else {
        a_paper(&th).transpose() * omega_err
    };
    let mut out = ErrorState::zeros();
    out.fixed_rows_mut::<3>(0).copy_from(&dx.fixed_rows::<3>(3));
    out.fixed_rows_mut::<3>(3).copy_from(&dv);
    out.fixed_rows_mut::<3>(6).copy_from(&dth);
    out
}

struct Case {
    name: &'static str,
    point: PreviewPoint,
    wind: Vector3<f64>,
}

fn cases() -> Vec<Case> {
    let zero = Vector3::zeros();
    let wind = Vector3::new(3.0, -2.0, 0.0);
    let tr = trajectory("transition_18ms");
    let inv = trajectory("inverted_transition");
    let lp = trajectory("loop");
    let hv = trajectory("hover");
    let at = |t: &Trajectory, time: f64, w: &Vector3<f64>| preview_at(t, time, w)[0];
    vec![
        Case {
            name: "hover (V = 0)",
            point: at(&hv, 1.0, &zero),
            wind: zero,
        },
        Case {
            name: "transition start (V < v_min)",
            point: at(&tr, 2.3, &zero),
            wind: zero,
        },
        Case {
            name: "transition, just above v_min",
            point: at(&tr, 3.5, &zero),
            wind: zero,
        },
        Case {
            name: "mid transition (post-stall α)",
            point: at(&tr, 4.0, &zero),
            wind: zero,
        },
        Case {
            name: "cruise 18 m/s",
            point: at(&tr, 12.0, &zero),
            wind: zero,
        },
        Case {
            name: "cruise 18 m/s in wind w̄",
            point: at(&tr, 12.0, &wind),
            wind,
        },
        Case {
            name: "inverted cruise 12 m/s",
            point: at(&inv, 10.0, &zero),
            wind: zero,
        },
        Case {
            name: "loop, pull-up",
            point: at(&lp, 4.0, &zero),
            wind: zero,
        },
        Case {
            name: "loop, inverted top",
            point: at(&lp, 6.6, &zero),
            wind: zero,
        },
    ]
}

/// F_x, F_u (60) equal central differences of (56) at δx = 0, δu = 0, at hover, at V ≈ 0, in
/// the transition, in cruise (with and without w̄), inverted, and around a loop. Also checks
/// `aero_force_jacobian` (26) against the plant model and Remark 4 (∂f_a/∂v_a → 0 at V → 0).
#[test]
fn jacobians_match_finite_differences_of_56() {
    let aero = TailsitterAero::honghu();
    let m = honghu::MASS;
    let h = 1e-6;
    for c in cases() {
        let (fx, fu) = error_jacobians(&aero, m, &c.point, &c.wind);
        let at0 = error_dynamics(
            &aero,
            &c.point,
            &c.wind,
            &ErrorState::zeros(),
            &Input::zeros(),
            true,
        );
        // The reference satisfies (46): zero error stays zero.
        assert!(at0.norm() < 1e-9, "{}: (56) at 0 = {at0}", c.name);
        let mut fx_fd = SMatrix::<f64, 9, 9>::zeros();
        for j in 0..9 {
            let mut e = ErrorState::zeros();
            e[j] = h;
            let d = (error_dynamics(&aero, &c.point, &c.wind, &e, &Input::zeros(), true)
                - error_dynamics(&aero, &c.point, &c.wind, &-e, &Input::zeros(), true))
                / (2.0 * h);
            fx_fd.set_column(j, &d);
        }
        let mut fu_fd = SMatrix::<f64, 9, 4>::zeros();
        for j in 0..4 {
            let mut e = Input::zeros();
            e[j] = h;
            let d = (error_dynamics(&aero, &c.point, &c.wind, &ErrorState::zeros(), &e, true)
                - error_dynamics(&aero, &c.point, &c.wind, &ErrorState::zeros(), &-e, true))
                / (2.0 * h);
            fu_fd.set_column(j, &d);
        }
        let ex = (fx - fx_fd).abs().max();
        let eu = (fu - fu_fd).abs().max();
        let mv = fx.fixed_view::<3, 3>(3, 3).norm();
        let mr = fx.fixed_view::<3, 3>(3, 6).norm();
        println!(
            "{:32} V = {:6.3} m/s: |F_x − FD| = {ex:.1e}, |F_u − FD| = {eu:.1e}, ‖M_v‖ = {mv:.3}, \
             ‖M_R‖ = {mr:.2}",
            c.name,
            (c.point.velocity - c.wind).norm()
        );
        assert!(
            ex < 1e-6 * (1.0 + fx.abs().max()),
            "{}: F_x off by {ex}\n{fx}{fx_fd}",
            c.name
        );
        assert!(eu < 1e-7, "{}: F_u off by {eu}", c.name);
        // (26) against the plant model at the reference airspeed.
        let rd = c.point.attitude.to_rotation_matrix().into_inner();
        let vb = rd.transpose() * (c.point.velocity - c.wind);
        let (f, jac) = aero_force_jacobian(&aero, &vb);
        let plant = |v: &Vector3<f64>| {
            aero.evaluate(
                &(rd * v + c.wind),
                &c.point.attitude,
                &Vector3::zeros(),
                &c.wind,
            )
            .force_body
        };
        assert!(
            (f - plant(&vb)).norm() < 1e-9 * (1.0 + f.norm()),
            "{}: f_a",
            c.name
        );
        let mut jac_fd = Matrix3::zeros();
        for j in 0..3 {
            let e = Vector3::ith(j, 1e-6);
            jac_fd.set_column(j, &((plant(&(vb + e)) - plant(&(vb - e))) / 2e-6));
        }
        assert!(
            (jac - jac_fd).abs().max() < 1e-6 * (1.0 + jac.abs().max()),
            "{}: (26)\n{jac}{jac_fd}",
            c.name
        );
        if vb.norm() < 0.1 {
            // Remark 4: M_v → 0 as V → 0.
            assert!(mv < 0.05, "{}: ‖M_v‖ = {mv} at V = {}", c.name, vb.norm());
        } else {
            assert!(mv > 0.01, "{}: aero terms missing", c.name);
        }
    }
}

/// RK4 step of the kinematic model (46) with u held and f_a from the plant model.
fn plant_step(aero: &TailsitterAero, s: &State, u: &Input, wind: &Vector3<f64>, h: f64) -> State {
    type Y = SVector<f64, 10>;
    let w = Vector3::new(u[1], u[2], u[3]);
    let f = |y: &Y| -> Y {
        let v = Vector3::new(y[3], y[4], y[5]);
        let qr = Quaternion::new(y[6], y[7], y[8], y[9]);
        let q = UnitQuaternion::from_quaternion(qr);
        let fa = aero.evaluate(&v, &q, &w, wind).force_body;
        let vdot = gravity() + q * (Vector3::x() * u[0] + fa / honghu::MASS);
        let qdot = qr * Quaternion::from_imag(w) * 0.5;
        Y::from_column_slice(&[
            v.x, v.y, v.z, vdot.x, vdot.y, vdot.z, qdot.w, qdot.i, qdot.j, qdot.k,
        ])
    };
    let q = s.attitude.quaternion();
    let y = Y::from_column_slice(&[
        s.position.x,
        s.position.y,
        s.position.z,
        s.velocity.x,
        s.velocity.y,
        s.velocity.z,
        q.w,
        q.i,
        q.j,
        q.k,
    ]);
    let k1 = f(&y);
    let k2 = f(&(y + k1 * (0.5 * h)));
    let k3 = f(&(y + k2 * (0.5 * h)));
    let k4 = f(&(y + k3 * h));
    let y1 = y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    State {
        position: Vector3::new(y1[0], y1[1], y1[2]),
        velocity: Vector3::new(y1[3], y1[4], y1[5]),
        attitude: UnitQuaternion::from_quaternion(Quaternion::new(y1[6], y1[7], y1[8], y1[9])),
    }
}

/// (56) is the time derivative of (54) along two solutions of (46) — checked at a large
/// attitude error (0.6 rad) with the exact J_r⁻¹(δθ) in (56d). The printed Aᵀ(δθ) of (56d),
/// (58) agrees only to first order in δθ (same F_x), which this test records.
#[test]
fn error_dynamics_56_is_the_derivative_of_54() {
    let aero = TailsitterAero::honghu();
    let wind = Vector3::zeros();
    let pt = preview_at(&trajectory("transition_18ms"), 5.0, &wind)[0];
    let dx = ErrorState::from_column_slice(&[0.3, -0.2, 0.5, 1.0, -0.5, 0.8, 0.35, -0.4, 0.3]);
    let du = Input::new(1.5, 0.4, -0.7, 0.9);
    let x = state_from_error(&pt, &dx);
    let u = pt.input() - du;
    let ud = pt.input();
    let as_point = |s: &State| PreviewPoint {
        position: s.position,
        velocity: s.velocity,
        attitude: s.attitude,
        thrust_accel: ud[0],
        angular_velocity: pt.angular_velocity,
    };
    let h = 1e-4;
    let dx_at = |t: f64| {
        let xd = as_point(&plant_step(
            &aero,
            &state_from_error(&pt, &ErrorState::zeros()),
            &ud,
            &wind,
            t,
        ));
        let xt = plant_step(&aero, &x, &u, &wind, t);
        error_state(&xt, &xd)
    };
    let numeric = (dx_at(h) - dx_at(-h)) / (2.0 * h);
    let exact = error_dynamics(&aero, &pt, &wind, &dx, &du, true);
    let printed = error_dynamics(&aero, &pt, &wind, &dx, &du, false);
    let e_exact = (numeric - exact).norm();
    let e_printed = (numeric - printed).norm();
    println!(
        "(56) exact J_r⁻¹: {e_exact:.1e}; printed Aᵀ: {e_printed:.1e} (|δθ̇| = {:.2})",
        exact.fixed_rows::<3>(6).norm()
    );
    assert!(
        e_exact < 1e-5,
        "(56) vs d/dt (54): {e_exact}\n{numeric}{exact}"
    );
    assert!(
        e_printed > 1e-2,
        "printed Aᵀ unexpectedly exact: {e_printed}"
    );
    // ⊟ round trip.
    assert!((error_state(&x, &pt) - dx).norm() < 1e-12);
    assert!(so3_log(&exp_so3(&Vector3::new(1e-12, 0.0, -2e-12))).norm() < 3e-12);
}

// ---------------------------------------------------------------------------------------------
// QP paths
// ---------------------------------------------------------------------------------------------

fn mpc_with(f: impl FnOnce(&mut MpcParams)) -> Mpc {
    let mut p = MpcParams::honghu();
    f(&mut p);
    Mpc::new(p, TailsitterAero::honghu(), honghu::MASS).expect("params")
}

fn perturbed(pt: &PreviewPoint, dp: [f64; 3], dv: [f64; 3], dth: [f64; 3]) -> State {
    State {
        position: pt.position + Vector3::from(dp),
        velocity: pt.velocity + Vector3::from(dv),
        attitude: pt.attitude * exp_so3(&Vector3::from(dth)),
    }
}

/// Dense KKT of the equality-constrained (61) in (δu_0..δu_{N−1}, δx_1..δx_N), solved by LU.
fn dense_kkt(mpc: &Mpc) -> Vec<Input> {
    let (a, b) = mpc.system();
    let p = mpc.params();
    let pn = mpc.terminal_weight();
    let n = a.len();
    let dx0 = mpc.predicted_errors()[0];
    let nu = 4 * n;
    let nw = nu + 9 * n;
    let dim = nw + 9 * n;
    let mut k = DMatrix::<f64>::zeros(dim, dim);
    let mut rhs = DVector::<f64>::zeros(dim);
    for i in 0..n {
        for d in 0..4 {
            k[(4 * i + d, 4 * i + d)] = p.r_diag[d];
        }
        for d in 0..9 {
            if i + 1 < n {
                k[(nu + 9 * i + d, nu + 9 * i + d)] = p.q_diag[d];
            } else {
                for e in 0..9 {
                    k[(nu + 9 * i + d, nu + 9 * i + e)] = pn[(d, e)];
                }
            }
        }
    }
    // Row block i: δx_{i+1} − A_i δx_i − B_i δu_i = (i = 0 ? A_0 δx_0 : 0).
    for i in 0..n {
        let row = nw + 9 * i;
        for r in 0..9 {
            let mut put = |col: usize, v: f64| {
                k[(row + r, col)] += v;
                k[(col, row + r)] += v;
            };
            put(nu + 9 * i + r, 1.0);
            for c in 0..4 {
                put(4 * i + c, -b[i][(r, c)]);
            }
            if i > 0 {
                for c in 0..9 {
                    put(nu + 9 * (i - 1) + c, -a[i][(r, c)]);
                }
            }
        }
        if i == 0 {
            let v = a[0] * dx0;
            for r in 0..9 {
                rhs[row + r] = v[r];
            }
        }
    }
    let sol = k.lu().solve(&rhs).expect("KKT regular");
    (0..n)
        .map(|i| Input::new(sol[4 * i], sol[4 * i + 1], sol[4 * i + 2], sol[4 * i + 3]))
        .collect()
}

/// Condensed H, q by explicit Γ, Φ (independent of the library's adjoint recursion).
fn condensed_by_gamma(mpc: &Mpc) -> (DMatrix<f64>, DVector<f64>) {
    let (a, b) = mpc.system();
    let p = mpc.params();
    let n = a.len();
    let dx0 = mpc.predicted_errors()[0];
    let mut gamma = DMatrix::<f64>::zeros(9 * n, 4 * n);
    let mut phi_x = DVector::<f64>::zeros(9 * n);
    let mut x = dx0;
    for k in 0..n {
        // Row block k holds δx_{k+1}.
        x = a[k] * x;
        phi_x.rows_mut(9 * k, 9).copy_from(&x);
        for j in 0..=k {
            let mut g = b[j].into_owned();
            for i in j + 1..=k {
                g = a[i] * g;
            }
            gamma.view_mut((9 * k, 4 * j), (9, 4)).copy_from(&g);
        }
    }
    let mut qbar = DMatrix::<f64>::zeros(9 * n, 9 * n);
    for k in 0..n - 1 {
        for d in 0..9 {
            qbar[(9 * k + d, 9 * k + d)] = p.q_diag[d];
        }
    }
    qbar.view_mut((9 * (n - 1), 9 * (n - 1)), (9, 9))
        .copy_from(mpc.terminal_weight());
    let mut h = gamma.transpose() * &qbar * &gamma;
    for k in 0..n {
        for d in 0..4 {
            h[(4 * k + d, 4 * k + d)] += p.r_diag[d];
        }
    }
    let q = gamma.transpose() * &qbar * phi_x;
    (h, q)
}

fn max_diff(a: &[Input], b: &[Input]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs().max())
        .fold(0.0, f64::max)
}

fn stacked(u: &[Input]) -> DVector<f64> {
    DVector::from_iterator(4 * u.len(), u.iter().flat_map(|v| v.iter().copied()))
}

/// No bound active: the Riccati path equals the dense KKT solution, clarabel (condensed and
/// sparse), and the condensed QP's stationarity; the library's condensing equals Γ, Φ.
#[test]
fn unconstrained_path_equals_closed_form_and_clarabel() {
    let zero = Vector3::zeros();
    let cases = [
        ("transition_18ms", 5.0),
        ("transition_18ms", 12.0),
        ("inverted_transition", 10.0),
        ("loop", 4.0),
    ];
    for (traj, t) in cases {
        let preview = preview_at(&trajectory(traj), t, &zero);
        let state = perturbed(
            &preview[0],
            [0.03, -0.02, 0.04],
            [0.1, 0.0, -0.05],
            [0.01, -0.015, 0.02],
        );
        let mut riccati = mpc_with(|_| {});
        let cmd = riccati.step(&state, &preview, &zero);
        assert_eq!(cmd.path, QpPath::Unconstrained, "{traj} t = {t}");
        assert_eq!(cmd.status, SolverStatus::Solved);
        let du = riccati.predicted_input_errors().to_vec();
        let kkt = dense_kkt(&riccati);
        let e_kkt = max_diff(&du, &kkt);
        // Command (62) with the consistent sign.
        let u = preview[0].input() - du[0];
        assert!((cmd.input() - u).norm() < 1e-12);
        let qp = riccati.condensed_qp();
        let (h, q) = condensed_by_gamma(&riccati);
        let e_h = (&qp.h - &h).abs().max() / h.abs().max();
        let e_q = (&qp.q - &q).abs().max() / (1e-12 + q.abs().max());
        let grad = (&qp.h * stacked(&du) + &qp.q).abs().max();
        let mut report = format!(
            "{traj} t = {t}: |Riccati − KKT| = {e_kkt:.1e}, condensing H {e_h:.1e} \
             q {e_q:.1e}, ‖∇‖ = {grad:.1e}"
        );
        assert!(e_kkt < 1e-9 * (1.0 + kkt[0].norm()), "{report}");
        assert!(e_h < 1e-12 && e_q < 1e-10, "{report}");
        assert!(grad < 1e-9 * (1.0 + qp.q.abs().max()), "{report}");
        for form in [QpForm::Condensed, QpForm::Sparse] {
            let mut cl = mpc_with(|p| {
                p.strategy = SolveStrategy::ClarabelAlways;
                p.qp_form = form;
            });
            let c = cl.step(&state, &preview, &zero);
            assert_eq!(c.path, QpPath::Clarabel);
            assert_eq!(c.status, SolverStatus::Solved, "{form:?}");
            let e = max_diff(cl.predicted_input_errors(), &du);
            report += &format!(", clarabel {form:?} {e:.1e} ({} it)", c.iterations);
            assert!(e < 1e-6, "{report}");
            assert!((c.input() - cmd.input()).norm() < 1e-6, "{report}");
        }
        println!("{report}");
    }
}

/// Box-QP optimality of `u` for `min ½uᵀHu + qᵀu, lower ≤ u ≤ upper`: bounds, projected
/// gradient, multiplier signs at active bounds. Returns (number of active bounds, worst
/// projected-gradient residual relative to `1 + ‖q‖∞`).
fn check_box_kkt(
    qp: &vtol_controllers::mpc::CondensedQp,
    u: &DVector<f64>,
    what: &str,
) -> (usize, f64) {
    let g = &qp.h * u + &qp.q;
    let scale = 1.0 + qp.q.abs().max();
    let tol = 1e-6 * scale;
    let mut active = 0;
    let mut worst: f64 = 0.0;
    for j in 0..u.len() {
        assert!(
            u[j] >= qp.lower[j] - 1e-7 && u[j] <= qp.upper[j] + 1e-7,
            "{what}: bound {j}"
        );
        let proj = u[j] - (u[j] - g[j]).clamp(qp.lower[j], qp.upper[j]);
        worst = worst.max(proj.abs() / scale);
        assert!(proj.abs() < tol, "{what}: KKT {j}: {proj} (g = {})", g[j]);
        let at_lower = (u[j] - qp.lower[j]).abs() < 1e-6;
        let at_upper = (u[j] - qp.upper[j]).abs() < 1e-6;
        if at_lower || at_upper {
            active += 1;
            // Multipliers ≥ 0: at the upper bound g ≤ 0, at the lower bound g ≥ 0.
            let ok = if at_upper { g[j] <= tol } else { g[j] >= -tol };
            assert!(ok, "{what}: multiplier {j}: {}", g[j]);
        }
    }
    (active, worst)
}

/// Large offsets (and a reference that itself asks for a_T,d < u_min): a bound binds, clarabel
/// runs; its solution satisfies the bounds and the KKT conditions of the box QP, in both
/// forms; both reach the same optimum; a kept solver updated in place answers as a fresh one.
#[test]
fn active_bound_clarabel_solution_satisfies_kkt() {
    let zero = Vector3::zeros();
    let hover = preview_at(&trajectory("hover"), 1.0, &zero);
    let cruise = preview_at(&trajectory("transition_18ms"), 12.0, &zero);
    let decel = preview_at(&trajectory("transition_18ms"), 16.6, &zero);
    let problems = [
        (
            hover.clone(),
            perturbed(&hover[0], [0.6, -0.48, 0.64], [0.0; 3], [0.12, 0.28, -0.18]),
        ),
        (
            cruise.clone(),
            perturbed(
                &cruise[0],
                [0.0, 1.0, 2.0],
                [0.0, 0.0, 1.0],
                [0.3, -0.2, 0.1],
            ),
        ),
        (
            hover.clone(),
            perturbed(&hover[0], [0.0, 0.0, 3.0], [0.0; 3], [0.0; 3]),
        ),
        (
            decel.clone(),
            perturbed(&decel[0], [0.02, 0.0, -0.01], [0.0; 3], [0.0, 0.01, 0.0]),
        ),
    ];
    let mut kept = [
        mpc_with(|p| p.qp_form = QpForm::Condensed),
        mpc_with(|p| p.qp_form = QpForm::Sparse),
    ];
    for (i, (preview, state)) in problems.iter().enumerate() {
        let mut sol = Vec::new();
        let mut report = format!("problem {i}:");
        for mpc in kept.iter_mut() {
            let form = mpc.params().qp_form;
            let cmd = mpc.step(state, preview, &zero);
            assert_eq!(cmd.path, QpPath::Clarabel, "problem {i} {form:?}");
            assert_eq!(cmd.status, SolverStatus::Solved, "problem {i} {form:?}");
            let du = mpc.predicted_input_errors().to_vec();
            let qp = mpc.condensed_qp();
            let u = stacked(&du);
            let (active, worst) = check_box_kkt(&qp, &u, &format!("problem {i} {form:?}"));
            assert!(active > 0, "problem {i}: no bound active");
            let obj = 0.5 * u.dot(&(&qp.h * &u)) + qp.q.dot(&u);
            let mut fresh = mpc_with(|p| p.qp_form = form);
            fresh.step(state, preview, &zero);
            let e_fresh = max_diff(fresh.predicted_input_errors(), &du);
            report += &format!(
                " {form:?} {} it, {active} active, KKT residual {worst:.1e}, |kept − fresh| \
                 {e_fresh:.1e};",
                cmd.iterations
            );
            // The kept solver keeps the equilibration of its first problem: same optimum
            // within the solver tolerance.
            assert!(
                e_fresh < 1e-3,
                "problem {i} {form:?}: kept vs fresh {e_fresh}"
            );
            sol.push((du, obj));
        }
        let e = max_diff(&sol[0].0, &sol[1].0);
        let rel = (sol[1].1 - sol[0].1) / sol[0].1.abs();
        println!("{report} |condensed − sparse| {e:.1e}, objective rel. diff {rel:.1e}");
        assert!(e < 1e-2, "condensed vs sparse δu: {e}");
        assert!(rel.abs() < 1e-6, "condensed vs sparse objective: {rel}");
    }
}

/// The command never leaves [u_min, u_max], also when u_d itself is outside.
#[test]
fn saturation_respected() {
    let zero = Vector3::zeros();
    let p = MpcParams::honghu();
    let hover = preview_at(&trajectory("hover"), 1.0, &zero);
    let lp = preview_at(&trajectory("loop"), 4.0, &zero);
    let mut hot = hover.clone();
    for pt in &mut hot {
        pt.thrust_accel = 30.0;
        pt.angular_velocity = Vector3::new(6.0, -5.0, 0.5);
    }
    let cases = [
        (
            "5 m below",
            hover.clone(),
            perturbed(&hover[0], [0.0, 0.0, 5.0], [0.0; 3], [0.0; 3]),
        ),
        (
            "5 m above",
            hover.clone(),
            perturbed(&hover[0], [0.0, 0.0, -5.0], [0.0; 3], [0.0; 3]),
        ),
        (
            "90° off",
            hover.clone(),
            perturbed(&hover[0], [0.0; 3], [0.0; 3], [1.57, 0.0, 0.0]),
        ),
        (
            "loop, 2 m off",
            lp.clone(),
            perturbed(&lp[0], [2.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.0, 0.5, 0.0]),
        ),
        (
            "u_d outside",
            hot,
            perturbed(&hover[0], [0.1; 3], [0.0; 3], [0.0; 3]),
        ),
    ];
    for (name, preview, state) in cases {
        let mut mpc = mpc_with(|_| {});
        let cmd = mpc.step(&state, &preview, &zero);
        let u = cmd.input();
        assert!(cmd.status.is_ok(), "{name}: {:?}", cmd.status);
        let mut saturated = false;
        for i in 0..4 {
            assert!(
                u[i] >= p.u_min[i] && u[i] <= p.u_max[i],
                "{name}: u[{i}] = {}",
                u[i]
            );
            saturated |= u[i] == p.u_min[i]
                || u[i] == p.u_max[i]
                || (u[i] - p.u_min[i]).abs() < 1e-6
                || (u[i] - p.u_max[i]).abs() < 1e-6;
        }
        println!(
            "{name}: u = {:.3?} ({:?}, {} it)",
            u.as_slice(),
            cmd.path,
            cmd.iterations
        );
        assert!(saturated, "{name}: no input at a bound: {u}");
    }
}

/// NaN state or preview: the reference input (clamped) or the previous command, an error
/// status, never NaN.
#[test]
fn non_finite_inputs_fall_back() {
    let zero = Vector3::zeros();
    let preview = preview_at(&trajectory("hover"), 1.0, &zero);
    let mut mpc = Mpc::honghu();
    let ok = mpc.step(
        &perturbed(&preview[0], [0.01; 3], [0.0; 3], [0.0; 3]),
        &preview,
        &zero,
    );
    assert!(ok.status.is_ok());
    let mut bad = preview[0].position;
    bad.x = f64::NAN;
    let state = State {
        position: bad,
        velocity: preview[0].velocity,
        attitude: preview[0].attitude,
    };
    let cmd = mpc.step(&state, &preview, &zero);
    assert_eq!(cmd.status, SolverStatus::NonFiniteState);
    assert_eq!(cmd.path, QpPath::Skipped);
    assert!(
        (cmd.input() - preview[0].input()).norm() < 1e-12,
        "{:?}",
        cmd
    );
    let nan_q = State {
        attitude: UnitQuaternion::new_unchecked(Quaternion::new(f64::NAN, 0.0, 0.0, 0.0)),
        ..state
    };
    assert_eq!(
        mpc.step(&nan_q, &preview, &zero).status,
        SolverStatus::NonFiniteState
    );
    let mut nan_preview = preview.clone();
    nan_preview[3].velocity.y = f64::NAN;
    let good = perturbed(&preview[0], [0.01; 3], [0.0; 3], [0.0; 3]);
    let c = mpc.step(&good, &nan_preview, &zero);
    assert_eq!(c.status, SolverStatus::InvalidPreview);
    assert!(c.input().iter().all(|x| x.is_finite()));
    let mut nan_ud = preview.clone();
    nan_ud[0].thrust_accel = f64::NAN;
    let c = mpc.step(&good, &nan_ud, &zero);
    assert_eq!(c.status, SolverStatus::InvalidPreview);
    assert!(c.input().iter().all(|x| x.is_finite()), "{c:?}");
    let c = mpc.step(&good, &preview[..5], &zero);
    assert_eq!(c.status, SolverStatus::InvalidPreview);
    assert!(c.input().iter().all(|x| x.is_finite()));
    let c = mpc.step(&good, &[], &zero);
    assert_eq!(c.status, SolverStatus::InvalidPreview);
    assert!(c.input().iter().all(|x| x.is_finite()));
    let c = mpc.step(&good, &preview, &Vector3::new(f64::INFINITY, 0.0, 0.0));
    assert_eq!(c.status, SolverStatus::InvalidPreview);
    assert!(c.input().iter().all(|x| x.is_finite()));
    // A time limit no solve can meet: clarabel path falls back to u_d.
    let mut slow = mpc_with(|p| p.time_limit_s = 1e-9);
    let far = perturbed(&preview[0], [0.0, 0.0, 3.0], [0.0; 3], [0.0; 3]);
    let c = slow.step(&far, &preview, &zero);
    assert_eq!(c.path, QpPath::Clarabel);
    assert!(!c.status.is_ok(), "{c:?}");
    assert!((c.input() - preview[0].input()).norm() < 1e-12);
}

/// The default configuration (what the `mpc` unit uses) has no wall-clock limit, so no command
/// depends on the machine's speed or load: a clarabel solve that takes long still ends on the
/// iteration limit only, and two fresh controllers answer identically.
#[test]
fn default_configuration_has_no_wall_clock_limit() {
    assert_eq!(MpcParams::honghu().time_limit_s, f64::INFINITY);
    assert_eq!(MpcParams::default(), MpcParams::honghu());
    let zero = Vector3::zeros();
    let preview = preview_at(&trajectory("hover"), 1.0, &zero);
    let far = perturbed(&preview[0], [0.0, 0.0, 3.0], [0.0; 3], [0.0; 3]);
    let (mut a, mut b) = (Mpc::honghu(), Mpc::honghu());
    let (ca, cb) = (a.step(&far, &preview, &zero), b.step(&far, &preview, &zero));
    assert_eq!(ca.path, QpPath::Clarabel);
    assert_eq!(ca.status, SolverStatus::Solved, "{ca:?}");
    assert_eq!((ca.input(), ca.iterations), (cb.input(), cb.iterations));
}

/// A clone taken mid-run (an FMU state snapshot) continues bit for bit, on both paths.
#[test]
fn clone_continues_bit_for_bit() {
    let zero = Vector3::zeros();
    let hover = preview_at(&trajectory("hover"), 1.0, &zero);
    let cruise = preview_at(&trajectory("transition_18ms"), 12.0, &zero);
    let steps = [
        (
            &hover,
            perturbed(&hover[0], [0.6, -0.48, 0.64], [0.0; 3], [0.12, 0.28, -0.18]),
        ),
        (
            &cruise,
            perturbed(&cruise[0], [0.01, 0.0, 0.0], [0.0; 3], [0.0; 3]),
        ),
        (
            &cruise,
            perturbed(
                &cruise[0],
                [0.0, 1.0, 2.0],
                [0.0, 0.0, 1.0],
                [0.3, -0.2, 0.1],
            ),
        ),
        (
            &hover,
            perturbed(&hover[0], [0.0, 0.0, 3.0], [0.0; 3], [0.0; 3]),
        ),
    ];
    for form in [QpForm::Sparse, QpForm::Condensed] {
        let mut a = mpc_with(|p| p.qp_form = form);
        a.step(&steps[0].1, steps[0].0, &zero);
        let mut b = a.clone();
        for (preview, state) in &steps[1..] {
            let ca = a.step(state, preview, &zero);
            let cb = b.step(state, preview, &zero);
            assert_eq!(ca.input(), cb.input(), "{form:?}");
            assert_eq!(
                (ca.path, ca.status, ca.iterations),
                (cb.path, cb.status, cb.iterations)
            );
        }
    }
}

#[test]
fn invalid_parameters_are_rejected() {
    let aero = TailsitterAero::honghu();
    let bad: [fn(&mut MpcParams); 8] = [
        |p| p.horizon = 0,
        |p| p.horizon = 13,
        |p| p.dt = 0.0,
        |p| p.q_diag[2] = -1.0,
        |p| p.r_diag[0] = 0.0,
        |p| p.p_diag[8] = f64::NAN,
        |p| p.u_min[1] = 5.0,
        |p| p.time_limit_s = 0.0,
    ];
    for f in bad {
        let mut p = MpcParams::honghu();
        f(&mut p);
        assert!(Mpc::new(p, aero.clone(), honghu::MASS).is_err(), "{p:?}");
    }
    assert!(Mpc::new(MpcParams::honghu(), aero, -1.0).is_err());
}

// ---------------------------------------------------------------------------------------------
// Closed loop on the kinematic model (46)
// ---------------------------------------------------------------------------------------------

/// How the applied input is formed from the MPC's command.
#[derive(Clone, Copy, PartialEq)]
enum Sign {
    /// u = u_d − δu* (this crate).
    Consistent,
    /// u = u_d + δu* as printed in (62) (= 2u_d − u_cmd, clamped).
    Printed,
}

struct LoopResult {
    /// (t since the offset, position error m, attitude error rad).
    log: Vec<(f64, f64, f64)>,
    clarabel_steps: usize,
    fallbacks: usize,
    max_solve_s: f64,
}

impl LoopResult {
    fn error_at(&self, t: f64) -> f64 {
        self.log
            .iter()
            .find(|e| e.0 >= t - 1e-9)
            .map_or(f64::INFINITY, |e| e.1)
    }
    /// Max position and attitude error from `t` on.
    fn max_after(&self, t: f64) -> (f64, f64) {
        self.log
            .iter()
            .filter(|e| e.0 >= t - 1e-9)
            .fold((0.0, 0.0), |m, e| (f64::max(m.0, e.1), f64::max(m.1, e.2)))
    }
    /// First time after which the position error stays below `tol`.
    fn settling(&self, tol: f64) -> f64 {
        self.log
            .iter()
            .rev()
            .find(|e| e.1 >= tol)
            .map_or(0.0, |e| e.0 + DT)
    }
    fn summary(&self, name: &str) -> String {
        let (e_max, a_max) = self.max_after(3.0);
        format!(
            "{name}: |Δp| at 1 s {:.3} m, at 3 s {:.4} m, max after 3 s {e_max:.4} m / {:.2}°, \
             < 5 cm from {:.2} s; clarabel steps {}, fallbacks {}, max step {:.0} µs",
            self.error_at(1.0),
            self.error_at(3.0),
            a_max.to_degrees(),
            self.settling(0.05),
            self.clarabel_steps,
            self.fallbacks,
            self.max_solve_s * 1e6
        )
    }
}

/// MPC at 100 Hz on (46): command held 10 ms, RK4 at 1 ms, plant f_a from `TailsitterAero`,
/// no wind (w = w̄ = 0). Starts at `t0` with the given offset from the reference.
fn closed_loop(
    traj: &Trajectory,
    t0: f64,
    duration: f64,
    (dp, dth): (Vector3<f64>, Vector3<f64>),
    sign: Sign,
    params: MpcParams,
) -> LoopResult {
    let f = Flatness::honghu();
    let aero = TailsitterAero::honghu();
    let zero = Vector3::zeros();
    let mut memory = memory_at(&f, traj, t0, &zero);
    let mut mpc = Mpc::new(params, aero.clone(), honghu::MASS).expect("params");
    let mut preview = Vec::new();
    preview_from_trajectory(
        &f,
        traj,
        t0,
        DT,
        N,
        &zero,
        &mut memory.clone(),
        &mut preview,
    )
    .expect("preview");
    let mut x = State {
        position: preview[0].position + dp,
        velocity: preview[0].velocity,
        attitude: preview[0].attitude * exp_so3(&dth),
    };
    let steps = (duration / DT).round() as usize;
    let mut res = LoopResult {
        log: Vec::with_capacity(steps + 1),
        clarabel_steps: 0,
        fallbacks: 0,
        max_solve_s: 0.0,
    };
    for i in 0..=steps {
        let t = t0 + i as f64 * DT;
        preview_from_trajectory(&f, traj, t, DT, N, &zero, &mut memory, &mut preview)
            .expect("preview");
        let r = &preview[0];
        let e_p = (x.position - r.position).norm();
        let e_r = x.attitude.angle_to(&r.attitude);
        res.log.push((t - t0, e_p, e_r));
        if e_p.is_nan() || e_p >= 100.0 {
            break;
        }
        let cmd = mpc.step(&x, &preview, &zero);
        res.clarabel_steps += usize::from(cmd.path == QpPath::Clarabel);
        res.fallbacks += usize::from(!cmd.status.is_ok());
        res.max_solve_s = res.max_solve_s.max(cmd.solve_time_s);
        let u = match sign {
            Sign::Consistent => cmd.input(),
            Sign::Printed => {
                let v: Vector4<f64> = r.input() * 2.0 - cmd.input();
                Input::from_fn(|k, _| v[k].clamp(params.u_min[k], params.u_max[k]))
            }
        };
        for _ in 0..10 {
            x = plant_step(&aero, &x, &u, &zero, 1e-3);
        }
    }
    res
}

/// 1 m and 20° about generic axes.
fn offset() -> (Vector3<f64>, Vector3<f64>) {
    let dp = Vector3::new(0.6, -0.48, 0.64);
    let axis = Vector3::new(0.3, 0.8, -0.52).normalize();
    (dp, axis * 20f64.to_radians())
}

/// The paper's weights with the velocity weight raised 5 → 50 (everything else as Lu §8.1).
fn damped() -> MpcParams {
    let mut p = MpcParams::honghu();
    for i in 3..6 {
        p.q_diag[i] = 50.0;
        p.p_diag[i] = 50.0;
    }
    p
}

/// Hover reference, 1 m / 20° initial offset.
/// * Paper weights (default): N = 12 at Δt = 0.01 s looks 0.12 s ahead with P_N = Q, and the
///   translation modes come out lightly damped (linearized at hover: −0.22 ± 2.75i rad/s,
///   ζ ≈ 0.08): recovers, but slowly (asserted: < 0.4 m at 3 s, < 5 cm after 12 s).
/// * Velocity weight 50 (ζ ≥ 0.87): position error < 5 cm from 3 s on.
#[test]
fn closed_loop_recovers_at_hover() {
    let hover = trajectory("hover");
    let paper = closed_loop(
        &hover,
        0.0,
        25.0,
        offset(),
        Sign::Consistent,
        MpcParams::honghu(),
    );
    println!("{}", paper.summary("hover, paper Q"));
    assert!(paper.error_at(3.0) < 0.4, "paper Q: error at 3 s");
    assert!(paper.max_after(12.0).0 < 0.05, "paper Q: error after 12 s");
    assert_eq!(paper.fallbacks, 0);
    let damped = closed_loop(&hover, 1.0, 6.0, offset(), Sign::Consistent, damped());
    println!("{}", damped.summary("hover, Q_v = 50"));
    assert!(damped.max_after(3.0).0 < 0.05, "Q_v = 50: error after 3 s");
    assert_eq!(damped.fallbacks, 0);
}

/// Along transition_18ms (hover → 18 m/s): 1 m / 20° offset at the transition start (t = 2 s)
/// and in the wing-borne part (t = 5 s). Q_v = 50: < 5 cm from 3 s after the offset on,
/// through the transition into cruise; paper weights recorded (< 0.4 m at 3 s).
#[test]
fn closed_loop_recovers_along_transition() {
    let traj = trajectory("transition_18ms");
    for t0 in [2.0, 5.0] {
        let paper = closed_loop(
            &traj,
            t0,
            7.0,
            offset(),
            Sign::Consistent,
            MpcParams::honghu(),
        );
        println!(
            "{}",
            paper.summary(&format!("transition from {t0} s, paper Q"))
        );
        assert!(
            paper.error_at(3.0) < 0.4,
            "paper Q, t0 = {t0}: error at 3 s"
        );
        assert_eq!(paper.fallbacks, 0);
        let damped = closed_loop(&traj, t0, 7.0, offset(), Sign::Consistent, damped());
        println!(
            "{}",
            damped.summary(&format!("transition from {t0} s, Q_v = 50"))
        );
        assert!(
            damped.max_after(3.0).0 < 0.05,
            "Q_v = 50, t0 = {t0}: error after 3 s"
        );
        assert_eq!(damped.fallbacks, 0);
    }
}

/// The sign of (62): u = u_d − δu* recovers; the printed u = u_d + δu* diverges. Also the
/// direction at hover: 1 m below the reference, the thrust command exceeds a_T,d.
#[test]
fn command_sign_by_the_closed_loop() {
    let zero = Vector3::zeros();
    let hover = trajectory("hover");
    let preview = preview_at(&hover, 1.0, &zero);
    let mut mpc = Mpc::honghu();
    let below = perturbed(&preview[0], [0.0, 0.0, 1.0], [0.0; 3], [0.0; 3]);
    let cmd = mpc.step(&below, &preview, &zero);
    assert!(cmd.thrust_accel > preview[0].thrust_accel + 1.0, "{cmd:?}");
    for (name, params) in [("paper Q", MpcParams::honghu()), ("Q_v = 50", damped())] {
        let good = closed_loop(&hover, 1.0, 3.0, offset(), Sign::Consistent, params);
        let bad = closed_loop(&hover, 1.0, 3.0, offset(), Sign::Printed, params);
        let e_good = good.log.last().expect("log").1;
        let e_bad = bad.log.last().expect("log").1;
        println!("{name}: after 3 s, u_d − δu* {e_good:.4} m, printed u_d + δu* {e_bad:.1} m");
        assert!(e_good < 0.4);
        assert!(e_bad > 2.0, "printed sign unexpectedly recovers: {e_bad}");
    }
}
