"""The shipped .ssp archives in OSP libcosim (libcosimpy), against vtol and fmpy's simulate_ssp.

libcosim needs what SSP 1.0 lets a system say and these archives now say: a type on every
connector (`<ssc:Real unit="m"/>`, ...) and its own step-size annotation
(`com.opensimulationplatform` / `osp:FixedStepAlgorithm baseStepSize`). It applies the inline
parameter bindings, String ones included, and before the first step it propagates the initial
outputs to the inputs in initialization mode, then steps every FMU from the same time and
transfers outputs afterwards (Jacobi). That is what `vtol run --algorithm jacobi` does, so the
two must agree to rounding. fmpy's simulate_ssp also steps Jacobi, but starts every connector at
0 (its first step sees zero inputs) and ignores the SSD's bindings: against it the tolerances
below are what that first step leaves after T.
"""

import functools
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

from conftest import SSP_DIR, read_csv

STEP = 1e-3  # s, every system's step (checked against the archive's OSP annotation)
EVERY = 100  # steps between the samples compared with vtol (0.1 s)
G = 9.81

# libcosim logs every FMU it loads at "info".
log_output_level(CosimLogLevel.ERROR)


def axes(component, variable, n):
    return [f"{component}.{variable}[{i}]" for i in range(1, n + 1)]


def rigid_body(rotors=None):
    """The main outputs: position, velocity, attitude, angular velocity (and rotor speeds)."""
    groups = {
        "position": axes("dynamics", "position", 3),
        "velocity": axes("dynamics", "velocity", 3),
        "attitude": axes("dynamics", "attitude", 4),
        "angular_velocity": axes("dynamics", "angular_velocity", 3),
    }
    if rotors:
        groups["rotor_speed"] = axes(rotors, "rotor_speed", 4)
    return groups


# Per system: stop time, start values (the plant alone sits in its hover trim, so it is pushed
# as in test_ssp.py), the signals by group, and the bound on |libcosim - fmpy| at the stop time
# per group, with why.
SYSTEMS = {
    "tailsitter_plant": dict(
        stop=2.0,
        start={"dynamics.thrust": 30.0, "dynamics.torque[2]": -0.01, "dynamics.torque[1]": 0.002,
               "wind.gust_amplitude[2]": 4.0, "wind.gust_start": 0.5, "wind.gust_duration": 1.0},
        groups=rigid_body() | {"aero": ["aero.airspeed", "aero.angle_of_attack"]},
        # From rest the first step's inputs are zero in every master (no airspeed, no aero
        # force; the gust starts at 0.5 s): fmpy equals vtol's Jacobi to 1e-9 (test_ssp.py),
        # and so must libcosim. Measured: 6.6e-13.
        fmpy=dict(position=1e-9, velocity=1e-9, attitude=1e-9, angular_velocity=1e-9, aero=1e-9),
    ),
    "tailsitter_feedforward": dict(
        stop=3.0,  # 2 s hover, then the first second of the transition to 18 m/s
        start={},
        groups=rigid_body(),
        # Open loop: fmpy's first step has zero thrust, so the body sinks g*h faster than in
        # libcosim from then on and nothing corrects it: |dv| = g*h, |dp| = g*h*(T - h)
        # (measured 9.82e-3 m/s, 2.94e-2 m); 10 % margin. The 9.8 mm/s sink changes the
        # aerodynamic moment, open loop, for T: measured |dq| 4.1e-6, |dw| 5.7e-5 rad/s; 10x.
        fmpy=dict(position=1.1 * G * STEP * 3.0, velocity=1.1 * G * STEP,
                  attitude=4e-5, angular_velocity=6e-4),
    ),
    "tailsitter_mpc": dict(
        stop=3.0,
        start={},
        groups=rigid_body("propulsion") | {"command": ["mpc.thrust_accel_cmd"]},
        # Closed loop: the same zero first step, absorbed by the MPC; the bound asks the loop
        # to have removed 90 % of the open-loop drift (g*h*T/10, g*h/10). Measured |dp| 1.8e-5
        # m, |dv| 1.6e-4 m/s. Attitude, rates, rotor speeds and the thrust-acceleration command
        # settle too: measured 1.2e-6, 3.1e-6 rad/s, 4.6e-2 rad/s (the DC motors' ~64 ms speed
        # time constant keeps the first step's difference longest), 1.4e-4 m/s2; 10x.
        fmpy=dict(position=G * STEP * 3.0 / 10, velocity=G * STEP / 10, attitude=1.2e-5,
                  angular_velocity=3.1e-5, rotor_speed=4.6e-1, command=1.4e-3),
    ),
    "annular_wing": dict(
        stop=3.0,  # the sec. 5 line: 5 m flown, 5 m/s, tilted 50 deg at 3 s
        start={},
        groups=rigid_body("dynamics") | {"tilt": ["dynamics.tilt"]},
        # As the MPC loop, through the cascade of sec. 3. Measured |dp| 3.4e-4 m, |dv| 3.1e-4
        # m/s; |dq| 6.0e-6, |dw| 4.4e-5 rad/s, rotor speeds 6.2e-3 rad/s, tilt 1.3e-5 rad; 10x.
        fmpy=dict(position=G * STEP * 3.0 / 10, velocity=G * STEP / 10, attitude=6e-5,
                  angular_velocity=4.4e-4, rotor_speed=6.2e-2, tilt=1.3e-4),
    ),
}


