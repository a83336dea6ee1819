//! Physics of the annular-wing quadrotor of Gill & D'Andrea, "An Annular Wing VTOL UAV: Flight
//! Dynamics and Control", *Drones* 4 (2020) 14 (`papers/annular-wing-vtol-gill2020.txt`),
//! §2.2 and Appendix A: a quadrotor whose four propellers are enshrouded by a ring wing that
//! lifts in forward flight.
//!
//! - [`params`]: vehicle data of the white (0.71 kg, flat plate) and blue (0.75 kg, E169-il)
//!   vehicles, Tables 1–3, with every derived or estimated number's source.
//! - [`wing`]: air frame eq. (2), angle of attack eq. (16), loads eq. (11)–(15) with the fits
//!   eq. (19)–(22), the theoretical lift of Appendix A.
//! - [`noise`]: the colored coefficient noise eq. (17)–(18).
//! - [`propeller`]: rotor frame eq. (4), oblique-flow propeller loads eq. (26)–(35), totals about
//!   the centre of mass, and the coefficient form the inner allocation eq. (49)–(63) uses.
//! - [`motor`]: motor electrical dynamics eq. (9).
//! - [`dynamics`]: rigid body with rotor inertia and gyroscopic terms, eq. (5)–(9).
//!
//! # Frames
//! **Body frame B** (Fig. 3): origin at the centre of mass (the quarter-chord point of the ring,
//! §2.1); `k_B` the ring's axis and the thrust axis, pointing where the propellers push and
//! toward the wing's leading edge (in forward flight the air comes from `+k_B`: α = 0 is flight
//! along `k_B`); `i_B`, `j_B` in the rotor plane, between the rotor arms, as eq. (53) assumes.
//! The body frame is exactly the paper's, so every body-frame equation is used as printed.
//!
//! **World frame.** The paper's inertial frame I is z-**up**: `g^I = (0, 0, 9.81)` enters eq. (6)
//! as `−m g^I`, and the tilt angle eq. (71), `arccos(R_{2,2})`, is 0 in hover. This crate's
//! world frame is NED (ARCHITECTURE.md §3.1, `+g` along `z`). We map the paper's I onto NED by
//! the fixed half turn about `x`, `C = diag(1, −1, −1)` (x_I → north, y_I → west, z_I → up), a
//! proper rotation, so `R_B^NED = C R_B^I` is again a rotation and body-frame vectors are
//! unchanged. In NED eq. (6) reads `m v̇ = R F^B + m g` with `g = (0, 0, 9.81)`; in hover `k_B`
//! points to `−z` (`AnnularState::default()` is that attitude) and the tilt angle is
//! `arccos(−R_{2,2})`. Attitude: Hamilton unit quaternion rotating body vectors into world,
//! `R = [i_B j_B k_B]`, `q̇ = ½ q ⊗ (0, ω)`.
//!
//! **Air velocity.** All loads take `v_{A/B}^B`, the velocity of the air relative to the body
//! in body axes (eq. (1)): `R^T (wind − v)`.
//!
//! # Rotor speeds
//! States and functions use the rotor speed magnitude `w_i = |Ω_i|` (as Algorithm 1 and
//! eq. (69) do) with `rotor_spin[i] = ±1` the direction about `+k_B`; the paper's signed
//! `Ω_i = rotor_spin[i] · w_i` and its signed voltage `u_i` follow. Spins (−1, +1, −1, +1)
//! reproduce eq. (53)'s yaw row.
//!
//! # Readings of the paper (typos and gaps)
//! - Eq. (9): the motor term is `K_m (u − K_m Ω)/R_m` (a torque), not the printed current
//!   (`motor.rs`).
//! - Eq. (18): `η̇ = −η/τ + η_u`, not `+τ η`; eq. (23)–(25)'s `T_s` scaling read so that the
//!   coefficient noise is σ ≈ 0.032 ([`params::NOISE_STD`]).
//! - Eq. (28)–(33), (55)–(60): `(πR)²` read as the disk area `πR²`
//!   ([`params::PropellerCoefficients::table3`]).
//! - Eq. (52), (63): the wing moment and the constant thrust term enter with the opposite sign
//!   of the print ([`propeller::AllocationModel`]).
//! - Table 2: rounded values made continuous ([`params::WingFit::reconciled`]); `c_{p,α}` of
//!   eq. (22) missing, estimated ([`params::WingFit::estimated_moment_amplitude`]).
//! - §2.1: chord sized on the measured blue-wing fit ([`params::sized_chord`]).
//! - (A4): the local angle of attack read as the angle to the chord
//!   ([`wing::appendix_a_lift_coefficient`]).

pub mod dynamics;
pub mod motor;
pub mod noise;
pub mod params;
pub mod propeller;
pub mod wing;

pub use dynamics::{
    AnnularDerivative, AnnularInput, AnnularState, aero_and_propulsion_loads,
    angular_momentum_world, derivatives, derivatives_generic, kinetic_energy, plant_input,
    rk4_step, rk4_step_closed,
};
pub use motor::{
    motor_current, motor_torque, rotor_acceleration, steady_state_speed, steady_state_voltage,
    time_constant,
};
pub use noise::{ColoredNoise, WingCoefficientNoise, WingNoise};
pub use params::{AnnularParams, ParamError, PropellerCoefficients, WingFit};
pub use propeller::{
    AllocationModel, RotorCoefficients, RotorLoads, allocation_model, hover_thrust_coefficient,
    hover_torque_coefficient, inflow_ratios, rotor_coefficients, rotor_frame, rotor_loads,
    total_loads,
};
pub use wing::{
    WingCoefficients, WingLoads, air_frame, angle_of_attack, coefficient_slopes, coefficients,
    wing_loads,
};
