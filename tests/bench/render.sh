#!/usr/bin/env bash
# meshtex-render beside Mesa's llvmpipe (the software OpenGL driver) on a
# textured mesh of 1.5M triangles: spot_quadrangulated.obj subdivided 4
# levels (749,568 quads, triangulated as fans by both renderers) with a
# generated 1024 x 1024 sRGB test texture (coloured cells, a fine checker
# and 1-texel grid lines, so that the samplers differ visibly). For each
# size (512x512, 1920x1080, 4096x4096), sampler (nearest, bilinear,
# trilinear, anisotropic) and thread count (1, 2): frame time, CPU time and
# megapixels per second of both, the time ratio, and the difference of the
# two images (meshtex-diff: PSNR, mean and max in 8-bit levels).
#
# The peer is meshtex-bench-render-llvmpipe (tests/bench/render_llvmpipe.cpp):
# the same mesh, camera matrices, texture, filter and Blinn-Phong shading,
# through EGL's surfaceless platform, GL 3.3 core, an sRGB FBO. Needs the
# GL/EGL development files at build time and Mesa at run time:
#   apt-get install libgl-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
# Without them its columns are skipped with a message.
#
# Times: meshtex is the "render" stage of meshtex-render's --report (scene
# set-up, i.e. fan indices, smooth normals and clip transform, the frame's
# allocation and clear, plus drawing; not reading or writing), median of
# RUNS runs (one run at 4096x4096); llvmpipe's framebuffer is allocated
# before its timing starts, so at 4096x4096 meshtex also pays ~270 MB of
# first-touch page faults that llvmpipe does not;
# llvmpipe is glClear + glDrawElements + glFinish with the buffers uploaded
# and the shaders compiled, median of 5 frames (3 at 4096x4096). CPU times
# are the whole process's, so they include llvmpipe's threads.
# Threads: meshtex --threads N; llvmpipe LP_NUM_THREADS=N, its rasterizer
# threads (vertex processing and binning stay on the calling thread, so
# "1 thread" llvmpipe can use a little more than one core). The "set-up"
# row is meshtex's render stage at 8x8: the per-frame cost that does not
# depend on the size (clip transform, attributes, binning).
# Where the images differ (measured: PSNR 60-65 dB for nearest, bilinear
# and trilinear, 41-47 dB for anisotropic):
#   every sampler: the max column is mostly a handful of silhouette pixels
#     that one renderer covers and the other does not (GL transforms the
#     vertices in float, meshtex in double; both then snap to 1/256 px): at
#     4096x4096 bilinear, 3 pixels of 16.7M differ by over 20 levels, all
#     of them background in one of the images;
#   nearest: a few more pixels (mean 0.02-0.04 levels, max up to ~200) where
#     float (GL) and double (meshtex) UV interpolation fall on either side of
#     a texel boundary next to the texture's black grid lines;
#   bilinear, trilinear: 8-bit mip levels and 8-bit sRGB decode in GL
#     against meshtex's float pyramid; GL's level of detail comes from
#     differences over 2 x 2 pixel quads, meshtex's from analytic per-pixel
#     derivatives, so silhouettes and UV seams pick other levels;
#   anisotropic: Mesa 22.3's llvmpipe filters an elliptical footprint with
#     Gaussian weights over every texel in its bounding box, meshtex takes
#     Vulkan's N equal trilinear probes along the major axis: the same
#     intent, different kernels.
# These machines are shared and noisy (single runs at 4096x4096 vary by 2x
# under load): quote ratios, the CPU ratio first. Takes 10 to 12 minutes on
# a loaded 2-core machine.
# Usage: tests/bench/render.sh [BUILD_DIR] [RUNS]
set -euo pipefail
build=${1:-build}
runs=${2:-3}
bin=$(cd "$build/bin" && pwd)
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
data=${MESHTEX_SHARED_DATA:-$source_dir/../shared/data}
spot=$data/meshes/spot_quadrangulated.obj
if [[ ! -f $spot ]]; then
  echo "$spot not found: render benchmark skipped (set MESHTEX_SHARED_DATA)."
  exit 0
