//! `cargo bench --bench fmu`: one Co-Simulation step of each packaged unit, through the shared
//! library as an importer calls it (run `cargo xtask fmus` first).
//! Targets: `fmu/dynamics_do_step` ≤ 2 µs median for a 1 ms `fmi2DoStep`;
//! `fmu/dynamics_directional_derivative` ≤ 2 µs median for one `fmi2GetDirectionalDerivative`
//! of `tailsitter_dynamics` (all 13 state derivatives, one seed over the 13 states).

use criterion::{Criterion, criterion_group, criterion_main};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiInstance};
use std::path::PathBuf;

fn fmu(id: &str) -> Fmi2Import {
    // Where `cargo xtask fmus` wrote them: `$CARGO_TARGET_DIR/fmu`, else the workspace's target/.
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target"));
    let path = target.join(format!("fmu/{id}.fmu"));
    fmi::import::from_path(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (run `cargo xtask fmus`)", path.display()))
}

fn vr(imp: &Fmi2Import, name: &str) -> u32 {
    imp.model_description()
        .model_variable_by_name(name)
        .unwrap()
        .value_reference
}

fn bench_do_step(c: &mut Criterion, id: &str, bench: &str, inputs: &[(&str, f64)]) {
    let imp = fmu(id);
    let mut inst = imp.instantiate_cs("bench", false, false).unwrap();
    let vrs: Vec<u32> = inputs.iter().map(|(n, _)| vr(&imp, n)).collect();
    let vals: Vec<f64> = inputs.iter().map(|(_, v)| *v).collect();
    inst.set_real(&vrs, &vals).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let h = 1e-3;
    let mut k = 0u64;
    c.bench_function(bench, |b| {
        b.iter(|| {
            inst.do_step(k as f64 * h, h, true).unwrap();
            k += 1;
        })
    });
}

/// One directional derivative of every state derivative along one seed over all states, in
/// Model Exchange at a tumbling, thrusting state.
fn bench_directional_derivative(c: &mut Criterion) {
    use fmi::fmi2::instance::ModelExchange;
    let imp = fmu("tailsitter_dynamics");
    let mut inst = imp.instantiate_me("bench", false, false).unwrap();
    let md = imp.model_description();
    let states: Vec<u32> = ["position", "velocity", "attitude", "angular_velocity"]
        .iter()
        .flat_map(|base| {
            let n = if *base == "attitude" { 4 } else { 3 };
            (1..=n).map(move |i| format!("{base}[{i}]"))
        })
        .map(|name| vr(&imp, &name))
        .collect();
    let derivatives: Vec<u32> = md
        .model_variables
        .variables
        .iter()
        .filter(|v| v.name.starts_with("der("))
        .map(|v| v.value_reference)
        .collect();
    assert_eq!((states.len(), derivatives.len()), (13, 13));
    inst.set_real(
        &[vr(&imp, "thrust"), vr(&imp, "angular_velocity[3]")],
        &[24.0, 0.3],
    )
    .unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    inst.enter_continuous_time_mode().unwrap();
    let seed: Vec<f64> = (0..13).map(|i| 0.1 * (i as f64 + 1.0)).collect();
    let mut out = vec![0.0; 13];
    c.bench_function("fmu/dynamics_directional_derivative", |b| {
        b.iter(|| {
            inst.get_directional_derivative(&derivatives, &states, &seed, &mut out)
                .unwrap();
        })
    });
}

fn benches(c: &mut Criterion) {
    bench_directional_derivative(c);
    // A tumbling body with thrust and torque (not a trivial fixed point).
    bench_do_step(
        c,
        "tailsitter_dynamics",
        "fmu/dynamics_do_step",
        &[
            ("thrust", 24.0),
            ("torque[1]", 1e-4),
            ("torque[2]", 2e-4),
            ("angular_velocity[3]", 0.3),
        ],
    );
    bench_do_step(
        c,
        "tailsitter_aero",
        "fmu/aero_do_step",
        &[
            ("velocity[1]", 18.0),
            ("velocity[3]", 1.0),
            ("wind[2]", 2.0),
        ],
    );
    bench_do_step(
        c,
        "wind",
        "fmu/wind_do_step_turbulent",
        &[("position[3]", -50.0), ("turbulence_w20", 7.7)],
    );
}

criterion_group!(fmu_benches, benches);
criterion_main!(fmu_benches);
