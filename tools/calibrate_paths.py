#!/usr/bin/env python3
"""Calibrates the muscle paths of the bundled allmin model to published human data.

The seed's MTUs are lumped muscles (F_max 1.4-15 kN, short fibres); with the moment arms of
single anatomical muscles (tools/anatomical_paths.yaml, docs/model.md §4.1) the model is two to
nine times too strong and its fibres are overstretched in ordinary postures. This tool keeps
the shape of each anatomical design and fits two numbers per MTU:

  s  scales the two via points toward the joint centre. The segment between them is the only
     one that changes length with the joint angle (one joint per muscle), so the moment arm
     becomes s times the design's at every angle and L(q) = c + s X(q), X the design's
     via-to-via length.
  c  the length of the two fixed segments (origin -> via 1 and via 2 -> insertion), set by
     scaling both segments by k = c / c_design along their own directions.

For each agonist the published strength sets s, given c: s = tau / (|dL/dq| F_MTU) at the
published peak angle with the MTU at a = 1 in static equilibrium. c is the MTU length at which
the fibre is optimal there (l_CE = l_CEopt at a = 1) unless that overstretches the relaxed
muscle: then c is the longest length for which, at activity 0.01, F_PEE <= 0.08 F_max and the
muscle's passive moment <= 8 N m in relaxed sitting (hips and knees 90 deg) and standing,
F_PEE <= 0.25 F_max over the middle 80 % of the DoF's range. These margins lie inside the bands
of `allmin validate` (0.1 F_max, 15 N m for the sum, 0.3 F_max). The net strength also contains
the antagonists' passive force, so the agonist targets are corrected and the fit repeated until
every net strength is within 0.5 % of the published mean.

Strength targets, angles and the checks come from the C++ validation itself (allmin.validate),
so the tool and `allmin validate` cannot disagree about what is measured.

    PYTHONPATH=build/python /usr/bin/python3 tools/calibrate_paths.py            # report only
    PYTHONPATH=build/python /usr/bin/python3 tools/calibrate_paths.py --write    # and rewrite the model
    ... --table    # the calibration table of docs/model.md §4.4 as Markdown
"""
import argparse
import math
import os
import re
import sys
import tempfile
from pathlib import Path

import numpy as np
import yaml

import allmin

sys.path.insert(0, str(Path(__file__).resolve().parent))
import check_paths  # noqa: E402  the body envelopes of its check (e)

ROOT = Path(__file__).resolve().parents[1]
ENVELOPE = None  # check_paths.Model of the model file, set by run()

RELAXED = 0.01
POSTURE_FORCE = 0.08  # F_PEE / F_max in sitting and standing (validate: 0.1)
POSTURE_MOMENT = 8.0  # N m of one muscle in sitting and standing (validate: 15 for the DoF)
RANGE_FORCE = 0.25  # F_PEE / F_max over the middle 80 % of the range (validate: 0.3)
MID_RANGE = 0.8
RANGE_SAMPLES = 41
STRENGTH_TOLERANCE = 0.005
MIN_LAMBDA = 0.5  # shortest fibre at the peak angle the fit accepts (x l_CEopt)
K_BOUNDS = (0.25, 4.0)  # the fixed segments stay between a quarter and four times the design's
MAX_MOMENT_ARM = 0.10  # m: no moment arm above 10 cm anywhere in the range
ENVELOPE_MAX = 1.25  # points within 1.25 x their body's equivalent cylinder (check_paths (e))
SHAPE_REGION = 0.3  # the strength curve is fitted where the published mean is >= 30 % of its peak
SHAPE_MIN_ARM_RATIO = 0.15  # an agonist keeps >= 15 % of its largest moment arm over the range
NEUTRAL_ARM_FACTOR = 2.0  # fitted shapes keep the neutral moment arm within 2x of the design's
ROUND = 5  # decimals of m: 0.01 mm, 0.3 % of the smallest calibrated lever (neck, 3 mm)
SITTING = {"hip_r_flex_ext": -90.0, "hip_l_flex_ext": -90.0, "knee_r_flex_ext": 90.0,
           "knee_l_flex_ext": 90.0}


def load_with_paths(model_text, paths):
    """The model with `paths` (name -> dict of origin/via1/via2/insertion) substituted."""
    text = substitute_paths(model_text, paths, notes=None)
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        f.write(text)
        name = f.name
    try:
        return allmin.Model.load(name)
    finally:
        os.unlink(name)


