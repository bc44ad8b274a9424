#!/usr/bin/python3
"""Writes docs/performance.md from the results of scripts/bench (build/perf/): Google Benchmark
JSON of allmin_bench and allmin_scaling_bench, the accuracy-cost tool's Markdown and CSV, and
the whole-process timings. Run by scripts/bench; needs only the standard library.

Text between the markers <!-- keep: NAME --> and <!-- /keep: NAME --> in the existing document
is carried over into the new one (hand-written analysis, the MuJoCo peer's section)."""
import argparse
import csv
import datetime
import json
import os
import re
import statistics
import subprocess
import sys

US = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}

# The targets (issue 8, part 4), per call [us] or real-time factor.
TARGETS = {"BM_ForwardDynamics": 2.0, "BM_MuscleForces": 2.0, "BM_FullRhs": 5.0}
BRAKING_TARGET = 300.0

STAGES = [
    ("BM_KinematicsPosition", "kinematics, positions"),
    ("BM_KinematicsPositionVelocity", "kinematics, positions and velocities"),
    ("BM_MassMatrix", "mass matrix (CRBA)"),
    ("BM_BiasForces", "bias forces"),
    ("BM_InverseDynamics", "inverse dynamics (RNEA)"),
    ("BM_ForwardDynamics", "forward dynamics (CRBA + tree-sparse LTDL)"),
    ("BM_MusclePaths", "muscle paths + moment arms (36)"),
    ("BM_MuscleVelocities", "MTU velocities"),
    ("BM_MuscleForces", "the 36 MTUs (Haeufle 2014) with activity"),
    ("BM_ActivationRates", "activation rates"),
    ("BM_MuscleGeneralizedForces", "muscle generalized forces"),
    ("BM_MuscleStageAll", "all muscle stages together"),
    ("BM_FullRhs", "the whole right-hand side (no contact)"),
]
PEERS = [("BM_ForwardDynamics", "BM_Simbody_ForwardDynamics", "forward dynamics"),
         ("BM_MassMatrix", "BM_Simbody_MassMatrix", "mass matrix")]
SCENARIOS = ["arm-flexion", "braking", "braking-passive", "relaxed-sitting",
             "forearm-lambda-hold", "standing"]
KEEP = re.compile(r"<!-- keep: (?P<name>[\w-]+) -->\n(?P<body>.*?)<!-- /keep: (?P=name) -->",
                  re.S)


class Results:
    """Google Benchmark results keyed by run name, the median aggregate where there is one."""

    def __init__(self, *files):
        self.runs = {}
        self.context = {}
        self.order = []
        for file in files:
            if not os.path.exists(file):
                continue
            with open(file) as f:
                data = json.load(f)
            self.context = self.context or data.get("context", {})
            iterations = {}
            for b in data.get("benchmarks", []):
                name = clean(b["run_name"])
                if b.get("run_type") == "aggregate":
                    if b.get("aggregate_name") == "median":
                        self._add(name, dict(b))
                    elif b.get("aggregate_name") == "cv":
                        self.runs.setdefault(name, {})["cv"] = b.get("real_time")
                else:
                    iterations.setdefault(name, []).append(b)
            for name, reps in iterations.items():  # no aggregates (one repetition)
                if name in self.runs and "real_time" in self.runs[name]:
                    continue
                b = dict(reps[0])
                b["real_time"] = statistics.median(r["real_time"] for r in reps)
                b["cpu_time"] = statistics.median(r["cpu_time"] for r in reps)
                b["repetitions"] = len(reps)
                self._add(name, b)

    def _add(self, name, b):
        entry = self.runs.setdefault(name, {})
        cv = entry.get("cv")
        entry.clear()
        entry.update(b)
        if cv is not None:
            entry["cv"] = cv
        if name not in self.order:
            self.order.append(name)

    def get(self, name):
        r = self.runs.get(name)
        return r if r and "real_time" in r else None

    def us(self, name):
        r = self.get(name)
        return r["real_time"] * US[r["time_unit"]] if r else None

    def cpu_us(self, name):
        r = self.get(name)
        return r["cpu_time"] * US[r["time_unit"]] if r else None

    def family(self, prefix):
        return [n for n in self.order if n == prefix or n.startswith(prefix + "/")]


