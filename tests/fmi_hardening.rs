//! Every packaged unit against a hostile caller, through the C ABI (raw `fmi2*` calls on the
//! shared library of each `.fmu`): unbounded steps, states of other units and interfaces,
//! corrupted serialized states, file parameters that leave `resources/` or are not tables, huge
//! strings, values that make results non-finite, the Co-Simulation-only status functions and
//! bad experiment setups, reproducibility, and — in all of it — no caught panic in the log and
//! no message longer than a few hundred characters.
//!
//! Tests that could hang or crash the process on a broken build (a step that never returns, a
//! foreign in-memory state) run each unit in a child run of this binary, which a watchdog kills
//! when one call takes longer than `CALL_LIMIT`; their failures are reported per unit.

mod fmi2_raw;

use fmi2_raw::*;
use rand::{Rng, SeedableRng};
use std::collections::BTreeMap;
use std::path::Path;

/// The communication step of the ordinary steps around a bad call (s).
const STEP: f64 = 1e-3;
/// Outputs that measure wall-clock time (the MPC's solve time): excluded from comparisons.
const WALL_CLOCK_OUTPUTS: [&str; 1] = ["solve_time"];
/// Sampled units whose sample is a function of the inputs and the sample time only, by
/// construction: they jump over samples, so any finite step works. (Other sampled units may
/// declare the same; their jumps are checked against stepping every sample.)
const MEMORYLESS_SAMPLERS: [&str; 1] = ["sensors/white"];
/// Nominal sensor noise (2 cm, 5 cm/s, 0.5°, 0.5°/s) so that every sample differs.
const NOISY_SENSORS: [(&str, &str); 4] = [
    ("position_std", "0.02"),
    ("velocity_std", "0.05"),
    ("attitude_std", "0.0087"),
    ("angular_velocity_std", "0.0087"),
];

/// `unit/configuration` for every unit: the units whose memory depends on a parameter run in
/// both settings.
fn configurations() -> Vec<String> {
    units()
        .into_iter()
        .flat_map(|id| match id.as_str() {
            "sensors" => vec!["sensors/white".into(), "sensors/gauss-markov".into()],
            "annular_wing_aero" => vec![
                "annular_wing_aero/mean".into(),
                "annular_wing_aero/noise".into(),
            ],
            _ => vec![format!("{id}/default")],
        })
        .collect()
}

fn config_parameters(config: &str) -> Vec<(&'static str, &'static str)> {
    match config {
        "sensors/white" => NOISY_SENSORS.to_vec(),
        "sensors/gauss-markov" => {
            [NOISY_SENSORS.as_slice(), &[("correlation_time", "0.05")]].concat()
        }
        "annular_wing_aero/noise" => vec![("noise_enabled", "true")],
        _ => Vec::new(),
    }
}

fn unit_of(config: &str) -> &str {
    config.split('/').next().unwrap()
}

/// What the work bound lets a unit do with a step that needs more internal steps than the bound.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Bound {
    /// No internal steps (stateless, unsampled) or a memoryless sampler: it must take the step.
    Jump,
    /// Integrating units: they must refuse it.
    Refuse,
    /// Sampled units with memory refuse; one declared memoryless may jump (checked against
    /// stepping every sample).
    Either,
}

fn bound(fmu: &Fmu, config: &str) -> Bound {
    if fmu.n_states > 0 {
        Bound::Refuse
    } else if MEMORYLESS_SAMPLERS.contains(&config)
        || fmu.sample_period().is_none()
        || config == "annular_wing_aero/mean"
    {
        Bound::Jump
    } else {
        Bound::Either
    }
}

/// A step size that needs more internal steps than the bound (samples, or 1 ms RK4 substeps).
fn over_the_bound(fmu: &Fmu) -> f64 {
    (MAX_STEPS_PER_CALL + 1000) as f64 * fmu.sample_period().unwrap_or(STEP)
}

/// Real outputs compared between runs (all but wall-clock measurements).
fn compared_outputs(fmu: &Fmu) -> Vec<u32> {
    fmu.vars_where(|v| {
        v.ty == Some(Ty::Real) && v.is("output") && !WALL_CLOCK_OUTPUTS.contains(&v.name.as_str())
    })
    .iter()
    .map(|v| v.vr)
    .collect()
}

/// The first output where `a` and `b` differ by more than `tol` (relative to max(1, |b|)).
fn first_difference(fmu: &Fmu, vrs: &[u32], a: &[f64], b: &[f64], tol: f64) -> Option<String> {
    vrs.iter().zip(a.iter().zip(b)).find_map(|(&vr, (&x, &y))| {
        let same = x.to_bits() == y.to_bits() || (x - y).abs() <= tol * y.abs().max(1.0);
        (!same).then(|| format!("'{}' = {x:e} vs {y:e}", fmu.name_of(Ty::Real, vr)))
    })
}

/// Everything wrong in an instance's log: caught panics and over-long messages.
fn log_problems(inst: &Inst) -> Vec<String> {
    message_problems(&inst.messages())
        .into_iter()
        .map(|p| format!("{}: {p}", inst.name))
        .collect()
}

fn error_messages(inst: &Inst) -> Vec<String> {
    inst.messages()
        .into_iter()
        .filter(|(l, _)| *l == log::Level::Error)
        .map(|(_, m)| m)
        .collect()
}

// ---- Item 1: unbounded steps ----

/// A Co-Simulation instance in `config`, initialized at 0 and stepped `steps` times.
struct Run<'f> {
    inst: Inst<'f>,
    t: f64,
}

