#!/usr/bin/env bash
# meshtex-bake: error against time for regular 1x1, 2x2 and 4x4 samples per
# texel at 512 to 4096 texels square, on one and two threads. The error is
# the PSNR (meshtex-diff, whole image: charts, gutters and fill) of a float
# EXR bake against a reference bake of REF x REF samples at the same size
# (default 8; covered texels are compared with the same surface points, so
# this isolates the sampling error). Time is the report's "bake" stage
# (wall), median of RUNS runs; texels per second count covered and gutter
# texels, evaluations per second every texture evaluation (each an 8-call
# marble: 6 turbulence octaves and a sin). Peer: none installed bakes solid
# textures (Blender is not in Debian 12's default set; add it to the table
# by hand where present). Prints Markdown. The 4096 rows take minutes; pass
# sizes to choose.
# Usage: tests/bench/bake.sh [BUILD_DIR] [RUNS] [REF] [SIZES...]
set -euo pipefail
build=${1:-build}
runs=${2:-3}
ref=${3:-8}
shift 3 2>/dev/null || shift $#
sizes=${*:-512 1024 2048 4096}
bin=$(cd "$build/bin" && pwd)
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
mesh=$source_dir/../shared/data/meshes/spot_triangulated.obj
[ -f "$mesh" ] || mesh=$source_dir/samples/cube.obj
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 - "$bin" "$mesh" "$work" "$runs" "$ref" $sizes <<'PYTHON'
import json, os, statistics, subprocess, sys

bin, mesh, work, runs, ref = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5])
sizes = [int(s) for s in sys.argv[6:]]

def bake(size, samples, threads, out):
    report = os.path.join(work, "r.json")
    subprocess.run([f"{bin}/meshtex-bake", mesh, "--size", str(size), "--samples", str(samples), "--threads",
                    str(threads), "--bits", "32", "-o", out, "--report", report], check=True)
    d = json.load(open(report))
    return d["stages"]["bake"]["wall_seconds"], d["bake"]

def psnr(a, b):
    report = os.path.join(work, "d.json")
    subprocess.run([f"{bin}/meshtex-diff", a, b, "--report", report], stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    return json.load(open(report))["diff"]["psnr"]

print(f"meshtex-bake on {os.path.basename(mesh)}, default marble, PSNR against {ref}x{ref} samples; "
      f"median of {runs} runs\n")
print("| size | samples | threads | bake s | PSNR dB | Mtexel/s | Meval/s | error estimate |")
print("|---|---|---|---|---|---|---|---|")
for size in sizes:
    reference = os.path.join(work, f"ref{size}.exr")
    bake(size, ref, 2, reference)
    for samples in (1, 2, 4):
        out = os.path.join(work, f"b{size}_{samples}.exr")
        for threads in (1, 2):
            times = []
            for _ in range(runs):
                t, stats = bake(size, samples, threads, out)
                times.append(t)
            t = statistics.median(times)
            texels = stats["covered_texels"] + stats["gutter_texels"]
            db = psnr(out, reference)
            db = "inf" if db > 1e100 else f"{db:.1f}"
            print(f"| {size} | {samples}x{samples} | {threads} | {t:.3f} | {db} | {texels / t / 1e6:.2f} | "
                  f"{stats['evaluations'] / t / 1e6:.2f} | {stats['error_estimate']:.2g} |", flush=True)
PYTHON
