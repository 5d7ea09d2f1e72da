#!/usr/bin/env bash
# meshtex-atlas beside xatlas and Blender's Smart UV Project on bunny, spot,
# kitten and teapot (../shared/data/meshes, their UVs stripped so that every
# tool starts from positions and faces alone). Per mesh and tool: the
# unwrap time and, measured by one tool on every output OBJ
# (meshtex-bench-atlas-metrics, tests/bench/atlas_metrics.cpp): charts
# (UV-connected components), utilisation (covered texel centres of a
# RESOLUTION-square atlas), Sander's L2 and L-infinity stretch, flipped
# faces and overlapping texels.
#
# Tools and settings (RESOLUTION 1024, PADDING 4 texels):
#   meshtex-atlas --resolution R --padding P; time: its --report stages
#     other than read and write (the whole run when it reports none),
#     median of RUNS. Skipped with a message until BUILD_DIR/bin/meshtex-atlas
#     exists (MESHTEX_ATLAS=PATH runs another build's).
#   xatlas: the npm package xatlas-web 0.1.0, a WebAssembly build run by
#     Node (tests/bench/atlas_xatlas.mjs), installed at run time into
#     BUILD_DIR/bench-peers (never committed; needs npm and network once).
#     It is slower than native xatlas, and takes xatlas' default options
#     only (resolution and texel density chosen by xatlas, about 1024
#     square; no padding option); time: AddMesh + Generate, one run, given
#     up after XATLAS_TIMEOUT seconds (default 300: kitten's 106k faces
#     take longer than that in this build).
#   Blender (when `blender` is on PATH): Smart UV Project, angle limit 66,
#     island margin P / R of the UV square (tests/bench/blender_smart_uv.py);
#     time: the operator call alone, one run.
# Prints Markdown to standard output; takes about 6 minutes on 2 cores,
# mostly xatlas-web (5 of them waiting for kitten).
# Usage: tests/bench/atlas.sh [BUILD_DIR] [RUNS]
set -euo pipefail
build=${1:-build}
runs=${2:-3}
bin=$(cd "$build/bin" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
data=${MESHTEX_SHARED_DATA:-$source_dir/../shared/data}
if [[ ! -d $data/meshes ]]; then
  echo "$data/meshes not found: atlas benchmark skipped (set MESHTEX_SHARED_DATA)."
  exit 0
fi
if [[ ! -x $bin/meshtex-bench-atlas-metrics ]]; then
  echo "$bin/meshtex-bench-atlas-metrics not built: atlas benchmark skipped."
  exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

meshtex_atlas=${MESHTEX_ATLAS:-$bin/meshtex-atlas}
if [[ ! -x $meshtex_atlas ]]; then
  echo "$meshtex_atlas not built yet: meshtex-atlas rows skipped."
  meshtex_atlas=""
fi
peers=$(cd "$build" && pwd)/bench-peers
xatlas_modules=""
if command -v node >/dev/null && command -v npm >/dev/null; then
  if [[ ! -f $peers/node_modules/xatlas-web/dist/xatlas-web.wasm ]]; then
    mkdir -p "$peers"
    npm install --silent --no-audit --no-fund --prefix "$peers" xatlas-web@0.1.0 >/dev/null 2>&1 || true
  fi
  if [[ -f $peers/node_modules/xatlas-web/dist/xatlas-web.wasm ]]; then
    xatlas_modules=$peers/node_modules
  else
    echo "npm could not install xatlas-web: xatlas rows skipped."
  fi
else
  echo "node or npm not on PATH: xatlas rows skipped."
fi
blender=$(command -v blender || true)
[[ -n $blender ]] || echo "blender not on PATH: Blender rows skipped."
echo

python3 - "$bin" "$data" "$work" "$runs" "$meshtex_atlas" "$xatlas_modules" "$blender" "$here" \
  "${XATLAS_TIMEOUT:-300}" <<'PYTHON'
import json, statistics, subprocess, sys, time

bin, data, work, runs, ours, xatlas, blender, here, xatlas_timeout = sys.argv[1:10]
runs, xatlas_timeout = int(runs), float(xatlas_timeout)
RESOLUTION, PADDING = 1024, 4
MESHES = [("bunny", "bunny.obj"), ("spot", "spot_triangulated.obj"), ("kitten", "kitten.obj"),
          ("teapot", "teapot.obj")]

def run(command, timeout=None):
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        raise RuntimeError(f"exit {done.returncode}: {(done.stderr.strip() or done.stdout.strip())[-200:]}")
    return done.stdout, wall

def strip_uvs(source, target):
    """Positions and faces only: no tool starts from the mesh's own UVs or normals."""
    out = []
    for line in open(source):
        if line.startswith("v "):
            out.append(line)
        elif line.startswith("f "):
            out.append("f " + " ".join(c.split("/")[0] for c in line.split()[1:]) + "\n")
    open(target, "w").write("".join(out))

def seconds_line(stdout):
    return float(next(l.split()[1] for l in stdout.splitlines() if l.startswith("seconds ")))

def meshtex_atlas(source, target):
    report = f"{work}/atlas.json"
    times = []
    for _ in range(runs):
        _, wall = run([ours, "-q", source, "-o", target, "--resolution", str(RESOLUTION), "--padding",
                       str(PADDING), "--report", report])
        with open(report) as f:
            stages = json.load(f).get("stages", {})
        unwrap = [s["wall_seconds"] for name, s in stages.items() if name not in ("read", "write")]
        times.append(sum(unwrap) if unwrap else wall)
    return statistics.median(times)

def xatlas_web(source, target):
    out, _ = run(["node", f"{here}/atlas_xatlas.mjs", xatlas, source, target], timeout=xatlas_timeout)
    return seconds_line(out)

def smart_uv(source, target):
    out, _ = run([blender, "-b", "--factory-startup", "--python", f"{here}/blender_smart_uv.py", "--", source,
                  target, str(PADDING), str(RESOLUTION)])
    return seconds_line(out)

tools = []
if ours:
    tools.append(("meshtex-atlas", meshtex_atlas))
if xatlas:
    tools.append(("xatlas-web 0.1.0 (wasm)", xatlas_web))
if blender:
    tools.append(("Blender Smart UV", smart_uv))
if blender:
    print(subprocess.run([blender, "--version"], capture_output=True, text=True).stdout.split("\n")[0] + ".")
print(f"Metrics at {RESOLUTION} x {RESOLUTION}, padding {PADDING} texels (xatlas: its defaults); "
      "utilisation = covered texel centres / all texels; overlap = texel centres inside two or more triangles.\n")
print("| mesh | faces | tool | seconds | charts | utilisation % | L2 stretch | L-inf stretch | flipped | overlap texels |")
print("|---|---|---|---|---|---|---|---|---|---|")
for label, name in MESHES:
    source = f"{work}/{label}.obj"
    strip_uvs(f"{data}/meshes/{name}", source)
    faces = sum(1 for line in open(source) if line.startswith("f "))
    for tool, unwrap in tools:
        target = f"{work}/{label}-out.obj"
        try:
            seconds = unwrap(source, target)
            out, _ = run([f"{bin}/meshtex-bench-atlas-metrics", "-q", target, str(RESOLUTION)])
            m = json.loads(out)
            fmt = lambda x: "inf" if x is None else f"{x:.3f}"
            print(f"| {label} | {faces} | {tool} | {seconds:.3f} | {m['charts']} | {100 * m['utilisation']:.1f} | "
                  f"{fmt(m['l2_stretch'])} | {fmt(m['linf_stretch'])} | {m['flipped']} | {m['overlap_texels']} |")
        except subprocess.TimeoutExpired:
            print(f"| {label} | {faces} | {tool} | > {xatlas_timeout:.0f} (gave up) | | | | | | |")
        except RuntimeError as error:
            print(f"| {label} | {faces} | {tool} | failed: {error} | | | | | | |")
        sys.stdout.flush()
PYTHON