impl<'f> Run<'f> {
    fn start(fmu: &'f Fmu, config: &str, purpose: &str, steps: usize) -> Result<Run<'f>, String> {
        let inst = Inst::cs(fmu, purpose);
        for (name, value) in config_parameters(config) {
            if inst.set_text(name, value) != OK {
                return Err(format!("{config}: cannot set {name} = {value}"));
            }
        }
        // Inputs off their start values, so that memory (integrators, filters) shows.
        for v in fmu.vars_where(|v| v.is("input") && v.ty == Some(Ty::Real)) {
            let x = v.start_real().unwrap_or(0.0) + 0.01 * (1 + v.vr % 3) as f64;
            inst.set_reals(&[v.vr], &[x]);
        }
        if watched(|| format!("{config}: initialization"), || inst.init(0.0)) != OK {
            return Err(format!(
                "{config}: initialization failed: {:?}",
                inst.messages()
            ));
        }
        let mut run = Run { inst, t: 0.0 };
        for _ in 0..steps {
            run.step(STEP)?;
        }
        Ok(run)
    }

    fn step(&mut self, h: f64) -> Result<(), String> {
        let (t, inst) = (self.t, &self.inst);
        let s = watched(
            || format!("{}: fmi2DoStep({t}, {h})", inst.name),
            || inst.do_step(t, h),
        );
        if s != OK {
            return Err(format!(
                "{}: fmi2DoStep({}, {h}) = {}: {:?}",
                self.inst.name,
                self.t,
                status_name(s),
                self.inst.messages()
            ));
        }
        self.t += h;
        Ok(())
    }

    fn outputs(&self) -> Vec<f64> {
        let (s, v) = self.inst.get_reals(&compared_outputs(self.inst.fmu));
        assert_eq!(
            s,
            OK,
            "{}: fmi2GetReal {:?}",
            self.inst.name,
            self.inst.messages()
        );
        v
    }
}

/// Does the log say the step was refused by the work bound: a message about steps that names
/// the limit as a number of its own (not as the digits of a time)?
fn names_the_bound(inst: &Inst) -> bool {
    let limit = MAX_STEPS_PER_CALL.to_string();
    error_messages(inst).iter().any(|m| {
        let plain = m.replace(['_', ','], "");
        plain.contains("step")
            && plain.match_indices(&limit).any(|(i, _)| {
                let before = plain[..i].chars().next_back();
                let after = plain[i + limit.len()..].chars().next();
                !before.is_some_and(|c| c.is_ascii_digit() || c == '.')
                    && !after.is_some_and(|c| c.is_ascii_digit() || c == '.' || c == 'e')
            })
    })
}

/// One bad `fmi2DoStep` after ten ordinary steps: its status, and whether the instance goes on
/// exactly like one that never saw the call. `h = None`: the smallest h > 0 with t + h == t.
fn bad_step(
    fmu: &Fmu,
    config: &str,
    label: &str,
    h: Option<f64>,
    reference: &[f64],
) -> Vec<String> {
    let run = match Run::start(fmu, config, label, 10) {
        Ok(r) => r,
        Err(e) => return vec![e],
    };
    let t = run.t;
    let h = h.unwrap_or(t * f64::EPSILON * 0.25);
    let status = watched(
        || format!("{config}: fmi2DoStep({t}, {h:e})"),
        || run.inst.do_step(t, h),
    );
    let context = format!(
        "{config}: fmi2DoStep({t}, {label} = {h:e}) = {}",
        status_name(status)
    );
    let errors = error_messages(&run.inst);
    let non_finite = errors.iter().any(|m| m.contains("non-finite"));
    // FMI 2.0 §4.2.2: communicationStepSize must be > 0.
    let legal = h > 0.0 && h.is_finite();
    let tiny = legal && t + h == t;
    let past_2_53 = fmu
        .sample_period()
        .is_some_and(|p| (t + h) / p > 9_007_199_254_740_992.0)
        && status == ERROR
        && errors.iter().any(|m| m.contains("2^53"));
    let mut fails = Vec::new();
    let mut fail = |why: &str| fails.push(format!("{context}: {why}: {errors:?}"));
    if !legal {
        if status != ERROR {
            fail("must be Error");
        }
    } else if !tiny {
        match bound(fmu, config) {
            Bound::Refuse if status != ERROR || !names_the_bound(&run.inst) => fail(&format!(
                "must be refused with a message naming the bound of {MAX_STEPS_PER_CALL} steps"
            )),
            // At t = 1e308 the outputs may overflow: a named non-finite output is the answer.
            // A jump past sample index 2^53 is refused as documented: there consecutive sample
            // instants are no longer distinct.
            Bound::Jump if status != OK && !(h > 1e300 && non_finite) && !past_2_53 => fail(
                "this unit takes no internal steps or jumps over samples: any finite step works",
            ),
            Bound::Either
                if status == ERROR && !non_finite && !names_the_bound(&run.inst) && !past_2_53 =>
            {
                fail(&format!(
                    "refused without naming the bound of {MAX_STEPS_PER_CALL} steps"
                ))
            }
            _ => {}
        }
    }
    if status == OK && !tiny {
        let (s, v) = run.inst.get_reals(&fmu.output_vrs());
        if s == OK && v.iter().any(|x| !x.is_finite()) {
            fails.push(format!(
                "{context}, and then fmi2GetReal gives non-finite outputs with OK"
            ));
        }
        fails.extend(log_problems(&run.inst));
    } else if status == ERROR && non_finite {
        fails.extend(log_problems(&run.inst));
    } else {
        fails.extend(goes_on_like(run, reference, &context));
    }
    fails
}

/// After a refused call the instance is unchanged: the next ordinary step gives `reference`.
fn goes_on_like(mut run: Run, reference: &[f64], context: &str) -> Vec<String> {
    let mut fails = log_problems(&run.inst);
    if let Err(e) = run.step(STEP) {
        fails.push(format!(
            "after {context}, the next ordinary step fails: {e}"
        ));
        return fails;
    }
    let out = run.outputs();
    let fmu = run.inst.fmu;
    if let Some(d) = first_difference(fmu, &compared_outputs(fmu), &out, reference, 0.0) {
        fails.push(format!(
            "after {context}, the next step differs from an undisturbed run: {d}"
        ));
    }
    fails
}

/// Item 1, per configuration: huge, non-finite, zero, negative and vanishing steps.
fn bad_steps(config: &str) -> Vec<String> {
    let fmu = Fmu::load(unit_of(config));
    let reference = match Run::start(&fmu, config, "reference", 11) {
        Ok(r) => r.outputs(),
        Err(e) => return vec![e],
    };
    let over = over_the_bound(&fmu);
    let cases: [(&str, Option<f64>); 11] = [
        ("1e308", Some(1e308)),
        ("1e9", Some(1e9)),
        ("over the bound", Some(over)),
        ("f64::MAX", Some(f64::MAX)),
        ("+inf", Some(f64::INFINITY)),
        ("NaN", Some(f64::NAN)),
        ("-inf", Some(f64::NEG_INFINITY)),
        ("-1e-3", Some(-1e-3)),
        ("0", Some(0.0)),
        ("-0", Some(-0.0)),
        ("t + h == t", None),
    ];
    cases
        .into_iter()
        .flat_map(|(label, h)| bad_step(&fmu, config, label, h, &reference))
        .collect()
}

#[test]
fn unbounded_steps_return_at_once_and_leave_the_instance_usable() {
    run_children(
        "unbounded_steps_return_at_once_and_leave_the_instance_usable",
        &configurations(),
        bad_steps,
    );
}

/// Item 1, per configuration: a unit that takes a step needing more internal steps than the
/// bound (it claims its samples are memoryless) gives what stepping every sample gives.
fn jump_against_stepping(config: &str) -> Vec<String> {
    let fmu = Fmu::load(unit_of(config));
    if fmu.n_states > 0 {
        return Vec::new();
    }
    let period = fmu.sample_period().unwrap_or(STEP);
    let n = MAX_STEPS_PER_CALL + 1000;
    let over = n as f64 * period;
    let jump = match Run::start(&fmu, config, "jump", 0) {
        Ok(r) => r,
        Err(e) => return vec![e],
    };
    let status = watched(
        || format!("{config}: fmi2DoStep(0, {over})"),
        || jump.inst.do_step(0.0, over),
    );
    if status != OK {
        return match bound(&fmu, config) {
            Bound::Jump => vec![format!(
                "{config}: one step of {over} s = {} (memoryless: it must jump): {:?}",
                status_name(status),
                error_messages(&jump.inst)
            )],
            _ => log_problems(&jump.inst),
        };
    }
    let stepped = match Run::start(&fmu, config, "stepped", 0) {
        Ok(r) => r,
        Err(e) => return vec![e],
    };
    // Communication points k·T, the unit's own sample grid.
    for k in 0..n {
        let (t0, t1) = (k as f64 * period, (k + 1) as f64 * period);
        let s = watched(
            || format!("{config}: fmi2DoStep({t0}, {})", t1 - t0),
            || stepped.inst.do_step(t0, t1 - t0),
        );
        if s != OK {
            return vec![format!(
                "{config}: step {k} of the stepped run failed: {:?}",
                stepped.inst.messages()
            )];
        }
    }
    let (a, b) = (jump.outputs(), stepped.outputs());
    let mut fails = log_problems(&jump.inst);
    fails.extend(log_problems(&stepped.inst));
    // Warm starts (Newton's initial guess) may move the last bits, nothing more.
    if let Some(d) = first_difference(&fmu, &compared_outputs(&fmu), &a, &b, 1e-9) {
        fails.push(format!(
            "{config}: one step of {over} s differs from {n} steps of {period} s: {d}"
        ));
    }
    fails
}

#[test]
fn a_step_over_the_bound_equals_stepping_every_sample_or_is_refused() {
    run_children(
        "a_step_over_the_bound_equals_stepping_every_sample_or_is_refused",
        &configurations(),
        jump_against_stepping,
    );
}

// ---- Item 2: states of other units and interfaces, corrupted serialized states ----

fn interface_name(kind: u32) -> &'static str {
    if kind == CS { "CS" } else { "ME" }
}

/// An initialized instance of `fmu` for `kind`, a little way into the run (CS: ten steps).
fn running<'f>(fmu: &'f Fmu, kind: u32, purpose: &str) -> Inst<'f> {
    let inst = Inst::new(fmu, kind, purpose);
    assert_eq!(inst.init(0.0), OK, "{}: {:?}", inst.name, inst.messages());
    if kind == CS {
        for k in 0..10 {
            assert_eq!(
                inst.do_step(k as f64 * STEP, STEP),
                OK,
                "{:?}",
                inst.messages()
            );
        }
    }
    inst
}

/// What a state source is: the unit and interface of the instance it was taken from.
fn label(inst: &Inst) -> String {
    format!("{}/{}", inst.fmu.id, interface_name(inst.kind))
}

/// The values the instance reads now (all Reals), for "nothing changed" checks.
fn snapshot_values(inst: &Inst) -> Vec<f64> {
    inst.get_reals(&inst.fmu.real_vrs()).1
}

