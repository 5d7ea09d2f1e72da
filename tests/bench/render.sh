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
# Times, the same regions on both sides, medians of RUNS processes at every
# size (FRAMES warm frames in each):
#   cold   the first frame from mesh and image in memory, set-up included:
#          meshtex-render's mipmap + render stages (--report); llvmpipe's
#          vertex arrays, uploads, glGenerateMipmap, shader compile and
#          link, framebuffer, glClear + draw + glFinish
#          (tests/bench/render_llvmpipe.cpp);
#   warm   a later frame in the same process, set-up included on both sides:
#          build_mipmap + render::render again (meshtex-bench-render-frames,
#          tests/bench/render_frames.cpp); llvmpipe re-uploads the buffers
#          and the texture and rebuilds the pyramid (its compiled shaders
#          and framebuffer stay);
#   whole  the whole process: meshtex-render against the llvmpipe program
#          less its warm-frame loops (both read the PLY and PNG and write
#          the PNG with meshtex's io; llvmpipe also creates its EGL context);
#   draw   llvmpipe's glClear + draw + glFinish alone, set-up excluded, for
#          information (meshtex has no such frame).
# Ratios are peer time over meshtex time (above 1: meshtex faster).
# CPU times are the whole process's, so they include llvmpipe's threads.
# Threads: meshtex --threads N; llvmpipe LP_NUM_THREADS=N, its rasterizer
# threads (vertex processing and binning stay on the calling thread, so
# "1 thread" llvmpipe can use a little more than one core).
# Error per sampler (at the first size): PSNR of each renderer's image
# against a 4 x 4 supersampled meshtex-render trilinear frame
# (--samples 4, box filtered in linear light), the knob's speed against
# error.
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
# Environment: SIZES (default "512x512 1920x1080 4096x4096"), THREADS
# (default "1 2"), FRAMES (default 3).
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
for tool in meshtex-render meshtex-subdivide meshtex-convert meshtex-diff meshtex-bench-render-frames; do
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

python3 - "$bin" "$cache" "$work" "$runs" "$peer" "${SIZES:-512x512 1920x1080 4096x4096}" "${THREADS:-1 2}" \
  "${FRAMES:-3}" <<'PYTHON'
import json, os, statistics, subprocess, sys, time

bin, cache, work, runs, peer = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5]
SIZES = [tuple(int(v) for v in s.split("x")) for s in sys.argv[6].split()]
THREADS = [int(t) for t in sys.argv[7].split()]
FRAMES = int(sys.argv[8])
mesh, texture = f"{cache}/spot4.ply", f"{cache}/texture.png"
SAMPLERS = ["nearest", "bilinear", "trilinear", "anisotropic"]

def run(command, env=None):
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - start
    if done.returncode not in (0, 1):
        raise RuntimeError(f"{' '.join(command)}: {done.stderr.strip()}")
    return done.stdout, wall

def fields(line):
    f = line.split()
    return {f[i]: f[i + 1] for i in range(0, len(f) - 1, 2) if f[i].endswith("_ms")}, f

def meshtex_render(width, height, sampler, threads, output, extra=()):
    """Whole-process wall, cold (mipmap + render stages) wall and CPU, triangles."""
    report = f"{work}/render.json"
    # The llvmpipe program's frame: the bounding sphere's camera from 30,20
    # and one sample per pixel, not meshtex-render's defaults (projected
    # bounds, the detected front, 2 x 2 samples), so both draw the same pixels.
    same_frame = ["--frame", "sphere", "--view", "30,20"] + ([] if "--samples" in extra else ["--samples", "1"])
    _, wall = run([f"{bin}/meshtex-render", "-q", mesh, "--albedo", texture, "--sampler", sampler, "--size",
                   f"{width}x{height}", "--threads", str(threads), "-o", output, "--report", report, *same_frame,
                   *extra])
    with open(report) as f:
        d = json.load(f)
    stages = [d["stages"][k] for k in ("mipmap", "render") if k in d["stages"]]
    return (wall, sum(s["wall_seconds"] for s in stages), sum(s["cpu_seconds"] for s in stages),
            d["render"]["triangles"])

def meshtex(width, height, sampler, threads, output):
    cold, cold_cpu, whole, warm, warm_cpu = [], [], [], [], []
    for _ in range(runs):
        w, c, cc, triangles = meshtex_render(width, height, sampler, threads, output)
        whole.append(w), cold.append(c), cold_cpu.append(cc)
        out, _ = run([f"{bin}/meshtex-bench-render-frames", "-q", mesh, texture, "-o", f"{work}/frames.png",
                      "--size", f"{width}x{height}", "--sampler", sampler, "--threads", str(threads),
                      "--frames", str(FRAMES)])
        ms, _ = fields(out)
        warm.append(float(ms["warm_ms"]) / 1e3), warm_cpu.append(float(ms["warm_cpu_ms"]) / 1e3)
    m = statistics.median
    return {"cold": m(cold), "cold_cpu": m(cold_cpu), "warm": m(warm), "warm_cpu": m(warm_cpu),
            "whole": m(whole), "triangles": triangles}

