//! Shared helpers of the workspace integration tests: the packaged FMUs and a log capture.

#![allow(dead_code)]

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;
use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

/// Every unit crate under `fmu/units/` (the directories with a Cargo.toml), sorted: the list the
/// packager builds, so a new unit is covered by every test that iterates over it.
pub fn units() -> Vec<String> {
    let dir = workspace().join("fmu/units");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok())
        .filter(|e| e.path().join("Cargo.toml").is_file())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert!(!names.is_empty(), "no unit crates under {}", dir.display());
    names
}

pub fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `target/fmu/<id>.fmu`, written by `cargo xtask fmus` (the README test command runs it first).
pub fn fmu_path(id: &str) -> PathBuf {
    let p = std::env::var("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|_| workspace().join("target"))
        .join("fmu")
        .join(format!("{id}.fmu"));
    assert!(
        p.is_file(),
        "{} is missing: run `cargo xtask fmus` first",
        p.display()
    );
    p
}

pub fn import(id: &str) -> Fmi2Import {
    capture_log();
    fmi::import::from_path::<Fmi2Import>(fmu_path(id)).expect("import FMU")
}

pub fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|_| panic!("no variable '{name}'"))
        .value_reference
}

pub fn vrs(import: &Fmi2Import, names: &[&str]) -> Vec<u32> {
    names.iter().map(|n| vr(import, n)).collect()
}

/// FMU log messages (the fmi crate forwards the FMI logger to `log`, target = instance name).
struct Capture;

static LOG: OnceLock<Mutex<Vec<(String, log::Level, String)>>> = OnceLock::new();

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        if record.module_path() == Some("logger") {
            LOG.get_or_init(Default::default).lock().unwrap().push((
                record.target().to_string(),
                record.level(),
                record.args().to_string(),
            ));
        }
    }
    fn flush(&self) {}
}

pub fn capture_log() {
    static INIT: OnceLock<()> = OnceLock::new();
    INIT.get_or_init(|| {
        log::set_boxed_logger(Box::new(Capture)).ok();
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// Messages logged so far by the instance called `instance`.
pub fn messages(instance: &str) -> Vec<(log::Level, String)> {
    LOG.get_or_init(Default::default)
        .lock()
        .unwrap()
        .iter()
        .filter(|(i, _, _)| i == instance)
        .map(|(_, l, m)| (*l, m.clone()))
        .collect()
}

/// Set the Real vector `base[1]` … `base[n]` of `inst` to `values`.
pub fn set_vector<I: fmi::fmi2::instance::Common>(
    imp: &Fmi2Import,
    inst: &mut I,
    base: &str,
    values: &[f64],
) {
    let names: Vec<String> = (1..=values.len()).map(|i| format!("{base}[{i}]")).collect();
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    inst.set_real(&vrs(imp, &refs), values)
        .unwrap_or_else(|e| panic!("set {base}: {e:?}"));
}

/// A quaternion as the `(w, x, y, z)` of an `attitude[4]` variable.
pub fn wxyz(q: &nalgebra::UnitQuaternion<f64>) -> [f64; 4] {
    let q = q.quaternion();
    [q.w, q.i, q.j, q.k]
}

/// The unit `id` refuses the Real parameter `param` = `value`: by `fmi2SetReal` or at
/// `fmi2ExitInitializationMode`, with an error message that names it (quoted '…' or `…`).
pub fn rejects_parameter(id: &str, param: &str, value: f64) {
    use fmi::fmi2::instance::Common;
    use fmi::traits::FmiInstance;
    let imp = import(id);
    let name = format!("{id}_bad_{}", param.replace(['[', ']', ','], "_"));
    let mut inst = imp.instantiate_cs(&name, false, true).unwrap();
    if inst.set_real(&[vr(&imp, param)], &[value]).is_ok() {
        FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
        assert!(
            Common::exit_initialization_mode(&mut inst).is_err(),
            "{id}: {param} = {value} accepted"
        );
    }
    let msgs = messages(&name);
    assert!(
        msgs.iter().any(|(l, m)| {
            *l == log::Level::Error
                && (m.contains(&format!("'{param}'")) || m.contains(&format!("`{param}`")))
        }),
        "{id}: no error naming '{param}': {msgs:?}"
    );
}

/// Flies `examples/scenarios/<scenario>` through the packaged FMUs (no plot, output in a
/// temporary directory), with `record_every` overriding the scenario's and `set` as `vtol
/// run --set` takes it (`"component.variable=value"`), and checks that it completed; the
/// report keeps the run and its recording.
pub fn fly_scenario(
    scenario: &str,
    record_every: Option<usize>,
    set: &[&str],
) -> vtol::runner::RunReport {
    fmu_path("flatness");
    let out = tempfile::tempdir().unwrap();
    let set = set
        .iter()
        .map(|s| {
            let (name, value) = s.split_once('=').expect("component.variable=value");
            (name.to_string(), vtol::value::Value::parse_loose(value))
        })
        .collect();
    let report = vtol::runner::run(&vtol::runner::RunRequest {
        target: workspace().join("examples/scenarios").join(scenario),
        out_dir: Some(out.path().to_path_buf()),
        stop_time: None,
        step: None,
        algorithm: None,
        record_every,
        set,
        no_plot: true,
    })
    .expect("run");
    assert!(
        report.summary.completed,
        "{scenario}: {:?}",
        report.summary.error
    );
    report
}

/// Model Exchange against a sample sequence: the instance `me` (parameters set, not yet
/// initialized) gets the inputs of sample 0 and is initialized, and its outputs are `want[0]`;
/// at each announced time event `k dt` the inputs of sample k are set, the outputs are still
/// `want[k − 1]` at the completed integrator step (held), and `want[k]` after the event.
pub fn me_follows_samples<T>(
    me: &mut fmi::fmi2::instance::InstanceME,
    dt: f64,
    want: &[T],
    set_inputs: &dyn Fn(&mut fmi::fmi2::instance::InstanceME, usize),
    outputs: &dyn Fn(&mut fmi::fmi2::instance::InstanceME) -> T,
    same: &dyn Fn(&T, &T, &str),
) {
    use fmi::fmi2::instance::{Common, ModelExchange};
    use fmi::traits::FmiInstance;
    set_inputs(me, 0);
    FmiInstance::enter_initialization_mode(me, None, 0.0, None).unwrap();
    Common::exit_initialization_mode(me).unwrap();
    let mut flags = fmi::EventFlags::default();
    me.new_discrete_states(&mut flags).unwrap();
    same(&outputs(me), &want[0], "sample 0");
    for (k, w) in want.iter().enumerate().skip(1) {
        let te = flags.next_event_time.expect("time event announced");
        assert!((te - k as f64 * dt).abs() < 1e-12, "event {k} at {te}");
        me.enter_continuous_time_mode().unwrap();
        me.set_time(te).unwrap();
        set_inputs(me, k);
        let (mut enter, mut term) = (false, false);
        me.completed_integrator_step(true, &mut enter, &mut term)
            .unwrap();
        same(
            &outputs(me),
            &want[k - 1],
            &format!("held before event {k}"),
        );
        me.enter_event_mode().unwrap();
        me.new_discrete_states(&mut flags).unwrap();
        same(&outputs(me), w, &format!("ME sample {k}"));
    }
}
