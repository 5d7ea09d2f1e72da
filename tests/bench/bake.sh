#!/usr/bin/env bash
# meshtex-bake in two parts, on spot_triangulated.obj (../shared/data; the
# repository's samples/cube.obj without it).
#
# 1. Samples and sizes: regular 1x1, 2x2 and 4x4 samples per texel at 512 to
#    4096 texels square, on one and two threads, the built-in marble (6
#    Perlin turbulence octaves and a sin). The error is the PSNR
#    (meshtex-diff, whole image: charts, gutters and fill) of a float EXR
#    bake against a reference bake of REF x REF samples at the same size
#    (default 8; covered texels are compared with the same surface points,
#    so this isolates the sampling error). Times: the report's "bake" stage
#    (wall) and the whole process, medians of RUNS runs; texels per second
#    count covered and gutter texels, evaluations per second every texture
#    evaluation; the output size is the EXR's.
#
# 2. Beside Blender (when `blender` is on PATH): Cycles' EMIT bake
#    (tests/bench/blender_bake.py) against meshtex-bake, both on 2 threads
#    at BLENDER_SIZE (default 512) with a 16-texel margin. Blender cannot
#    bake meshtex's marble: its noise (Jenkins-hashed Perlin, rescaled) is
#    not Perlin's reference permutation, so the turbulence differs. Both
#    bake instead the same function written with sines, which each can
#    express exactly (meshtex: a --texture expression; Blender: Math nodes
#    on the object-space position), a marble-like
#      0.5 + 0.5 sin(6x + 2 sum_k |sin(k (3y + 1.7z) + phase_k)| / k), k = 1, 2, 4, 8.
#    Each tool is measured against its own supersampled reference (meshtex
#    16x16 regular samples, Blender 1024 samples), because the two fill
#    gutters and empty texels differently, and both against one common
#    reference on the texels Blender covers (meshtex's 16x16 box average;
#    Cycles converges to its own pixel-filtered value instead, so it levels
#    off there); the PSNR of one reference against the other on those
#    texels is printed to show the function is the same. meshtex sweeps N x N samples,
#    Blender its sample count; at equal PSNR (log-time interpolated between
#    the measured points) the ratio is Blender's time over meshtex's, for
#    the bake alone (Blender's bake operator, meshtex's bake stage) and the
#    whole process. Medians of RUNS runs.
# Prints Markdown. The 4096 rows take minutes; pass sizes to choose.
# Usage: tests/bench/bake.sh [BUILD_DIR] [RUNS] [REF] [SIZES...]
set -euo pipefail
build=${1:-build}
runs=${2:-3}
ref=${3:-8}
shift 3 2>/dev/null || shift $#
sizes=${*:-512 1024 2048 4096}
bin=$(cd "$build/bin" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
data=${MESHTEX_SHARED_DATA:-$source_dir/../shared/data}
mesh=$data/meshes/spot_triangulated.obj
if [[ ! -f $mesh ]]; then
  echo "$mesh not found: baking samples/cube.obj instead, and no Blender comparison."
  mesh=$source_dir/samples/cube.obj
fi
blender=$(command -v blender || true)
[[ -n $blender ]] || echo "blender not on PATH: the Blender comparison is skipped."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 - "$bin" "$mesh" "$work" "$runs" "$ref" "$blender" "$here" "${BLENDER_SIZE:-512}" $sizes <<'PYTHON'
import json, math, os, statistics, subprocess, sys

bin, mesh, work, runs, ref, blender, here, blender_size = sys.argv[1:9]
runs, ref, blender_size = int(runs), int(ref), int(blender_size)
sizes = [int(s) for s in sys.argv[9:]]
if not mesh.endswith("spot_triangulated.obj"):
    blender = ""
SINE_MARBLE = ("0.5 + 0.5*sin(6*x + 2*(abs(sin(3*y + 1.7*z)) + abs(sin(6*y + 3.4*z + 1))/2"
               " + abs(sin(12*y + 6.8*z + 2))/4 + abs(sin(24*y + 13.6*z + 3))/8))")

sys.path.insert(0, here)
from process_timing import printed_seconds, timed

def bake(size, samples, threads, out, texture=None):
    """Median bake-stage and whole-process seconds, and the report's bake section."""
    report = os.path.join(work, "r.json")
    stages, wholes = [], []
    for _ in range(runs):
        _, whole = timed([f"{bin}/meshtex-bake", "-q", mesh, "--size", str(size), "--samples", str(samples),
                          "--threads", str(threads), "--bits", "32", "-o", out, "--report", report,
                          *(["--texture", texture] if texture else [])])
        d = json.load(open(report))
        stages.append(d["stages"]["bake"]["wall_seconds"])
        wholes.append(whole)
    return statistics.median(stages), statistics.median(wholes), d["bake"]

def psnr(a, b):
    report = os.path.join(work, "d.json")
    subprocess.run([f"{bin}/meshtex-diff", a, b, "--report", report], stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    return json.load(open(report))["diff"]["psnr"]

def db_text(db):
    return "inf" if db > 1e100 else f"{db:.1f}"

print(f"### Samples and sizes: meshtex-bake on {os.path.basename(mesh)}, default marble\n")
print(f"PSNR against {ref}x{ref} samples; medians of {runs} runs\n")
print("| size | samples | threads | bake s | whole s | PSNR dB | output kB | Mtexel/s | Meval/s | error estimate |")
print("|---|---|---|---|---|---|---|---|---|---|")
saved_runs = runs
for size in sizes:
    reference = os.path.join(work, f"ref{size}.exr")
    runs = 1
    bake(size, ref, 2, reference)
    runs = saved_runs
    for samples in (1, 2, 4):
        out = os.path.join(work, f"b{size}_{samples}.exr")
        for threads in (1, 2):
            t, whole, stats = bake(size, samples, threads, out)
            texels = stats["covered_texels"] + stats["gutter_texels"]
            print(f"| {size} | {samples}x{samples} | {threads} | {t:.3f} | {whole:.3f} | {db_text(psnr(out, reference))} | "
                  f"{os.path.getsize(out) // 1000} | {texels / t / 1e6:.2f} | {stats['evaluations'] / t / 1e6:.2f} | "
                  f"{stats['error_estimate']:.2g} |", flush=True)

if not blender:
    sys.exit(0)

def blender_bake(samples, out, repeats):
    bakes, wholes = [], []
    for _ in range(repeats):
        stdout, whole = timed([blender, "-b", "--factory-startup", "--python", f"{here}/blender_bake.py", "--", mesh,
                               out, str(blender_size), str(samples), "2"])
        bakes.append(printed_seconds(stdout))
        wholes.append(whole)
    return statistics.median(bakes), statistics.median(wholes)

def equal_psnr_time(points, target):
    """log-linear interpolation of (PSNR, seconds) points at `target` dB, or None outside them."""
    points = sorted(points)
    for (d0, t0), (d1, t1) in zip(points, points[1:]):
        if d0 <= target <= d1 and d1 > d0:
            f = (target - d0) / (d1 - d0)
            return math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0)))
    return None

