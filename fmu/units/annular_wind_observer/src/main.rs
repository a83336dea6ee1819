//! Writes this unit's modelDescription.xml or `.fmu` (run by `cargo xtask fmus`).
fn main() {
    fmu_export::package::unit_main::<annular_wind_observer::WindObserverUnit>();
}