def fmt(p):
    return "[" + ", ".join(f"{v:.{ROUND}f}" for v in p) + "]"


POINT_LINE = re.compile(r"^(\s*)(origin|insertion): \{body: (\w+), point: \[[^\]]*\]\}(.*)$")
ELLIPSE_LINE = re.compile(r"^(\s*)- \{body: (\w+), ellipse: \{center: \[[^\]]*\](.*)$")


def substitute_paths(model_text, paths, notes):
    """Rewrites the point coordinates (and, with notes, the comments) of every muscle in paths."""
    out, muscle, via = [], None, 0
    in_muscles = False
    for line in model_text.splitlines():
        if line.startswith("muscles:"):
            in_muscles = True
        m = re.match(r"  - name: (\w+)$", line) if in_muscles else None
        if m:
            muscle, via = m.group(1), 0
        path = paths.get(muscle) if muscle else None
        if path is not None:
            pm, em = POINT_LINE.match(line), ELLIPSE_LINE.match(line)
            if pm:
                key = pm.group(2)
                point = path[key]
                comment = f"  # {notes[muscle][key]}" if notes else pm.group(4)
                line = (f"{pm.group(1)}{key}: {{body: {pm.group(3)}, point: {fmt(point)}}}"
                        + (comment if notes else pm.group(4)))
            elif em:
                via += 1
                key = f"via{via}"
                rest = em.group(3)
                rest = rest[:rest.index("}}") + 2] if "}}" in rest else rest
                comment = f"  # {notes[muscle][key]}" if notes else em.group(3)[len(rest):]
                line = f"{em.group(1)}- {{body: {em.group(2)}, ellipse: {{center: {fmt(path[key])}{rest}{comment}"
            elif notes and line.startswith("    # path"):
                line = f"    # path {notes[muscle]['path']}"
            elif notes and line.startswith("    source:"):
                line = f'    source: "{notes[muscle]["source"]}"'
        out.append(line)
    return "\n".join(out) + "\n"