fi
for tool in meshtex-render meshtex-subdivide meshtex-convert meshtex-diff; do
  if [[ ! -x $bin/$tool ]]; then
    echo "$bin/$tool not built: render benchmark skipped."
    exit 0
  fi
done
# The subdivided mesh and the texture are cached between runs (they take
# a while to make and never change).
cache=$build/bench-cache/render
mkdir -p "$cache"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Binary PLY (seams split into vertices) reads twice as fast as the OBJ.
if [[ ! -f $cache/spot4.ply ]]; then
  "$bin/meshtex-subdivide" -q "$spot" -o "$work/spot4.obj" --levels 4
  "$bin/meshtex-convert" -q "$work/spot4.obj" -o "$work/spot4.ply"
  mv "$work/spot4.ply" "$cache/spot4.ply"
fi
if [[ ! -f $cache/texture.png ]]; then
  python3 - "$work/texture.png" <<'PY'
# 1024 x 1024 RGB: 64-texel cells of varying hue, a 4-texel checker that
# darkens every other square, and black 1-texel lines every 32 texels.
import struct, sys, zlib
n = 1024
rows = []
for y in range(n):
    row = bytearray([0])
    for x in range(n):
        cx, cy = x // 64, y // 64
        r, g, b = 60 + 12 * cx, 60 + 12 * cy, 255 - 8 * (cx + cy)
        if ((x // 4) + (y // 4)) % 2:
            r, g, b = r // 2, g // 2, b // 2
        if x % 32 == 0 or y % 32 == 0:
            r = g = b = 0
        row += bytes((r, g, b))
    rows.append(bytes(row))
def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xffffffff)
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", n, n, 8, 2, 0, 0, 0))
png += chunk(b"sRGB", b"\x00") + chunk(b"IDAT", zlib.compress(b"".join(rows), 6)) + chunk(b"IEND", b"")
open(sys.argv[1], "wb").write(png)
PY
  mv "$work/texture.png" "$cache/texture.png"
fi

peer=$bin/meshtex-bench-render-llvmpipe
if [[ ! -x $peer ]]; then
  echo "meshtex-bench-render-llvmpipe not built (GL/EGL development files missing): llvmpipe columns skipped."
  echo
  peer=""
fi

python3 - "$bin" "$cache" "$work" "$runs" "$peer" <<'PYTHON'
import json, os, statistics, subprocess, sys

bin, cache, work, runs, peer = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5]
mesh, texture = f"{cache}/spot4.ply", f"{cache}/texture.png"
SIZES = [(512, 512), (1920, 1080), (4096, 4096)]
SAMPLERS = ["nearest", "bilinear", "trilinear", "anisotropic"]
THREADS = [1, 2]

def run(command, env=None):
    done = subprocess.run(command, capture_output=True, text=True, env=env)
    if done.returncode not in (0, 1):
        raise RuntimeError(f"{' '.join(command)}: {done.stderr.strip()}")
    return done.stdout

def meshtex(width, height, sampler, threads, output, repeats):
    """Median wall and CPU seconds of the render stage, and the triangle count."""
    report = f"{work}/render.json"
    walls, cpus = [], []
    for _ in range(repeats):
        run([f"{bin}/meshtex-render", "-q", mesh, "--albedo", texture, "--sampler", sampler, "--size",
             f"{width}x{height}", "--threads", str(threads), "-o", output, "--report", report])
        with open(report) as f:
            d = json.load(f)
        walls.append(d["stages"]["render"]["wall_seconds"])
        cpus.append(d["stages"]["render"]["cpu_seconds"])
    return statistics.median(walls), statistics.median(cpus), d["render"]["triangles"]

