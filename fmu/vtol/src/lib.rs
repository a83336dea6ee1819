//! `vtol`: the co-simulation master of vtol-fmu.
//!
//! It runs SSP 1.0 systems of FMI 2.0 Co-Simulation FMUs at a fixed communication step
//! (Gauss-Seidel or Jacobi), flies the scenarios under `examples/scenarios/`, and writes
//! `results.csv`, `summary.json` and `plot.png` (ARCHITECTURE.md §6). It also runs a single FMU as
//! Model Exchange with its own RK4 integrator ([`me`]), which is how the units' ODEs are
//! unit-tested.
//!
//! Library use:
//! ```no_run
//! use vtol::{Options, Simulation, System};
//! let system = System::load("examples/systems/tailsitter_plant.ssd")?;
//! let run = Simulation::new(&system, &Options { stop_time: Some(1.0), ..Default::default() })?
//!     .run();
//! let recording = run.into_result()?;
//! let altitude: Vec<f64> = recording
//!     .column("dynamics.position[3]")
//!     .unwrap()
//!     .iter()
//!     .map(|z| -z)
//!     .collect();
//! # Ok::<(), vtol::Error>(())
//! ```
//! A [`System`] is loaded once (SSD parsed, FMUs unpacked, wiring tables built) and can be
//! simulated many times; each [`Simulation`] instantiates fresh FMU instances.
//!
//! Scenario files are described in [`scenario`], the SSD subset in [`ssd`], the loop in
//! [`master`], FMU file lookup in [`system`].

pub mod compare;
pub mod error;
pub mod fmu;
pub mod linearize;
pub mod logging;
pub mod master;
pub mod me;
pub mod order;
pub mod plan;
pub mod plot;
pub mod recording;
pub mod report;
pub mod runner;
pub mod scenario;
pub mod ssd;
pub mod summary;
pub mod system;
pub mod value;

pub use error::{Error, Result};
pub use master::{Algorithm, Options, Run, Simulation, simulate};
pub use recording::Recording;
pub use scenario::Scenario;
pub use summary::Summary;
pub use system::System;
pub use value::Value;