def rotation(axis, angle):
    """Rodrigues: rotation by angle (rad) about the unit vector axis."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


class Muscle:
    """One MTU: its design path, the joint it crosses and the published exertion it serves.

    The via-to-via segment is computed here from its two points (parent point P, child point C,
    both relative to the joint centre J): X(q) = |P - R(axis, q) C|, with the other DoFs at zero.
    The constructor checks this against the model's own MTU length for the design.
    """

    def __init__(self, model, design, name, check):
        self.name = name
        self.index = model.muscle_names.index(name)
        self.design = {k: np.array(design[k]["point"], float) for k in
                       ("origin", "via1", "via2", "insertion")}
        self.bodies = {k: design[k]["body"] for k in ("origin", "via1", "via2", "insertion")}
        self.check = check
        self.dof = model.dof_names.index(check["dof"])
        params = model.muscle_parameters(name)
        self.F_max, self.l_opt = params["F_max"], params["l_CEopt"]
        # The joint centre in the parent body's frame: the child's frame origin (docs/model.md §1).
        positions, rotations = model.body_poses(model.neutral_q())
        parent = model.body_names.index(design["via1"]["body"])
        child = model.body_names.index(design["via2"]["body"])
        self.centre = rotations[parent].T @ (positions[child] - positions[parent])
        self.axis = np.array(model.dof_axis[self.dof], float)
        joint_dofs = [d for d, j in enumerate(model.dof_joint) if j == model.dof_joint[self.dof]]
        # The first DoF of a universal joint turns the second's axis with it: a shape rotation
        # of the child point would then depend on the other DoF, one of the parent point does not.
        self.rotate_parent = len(joint_dofs) == 2 and joint_dofs[0] == self.dof
        d = self.design
        self.fixed_design = (np.linalg.norm(d["origin"] - d["via1"])
                             + np.linalg.norm(d["insertion"] - d["via2"]))
        P, C = self.shape(1.0, 0.0)
        for deg in (-40.0, 0.0, 25.0):
            q = model.neutral_q()
            q[self.dof] = math.radians(deg)
            model_x = model.muscle_lengths(q)[self.index] - self.fixed_design
            if abs(model_x - self.crossing(P, C, deg)[0]) > 1e-9:
                raise ValueError(f"{name}: the via-to-via geometry does not reproduce the model's "
                                 f"length at {deg} deg (is the path a one-joint path?)")

    def shape(self, rho, phi_deg):
        """(P, C) relative to J: the child point's distance from the axis times rho, and the
        segment turned by phi about the axis (the strength curve shifts by phi)."""
        P = self.design["via1"] - self.centre
        C = self.design["via2"].copy()
        axial = np.dot(C, self.axis) * self.axis
        C = axial + rho * (C - axial)
        if self.rotate_parent:
            P = rotation(self.axis, -math.radians(phi_deg)) @ P
        else:
            C = rotation(self.axis, math.radians(phi_deg)) @ C
        return P, C

    def crossing(self, P, C, deg):
        """(X, dX/dq) at the DoF angle deg."""
        def length(q):
            return np.linalg.norm(P - rotation(self.axis, q) @ C)
        q, h = math.radians(deg), 1e-6
        return length(q), (length(q + h) - length(q - h)) / (2 * h)


class ActiveTable:
    """l_CE and F_MTU at a = 1 against the MTU length, tabulated once per muscle."""

    def __init__(self, model, muscle):
        self.lengths = np.linspace(0.5 * muscle.l_opt, 3 * muscle.l_opt + 1.0, 4000)
        l_ce, force, _ = equilibrium(model, muscle.name, self.lengths, 1.0)
        self.l_ce, self.force = l_ce, force

    def length_for(self, l_ce):
        return float(np.interp(l_ce, self.l_ce, self.lengths))

    def force_at(self, length):
        return np.interp(length, self.lengths, self.force)


def equilibrium(model, name, length, a):
    r = allmin.mtu_equilibrium(model, name, np.atleast_1d(length), a)
    return r["l_CE"], r["F_MTU"], r["F_PEE"]


def calibrate(model, muscle, table, target, posture_samples, range_samples, peak, geometry_ok):
    """(s, c, lambda, limit) for one muscle: see the module docstring. geometry_ok(s, c) says
    whether the scaled path is acceptable (its points inside their bodies, ...)."""
    x_peak, arm_peak = peak
    name = muscle.name

    def design(lam):
        ell = table.length_for(lam * muscle.l_opt)
        force = float(table.force_at(ell))
        s = target / (abs(arm_peak) * force)
        c = ell - s * x_peak
        if not geometry_ok(s, c):
            return s, c, (math.inf, "geometry")
        worst = None
        for kind, samples in (("posture", posture_samples), ("range", range_samples)):
            xs = np.array([x for x, _ in samples])
            arms = np.array([a for _, a in samples])
            _, f, pee = equilibrium(model, name, c + s * xs, RELAXED)
            if kind == "posture":
                ratio = max(np.max(pee / muscle.F_max) / POSTURE_FORCE,
                            np.max(f * s * np.abs(arms)) / POSTURE_MOMENT)
            else:
                ratio = np.max(pee / muscle.F_max) / RANGE_FORCE
            if worst is None or ratio > worst[0]:
                worst = (ratio, kind)
        return s, c, worst

    # The longest fibre (largest lambda) that meets the bounds: the first feasible lambda on a
    # grid from 1 down, refined by bisection toward the infeasible neighbour above it.
    grid = np.linspace(1.0, MIN_LAMBDA, 26)
    feasible = [design(lam)[2][0] <= 1.0 for lam in grid]
    if not any(feasible):
        raise ValueError(f"{name}: the passive and geometric bounds cannot be met with "
                         f"l_CE >= {MIN_LAMBDA} l_CEopt at the peak angle")
    i = feasible.index(True)
    if i == 0:
        s, c, _ = design(1.0)
        return s, c, 1.0, "optimal at the peak"
    lo, hi = grid[i], grid[i - 1]
    limit = design(hi)[2][1]
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        if design(mid)[2][0] <= 1.0:
            lo = mid
        else:
            hi = mid
    s, c, _ = design(lo)
    return s, c, lo, f"{limit} bound"


def calibrated_points(muscle, P, C, s, c):
    d, j = muscle.design, muscle.centre
    via1 = j + s * P
    via2 = s * C  # the child frame's origin is the joint centre
    k = c / muscle.fixed_design
    return {"origin": via1 + k * (d["origin"] - d["via1"]), "via1": via1, "via2": via2,
            "insertion": via2 + k * (d["insertion"] - d["via2"])}, k


def full_range(model, dof):
    lo, hi = (math.degrees(v) for v in (model.dof_range_lower[dof], model.dof_range_upper[dof]))
    return np.linspace(lo, hi, RANGE_SAMPLES)


def mid_range(model, dof):
    lo, hi = (math.degrees(v) for v in (model.dof_range_lower[dof], model.dof_range_upper[dof]))
    margin = 0.5 * (1 - MID_RANGE) * (hi - lo)
    return np.linspace(lo + margin, hi - margin, RANGE_SAMPLES)


def geometry_samples(model, m, P, C, curve_degs):
    posture = [m.crossing(P, C, SITTING.get(m.check["dof"], 0.0)), m.crossing(P, C, 0.0)]
    rng = [m.crossing(P, C, deg) for deg in mid_range(model, m.dof)]
    full = [m.crossing(P, C, deg) for deg in full_range(model, m.dof)]
    curve = [m.crossing(P, C, deg) for deg in curve_degs]
    return posture, rng, m.crossing(P, C, m.check["angle_deg"]), full, curve


def geometry_check(m, P, C, full):
    """geometry_ok for calibrate: the fixed segments keep a sensible length (K_BOUNDS), no moment
    arm exceeds MAX_MOMENT_ARM, and all four points lie inside their bodies' envelopes
    (tools/check_paths.py (e): the equivalent cylinder, 3 cm beyond the joint ends)."""
    max_arm = max(abs(a) for _, a in full)

    def ok(s, c):
        points, k = calibrated_points(m, P, C, s, c)
        if not (K_BOUNDS[0] <= k <= K_BOUNDS[1]) or s * max_arm > MAX_MOMENT_ARM:
            return False
        return all(ENVELOPE.body_cylinder_excess(m.bodies[key], points[key]) <= ENVELOPE_MAX
                   for key in points)
    return ok


def shape_error(model, m, table, target, P, C, curve_degs, curve_ref):
    """RMS of log(model / published) over the published curve, or None when the shape breaks
    the sign rule (the agonist's moment arm keeps its sign and >= 15 % of its largest value over
    the whole range) or the passive bounds."""
    posture, rng, peak, full, curve = geometry_samples(model, m, P, C, curve_degs)
    drive = np.array([-m.check["direction"] * a for _, a in full])
    if np.min(drive) <= SHAPE_MIN_ARM_RATIO * np.max(drive):
        return None
    try:
        s, c, lam, _ = calibrate(model, m, table, target, posture, rng, peak,
                                 geometry_check(m, P, C, full))
    except ValueError:
        return None
    # The neutral moment arm stays within a factor NEUTRAL_ARM_FACTOR of the anatomical
    # design's: joint stiffness in upright postures goes with its square.
    neutral = abs(s * m.crossing(P, C, 0.0)[1])
    design_neutral = abs(m.crossing(*m.shape(1.0, 0.0), 0.0)[1])
    if not design_neutral / NEUTRAL_ARM_FACTOR <= neutral <= design_neutral * NEUTRAL_ARM_FACTOR:
        return None
    xs = np.array([x for x, _ in curve])
    arms = np.abs([a for _, a in curve])
    torque = s * arms * table.force_at(c + s * xs)
    return float(np.sqrt(np.mean(np.log(torque / curve_ref) ** 2)))


def fit_shape(model, m, table, target, curve, anatomical_sign):
    """(rho, phi, error, design error) minimising shape_error on a grid, then on a finer one
    around the best point. curve: validate's strength curve (x = anatomical_sign * q, deg)."""
    lo, hi = (math.degrees(v) for v in (model.dof_range_lower[m.dof], model.dof_range_upper[m.dof]))
    peak = max(r for r in curve["reference"] if r is not None)
    degs, refs = [], []
    for x, ref in zip(curve["x"], curve["reference"]):
        deg = x / anatomical_sign
        if ref is not None and ref >= SHAPE_REGION * peak and lo <= deg <= hi:
            degs.append(deg)
            refs.append(ref)
    refs = np.array(refs)

    def error(rho, phi):
        return shape_error(model, m, table, target, *m.shape(rho, phi), degs, refs)

    design_error = error(1.0, 0.0)
    best = (math.inf if design_error is None else design_error, 1.0, 0.0)
    coarse = [(rho, phi) for rho in np.geomspace(1 / 6, 6, 13) for phi in np.arange(-90, 91, 10.0)]
    for rho, phi in coarse:
        e = error(rho, phi)
        if e is not None and e < best[0]:
            best = (e, float(rho), float(phi))
    fine = [(best[1] * f, best[2] + d) for f in np.geomspace(0.8, 1.25, 5)
            for d in np.arange(-8, 9, 2.0)]
    for rho, phi in fine:
        e = error(rho, phi)
        if e is not None and e < best[0]:
            best = (e, float(rho), float(phi))
    return best[1], best[2], best[0], design_error


