#!/usr/bin/env python3
"""Markdown tables of the peer benchmarks (bench/README.md, "Peers") from one run's JSON.

    build/bench/allmin_bench --benchmark_filter='Peer|ForwardDynamics' \
        --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
        --benchmark_enable_random_interleaving=true \
        --benchmark_out=peers.json --benchmark_out_format=json
    /usr/bin/python3 bench/peer_ratios.py peers.json

Every figure is the median over the repetitions of CPU time (--statistic min: the fastest
repetition; --real-time: wall time); every ratio is ours / peer from the same run, so < 1
means that we are faster. A pair without the statistic (BM_ForwardDynamics has no min) uses
the median for both.
"""
import argparse
import json
import sys


def load(path, field, statistic):
    with open(path) as f:
        doc = json.load(f)
    runs, medians = {}, {}
    for b in doc["benchmarks"]:
        name = b.get("run_name", b["name"])
        aggregate = b.get("aggregate_name") if b.get("run_type") == "aggregate" else None
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
        entry = dict(b, ms=b[field] * scale)
        if aggregate in (None, "median"):
            medians[name] = entry
        if aggregate in (None, statistic):
            runs[name] = entry
    for name, entry in medians.items():
        runs.setdefault(name, dict(entry, fallback=True))
    return doc["context"], runs


def fmt_ms(ms):
    return f"{ms * 1e3:.3g} µs" if ms < 1 else f"{ms:.3g} ms"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("json")
    parser.add_argument("--real-time", action="store_true", help="wall time instead of CPU time")
    parser.add_argument("--statistic", choices=("median", "min"), default="median")
    args = parser.parse_args()
    context, runs = load(args.json, "real_time" if args.real_time else "cpu_time", args.statistic)
    _, medians = load(args.json, "real_time" if args.real_time else "cpu_time", "median")
    get = runs.get
    out = sys.stdout.write
    out(f"{context['date']}, {context['num_cpus']} CPUs at {context['mhz_per_cpu']} MHz, "
        f"load average {', '.join(f'{x:.1f}' for x in context.get('load_avg', []))}; "
        f"{'wall' if args.real_time else 'CPU'} time, {args.statistic} of the repetitions.\n\n")

    out("**MuJoCo 2.2** (passive motion, 1 s simulated; per simulated second; ratio = ours / "
        "MuJoCo skeleton only, in brackets ours / MuJoCo with its 36 tendons computed)\n\n")
    out("| MuJoCo | its error | per mj_step (skeleton / tendons) | per sim. s (skeleton / "
        "tendons) | ours, matched | our error | ours per sim. s | ratio |\n")
    out("|---|---|---|---|---|---|---|---|\n")
    for integrator, iname in ((0, "Euler"), (1, "RK4")):
        for step in (2000, 1000):
            skel = get(f"BM_Peer_MuJoCo_Passive/{integrator}/{step}/0")
            full = get(f"BM_Peer_MuJoCo_Passive/{integrator}/{step}/1")
            if not skel or not full:
                continue
            steps = 1.0 / (step * 1e-6)
            for kind in (0, 1):
                ours = get(f"BM_Peer_Ours_MatchMuJoCo/{integrator}/{step}/{kind}")
                if not ours or "err_rad" not in ours:
                    continue
                setting = ours["label"].split(",")[0]
                # An error above 1 rad is no approximation of the motion any more.
                diverged = " (diverged)" if skel["err_rad"] > 1 else ""
                out(f"| {iname} {step / 1000:g} ms | {skel['err_rad']:.2g} rad{diverged} | "
                    f"{fmt_ms(skel['ms'] / steps)} / {fmt_ms(full['ms'] / steps)} | "
                    f"{fmt_ms(skel['ms'])} / {fmt_ms(full['ms'])} | {setting} | "
                    f"{ours['err_rad']:.2g} rad | {fmt_ms(ours['ms'])} | "
                    f"**{ours['ms'] / skel['ms']:.2f}** ({ours['ms'] / full['ms']:.2f}) |\n")

    out("\n**Simbody 3.7** (same passive motion; RungeKuttaMerson at the loosest accuracy "
        "whose error is <= ours)\n\n")
    out("| ours (ARKODE ERK) | our error | ours per sim. s | Simbody accuracy | its error | "
        "Simbody per sim. s | ratio ours / Simbody |\n")
    out("|---|---|---|---|---|---|---|\n")
    for k in (4, 6, 8):
        ours, sb = get(f"BM_Peer_Ours_Passive/{k}"), get(f"BM_Peer_Simbody_Passive/{k}")
        if not ours or not sb or "err_rad" not in sb:
            continue
        out(f"| rtol = atol = 1e-{k} | {ours['err_rad']:.2g} rad | {fmt_ms(ours['ms'])} | "
            f"{sb['accuracy']:.2g} | {sb['err_rad']:.2g} rad | {fmt_ms(sb['ms'])} | "
            f"**{ours['ms'] / sb['ms']:.2f}** |\n")
    fd, sfd = get("BM_ForwardDynamics"), get("BM_Simbody_ForwardDynamics")
    if fd and sfd and (fd.get("fallback") or sfd.get("fallback")):
        fd, sfd = medians.get("BM_ForwardDynamics"), medians.get("BM_Simbody_ForwardDynamics")
    if fd and sfd:
        out(f"| forward dynamics, one call | | {fmt_ms(fd['ms'])} | | | {fmt_ms(sfd['ms'])} | "
            f"**{fd['ms'] / sfd['ms']:.2f}** |\n")

    out("\n**Context, not comparable dynamics** (per simulated second)\n\n")
    out("| run | per mj_step | per sim. s |\n|---|---|---|\n")
    for integrator, iname in ((0, "Euler"), (1, "RK4")):
        for step in (2000, 1000):
            r = get(f"BM_Peer_MuJoCo_Muscles/{integrator}/{step}")
            if r:
                out(f"| MuJoCo {iname} {step / 1000:g} ms, whole model: rigid-tendon muscles "
                    f"at ctrl 0.2, limits and springs on | {fmt_ms(r['ms'] * step * 1e-6)} | "
                    f"{fmt_ms(r['ms'])} |\n")
    for kind, kname in ((0, "CVODE BDF (structured Jacobian, Schur)"), (1, "ARKODE ERK")):
        r = get(f"BM_Peer_Ours_MusclesOn/{kind}")
        if r:
            out(f"| ours, whole model (36 MTUs, activation, limits), {kname}, rtol 1e-6, "
                f"atol 1e-8: {r['steps']:.0f} steps | | {fmt_ms(r['ms'])} |\n")


if __name__ == "__main__":
    main()
