#!/usr/bin/env bash
# meshtex-subdivide beside CGAL's Subdivision_method_3, OpenMesh's uniform
# subdividers and (when `blender` is on PATH) Blender's Subdivision Surface
# modifier, on the bunny (closed), the teapot (open: 8 boundary loops) and
# catmark_cube_creases1 (semi-sharp creases, which only meshtex and Blender's
# OSD read -- but Blender's OBJ importer drops them).
# Per mesh and level: faces, seconds, time ratio and distance between the
# results. Then speed against error: for each uniform level and each
# --tolerance of a sweep, faces, seconds and the distance to the limit
# surface / bbox diagonal, measured the same way for both (each facet
# against Far's exact limit at its edge midpoints and centre:
# meshtex-bench-limit-distance for the uniform levels, the report's
# measured max_distance for --tolerance), with the faces of the uniform
# level the tolerance would need.
# Times, medians of RUNS runs at every level: meshtex-subdivide is the whole
# program run (read, subdivide, write OBJ); meshtex / CGAL / OpenMesh "in
# process" are the subdivision call alone inside
# meshtex-bench-subdivide-peers (median of 3); Blender's modifier apply
# (timed inside Blender) and its whole import-subdivide-export process,
# RUNS processes each. Like is compared with like: plain subdivision with
# plain (Blender use_limit_surface off), the limit surface with meshtex
# --limit (Blender use_limit_surface on, quality 3); in-process and Blender
# apply against the meshtex library call, whole runs against the whole
# meshtex-subdivide run. Every ratio is peer time / meshtex time (above 1:
# meshtex faster). Every tool uses the EDGE_ONLY boundary rule (meshtex
# --boundary edge, Blender's default boundary_smooth ALL); OpenMesh's
# Catmull-Clark boundary rule differs ((4V + a + b) / 6, not (6V + a + b) /
# 8). CGAL and OpenMesh have no limit evaluation: limit rows are meshtex and
# Blender only.
# Last, meshtex-bench-subdivide-corners: the pulled-corner cube of issue 21
# and its Loop case, the pulled-vertex octahedron, before and after
# splitting faces near extraordinary vertices.
# Prints Markdown to standard output; takes about 10 minutes on 2 cores.
# MAX_LEVEL (environment) caps the levels, e.g. MAX_LEVEL=1 for a smoke run;
# BLENDER_RUNS (default RUNS) the Blender processes per level (its limit
# surface takes half a minute a run on a loaded machine).
# Usage: tests/bench/subdivide.sh [BUILD_DIR] [RUNS]
set -euo pipefail
build=${1:-build}
runs=${2:-3}
bin=$(cd "$build/bin" && pwd)
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
data=${MESHTEX_SHARED_DATA:-$source_dir/../shared/data}
if [[ ! -f $data/meshes/bunny.obj ]]; then
  echo "$data/meshes not found: subdivide benchmark skipped (set MESHTEX_SHARED_DATA)."
  exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
blender=$(command -v blender || true)

python3 - "$bin" "$data" "$work" "$runs" "$blender" <<'PYTHON'
import json, os, statistics, subprocess, sys, time

bin, data, work, runs, blender = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5]

# (label, path, scheme, levels)
cases = [
    ("bunny", f"{data}/meshes/bunny.obj", "catmull-clark", [1, 2, 3]),
    ("bunny", f"{data}/meshes/bunny.obj", "loop", [1, 2, 3]),
    ("teapot", f"{data}/meshes/teapot.obj", "catmull-clark", [1, 2, 3, 4]),
    ("cube_creases1", f"{data}/osd-shapes/catmark_cube_creases1.obj", "catmull-clark", [1, 2, 3, 4]),
]
max_level = int(os.environ.get("MAX_LEVEL", "10"))
blender_runs_count = int(os.environ.get("BLENDER_RUNS", str(runs)))
cases = [(label, path, scheme, [l for l in levels if l <= max_level]) for label, path, scheme, levels in cases]

