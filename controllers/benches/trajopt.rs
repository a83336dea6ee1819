//! Trajectory optimization, one problem (48) per segment of every committed plan
//! (`examples/plans/*.toml`): `trajopt/segment/<plan>/<k>`.
//! `cargo bench -p vtol-controllers --bench trajopt`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;
use vtol_controllers::flatness::Flatness;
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
        // Each problem with the memory the whole-plan solve gave it, so that it is the one
        // `vtol plan` solves (the first segment's departure fixed point excluded).
        let solution = plan.solve(&flatness, &options).unwrap();
        let mut start_time = 0.0;
        let parts = plan.segments(&flatness).unwrap();
        for (k, (part, solved)) in parts.into_iter().zip(&solution.segments).enumerate() {
            let t0 = start_time;
            start_time += solved.duration;
            let PlanPart::Problem(mut segment, _) = part else {
                continue; // a path flown as given is no problem
            };
            segment.memory = solved.memory;
            group.bench_function(format!("{name}/{k}"), |b| {
                b.iter(|| {
                    solve_segment(black_box(&segment), &flatness, &options, t0, None, "").unwrap()
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, segments);
criterion_main!(benches);
