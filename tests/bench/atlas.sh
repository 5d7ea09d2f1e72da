#!/usr/bin/env bash
# meshtex-atlas beside xatlas and Blender's Smart UV Project on bunny, spot,
# kitten and teapot (../shared/data/meshes, their UVs stripped so that every
# tool starts from positions and faces alone). Per mesh and tool: the
# unwrap time and, measured by one tool on every output OBJ
# (meshtex-bench-atlas-metrics, tests/bench/atlas_metrics.cpp): charts
# (UV-connected components), seam length (texels of RESOLUTION, both sides
# of every cut edge), utilisation (covered texel centres of a
# RESOLUTION-square atlas), Sander's L2 and L-infinity stretch, flipped
# faces and overlapping texels.
#
# Tools and settings (RESOLUTION 1024, PADDING 4 texels):
#   meshtex-atlas --resolution R --padding P; time: its --report stages
#     other than read and write (the unwrap) and the whole process, medians
#     of RUNS. Skipped with a message until BUILD_DIR/bin/meshtex-atlas
#     exists (MESHTEX_ATLAS=PATH runs another build's). A second row at
#     --padding 1 is the nearest meshtex setting to xatlas-web's border.
#   xatlas: the npm package xatlas-web 0.1.0, a WebAssembly build run by
#     Node (tests/bench/atlas_xatlas.mjs), installed at run time into
#     BUILD_DIR/bench-peers (never committed; needs npm and network once).
#     It is slower than native xatlas (no SIMD, no threads), and exposes
#     xatlas' default options only, so resolution and padding cannot be
#     matched: xatlas chooses its own texel density and atlas size, padding
#     0 with its bilinear one-texel border; its UVs are measured at
#     RESOLUTION like the others'. Time: AddMesh + Generate and the whole
#     Node process, medians of RUNS, given up after XATLAS_TIMEOUT seconds
#     (default 300: kitten's 106k faces take longer than that in this
#     build; one attempt then).
#   Blender (when `blender` is on PATH): Smart UV Project, angle limit 66,
#     island margin P / R of the UV square (tests/bench/blender_smart_uv.py),
#     so resolution and padding match; time: the operator call alone and
#     the whole process, medians of RUNS.
# ratio = the peer's time / meshtex-atlas's at padding P (above 1: meshtex
# faster), unwrap against unwrap and whole against whole.
# Then meshtex-atlas's resolution against time and quality (every mesh, at
# resolutions 256 to 2048 with padding P): utilisation and stretch.
# Prints Markdown to standard output; takes about 6 minutes on 2 cores,
# mostly xatlas-web (5 of them waiting for kitten).
# MESHES (environment) picks meshes, e.g. MESHES=teapot for a smoke run.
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
import json, os, statistics, subprocess, sys, time

bin, data, work, runs, ours, xatlas, blender, here, xatlas_timeout = sys.argv[1:10]
runs, xatlas_timeout = int(runs), float(xatlas_timeout)
RESOLUTION, PADDING = 1024, 4
RESOLUTIONS = [256, 512, 1024, 2048]
MESHES = [("bunny", "bunny.obj"), ("spot", "spot_triangulated.obj"), ("kitten", "kitten.obj"),
          ("teapot", "teapot.obj")]
MESHES = [m for m in MESHES if m[0] in (os.environ.get("MESHES") or "bunny spot kitten teapot").split()]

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

def meshtex_atlas(source, target, resolution=RESOLUTION, padding=PADDING):
    report = f"{work}/atlas.json"
    times, wholes = [], []
    for _ in range(runs):
        _, wall = run([ours, "-q", source, "-o", target, "--resolution", str(resolution), "--padding",
                       str(padding), "--report", report])
        with open(report) as f:
            stages = json.load(f).get("stages", {})
        unwrap = [s["wall_seconds"] for name, s in stages.items() if name not in ("read", "write")]
        times.append(sum(unwrap) if unwrap else wall)
        wholes.append(wall)
    return statistics.median(times), statistics.median(wholes)

def repeated(command, timeout=None):
    times, wholes = [], []
    for _ in range(runs):
        out, wall = run(command, timeout=timeout)
        times.append(seconds_line(out))
        wholes.append(wall)
    return statistics.median(times), statistics.median(wholes)

