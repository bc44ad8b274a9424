"""`allmin simulate`: a scenario runs and writes its results folder; bad scenarios give one
FILE:LINE error and a non-zero exit."""
import csv
import math
import json
import pathlib

import pytest

import allmin
from scenario_helpers import expect_located_error, run

REPO = pathlib.Path(__file__).parents[2]
ARM = REPO / "scenarios" / "arm-flexion.yaml"



@pytest.fixture(scope="module")
def model():
    return allmin.Model.load()


def test_arm_flexion_writes_named_columns_and_summary(cli, tmp_path, model):
    out = tmp_path / "arm"
    result = run(cli, "simulate", str(ARM), "-o", str(out))
    assert result.returncode == 0, result.stderr
    assert "x real time" in result.stdout
    with open(out / "results.csv") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    expected = (["time"] + ["q/" + d for d in model.dof_names] + ["qd/" + d for d in model.dof_names]
                + [p + m for p in ("a/", "gamma/", "lce/", "f/") for m in model.muscle_names]
                + ["energy/kinetic", "energy/potential"])
    assert header == expected
    data = [[float(x) for x in r] for r in rows[1:]]
    assert len(data) == 51  # 0.5 s at 100 Hz, both ends
    assert data[0][0] == 0 and data[-1][0] == pytest.approx(0.5)
    elbow = header.index("q/elbow_r_flex_ext")
    assert data[0][elbow] == 0
    assert data[-1][elbow] < -0.1  # EF_r flexed the elbow (flexion is negative)
    # Stimulated EF_r's calcium level rises towards its u = 0.12 (0.1196 at 0.5 s: M_H = 11.3/s)
    # and its activity with it; a muscle at u = gamma = 0.01 keeps its level.
    a_ef, g_ee = header.index("a/EF_r"), header.index("gamma/EE_r")
    assert data[-1][a_ef] > 0.1
    assert data[-1][g_ee] == pytest.approx(0.01, abs=1e-9)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is True
    assert summary["rows"] == 51
    assert summary["simulated_time"] == pytest.approx(0.5)
    assert summary["real_time_factor"] > 0 and summary["rhs_evaluations"] > summary["steps"] > 0
    # The peak muscle force is the largest F_MTU of the rows (the shoulder flexor holding the arm
    # that EF_r flexes at u = 0.12), and the run stays within the run diagnostics' limits.
    forces = {c: max(r[i] for r in data) for i, c in enumerate(header) if c.startswith("f/")}
    peak = max(forces, key=forces.get)
    assert summary["peak_muscle_force"]["muscle"] == peak[2:]
    assert summary["peak_muscle_force"]["force"] == pytest.approx(forces[peak], rel=1e-9)
    assert summary["warnings"] == []


def test_contact_columns(cli, tmp_path):
    scenario = tmp_path / "heel.yaml"
    scenario.write_text(
        "format: allmin-scenario/1\nduration: 0.02\noutput_rate: 100\n"
        "initial: {settle: false}\n"  # the uncontrolled trunk folds: no rest state
        "contacts:\n"
        "  planes: [{name: floor, point: [0, 0, 0], normal: [0, 0, 1]}]\n"
        "  spheres: [{name: heel_r, body: foot_r, center: [0, 0, -0.0412], radius: 0.03}]\n"
        "  pairs: [{sphere: heel_r, plane: floor}]\n")
    result = run(cli, "simulate", str(scenario), "-o", str(tmp_path / "out"))
    assert result.returncode == 0, result.stderr
    with open(tmp_path / "out" / "results.csv") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    for c in ("fx", "fy", "fz", "fn"):
        assert f"contact/heel_r-floor/{c}" in header
    fn = header.index("contact/heel_r-floor/fn")
    assert float(rows[1][fn]) > 0  # pressed 2 mm into the floor at the start


BASE = ("format: allmin-scenario/1\nduration: 0.1\n")


@pytest.mark.parametrize("text, line, message", [
    (BASE + "output_rat: 10\n", 3, "did you mean 'output_rate'"),
    ("format: allmin-scenario/1\nduration: -1\n", 2, "duration"),
    (BASE + "initial:\n  posture: {elbow_x: 10}\n", 4, "no joint DoF named 'elbow_x'"),
    (BASE + "stimulation: {EF_x: 1}\n", 3, "no muscle named 'EF_x'"),
    (BASE + "stimulation: {EF_r: 1.5}\n", 3, "must be in [0, 1]"),
    (BASE + "integrator: {kind: euler}\n", 3, "kind"),
    (BASE + "contacts:\n  spheres: [{name: s, body: nose, center: [0, 0, 0], radius: 0.01}]\n",
     4, "no body named 'nose'"),
    (BASE + "contacts:\n  planes: [{name: f, point: [0, 0, 0], normal: [0, 0, 1]}]\n"
     "  spheres: [{name: s, body: foot_r, center: [0, 0, 0], radius: 0.01}]\n"
     "  pairs: [{sphere: s, plane: f, mu_static: 0.2, mu_kinetic: 0.5}]\n", 6, "mu_kinetic"),
    ("format: allmin-scenario/2\nduration: 1\n", 1, "allmin-scenario/1"),
])
def test_bad_scenarios(cli, tmp_path, text, line, message):
    expect_located_error(cli, tmp_path, text, line, message)


def test_missing_scenario_file(cli, tmp_path):
    result = run(cli, "simulate", str(tmp_path / "nope.yaml"))
    assert result.returncode == 1
    assert "nope.yaml" in result.stderr


