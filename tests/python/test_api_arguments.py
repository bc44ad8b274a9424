"""Argument checking of the Python API (issue 21): wrong types are TypeErrors (never a crash),
excitations outside [0, 1] and non-finite times ValueErrors, missing files FileNotFoundErrors."""
import math
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import allmin
import allmin._allmin
from allmin.results import PlotError, Results, read_csv


@pytest.fixture(scope="module")
def model():
    return allmin.Model.load()


@pytest.fixture
def sim(model):
    s = allmin.Simulation(model)
    s.reset(s.rest_state())
    return s


def run_python(code):
    """`code` in a fresh interpreter (a crash there fails the test instead of ending pytest)."""
    # The allmin this test imported (its folder first: the source tree's python/ has no module).
    here = os.path.dirname(os.path.dirname(allmin.__file__))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([here, os.environ.get("PYTHONPATH", "")]))
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, env=env, timeout=600)


def test_simulation_of_none_is_a_type_error_not_a_crash():
    result = run_python("""
        import allmin
        try:
            allmin.Simulation(None)
        except TypeError:
            print("TypeError")
    """)
    assert result.returncode == 0, result.stderr[-2000:]
    assert result.stdout.strip() == "TypeError"


def test_model_arguments_refuse_none_and_foreign_objects(model, sim):
    foreign = [None, 3, "model.yaml", model.data, sim]
    calls = {
        "Simulation": lambda x: allmin.Simulation(x),
        "validate": lambda x: allmin.validate(x),
        "mtu_eval": lambda x: allmin.mtu_eval(x, "EF_r", 0.1, 0.3, 0.0, 0.5),
        "mtu_equilibrium": lambda x: allmin.mtu_equilibrium(x, "EF_r", 0.3, 0.5),
        "results_schema": lambda x: allmin._allmin.results_schema(x, controls=True),
    }
    for name, call in calls.items():
        for x in foreign:
            if name == "Simulation" and x is None:
                continue  # crashed the interpreter: tested in a fresh one above
            with pytest.raises(TypeError):
                call(x)
                pytest.fail("%s(%r) accepted" % (name, x))


def test_getters_called_on_foreign_objects_are_type_errors(model, sim):
    for getter, foreign in [(allmin.Data.muscle_lce.fget, model),
                            (allmin.Data.body_pose_R.fget, sim),
                            (allmin.Data.root_pose_p.fget, None),
                            (allmin.Model.body_mass.fget, model.data),
                            (allmin.Model.body_mass.fget, None)]:
        with pytest.raises(TypeError):
            getter(foreign)
    for method, foreign in [(allmin.Simulation.step, model), (allmin.Model.mass_matrix, sim),
                            (allmin.Simulation.reset, None)]:
        with pytest.raises(TypeError):
            method(foreign, 0.1)
    with pytest.raises(TypeError):
        allmin.Data(model)  # a Data comes from a Model or a Simulation only
    with pytest.raises(TypeError):
        sim.add_callback_controller(None)


def test_every_function_and_method_survives_none_arguments():
    """Each public callable with 0 to 4 None arguments, in a fresh interpreter: exceptions are
    fine, a crash is not."""
    result = run_python("""
        import allmin, allmin._allmin
        model = allmin.Model.load()
        sim = allmin.Simulation(model)
        sim.reset(sim.rest_state())
        targets = [getattr(allmin._allmin, n) for n in dir(allmin._allmin)
                   if not n.startswith("_") and callable(getattr(allmin._allmin, n))
                   and not isinstance(getattr(allmin._allmin, n), type)]
        for obj in (model, sim, model.data):
            targets += [getattr(obj, n) for n in dir(obj)
                        if not n.startswith("_") and callable(getattr(obj, n))]
        targets += [allmin.Simulation, allmin.Simulation.from_scenario, allmin.Model.load]
        calls = 0
        for f in targets:
            for n in range(5):
                try:
                    f(*([None] * n))
                except Exception:
                    pass
                calls += 1
        print(calls)
    """)
    assert result.returncode == 0, result.stderr[-2000:]
    assert int(result.stdout) > 100


@pytest.mark.parametrize("u", [-5.0, 2.0, math.nan, -1e-12, 1 + 1e-12, math.inf])
def test_excitations_outside_zero_one_are_refused(model, sim, u):
    before = sim.excitation.copy()
    with pytest.raises(ValueError, match=r"u must be in \[0, 1\]"):
        sim.set_excitation("EF_r", u)
    values = before.copy()
    values[3] = u
    expected = ("excitation of muscle '%s' must be in \\[0, 1\\]" % model.muscle_names[3]
                if math.isfinite(u) else "excitation\\[3\\] is not finite")
    with pytest.raises(ValueError, match=expected):
        sim.excitation = values
    np.testing.assert_array_equal(sim.excitation, before)  # unchanged by the refusals


