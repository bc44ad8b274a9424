"""Scenario features beyond the basics: vehicle root motion with vehicle planes, tracked points,
prescribed loads, stimulation shapes and CSV files, path-point output, allmin.simulate, and the
example scenarios."""
import csv
import json
import math
import pathlib

import numpy as np
import pytest

import allmin
from scenario_helpers import run, simulate_bad

REPO = pathlib.Path(__file__).parents[2]
SCENARIOS = REPO / "scenarios"



def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


@pytest.fixture(scope="module")
def model():
    return allmin.Model.load()


@pytest.fixture(scope="module")
def braking(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("braking")
    result = run(cli, "simulate", str(SCENARIOS / "braking-passive.yaml"), "-o", str(out))
    return result, out


def test_lambda_control_holds_the_braking_occupant_upright(cli, braking, tmp_path):
    out = tmp_path / "lambda"
    result = run(cli, "simulate", str(SCENARIOS / "braking.yaml"), "-o", str(out))
    assert result.returncode == 0, result.stderr
    controlled = json.loads((out / "summary.json").read_text())["points"]["head"]
    passive = json.loads((braking[1] / "summary.json").read_text())["points"]["head"]
    # The spine muscles, driven by their stretch, keep the head within a fraction of the
    # passive excursion (2 cm against 22 cm on 2026-12-13; asserted: under half).
    assert controlled["max_displacement"][0] < 0.5 * passive["max_displacement"][0]
    header, data = read_csv(out / "results.csv")
    assert data[:, header.index("u/LSE")].max() > 0.1  # the extensor was driven


def test_braking_throws_the_passive_head_forward_in_the_vehicle(braking):
    result, out = braking
    assert result.returncode == 0, result.stderr
    assert "point head (vehicle frame)" in result.stdout
    header, data = read_csv(out / "results.csv")
    t, x = data[:, 0], data[:, header.index("point/head.x")]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is True
    head = summary["points"]["head"]
    assert head["frame"] == "vehicle"
    # Before the braking starts (t < 0.1 s) the occupant only settles into the seat; under 1 g
    # the passive trunk and head pitch forward by well over 5 cm relative to the car.
    before = t < 0.1
    assert np.max(np.abs(x[before] - x[0])) < 0.02
    assert head["max_displacement"][0] == pytest.approx(np.max(x - x[0]), abs=1e-12)
    assert head["max_displacement"][0] > 0.05
    lumbar = data[:, header.index("q/lumbar_flex_ext")]
    assert lumbar.max() > 0.1  # the trunk flexes forward
    # The vehicle planes carry the body: seat and floor forces stay on, the back leaves the
    # backrest while the trunk pitches forward.
    assert np.all(data[:, header.index("contact/thigh_r_mid-cushion/fn")] > 0)
    back = data[:, header.index("contact/back_high-backrest/fn")]
    assert back[0] > 0 and np.min(back[(t > 0.2) & (t < 0.5)]) == 0


def test_vehicle_moves_in_the_world_but_not_in_its_frame(cli, tmp_path):
    # A vehicle cruising at 10 m/s carries the occupant along without any relative motion
    # beyond that of the same scenario at rest (Galilean invariance through the vehicle planes
    # and the prescribed root); the integrator tolerance bounds the difference.
    common = ("format: allmin-scenario/1\nduration: 0.1\noutput_rate: 100\n"
              "integrator: {kind: cvode_bdf, rtol: 1.0e-9, atol: 1.0e-10}\n"
              "initial: {posture: {hip_r_flex_ext: -80, knee_r_flex_ext: 90},"
              " settle: false}\n"  # the uncontrolled trunk folds: no rest state
              "contacts:\n"
              "  planes: [{name: floor, point: [0, 0, 0.430], normal: [0, 0, 1], frame: vehicle}]\n"
              "  spheres: [{name: heel_r, body: foot_r, center: [-0.03, 0, -0.04], radius: 0.03}]\n"
              "  pairs: [{sphere: heel_r, plane: floor}]\n"
              "outputs: {points: [{name: heel, body: foot_r, point: [0, 0, -0.07]}]}\n")
    cruise = common + ("root: {mode: prescribed, motion: {times: [0], acceleration: [[0, 0, 0]],"
                       " velocity: [10, 0, 0]}}\n")
    rest = common + "root: {mode: prescribed}\n"
    outs = []
    for name, text in (("cruise", cruise), ("rest", rest)):
        path = tmp_path / f"{name}.yaml"
        path.write_text(text)
        assert run(cli, "simulate", str(path), "-o", str(tmp_path / name)).returncode == 0
        outs.append(read_csv(tmp_path / name / "results.csv"))
    (h1, d1), (h2, d2) = outs
    assert h1 == h2
    q = [i for i, n in enumerate(h1) if n.startswith("q/")]
    assert np.max(np.abs(d1[:, q] - d2[:, q])) < 1e-6
    # The heel moved in both runs (it is pressed 2 mm into the floor and springs back) ...
    assert np.ptp(d2[:, h2.index("point/heel.z")]) > 1e-4
    # ... and its vehicle-frame position is the same although the car went 1 m.
    p = [h1.index(f"point/heel.{c}") for c in "xyz"]
    assert np.max(np.abs(d1[:, p] - d2[:, p])) < 1e-6


def test_prescribed_load_pushes_the_arm(cli, tmp_path):
    base = ("format: allmin-scenario/1\nduration: 0.2\noutput_rate: 50\n"
            "stimulation: {default: 0.01}\n")
    push = base + ("loads:\n  - {name: push, body: hand_r, point: [0, 0, -0.05], frame: world,\n"
                   "     force: {times: [0, 0.05], values: [[0, 0, 0], [30, 0, 0]]}}\n")
    for name, text in (("free", base), ("push", push)):
        (tmp_path / f"{name}.yaml").write_text(text)
        result = run(cli, "simulate", str(tmp_path / f"{name}.yaml"), "-o", str(tmp_path / name))
        assert result.returncode == 0, result.stderr
    h, free = read_csv(tmp_path / "free" / "results.csv")
    _, pushed = read_csv(tmp_path / "push" / "results.csv")
    s = h.index("q/shoulder_r_flex_ext")
    # A forward (+x) push at the hand swings the arm forward: shoulder flexion is negative.
    assert pushed[-1, s] - free[-1, s] < -0.05


def test_pulse_ramp_and_csv_stimulation(cli, tmp_path):
    # gamma follows eq. 3, gamma' = M_H (u - gamma), exactly for the piecewise-linear u that
    # each shape defines; compare with a fine Euler-free closed form per linear piece.
    (tmp_path / "u.csv").write_text("# stimulation of FF_r\ntime,FF_r\n0,0\n0.1,0.5\n0.2,0.5\n")
    scenario = tmp_path / "shapes.yaml"
    scenario.write_text(
        "format: allmin-scenario/1\nduration: 0.3\noutput_rate: 100\n"
        "integrator: {kind: cvode_bdf, rtol: 1.0e-9, atol: 1.0e-10}\n"
        "initial: {gamma: 0.0}\n"
        "stimulation:\n  file: u.csv\n"
        "  EF_r: {pulse: {start: 0.05, duration: 0.1, value: 0.8, rise: 0.01}}\n"
        "  EE_r: {ramp: {start: 0.1, end: 0.2, from: 0, to: 0.6}}\n")
    r = allmin.simulate(str(scenario))
    assert r["summary"]["complete"]
    M = 11.3  # M_H, models/allmin.yaml

    def gamma_exact(knots, t):
        # Exact solution of gamma' = M (u - gamma) for piecewise-linear u, piece by piece.
        g, t0 = 0.0, 0.0
        ts = [k[0] for k in knots]
        def u(x):
            return float(np.interp(x, ts, [k[1] for k in knots]))
        edges = sorted({0.0, t, *[k for k in ts if 0 < k < t]})
        for a, b in zip(edges[:-1], edges[1:]):
            ua, ub = u(a), u(b)
            s = (ub - ua) / (b - a)
            h = b - a
            # u = ua + s (x - a): particular solution ua + s (x - a) - s / M.
            g = ua + s * h - s / M + (g - ua + s / M) * math.exp(-M * h)
        return g

    shapes = {"FF_r": [(0, 0), (0.1, 0.5), (0.2, 0.5)],
              "EF_r": [(0.05, 0), (0.06, 0.8), (0.15, 0.8), (0.16, 0)],
              "EE_r": [(0.1, 0), (0.2, 0.6)]}
    for muscle, knots in shapes.items():
        for t, g in zip(r["time"], r[f"gamma/{muscle}"]):
            # rtol 1e-9 on a linear contractive ODE: the global error stays ~1e-9.
            assert g == pytest.approx(gamma_exact(knots, t), abs=1e-7), (muscle, t)
    assert np.all(r["gamma/FE_r"] == 0)  # not stimulated


@pytest.mark.parametrize("csv_text, line, message", [
    ("time,FF_x\n0,0\n", 1, "no muscle named 'FF_x'"),
    ("t,FF_r\n0,0\n", 1, "the first column must be 'time'"),
    ("time,FF_r\n0,0\n0.1,abc\n", 3, "FF_r: 'abc' is not a number"),
    ("time,FF_r\n0,0\n0.1\n", 3, "the row has 1 field, the header has 2"),
    ("time,FF_r\n0,0\n0,0.5\n", 3, "times must increase"),
    ("time,FF_r\n0,1.5\n", 2, "must be in [0, 1]"),
    ("time,FF_r\n", 1, "no data rows"),
])
def test_bad_stimulation_csv(cli, tmp_path, csv_text, line, message):
    (tmp_path / "u.csv").write_text(csv_text)
    scenario = tmp_path / "s.yaml"
    scenario.write_text("format: allmin-scenario/1\nduration: 0.1\nstimulation: {file: u.csv}\n")
    result = run(cli, "simulate", str(scenario), "-o", str(tmp_path / "out"))
    assert result.returncode == 1
    assert result.stderr.startswith(f"{tmp_path / 'u.csv'}:{line}:"), result.stderr
    assert message in result.stderr, result.stderr


BASE = "format: allmin-scenario/1\nduration: 0.1\n"


@pytest.mark.parametrize("text, line, message", [
    (BASE + "root: {mode: floating}\n", 3, "mode"),
    (BASE + "root: {motion: {times: [0], acceleration: [[0, 0, 0]]}}\n", 3,
     "a root motion needs mode: prescribed"),
    (BASE + "root: {mode: prescribed, motion: {times: [0, 1], acceleration: [[0, 0, 0]]}}\n", 3,
     "needs 2 entries"),
    (BASE + "root: {mode: prescribed, motion: {times: [1, 0], acceleration: [[0, 0, 0], [1, 0, 0]]}}\n",
     3, "times must increase"),
    (BASE + "contacts:\n  planes: [{name: f, point: [0, 0, 0], normal: [0, 0, 1], frame: vehicle}]\n",
     4, "needs a prescribed root"),
    (BASE + "contacts:\n  spheres: [{name: s, body: foot_r, center: [0, 0, 0], radii: [0.1, -1, 0.1]}]\n",
     4, "must all be positive"),
    (BASE + "contacts:\n  spheres: [{name: s, body: foot_r, center: [0, 0, 0], radius: 0.1, rpy: [0, 0, 1]}]\n",
     4, "only for an ellipsoid"),
    (BASE + "stimulation: {EF_r: {pulse: {start: 0, duration: 0.01, value: 1, rise: 0.02}}}\n", 3,
     "shorter than the pulse"),
    (BASE + "stimulation: {EF_r: {ramp: {start: 0.2, end: 0.1, from: 0, to: 1}}}\n", 3,
     "must be after start"),
    (BASE + "stimulation: {file: nothere.csv}\n", 3, "cannot read"),
    (BASE + "loads: [{name: p, body: nose, force: [1, 0, 0]}]\n", 3, "no body named 'nose'"),
    (BASE + "loads: [{name: p, body: head}]\n", 3, "needs a force or a torque"),
    (BASE + "loads: [{name: p, body: head, force: {times: [0, 1], values: [[1, 0, 0]]}}]\n", 3,
     "needs 2 entries"),
    (BASE + "outputs: {points: [{name: h, body: head, pont: [0, 0, 0]}]}\n", 3,
     "did you mean 'point'"),
    (BASE + "integrator: {max_steps: 2.5}\n", 3, "whole number"),
    (BASE + "integrator: {kind: arkode_erk, max_order: 2}\n", 3, "only for kind cvode_bdf"),
    (BASE + "integrator: {max_order: 6}\n", 3, "in [1, 5]"),
    (BASE + "integrator: {kind: fixed_step, jacobian_interval: 50}\n", 3,
     "only for kind cvode_bdf"),
    (BASE + "integrator: {jacobian_interval: 0}\n", 3, "whole number in [1, 1e+06]"),
])
def test_bad_scenario_sections(cli, tmp_path, text, line, message):
    scenario = tmp_path / "bad.yaml"
    error = simulate_bad(cli, scenario, text, tmp_path / "out")
    assert error.startswith(f"{scenario}:{line}:"), error
    assert message in error, error


def test_paths_output_and_python_simulate_agree(cli, tmp_path, model):
    scenario = tmp_path / "paths.yaml"
    scenario.write_text("format: allmin-scenario/1\nduration: 0.05\noutput_rate: 100\n"
                        "stimulation: {EF_r: 1}\noutputs: {paths: true}\n")
    out = tmp_path / "out"
    r = allmin.simulate(str(scenario), out_dir=str(out))
    header, paths = read_csv(out / "paths.csv")
    assert len(paths) == 6 and header[0] == "time"
    assert header[1:5] == ["path/EF_r/0.x", "path/EF_r/0.y", "path/EF_r/0.z", "path/EF_r/0.on"]
    # At t = 0 the points on each path are those of the neutral posture, as Model.path_points
    # gives them (origin to insertion, the deflecting ellipses' rim points).
    expected = model.path_points(model.neutral_q())
    for m, name in enumerate(model.muscle_names):
        k = sum(1 for c in header if c.startswith(f"path/{name}/") and c.endswith(".x"))
        on = [paths[0, header.index(f"path/{name}/{j}.on")] == 1 for j in range(k)]
        xyz = np.array([[paths[0, header.index(f"path/{name}/{j}.{c}")] for c in "xyz"]
                        for j in range(k) if on[j]])
        assert on[0] and on[-1], name  # origin and insertion
        assert xyz.shape == expected[m].shape and np.allclose(xyz, expected[m], atol=1e-9), name
    assert np.allclose(r["paths"]["path/EF_r/0.x"], paths[:, 1])
    res_header, results = read_csv(out / "results.csv")
    for i, name in enumerate(res_header):
        assert np.allclose(r[name], results[:, i], rtol=1e-11, atol=1e-300), name
    assert r["summary"]["rows"] == 6 and r["summary"]["complete"]


def test_relaxed_sitting_settles(cli, tmp_path):
    out = tmp_path / "rs"
    result = run(cli, "simulate", str(SCENARIOS / "relaxed-sitting.yaml"), "-o", str(out))
    assert result.returncode == 0, result.stderr
    header, data = read_csv(out / "results.csv")
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"]
    # Unstimulated, held by the seat: the head moves by centimetres, not decimetres (5.2 cm on
    # 2026-12-19 with the calibrated muscles), and the thighs and feet stay loaded.
    assert summary["points"]["head"]["max_distance"] < 0.10
    for pair in ("thigh_r_mid-cushion", "heel_r-floor", "heel_l-floor"):
        assert np.all(data[:, header.index(f"contact/{pair}/fn")] > 0), pair
    assert (out / "paths.csv").exists()


def test_standing_is_held_by_its_controllers(cli, tmp_path):
    out = tmp_path / "stand"
    result = run(cli, "simulate", str(SCENARIOS / "standing.yaml"), "-o", str(out))
    assert result.returncode == 0, result.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] and summary["simulated_time"] == pytest.approx(3.0)
    # Held above the fixed pelvis: over 3 s the head moves by less than 15 cm (10.0 cm on
    # 2026-12-19: the trunk settles leaning back), and after the first 0.5 s the balls of both
    # feet carry the legs (about 76 N each sphere).
    assert summary["points"]["head"]["max_distance"] < 0.15
    header, data = read_csv(out / "results.csv")
    settled = data[:, 0] >= 0.5
    for c in header:
        if c.endswith("-floor/fn") and "ball" in c:
            assert np.all(data[settled, header.index(c)] > 10), c
    # The same body without its controllers (and at low activity) falls within 1.5 s.
    text = (SCENARIOS / "standing.yaml").read_text()
    passive = text[:text.index("controllers:")] + text[text.index("contacts:"):]
    passive = passive.replace("duration: 3.0", "duration: 1.5").replace(
        "gamma: 0.1", "gamma: 0.01").replace("{default: 0.1}", "{default: 0.01}")
    (tmp_path / "passive.yaml").write_text(passive)
    result = run(cli, "simulate", str(tmp_path / "passive.yaml"), "-o", str(tmp_path / "p"))
    assert result.returncode == 0, result.stderr
    fallen = json.loads((tmp_path / "p" / "summary.json").read_text())["points"]["head"]
    assert fallen["min_displacement"][2] < -0.3