def test_failure_keeps_results_marked_incomplete(cli, tmp_path):
    # A fixed step of 10 ms is far beyond the stiff tendons' stability limit: the state blows
    # up to NaN within a few steps.
    scenario = tmp_path / "blow.yaml"
    scenario.write_text("format: allmin-scenario/1\nduration: 0.5\n"
                        "integrator: {kind: fixed_step, step: 0.01}\n"
                        "stimulation: {default: 0.01, EF_r: 1.0}\n")
    out = tmp_path / "out"
    result = run(cli, "simulate", str(scenario), "-o", str(out))
    assert result.returncode == 2
    # One error; before it, the run diagnostics warn of the runaway values (one line each).
    lines = result.stderr.strip().splitlines()
    errors = [line for line in lines if not line.startswith("allmin: warning: ")]
    assert len(errors) == 1 and "stopped at t = " in errors[0] and "state '" in errors[0]
    summary = json.loads((out / "summary.json").read_text())
    assert len(summary["warnings"]) == len(lines) - 1
    assert summary["complete"] is False and "at t = " in summary["error"]
    with open(out / "results.csv") as f:
        rows = list(csv.reader(f))
    assert len(rows) - 1 == summary["rows"] >= 1  # the rows before the failure are kept
    assert summary["simulated_time"] < 0.5
    # The stop comes before its row is written: no NaN or runaway row is kept.
    assert summary["stop"]["reason"] in ("runaway", "non_finite", "integration_failure")
    assert all(math.isfinite(float(x)) for row in rows[1:] for x in row)


def test_piecewise_linear_stimulation_drives_gamma_as_the_closed_form(cli, tmp_path, model):
    # u(t) = r t for EE_r (knots 0 -> 0, 0.5 s -> 1) from gamma(0) = 0: eq. 3 gives
    # gamma(t) = r (t - (1 - exp(-M_H t)) / M_H). The run uses rtol = atol = 1e-9; gamma's ODE
    # is linear and contractive, so its global error stays a small multiple of that: the
    # bound 1e-6 is loose by three orders.
    scenario = tmp_path / "ramp.yaml"
    scenario.write_text(
        "format: allmin-scenario/1\nduration: 0.5\noutput_rate: 20\n"
        "integrator: {kind: cvode_bdf, rtol: 1.0e-9, atol: 1.0e-9}\n"
        "initial: {gamma: 0.0}\n"
        "stimulation:\n  EE_r: {times: [0, 0.5], values: [0, 1]}\n")
    result = run(cli, "simulate", str(scenario), "-o", str(tmp_path / "out"))
    assert result.returncode == 0, result.stderr
    with open(tmp_path / "out" / "results.csv") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    g, other = header.index("gamma/EE_r"), header.index("gamma/EF_r")
    M = 11.3  # M_H of the bundled model (models/allmin.yaml, activation.M_H)
    r = 2.0
    for row in rows[1:]:
        t = float(row[0])
        expected = r * (t - (1 - math.exp(-M * t)) / M)
        assert float(row[g]) == pytest.approx(expected, abs=1e-6), t
        assert float(row[other]) == 0.0


@pytest.mark.parametrize("stim, message", [
    ("{EE_r: {times: [0, 0.5], values: [0]}}", "as many entries as times"),
    ("{EE_r: {times: [0.5, 0.1], values: [0, 1]}}", "times must increase"),
    ("{EE_r: {times: [0, 0.5], values: [0, 2]}}", "must be in [0, 1]"),
    ("{EE_r: {time: [0], values: [0]}}", "unknown key 'time'"),
])
def test_bad_stimulation_profiles(cli, tmp_path, stim, message):
    scenario = tmp_path / "bad.yaml"
    scenario.write_text(BASE + "stimulation: " + stim + "\n")
    result = run(cli, "simulate", str(scenario), "-o", str(tmp_path / "out"))
    assert result.returncode == 1
    assert result.stderr.startswith(f"{scenario}:3:"), result.stderr
    assert message in result.stderr, result.stderr


def test_opensim_states_file_matches_the_csv(cli, tmp_path, model):
    out = tmp_path / "arm"
    assert run(cli, "simulate", str(ARM), "-o", str(out)).returncode == 0
    lines = (out / "states.sto").read_text().splitlines()
    end = lines.index("endheader")
    header = dict(line.split("=", 1) for line in lines[1:end])
    assert lines[0] == "states" and header["version"] == "1" and header["inDegrees"] == "no"
    columns = lines[end + 1].split("\t")
    assert int(header["nColumns"]) == len(columns) == 1 + 2 * model.nv + 2 * model.nmuscle
    rows = [[float(x) for x in line.split("\t")] for line in lines[end + 2:]]
    assert int(header["nRows"]) == len(rows) == 51
    assert all(len(r) == len(columns) for r in rows)
    joints = model.dof_joint
    assert columns[1] == f"/jointset/{joints[0]}/{model.dof_names[0]}/value"
    assert columns[-1] == f"/forceset/{model.muscle_names[-1]}/fiber_length"
    with open(out / "results.csv") as f:
        table = list(csv.reader(f))
    names = table[0]
    last = [float(x) for x in table[-1]]
    elbow = model.dof_names.index("elbow_r_flex_ext")
    sto_elbow = columns.index(f"/jointset/{joints[elbow]}/elbow_r_flex_ext/value")
    assert rows[-1][sto_elbow] == pytest.approx(last[names.index("q/elbow_r_flex_ext")], rel=1e-10)
    sto_a = columns.index("/forceset/EF_r/activation")
    assert rows[-1][sto_a] == pytest.approx(last[names.index("a/EF_r")], rel=1e-10)