#[test]
fn serialized_states_of_other_units_and_interfaces_are_refused() {
    let fmus: Vec<Fmu> = units().iter().map(|id| Fmu::load(id)).collect();
    let insts: Vec<Inst> = fmus
        .iter()
        .flat_map(|f| [running(f, CS, "state-src"), running(f, ME, "state-src")])
        .collect();
    let bytes: Vec<Vec<u8>> = insts.iter().map(Inst::state_bytes).collect();
    let mut fails: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for (d, dest) in insts.iter().enumerate() {
        let entry = fails.entry(label(dest)).or_default();
        let before = snapshot_values(dest);
        for (s, src) in insts.iter().enumerate().filter(|(s, _)| *s != d) {
            let mut state: FmuState = std::ptr::null_mut();
            let status = dest.deserialize(&bytes[s], &mut state);
            // Which part of the header is wrong (a unit of the other interface: either), in
            // words or by the interfaces' names.
            const INTERFACE: [&str; 3] = ["interface", "co-simulation", "model exchange"];
            let which: &[&str] = match (src.fmu.id == dest.fmu.id, src.kind == dest.kind) {
                (true, _) => &INTERFACE,
                (false, true) => &["guid"],
                (false, false) => &["guid", INTERFACE[0], INTERFACE[1], INTERFACE[2]],
            };
            if status == OK {
                let set = dest.set_fmu_state(state);
                entry.push(format!(
                    "accepted the state of {} (then fmi2SetFMUstate = {})",
                    label(src),
                    status_name(set)
                ));
                dest.free_fmu_state(&mut state);
                // Back to its own state for the next source.
                let mut own = std::ptr::null_mut();
                dest.deserialize(&bytes[d], &mut own);
                dest.set_fmu_state(own);
                dest.free_fmu_state(&mut own);
            } else if !error_messages(dest)
                .iter()
                .any(|m| which.iter().any(|w| m.to_lowercase().contains(w)))
            {
                entry.push(format!(
                    "refused the state of {} without naming the {}",
                    label(src),
                    which.join(" or ")
                ));
            }
        }
        if snapshot_values(dest) != before {
            entry.push("its values changed although every foreign state was refused".into());
        }
        // Its own bytes still work.
        let mut own = std::ptr::null_mut();
        if dest.deserialize(&bytes[d], &mut own) != OK || dest.set_fmu_state(own) != OK {
            entry.push(format!(
                "refuses its own serialized state: {:?}",
                error_messages(dest)
            ));
        }
        dest.free_fmu_state(&mut own);
        entry.extend(log_problems(dest));
    }
    report("foreign serialized states", fails);
}

/// Fail with every unit's failures, counted per unit.
fn report(what: &str, fails: BTreeMap<String, Vec<String>>) {
    let mut text = String::new();
    for (unit, f) in fails.iter().filter(|(_, f)| !f.is_empty()) {
        // Every failure on stdout (shown with the failed test), the first few in the message.
        f.iter().for_each(|line| println!("{what}: {unit}: {line}"));
        text += &format!("\n{unit}: {} failure(s)", f.len());
        for line in f.iter().take(8) {
            text += &format!("\n    {}", clip(line, 300));
        }
    }
    assert!(text.is_empty(), "{what}:{text}");
}

/// Item 2, per destination unit: in-memory states of every other unit and interface handed to
/// its CS and ME instances (a child run: on a build without the check this is undefined
/// behaviour).
fn foreign_in_memory_states(dest_id: &str) -> Vec<String> {
    let fmus: Vec<Fmu> = units().iter().map(|id| Fmu::load(id)).collect();
    let insts: Vec<Inst> = fmus
        .iter()
        .flat_map(|f| [running(f, CS, "mem-src"), running(f, ME, "mem-src")])
        .collect();
    let mut states: Vec<FmuState> = insts
        .iter()
        .map(|i| {
            let mut s = std::ptr::null_mut();
            assert_eq!(i.get_fmu_state(&mut s), OK);
            s
        })
        .collect();
    for (d, dest) in insts
        .iter()
        .enumerate()
        .filter(|(_, i)| i.fmu.id == dest_id)
    {
        let before = snapshot_values(dest);
        for (s, src) in insts.iter().enumerate().filter(|(s, _)| *s != d) {
            let other_unit = src.fmu.id != dest.fmu.id;
            let what = format!("{} state into {}", label(src), label(dest));
            let set = watched(
                || format!("fmi2SetFMUstate({what})"),
                || dest.set_fmu_state(states[s]),
            );
            if set != ERROR {
                fail_now(&format!("fmi2SetFMUstate({what}) = {}", status_name(set)));
            }
            if other_unit {
                let (st, _) = watched(
                    || format!("serialize({what})"),
                    || dest.serialize(states[s]),
                );
                if st != ERROR {
                    fail_now(&format!(
                        "fmi2SerializedFMUstateSize/SerializeFMUstate({what}) = {}",
                        status_name(st)
                    ));
                }
            }
            let mut handle = states[s];
            let free = watched(
                || format!("fmi2FreeFMUstate({what})"),
                || dest.free_fmu_state(&mut handle),
            );
            if free != ERROR || handle != states[s] {
                fail_now(&format!(
                    "fmi2FreeFMUstate({what}) = {} (handle {})",
                    status_name(free),
                    if handle.is_null() { "nulled" } else { "kept" }
                ));
            }
        }
        if snapshot_values(dest) != before {
            fail_now(&format!(
                "{}: values changed by refused states",
                label(dest)
            ));
        }
        log_problems(dest).iter().for_each(|p| fail_now(p));
    }
    // Every owner can still use its state: nothing was freed or written by another unit.
    for (i, inst) in insts.iter().enumerate() {
        if inst.set_fmu_state(states[i]) != OK {
            fail_now(&format!(
                "{}: its own state no longer works: {:?}",
                label(inst),
                error_messages(inst)
            ));
        }
        inst.free_fmu_state(&mut states[i]);
    }
    // Reported as they happen: a crash must not lose the failures before it.
    Vec::new()
}

#[test]
fn in_memory_states_of_other_units_and_interfaces_are_refused() {
    run_children(
        "in_memory_states_of_other_units_and_interfaces_are_refused",
        &units(),
        foreign_in_memory_states,
    );
}

/// Byte strings derived from a valid serialized state, each of which must be refused.
fn corruptions(valid: &[u8], rng: &mut impl Rng) -> Vec<(String, Vec<u8>)> {
    let mut out: Vec<(String, Vec<u8>)> = Vec::new();
    let n = valid.len();
    let mut cuts: Vec<usize> = (0..n.min(300)).collect();
    cuts.extend((0..100).map(|_| rng.random_range(0..n)));
    cuts.push(n - 1);
    for k in cuts {
        out.push((format!("truncated to {k} bytes"), valid[..k].to_vec()));
    }
    for extra in [1usize, 8, 1000] {
        let mut v = valid.to_vec();
        v.extend((0..extra).map(|_| rng.random::<u8>()));
        out.push((format!("{extra} bytes appended"), v));
    }
    let mut positions: Vec<usize> = (0..n.min(256)).collect();
    positions.extend((0..1000).map(|_| rng.random_range(0..n)));
    for p in positions {
        let mut v = valid.to_vec();
        let bit = rng.random_range(0..8);
        v[p] ^= 1 << bit;
        out.push((format!("bit {bit} of byte {p} flipped"), v));
    }
    for _ in 0..100 {
        let len = rng.random_range(0..2 * n);
        out.push((
            format!("{len} random bytes"),
            (0..len).map(|_| rng.random()).collect(),
        ));
    }
    // The valid header with a random body.
    for keep in [14usize, 32, 64, 128] {
        let keep = keep.min(n);
        let mut v = valid[..keep].to_vec();
        v.extend((keep..n).map(|_| rng.random::<u8>()));
        out.push((format!("first {keep} bytes kept, the rest random"), v));
    }
    out
}

#[test]
fn truncated_corrupted_and_random_serialized_states_are_refused() {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(0x5eed_57a7e);
    let mut fails: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for id in units() {
        let fmu = Fmu::load(&id);
        for kind in [CS, ME] {
            let inst = running(&fmu, kind, "corrupt");
            let entry = fails.entry(label(&inst)).or_default();
            let valid = inst.state_bytes();
            let mut accepted = 0;
            for (what, bytes) in corruptions(&valid, &mut rng) {
                let mut state: FmuState = std::ptr::null_mut();
                if inst.deserialize(&bytes, &mut state) != ERROR {
                    accepted += 1;
                    if accepted <= 5 {
                        entry.push(format!("accepted: {what}"));
                    }
                    inst.free_fmu_state(&mut state);
                }
            }
            if accepted > 5 {
                entry.push(format!("… {accepted} corrupted states accepted in all"));
            }
            let mut state: FmuState = std::ptr::null_mut();
            if inst.deserialize(&valid, &mut state) != OK || inst.set_fmu_state(state) != OK {
                entry.push("refuses its own valid state".into());
            }
            inst.free_fmu_state(&mut state);
            entry.extend(log_problems(&inst));
        }
    }
    report("corrupted serialized states", fails);
}

// ---- Item 3: file parameters, file contents and long values in the log ----

/// String parameters that name a file: their start value is a file in `resources/`.
fn file_parameters(fmu: &Fmu) -> Vec<(String, String)> {
    fmu.vars_where(|v| v.ty == Some(Ty::String) && v.is("parameter"))
        .into_iter()
        .filter_map(|v| {
            let d = v.start.clone()?;
            (!d.is_empty() && fmu.resources.join(&d).is_file()).then(|| (v.name.clone(), d))
        })
        .collect()
}

