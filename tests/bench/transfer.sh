#!/usr/bin/env bash
# meshtex-bake's transfer mode (meshtex-bake LOW --from HIGH, a detailed
# mesh baked into a low one's atlas) beside Blender Cycles'
# selected-to-active bake (tests/bench/blender_transfer.py), on spot and
# bunny (../shared/data; MESHES chooses, default "spot bunny").
#
# Inputs, per mesh: LOW is meshtex-atlas's atlas of it (spot's own UVs
# replaced, so both are atlases from meshtex-atlas) with smooth
# area-weighted vertex normals written into the OBJ (meshtex-displace
# --scale 0), so that both tools read the same normals: Blender's OBJ
# importer shades a mesh without normals flat, and its own smooth normals
# are angle-weighted. A solid noise height
#   h = clamp(0.5 + 0.5 fbm(8 p, 4 octaves), 0, 1), p in the unit-cube-normalised bounding box,
# is baked into LOW's atlas (1024 x 1024 float EXR), and HIGH is LOW
# subdivided LEVELS (default 4) Catmull-Clark levels and displaced by h
# about 0.5 with a scale of 2% of LOW's bounding-box diagonal (so by up to
# 1% of it either way). Both are written as OBJ.
#
# Bakes, at each of SIZES (default "1024 4096") texels square: the
# tangent-space normal map (LOW's MikkTSpace frame, OpenGL Y+) and ambient
# occlusion, both tools on THREADS (default 2) threads, a 16-texel margin
# (extend), rays reaching D = 5% of LOW's diagonal both ways along its
# normal (meshtex's default reach, passed to both in object units) and AO
# rays reaching LOW's diagonal. Normal: one ray per texel at its centre
# (meshtex --samples 1; Blender always casts one, from the centre, and
# Cycles shades its hit once). AO: meshtex one sample with AO_RAYS (default
# 64) AO rays from its hit; Cycles AO_RAYS samples, each one AO ray from a
# point jittered about the centre ray's hit within its HIGH triangle.
#
# Timed, medians of RUNS runs (Blender's: of BLENDER_RUNS, default RUNS, at
# the sizes of BLENDER_SIZES, default SIZES; its 4096 bakes take many
# minutes each): meshtex-bake's whole process and its
# report's bake stage, with the report's rays per second and missed
# texels; Blender's whole process (start-up and both OBJ imports included)
# and its bake operator alone. Ratios are Blender's time over meshtex's
# (above 1: meshtex faster), bake beside whole process. Then the agreement
# of the two bakes on the texels Blender's rasteriser covers (a margin-0
# bake through blender_bake.py, non-zero exactly there): the angles between
# the normal maps and the differences of the AO maps
# (meshtex-bench-normal-compare, built with -DMESHTEX_BENCHMARKS=ON), and
# each AO map's error against a converged one (meshtex at REFERENCE_RAYS,
# default 512, AO rays), and meshtex's times at the fewest AO rays (a
# multiple of 8) whose error is within Blender's at AO_RAYS samples: the
# ratio at equal error the benchmark's goal is stated in.
# Until meshtex-bake has --from, its side prints "skipped: meshtex-bake has
# no --from" and Blender's still runs. Prints Markdown; the 4096 rows on
# bunny take minutes.
# Usage: tests/bench/transfer.sh [BUILD_DIR] [RUNS]
set -euo pipefail
build=${1:-build}
runs=${2:-3}
bin=$(cd "$build/bin" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
data=${MESHTEX_SHARED_DATA:-$source_dir/../shared/data}
if [[ ! -d $data/meshes ]]; then
  echo "shared data absent ($data/meshes): the transfer benchmark is skipped."
  exit 0
fi
blender=$(command -v blender || true)
[[ -n $blender ]] || echo "blender not on PATH: the Blender side is skipped."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 - "$bin" "$data" "$work" "$runs" "$blender" "$here" "${SIZES:-1024 4096}" "${MESHES:-spot bunny}" \
  "${LEVELS:-4}" "${THREADS:-2}" "${AO_RAYS:-64}" "${BLENDER_RUNS:-$runs}" "${BLENDER_SIZES:-${SIZES:-1024 4096}}" \
  "${REFERENCE_RAYS:-512}" <<'PYTHON'
import json, os, statistics, subprocess, sys, time

bin, data, work, runs, blender, here, sizes, meshes, levels, threads, ao_rays, blender_runs, blender_sizes, \
    reference_rays = sys.argv[1:15]
runs, levels, ao_rays, blender_runs, reference_rays = int(runs), int(levels), int(ao_rays), int(blender_runs), \
    int(reference_rays)
sizes, meshes, blender_sizes = [int(s) for s in sizes.split()], meshes.split(), [int(s) for s in blender_sizes.split()]
sys.path.insert(0, here)
from process_timing import printed_seconds, timed

SOURCES = {"spot": "spot_triangulated.obj", "bunny": "bunny.obj"}
HEIGHT = "clamp(0.5 + 0.5*fbm(p*8, 4), 0, 1)"
MARGIN = 16
bake = f"{bin}/meshtex-bake"
compare = f"{bin}/meshtex-bench-normal-compare"
has_from = "--from" in subprocess.run([bake, "--help"], capture_output=True, text=True).stdout
if not has_from:
    print("skipped: meshtex-bake has no --from\n")
if not os.path.exists(compare):
    print(f"{compare} not built (-DMESHTEX_BENCHMARKS=ON): the agreement is skipped.\n")

def info(mesh):
    """Faces and bounding-box diagonal, from meshtex-info."""
    lines = timed([f"{bin}/meshtex-info", mesh])[0].splitlines()
    faces = next(int(line.split()[1]) for line in lines if line.startswith("faces "))
    size = next([float(v) for v in line.split()[2:5]] for line in lines if line.startswith("bounds size"))
    return faces, sum(v * v for v in size) ** 0.5

def generate(name):
    """LOW and HIGH OBJ paths, LOW's diagonal and faces, HIGH's faces, and the seconds taken."""
    start = time.perf_counter()
    source = os.path.join(data, "meshes", SOURCES[name])
    atlas, height = f"{work}/{name}-atlas.obj", f"{work}/{name}-height.exr"
    low, high = f"{work}/{name}-low.obj", f"{work}/{name}-high.obj"
    t = ["--threads", threads]
    timed([f"{bin}/meshtex-atlas", "-q", "--replace", source, "-o", atlas, *t])
    timed([bake, "-q", atlas, "--space", "normalised", "--texture", HEIGHT, "--bits", "32", "--size", "1024",
           "--samples", "2", "-o", height, *t])
    timed([f"{bin}/meshtex-displace", "-q", atlas, "--height", height, "--scale", "0", "-o", low, *t])
    low_faces, diagonal = info(low)
    scale = 0.02 * diagonal
    timed([f"{bin}/meshtex-displace", "-q", low, "--height", height, "--levels", str(levels), "--scale",
           f"{scale:.9g}", "--midlevel", "0.5", "-o", high, "--report", f"{work}/displace.json", *t])
    high_faces = json.load(open(f"{work}/displace.json"))["counts"]["faces"]
    return low, high, diagonal, low_faces, high_faces, scale, time.perf_counter() - start

def meshtex_transfer(low, high, kind, size, out, reach, ao_reach, rays=None, repeat=None):
    """Medians of whole-process and bake-stage seconds, rays per second, and missed texels."""
    report = f"{work}/report.json"
    command = [bake, "-q", low, "--from", high, "--map", kind, "-o", out, "--size", str(size), "--samples", "1",
               "--padding", str(MARGIN), "--max-distance", f"{reach:.9g}", "--threads", threads, "--bits", "32",
               "--report", report]
    if kind == "ao":
        command += ["--ao-rays", str(rays or ao_rays), "--ao-distance", f"{ao_reach:.9g}"]
    wholes, stages, rates = [], [], []
    for _ in range(repeat or runs):
        _, whole = timed(command)
        d = json.load(open(report))
        stage = d["stages"].get("bake") or d["stages"]["transfer"]
        wholes.append(whole)
        stages.append(stage["wall_seconds"])
        rates.append(d["transfer"]["rays_per_second"])
    return statistics.median(wholes), statistics.median(stages), statistics.median(rates), \
        d["transfer"]["missed_texels"]

def blender_transfer(low, high, kind, size, out, reach, ao_reach):
    """Medians of Blender's whole-process and bake-operator seconds."""
    samples = 1 if kind == "normal" else ao_rays
    wholes, bakes = [], []
    for _ in range(blender_runs):
        stdout, whole = timed([blender, "-b", "--factory-startup", "--python", f"{here}/blender_transfer.py", "--",
                               low, high, kind, out, str(size), str(samples), threads, str(MARGIN), f"{reach:.9g}",
                               f"{ao_reach:.9g}"])
        wholes.append(whole)
        bakes.append(printed_seconds(stdout))
    return statistics.median(wholes), statistics.median(bakes)

def compared(kind, ours, theirs, mask):
    out, _ = timed([compare, "normal" if kind == "normal" else "scalar", ours, theirs, "--mask", mask])
    return json.loads(out)

def cell(value, form):
    return "skipped" if value is None else format(value, form)

def ratio(theirs, ours):
    return "" if theirs is None or ours is None else f"{theirs / ours:.2f}"

version = subprocess.run([blender, "--version"], capture_output=True, text=True).stdout.split("\n")[0] \
    if blender else "Blender (absent)"
inputs, speed, agreement, ao_error, equal_error = [], [], [], [], []
blender_speed = {}
for name in meshes:
    low, high, diagonal, low_faces, high_faces, scale, seconds = generate(name)
    reach, ao_reach = 0.05 * diagonal, diagonal
    inputs.append(f"| {name} | {low_faces} | {high_faces} | {diagonal:.4g} | {scale / 2:.4g} | {reach:.4g} | "
                  f"{ao_reach:.4g} | {seconds:.1f} |")
    for size in sizes:
        mask = f"{work}/{name}-{size}-covered.exr"
        with_blender = blender and size in blender_sizes
        if with_blender:
            timed([blender, "-b", "--factory-startup", "--python", f"{here}/blender_bake.py", "--", low, mask,
                   str(size), "1", threads, "0"])
        maps = {}
        for kind in ("normal", "ao"):
            ours, theirs = f"{work}/{name}-{size}-{kind}-meshtex.exr", f"{work}/{name}-{size}-{kind}-blender.exr"
            m = meshtex_transfer(low, high, kind, size, ours, reach, ao_reach) if has_from else (None,) * 4
            b = blender_transfer(low, high, kind, size, theirs, reach, ao_reach) if with_blender else (None,) * 2
            if kind == "ao":
                blender_speed[(name, size)] = b
            speed.append(f"| {name} | {kind} | {size} | {cell(m[0], '.3f')} | {cell(m[1], '.3f')} | "
                         f"{cell(m[2] and m[2] / 1e6, '.2f')} | {cell(m[3], 'd')} | {cell(b[0], '.3f')} | "
                         f"{cell(b[1], '.3f')} | {ratio(b[1], m[1])} | {ratio(b[0], m[0])} |")
            print(speed[-1], file=sys.stderr, flush=True)
            maps[kind] = (ours, theirs)
        if has_from and with_blender and os.path.exists(compare):
            n = compared("normal", *maps["normal"], mask)
            a = compared("ao", *maps["ao"], mask)
            agreement.append(f"| {name} | {size} | {n['texels']} | {n['median_degrees']:.3f} | "
                             f"{n['mean_degrees']:.3f} | {n['p95_degrees']:.3f} | {n['max_degrees']:.2f} | "
                             f"{a['rms']:.4f} | {a['max']:.3f} | {a['mean_difference']:+.4f} |")
            # The AO error of each: against a converged bake (meshtex at
            # REFERENCE_RAYS rays), on the same texels.
            reference = f"{work}/{name}-{size}-ao-reference.exr"
            timed([bake, "-q", low, "--from", high, "--map", "ao", "-o", reference, "--size", str(size), "--samples",
                   "1", "--padding", str(MARGIN), "--max-distance", f"{reach:.9g}", "--threads", threads, "--bits",
                   "32", "--ao-rays", str(reference_rays), "--ao-distance", f"{ao_reach:.9g}"])
            ours_error = compared("ao", reference, maps["ao"][0], mask)
            theirs_error = compared("ao", reference, maps["ao"][1], mask)
            ao_error.append(f"| {name} | {size} | {ours_error['texels']} | {ours_error['rms']:.4f} | "
                            f"{ours_error['mean_difference']:+.4f} | {theirs_error['rms']:.4f} | "
                            f"{theirs_error['mean_difference']:+.4f} |")
            # Equal error: the fewest AO rays (a multiple of 8) at which
            # meshtex's map is at most Blender's error at AO_RAYS samples, and
            # meshtex's times there beside Blender's.
            b = blender_speed[(name, size)]
            for rays in range(8, ao_rays + 1, 8):
                candidate = f"{work}/{name}-{size}-ao-{rays}.exr"
                m = meshtex_transfer(low, high, "ao", size, candidate, reach, ao_reach, rays, 1)
                error = compared("ao", reference, candidate, mask)
                if error["rms"] <= theirs_error["rms"]:
                    m = meshtex_transfer(low, high, "ao", size, candidate, reach, ao_reach, rays)
                    equal_error.append(f"| {name} | {size} | {ao_rays} | {theirs_error['rms']:.4f} | {rays} | "
                                       f"{error['rms']:.4f} | {m[1]:.3f} | {m[0]:.3f} | {ratio(b[1], m[1])} | "
                                       f"{ratio(b[0], m[0])} |")
                    break

print(f"### Inputs (HIGH: LOW at {levels} Catmull-Clark levels, displaced by solid noise)\n")
print("| mesh | LOW faces | HIGH faces | LOW diagonal | largest displacement | ray reach (both ways) | AO distance | "
      "generation s |")
print("|---|---|---|---|---|---|---|---|")
print("\n".join(inputs))
print(f"\n### Speed: meshtex-bake --from beside {version} Cycles (selected to active), {threads} threads\n")
print(f"Medians of {runs} runs (Blender: {blender_runs}); margin {MARGIN}; normal: 1 ray per texel; ao: meshtex 1 sample x {ao_rays} AO "
      f"rays, Cycles {ao_rays} samples. Ratios: Blender's time over meshtex's (bake: Blender's bake operator over "
      "meshtex's bake stage).\n")
print("| mesh | map | size | meshtex whole s | meshtex bake s | meshtex Mrays/s | meshtex missed texels | "
      "Blender whole s | Blender bake s | bake ratio (Blender / meshtex) | whole ratio (Blender / meshtex) |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
print("\n".join(speed))
if agreement:
    print("\n### Agreement on the texels Blender covers (meshtex-bench-normal-compare)\n")
    print("Normal: degrees between the two maps' normals; AO: meshtex's value minus Blender's.\n")
    print("| mesh | size | texels | normal median deg | normal mean deg | normal p95 deg | normal max deg | AO RMS | "
          "AO max | AO mean difference |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    print("\n".join(agreement))
if ao_error:
    print(f"\n### AO error against a converged reference (meshtex at {reference_rays} AO rays), {ao_rays} rays each\n")
    print("Over the texels Blender covers; difference: the map's value minus the reference's. The reference is "
          "meshtex's own estimator converged, so a bias of meshtex's own would not show.\n")
    print("| mesh | size | texels | meshtex RMS | meshtex mean difference | Blender RMS | Blender mean difference |")
    print("|---|---|---|---|---|---|---|")
    print("\n".join(ao_error))
if equal_error:
    print(f"\n### AO at equal error: meshtex's fewest rays within Blender's error at {ao_rays} samples\n")
    print(f"Error: RMS against the reference above, over the texels Blender covers; meshtex's times are medians of "
          f"{runs} runs at that ray count, Blender's those of the speed table. Ratios: Blender's time over meshtex's.\n")
    print("| mesh | size | Blender samples | Blender RMS | meshtex AO rays | meshtex RMS | meshtex bake s | "
          "meshtex whole s | bake ratio at equal error | whole ratio at equal error |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    print("\n".join(equal_error))
PYTHON
