//! `trajectory`: plays a flat-output trajectory file (Lu et al. §4: the flat output is the
//! position p; Algorithm 1 needs p⁽⁰⁾…p⁽⁴⁾). Past its end it holds the final state.

use fmu_export::{Error, Log, ModelInfo, Setup, Unit, Values, export_fmi2};
use serde::{Deserialize, Serialize};
use vars::*;
use vtol_controllers::trajectory::Trajectory;

/// The unit's variables, one declaration each; value references follow the order.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Var, block, real};

    const NED: &[&str] = &["north", "east", "down"];

    /// Reference position p, world NED
    pub const POSITION_REF: Var = real("position_ref", "m")
        .output()
        .vector(3)
        .components(NED)
        .depends_on(&[]);
    /// Reference velocity p', world NED
    pub const VELOCITY_REF: Var = real("velocity_ref", "m/s")
        .output()
        .vector(3)
        .components(NED)
        .depends_on(&[]);
    /// Reference acceleration p'', world NED
    pub const ACCELERATION_REF: Var = real("acceleration_ref", "m/s2")
        .output()
        .vector(3)
        .components(NED)
        .depends_on(&[]);
    /// Reference jerk p(3), world NED
    pub const JERK_REF: Var = real("jerk_ref", "m/s3")
        .output()
        .vector(3)
        .components(NED)
        .depends_on(&[]);
    /// Reference snap p(4), world NED
    pub const SNAP_REF: Var = real("snap_ref", "m/s4")
        .output()
        .vector(3)
        .components(NED)
        .depends_on(&[]);
    /// Duration of the trajectory; past its end the final state is held
    pub const DURATION: Var = real("duration", "s").output().depends_on(&[]);
    /// The trajectory_file parameter (unit_params::trajectory)
    #[vr(20)]
    pub const TRAJECTORY: Var = block(unit_params::trajectory::VARIABLES);
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct TrajectoryPlayer {
    trajectory: Trajectory,
}

impl Unit for TrajectoryPlayer {
    fn model_info() -> ModelInfo {
        let info = ModelInfo::new(
            "trajectory",
            "Flat-output trajectory player: position and its derivatives up to snap from a JSON trajectory file (Lu et al. 2023, sec. 4)",
        )
        .vars(VARIABLES);
        unit_params::trajectory::declare(info, TRAJECTORY)
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let trajectory = unit_params::trajectory::load(setup, TRAJECTORY)?;
        Ok(TrajectoryPlayer { trajectory })
    }

    fn evaluate(&mut self, time: f64, v: &mut Values, _log: &Log) -> Result<(), Error> {
        let f = self.trajectory.evaluate(time);
        v.set_array(POSITION_REF, f.position.as_slice());
        v.set_array(VELOCITY_REF, f.velocity.as_slice());
        v.set_array(ACCELERATION_REF, f.acceleration.as_slice());
        v.set_array(JERK_REF, f.jerk.as_slice());
        v.set_array(SNAP_REF, f.snap.as_slice());
        v.set_real(DURATION, self.trajectory.duration());
        Ok(())
    }
}

export_fmi2!(TrajectoryPlayer);
