//! The MPC horizon preview, the outputs of `flatness` that are the inputs of `mpc`: the layout
//! of its five variables (names, units, dimensions, value references), declared once for both
//! units.
//!
//! Row j (1-based) holds the reference at `t + (j − 1)·step`, j = 1..=[`ROWS`], `step` being
//! flatness's `preview_step` and mpc's `period`. Each unit declares its side from these
//! variables, adding its own causality, ranges and descriptions, at their value references,
//! and checks that at compile time with [`is_layout`].
//!
//! This file is compiled into both unit crates: the `mpc` crate includes it by path instead of
//! depending on the `flatness` crate, whose `fmi2*` symbols would then be linked into mpc's
//! library next to mpc's own.

use fmu_export::declare::{Type, Var};
pub use layout::*;

/// Preview rows: the horizon points k = 0..=`MAX_HORIZON` of the MPC, point k in row k + 1.
pub const ROWS: u32 = vtol_controllers::mpc::MAX_HORIZON as u32 + 1;

/// The preview variables at their value references; what a row holds is described by each unit.
#[fmu_export::variables]
pub mod layout {
    use super::ROWS;
    use fmu_export::declare::{Var, real};

    const XYZ: &[&str] = &["x", "y", "z"];
    const NED: &[&str] = &["north", "east", "down"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];

    /// Reference position p_d, world NED, one row per horizon point
    #[vr(100)]
    pub const POSITION: Var = real("preview_position", "m")
        .matrix(ROWS, 3)
        .components(NED);
    /// Reference velocity v_d, world NED, one row per horizon point
    #[vr(140)]
    pub const VELOCITY: Var = real("preview_velocity", "m/s")
        .matrix(ROWS, 3)
        .components(NED);
    /// Reference attitude R_d as a quaternion (w, x, y, z), one row per horizon point
    #[vr(180)]
    pub const ATTITUDE: Var = real("preview_attitude", "1")
        .matrix(ROWS, 4)
        .components(WXYZ);
    /// Reference thrust acceleration a_T, one entry per horizon point
    #[vr(240)]
    pub const THRUST_ACCEL: Var = real("preview_thrust_accel", "m/s2").vector(ROWS);
    /// Reference body rates omega_d, one row per horizon point
    #[vr(260)]
    pub const ANGULAR_VELOCITY: Var = real("preview_angular_velocity", "rad/s")
        .matrix(ROWS, 3)
        .components(XYZ);
}

// Each variable ends before the next one starts (a longer horizon needs new value references).
const _: () = {
    let mut i = 1;
    while i < VARIABLES.len() {
        assert!(
            VARIABLES[i - 1].next_vr() <= VARIABLES[i].vr,
            "preview variables overlap: MAX_HORIZON outgrew the value references"
        );
        i += 1;
    }
};

/// Whether `side`, a unit's preview variables in layout order, is the layout: the same names,
/// value references, dimensions and units.
pub const fn is_layout(side: &[Var]) -> bool {
    if side.len() != VARIABLES.len() {
        return false;
    }
    let mut i = 0;
    while i < side.len() {
        let (s, l) = (&side[i], &VARIABLES[i]);
        let same = s.vr == l.vr
            && s.dims[0] == l.dims[0]
            && s.dims[1] == l.dims[1]
            && s.array == l.array
            && same_text(s.name, l.name)
            && same_text(unit(s), unit(l));
        if !same {
            return false;
        }
        i += 1;
    }
    true
}

const fn unit(v: &Var) -> &'static str {
    match v.ty {
        Type::Real { unit, .. } => unit,
        _ => "",
    }
}

const fn same_text(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}