version = subprocess.run([blender, "--version"], capture_output=True, text=True).stdout.split("\n")[0]
n = blender_size
print(f"\n### Beside {version} Cycles (EMIT bake), the sine marble, {n}x{n}, 2 threads\n")
print("Each tool against its own supersampled reference (meshtex 16x16 regular samples, Blender 1024 jittered "
      "samples): Blender cannot bake meshtex's Perlin marble (its noise hashes differently), so both bake a "
      f"marble-like function of sines each expresses exactly: `{SINE_MARBLE}`. Medians of {runs} runs.\n")
ours_ref, theirs_ref = os.path.join(work, "mref.exr"), os.path.join(work, "bref.exr")
runs = 1
bake(n, 16, 2, ours_ref, SINE_MARBLE)
runs = saved_runs
blender_bake(1024, theirs_ref, 1)
# The common measure: the texels Blender covers (a margin-0 bake is non-zero
# exactly there), each image's first channel zeroed elsewhere, against
# meshtex's 16x16 box-filtered reference zeroed the same way.
oiiotool = subprocess.run(["sh", "-c", "command -v oiiotool"], capture_output=True, text=True).stdout.strip()
mask = os.path.join(work, "mask.exr")
common_ref = os.path.join(work, "common-ref.exr")
if oiiotool:
    stdout, _ = timed([blender, "-b", "--factory-startup", "--python", f"{here}/blender_bake.py", "--", mesh,
                       os.path.join(work, "covered.exr"), str(n), "1", "2", "0"])
    subprocess.run([oiiotool, os.path.join(work, "covered.exr"), "--ch", "R", "--mulc", "1e6", "--clamp:min=0:max=1",
                    "-o", mask], check=True, capture_output=True)