renderer = None
def llvmpipe(width, height, sampler, threads, output, frames):
    global renderer
    env = dict(os.environ, EGL_PLATFORM="surfaceless", GALLIUM_DRIVER="llvmpipe", LP_NUM_THREADS=str(threads))
    fields = run([peer, "-q", mesh, texture, "-o", output, "--size", f"{width}x{height}", "--sampler", sampler,
                  "--frames", str(frames)], env).split()
    renderer = " ".join(fields[fields.index("renderer") + 1:])
    return float(fields[fields.index("wall_ms") + 1]) / 1e3, float(fields[fields.index("cpu_ms") + 1]) / 1e3

def difference(a, b):
    report = f"{work}/diff.json"
    run([f"{bin}/meshtex-diff", "-q", a, b, "--report", report])
    with open(report) as f:
        d = json.load(f)["diff"]
    return d["psnr"], d["mean"] * 255, d["max"] * 255

peer_ok = bool(peer)
if peer_ok:
    try:
        llvmpipe(64, 64, "trilinear", 1, f"{work}/probe.png", 1)
    except RuntimeError as error:
        print(f"llvmpipe unavailable ({error}): its columns skipped.\n")
        peer_ok = False

_, _, triangles = meshtex(8, 8, "trilinear", 1, f"{work}/probe.png", 1)
print(f"Mesh: spot_quadrangulated.obj subdivided 4 levels, {triangles} triangles; texture 1024x1024 sRGB.")
if peer_ok:
    print(f"Peer: {renderer} (Mesa, EGL surfaceless, GL 3.3 core).")
print(f"meshtex: render stage of meshtex-render --report, median of {runs} runs (1 at 4096x4096); "
      "llvmpipe: glClear + draw + glFinish, median of 5 frames (3 at 4096x4096).")
print("ratio = meshtex wall / llvmpipe wall, CPU ratio the same for CPU time (above 1: meshtex slower); "
      "on a loaded machine the CPU ratio is the steadier. Differences in 8-bit sRGB levels.\n")
for threads in THREADS:
    setup, setup_cpu, _ = meshtex(8, 8, "trilinear", threads, f"{work}/probe.png", runs)
    print(f"meshtex set-up (render stage at 8x8), {threads} thread(s): {setup * 1e3:.0f} ms, CPU {setup_cpu * 1e3:.0f} ms")
print()
print("| size | sampler | threads | meshtex ms | meshtex CPU ms | meshtex MPix/s | llvmpipe ms | llvmpipe CPU ms "
      "| llvmpipe MPix/s | ratio | CPU ratio | PSNR dB | mean diff | max diff |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for width, height in SIZES:
    big = width * height > 4e6
    for sampler in SAMPLERS:
        for threads in THREADS:
            ours = f"{work}/meshtex-{width}-{sampler}-{threads}.png"
            wall, cpu, _ = meshtex(width, height, sampler, threads, ours, 1 if big else runs)
            mpix = width * height / 1e6
            cells = [f"{width}x{height}", sampler, str(threads), f"{wall * 1e3:.0f}", f"{cpu * 1e3:.0f}",
                     f"{mpix / wall:.1f}"]
            if peer_ok:
                theirs = f"{work}/llvmpipe-{width}-{sampler}-{threads}.png"
                peer_wall, peer_cpu = llvmpipe(width, height, sampler, threads, theirs, 3 if big else 5)
                psnr, mean, peak = difference(ours, theirs)
                cells += [f"{peer_wall * 1e3:.0f}", f"{peer_cpu * 1e3:.0f}", f"{mpix / peer_wall:.1f}",
                          f"{wall / peer_wall:.2f}", f"{cpu / peer_cpu:.2f}", f"{psnr:.1f}", f"{mean:.2f}",
                          f"{peak:.0f}"]
            else:
                cells += ["-"] * 8
            print("| " + " | ".join(cells) + " |")
            sys.stdout.flush()
PYTHON