/// A CS instance with resources at `resources` and `parameter = value`, through
/// exitInitializationMode: the first status that is not OK (or OK), and the instance.
fn init_with<'f>(
    fmu: &'f Fmu,
    resources: &str,
    parameter: &str,
    value: &str,
) -> (Status, Inst<'f>) {
    let name = unique_name(fmu, "file");
    let inst = Inst::instantiate(fmu, CS, &name, Some(&fmu.guid), Some(resources))
        .unwrap_or_else(|| panic!("{name}: instantiate: {:?}", messages(&name)));
    let s = inst.set_string(parameter, value);
    let s = if s == OK { inst.init(0.0) } else { s };
    (s, inst)
}

/// Does `msg` name `file` with a position, `<file>:<line>:<column>`?
fn names_position(msg: &str, file: &str) -> bool {
    msg.match_indices(file).any(|(i, _)| {
        let rest = &msg[i + file.len()..];
        let mut parts = rest.splitn(3, ':');
        parts.next() == Some("")
            && parts
                .next()
                .is_some_and(|l| !l.is_empty() && l.chars().all(|c| c.is_ascii_digit()))
            && parts
                .next()
                .is_some_and(|c| c.starts_with(|ch: char| ch.is_ascii_digit()))
    })
}

#[test]
fn bare_file_names_resolve_inside_resources_only() {
    let mut fails: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for id in units() {
        let fmu = Fmu::load(&id);
        for (param, default) in file_parameters(&fmu) {
            let entry = fails.entry(format!("{id}.{param}")).or_default();
            let ext = Path::new(&default)
                .extension()
                .unwrap()
                .to_string_lossy()
                .into_owned();
            // A copy of resources/ with a symlink out of it (to a valid file) and one within it.
            let dir = tempfile::tempdir().unwrap();
            let res = dir.path().join("resources");
            std::fs::create_dir(&res).unwrap();
            for f in std::fs::read_dir(&fmu.resources).unwrap().flatten() {
                std::fs::copy(f.path(), res.join(f.file_name())).unwrap();
            }
            let outside = dir.path().join(format!("outside.{ext}"));
            std::fs::copy(res.join(&default), &outside).unwrap();
            std::os::unix::fs::symlink(&outside, res.join(format!("escape.{ext}"))).unwrap();
            std::os::unix::fs::symlink(res.join(&default), res.join(format!("alias.{ext}")))
                .unwrap();
            let own = fmu.resource_uri.clone();
            let copy = file_uri(&res);
            let absolute = fmu.resources.join(&default).display().to_string();
            let uri = url::Url::from_file_path(fmu.resources.join(&default))
                .unwrap()
                .to_string();
            let allowed = [
                (own.clone(), default.clone()),
                (own.clone(), absolute),
                (own.clone(), uri),
                (own.clone(), format!("../resources/{default}")),
                (copy.clone(), default.clone()),
                (copy.clone(), format!("alias.{ext}")),
            ];
            for (resources, value) in allowed {
                let (s, inst) = init_with(&fmu, &resources, &param, &value);
                if s != OK {
                    entry.push(format!("'{value}' is refused: {:?}", error_messages(&inst)));
                }
                entry.extend(log_problems(&inst));
            }
            let escaping = [
                (own.clone(), "../modelDescription.xml".to_string()),
                (own.clone(), "./../modelDescription.xml".to_string()),
                (own.clone(), format!("../binaries/linux64/{id}.so")),
                (
                    own.clone(),
                    "../resources/../modelDescription.xml".to_string(),
                ),
                (copy.clone(), format!("escape.{ext}")),
                (copy.clone(), format!("../outside.{ext}")),
            ];
            for (resources, value) in escaping {
                let (s, inst) = init_with(&fmu, &resources, &param, &value);
                let said = error_messages(&inst).iter().any(|m| m.contains("outside"));
                if s != ERROR || !said {
                    entry.push(format!(
                        "'{value}' = {}, must be Error '… resolves outside the FMU's resources \
                         folder': {:?}",
                        status_name(s),
                        error_messages(&inst)
                    ));
                }
                entry.extend(log_problems(&inst));
            }
        }
    }
    report("file parameters", fails);
}

/// Files that are not what a file parameter expects, each with a marker that must never reach
/// the log: (file name, content, marker).
fn unparsable_files(valid: &[u8], rng: &mut impl Rng) -> Vec<(&'static str, Vec<u8>, String)> {
    let mut marker = |tag: &str| format!("{tag}{:016x}", rng.random::<u64>());
    let (m1, m2, m3, m4, m5) = (
        marker("PW"),
        marker("ENV"),
        marker("BIN"),
        marker("ROW"),
        marker("TOP"),
    );
    let passwd = format!(
        "root:x:0:0:{m1}:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n"
    );
    let environ = format!("SECRET_TOKEN={m2}\0PATH=/usr/bin:/bin\0HOME=/home/{m2}\0");
    let mut binary: Vec<u8> = (0..4096).map(|_| rng.random()).collect();
    binary[100..100 + m3.len()].copy_from_slice(m3.as_bytes());
    binary[..m3.len()].copy_from_slice(m3.as_bytes());
    // The valid file with its 20th line replaced, and with garbage in its first line.
    let text = String::from_utf8_lossy(valid);
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let row = lines.len().min(20) - 1;
    lines[row] = format!("0,0,{m4},1,2,3,4,5");
    let bad_row = lines.join("\n").into_bytes();
    let bad_top = format!("{m5}{text}").into_bytes();
    vec![
        ("passwd", passwd.into_bytes(), m1),
        ("environ", environ.into_bytes(), m2),
        ("binary.bin", binary, m3),
        ("bad_row", bad_row, m4),
        ("bad_top", bad_top, m5),
    ]
}

#[test]
fn files_that_do_not_parse_are_reported_by_position_never_by_content() {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(0xf11e);
    let mut fails: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let path_value = std::env::var("PATH").unwrap_or_default();
    for id in units() {
        let fmu = Fmu::load(&id);
        for (param, default) in file_parameters(&fmu) {
            let entry = fails.entry(format!("{id}.{param}")).or_default();
            let valid = std::fs::read(fmu.resources.join(&default)).unwrap();
            let dir = tempfile::tempdir().unwrap();
            let mut cases: Vec<(String, String, Vec<String>)> = Vec::new();
            for (name, content, marker) in unparsable_files(&valid, &mut rng) {
                let path = dir.path().join(name);
                std::fs::write(&path, content).unwrap();
                cases.push((path.display().to_string(), name.to_string(), vec![marker]));
            }
            let uri = url::Url::from_file_path(dir.path().join("passwd"))
                .unwrap()
                .to_string();
            cases.push((uri, "passwd".into(), vec!["root:x:0:0".into()]));
            if Path::new("/etc/passwd").is_file() {
                cases.push((
                    "/etc/passwd".into(),
                    "passwd".into(),
                    vec!["root:x:0:0".into()],
                ));
            }
            if std::fs::read("/proc/self/environ").is_ok() && path_value.len() > 8 {
                cases.push((
                    "/proc/self/environ".into(),
                    "environ".into(),
                    vec![path_value.clone(), "PATH=".into()],
                ));
            }
            for (value, file, secrets) in cases {
                let (s, inst) = init_with(&fmu, &fmu.resource_uri, &param, &value);
                let msgs = inst.messages();
                if s != ERROR {
                    entry.push(format!("'{value}' = {}, must be Error", status_name(s)));
                }
                if !msgs
                    .iter()
                    .any(|(_, m)| names_position(m, &file) && m.contains("expected"))
                {
                    entry.push(format!(
                        "'{value}': no message '<file>:<line>:<column>: expected …': {:?}",
                        msgs.iter().map(|(_, m)| clip(m, 200)).collect::<Vec<_>>()
                    ));
                }
                for secret in &secrets {
                    if let Some((_, m)) = msgs.iter().find(|(_, m)| m.contains(secret.as_str())) {
                        entry.push(format!(
                            "'{value}': the log echoes its content: {}",
                            clip(m, 200)
                        ));
                    }
                }
                entry.extend(log_problems(&inst));
            }
        }
    }
    report("unparsable files", fails);
}

/// No message of `instance` is longer than the bound or repeats `filler` 1000 times.
fn cut_problems(instance: &str, filler: char) -> Vec<String> {
    let run: String = std::iter::repeat_n(filler, 1000).collect();
    let msgs = messages(instance);
    let mut out = message_problems(&msgs);
    if msgs.iter().any(|(_, m)| m.contains(&run)) {
        out.push(format!(
            "a message repeats the 1 MB value ({filler:?} × 1000 or more)"
        ));
    }
    out.into_iter()
        .map(|p| format!("{instance}: {p}"))
        .collect()
}

