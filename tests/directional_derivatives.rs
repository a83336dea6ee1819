//! The packaged physical units' `fmi2GetDirectionalDerivative` against central finite
//! differences of their own `fmi2GetDerivatives` / `fmi2GetReal`, at 100 random states and
//! inputs per unit, through the shared library as an importer calls it (Model Exchange).
//!
//! Criterion: `|J_exact − J_fd| ≤ 1e-6 · max(1, |J_fd|)` for every entry ∂(output or state
//! derivative)/∂(input or state). The finite difference is central with the step
//! `h = 1e-6 · max(1, |x|)`; an entry whose difference at `h` and `h/2` disagree by more than
//! 1e-4 · max(1, |J|) has a kink (a table knot, a clamp) inside the stencil and is skipped,
//! at most 1 % of a unit's entries.

mod common;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{Common, InstanceME, ModelExchange};
use fmi::fmi2::schema::{Causality, ScalarVariableElement};
use fmi::traits::{FmiImport, FmiInstance};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// The range a known is drawn from, by the variable's base name (a physical operating range,
/// narrower than the declared limits).
fn range(unit: &str, base: &str) -> (f64, f64) {
    match (unit, base) {
        ("wind", "position") => (-300.0, -5.0),
        (_, "position") => (-50.0, 50.0),
        (_, "velocity") => (-20.0, 20.0),
        (_, "wind") => (-8.0, 8.0),
        (_, "angular_velocity") => (-3.0, 3.0),
        ("tailsitter_propulsion", "rotor_speed") => (300.0, 900.0),
        (_, "rotor_speed") => (100.0, 1100.0),
        (_, "motor_command") => (0.05, 0.95),
        (_, "motor_voltage") => (1.0, 20.0),
        (_, "thrust") => (0.0, 40.0),
        (_, "rotor_torque") => (0.0, 0.05),
        (_, "torque" | "moment" | "aero_moment" | "wing_moment") => (-1.0, 1.0),
        (_, "force" | "aero_force" | "wing_force") => (-20.0, 20.0),
        other => panic!("no test range for {other:?}"),
    }
}

/// Parameters that make the map under test a smooth one worth differentiating.
fn setup(unit: &str) -> &'static [(&'static str, f64)] {
    match unit {
        // Turbulence on, so the wind depends on the altitude.
        "wind" => &[("turbulence_w20", 15.4)],
        _ => &[],
    }
}

struct Layout {
    knowns: Vec<(u32, String)>,
    states: Vec<u32>,
    unknowns: Vec<(u32, String)>,
}

fn layout(imp: &Fmi2Import) -> Layout {
    let md = imp.model_description();
    let vars = &md.model_variables.variables;
    let states: Vec<u32> = md
        .model_structure
        .derivatives
        .unknowns
        .iter()
        .map(|u| match &vars[u.index as usize - 1].elem {
            ScalarVariableElement::Real(r) => {
                vars[r.derivative.expect("a derivative") as usize - 1].value_reference
            }
            _ => unreachable!("derivatives are Real"),
        })
        .collect();
    let real =
        |v: &&fmi::fmi2::schema::ScalarVariable| matches!(v.elem, ScalarVariableElement::Real(_));
    let knowns = vars
        .iter()
        .filter(real)
        .filter(|v| v.causality == Causality::Input || states.contains(&v.value_reference))
        .map(|v| (v.value_reference, v.name.clone()))
        .collect();
    let unknowns = vars
        .iter()
        .filter(real)
        .filter(|v| v.causality == Causality::Output || v.name.starts_with("der("))
        .map(|v| (v.value_reference, v.name.clone()))
        .collect();
    Layout {
        knowns,
        states,
        unknowns,
    }
}

fn base_name(name: &str) -> &str {
    name.split('[').next().unwrap_or(name)
}

/// A random point: every known drawn from its range, attitudes as random unit quaternions.
fn point(unit: &str, lay: &Layout, rng: &mut Pcg64) -> Vec<f64> {
    let mut x: Vec<f64> = lay
        .knowns
        .iter()
        .map(|(_, n)| {
            let (lo, hi) = if base_name(n) == "attitude" {
                (-1.0, 1.0)
            } else {
                range(unit, base_name(n))
            };
            rng.random_range(lo..hi)
        })
        .collect();
    let quaternion: Vec<usize> = (0..x.len())
        .filter(|&i| base_name(&lay.knowns[i].1) == "attitude")
        .collect();
    let norm = quaternion.iter().map(|&i| x[i] * x[i]).sum::<f64>().sqrt();
    for &i in &quaternion {
        x[i] /= norm;
    }
    x
}

/// Outputs and state derivatives at the point `x` of the knowns.
fn evaluate(inst: &mut InstanceME, lay: &Layout, x: &[f64]) -> Vec<f64> {
    let (mut states, mut inputs) = (vec![0.0; lay.states.len()], Vec::new());
    for ((vr, _), &value) in lay.knowns.iter().zip(x) {
        match lay.states.iter().position(|s| s == vr) {
            Some(i) => states[i] = value,
            None => inputs.push((*vr, value)),
        }
    }
    let (ivr, ival): (Vec<u32>, Vec<f64>) = inputs.into_iter().unzip();
    inst.set_real(&ivr, &ival).expect("set inputs");
    inst.set_continuous_states(&states).expect("set states");
    let vrs: Vec<u32> = lay.unknowns.iter().map(|(vr, _)| *vr).collect();
    let mut out = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut out).expect("get outputs");
    out
}