# Blender: import, Subdivision Surface (levels N, limit surface on or off,
# defaults otherwise), apply, export. Prints "apply S" (the modifier apply alone).
BLENDER_SCRIPT = """
import sys, time, bpy
source, target, levels, limit = sys.argv[sys.argv.index('--') + 1:]
bpy.ops.object.select_all(action='SELECT')
bpy.ops.object.delete()
bpy.ops.wm.obj_import(filepath=source, forward_axis='Y', up_axis='Z')
obj = bpy.context.selected_objects[0]
bpy.context.view_layer.objects.active = obj
mod = obj.modifiers.new('subsurf', 'SUBSURF')
mod.levels = mod.render_levels = int(levels)
mod.boundary_smooth = 'ALL'
mod.use_limit_surface = limit == 'limit'
start = time.perf_counter()
bpy.ops.object.modifier_apply(modifier=mod.name)
print('apply %.6f' % (time.perf_counter() - start))
bpy.ops.wm.obj_export(filepath=target, forward_axis='Y', up_axis='Z', export_uv=False, export_normals=False,
                      export_materials=False)
"""

def run(command):
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(command)}: {done.stderr.strip()}")
    return done.stdout, wall

def subdivide(path, scheme, level, output, extra=()):
    report = f"{work}/report.json"
    _, wall = run([f"{bin}/meshtex-subdivide", "-q", path, "-o", output, "--scheme", scheme, "--levels",
                   str(level), "--boundary", "edge", "--report", report, *extra])
    with open(report) as f:
        return json.load(f)["counts"]["faces"], wall

def ratio(seconds, reference):
    return f"{seconds / reference:.2f}" if reference > 0 else "-"

if blender:
    version = subprocess.run([blender, "--version"], capture_output=True, text=True).stdout.split("\n")[0]
    print(f"{version}: Subdivision Surface modifier, quality 3; limit surface off beside plain subdivision, "
          f"on beside --limit; {blender_runs_count} processes per level.\n")
else:
    print("blender not on PATH: Blender rows skipped.\n")

TOLERANCES = [3e-3, 1e-3, 3e-4]

def uniform_distance(path, scheme, level, limit):
    out, _ = run([f"{bin}/meshtex-bench-limit-distance", path, scheme, str(level), *(["limit"] if limit else [])])
    return float(out.split()[1])

def tolerance_run(path, scheme, tolerance):
    report = f"{work}/tolerance.json"
    walls = []
    for _ in range(runs):
        _, wall = run([f"{bin}/meshtex-subdivide", "-q", path, "-o", f"{work}/tolerance.obj", "--scheme", scheme,
                       "--boundary", "edge", "--tolerance", str(tolerance), "--tolerance-relative",
                       "--report", report])
        walls.append(wall)
    with open(report) as f:
        d = json.load(f)
    s = d["subdivide"]
    return d["counts"]["faces"], statistics.median(walls), s["max_distance"] / s["tolerance"] * tolerance, s

def blender_runs(path, level, limit, exported):
    """Median apply and whole-process seconds over RUNS Blender processes."""
    applies, wholes = [], []
    for _ in range(blender_runs_count):
        out, whole = run([blender, "-b", "--factory-startup", "--python-expr", BLENDER_SCRIPT, "--", path,
                          exported, str(level), "limit" if limit else "plain"])
        applies.append(float(next(l.split()[1] for l in out.splitlines() if l.startswith("apply "))))
        wholes.append(whole)
    return statistics.median(applies), statistics.median(wholes)