def clean(run_name):
    return re.sub(r"/(process_time|real_time|manual_time|min_time:[^/]*|repeats:\d+)", "",
                  run_name)


def args_of(name):
    return [int(a) for a in name.split("/")[1:] if re.fullmatch(r"-?\d+", a)]


def fmt_us(v):
    if v is None:
        return "–"
    if v >= 1e5:
        return f"{v / 1e3:.0f} ms"
    if v >= 1e3:
        return f"{v / 1e3:.3g} ms"
    return f"{v:.3g} µs"


def g(v, digits=3):
    return "–" if v is None else f"{v:.{digits}g}"


def cv_text(r):
    if not r or r.get("cv") is None:
        return "–"
    return f"{100 * r['cv']:.0f} %"


def ratio(a, b, digits=3):
    return "–" if a is None or b is None or b == 0 else f"{a / b:.{digits}g}"


def shell(*cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, check=False).stdout.strip()
    except OSError:
        return ""


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            text = f.read()
    except OSError:
        return "unknown", 0
    models = re.findall(r"^model name\s*:\s*(.*)$", text, re.M)
    return (models[0] if models else "unknown"), len(models)


def cmake_cache(build):
    values = {}
    try:
        with open(os.path.join(build, "CMakeCache.txt")) as f:
            for line in f:
                m = re.match(r"^([\w-]+):\w+=(.*)$", line.rstrip("\n"))
                if m:
                    values[m.group(1)] = m.group(2)
    except OSError:
        pass
    return values


def machine_section(res, args):
    model, threads = cpu_model()
    cache = cmake_cache(args.build)
    compiler = cache.get("CMAKE_CXX_COMPILER", "c++")
    version = shell(compiler, "--version").splitlines()
    build_type = cache.get("CMAKE_BUILD_TYPE", "?")
    flags = " ".join(f for f in [cache.get("CMAKE_CXX_FLAGS", ""),
                                 cache.get(f"CMAKE_CXX_FLAGS_{build_type.upper()}", "")] if f)
    if cache.get("ALLMIN_HAVE_X86_64_V3") == "1" and cache.get("ALLMIN_X86_64_V3") == "ON":
        flags += " -march=x86-64-v3"
    flags += " -std=c++20" + (" -flto (IPO)" if cache.get("CMAKE_INTERPROCEDURAL_OPTIMIZATION") ==
                              "ON" else "")
    ctx = res.context
    caches = ", ".join(f"L{c['level']} {c['type'].lower()} {c['size'] // 1024} KiB"
                       for c in ctx.get("caches", []) if c.get("type") != "Instruction")
    load = [read(os.path.join(args.perf, f)) for f in ("load_before.txt", "load_after.txt")]
    load = [re.sub(r".*load average: ", "", x).strip() for x in load]
    lines = [
        f"- CPU: {model}; {threads} logical CPU(s) in /proc/cpuinfo, {os.cpu_count()} usable "
        f"(Google Benchmark: {ctx.get('num_cpus', '?')} CPUs at "
        f"{ctx.get('mhz_per_cpu', '?')} MHz{'; ' + caches if caches else ''}).",
        f"- Load average (1, 5, 15 min) before / after: {load[0] or '?'} / {load[1] or '?'}; "
        "the machine is shared, so compare figures within this run only.",
        f"- Compiler: {version[0] if version else compiler}; {build_type} build, flags "
        f"`{flags.strip()}`, warnings as errors = {cache.get('ALLMIN_WERROR', '?')}.",
        f"- Google Benchmark library build type: {ctx.get('library_build_type', '?')}; "
        f"SUNDIALS {shell('dpkg-query', '-W', '-f=${Version}', 'libsundials-dev') or '?'}, "
        f"Eigen {shell('dpkg-query', '-W', '-f=${Version}', 'libeigen3-dev') or '?'}.",
        f"- Kernel: {shell('uname', '-sr')}.",
    ]
    return "\n".join(lines)


def read(file):
    try:
        with open(file) as f:
            return f.read()
    except OSError:
        return ""