def test_max_steps_stops_a_crawling_run_as_incomplete(cli, tmp_path):
    # Ten internal steps are too few for the stiff tendons: the run (max_steps bounds the
    # whole run, exit status 3) stops in the first interval, the run is kept and marked.
    scenario = tmp_path / "crawl.yaml"
    scenario.write_text("format: allmin-scenario/1\nduration: 0.1\n"
                        "integrator: {kind: cvode_bdf, max_steps: 10, max_order: 2}\n"
                        "stimulation: {EF_r: 1}\n")
    result = run(cli, "simulate", str(scenario), "-o", str(tmp_path / "out"))
    assert result.returncode == 3, result.stderr
    assert "integrator.max_steps" in result.stderr, result.stderr
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["complete"] is False and summary["rows"] >= 1


@pytest.mark.parametrize("duration, rate, times", [
    (0.004, 100, [0, 0.004]),             # shorter than one output interval
    (0.025, 100, [0, 0.01, 0.02, 0.025]),  # not a multiple of it
    (0.03, 100, [0, 0.01, 0.02, 0.03]),    # a multiple (no extra row from round-off)
])
def test_output_times_end_at_the_duration(tmp_path, duration, rate, times):
    scenario = tmp_path / "short.yaml"
    scenario.write_text(f"format: allmin-scenario/1\nduration: {duration}\noutput_rate: {rate}\n")
    r = allmin.simulate(str(scenario))
    assert r["summary"]["complete"]
    assert r["time"] == pytest.approx(times, abs=1e-12)
    assert r["summary"]["simulated_time"] == pytest.approx(duration, abs=1e-12)