#[test]
fn megabyte_values_are_cut_in_every_message() {
    const MB: usize = 1 << 20;
    let big = |c: char| std::iter::repeat_n(c, MB).collect::<String>();
    let mut fails: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for id in units() {
        let fmu = Fmu::load(&id);
        let entry = fails.entry(id.clone()).or_default();
        // fmi2Instantiate arguments: a GUID, a resource location that is no URI, a long URI.
        let attempts = [
            (
                Some(format!("{{{}}}", big('f'))),
                fmu.resource_uri.clone(),
                'f',
            ),
            (Some(fmu.guid.clone()), big('r'), 'r'),
            (Some(fmu.guid.clone()), format!("file:///{}", big('u')), 'u'),
        ];
        for (guid, resources, filler) in attempts {
            let name = unique_name(&fmu, "big-arg");
            if let Some(inst) =
                Inst::instantiate(&fmu, CS, &name, guid.as_deref(), Some(&resources))
            {
                inst.init(0.0);
            }
            entry.extend(cut_problems(&name, filler));
        }
        // A log category of 1 MB.
        let inst = Inst::cs(&fmu, "big-category");
        inst.set_debug_logging(true, &[&big('c')]);
        entry.extend(cut_problems(&inst.name, 'c'));
        // Every String parameter: a bare name, an absolute path and a URI of 1 MB.
        for v in fmu.vars_where(|v| v.ty == Some(Ty::String) && v.is("parameter")) {
            for (value, filler) in [
                (big('a'), 'a'),
                (format!("/{}", big('b')), 'b'),
                (format!("file:///{}", big('d')), 'd'),
            ] {
                let (_, inst) = init_with(&fmu, &fmu.resource_uri, &v.name, &value);
                entry.extend(cut_problems(&inst.name, filler));
            }
        }
    }
    report("1 MB values", fails);
}

// ---- Item 4: non-finite results never come with fmi2OK ----

/// Values at the edge of the doubles, and each variable's declared bounds.
fn hostile_values(v: &Var) -> Vec<f64> {
    let mut out = vec![1e308, -1e308, f64::MAX, f64::MIN, 5e-324, -5e-324, 1e-308];
    out.extend(v.min.into_iter().chain(v.max).filter(|x| x.is_finite()));
    out
}

/// How one hostile value ended: refused at some stage (with the messages), or taken through
/// every stage with finite results.
struct Outcome {
    refused: bool,
    fails: Vec<String>,
}

/// Read every Real: with fmi2OK they must all be finite. Returns the status.
fn read_finite(inst: &Inst, case: &str, stage: &str, fails: &mut Vec<String>) -> Status {
    let vrs = inst.fmu.real_vrs();
    let (s, v) = watched(
        || format!("{case}: fmi2GetReal {stage}"),
        || inst.get_reals(&vrs),
    );
    if s == OK
        && fails.is_empty()
        && let Some((vr, x)) = vrs.iter().zip(&v).find(|(_, x)| !x.is_finite())
    {
        fails.push(format!(
            "{case}: '{}' = {x} read with fmi2OK {stage}",
            inst.fmu.name_of(Ty::Real, *vr)
        ));
    }
    s
}

/// Take an instance with a hostile value through evaluation: outputs, two CS steps (across
/// samples) or ME derivatives in event and continuous-time mode. Stops at the first refusal.
fn exercise(inst: &Inst, case: &str) -> Outcome {
    let mut fails = Vec::new();
    let mut refused = read_finite(inst, case, "after initialization", &mut fails) != OK;
    if inst.kind == CS {
        let mut t = 0.0;
        for h in [STEP, 0.05] {
            if refused {
                break;
            }
            refused = watched(
                || format!("{case}: fmi2DoStep({t}, {h})"),
                || inst.do_step(t, h),
            ) != OK
                || read_finite(
                    inst,
                    case,
                    &format!("after a step to {}", t + h),
                    &mut fails,
                ) != OK;
            t += h;
        }
    } else {
        for stage in ["in event mode", "in continuous-time mode at t = 0.05"] {
            if refused {
                break;
            }
            if stage != "in event mode" {
                inst.enter_continuous_time_mode();
                inst.set_time(0.05);
            }
            let (s, dx) = watched(
                || format!("{case}: fmi2GetDerivatives"),
                || inst.get_derivatives(),
            );
            if s == OK && fails.is_empty() && dx.iter().any(|x| !x.is_finite()) {
                fails.push(format!(
                    "{case}: fmi2GetDerivatives gives {dx:?} with fmi2OK {stage}"
                ));
            }
            refused = s != OK || read_finite(inst, case, stage, &mut fails) != OK;
        }
    }
    Outcome { refused, fails }
}

/// The cases the fuzzing found (unit, variable, value): each must be refused, naming a variable.
const KNOWN_NON_FINITE: [(&str, &str, f64); 9] = [
    ("wind", "turbulence_w20", 1e308),
    ("rate_controller", "max_rotor_speed", 5e-324),
    ("tailsitter_aero", "velocity[1]", 1e308),
    ("tailsitter_aero", "wind[3]", -1e308),
    ("annular_wing_aero", "velocity[1]", -1e308),
    ("annular_wing_aero", "wind[2]", 1e308),
    ("annular_propellers", "velocity[1]", 1e308),
    ("annular_propellers", "wind[1]", -1e308),
    ("tailsitter_aero", "velocity[3]", -1e308),
];

/// One hostile value of `v` in a fresh evaluation, counting it against the known cases.
fn hostile_case(inst: &Inst, v: &Var, x: f64, fails: &mut Vec<String>) {
    let case = format!(
        "{}/{}: {} = {x:e}",
        inst.fmu.id,
        interface_name(inst.kind),
        v.name
    );
    let set = inst.set_reals(&[v.vr], &[x]);
    // Refused at set time, or (a parameter) at initialization, or else evaluated.
    let refused_early = set != OK
        || (v.is("parameter")
            && watched(|| format!("{case}: initialization"), || inst.init(0.0)) != OK);
    let outcome = if refused_early {
        Outcome {
            refused: true,
            fails: Vec::new(),
        }
    } else {
        exercise(inst, &case)
    };
    fails.extend(outcome.fails);
    let known = KNOWN_NON_FINITE
        .iter()
        .any(|(u, n, k)| *u == inst.fmu.id && *n == v.name && *k == x);
    if known {
        let names = inst.fmu.vars.iter().any(|w| {
            error_messages(inst)
                .iter()
                .any(|m| m.contains(&format!("'{}'", w.name)))
        });
        if !outcome.refused || !names {
            fails.push(format!(
                "{case}: must be refused at set time or at evaluation, naming the variable: {:?}",
                error_messages(inst)
            ));
        }
    }
    fails.extend(log_problems(inst));
}

/// Item 4, per unit: every Real parameter and input at the edge of the doubles and at its
/// declared bounds, in CS and ME.
fn non_finite_sweep(id: &str) -> Vec<String> {
    let fmu = Fmu::load(id);
    let mut fails = Vec::new();
    for kind in [CS, ME] {
        for p in fmu.vars_where(|v| v.ty == Some(Ty::Real) && v.is("parameter")) {
            for x in hostile_values(p) {
                let inst = Inst::new(&fmu, kind, "param");
                hostile_case(&inst, p, x, &mut fails);
            }
        }
        let inst = Inst::new(&fmu, kind, "input");
        assert_eq!(inst.init(0.0), OK, "{:?}", inst.messages());
        let mut start: FmuState = std::ptr::null_mut();
        assert_eq!(inst.get_fmu_state(&mut start), OK);
        for u in fmu.vars_where(|v| v.ty == Some(Ty::Real) && v.is("input")) {
            for x in hostile_values(u) {
                inst.set_fmu_state(start);
                hostile_case(&inst, u, x, &mut fails);
                take_messages(&inst.name);
            }
        }
        inst.free_fmu_state(&mut start);
    }
    fails
}

#[test]
fn non_finite_outputs_states_and_derivatives_never_come_with_ok() {
    run_children(
        "non_finite_outputs_states_and_derivatives_never_come_with_ok",
        &units(),
        non_finite_sweep,
    );
}

// ---- Item 5: statuses ----

