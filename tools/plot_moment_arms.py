#!/usr/bin/python3
"""Moment arms of the bundled allmin model: figures and the table of docs/model.md.

Run with the system interpreter and the built Python module:

    PYTHONPATH=build/python /usr/bin/python3 tools/plot_moment_arms.py [-o DIR] [--table] [MODEL.yaml]

Without --table it writes one PNG per body region into DIR (default docs/figures):
moment_arms_arm.png, moment_arms_leg.png and moment_arms_trunk_neck.png. Each has one panel per
DoF that muscles span (right side for the bilateral DoFs, plus the spine and neck DoFs), with the
moment arm dL/dq [cm] of every muscle spanning it against the joint angle [deg] over the DoF's
range of motion, all other DoFs at 0. The published range at neutral (MOMENT_ARM_TARGETS of
tools/check_paths.py, anthropometry.md section 3), as a magnitude with the muscle's sign, is
drawn as a bar at 0 deg.

With --table it prints instead the Markdown table of docs/model.md, section "Moment arms": every
MTU with its spanned DoF, neutral length L0 against l_CEopt + l_SEE0, dL/dq at neutral, its
minimum and maximum over the range, and the published range.

Sign convention: dL/dq > 0 means the muscle lengthens as q grows; a tension F > 0 gives the
generalized force -dL/dq F, so such a muscle drives q negative.
"""

import argparse
import importlib.util
import math
import os
import sys

import numpy as np

import allmin

HERE = os.path.dirname(os.path.abspath(__file__))
N_SAMPLES = 181  # samples over each range of motion

# Body regions: (file stem, title, DoFs in panel order).
REGIONS = [
    ("arm", "Arm (right)", ["shoulder_r_flex_ext", "shoulder_r_abd_add", "elbow_r_flex_ext"]),
    ("leg", "Leg (right)", ["hip_r_flex_ext", "hip_r_abd_add", "knee_r_flex_ext",
                            "ankle_r_flex_ext"]),
    ("trunk_neck", "Trunk and neck", ["lumbar_flex_ext", "lumbar_bend", "cervical_flex_ext",
                                      "cervical_bend"]),
]

# What q > 0 and q < 0 mean (docs/model.md section 1), for the axis labels.
DIRECTIONS = {
    "hip_r_flex_ext": ("flexion", "extension"),
    "shoulder_r_flex_ext": ("flexion", "extension"),
    "elbow_r_flex_ext": ("flexion", "extension"),
    "knee_r_flex_ext": ("extension", "flexion"),
    "ankle_r_flex_ext": ("dorsiflexion", "plantarflexion"),
    "lumbar_flex_ext": ("extension", "flexion"),
    "cervical_flex_ext": ("extension", "flexion"),
    "lumbar_bend": ("bend right", "bend left"),
    "cervical_bend": ("bend right", "bend left"),
    "hip_r_abd_add": ("adduction", "abduction"),
    "shoulder_r_abd_add": ("adduction", "abduction"),
}


