//! Flight physics of the vtol-fmu aircraft, in plain Rust.
//!
//! Nothing here knows about FMI: the units under `fmu/units/` map FMI variables onto these
//! types. Conventions (ARCHITECTURE.md §3): world frame NED, tail-sitter body frame FRD with `x_b`
//! the nose and thrust axis, attitude as a Hamilton unit quaternion rotating body vectors into
//! world coordinates (`R = [x_b y_b z_b]`), SI units, angles in rad.

pub mod annular;
pub mod dual;
pub mod honghu;
pub mod jacobian;
pub mod limits;
pub mod propulsion;
pub mod rigid_body;
pub mod sensors;
pub mod tailsitter_aero;
pub mod trim;
pub mod wind;
