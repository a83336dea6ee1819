//! Baseline controllers of the tail-sitter, the ones Lu et al. (2023) §8.3 compare their
//! flatness + MPC framework with. Each drives the same `rate_controller` (body-rate and
//! thrust-acceleration commands) as the MPC does, so a system swaps one for the other.

pub mod attitude;
pub mod l1;
pub mod linear_transition;
pub mod tecs;
