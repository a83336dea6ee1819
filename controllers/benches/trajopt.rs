//! Trajectory optimization, one problem (48) per segment of every committed plan
//! (`examples/plans/*.toml`): `trajopt/segment/<plan>/<k>`.
//! `cargo bench -p vtol-controllers --bench trajopt`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;
use vtol_controllers::flatness::{Flatness, Memory};
use vtol_controllers::trajectory::Trajectory;
use vtol_controllers::trajopt::feasibility::check;
use vtol_controllers::trajopt::plan::{Plan, PlanPart, plan_files};
use vtol_controllers::trajopt::solve_segment;
use vtol_controllers::trajopt::solver_options;

fn segments(c: &mut Criterion) {
    let paths =
        plan_files(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/plans")).unwrap();
    let flatness = Flatness::honghu();
    let options = solver_options();
    let mut group = c.benchmark_group("trajopt/segment");
    group.sample_size(10);
    for path in paths {
        let plan = Plan::from_toml(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        // The memories the whole-plan solve gives each segment, so that each problem is the
        // one `vtol plan` solves (the first segment's departure fixed point excluded).
        let solution = plan.solve(&flatness, &options).unwrap();
        let mut memory = Memory::hover(plan.initial_body_z.into());
        let mut start_times = vec![0.0];
        for part in &solution.segments {
            start_times.push(start_times.last().unwrap() + part.duration);
        }
        for (k, part) in plan.segments(&flatness).unwrap().into_iter().enumerate() {
            let mut segment = match part {
                PlanPart::Problem(segment, _) => *segment,
                PlanPart::Given(path) => {
                    // A path flown as given: not a problem, but its memory carries over.
                    let given = Trajectory::new(start_times[k], path.pieces(), None, "").unwrap();
                    let wind = plan.wind.into();
                    let _ = check(&given, &flatness, &wind, &mut memory, &plan.bounds);
                    continue;
                }
            };
            if k == 0 {
                let part = solution.trajectory.clone();
                memory = flatness.start_memory(&part, &segment.wind);
            }
            segment.memory = memory;
            group.bench_function(format!("{name}/{k}"), |b| {
                b.iter(|| {
                    solve_segment(
                        black_box(&segment),
                        &flatness,
                        &options,
                        start_times[k],
                        None,
                        "",
                    )
                    .unwrap()
                })
            });
            let (part, _) =
                solve_segment(&segment, &flatness, &options, start_times[k], None, "").unwrap();
            let wind = segment.wind;
            let _ = check(&part, &flatness, &wind, &mut memory, &segment.bounds);
        }
    }
    group.finish();
}

criterion_group!(benches, segments);
criterion_main!(benches);