/// The five fmi2Get*Status functions with status kind `kind` and a valid output: their statuses.
fn status_calls(inst: &Inst, kind: u32) -> [(&'static str, Status); 5] {
    let lib = &inst.fmu.lib;
    let (mut st, mut r, mut i, mut b, mut s) = (0u32, 0.0f64, 0i32, 0i32, std::ptr::null());
    unsafe {
        [
            ("fmi2GetStatus", lib.fmi2GetStatus(inst.c, kind, &mut st)),
            (
                "fmi2GetRealStatus",
                lib.fmi2GetRealStatus(inst.c, kind, &mut r),
            ),
            (
                "fmi2GetIntegerStatus",
                lib.fmi2GetIntegerStatus(inst.c, kind, &mut i),
            ),
            (
                "fmi2GetBooleanStatus",
                lib.fmi2GetBooleanStatus(inst.c, kind, &mut b),
            ),
            (
                "fmi2GetStringStatus",
                lib.fmi2GetStringStatus(inst.c, kind, &mut s),
            ),
        ]
    }
}

#[test]
fn co_simulation_status_functions_are_errors_on_model_exchange_instances() {
    let mut fails: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for id in units() {
        let fmu = Fmu::load(&id);
        let entry = fails.entry(id.clone()).or_default();
        let me = Inst::me(&fmu, "me-status");
        let mut check = |mode: &str, inst: &Inst| {
            for kind in 0..4 {
                for (f, s) in status_calls(inst, kind) {
                    if s != ERROR {
                        entry.push(format!(
                            "{f}(kind {kind}) on {} in {mode} = {}",
                            interface_name(inst.kind),
                            status_name(s)
                        ));
                    }
                }
            }
        };
        check("instantiated", &me);
        me.setup(0.0);
        me.enter_init();
        check("initialization mode", &me);
        me.exit_init();
        check("event mode", &me);
        me.enter_continuous_time_mode();
        check("continuous-time mode", &me);
        me.terminate();
        check("terminated", &me);
        // Co-Simulation before the first step (FMI 2.0 §4.2.4: not in these states either).
        let cs = Inst::cs(&fmu, "cs-status");
        check("instantiated", &cs);
        cs.setup(0.0);
        cs.enter_init();
        check("initialization mode", &cs);
        entry.extend(log_problems(&me));
        entry.extend(log_problems(&cs));
    }
    report("status functions", fails);
}

#[test]
fn setup_experiment_refuses_a_bad_stop_time_or_tolerance() {
    // (toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime)
    let bad: [(bool, f64, f64, bool, f64); 8] = [
        (false, 0.0, 0.0, true, f64::NAN),
        (false, 0.0, 0.0, true, f64::INFINITY),
        (false, 0.0, 0.0, true, f64::NEG_INFINITY),
        (false, 0.0, 1.0, true, 0.5),
        (false, 0.0, 0.0, true, -1e-9),
        (true, f64::NAN, 0.0, false, 0.0),
        (true, -1e-6, 0.0, false, 0.0),
        (true, f64::NEG_INFINITY, 0.0, false, 0.0),
    ];
    let good: [(bool, f64, f64, bool, f64); 4] = [
        (false, f64::NAN, 0.0, false, f64::NAN),
        (true, 1e-6, 0.0, true, 10.0),
        (false, 0.0, 1.0, true, 1.0),
        (true, 1e-4, -5.0, true, -1.0),
    ];
    let mut fails: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for id in units() {
        let fmu = Fmu::load(&id);
        let entry = fails.entry(id.clone()).or_default();
        for kind in [CS, ME] {
            for (expect, cases) in [(ERROR, bad.as_slice()), (OK, good.as_slice())] {
                for &(td, tol, t0, sd, t1) in cases {
                    let inst = Inst::new(&fmu, kind, "setup");
                    let s = inst.setup_experiment(td, tol, t0, sd, t1);
                    let what = format!(
                        "{}: fmi2SetupExperiment(toleranceDefined {td}, {tol}, start {t0}, stopTimeDefined {sd}, {t1})",
                        interface_name(kind)
                    );
                    if s != expect {
                        entry.push(format!(
                            "{what} = {}, must be {}",
                            status_name(s),
                            status_name(expect)
                        ));
                    }
                    // Refused: still instantiated, a valid setup and initialization work.
                    if expect == ERROR && inst.init(0.0) != OK {
                        entry.push(format!(
                            "after {what}, a valid setup fails: {:?}",
                            error_messages(&inst)
                        ));
                    }
                    entry.extend(log_problems(&inst));
                }
            }
        }
    }
    report("setup experiment", fails);
}

// ---- Item 6: reproducibility ----

/// Velocity and wind inputs whose airspeed is zero or vanishing, in every sign and direction.
const STILL_AIR: [([f64; 3], [f64; 3]); 10] = [
    ([0.0, 0.0, 0.0], [0.0, 0.0, 0.0]),
    ([-0.0, -0.0, -0.0], [0.0, 0.0, 0.0]),
    ([1e-17, 0.0, 0.0], [0.0, 0.0, 0.0]),
    ([-1e-17, 0.0, 0.0], [0.0, 0.0, 0.0]),
    ([0.0, 0.0, 1e-17], [0.0, 0.0, 0.0]),
    ([0.0, 0.0, -1e-17], [0.0, 0.0, 0.0]),
    ([0.0, 1e-17, 0.0], [0.0, 0.0, 0.0]),
    ([3.0, 0.0, -2.0], [3.0, 0.0, -2.0]),
    ([1e-13, -1e-13, 1e-13], [0.0, 0.0, 0.0]),
    ([0.0, 0.0, 0.0], [-1e-15, 0.0, 1e-15]),
];

#[test]
fn angles_of_attack_at_zero_airspeed_are_one_defined_value() {
    let mut fails: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for id in units() {
        let fmu = Fmu::load(&id);
        let angles: Vec<&Var> = fmu.vars_where(|v| {
            v.is("output") && ["angle_of_attack", "sideslip"].contains(&v.name.as_str())
        });
        if angles.is_empty() || !fmu.has("velocity[1]") || !fmu.has("wind[1]") {
            continue;
        }
        let entry = fails.entry(id.clone()).or_default();
        let vrs: Vec<u32> = angles.iter().map(|v| v.vr).collect();
        let attitude: Vec<u32> = (1..=4)
            .map(|i| fmu.var(&format!("attitude[{i}]")).vr)
            .collect();
        let start_attitude: Vec<f64> = (1..=4)
            .map(|i| {
                fmu.var(&format!("attitude[{i}]"))
                    .start_real()
                    .unwrap_or(0.0)
            })
            .collect();
        for (kind, q) in [
            (CS, start_attitude.clone()),
            (ME, start_attitude),
            (CS, vec![1.0, 0.0, 0.0, 0.0]),
        ] {
            let mut seen: Vec<(String, Vec<f64>)> = Vec::new();
            for (velocity, wind) in STILL_AIR {
                let inst = Inst::new(&fmu, kind, "still-air");
                let names = |base: &str| -> Vec<u32> {
                    (1..=3)
                        .map(|i| fmu.var(&format!("{base}[{i}]")).vr)
                        .collect()
                };
                inst.set_reals(&attitude, &q);
                inst.set_reals(&names("velocity"), &velocity);
                inst.set_reals(&names("wind"), &wind);
                assert_eq!(inst.init(0.0), OK, "{:?}", inst.messages());
                let (s, v) = inst.get_reals(&vrs);
                assert_eq!(s, OK, "{:?}", inst.messages());
                seen.push((format!("velocity {velocity:?}, wind {wind:?}"), v));
                entry.extend(log_problems(&inst));
            }
            let (first, a) = &seen[0];
            for (case, b) in &seen[1..] {
                if a.iter().zip(b).any(|(x, y)| x != y || !y.is_finite()) {
                    entry.push(format!(
                        "{} attitude {q:?}: {:?} = {a:?} at {first} but {b:?} at {case}",
                        interface_name(kind),
                        angles.iter().map(|v| &v.name).collect::<Vec<_>>()
                    ));
                }
            }
        }
    }
    report("angles at zero airspeed", fails);
}

/// The preview of a `flatness` instance at t = 0 (hover), by name: the MPC's preview inputs.
fn hover_preview(flatness: &Fmu) -> Vec<(String, f64)> {
    let inst = Inst::cs(flatness, "preview");
    assert_eq!(inst.init(0.0), OK, "{:?}", inst.messages());
    let preview = flatness.vars_where(|v| v.is("output") && v.name.starts_with("preview_"));
    let (s, values) = inst.get_reals(&preview.iter().map(|v| v.vr).collect::<Vec<_>>());
    assert_eq!(s, OK);
    preview.iter().map(|v| v.name.clone()).zip(values).collect()
}

/// The MPC on the hover preview with a measured state swinging around it for 300 ms: every
/// output but the solve time, at every step.
fn mpc_run(fmu: &Fmu, preview: &[(String, f64)], purpose: &str) -> Vec<Vec<f64>> {
    let inst = Inst::cs(fmu, purpose);
    for (name, x) in preview {
        assert_eq!(inst.set_real(name, *x), OK, "{name}");
    }
    let offsets = [
        ("position[1]", 0.3),
        ("position[2]", -0.2),
        ("position[3]", 0.15),
        ("velocity[1]", 0.5),
        ("velocity[3]", -0.4),
    ];
    let swing = |inst: &Inst, k: usize| {
        for (name, dx) in offsets {
            let x0 = fmu.var(name).start_real().unwrap_or(0.0);
            assert_eq!(inst.set_real(name, x0 + dx * (0.02 * k as f64).cos()), OK);
        }
    };
    swing(&inst, 0);
    assert_eq!(inst.init(0.0), OK, "{:?}", inst.messages());
    let vrs = compared_outputs(fmu);
    let ints: Vec<u32> = fmu
        .vars_where(|v| v.ty == Some(Ty::Integer) && v.is("output"))
        .iter()
        .map(|v| v.vr)
        .collect();
    (0..300)
        .map(|k| {
            swing(&inst, k);
            assert_eq!(
                inst.do_step(k as f64 * STEP, STEP),
                OK,
                "{:?}",
                inst.messages()
            );
            let mut out = inst.get_reals(&vrs).1;
            out.extend(inst.get_integers(&ints).1.into_iter().map(f64::from));
            out
        })
        .collect()
}

#[test]
fn mpc_commands_do_not_depend_on_machine_load() {
    let all = units();
    if !all.iter().any(|u| u == "mpc") || !all.iter().any(|u| u == "flatness") {
        return;
    }
    let fmu = Fmu::load("mpc");
    let preview = hover_preview(&Fmu::load("flatness"));
    let quiet = mpc_run(&fmu, &preview, "quiet");
    // The same run while two threads keep both cores busy.
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let load: Vec<_> = (0..2)
        .map(|_| {
            let stop = stop.clone();
            std::thread::spawn(move || {
                let mut x = 0u64;
                while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                    x = std::hint::black_box(x.wrapping_mul(6364136223846793005).wrapping_add(1));
                }
            })
        })
        .collect();
    let loaded = mpc_run(&fmu, &preview, "loaded");
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    load.into_iter().for_each(|h| h.join().unwrap());
    for (k, (a, b)) in quiet.iter().zip(&loaded).enumerate() {
        assert!(
            a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()),
            "step {k}: outputs differ under load:\n{a:?}\n{b:?}"
        );
    }
    let status = fmu.var("solver_status").vr;
    let ints: Vec<u32> = fmu
        .vars_where(|v| v.ty == Some(Ty::Integer) && v.is("output"))
        .iter()
        .map(|v| v.vr)
        .collect();
    let at = compared_outputs(&fmu).len() + ints.iter().position(|&v| v == status).unwrap();
    assert!(
        quiet.iter().all(|o| o[at] == 0.0) && quiet.windows(2).any(|w| w[0] != w[1]),
        "the MPC did not solve a changing problem: solver_status {:?}",
        quiet.iter().map(|o| o[at]).collect::<Vec<_>>()
    );
}