def test_excitations_in_zero_one_are_taken_as_given(model, sim):
    for u in (0.0, 1.0, 0.25):
        sim.set_excitation("EF_r", u)
        assert sim.excitation[model.muscle_names.index("EF_r")] == u
    sim.excitation = np.linspace(0, 1, model.nmuscle)
    np.testing.assert_array_equal(sim.excitation, np.linspace(0, 1, model.nmuscle))


@pytest.mark.parametrize("t", [math.nan, math.inf, -math.inf])
def test_non_finite_times_are_refused(sim, t):
    y = sim.state
    with pytest.raises(ValueError, match="t0 must be finite"):
        sim.reset(y, t0=t)
    with pytest.raises(ValueError, match="t must be finite"):
        sim.advance_to(t)
    with pytest.raises(ValueError, match="dt must be finite"):
        sim.step(t)
    with pytest.raises(ValueError, match="times must be finite"):
        sim.set_breakpoints([0.1, t])
    with pytest.raises(ValueError, match="max_time must be finite"):
        sim.settle(y, max_time=t)
    assert sim.time == 0.0  # nothing ran


def test_unknown_muscles_are_suggested_by_family_and_case(sim):
    with pytest.raises(KeyError, match="no muscle named 'LSF_r' \\(did you mean 'LSF'\\?\\)"):
        sim.set_excitation("LSF_r", 0.5)
    with pytest.raises(KeyError, match="did you mean 'EF_r'"):
        sim.set_excitation("ef_r", 0.5)


def test_missing_files_are_file_not_found_errors(tmp_path):
    missing = str(tmp_path / "missing.yaml")
    calls = [lambda: allmin.Model.load(missing),
             lambda: allmin.simulate(missing),
             lambda: allmin.Simulation.from_scenario(missing),
             lambda: allmin._allmin.results_schema(missing)]
    for call in calls:
        with pytest.raises(FileNotFoundError) as info:
            call()
        e = info.value
        assert isinstance(e, allmin.ModelError) and isinstance(e, allmin.MissingFileError)
        assert e.filename == missing and e.errno == 2 and e.file == missing
        assert str(e) == missing + ": error: cannot open file (no such file)"


def test_missing_files_named_by_a_scenario_are_file_not_found_errors(tmp_path):
    scenario = {"format": "allmin-scenario/1", "model": str(tmp_path / "nope.yaml"),
                "duration": 0.1}
    with pytest.raises(FileNotFoundError, match="model: no file") as info:
        allmin.simulate(scenario)
    assert info.value.field == "model" and info.value.filename == str(tmp_path / "nope.yaml")
    path = tmp_path / "stim.yaml"
    path.write_text("format: allmin-scenario/1\nduration: 0.1\nstimulation: {file: u.csv}\n")
    with pytest.raises(FileNotFoundError) as info:
        allmin.Simulation.from_scenario(str(path))
    assert info.value.line == 3 and info.value.filename == str(tmp_path / "u.csv")
    # A file that exists but is bad stays a ModelError only.
    path.write_text("format: allmin-scenario/1\nduration: -1\n")
    with pytest.raises(allmin.ModelError) as info:
        allmin.simulate(str(path))
    assert not isinstance(info.value, FileNotFoundError)


def test_missing_results_are_file_not_found_errors(tmp_path):
    with pytest.raises(FileNotFoundError) as info:
        read_csv(str(tmp_path / "results.csv"))
    assert isinstance(info.value, PlotError)
    assert str(info.value) == "%s: no such file" % (tmp_path / "results.csv")
    with pytest.raises(FileNotFoundError):
        Results(str(tmp_path / "nowhere"))
    with pytest.raises(FileNotFoundError) as info:
        Results(str(tmp_path))  # a folder without results.csv
    assert info.value.filename == str(tmp_path / "results.csv")
    (tmp_path / "file").write_text("x")
    with pytest.raises(PlotError) as info:
        Results(str(tmp_path / "file"))  # exists, not a folder
    assert not isinstance(info.value, FileNotFoundError)


@pytest.mark.parametrize("bad", [0.0, -1.0, math.nan, math.inf])
def test_simulate_max_wall_must_be_a_positive_number_of_seconds(bad):
    scenario = Path(__file__).resolve().parents[2] / "scenarios" / "arm-flexion.yaml"
    with pytest.raises(ValueError, match="max_wall"):
        allmin.simulate(str(scenario), max_wall=bad)


def test_simulate_max_wall_ends_the_run_cleanly_with_its_reason():
    # standing simulates 3 s at a few times real time: one millisecond of wall time stops it
    # long before its end, with the rows so far and the reason in the summary.
    scenario = Path(__file__).resolve().parents[2] / "scenarios" / "standing.yaml"
    result = allmin.simulate(str(scenario), max_wall=1e-3)
    summary = result["summary"]
    assert summary["complete"] is False
    assert summary["stop"]["reason"] == "max_wall"
    assert 1 <= summary["rows"] == len(result["time"])
    assert result["time"][-1] < 3.0