def summary_section(res, scenario_rtf):
    rows = ["| figure | measured: wall (CPU) | target (issue 8) | measured / target (CPU) |",
            "|---|---|---|---|"]
    names = {"BM_ForwardDynamics": "forward dynamics", "BM_MuscleForces": "all 36 MTUs",
             "BM_FullRhs": "full right-hand side"}
    for name, target in TARGETS.items():
        v, c = res.us(name), res.cpu_us(name)
        rows.append(f"| {names[name]} (`{name}`) | {fmt_us(v)} ({fmt_us(c)}) | ≤ {target:g} µs | "
                    f"{ratio(v, target)} ({ratio(c, target)}) |")
    rtf = scenario_rtf.get(("braking", 0))
    rows.append(f"| `braking`, real-time factor (`BM_Scenario/1/0`) | "
                f"{g(rtf)}× | ≥ {BRAKING_TARGET:g}× | {ratio(rtf, BRAKING_TARGET, 2)} |")
    return "\n".join(rows)


def stages_section(res):
    rows = ["| stage | benchmark | wall time per call | CV of repetitions | CPU time per call |",
            "|---|---|---|---|---|"]
    for name, what in STAGES:
        r = res.get(name)
        if r:
            rows.append(f"| {what} | `{name}` | {fmt_us(res.us(name))} | {cv_text(r)} | "
                        f"{fmt_us(res.cpu_us(name))} |")
    stage = res.family("BM_BrakingStage")
    if stage:
        whole = res.us(stage[-1])
        rows += ["", "One right-hand side of `braking-passive` (10 contact pairs, prescribed root) "
                 "stage by stage, on 80 states of that run (`BM_BrakingStage`); each stage "
                 "timed alone, so they sum to more than the whole:", "",
                 "| stage | wall time per call | share of the whole | CPU time per call |",
                 "|---|---|---|---|"]
        for n in stage:
            r = res.get(n)
            rows.append(f"| {r.get('label', n)} | {fmt_us(res.us(n))} | "
                        f"{ratio(res.us(n), whole, 2)} | {fmt_us(res.cpu_us(n))} |")
    return "\n".join(rows)


def peers_section(res):
    rows = ["| call | allmin | Simbody 3.7 | allmin / Simbody (wall) | allmin / Simbody (CPU) |",
            "|---|---|---|---|---|"]
    any_peer = False
    for ours, peer, what in PEERS:
        a, b = res.us(ours), res.us(peer)
        if b is not None:
            any_peer = True
        rows.append(f"| {what} (`{ours}`, `{peer}`) | {fmt_us(a)} | {fmt_us(b)} | "
                    f"{ratio(a, b)} | {ratio(res.cpu_us(ours), res.cpu_us(peer))} |")
    if not any_peer:
        rows.append("\nSimbody was not found at configure time: no peer figures.")
    return "\n".join(rows)


def mujoco_section(res, kept, bench_json):
    """MuJoCo 2.2 on the MJCF export against ours at matched accuracy: the tables of
    bench/peer_ratios.py on this run's benchmarks (bench/README.md, "Peers")."""
    body = kept.get("mujoco")
    text = []
    if any("mujoco" in n.lower() for n in res.order):
        here = os.path.dirname(os.path.abspath(__file__))
        tables = shell(sys.executable, os.path.join(here, "..", "bench", "peer_ratios.py"),
                       bench_json)
        text += [tables or "bench/peer_ratios.py printed nothing for this run.", ""]
    else:
        text += ["MuJoCo was not found at configure time: no MuJoCo figures.", ""]
    text += ["<!-- keep: mujoco -->",
             body if body is not None else
             "Method (bench/README.md, \"Peers\"): the passive skeleton (pelvis fixed, gravity "
             "only, no muscles, limits or contact: the dynamics the oracle tests show both "
             "engines share) for 1 s from one random state; error = max |q - q_ref| over 100 "
             "samples and 20 DoFs against our ERK at 1e-12; ours at the cheapest setting at "
             "least as accurate as the peer. Ratio = ours / peer, < 1: we are faster.\n",
             "<!-- /keep: mujoco -->"]
    return "\n".join(text)


STANDARD_KEYS = {"name", "family_index", "per_family_instance_index", "run_name", "run_type",
                 "repetitions", "repetition_index", "threads", "iterations", "real_time",
                 "cpu_time", "time_unit", "label", "aggregate_name", "aggregate_unit", "cv",
                 "error_occurred", "error_message"}


def counters_of(r):
    return ", ".join(f"{k} {g(v)}" for k, v in r.items()
                     if k not in STANDARD_KEYS and isinstance(v, (int, float)))


