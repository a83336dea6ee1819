//! Guidance and control of the vtol-fmu aircraft, in plain Rust.
//!
//! Nothing here knows about FMI: the units under `fmu/units/` wrap these types. Conventions as
//! in `vtol-models` (ARCHITECTURE.md §3): world NED, body FRD with `x_b` the thrust axis, Hamilton
//! quaternions rotating body vectors into the world, SI units.

pub mod annular;
pub mod flatness;
pub mod mpc;
pub mod rate;
pub mod tailsitter;
pub mod trajectory;
pub mod trajopt;
pub mod wind_estimation;
