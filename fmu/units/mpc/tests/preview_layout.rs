//! The preview that `flatness` writes is the preview `mpc` reads: the same variables, name for
//! name, at the same value references, with the same dimensions and units, outputs of the one
//! and inputs of the other.
//!
//! One test binary cannot link both unit crates (each defines the `fmi2*` symbols), so the
//! flatness declaration is compiled here from its own files, as the flatness crate compiles it.

#[path = "../../flatness/src/declaration.rs"]
mod flatness;
#[path = "../../flatness/src/preview.rs"]
mod preview;

use fmu_export::model::{Causality, Variable};
use fmu_export::{ModelInfo, Unit};
use vtol_controllers::mpc::MAX_HORIZON;

/// The scalars of the preview arrays, in declaration order.
fn preview_scalars(info: &ModelInfo) -> Vec<&Variable> {
    info.variables
        .iter()
        .filter(|v| {
            v.array
                .as_ref()
                .is_some_and(|a| a.name.starts_with("preview_"))
        })
        .collect()
}

#[test]
fn flatness_outputs_are_the_mpc_inputs() {
    let flatness = flatness::model_info();
    let mpc = <mpc::MpcUnit as Unit>::model_info();
    let (outputs, inputs) = (preview_scalars(&flatness), preview_scalars(&mpc));
    // Rows 1..=N + 1 of position, velocity, attitude, thrust acceleration and body rates.
    assert_eq!(outputs.len(), (MAX_HORIZON + 1) * (3 + 3 + 4 + 1 + 3));
    assert_eq!(outputs.len(), inputs.len());
    for (out, input) in outputs.iter().zip(&inputs) {
        assert_eq!(out.name, input.name);
        assert_eq!(out.vr, input.vr, "{}", out.name);
        assert_eq!(out.unit(), input.unit(), "{}", out.name);
        let (a, b) = (out.array.as_ref().unwrap(), input.array.as_ref().unwrap());
        assert_eq!((&a.dims, a.index), (&b.dims, b.index), "{}", out.name);
        assert_eq!(a.dims[0], MAX_HORIZON + 1, "{}", out.name);
        assert_eq!(out.causality, Causality::Output, "flatness {}", out.name);
        assert_eq!(input.causality, Causality::Input, "mpc {}", input.name);
    }
}

#[test]
fn the_preview_is_the_layout_in_both_units() {
    for info in [flatness::model_info(), <mpc::MpcUnit as Unit>::model_info()] {
        let first: Vec<_> = preview_scalars(&info)
            .into_iter()
            .filter(|v| v.array.as_ref().unwrap().index == 0)
            .map(|v| (v.array.as_ref().unwrap().name.as_str(), v.vr))
            .collect();
        let layout: Vec<_> = preview::VARIABLES.iter().map(|v| (v.name, v.vr)).collect();
        assert_eq!(first, layout, "{}", info.model_identifier);
    }
}