def scenario_section(res, args):
    rtf = {}
    detail = {}
    for n in res.family("BM_Scenario"):
        a = args_of(n)
        r = res.get(n)
        if len(a) == 2 and a[0] < len(SCENARIOS):
            rtf[(SCENARIOS[a[0]], a[1])] = r.get("real_time_factor")
            detail[(SCENARIOS[a[0]], a[1])] = r
    process = {}
    pfile = os.path.join(args.perf, "process.csv")
    if os.path.exists(pfile):
        with open(pfile, newline="") as f:
            for row in csv.DictReader(f):
                process.setdefault(row["scenario"], []).append(
                    (int(row["run"]), 1e-9 * float(row["process_wall_ns"])))
    rows = ["| scenario | simulated | CVODE (own settings): real-time factor (by CPU time) | "
            "steps | RHS | ARKODE ERK, same tolerances | ERK time / CVODE time | "
            "`allmin simulate` process wall (median) | its real-time factor in process / whole "
            "process |",
            "|---|---|---|---|---|---|---|---|---|"]
    for s in SCENARIOS:
        c, e = detail.get((s, 0)), detail.get((s, 1))
        simulated = None
        runs = process.get(s, [])
        summ = [json_file(os.path.join(args.perf, "runs", f"{s}-{k}", "summary.json"))
                for k, _ in runs]
        summ = [x for x in summ if x]
        if summ:
            simulated = summ[0].get("simulated_time")
        walls = [w for _, w in runs]
        pw = statistics.median(walls) if walls else None
        inproc = statistics.median(x.get("real_time_factor", 0) for x in summ) if summ else None
        whole = simulated / pw if simulated and pw else None
        ct = 1 / c["real_time_factor"] if c and c.get("real_time_factor") else None
        et = 1 / e["real_time_factor"] if e and e.get("real_time_factor") else None
        by_cpu = simulated / (1e-6 * res.cpu_us(n_of(res, s, 0))) if simulated and c else None
        rows.append(
            f"| {s} | {g(simulated)} s | {g(c.get('real_time_factor') if c else None)}× "
            f"({g(by_cpu)}×) | "
            f"{g(c.get('steps') if c else None, 6)} | {g(c.get('rhs') if c else None, 6)} | "
            f"{g(e.get('real_time_factor') if e else None)}× ({g(e.get('steps') if e else None, 6)}"
            f" steps) | {ratio(et, ct)} | {g(1e3 * pw if pw else None)} ms | "
            f"{g(inproc)}× / {g(whole)}× |")
    return "\n".join(rows), rtf


def n_of(res, scenario, integrator):
    return f"BM_Scenario/{SCENARIOS.index(scenario)}/{integrator}"


def json_file(file):
    try:
        with open(file) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def newton_section(res):
    jac = {0: "difference quotients", 1: "structured"}
    solver = {0: "dense LU", 1: "Schur"}
    out = []
    fam = res.family("BM_BrakingNewton")
    if fam:
        out += ["`BM_BrakingNewton`: braking scenarios with each Newton-matrix variant; time "
                "ratios against the structured / Schur variant at the same tolerances and "
                "scenario.", "",
                "| scenario | Jacobian | solver | tolerances | real-time factor | RHS | time / "
                "structured+Schur |", "|---|---|---|---|---|---|---|"]
        base = {}
        for n in fam:
            a = args_of(n)
            if len(a) == 4 and a[0] == 1 and a[1] == 1:
                base[(a[2], a[3])] = res.us(n)
        for n in fam:
            a = args_of(n)
            r = res.get(n)
            if len(a) != 4:
                continue
            tol = "1e-6 / 1e-8" if a[2] == 0 else "1e-5 / 1e-7, order ≤ 2"
            out.append(f"| {r.get('label', '')} | {jac.get(a[0])} | {solver.get(a[1])} | {tol} | "
                       f"{g(r.get('real_time_factor'))}× | {g(r.get('rhs'), 6)} | "
                       f"{ratio(res.us(n), base.get((a[2], a[3])))} |")
    fam = res.family("BM_NewtonMatrix")
    if fam:
        base = None
        for n in fam:
            if args_of(n) == [1, 1, 6, 8, 0]:
                base = res.us(n)
        out += ["", "`BM_NewtonMatrix`: arm flexion (0.2 s) through `Simulation`; time ratios "
                "against the default (structured, Schur, 1e-6 / 1e-8).", "",
                "| Jacobian | solver | rtol / atol | max order | real-time factor | RHS | "
                "Jacobians | factorizations | steps | time / default |",
                "|---|---|---|---|---|---|---|---|---|---|"]
        for n in fam:
            a = args_of(n)
            r = res.get(n)
            if len(a) != 5:
                continue
            out.append(f"| {jac.get(a[0])} | {solver.get(a[1])} | 1e-{a[2]} / 1e-{a[3]} | "
                       f"{a[4] or 5} | {g(r.get('real_time_factor'))}× | {g(r.get('rhs'), 6)} | "
                       f"{g(r.get('jacobians'), 6)} | {g(r.get('setups'), 6)} | "
                       f"{g(r.get('steps'), 6)} | {ratio(res.us(n), base)} |")
    return "\n".join(out)