/// Column `j` of the exact Jacobian: the fmi 0.8 wrapper wants as many knowns as unknowns, so
/// the seeded known is listed once with seed 1 after copies of another known with seed 0.
fn exact_column(inst: &mut InstanceME, lay: &Layout, j: usize) -> Vec<f64> {
    let n = lay.unknowns.len();
    let pad = lay.knowns[(j + 1) % lay.knowns.len()].0;
    let mut knowns = vec![pad; n];
    let mut seed = vec![0.0; n];
    knowns[n - 1] = lay.knowns[j].0;
    seed[n - 1] = 1.0;
    let unknowns: Vec<u32> = lay.unknowns.iter().map(|(vr, _)| *vr).collect();
    let mut out = vec![0.0; n];
    inst.get_directional_derivative(&unknowns, &knowns, &seed, &mut out)
        .expect("fmi2GetDirectionalDerivative");
    out
}

fn central(inst: &mut InstanceME, lay: &Layout, x: &[f64], j: usize, h: f64) -> Vec<f64> {
    let (mut up, mut down) = (x.to_vec(), x.to_vec());
    up[j] += h;
    down[j] -= h;
    let (fu, fd) = (evaluate(inst, lay, &up), evaluate(inst, lay, &down));
    fu.iter()
        .zip(&fd)
        .map(|(a, b)| (a - b) / (2.0 * h))
        .collect()
}

fn check_unit(unit: &str) {
    let imp = common::import(unit);
    let lay = layout(&imp);
    assert!(!lay.knowns.is_empty() && !lay.unknowns.is_empty(), "{unit}");
    let mut inst = imp
        .instantiate_me(&format!("{unit}_dd"), false, false)
        .unwrap();
    let (pvrs, pvals): (Vec<u32>, Vec<f64>) = setup(unit)
        .iter()
        .map(|(n, x)| (common::vr(&imp, n), *x))
        .unzip();
    inst.set_real(&pvrs, &pvals).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    inst.enter_continuous_time_mode().unwrap();
    let mut rng = Pcg64::seed_from_u64(0x5eed_0000 + unit.len() as u64);
    let (mut worst, mut checked, mut skipped) = (0.0f64, 0usize, 0usize);
    for _ in 0..100 {
        let x = point(unit, &lay, &mut rng);
        evaluate(&mut inst, &lay, &x);
        for j in 0..lay.knowns.len() {
            let exact = exact_column(&mut inst, &lay, j);
            let h = 1e-6 * x[j].abs().max(1.0);
            let fd = central(&mut inst, &lay, &x, j, h);
            let fd_half = central(&mut inst, &lay, &x, j, h / 2.0);
            evaluate(&mut inst, &lay, &x);
            for (i, (&e, &d)) in exact.iter().zip(&fd).enumerate() {
                let scale = d.abs().max(1.0);
                checked += 1;
                if (d - fd_half[i]).abs() > 1e-4 * scale {
                    skipped += 1;
                    continue;
                }
                let error = (e - d).abs() / scale;
                worst = worst.max(error);
                assert!(
                    error <= 1e-6,
                    "{unit}: d {} / d {} at {x:?}: exact {e}, finite difference {d}",
                    lay.unknowns[i].1,
                    lay.knowns[j].1
                );
            }
        }
    }
    assert!(
        skipped * 100 <= checked,
        "{unit}: {skipped} of {checked} entries straddle a kink"
    );
    println!("{unit}: worst relative error {worst:.1e}, {skipped} of {checked} entries skipped");
}

#[test]
fn tailsitter_dynamics_derivatives_are_exact() {
    check_unit("tailsitter_dynamics");
}

#[test]
fn tailsitter_aero_derivatives_are_exact() {
    check_unit("tailsitter_aero");
}

#[test]
fn tailsitter_propulsion_derivatives_are_exact() {
    check_unit("tailsitter_propulsion");
}

#[test]
fn wind_derivatives_are_exact() {
    check_unit("wind");
}

#[test]
fn annular_dynamics_derivatives_are_exact() {
    check_unit("annular_dynamics");
}

#[test]
fn annular_wing_aero_derivatives_are_exact() {
    check_unit("annular_wing_aero");
}

#[test]
fn annular_propellers_derivatives_are_exact() {
    check_unit("annular_propellers");
}

/// Exactly the physical units say `providesDirectionalDerivative="true"`.
#[test]
fn the_physical_units_and_only_they_provide_derivatives() {
    let physical = [
        "annular_dynamics",
        "annular_propellers",
        "annular_wing_aero",
        "tailsitter_aero",
        "tailsitter_dynamics",
        "tailsitter_propulsion",
        "wind",
    ];
    for unit in common::units() {
        let imp = common::import(&unit);
        let md = imp.model_description();
        let me = md
            .model_exchange
            .as_ref()
            .unwrap()
            .provides_directional_derivative;
        let cs = md
            .co_simulation
            .as_ref()
            .unwrap()
            .provides_directional_derivative;
        let want = physical.contains(&unit.as_str());
        assert_eq!((me, cs), (Some(want), Some(want)), "{unit}");
    }
}
