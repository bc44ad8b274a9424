"""Muscle-level controllers from Python (allmin.Simulation.add_*_controller) and in scenario
files (controllers:)."""
import csv
import pathlib

import numpy as np
import pytest

import allmin
from scenario_helpers import run, simulate_bad


@pytest.fixture(scope="module")
def model():
    return allmin.Model.load()


def released_forearm(model, sim):
    """The neutral posture with the right elbow at -90 deg: the forearm falls when released."""
    q = np.zeros(model.nq)
    q[model.nq - model.nv + model.dof_names.index("elbow_r_flex_ext")] = np.radians(-90)
    return sim.rest_state(q, gamma=0.01)


def record(model, sim, duration=0.3, dt=0.01):
    sim.excitation = np.full(model.nmuscle, 0.01)
    sim.reset(released_forearm(model, sim))
    states, u = [sim.state], [sim.applied_excitation]
    for _ in range(round(duration / dt)):
        states.append(sim.step(dt))
        u.append(sim.applied_excitation)
    return np.array(states), np.array(u)


def test_python_callback_equals_the_builtin_lambda_controller(model):
    # The same law, in numpy, with the same delay: the callback sees the same delayed signals
    # (one history, one interpolation), so the runs differ only by the rounding of u (the C++
    # law may be contracted to fused multiply-adds): far below 1e-9 in the states.
    names = ["EF_r", "EE_r"]
    lce_opt = np.array([model.muscle_parameters(n)["l_CEopt"] for n in names])
    kp, kd, delay = 3.0, 1.0, 0.02

    builtin = allmin.Simulation(model)
    builtin.add_lambda_controller(names, kp=kp, kd=kd, delay=delay)
    y_builtin, u_builtin = record(model, builtin)

    callback_sim = allmin.Simulation(model)
    y0 = released_forearm(model, callback_sim)
    first = model.nq + model.nv
    lam = y0[first + np.array([model.muscle_names.index(n) for n in names])]
    calls = []

    def law(t, lce, dlce, u_open):
        calls.append(t)
        u = (kp * (lce - lam) + kd * dlce) / lce_opt
        return np.where(lce > lam, np.clip(u, 0, 1), 0.0)

    callback_sim.add_callback_controller(law, names, delay=delay)
    y_callback, u_callback = record(model, callback_sim)
    assert len(calls) > 100
    assert np.max(u_builtin[:, model.muscle_names.index("EF_r")]) > 0.05  # the law acted
    assert np.max(np.abs(y_callback - y_builtin)) < 1e-9
    assert np.max(np.abs(u_callback - u_builtin)) < 1e-9
    # The built-in controller reports lambda = the initial l_CE.
    c = builtin.controllers[0]
    assert c["kind"] == "lambda" and c["muscles"] == names and c["delay"] == delay
    np.testing.assert_array_equal(c["lambda"], lam)


def test_hybrid_adds_the_open_loop_and_lambda_holds_the_forearm(model):
    elbow = model.nq - model.nv + model.dof_names.index("elbow_r_flex_ext")
    passive = allmin.Simulation(model)
    y_passive, _ = record(model, passive, duration=0.5)
    hybrid = allmin.Simulation(model)
    hybrid.add_lambda_controller(["EF_r", "EE_r"], hybrid=True)
    y_hybrid, u_hybrid = record(model, hybrid, duration=0.5)
    # At the start l_CE = lambda: the hybrid command is the open loop (0.01).
    assert u_hybrid[0, model.muscle_names.index("EF_r")] == pytest.approx(0.01)
    drift = lambda y: np.max(np.abs(y[:, elbow] + np.radians(90)))
    assert drift(y_passive) > np.radians(45)
    assert drift(y_hybrid) < np.radians(20)


def test_controller_errors(model):
    sim = allmin.Simulation(model)
    with pytest.raises(KeyError, match="EF_x"):
        sim.add_lambda_controller(["EF_x"])
    with pytest.raises(ValueError, match="delay"):
        sim.add_lambda_controller(["EF_r"], delay=-0.01)
    with pytest.raises(ValueError, match="threshold"):
        sim.add_reflex_controller(["EF_r"], threshold=-1)
    with pytest.raises(ValueError, match="entries for 2 muscles"):
        sim.add_lambda_controller(["EF_r", "EE_r"], kp=[1, 2, 3])
    sim.add_reflex_controller(["EF_r"], delay=0.025)
    with pytest.raises(ValueError, match="already has a controller"):
        sim.add_lambda_controller(["EF_r"])
    # A callback returning the wrong number of values: an error at once from reset(), or
    # during a step an IntegrationError naming the time and the message.
    bad = allmin.Simulation(model)
    bad.add_callback_controller(lambda t, lce, dlce, u: np.zeros(3), ["EE_r"])
    with pytest.raises(RuntimeError, match="must return 1 values"):
        bad.reset(bad.rest_state())
    later = allmin.Simulation(model)
    later.add_callback_controller(lambda t, lce, dlce, u: u if t < 0.005 else np.zeros(3), ["EE_r"])
    later.reset(later.rest_state())
    with pytest.raises(allmin.IntegrationError, match="at t = .*must return 1 values"):
        later.step(0.01)



