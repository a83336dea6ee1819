"""The low-level FMUs in fmpy (Lu et al. §8.1; ARCHITECTURE.md §5, §10): propulsion, rate loop and
sensors, each in CS and ME, against the physics they implement."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import fmu

HOVER_THROTTLE, MASS, G = 0.43, 2.4, 9.81


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_ideal_propulsion_hovers_at_043_and_lags_first_order(fmi_type):
    res = simulate_fmu(fmu("tailsitter_propulsion"), fmi_type=fmi_type, stop_time=0.3, output_interval=0.001,
                       start_values={"model": 0, "initial_thrust": MASS * G,
                                     **{f"motor_command[{i}]": 0.6 for i in (1, 2, 3, 4)}})
    # Model 0 starts at the hover speeds (initial_thrust = m g); steps toward 0.6 with tau = 30 ms.
    assert res["thrust"][0] == pytest.approx(MASS * G, rel=1e-9)
    w0, w_inf = res["rotor_speed[1]"][0], res["rotor_speed[1]"][0] * np.sqrt(0.6 / HOVER_THROTTLE)
    k = int(round(0.030 / 0.001))
    assert (res["rotor_speed[1]"][k] - w0) / (w_inf - w0) == pytest.approx(1 - np.exp(-1), abs=2e-3)
    assert res["thrust"][-1] == pytest.approx(MASS * G * 0.6 / HOVER_THROTTLE, rel=1e-3)
    for i in (1, 2, 3):
        assert abs(res[f"torque[{i}]"][-1]) < 1e-9, "equal rotors: no torque"


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_motor_propeller_hovers_at_043_and_loses_thrust_in_forward_flow(fmi_type):
    # Default model 1, hover throttle: the weight, held.
    res = simulate_fmu(fmu("tailsitter_propulsion"), fmi_type=fmi_type, stop_time=0.5, output_interval=0.001)
    assert res["thrust"][0] == pytest.approx(MASS * G, rel=1e-9)
    assert res["thrust"][-1] == pytest.approx(MASS * G, rel=2e-3)
    # The same throttle with 18 m/s of air along x_b (attitude identity, flying north): the
    # unloaded propellers speed up and give far less thrust (APC 13x10E past J = 0.8).
    res = simulate_fmu(fmu("tailsitter_propulsion"), fmi_type=fmi_type, stop_time=1.0, output_interval=0.001,
                       start_values={"attitude[1]": 1.0, "attitude[3]": 0.0, "velocity[1]": 18.0})
    assert res["axial_airspeed"][-1] == pytest.approx(18.0)
    assert res["rotor_speed[1]"][-1] > 1.03 * res["rotor_speed[1]"][0]
    assert res["thrust"][-1] < 0.25 * MASS * G
    assert res["advance_ratio[1]"][-1] > 0.8


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_rate_controller_maps_thrust_and_answers_a_rate_error(fmi_type):
    res = simulate_fmu(fmu("rate_controller"), fmi_type=fmi_type, stop_time=0.1, output_interval=0.0025,
                       start_values={"thrust_accel_cmd": G, "angular_velocity_cmd[2]": 0.5})
    cmd = np.column_stack([res[f"motor_command[{i}]"] for i in (1, 2, 3, 4)])
    # thr = k_T a_T: the mean throttle is 0.43 at a_T = g; a pitch-rate error makes the +z and
    # -z rotors differ (pitch about y_b from differential thrust).
    assert cmd[-1].mean() == pytest.approx(HOVER_THROTTLE, abs=1e-9)
    assert res["torque_cmd[2]"][-1] > 0.0
    assert np.all((cmd >= 0) & (cmd <= 1))


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_sensors_pass_through_without_noise_and_are_seeded_with(fmi_type):
    clean = simulate_fmu(fmu("sensors"), fmi_type=fmi_type, stop_time=0.2, output_interval=0.01,
                         start_values={"velocity[1]": 3.0})
    assert np.all(clean["velocity_measured[1]"] == 3.0)
    noisy = dict(position_std=0.02, velocity_std=0.05, seed=7)
    a = simulate_fmu(fmu("sensors"), fmi_type=fmi_type, stop_time=2.0, output_interval=0.001, start_values=noisy)
    b = simulate_fmu(fmu("sensors"), fmi_type="CoSimulation", stop_time=2.0, output_interval=0.001, start_values=noisy)
    x = a["position_measured[1]"]
    assert np.std(x) == pytest.approx(0.02, rel=0.1)
    np.testing.assert_array_equal(a["position_measured[1]"][-1], b["position_measured[1]"][-1])