// ---- Item 7: no argument reaches a panic ----

type Call = (&'static str, fn(&Inst) -> Status);

/// Calls with arguments the standard does not allow (null arrays of length > 0, value
/// references that do not exist, null outputs, wrong sizes, NaN): each must be fmi2Error.
fn hostile_calls() -> Vec<Call> {
    [
        hostile_value_calls(),
        hostile_state_calls(),
        hostile_mode_calls(),
    ]
    .concat()
}

/// fmi2Get/Set of values.
fn hostile_value_calls() -> Vec<Call> {
    use std::ptr::{null, null_mut};
    vec![
        ("fmi2GetReal(null, 2, null)", |i| unsafe {
            i.fmu.lib.fmi2GetReal(i.c, null(), 2, null_mut())
        }),
        ("fmi2GetInteger(null, 2, null)", |i| unsafe {
            i.fmu.lib.fmi2GetInteger(i.c, null(), 2, null_mut())
        }),
        ("fmi2GetBoolean(null, 2, null)", |i| unsafe {
            i.fmu.lib.fmi2GetBoolean(i.c, null(), 2, null_mut())
        }),
        ("fmi2GetString(null, 2, null)", |i| unsafe {
            i.fmu.lib.fmi2GetString(i.c, null(), 2, null_mut())
        }),
        ("fmi2SetReal(null, 2, null)", |i| unsafe {
            i.fmu.lib.fmi2SetReal(i.c, null(), 2, null())
        }),
        ("fmi2SetInteger(null, 2, null)", |i| unsafe {
            i.fmu.lib.fmi2SetInteger(i.c, null(), 2, null())
        }),
        ("fmi2SetBoolean(null, 2, null)", |i| unsafe {
            i.fmu.lib.fmi2SetBoolean(i.c, null(), 2, null())
        }),
        ("fmi2SetString(null, 2, null)", |i| unsafe {
            i.fmu.lib.fmi2SetString(i.c, null(), 2, null())
        }),
        ("fmi2GetReal(u32::MAX)", |i| i.get_reals(&[u32::MAX]).0),
        ("fmi2GetInteger(u32::MAX)", |i| {
            i.get_integers(&[u32::MAX]).0
        }),
        ("fmi2SetReal(u32::MAX, 1)", |i| {
            i.set_reals(&[u32::MAX], &[1.0])
        }),
        ("fmi2SetInteger(u32::MAX, 1)", |i| unsafe {
            i.fmu.lib.fmi2SetInteger(i.c, &u32::MAX, 1, &1)
        }),
        ("fmi2SetBoolean(u32::MAX, 1)", |i| unsafe {
            i.fmu.lib.fmi2SetBoolean(i.c, &u32::MAX, 1, &1)
        }),
        ("fmi2SetString(vr, [null])", |i| {
            let vr = i
                .fmu
                .vars
                .iter()
                .find(|v| v.ty == Some(Ty::String))
                .map_or(0, |v| v.vr);
            let p: *const std::ffi::c_char = null();
            unsafe { i.fmu.lib.fmi2SetString(i.c, &vr, 1, &p) }
        }),
        ("fmi2SetReal(an input, NaN)", |i| {
            let vr = i
                .fmu
                .vars
                .iter()
                .find(|v| v.ty == Some(Ty::Real) && v.is("input"))
                .map_or(u32::MAX, |v| v.vr);
            i.set_reals(&[vr], &[f64::NAN])
        }),
    ]
}

/// FMU states.
fn hostile_state_calls() -> Vec<Call> {
    use std::ptr::{null, null_mut};
    vec![
        ("fmi2GetFMUstate(null)", |i| unsafe {
            i.fmu.lib.fmi2GetFMUstate(i.c, null_mut())
        }),
        ("fmi2SetFMUstate(null)", |i| i.set_fmu_state(null_mut())),
        ("fmi2SerializedFMUstateSize(null, &size)", |i| unsafe {
            i.fmu
                .lib
                .fmi2SerializedFMUstateSize(i.c, null_mut(), &mut 0)
        }),
        ("fmi2SerializedFMUstateSize(state, null)", |i| {
            let mut s = null_mut();
            i.get_fmu_state(&mut s);
            let r = unsafe { i.fmu.lib.fmi2SerializedFMUstateSize(i.c, s, null_mut()) };
            i.free_fmu_state(&mut s);
            if s.is_null() { r } else { OK }
        }),
        ("fmi2SerializeFMUstate(state, null, 1 MB)", |i| {
            let mut s = null_mut();
            i.get_fmu_state(&mut s);
            let r = unsafe { i.fmu.lib.fmi2SerializeFMUstate(i.c, s, null_mut(), 1 << 20) };
            i.free_fmu_state(&mut s);
            r
        }),
        ("fmi2SerializeFMUstate(state, buffer, 3)", |i| {
            let mut s = null_mut();
            i.get_fmu_state(&mut s);
            let mut buf = [0 as std::ffi::c_char; 3];
            let r = unsafe { i.fmu.lib.fmi2SerializeFMUstate(i.c, s, buf.as_mut_ptr(), 3) };
            i.free_fmu_state(&mut s);
            r
        }),
        ("fmi2DeSerializeFMUstate(null, 64)", |i| unsafe {
            i.fmu
                .lib
                .fmi2DeSerializeFMUstate(i.c, null(), 64, &mut null_mut())
        }),
        ("fmi2DeSerializeFMUstate(empty)", |i| {
            i.deserialize(&[], &mut null_mut())
        }),
        ("fmi2DeSerializeFMUstate(bytes, 4, null)", |i| unsafe {
            i.fmu.lib.fmi2DeSerializeFMUstate(
                i.c,
                [1 as std::ffi::c_char; 4].as_ptr(),
                4,
                null_mut(),
            )
        }),
    ]
}

/// Model Exchange, Co-Simulation and logging functions.
fn hostile_mode_calls() -> Vec<Call> {
    use std::ptr::{null, null_mut};
    vec![
        ("fmi2GetDirectionalDerivative(null…)", |i| unsafe {
            i.fmu
                .lib
                .fmi2GetDirectionalDerivative(i.c, null(), 2, null(), 2, null(), null_mut())
        }),
        ("fmi2SetDebugLogging(on, 2, null)", |i| unsafe {
            i.fmu.lib.fmi2SetDebugLogging(i.c, 1, 2, null())
        }),
        ("fmi2NewDiscreteStates(null)", |i| unsafe {
            i.fmu.lib.fmi2NewDiscreteStates(i.c, null_mut())
        }),
        ("fmi2CompletedIntegratorStep(null, null)", |i| unsafe {
            i.fmu
                .lib
                .fmi2CompletedIntegratorStep(i.c, 0, null_mut(), null_mut())
        }),
        ("fmi2SetTime(NaN)", |i| i.set_time(f64::NAN)),
        ("fmi2SetTime(-inf)", |i| i.set_time(f64::NEG_INFINITY)),
        ("fmi2SetContinuousStates(null, nx + 1)", |i| unsafe {
            i.fmu
                .lib
                .fmi2SetContinuousStates(i.c, null(), i.fmu.n_states + 1)
        }),
        ("fmi2SetContinuousStates(NaN × nx)", |i| {
            let x = vec![f64::NAN; i.fmu.n_states.max(1)];
            unsafe { i.fmu.lib.fmi2SetContinuousStates(i.c, x.as_ptr(), x.len()) }
        }),
        ("fmi2GetDerivatives(null, nx + 1)", |i| unsafe {
            i.fmu
                .lib
                .fmi2GetDerivatives(i.c, null_mut(), i.fmu.n_states + 1)
        }),
        ("fmi2GetDerivatives(buffer, nx + 1)", |i| {
            let mut x = vec![0.0; i.fmu.n_states + 1];
            unsafe { i.fmu.lib.fmi2GetDerivatives(i.c, x.as_mut_ptr(), x.len()) }
        }),
        ("fmi2GetEventIndicators(buffer, 1)", |i| unsafe {
            i.fmu.lib.fmi2GetEventIndicators(i.c, [0.0].as_mut_ptr(), 1)
        }),
        ("fmi2GetContinuousStates(buffer, nx + 1)", |i| {
            let mut x = vec![0.0; i.fmu.n_states + 1];
            unsafe {
                i.fmu
                    .lib
                    .fmi2GetContinuousStates(i.c, x.as_mut_ptr(), x.len())
            }
        }),
        (
            "fmi2GetNominalsOfContinuousStates(null, nx + 1)",
            |i| unsafe {
                i.fmu
                    .lib
                    .fmi2GetNominalsOfContinuousStates(i.c, null_mut(), i.fmu.n_states + 1)
            },
        ),
        ("fmi2DoStep(NaN, 1e-3)", |i| i.do_step(f64::NAN, 1e-3)),
        ("fmi2DoStep(1e300, 1e-3)", |i| i.do_step(1e300, 1e-3)),
        ("fmi2DoStep(0, -inf)", |i| i.do_step(0.0, f64::NEG_INFINITY)),
        ("fmi2CancelStep", |i| unsafe {
            i.fmu.lib.fmi2CancelStep(i.c)
        }),
        ("fmi2SetRealInputDerivatives(null…)", |i| unsafe {
            i.fmu
                .lib
                .fmi2SetRealInputDerivatives(i.c, null(), 1, null(), null())
        }),
        ("fmi2GetRealOutputDerivatives(null…)", |i| unsafe {
            i.fmu
                .lib
                .fmi2GetRealOutputDerivatives(i.c, null(), 1, null(), null_mut())
        }),
        ("fmi2GetStatus(null)", |i| unsafe {
            i.fmu.lib.fmi2GetStatus(i.c, 0, null_mut())
        }),
        ("fmi2GetRealStatus(null)", |i| unsafe {
            i.fmu.lib.fmi2GetRealStatus(i.c, 2, null_mut())
        }),
        ("fmi2GetIntegerStatus(null)", |i| unsafe {
            i.fmu.lib.fmi2GetIntegerStatus(i.c, 0, null_mut())
        }),
        ("fmi2GetBooleanStatus(null)", |i| unsafe {
            i.fmu.lib.fmi2GetBooleanStatus(i.c, 3, null_mut())
        }),
        ("fmi2GetStringStatus(null)", |i| unsafe {
            i.fmu.lib.fmi2GetStringStatus(i.c, 1, null_mut())
        }),
    ]
}

/// Bring `inst` into the named mode along the standard's path.
fn enter_mode(inst: &Inst, mode: &str) {
    let steps = match mode {
        "instantiated" => 0,
        "initialization mode" => 2,
        "event mode" | "step complete" => 3,
        "continuous-time mode" | "terminated" => 4,
        _ => unreachable!("{mode}"),
    };
    for k in 0..steps {
        let s = match k {
            0 => inst.setup(0.0),
            1 => inst.enter_init(),
            2 => inst.exit_init(),
            _ if mode == "terminated" => inst.terminate(),
            _ => inst.enter_continuous_time_mode(),
        };
        assert_eq!(s, OK, "{} into {mode}: {:?}", inst.name, inst.messages());
    }
}

/// Item 7, per unit: every hostile call in every mode of both interfaces.
fn hostile_arguments(id: &str) -> Vec<String> {
    let fmu = Fmu::load(id);
    let mut fails = Vec::new();
    let modes: [(u32, &[&str]); 2] = [
        (
            CS,
            &[
                "instantiated",
                "initialization mode",
                "step complete",
                "terminated",
            ],
        ),
        (
            ME,
            &[
                "instantiated",
                "initialization mode",
                "event mode",
                "continuous-time mode",
                "terminated",
            ],
        ),
    ];
    for (kind, names) in modes {
        for mode in names {
            let inst = Inst::new(&fmu, kind, "hostile");
            enter_mode(&inst, mode);
            for (what, call) in hostile_calls() {
                let s = watched(
                    || format!("{id}/{}: {what} in {mode}", interface_name(kind)),
                    || call(&inst),
                );
                if s != ERROR {
                    fails.push(format!(
                        "{}: {what} in {mode} = {}",
                        interface_name(kind),
                        status_name(s)
                    ));
                }
            }
            if inst.reset() != OK || inst.init(0.0) != OK {
                fails.push(format!(
                    "{}: not usable after the hostile calls in {mode}: {:?}",
                    interface_name(kind),
                    error_messages(&inst)
                ));
            }
            fails.extend(log_problems(&inst));
        }
    }
    fails.extend(hostile_instantiations(&fmu));
    fails.extend(after_foreign_states(&fmu));
    fails
}

/// The states of every other unit handed over as bytes, and the instance then used as usual:
/// refused or not, no call may end in a panic.
fn after_foreign_states(fmu: &Fmu) -> Vec<String> {
    let mut fails = Vec::new();
    for other in units().iter().filter(|u| **u != fmu.id) {
        let source = Fmu::load(other);
        let bytes = running(&source, CS, "foreign-bytes").state_bytes();
        let inst = running(fmu, CS, "after-foreign");
        let mut state: FmuState = std::ptr::null_mut();
        if inst.deserialize(&bytes, &mut state) == OK {
            inst.set_fmu_state(state);
            inst.free_fmu_state(&mut state);
            let t = STEP * 10.0;
            watched(
                || format!("{}: after the state of {other}", fmu.id),
                || {
                    inst.get_reals(&fmu.real_vrs());
                    inst.do_step(t, STEP);
                    inst.get_reals(&fmu.real_vrs());
                },
            );
        }
        fails.extend(log_problems(&inst));
    }
    fails
}

/// fmi2Instantiate with arguments it must refuse (null name, GUID or callbacks, unknown type).
fn hostile_instantiations(fmu: &Fmu) -> Vec<String> {
    let lib = &fmu.lib;
    let callbacks = fmi::fmi2::CallbackFunctions::default();
    let cb = &callbacks as *const _ as *const fmi::fmi2::binding::fmi2CallbackFunctions;
    let (name, guid, res) = (
        cstring("hostile-instantiate"),
        cstring(&fmu.guid),
        cstring(&fmu.resource_uri),
    );
    let null = std::ptr::null();
    let cases: [(
        &str,
        *const std::ffi::c_char,
        u32,
        *const std::ffi::c_char,
        *const fmi::fmi2::binding::fmi2CallbackFunctions,
    ); 4] = [
        ("null instance name", null, CS, guid.as_ptr(), cb),
        ("null GUID", name.as_ptr(), CS, null, cb),
        ("fmuType 7", name.as_ptr(), 7, guid.as_ptr(), cb),
        (
            "null callbacks",
            name.as_ptr(),
            ME,
            guid.as_ptr(),
            std::ptr::null(),
        ),
    ];
    let mut fails = Vec::new();
    for (what, n, ty, g, f) in cases {
        let c = unsafe { lib.fmi2Instantiate(n, ty, g, res.as_ptr(), f, 0, 1) };
        if !c.is_null() {
            fails.push(format!("fmi2Instantiate with {what} returned an instance"));
            unsafe { lib.fmi2FreeInstance(c) };
        }
    }
    fails.extend(message_problems(&messages("hostile-instantiate")));
    fails
}

#[test]
fn no_hostile_argument_reaches_a_panic() {
    run_children(
        "no_hostile_argument_reaches_a_panic",
        &units(),
        hostile_arguments,
    );
}
