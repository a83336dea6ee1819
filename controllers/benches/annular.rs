//! Criterion benches of the annular-wing allocations (ARCHITECTURE.md §13: group `annular`).
//!
//! `annular/inner_allocation`: one warm-started Algorithm 1 solve (problem set-up with the
//! wing moment and rotor coefficients, the Newton predictor of the warm start, then the
//! fixed-point iterations to 1e-6) per sample of
//! a slowly varying cruise sequence around the Fig. 13 point (10 m/s, α = 15°, T = 1.5 N)
//! sampled at 500 Hz, warm start carried. Target ≤ 1 µs median.
//! `annular/outer_allocation`: one warm-started outer allocation (38)–(43) (frame, Newton on
//! (42), attitude) per sample of a level-flight sequence accelerating through 8–10 m/s at
//! 500 Hz. Target ≤ 2 µs median.
//! `annular/wind_observer`: one sample of the wind observer (the load model at the estimate,
//! and every tenth sample its sensitivity by central differences) along a 10 m/s cruise.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{Vector3, Vector4};
use vtol_controllers::annular::attitude_from_thrust_axis;
use vtol_controllers::annular::cascade::MeasuredState;
use vtol_controllers::annular::inner_allocation::{
    InnerAllocation, InnerAllocationParams, InnerInputs,
};
use vtol_controllers::annular::outer_allocation::{
    OuterAllocation, OuterAllocationParams, OuterInputs,
};
use vtol_controllers::annular::wind_observer::{WindObserver, WindObserverParams};
use vtol_models::annular::params::AnnularParams;

const DT: f64 = 0.002;
const N: usize = 2500;

fn inner_inputs() -> Vec<InnerInputs> {
    (0..N)
        .map(|k| {
            let t = k as f64 * DT;
            let alpha = (15.0 + 0.2 * t).to_radians();
            let k_b = Vector3::new(alpha.cos(), 0.0, -alpha.sin());
            InnerInputs {
                torque: Vector3::new(
                    2e-3 * (0.5 * t).sin(),
                    -1.5e-3 * (0.4 * t).cos(),
                    5e-4 * (0.3 * t).sin(),
                ),
                thrust: 1.5 + 0.02 * t,
                velocity_ref: Vector3::new(10.0 + 0.04 * t, 0.0, 0.0),
                attitude_cmd: attitude_from_thrust_axis(&k_b, 0.0),
            }
        })
        .collect()
}

fn outer_inputs() -> Vec<OuterInputs> {
    (0..N)
        .map(|k| {
            let t = k as f64 * DT;
            OuterInputs {
                velocity_ref: Vector3::new(8.0 + 0.4 * t, 0.0, 0.0),
                acceleration: Vector3::new(0.4, 0.05 * (t).sin(), -0.1 * (0.7 * t).cos()),
                heading: 0.0,
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let vehicle = AnnularParams::white();
    let mut group = c.benchmark_group("annular");
    {
        let inputs = inner_inputs();
        let mut block = InnerAllocation::new(vehicle.clone(), InnerAllocationParams::default())
            .expect("inner allocation");
        block.step(DT, &inputs[0]).expect("first solve");
        let mut i = 1;
        group.bench_function("inner_allocation", |b| {
            b.iter(|| {
                if i == inputs.len() {
                    i = 1;
                }
                let out = block.step(DT, black_box(&inputs[i])).expect("solve");
                i += 1;
                black_box(out)
            })
        });
    }
    {
        let inputs = outer_inputs();
        let mut block = OuterAllocation::new(OuterAllocationParams::from_vehicle(&vehicle))
            .expect("outer allocation");
        block.step(DT, &inputs[0]).expect("first solve");
        let mut i = 1;
        group.bench_function("outer_allocation", |b| {
            b.iter(|| {
                if i == inputs.len() {
                    i = 1;
                }
                let out = block.step(DT, black_box(&inputs[i])).expect("solve");
                i += 1;
                black_box(out)
            })
        });
    }
    {
        // The wind observer along a cruise at 10 m/s with a slowly turning body.
        let states: Vec<MeasuredState> = (0..N)
            .map(|k| {
                let t = k as f64 * DT;
                let alpha = (10.0 + 2.0 * (0.5 * t).sin()).to_radians();
                let k_b = Vector3::new(alpha.cos(), 0.0, -alpha.sin());
                MeasuredState {
                    position: Vector3::new(10.0 * t, 0.0, -20.0),
                    velocity: Vector3::new(10.0, 0.3 * (0.7 * t).sin(), 0.0),
                    attitude: attitude_from_thrust_axis(&k_b, 0.0),
                    angular_velocity: Vector3::new(0.0, 0.02 * (0.5 * t).cos(), 0.0),
                    rotor_speed: Vector4::repeat(620.0 + 5.0 * (0.3 * t).sin()),
                }
            })
            .collect();
        let mut block = WindObserver::new(vehicle.clone(), WindObserverParams::default())
            .expect("wind observer");
        let mut i = 0;
        group.bench_function("wind_observer", |b| {
            b.iter(|| {
                if i == states.len() {
                    i = 0;
                }
                let out = block.step(DT, black_box(&states[i])).expect("step");
                i += 1;
                black_box(out)
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
