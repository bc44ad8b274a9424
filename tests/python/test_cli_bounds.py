"""Bounded runs, no silent NaN (issue 21, item 3): absurd scenario values are located errors
(file, line, field, value), a diverging run stops with "complete": false and the reason, and
integrator.max_steps and --max-wall end a run cleanly with exit status 3."""
import csv
import json
import math
import pathlib

import pytest

from scenario_helpers import expect_located_error, run

REPO = pathlib.Path(__file__).parents[2]
ARM = REPO / "scenarios" / "arm-flexion.yaml"
BRAKING = REPO / "scenarios" / "braking.yaml"

BASE = "format: allmin-scenario/1\nduration: 0.1\n"
CONTACTS = ("contacts:\n  planes: [{name: f, point: [0, 0, 0], normal: [0, 0, 1]}]\n"
            "  spheres: [{name: s, body: foot_r, center: %s, radius: %s}]\n"
            "  pairs: [{sphere: s, plane: f%s}]\n")
LAMBDA = "controllers: [{kind: lambda, muscles: [EF_r], %s}]\n"
BELT = ("root: {mode: prescribed}\n"
        "belts: [{name: b, start: %s, end: [0, 0.2, 0.5], stiffness: %s}]\n")


# The findings and their neighbours: each value is refused at its line.
@pytest.mark.parametrize("text, line, message", [
    ("format: allmin-scenario/1\nduration: 1e-308\n", 2, "duration: must be in [1e-06, 10000] s"),
    ("format: allmin-scenario/1\nduration: 1e6\n", 2, "duration: must be in"),
    (BASE + "output_rate: 2147483648\n", 3, "output_rate: must be in [0, 1e+06] Hz"),
    ("format: allmin-scenario/1\nduration: 100\noutput_rate: 10000\n", 3,
     "gives 1e+06 rows over duration 100 s, more than 200000"),
    (BASE + "integrator: {atol: 1.0e26}\n", 3, "integrator.atol: must be in [1e-14, 0.001]"),
    (BASE + "integrator: {rtol: 1.0e3}\n", 3, "integrator.rtol: must be in [1e-12, 0.1]"),
    (BASE + "integrator: {kind: fixed_step, step: 1}\n", 3, "integrator.step: must be in"),
    (BASE + LAMBDA % "kp: 1.8e19", 3, "kp: must be in [0, 10000], got 1.8e19"),
    (BASE + LAMBDA % "kp: -3", 3, "kp: must be in [0, 10000]"),
    (BASE + LAMBDA % "kd: 1e9", 3, "kd: must be in [0, 100] s"),
    (BASE + LAMBDA % "delay: 1e6", 3, "delay: must be in [0, 10] s"),
    (BASE + CONTACTS % ("[0, 0, 2e9]", "0.03", ""), 5,
     "contacts.spheres[0].center[2]: must be at most 100 m in size, got 2e9"),
    (BASE + CONTACTS % ("[0, 0, 0]", "1e5", ""), 5,
     "contacts.spheres[0].radius: must be at most 100 m in size"),
    (BASE + CONTACTS % ("[0, 0, 0]", "0.03", ", stiffness: 1e30"), 6,
     "stiffness: must be at most 1e+12 N/m^n in size"),
    (BASE + BELT % ("[0, 0, 1e9]", "1e5"), 4, "belts[0].start[2]: must be at most 100 m"),
    (BASE + BELT % ("[0, 0, 1]", "1e19"), 4, "belts[0].stiffness: must be at most 1e+08 N"),
    (BASE + "loads: [{name: l, body: hand_r, force: [0, 0, 1e12]}]\n", 3,
     "loads[0].force[2]: must be at most 1e+06 N"),
    (BASE + "root: {position: [0, 0, 1e19]}\n", 3, "root.position[2]: must be at most 100 m"),
    (BASE + "initial: {posture: {elbow_r_flex_ext: 5000}}\n", 3,
     "elbow_r_flex_ext: must be at most 360 deg in size, got 5000"),
])
def test_absurd_values_are_located_errors(cli, tmp_path, text, line, message):
    expect_located_error(cli, tmp_path, text, line, message)


def test_shipped_scenarios_stay_within_the_ranges_and_bounds(cli, tmp_path):
    for scenario in sorted((REPO / "scenarios").glob("*.yaml")):
        out = tmp_path / scenario.stem
        result = run(cli, "simulate", str(scenario), "-o", str(out))
        assert result.returncode == 0, result.stderr
        assert json.loads((out / "summary.json").read_text())["complete"] is True


def read_rows(folder):
    with open(folder / "results.csv") as f:
        return list(csv.reader(f))


def test_a_diverging_run_stops_with_the_reason_and_no_nan_row(cli, tmp_path):
    # 5 kN m on the free hand (no muscles, no joint limits): the wrist spins past 4 pi.
    scenario = tmp_path / "spin.yaml"
    scenario.write_text(
        "format: allmin-scenario/1\nduration: 0.5\nforces: {muscles: false, joint_limits: false}\n"
        "loads: [{name: spin, body: hand_r, torque: [0, 5000, 0], frame: world}]\n")
    out = tmp_path / "out"
    result = run(cli, "simulate", str(scenario), "-o", str(out))
    assert result.returncode == 2, result.stderr
    assert "beyond its runaway bound" in result.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is False
    stop = summary["stop"]
    assert stop["reason"] == "runaway"
    assert stop["quantity"].startswith(("q/", "qd/"))
    assert abs(stop["value"]) > stop["limit"] and stop["unit"] in ("rad", "rad/s")
    assert stop["time"] < 0.5 and f"'{stop['quantity']}'" in summary["error"]
    rows = read_rows(out)
    assert len(rows) - 1 == summary["rows"] >= 1
    assert all(math.isfinite(float(x)) for row in rows[1:] for x in row)


def test_max_steps_bounds_the_whole_run(cli, tmp_path):
    out = tmp_path / "out"
    result = run(cli, "simulate", str(ARM), "-o", str(out), "--set", "integrator.max_steps=100")
    assert result.returncode == 3, result.stderr
    assert "integrator.max_steps" in result.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is False and summary["stop"]["reason"] == "max_steps"
    assert summary["steps"] <= 100
    assert len(read_rows(out)) - 1 == summary["rows"] >= 1


def test_max_wall_ends_the_run_cleanly(cli, tmp_path):
    out = tmp_path / "out"
    result = run(cli, "simulate", str(BRAKING), "-o", str(out), "--max-wall", "0.001")
    assert result.returncode == 3, result.stderr
    assert "--max-wall" in result.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is False and summary["stop"]["reason"] == "max_wall"
    assert summary["simulated_time"] < 0.8
    assert len(read_rows(out)) - 1 == summary["rows"]


def test_max_wall_must_be_positive(cli, tmp_path):
    result = run(cli, "simulate", str(ARM), "-o", str(tmp_path / "o"), "--max-wall", "-1")
    assert result.returncode != 0 and "--max-wall" in result.stderr