def signals(system):
    return [s for group in SYSTEMS[system]["groups"].values() for s in group]


def osp_step(ssp):
    """baseStepSize of the archive's OSP annotation (libcosim has no other default step:
    without it, libcosimpy's from_ssp_file runs with no algorithm and crashes)."""
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    ns = {"ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
          "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations"}
    found = root.findall(".//ssc:Annotation[@type='com.opensimulationplatform']/osp:Algorithm/"
                         "osp:FixedStepAlgorithm", ns)
    assert len(found) == 1, f"{ssp}: no OSP step annotation"
    return float(found[0].get("baseStepSize"))


def run_libcosim(ssp, stop, names, start=None):
    """libcosim from the archive alone; the values after every EVERY steps, (rows, names)."""
    assert osp_step(ssp) == STEP
    ex = CosimExecution.from_ssp_file(str(ssp))
    observer = CosimObserver.create_last_value()
    assert ex.add_observer(observer)
    slave = {s.name.decode(): s.index for s in ex.slave_infos()}
    ref = {c: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for c, i in slave.items()}
    for name, value in (start or {}).items():
        c, v = name.split(".", 1)
        assert ex.real_initial_value(slave[c], ref[c][v], value), name
    by_slave = {}
    for col, name in enumerate(names):
        c, v = name.split(".", 1)
        by_slave.setdefault(c, []).append((col, ref[c][v]))
    n = round(stop / STEP)
    rows = np.empty((n // EVERY, len(names)))
    for k in range(n // EVERY):
        assert ex.step(EVERY), f"libcosim failed at step {k * EVERY}"
        for c, cols in by_slave.items():
            rows[k, [i for i, _ in cols]] = observer.last_real_values(slave[c], [r for _, r in cols])
    # libcosim counts time in integer nanoseconds.
    assert ex.status().current_time == n * round(STEP * 1e9)
    return rows


def run_vtol(vtol, ssp, stop, start, out):
    cmd = [str(vtol), "run", str(ssp), "--stop-time", str(stop), "--step", str(STEP), "--algorithm", "jacobi",
           "--out", str(out), "--no-plot", "--quiet"]
    for k, v in start.items():
        cmd += ["--set", f"{k}={v}"]
    subprocess.run(cmd, check=True, capture_output=True)
    return read_csv((out / "results.csv").read_text())


@functools.cache
def libcosim(system):
    s = SYSTEMS[system]
    return run_libcosim(SSP_DIR / f"{system}.ssp", s["stop"], signals(system), s["start"])


@pytest.mark.parametrize("system", SYSTEMS)
def test_libcosim_equals_vtol_jacobi(system, cargo_bins, tmp_path):
    s = SYSTEMS[system]
    ours = run_vtol(cargo_bins["vtol"], SSP_DIR / f"{system}.ssp", s["stop"], s["start"], tmp_path)
    theirs = libcosim(system)
    # vtol's row 0 is t0; libcosim's row k is after (k + 1) * EVERY steps.
    rows = np.arange(1, len(theirs) + 1) * EVERY
    assert len(ours) == rows[-1] + 1
    for col, name in enumerate(signals(system)):
        a = ours[name][rows]
        assert np.all(np.isfinite(theirs[:, col])), name
        # Same algorithm and the same initial propagation: only rounding differs (libcosim's
        # time points are integer nanoseconds, k*1e6 ns*1e-9 is not always k*1e-3 in binary).
        # Measured at most 2e-11 rad/s on rotor speeds of 530 rad/s, 7e-13 elsewhere.
        np.testing.assert_allclose(theirs[:, col], a, rtol=1e-9, atol=1e-9, err_msg=name)


@pytest.mark.parametrize("system", SYSTEMS)
def test_libcosim_final_values_match_fmpy(system):
    s = SYSTEMS[system]
    ps = ParameterSet(name="start", parameters=[Parameter(name=k, type="Real", value=v) for k, v in s["start"].items()])
    fmpy = simulate_ssp(str(SSP_DIR / f"{system}.ssp"), stop_time=s["stop"], step_size=STEP, parameter_set=ps)
    # fmpy's row k is after step k + 1 (recorded under the time the step started).
    n = round(s["stop"] / STEP)
    np.testing.assert_allclose(fmpy["time"][n - 1] + STEP, s["stop"], atol=1e-9)
    final = libcosim(system)[-1]
    names = signals(system)
    for group, members in s["groups"].items():
        tol = s["fmpy"][group]
        for name in members:
            a, b = final[names.index(name)], fmpy[name][n - 1]
            assert abs(a - b) <= tol, f"{name}: libcosim {a:.9g}, fmpy {b:.9g}, |d| {abs(a - b):.3g} > {tol:.3g}"


def test_the_flights_are_not_trivial():
    """What the comparisons above compare: each system has moved by its stop time."""
    final = {system: dict(zip(signals(system), libcosim(system)[-1])) for system in SYSTEMS}
    assert final["tailsitter_plant"]["dynamics.position[3]"] < -51.0, "climbed"
    assert final["tailsitter_plant"]["aero.airspeed"] > 3.0
    assert final["tailsitter_feedforward"]["dynamics.velocity[1]"] > 0.1, "the transition has begun"
    assert final["tailsitter_mpc"]["dynamics.velocity[1]"] > 0.1
    assert final["annular_wing"]["dynamics.position[1]"] > 4.0, "flown the first metres of the line"
    assert final["annular_wing"]["dynamics.tilt"] > np.radians(40)


def test_libcosim_applies_the_inline_bindings(cargo_bins, tmp_path):
    """The SSD's own bindings (a String and a Real) reach the FMUs in libcosim as in vtol; fmpy's
    simulate_ssp ignores them (the shipped bindings equal the FMU defaults for that reason)."""
    ssp = tmp_path / "bound.ssp"
    with zipfile.ZipFile(SSP_DIR / "tailsitter_feedforward.ssp") as src, zipfile.ZipFile(ssp, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "SystemStructure.ssd":
                text = data.decode()
                for old, new in [('value="transition_18ms.json"', 'value="banked_turn.json"'),
                                 ('<ssv:Parameter name="gravity[3]"><ssv:Real value="9.81"/>',
                                  '<ssv:Parameter name="gravity[3]"><ssv:Real value="9.0"/>')]:
                    assert text.count(old) == 1, old
                    text = text.replace(old, new)
                data = text.encode()
            dst.writestr(item, data)
    names = ["flatness.position_ref[1]", "dynamics.position[3]", "dynamics.velocity[3]"]
    theirs = run_libcosim(ssp, 1.0, names + ["dynamics.gravity[3]"])[-1]
    ours = run_vtol(cargo_bins["vtol"], ssp, 1.0, {}, tmp_path / "vtol")
    np.testing.assert_allclose(theirs[:3], [ours[n][-1] for n in names], rtol=1e-9, atol=1e-9)
    assert theirs[3] == 9.0, "the Real binding"
    assert theirs[0] > 11.0, "the String binding: banked_turn.json starts at 12 m/s north"
    fmpy = simulate_ssp(str(ssp), stop_time=1.0, step_size=STEP)
    assert abs(fmpy["flatness.position_ref[1]"][-1]) < 1e-6, "fmpy flew the FMU default (hover)"
    assert abs(fmpy["dynamics.velocity[3]"][-1] - theirs[2]) > 0.1, "and its gravity"
