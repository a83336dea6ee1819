//! `cosim/mpc_loop` and `cosim/mpc_level_18ms`: the closed loop of Lu et al. §7–8
//! (tailsitter_mpc.ssd, 8 FMUs, 242 connections, 1 ms step), the whole scenario
//! `mpc_loop_ideal.toml` (11.8 s) and `mpc_level_18ms_ideal.toml` (35.6 s), timed the same way;
//! realtime factor = simulated time / reported time. `cosim/aerobatic_loop`: the optimized Loop
//! of Lu §8.4 (`aerobatic_loop_ideal.toml`, 17.3 s, MPC position weight 900), the same way.
//!
//! `cosim/annular_straight_line` and `cosim/annular_circle`: the annular-wing closed loop of Gill &
//! D'Andrea §3 (annular_wing.ssd, 10 FMUs, 1 ms step), the whole sec. 5 straight line (14 s) and
//! circle (23 s) as flown there (`annular_*_section5.toml`: wind, gust, coloured noise on).
//!
//! `cosim/plant_1s`: the tail-sitter plant system (dynamics, aero, wind; 22 connections), one
//! simulated second at a 1 ms communication step, Gauss-Seidel.
//!
//! The system is loaded once (SSD parsed, FMUs unpacked); each iteration instantiates and
//! initializes fresh FMU instances outside the timing (the aero unit loads its coefficient
//! table there, milliseconds that are no part of the stepping rate) and times the 1000 steps
//! with recording and `fmi2Terminate` — what `vtol run` reports as `wall_time_s`.
//! The realtime factor is 1 s divided by the reported time. Needs `cargo xtask fmus` first
//! (the FMUs under `target/fmu/`).

use std::path::PathBuf;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use vtol::{Options, Scenario, Simulation, System};

/// The system and options of a scenario file of examples/scenarios/.
fn scenario(name: &str) -> Option<(System, Options)> {
    let file = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/scenarios")
        .join(name);
    let load = || -> vtol::Result<(System, Options)> {
        let s = Scenario::load(&file)?;
        let system = System::load(s.system_path())?;
        let (start_values, _) = s.start_values(&system, &[])?;
        let options = Options {
            start_time: s.start_time,
            stop_time: s.stop_time,
            step: s.step,
            record_every: s.record_every.unwrap_or(1),
            start_values,
            ..Default::default()
        };
        Ok((system, options))
    };
    match load() {
        Ok(x) => Some(x),
        Err(e) => {
            eprintln!("{name} skipped: {e}");
            None
        }
    }
}

fn bench_scenario(c: &mut Criterion, id: &str, file: &str) {
    let Some((system, options)) = scenario(file) else {
        return;
    };
    let run = Simulation::new(&system, &options)
        .expect("instantiate")
        .run();
    assert!(run.completed(), "{file}: {:?}", run.error);
    eprintln!(
        "cosim/{id}: {:.1} s simulated, loop {:.2} µs per step ({:.0}x real time)",
        run.stop_time - run.start_time,
        run.wall_time.as_secs_f64() * 1e6 / run.steps as f64,
        run.realtime_factor(),
    );
    let mut group = c.benchmark_group("cosim");
    group.sample_size(10);
    group.bench_function(id, |b| {
        b.iter_batched(
            || {
                let mut sim = Simulation::new(&system, &options).expect("instantiate");
                sim.initialize().expect("initialize");
                sim
            },
            |mut sim| {
                let run = sim.run();
                assert!(run.completed());
                (sim, run)
            },
            BatchSize::PerIteration,
        )
    });
    group.finish();
}

fn closed_loop(c: &mut Criterion) {
    bench_scenario(c, "mpc_loop", "mpc_loop_ideal.toml");
    bench_scenario(c, "aerobatic_loop", "aerobatic_loop_ideal.toml");
    bench_scenario(c, "mpc_level_18ms", "mpc_level_18ms_ideal.toml");
    bench_scenario(
        c,
        "annular_straight_line",
        "annular_straight_line_section5.toml",
    );
    bench_scenario(c, "annular_circle", "annular_circle_section5.toml");
}

fn plant_system() -> Option<System> {
    let ssd = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/systems/tailsitter_plant.ssd");
    match System::load(&ssd) {
        Ok(s) => Some(s),
        Err(e) => {
            eprintln!("cosim/plant_1s skipped: {e}");
            None
        }
    }
}

fn bench(c: &mut Criterion) {
    let Some(system) = plant_system() else {
        return;
    };
    let options = Options {
        stop_time: Some(1.0),
        step: Some(1e-3),
        ..Default::default()
    };
    // One run outside the timing, to report the loop-only realtime factor as vtol run does.
    let run = Simulation::new(&system, &options)
        .expect("instantiate")
        .run();
    assert!(run.completed(), "plant run failed: {:?}", run.error);
    let t_new = std::time::Instant::now();
    let sim = Simulation::new(&system, &options).expect("instantiate");
    let t_new = t_new.elapsed();
    let t_run = std::time::Instant::now();
    drop(sim);
    let t_drop = t_run.elapsed();
    eprintln!(
        "cosim/plant_1s: loop {:.2} µs per step ({:.0}x real time), initialization {:.2} ms, \
         instantiation {:.2} ms, free {:.2} ms",
        run.wall_time.as_secs_f64() * 1e6 / run.steps as f64,
        run.realtime_factor(),
        run.init_time.as_secs_f64() * 1e3,
        t_new.as_secs_f64() * 1e3,
        t_drop.as_secs_f64() * 1e3,
    );
    let mut group = c.benchmark_group("cosim");
    group.sample_size(50);
    group.bench_function("plant_1s", |b| {
        b.iter_batched(
            || {
                let mut sim = Simulation::new(&system, &options).expect("instantiate");
                sim.initialize().expect("initialize");
                sim
            },
            |mut sim| {
                let run = sim.run();
                assert!(run.completed());
                // Freed outside the timing, by criterion.
                (sim, run)
            },
            BatchSize::PerIteration,
        )
    });
    group.finish();
}

criterion_group!(benches, bench, closed_loop);
criterion_main!(benches);
