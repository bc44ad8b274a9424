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
drawn as a bar at 0 deg. The figures are drawn by allmin.plot.moment_arm_figures, the code of
`allmin plot --model --moment-arms` (which draws every spanned DoF, both sides, without the
published ranges).

With --table it prints instead the Markdown table of docs/model.md, section "Moment arms": every
MTU with its spanned DoF, neutral length L0 against l_CEopt + l_SEE0, dL/dq at neutral, its
minimum and maximum over the range, and the published range.

Sign convention: dL/dq > 0 means the muscle lengthens as q grows; a tension F > 0 gives the
generalized force -dL/dq F, so such a muscle drives q negative.
"""

import argparse
import importlib.util
import os
import sys

import allmin
import allmin.plot
from allmin.plot import MomentArms

HERE = os.path.dirname(os.path.abspath(__file__))

# Body regions: (file stem, title, DoFs in panel order).
REGIONS = [
    ("arm", "Arm (right)", ["shoulder_r_flex_ext", "shoulder_r_abd_add", "elbow_r_flex_ext"]),
    ("leg", "Leg (right)", ["hip_r_flex_ext", "hip_r_abd_add", "knee_r_flex_ext",
                            "ankle_r_flex_ext"]),
    ("trunk_neck", "Trunk and neck", ["lumbar_flex_ext", "lumbar_bend", "cervical_flex_ext",
                                      "cervical_bend"]),
]


def load_check_paths():
    """tools/check_paths.py, for its MOMENT_ARM_TARGETS and MUSCLE_TYPES (one source of truth)."""
    spec = importlib.util.spec_from_file_location("check_paths", os.path.join(HERE, "check_paths.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def targets_for(check, model, i):
    return check.MOMENT_ARM_TARGETS[model.muscle_type[i]]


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
    """The region figures of allmin.plot (one implementation), with the published ranges."""
    figures = allmin.plot.moment_arm_figures(
        model, regions=REGIONS,
        published=lambda i: targets_for(check, model, i)[:2])
    return allmin.plot.save(figures, out_dir)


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
    try:
        if args.table:
            print(table(model, check))
            return 0
        for path in plot(model, check, args.output):
            print("wrote %s" % os.path.relpath(path))
    except allmin.plot.PlotError as e:
        raise SystemExit("plot_moment_arms: %s" % e)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
