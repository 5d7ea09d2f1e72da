#!/usr/bin/env bash
# meshtex-revolve: geometric error against faces and time, for uniform N and
# for --tolerance, on a sphere (a 65-point semicircle polyline, and 9 points
# under --smooth catmull-rom) and a vase (samples/vase.profile, catmull-rom).
# The error is the report's max_distance, measured by the program against the
# true surface of revolution of the (smooth) profile. Then, per tolerance, the
# cheapest uniform setting (N, samples per span) that meets the same error,
# found by search, so the table shows the faces --tolerance saves.
# Uniform samples per span are searched over 1, 2, 4, ..., 128.
# Times are medians of RUNS runs of the whole program (shared, noisy machines:
# compare ratios). Prints Markdown to standard output.
# Usage: tests/bench/revolve.sh [BUILD_DIR] [RUNS]
set -euo pipefail
build=${1:-build}
runs=${2:-5}
bin=$(cd "$build/bin" && pwd)
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 - "$bin/meshtex-revolve" "$source_dir/samples/vase.profile" "$work" "$runs" <<'PYTHON'
import json, math, statistics, subprocess, sys, time

program, vase, work, runs = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])

def semicircle(points):
    lines = []
    for j in range(points):
        a = math.pi * j / (points - 1)
        lines.append(f"{repr(math.sin(a)) if 0 < j < points - 1 else '0'} {repr(-math.cos(a))}")
    return "\n".join(lines) + "\n"

def write(name, text):
    path = f"{work}/{name}"
    with open(path, "w") as f:
        f.write(text)
    return path

sphere65 = write("sphere65.profile", semicircle(65))
sphere9 = write("sphere9.profile", semicircle(9))

def profile_size(path):
    points = []
    for line in open(path):
        line = line.split("#")[0].replace(",", " ").split()
        if line:
            points.append((float(line[0]), float(line[1])))
    heights = [h for _, h in points]
    return max(2 * max(r for r, _ in points), max(heights) - min(heights))

# (name, profile, smoothing flags)
objects = [
    ("sphere, 65-point polyline", sphere65, []),
    ("sphere, 9 points catmull-rom", sphere9, ["--smooth", "catmull-rom"]),
    ("vase, 8 points catmull-rom", vase, ["--smooth", "catmull-rom"]),
]

def run(profile, flags):
    """One run: (report dict, wall seconds)."""
    report = f"{work}/report.json"
    command = [program, "-q", profile, "-o", f"{work}/out.ply", "--report", report] + flags
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(command)}: {done.stderr.strip()}")
    with open(report) as f:
        return json.load(f), wall

def timed(profile, flags):
    walls = []
    for _ in range(runs):
        report, wall = run(profile, flags)
        walls.append(wall)
    return report, statistics.median(walls)

def error_of(profile, flags):
    report, _ = run(profile, flags)
    return report["revolve"]["max_distance"], report["counts"]["faces"]

def cheapest_uniform(profile, smooth, target):
    """The uniform (N, samples per span) with the fewest faces meeting target."""
    best = None
    for samples in ([1, 2, 4, 8, 16, 32, 64, 128] if smooth else [None]):
        extra = smooth + (["--samples-per-span", str(samples)] if samples else [])
        def error(n):
            return error_of(profile, ["--segments", str(n)] + extra)
        high = 8
        while error(high)[0] > target and high < 8192:
            high *= 2
        if error(high)[0] > target:
            continue   # this sampling never meets the target: its profile error alone is larger
        low = 3       # error(low - 1) > target is not known; search [3, high]
        while low < high:
            middle = (low + high) // 2
            if error(middle)[0] <= target:
                high = middle
            else:
                low = middle + 1
        faces = error(low)[1]
        if best is None or faces < best[2]:
            best = (low, samples, faces)
    return best

print(f"meshtex-revolve: faces, measured distance to the true surface and wall time (median of {runs} runs);")
print("tolerances are relative to the object's size (its largest extent).")
print()
print("| object | mode | segments | rings | faces | max_distance | / size | wall ms |")
print("|---|---|---|---|---|---|---|---|")
savings = []
for name, profile, smooth in objects:
    size = profile_size(profile)
    rows = [(f"uniform N={n}", ["--segments", str(n)]) for n in (8, 16, 32, 64, 128)]
    rows += [(f"--tolerance {t:g} x size", ["--tolerance", repr(t * size)]) for t in (1e-2, 1e-3, 1e-4)]
    for mode, flags in rows:
        report, wall = timed(profile, flags + smooth)
        r = report["revolve"]
        print(f"| {name} | {mode} | {r['segments']} | {r['profile_points']} | {report['counts']['faces']} "
              f"| {r['max_distance']:.3g} | {r['max_distance'] / size:.3g} | {wall * 1000:.1f} |")
        if flags[0] == "--tolerance":
            savings.append((name, profile, smooth, float(flags[1]), size, report["counts"]["faces"]))

print()
print("Faces --tolerance T needs, against the cheapest uniform setting whose measured distance meets the same T:")
print()
print("| object | T / size | --tolerance faces | uniform N | uniform samples per span | uniform faces | faces saved |")
print("|---|---|---|---|---|---|---|")
for name, profile, smooth, tolerance, size, faces in savings:
    best = cheapest_uniform(profile, smooth, tolerance)
    if best is None:
        print(f"| {name} | {tolerance / size:g} | {faces} | none found | | | |")
        continue
    n, samples, uniform_faces = best
    saved = 1 - faces / uniform_faces
    print(f"| {name} | {tolerance / size:g} | {faces} | {n} | {samples if samples else '-'} | {uniform_faces} "
          f"| {saved * 100:.0f} % |")
PYTHON