def load_check_paths():
    """tools/check_paths.py, for its MOMENT_ARM_TARGETS and MUSCLE_TYPES (one source of truth)."""
    spec = importlib.util.spec_from_file_location("check_paths", os.path.join(HERE, "check_paths.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class MomentArms:
    """dL/dq of every muscle about its spanned DoF over that DoF's range, other DoFs at 0."""

    def __init__(self, model):
        self.model = model
        self.q0 = model.neutral_q()
        self.offset = model.nq - model.nv  # 1 for a free root (7 position, 6 velocity coordinates)
        self.spanned = [model.dof_names.index(model.muscle_spans(m)[0]) for m in model.muscle_names]
        for m in model.muscle_names:
            if len(model.muscle_spans(m)) != 1:
                raise SystemExit("plot_moment_arms: %s spans %s; one DoF per muscle expected"
                                 % (m, model.muscle_spans(m)))

    def grid(self, dof):
        lo, hi = self.model.dof_ranges[dof]
        return np.linspace(lo, hi, N_SAMPLES) if hi > lo else np.array([lo])

    def sweep(self, dof):
        """Angles [rad] over the range and the (n, nmuscle) moment arms about `dof` [m/rad]."""
        angles = self.grid(dof)
        rows = []
        for angle in angles:
            q = self.q0.copy()
            q[dof + self.offset] = angle  # joint DoFs: q index = velocity index + offset
            rows.append(self.model.moment_arms(q)[:, dof])
        return angles, np.array(rows)


def targets_for(check, model, i):
    return check.MOMENT_ARM_TARGETS[model.muscle_types[i]]


def table(model, check):
    arms = MomentArms(model)
    L0 = model.muscle_lengths(arms.q0)
    R0 = model.moment_arms(arms.q0)
    rest = model.muscle_rest_lengths
    sweeps = {}
    lines = [
        "| muscle | spanned DoF | L at neutral [m] | l_CEopt + l_SEE0 [m] | deviation | "
        "dL/dq at neutral [cm] | min … max over the range [cm] | published range [cm] "
        "(anthropometry.md §3) | \\|dL/dq\\| at neutral in range |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for i, name in enumerate(model.muscle_names):
        dof = arms.spanned[i]
        if dof not in sweeps:
            sweeps[dof] = arms.sweep(dof)[1]
        r = sweeps[dof][:, i]
        lo_t, hi_t, source = targets_for(check, model, i)
        inside = lo_t - 1e-9 <= abs(R0[i, dof]) <= hi_t + 1e-9
        deviation = round(100 * (L0[i] / rest[i] - 1), 1) + 0.0  # no "-0.0"
        lines.append("| %s | %s | %.4f | %.4f | %+.1f %% | %+.2f | %+.2f … %+.2f | %.1f–%.1f: %s | %s |" % (
            name, model.dof_names[dof], L0[i], rest[i], deviation,
            100 * R0[i, dof], 100 * r.min(), 100 * r.max(), 100 * lo_t, 100 * hi_t, source,
            "yes" if inside else "**no**"))
    return "\n".join(lines)


def plot(model, check, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    arms = MomentArms(model)
    os.makedirs(out_dir, exist_ok=True)
    written = []
    for stem, title, dof_names in REGIONS:
        dofs = [model.dof_names.index(d) for d in dof_names if d in model.dof_names]
        ncols = 2 if len(dofs) > 3 else len(dofs)
        nrows = math.ceil(len(dofs) / ncols)
        fig, axes = plt.subplots(nrows, ncols, figsize=(5.2 * ncols, 3.7 * nrows + 0.5),
                                 squeeze=False, constrained_layout=True)
        for ax, dof in zip(axes.flat, dofs):
            angles, r = arms.sweep(dof)
            deg = np.degrees(angles)
            muscles = [i for i, d in enumerate(arms.spanned) if d == dof]
            neg, pos = DIRECTIONS.get(model.dof_names[dof], ("q < 0", "q > 0"))
            for k, i in enumerate(muscles):
                name = model.muscle_names[i]
                _, motion = check.MUSCLE_TYPES[model.muscle_types[i]]
                color = "C%d" % k
                label = "%s: %s (q %s)" % (name, pos if motion > 0 else neg,
                                           "+" if motion > 0 else "−")
                ax.plot(deg, 100 * r[:, i], color=color, lw=1.8, label=label)
                lo_t, hi_t, _ = targets_for(check, model, i)
                sign = -motion  # the sign dL/dq must have
                ax.plot([0, 0], sorted([100 * sign * lo_t, 100 * sign * hi_t]), color=color,
                        lw=7, alpha=0.3, solid_capstyle="butt",
                        label="published range at 0°" if k == len(muscles) - 1 else None)
            ax.axhline(0, color="0.5", lw=0.8)
            ax.axvline(0, color="0.5", lw=0.8, ls=":")
            ax.set_xlabel("%s [deg]   (− %s, + %s)" % (model.dof_names[dof], neg, pos))
            ax.set_ylabel("moment arm dL/dq [cm]")
            ax.set_xlim(deg[0], deg[-1])
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8, loc="best")
        for ax in list(axes.flat)[len(dofs):]:
            ax.set_visible(False)
        fig.suptitle("%s: moment arms dL/dq over the range of motion, other DoFs at 0. Bars at "
                     "0°: published range near neutral\n(anthropometry.md §3). dL/dq > 0: the MTU "
                     "lengthens as q grows; a tension F gives the generalized force −dL/dq·F."
                     % title, fontsize=9)
        path = os.path.join(out_dir, "moment_arms_%s.png" % stem)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("model", nargs="?", default=None, help="model file (default: bundled)")
    parser.add_argument("-o", "--output", default=os.path.join(HERE, "..", "docs", "figures"),
                        help="directory for the PNGs (default docs/figures)")
    parser.add_argument("--table", action="store_true",
                        help="print the Markdown table of docs/model.md instead of plotting")
    args = parser.parse_args(argv)
    model = allmin.Model.load(args.model)
    check = load_check_paths()
    if args.table:
        print(table(model, check))
        return 0
    for path in plot(model, check, args.output):
        print("wrote %s" % os.path.relpath(path))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