def scaling_section(res):
    out = []
    fam = res.family("BM_RhsMuscles")
    if fam:
        base = res.cpu_us(fam[0])
        out += ["Times in this section are CPU times (medians; the machine is shared, so wall "
                "times include waiting for a core); ratios are against the smallest model of "
                "the same kind in this run.", "",
                "**Muscles.** The bundled model with every MTU duplicated k times, each copy with "
                "F_max / k, so the summed forces and the motion are those of the bundled model "
                "(`BM_RhsMuscles/k`, `BM_RunMuscles/k/scenario`):", "",
                "| MTUs | states | full RHS | × the 36-MTU RHS | per MTU added |",
                "|---|---|---|---|---|"]
        for n in fam:
            r = res.get(n)
            m = r.get("muscles")
            t = res.cpu_us(n)
            per = (t - base) / (m - 36) if m and m > 36 and t and base else None
            out.append(f"| {g(m)} | {g(r.get('states'))} | {fmt_us(t)} | {ratio(t, base)} | "
                       f"{fmt_us(per) if per else '–'} |")
        runs = res.family("BM_RunMuscles")
        if runs:
            out += ["", "| scenario | MTUs | real-time factor (wall) | CPU time per run | × the 36-MTU run | "
                    "steps | RHS | max joint-angle difference from the 36-MTU run |",
                    "|---|---|---|---|---|---|---|---|"]
            base = {}
            for n in runs:
                a = args_of(n)
                if a and a[0] == 1:
                    base[a[1]] = res.cpu_us(n)
            for n in runs:
                a = args_of(n)
                r = res.get(n)
                out.append(f"| {r.get('label', '')} | {g(r.get('muscles'))} | "
                           f"{g(r.get('real_time_factor'))}× | {fmt_us(res.cpu_us(n))} | "
                           f"{ratio(res.cpu_us(n), base.get(a[1]))} | "
                           f"{g(r.get('steps'), 6)} | {g(r.get('rhs'), 6)} | "
                           f"{g(r.get('max_angle_difference'), 2)} rad |")
    fam = res.family("BM_RhsDofs")
    if fam:
        out += ["", "**DoFs.** Random models of revolute joints, no muscles: unbranched chains (the "
                "tree depth equals the DoF count: the worst case of the tree-sparse mass-matrix "
                "factorization) and random trees (depth ~ log n). `BM_RhsDofs/n/chain`: full RHS; "
                "`BM_RunDofs/n/chain`: 0.2 s of passive swing under gravity from rest, CVODE BDF "
                "with the default settings. Ratios against the 5-DoF model of the same kind.", "",
                "| DoFs | kind | full RHS | × 5 DoFs | per DoF | 0.2 s run: CPU time | × 5 DoFs | "
                "steps | RHS | Jacobians | wall µs per step |",
                "|---|---|---|---|---|---|---|---|---|---|---|"]
        runs = {tuple(args_of(n)): res.get(n) for n in res.family("BM_RunDofs")}
        for kind in (1, 0):
            base = step0 = None
            for n in fam:
                a = args_of(n)
                if len(a) != 2 or a[1] != kind:
                    continue
                r = res.get(n)
                d = int(r.get("dofs", 0))
                t = res.cpu_us(n)
                base = base or t
                run = runs.get(tuple(a)) or {}
                step = run.get("us_per_step")
                rn = f"BM_RunDofs/{a[0]}/{a[1]}"
                run_cpu = res.cpu_us(rn) if run else None
                step0 = step0 or run_cpu
                out.append(f"| {d} | {'chain' if kind else 'tree'} | {fmt_us(t)} | "
                           f"{ratio(t, base)} | {fmt_us(t / d if d else None)} | "
                           f"{fmt_us(run_cpu)} | {ratio(run_cpu, step0)} | "
                           f"{g(run.get('steps'), 6)} | {g(run.get('rhs'), 6)} | "
                           f"{g(run.get('jacobians'), 6)} | {g(step)} |")
    fam = res.family("BM_Batch")
    if fam:
        table = {}
        for n in fam:
            a = args_of(n)
            table[tuple(a)] = res.get(n)
        single = table.get((1, 1), {}).get("sim_s_per_wall_s")
        out += ["", "**Batch.** N independent `arm-flexion` runs (0.5 s each) over T threads "
                "(`BM_Batch/N/T`): throughput in simulated seconds per wall second, and the "
                "process CPU time (all threads) per simulated second. On a loaded shared machine "
                "the wall-time throughput depends on what else runs; the CPU time per simulated "
                "second shows whether the threads slow each other down (equal at T = 1 and "
                "T = 2: no slow-down, so on two idle cores the batch would run ~2× as fast).", "",
                "| N | T = 1: throughput | T = 2: throughput | T = 2 / T = 1 | T = 2 / (N = 1, "
                "T = 1) | CPU s per simulated s, T = 1 | T = 2 | CPU / wall at T = 2 |",
                "|---|---|---|---|---|---|---|---|"]
        for nrun in sorted({k[0] for k in table}):
            one, two = table.get((nrun, 1)), table.get((nrun, 2))
            a = one.get("sim_s_per_wall_s") if one else None
            b = two.get("sim_s_per_wall_s") if two else None
            busy = two["cpu_time"] / two["real_time"] if two else None
            cpu = [1e-6 * res.cpu_us(n) / (0.5 * nrun) if r else None
                   for r, n in ((one, f"BM_Batch/{nrun}/1"), (two, f"BM_Batch/{nrun}/2"))]
            out.append(f"| {nrun} | {g(a)} | {g(b)} | {ratio(b, a)} | {ratio(b, single)} | "
                       f"{g(cpu[0])} | {g(cpu[1])} | {g(busy, 2)} |")
    return "\n".join(out)