def run(model_path, design_path, verbose=True, fit_shapes=True):
    model_text = Path(model_path).read_text()
    design = yaml.safe_load(Path(design_path).read_text())["muscles"]
    design_paths = {n: {k: v["point"] for k, v in p.items() if k != "note"}
                    for n, p in design.items()}
    base = load_with_paths(model_text, design_paths)
    global ENVELOPE
    ENVELOPE = check_paths.Model(yaml.safe_load(model_text))
    report = allmin.validate(base, curves=True)
    strength = [c for c in report["checks"] if c["group"] == "strength" and c["status"] != "skipped"]
    # The published strength curves (Anderson et al. 2007) as validate draws them.
    curves = {(c["dof"], c["label"]): c for c in report["curves"]
              if c["kind"] == "strength" and c["reference"] is not None}

    muscles = []
    for check in strength:
        dof = base.dof_names.index(check["dof"])
        arms = base.moment_arms(base.neutral_q())[:, dof]
        for i, name in enumerate(base.muscle_names):
            if base.muscle_type[i] == check["muscle_type"] and arms[i] != 0:
                muscles.append(Muscle(base, design[name], name, check))

    targets = {m.name: m.check["reference"] for m in muscles}
    tables = {m.name: ActiveTable(base, m) for m in muscles}
    shapes = {}
    for m in muscles:
        curve = curves.get((m.check["dof"], m.check["name"].split("/")[-1]))
        if curve is None or not fit_shapes:
            shapes[m.name] = (1.0, 0.0, None, None)
            continue
        # validate's x is the anatomical angle sign * q, sampled from the range's lower end.
        lo, hi = (math.degrees(v) for v in (base.dof_range_lower[m.dof], base.dof_range_upper[m.dof]))
        sign = round(curve["x"][0] / lo) if lo != 0 else round(curve["x"][-1] / hi)
        shapes[m.name] = fit_shape(base, m, tables[m.name], targets[m.name], curve, sign)
        if verbose:
            rho, phi, err, err0 = shapes[m.name]
            print(f"{m.name}: shape rho = {rho:.3f}, phi = {phi:+.1f} deg: RMS log error over the "
                  f"published curve {err:.3f} (design {err0 if err0 is None else round(err0, 3)})",
                  file=sys.stderr)

    paths, rows = dict(design_paths), {}
    previous_targets = dict(targets)
    for iteration in range(8):
        for m in muscles:
            rho, phi = shapes[m.name][:2]
            P, C = m.shape(rho, phi)
            posture, rng, peak, full, _ = geometry_samples(base, m, P, C, [])
            try:
                s, c, lam, limit = calibrate(base, m, tables[m.name], targets[m.name], posture,
                                             rng, peak, geometry_check(m, P, C, full))
            except ValueError:
                if m.name not in rows:
                    raise
                # The antagonists' share raised the target past what the bounds allow: keep the
                # previous solution (its net strength error is reported below).
                targets[m.name] = previous_targets[m.name]
                continue
            points, k = calibrated_points(m, P, C, s, c)
            paths[m.name] = {key: [round(v, ROUND) for v in p] for key, p in points.items()}
            rows[m.name] = dict(s=s, k=k, lam=lam, limit=limit, arm_peak=abs(peak[1]) * s,
                                rho=rho, phi=phi, shape_error=shapes[m.name][2],
                                design_error=shapes[m.name][3])
        candidate = load_with_paths(model_text, paths)
        checks = {c["name"]: c for c in allmin.validate(candidate)["checks"]}
        worst = 0.0
        previous_targets = dict(targets)
        for m in muscles:
            c = checks[m.check["name"]]
            worst = max(worst, abs(c["value"] / c["reference"] - 1))
            targets[m.name] += c["reference"] - c["value"]  # the antagonists' share
        if verbose:
            print(f"iteration {iteration + 1}: largest strength error {100 * worst:.2f} %",
                  file=sys.stderr)
        if worst < STRENGTH_TOLERANCE:
            break
    return model_text, design, paths, rows, muscles, candidate