limit_rows = []
for label, path, scheme, levels in cases:
    print(f"### {label}, {scheme}\n")
    print("| tool | levels | surface | faces | seconds | ratio (peer / meshtex) | distance | to limit |")
    print("|---|---|---|---|---|---|---|---|")
    for level in levels:
        uniform, limit = f"{work}/uniform.obj", f"{work}/limit.obj"
        walls = []
        for _ in range(runs):
            faces, wall = subdivide(path, scheme, level, uniform)
            walls.append(wall)
        whole = statistics.median(walls)
        limit_walls = []
        for _ in range(runs):
            _, wall = subdivide(path, scheme, level, limit, ["--limit"])
            limit_walls.append(wall)
        limit_whole = statistics.median(limit_walls)
        limit_rows.append((label, path, scheme, level, faces, whole, limit_whole))

        others, blender_times = [], {}
        if blender and scheme == "catmull-clark":
            for surface in ("plain", "limit"):
                exported = f"{work}/blender-{surface}.obj"
                blender_times[surface] = blender_runs(path, level, surface == "limit", exported)
                others.append(f"Blender {surface}={exported}")
        out, _ = run([f"{bin}/meshtex-bench-subdivide-peers", path, str(level), scheme, f"{work}/peers", *others])
        rows = {line.split("\t")[0]: line.split("\t") for line in out.splitlines()}
        library, limit_library = float(rows["meshtex"][1]), float(rows["meshtex --limit"][1])
        print(f"| meshtex-subdivide (whole run) | {level} | plain | {faces} | {whole:.3f} | 1.00 | reference | |")
        for tool, (_, seconds, _, tool_faces, distance, to_limit) in rows.items():
            surface = "limit" if "limit" in tool else "plain"
            if tool.startswith("Blender"):
                apply, blender_whole = blender_times[surface]
                reference, whole_reference = (limit_library, limit_whole) if surface == "limit" else (library, whole)
                print(f"| Blender apply | {level} | {surface} | {tool_faces} | {apply:.3f} | "
                      f"{ratio(apply, reference)} | {distance} | {to_limit} |")
                print(f"| Blender (whole run) | {level} | {surface} | {tool_faces} | {blender_whole:.3f} | "
                      f"{ratio(blender_whole, whole_reference)} | | |")
            elif tool == "meshtex --limit":
                print(f"| meshtex-subdivide --limit (whole run) | {level} | limit | {tool_faces} | "
                      f"{limit_whole:.3f} | 1.00 | | |")
                print(f"| meshtex --limit in process | {level} | limit | {tool_faces} | {float(seconds):.3f} | "
                      f"1.00 | {distance} | {to_limit} |")
            else:
                print(f"| {tool} in process | {level} | plain | {tool_faces} | {float(seconds):.3f} | "
                      f"{ratio(float(seconds), library)} | {distance} | {to_limit} |")
        sys.stdout.flush()
    print()

print("### Speed against error: uniform levels and --tolerance\n")
print("distance to the limit surface / bbox diagonal, each facet against Far's exact limit at its edge")
print("midpoints and centre; seconds are whole meshtex-subdivide runs (median)\n")
print("| mesh | scheme | run | faces | seconds | distance | uniform level needed | its faces | faces saved |")
print("|---|---|---|---|---|---|---|---|---|")
shapes = []
for label, path, scheme, level, faces, whole, limit_whole in limit_rows:
    if (label, path, scheme) not in shapes:
        shapes.append((label, path, scheme))
    print(f"| {label} | {scheme} | --levels {level} | {faces} | {whole:.3f} | "
          f"{uniform_distance(path, scheme, level, False):.3g} | | | |")
    print(f"| {label} | {scheme} | --levels {level} --limit | {faces} | {limit_whole:.3f} | "
          f"{uniform_distance(path, scheme, level, True):.3g} | | | |")
    sys.stdout.flush()
for label, path, scheme in shapes:
    for tolerance in TOLERANCES:
        faces, wall, distance, s = tolerance_run(path, scheme, tolerance)
        met = "" if s["tolerance_met"] else " (not met)"
        print(f"| {label} | {scheme} | --tolerance {tolerance:g} | {faces} | {wall:.3f} | {distance:.3g}{met} | "
              f"{s['uniform_levels']} | {s['uniform_faces']} | {s['uniform_faces'] / faces:.1f}x |")
        sys.stdout.flush()
PYTHON

# Near extraordinary vertices (issue 21): the pulled-corner cube and the
# pulled-vertex octahedron (Loop) before and after faces were split into
# cells, in process, CPU seconds on one thread.
echo
echo "### --tolerance near extraordinary vertices: the pulled-corner cube and octahedron"
echo
"$bin/meshtex-bench-subdivide-corners" "$runs"