def other_section(res, listed):
    rows = []
    for n in res.order:
        if any(n == p or n.startswith(p + "/") for p in listed):
            continue
        r = res.get(n)
        if r:
            rows.append(f"| `{n}` | {r.get('label', '')} | {fmt_us(res.us(n))} | "
                        f"{counters_of(r)} |")
    if not rows:
        return ""
    return "\n".join(["| benchmark | label | time | counters |", "|---|---|---|---|"] + rows)


def accuracy_section(args, kept):
    md = read(os.path.join(args.perf, "accuracy_cost.md")).strip()
    if not md:
        return "The accuracy–cost tool did not run."
    figure = ""
    if os.path.exists(os.path.join(os.path.dirname(args.doc) or ".", "figures",
                                   "accuracy_cost.png")):
        figure = "\n\n![Accuracy–cost curve](figures/accuracy_cost.png)"
    return md + figure


def keep_block(kept, name, default):
    return f"<!-- keep: {name} -->\n{kept.get(name, default)}<!-- /keep: {name} -->"


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--perf", default="build/perf")
    p.add_argument("--build", default="build")
    p.add_argument("--doc", default="docs/performance.md")
    p.add_argument("--elapsed", type=float, default=None, help="scripts/bench's run time [s]")
    p.add_argument("--command", default="scripts/bench")
    args = p.parse_args()

    kept = {m.group("name"): m.group("body") for m in KEEP.finditer(read(args.doc))}
    res = Results(os.path.join(args.perf, "bench.json"), os.path.join(args.perf, "scaling.json"))
    if not res.order:
        sys.exit(f"bench_report.py: no benchmark results in {args.perf}")
    scen, rtf = scenario_section(res, args)
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    started = res.context.get("date", "")  # when allmin_bench started
    if started:
        now = f"{started.replace('T', ' ')[:16]} UTC (start)"
    commit = shell("git", "rev-parse", "--short", "HEAD") or "?"
    # This page and its figure are rewritten by the run itself: not counted as changes.
    dirty = " (with uncommitted changes)" if shell(
        "git", "status", "--porcelain", "--untracked-files=no", "--", ".",
        ":!docs/performance.md", ":!docs/figures") else ""
    elapsed = f" in {args.elapsed / 60:.1f} min" if args.elapsed is not None else ""
    reps = next((r.get("repetitions") for r in res.runs.values() if r.get("repetitions")), 1)
    listed = [n for n, _ in STAGES] + [b for _, b, _ in PEERS] + [
        "BM_BrakingStage", "BM_Scenario", "BM_BrakingNewton", "BM_NewtonMatrix", "BM_RhsMuscles",
        "BM_RunMuscles", "BM_RhsDofs", "BM_RunDofs", "BM_Batch"]
    other = other_section(res, listed)
    parts = [
        "# Performance",
        "",
        f"Generated by `{args.command}` on {now}{elapsed}, commit {commit}{dirty}. Figures are "
        f"medians of {reps} repetition(s) of Google Benchmark (each cycling through 64 fixed "
        "random states where it times a call), measured in one run on a shared machine: "
        "compare figures within this page, where ratios are given against a baseline of the "
        "same run. Regenerate with `scripts/bench` (about 7 min here with the accuracy "
        "references cached, 1 min more to compute them; `--quick` for a rough pass); the "
        "generated sections are overwritten, text between `<!-- keep: NAME -->` "
        "markers is kept.",
        "",
        "## Targets",
        "",
        summary_section(res, rtf),
        "",
        "## Machine",
        "",
        machine_section(res, args),
        "",
        "## Stages on the bundled model",
        "",
        stages_section(res),
        "",
        "## Peers in the same run",
        "",
        "### Simbody",
        "",
        "Simbody on the same tree (`bench/simbody_peer_bench.cpp`): setting q and u, realizing "
        "through Dynamics and the O(n) solve for udot.",
        "",
        peers_section(res),
        "",
        "### MuJoCo",
        "",
        mujoco_section(res, kept, os.path.join(args.perf, "bench.json")),
        "",
        "## Example scenarios end to end",
        "",
        "`BM_Scenario/i/j`: `run_scenario` without files, once per iteration. The last columns "
        "time `build/allmin simulate` as a whole process (model and scenario loading, the run, "
        "writing the results folder) and give the real-time factor it reports for the run "
        "itself next to simulated time / process wall time.",
        "",
        scen,
        "",
        "### Newton-matrix variants",
        "",
        newton_section(res),
        "",
        "## Accuracy–cost curve",
        "",
        "`build/bench/allmin_accuracy_cost` (bench/accuracy_cost.cpp); raw figures in "
        "`build/perf/accuracy_cost.csv`.",
        "",
        accuracy_section(args, kept),
        "",
        "### What the curve says about the defaults",
        "",
        keep_block(kept, "defaults", "(to be written from the curve above)\n"),
        "",
        "## Scaling",
        "",
        "`build/bench/allmin_scaling_bench` (bench/scaling_bench.cpp).",
        "",
        scaling_section(res),
        "",
        keep_block(kept, "scaling-notes", ""),
    ]
    if other:
        parts += ["", "## Other benchmarks", "", other]
    parts += [
        "",
        "## Reproduce",
        "",
        "```sh",
        "scripts/setup && scripts/build",
        f"{args.command}                       # everything below, then this page",
        "build/bench/allmin_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "
        "--benchmark_out=build/perf/bench.json --benchmark_out_format=json",
        "build/bench/allmin_scaling_bench --benchmark_repetitions=3 "
        "--benchmark_report_aggregates_only=true --benchmark_out=build/perf/scaling.json "
        "--benchmark_out_format=json",
        "build/bench/allmin_accuracy_cost --out build/perf --plot --repetitions 3   "
        "# references cached in build/accuracy-reference",
        "build/allmin simulate scenarios/braking.yaml -o /tmp/braking   # one whole-process run",
        "/usr/bin/python3 scripts/bench_report.py --perf build/perf --doc docs/performance.md",
        "```",
        "",
    ]
    text = "\n".join(parts)
    os.makedirs(os.path.dirname(args.doc) or ".", exist_ok=True)
    with open(args.doc, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