def xatlas_web(source, target):
    return repeated(["node", f"{here}/atlas_xatlas.mjs", xatlas, source, target], timeout=xatlas_timeout)

def smart_uv(source, target):
    return repeated([blender, "-b", "--factory-startup", "--python", f"{here}/blender_smart_uv.py", "--", source,
                     target, str(PADDING), str(RESOLUTION)])

def metrics(target, resolution=RESOLUTION):
    out, _ = run([f"{bin}/meshtex-bench-atlas-metrics", "-q", target, str(resolution)])
    return json.loads(out)

fmt = lambda x: "inf" if x is None else f"{x:.3f}"
tools = []
if ours:
    tools.append(("meshtex-atlas", str(PADDING), meshtex_atlas))
    tools.append(("meshtex-atlas", "1", lambda source, target: meshtex_atlas(source, target, padding=1)))
if xatlas:
    tools.append(("xatlas-web 0.1.0 (wasm, xatlas' own resolution and padding)", "0 + bilinear border", xatlas_web))
if blender:
    tools.append(("Blender Smart UV", str(PADDING), smart_uv))
if blender:
    print(subprocess.run([blender, "--version"], capture_output=True, text=True).stdout.split("\n")[0] + ".")
print(f"Metrics at {RESOLUTION} x {RESOLUTION} for every tool (xatlas-web cannot be given a resolution or "
      "padding: it packs at its own); utilisation = covered texel centres / all texels; overlap = texel "
      f"centres inside two or more triangles. Medians of {runs} runs. ratio = peer seconds / meshtex-atlas "
      f"seconds at padding {PADDING} (unwrap / whole process).\n")
print("| mesh | faces | tool | padding | unwrap s | whole s | ratio (peer / meshtex) | charts | seam texels "
      "| utilisation % | L2 stretch | L-inf stretch | flipped | overlap texels |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for label, name in MESHES:
    source = f"{work}/{label}.obj"
    strip_uvs(f"{data}/meshes/{name}", source)
    faces = sum(1 for line in open(source) if line.startswith("f "))
    reference = None
    for tool, padding, unwrap in tools:
        target = f"{work}/{label}-out.obj"
        try:
            seconds, whole = unwrap(source, target)
            m = metrics(target)
            if reference is None and tool == "meshtex-atlas":
                reference = (seconds, whole)
            ratio = f"{seconds / reference[0]:.2f} / {whole / reference[1]:.2f}" if reference and \
                not tool.startswith("meshtex") else ("1.00" if tool.startswith("meshtex") else "")
            print(f"| {label} | {faces} | {tool} | {padding} | {seconds:.3f} | {whole:.3f} | {ratio} | {m['charts']} | "
                  f"{m['seam_texels']:.0f} | {100 * m['utilisation']:.1f} | {fmt(m['l2_stretch'])} | {fmt(m['linf_stretch'])} | "
                  f"{m['flipped']} | {m['overlap_texels']} |")
        except subprocess.TimeoutExpired:
            print(f"| {label} | {faces} | {tool} | {padding} | > {xatlas_timeout:.0f} (gave up) | | | | | | | | | |")
        except RuntimeError as error:
            print(f"| {label} | {faces} | {tool} | {padding} | failed: {error} | | | | | | | | | |")
        sys.stdout.flush()

if ours:
    print(f"\n### meshtex-atlas resolution against time and quality (padding {PADDING})\n")
    print("| mesh | resolution | unwrap s | whole s | utilisation % | L2 stretch | L-inf stretch |")
    print("|---|---|---|---|---|---|---|")
    for label, name in MESHES:
        source = f"{work}/{label}.obj"
        for resolution in RESOLUTIONS:
            target = f"{work}/{label}-{resolution}.obj"
            seconds, whole = meshtex_atlas(source, target, resolution)
            m = metrics(target, resolution)
            print(f"| {label} | {resolution} | {seconds:.3f} | {whole:.3f} | {100 * m['utilisation']:.1f} | "
                  f"{fmt(m['l2_stretch'])} | {fmt(m['linf_stretch'])} |")
            sys.stdout.flush()
PYTHON
