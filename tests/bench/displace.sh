#!/usr/bin/env bash
# meshtex-displace, speed against error on the analytic plane
# (meshtex-bench-displace-plane): an 8 x 8 quad plane displaced by two
# 1024^2 float height fields, waves everywhere (periodic: --wrap repeat) and
# one narrow bump (flat at the edges: --wrap clamp), with the bilinear scheme
# (the plane's own faces) and the bilinear filter.
# For each uniform level 0..6 and each --tolerance of a sweep: faces, whole
# run seconds (median of RUNS), the error measured against the analytic
# displaced surface (at every facet's corners, edge midpoints and centre)
# and, for --tolerance, its own estimate. Then how many faces --tolerance
# saves at equal error: against the coarsest uniform level whose measured
# error is at most the tolerance run's.
# Prints Markdown; takes about a minute on 2 cores.
# Usage: tests/bench/displace.sh [BUILD_DIR] [RUNS]
set -euo pipefail
build=${1:-build}
runs=${2:-3}
bin=$(cd "$build/bin" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/meshtex-bench-displace-plane" generate "$work"

python3 - "$bin" "$work" "$runs" <<'PYTHON'
import json, statistics, subprocess, sys, time

bin, work, runs = sys.argv[1], sys.argv[2], int(sys.argv[3])
TOLERANCES = [4e-3, 1e-3, 2.5e-4]

WRAP = {"waves": "repeat", "bump": "clamp"}

def displace(field, extra):
    out, report = f"{work}/out.obj", f"{work}/report.json"
    walls = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run([f"{bin}/meshtex-displace", "-q", f"{work}/plane.obj", "--height", f"{work}/{field}.exr",
                        "--scheme", "bilinear", "--wrap", WRAP[field], "-o", out, "--report", report, *extra], check=True)
        walls.append(time.perf_counter() - start)
    measured = subprocess.run([f"{bin}/meshtex-bench-displace-plane", "measure", out, field], check=True,
                              capture_output=True, text=True).stdout.split()
    with open(report) as f:
        return int(measured[0]), statistics.median(walls), float(measured[1]), json.load(f)["displace"]

for field in ["waves", "bump"]:
    print(f"### {field}\n")
    print("| run | faces | seconds | measured error | estimate | uniform level needed (estimate) | faces saved at equal error |")
    print("|---|---|---|---|---|---|---|")
    uniform = []
    for level in range(0, 7):
        faces, wall, error, _ = displace(field, ["--levels", str(level)])
        uniform.append((level, faces, error))
        print(f"| --levels {level} | {faces} | {wall:.3f} | {error:.3g} | | | |")
        sys.stdout.flush()
    for tolerance in TOLERANCES:
        faces, wall, error, d = displace(field, ["--tolerance", str(tolerance)])
        equal = next(((l, f) for l, f, e in uniform if e <= error), None)
        saved = f"{equal[1] / faces:.1f}x (level {equal[0]})" if equal else "beyond level 6"
        met = "" if d["tolerance_met"] else " (not met)"
        print(f"| --tolerance {tolerance:g} | {faces} | {wall:.3f} | {error:.3g} | {d['max_error']:.3g}{met} | "
              f"{d['uniform_levels']} | {saved} |")
        sys.stdout.flush()
    print()
PYTHON