renderer = None
def llvmpipe(width, height, sampler, threads, output, frames=FRAMES, repeats=None):
    global renderer
    env = dict(os.environ, EGL_PLATFORM="surfaceless", GALLIUM_DRIVER="llvmpipe", LP_NUM_THREADS=str(threads))
    keys = ["cold_ms", "cold_cpu_ms", "warm_ms", "warm_cpu_ms", "draw_ms", "draw_cpu_ms"]
    samples = {k: [] for k in keys + ["whole"]}
    for _ in range(repeats or runs):
        out, wall = run([peer, "-q", mesh, texture, "-o", output, "--size", f"{width}x{height}", "--sampler",
                         sampler, "--frames", str(frames)], env)
        ms, f = fields(out)
        renderer = " ".join(f[f.index("renderer") + 1:])
        for k in keys:
            samples[k].append(float(ms[k]) / 1e3)
        samples["whole"].append(wall - float(ms["loops_ms"]) / 1e3)
    return {k.replace("_ms", ""): statistics.median(v) for k, v in samples.items()}

def difference(a, b):
    report = f"{work}/diff.json"
    run([f"{bin}/meshtex-diff", "-q", a, b, "--report", report])
    with open(report) as f:
        d = json.load(f)["diff"]
    return d["psnr"], d["mean"] * 255, d["max"] * 255

peer_ok = bool(peer)
if peer_ok:
    try:
        llvmpipe(64, 64, "trilinear", 1, f"{work}/probe.png", 1, 1)
    except RuntimeError as error:
        print(f"llvmpipe unavailable ({error}): its columns skipped.\n")
        peer_ok = False

_, _, _, triangles = meshtex_render(8, 8, "trilinear", 1, f"{work}/probe.png")
print(f"Mesh: spot_quadrangulated.obj subdivided 4 levels, {triangles} triangles; texture 1024x1024 sRGB.")
if peer_ok:
    print(f"Peer: {renderer} (Mesa, EGL surfaceless, GL 3.3 core).")
print(f"Medians of {runs} processes at every size, {FRAMES} warm frames in each. cold: first frame, set-up "
      "included (meshtex: mipmap + render stages; llvmpipe: arrays, uploads, mipmaps, shader compile, "
      "framebuffer, draw, glFinish); warm: a later frame in the same process, set-up redone on both sides "
      "(llvmpipe keeps its compiled shaders); whole: the whole process (llvmpipe's less its extra frames); "
      "draw: llvmpipe's draw alone, set-up excluded (information). "
      "Ratios are llvmpipe time / meshtex time (above 1: meshtex faster). Differences in 8-bit sRGB levels.\n")
for threads in THREADS:
    _, setup, setup_cpu, _ = meshtex_render(8, 8, "trilinear", threads, f"{work}/probe.png")
    print(f"meshtex set-up (mipmap + render stages at 8x8), {threads} thread(s): {setup * 1e3:.0f} ms, "
          f"CPU {setup_cpu * 1e3:.0f} ms")
print()
print("| size | sampler | threads | meshtex cold ms | meshtex warm ms | meshtex warm CPU ms | meshtex whole ms "
      "| llvmpipe cold ms | llvmpipe warm ms | llvmpipe warm CPU ms | llvmpipe whole ms | llvmpipe draw ms "
      "| cold ratio | warm ratio | warm CPU ratio | whole ratio | PSNR dB | mean diff | max diff |")
print("|" + "---|" * 19)
first = {}
for width, height in SIZES:
    for sampler in SAMPLERS:
        for threads in THREADS:
            ours = f"{work}/meshtex-{width}-{sampler}-{threads}.png"
            m = meshtex(width, height, sampler, threads, ours)
            cells = [f"{width}x{height}", sampler, str(threads)] + \
                [f"{m[k] * 1e3:.0f}" for k in ("cold", "warm", "warm_cpu", "whole")]
            if peer_ok:
                theirs = f"{work}/llvmpipe-{width}-{sampler}-{threads}.png"
                p = llvmpipe(width, height, sampler, threads, theirs)
                psnr, mean, peak = difference(ours, theirs)
                cells += [f"{p[k] * 1e3:.0f}" for k in ("cold", "warm", "warm_cpu", "whole", "draw")]
                cells += [f"{p[k] / m[k]:.2f}" for k in ("cold", "warm", "warm_cpu", "whole")]
                cells += [f"{psnr:.1f}", f"{mean:.2f}", f"{peak:.0f}"]
                if (width, height) == SIZES[0]:
                    first[(sampler, threads)] = (ours, theirs, m, p)
            else:
                cells += ["-"] * 12
            if (width, height) == SIZES[0] and not peer_ok:
                first[(sampler, threads)] = (ours, None, m, None)
            print("| " + " | ".join(cells) + " |")
            sys.stdout.flush()

width, height = SIZES[0]
reference = f"{work}/reference.png"
meshtex_render(width, height, "trilinear", THREADS[-1], reference, ["--samples", "4"])
print(f"\n### Sampler error against a 4 x 4 supersampled trilinear meshtex-render frame, {width}x{height}\n")
print("| sampler | threads | meshtex warm ms | meshtex PSNR dB | llvmpipe warm ms | llvmpipe PSNR dB |")
print("|---|---|---|---|---|---|")
for (sampler, threads), (ours, theirs, m, p) in first.items():
    cells = [sampler, str(threads), f"{m['warm'] * 1e3:.1f}", f"{difference(ours, reference)[0]:.2f}"]
    cells += [f"{p['warm'] * 1e3:.1f}", f"{difference(theirs, reference)[0]:.2f}"] if theirs else ["-", "-"]
    print("| " + " | ".join(cells) + " |")
PYTHON