def masked(image):
    """image's first channel on Blender's covered texels, 0 elsewhere."""
    out = image.replace(".exr", "-masked.exr")
    subprocess.run([oiiotool, image, "--ch", "0", mask, "--mul", "-o", out], check=True, capture_output=True)
    return out

def common_psnr(image):
    return psnr(common_ref, masked(image)) if oiiotool else float("nan")

if oiiotool:
    subprocess.run([oiiotool, ours_ref, mask, "--mul", "-o", common_ref], check=True, capture_output=True)
    print("Covered texels (Blender's margin-0 bake): meshtex's reference against Blender's "
          f"{psnr(masked(ours_ref), masked(theirs_ref)):.1f} dB, so both bake the same function.\n")
print("Own: PSNR against the tool's own reference, whole image. Common: PSNR on the texels Blender covers (others "
      "zeroed in both) against meshtex's 16x16 box-filtered reference, the texel's average. Cycles' samples "
      "converge to its own pixel-filtered texel value, not the texel's box average, "
      "so against the common reference it levels off, whatever its sample count.\n")
print("| tool | samples per texel | bake s | whole s | own PSNR dB | common PSNR dB |")
print("|---|---|---|---|---|---|")
ours_points, theirs_points = [], []
for samples in (1, 2, 3, 4, 6):
    out = os.path.join(work, f"m{samples}.exr")
    t, whole, _ = bake(n, samples, 2, out, SINE_MARBLE)
    db, common = psnr(out, ours_ref), common_psnr(out)
    ours_points.append((db, t, whole, common))
    print(f"| meshtex-bake | {samples}x{samples} | {t:.3f} | {whole:.3f} | {db_text(db)} | {common:.1f} |", flush=True)
for samples in (1, 4, 16, 64, 256):
    out = os.path.join(work, f"c{samples}.exr")
    t, whole = blender_bake(samples, out, runs)
    db, common = psnr(out, theirs_ref), common_psnr(out)
    theirs_points.append((db, t, whole, common))
    print(f"| Blender Cycles | {samples} | {t:.3f} | {whole:.3f} | {db_text(db)} | {common:.1f} |", flush=True)

print("\nAt equal own PSNR (each against its own reference; log-time interpolation between measured points):\n")
print("| PSNR dB | meshtex bake s | Blender bake s | ratio (Blender / meshtex) | meshtex whole s | Blender whole s "
      "| whole ratio |")
print("|---|---|---|---|---|---|---|")
finite = lambda points, k: [(p[0], p[k]) for p in points if p[0] < 1e100]
for target in (30, 35, 40, 45, 50, 55):
    ours_t = equal_psnr_time(finite(ours_points, 1), target)
    theirs_t = equal_psnr_time(finite(theirs_points, 1), target)
    ours_w = equal_psnr_time(finite(ours_points, 2), target)
    theirs_w = equal_psnr_time(finite(theirs_points, 2), target)
    if ours_t and theirs_t:
        print(f"| {target} | {ours_t:.3f} | {theirs_t:.3f} | {theirs_t / ours_t:.1f} | {ours_w:.3f} | {theirs_w:.3f} | "
              f"{theirs_w / ours_w:.1f} |")
    else:
        print(f"| {target} | {ours_t or 0:.3f} | {theirs_t or 0:.3f} | outside one tool's measured range | | | |")

# Against the common reference Blender levels off: compare its cheapest run
# with the meshtex time that reaches the same common PSNR.
if oiiotool:
    cheapest = min(theirs_points, key=lambda p: p[1])
    ours_common = [(p[3], p[1]) for p in ours_points]
    ours_common_whole = [(p[3], p[2]) for p in ours_points]
    t = equal_psnr_time(ours_common, cheapest[3])
    w = equal_psnr_time(ours_common_whole, cheapest[3])
    print(f"\nAt equal common PSNR ({cheapest[3]:.1f} dB, Blender's cheapest run, 1 sample): ", end="")
    if t:
        print(f"meshtex bake {t:.3f} s against Blender's {cheapest[1]:.3f} s, ratio (Blender / meshtex) "
              f"{cheapest[1] / t:.1f}; whole process {w:.3f} s against {cheapest[2]:.3f} s, ratio {cheapest[2] / w:.1f}.")
    else:
        print("outside meshtex's measured range.")
PYTHON