def test_scenario_with_controllers_writes_u_columns(cli, tmp_path, model):
    scenario = tmp_path / "held.yaml"
    scenario.write_text(
        "format: allmin-scenario/1\nduration: 0.3\noutput_rate: 100\n"
        "initial: {posture: {elbow_r_flex_ext: -90}, gamma: 0.01}\n"
        "stimulation: {default: 0.01, EF_r: 0.2}\n"
        "controllers:\n"
        "  - {kind: hybrid, muscles: [EF_r, EE_r], kp: 3, kd: {EE_r: 0.5}, delay: 0.01}\n"
        "  - {kind: reflex, muscles: [FF_r], threshold: 0.05, delay: 0.025}\n")
    result = run(cli, "simulate", str(scenario), "-o", str(tmp_path / "out"))
    assert result.returncode == 0, result.stderr
    with open(tmp_path / "out" / "results.csv") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    assert header[-2 - model.nmuscle:-2] == ["u/" + m for m in model.muscle_names]
    first = [float(x) for x in rows[1]]
    # At t = 0 the hybrid muscles are at lambda: u = the open loop; others their stimulation.
    assert first[header.index("u/EF_r")] == pytest.approx(0.2)
    assert first[header.index("u/EE_r")] == pytest.approx(0.01)
    assert first[header.index("u/FF_r")] == pytest.approx(0.01)
    elbow = header.index("q/elbow_r_flex_ext")
    assert all(abs(float(r[elbow]) + np.radians(90)) < np.radians(20) for r in rows[1:])


BASE = "format: allmin-scenario/1\nduration: 0.1\ncontrollers:\n"


@pytest.mark.parametrize("entry, line, message", [
    ("  - {kind: pid, muscles: [EF_r]}\n", 4, "kind"),
    ("  - {kind: lambda, muscles: [EF_x]}\n", 4, "no muscle named 'EF_x' (did you mean 'EF_r'?)"),
    ("  - {kind: lambda, muscles: [EF_r], delay: -0.01}\n", 4, "delay"),
    ("  - {kind: lambda, muscles: [EF_r], dealy: 0.01}\n", 4, "did you mean 'delay'"),
    ("  - {kind: reflex, muscles: [EF_r], kp: 3}\n", 4, "'kp' does not apply to a reflex"),
    ("  - {kind: reflex, muscles: [EF_r], threshold: 0}\n", 4, "threshold"),
    ("  - {kind: lambda, muscles: [EF_r], lambda: {EE_r: 0.1}}\n", 4,
     "not among this controller's muscles"),
    ("  - {kind: lambda, muscles: [EF_r], lambda: 0.1}\n", 4, "expected 'initial' or a map"),
    ("  - {kind: lambda, muscles: [EF_r]}\n  - {kind: reflex, muscles: [EE_r, EF_r]}\n", 5,
     "muscle 'EF_r' already has a controller (controllers[0])"),
    ("  - {kind: lambda, muscles: all, delay: 0.001}\nintegrator: {kind: fixed_step, step: 0.01}\n",
     4, "shorter than the fixed integrator step"),
    ("  kind: lambda\n", 4, "expected a list"),
])
def test_bad_controller_entries(cli, tmp_path, entry, line, message):
    scenario = tmp_path / "bad.yaml"
    error = simulate_bad(cli, scenario, BASE + entry, tmp_path / "out")
    assert error.startswith(f"{scenario}:{line}:"), error
    assert message in error, error


def test_example_scenario_holds_the_forearm_that_falls_without_its_controllers(cli, tmp_path):
    example = pathlib.Path(__file__).parents[2] / "scenarios" / "forearm-lambda-hold.yaml"
    text = example.read_text()
    passive = tmp_path / "passive.yaml"
    passive.write_text(text[:text.index("controllers:")])
    drifts = []
    for name, scenario in (("held", example), ("passive", passive)):
        out = tmp_path / name
        result = run(cli, "simulate", str(scenario), "-o", str(out))
        assert result.returncode == 0, result.stderr
        with open(out / "results.csv") as f:
            rows = list(csv.reader(f))
        elbow = rows[0].index("q/elbow_r_flex_ext")
        drifts.append(max(abs(float(r[elbow]) + np.radians(90)) for r in rows[1:]))
    # The same bounds as the C++ test of this set-up (controllers_test.cpp).
    assert drifts[0] < np.radians(20)
    assert drifts[1] > np.radians(45)