def notes_for(design, rows, muscles):
    notes = {}
    for m in muscles:
        r, c, d = rows[m.name], m.check, design[m.name]
        src = c["source"].split(";")[0]
        short = src[:src.index(")") + 1] if ")" in src else src
        angle = f"{c['angle_deg']:.1f} deg"
        notes[m.name] = {
            "path": (f"(calibrated by tools/calibrate_paths.py, docs/model.md §4.4): the design "
                     f"'{d['note']}' with its via points scaled by s = {r['s']:.4f} toward the "
                     f"joint centre and its fixed segments by k = {r['k']:.4f}; {c['name'].split('/')[-1]} "
                     f"{c['reference']:.1f} N m at {c['dof']} = {angle} ({short}); l_CE/l_CEopt "
                     f"= {r['lam']:.3f} there at a = 1 ({r['limit']})"),
            "source": ("seed Table 4 (parameters); path: anatomical design calibrated to "
                       f"{short}, see docs/model.md §4.4"),
        }
        for key in ("origin", "via1", "via2", "insertion"):
            what = "scaled toward the joint centre" if key.startswith("via") else "moved along its segment"
            notes[m.name][key] = f"calibrated ({what}); design: {d[key]['note']}"
    return notes


def table(rows, muscles, candidate):
    checks = {c["name"]: c for c in allmin.validate(candidate)["checks"]}
    lines = ["| muscle | exertion | published [N m] | model [N m] | ratio | angle [deg] | s | k "
             "| shape rho, phi | moment arm at the angle [cm] | l_CE/l_CEopt at a = 1 "
             "| length set by | RMS log error over the published curve (design) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]

    def err(v):
        return "-" if v is None or not math.isfinite(v) else f"{v:.3f}"
    for m in muscles:
        r, c = rows[m.name], checks[m.check["name"]]
        shape = "-" if (r["rho"], r["phi"]) == (1.0, 0.0) else f"{r['rho']:.3f}, {r['phi']:+.0f} deg"
        curve = ("-" if r["shape_error"] is None and r["design_error"] is None
                 else f"{err(r['shape_error'])} ({err(r['design_error'])})")
        lines.append(
            f"| {m.name} | {c['name'].split('/')[-1]} | {c['reference']:.1f} | {c['value']:.1f} | "
            f"{c['value'] / c['reference']:.3f} | {c['angle_deg']:.1f} | {r['s']:.4f} | "
            f"{r['k']:.4f} | {shape} | {100 * r['arm_peak']:.2f} | {r['lam']:.3f} | "
            f"{r['limit']} | {curve} |")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", default=str(ROOT / "models" / "allmin.yaml"))
    ap.add_argument("--design", default=str(ROOT / "tools" / "anatomical_paths.yaml"))
    ap.add_argument("--write", action="store_true", help="rewrite the model file's paths")
    ap.add_argument("--table", action="store_true", help="print the calibration table (Markdown)")
    ap.add_argument("--no-shape", action="store_true",
                    help="scale every design without fitting the shape of its strength curve")
    args = ap.parse_args(argv)
    try:
        model_text, design, paths, rows, muscles, candidate = run(args.model, args.design,
                                                                fit_shapes=not args.no_shape)
    except (OSError, yaml.YAMLError, KeyError, ValueError) as e:
        print(f"calibrate_paths: error: {e}", file=sys.stderr)
        return 1
    if args.table:
        print(table(rows, muscles, candidate))
    else:
        for m in muscles:
            r = rows[m.name]
            print(f"{m.name:7s} s = {r['s']:.4f}  k = {r['k']:.4f}  arm {100 * r['arm_peak']:5.2f} cm"
                  f"  l_CE/l_opt {r['lam']:.3f}  ({r['limit']})")
    failed = [c["name"] for c in allmin.validate(candidate)["checks"] if c["pass"] is False]
    print(f"validate on the calibrated paths: {len(failed)} failing" +
          (": " + ", ".join(failed) if failed else ""), file=sys.stderr)
    if args.write:
        text = substitute_paths(model_text, paths, notes_for(design, rows, muscles))
        Path(args.model).write_text(text)
        print(f"wrote {args.model}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
