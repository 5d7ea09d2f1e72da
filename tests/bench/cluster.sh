#!/usr/bin/env bash
# The tiled bake of samples/cluster/ on the one-node cluster of
# scripts/cluster-local: a SIZE x SIZE marble map of spot (into its own UV
# atlas) baked as 1, 4 and 16 tiles (COUNTS), against the same bake
# in one process outside Slurm. Every tile job is submitted --exclusive, so
# tiles run one at a time with the whole machine, as each would on a node
# of its own: the per-tile times are what an N-node cluster would see.
#
# Measured, medians of RUNS runs: the single process's wall time and peak
# memory (GNU time, maximum resident set); for each tile count the wall
# time from the first sbatch to the assemble job's end, the per-tile wall
# time and peak memory (median and largest), the assemble job's, and the
# overhead: the sum of the tiles and the assemble over the single process.
# The speed-up on N nodes is modelled from these (docs/cluster.md):
#   T(N) = L + ceil(C / N) * t_tile + t_assemble
# with C tiles, t_tile the largest tile time, t_assemble the assemble time,
# L the scheduling latency (submission to the first task's start, measured),
# against T_single; the critical path is one wave of tiles then the assemble.
#
# The tiled counts need meshtex-assemble and meshtex-bake --tile; without
# them only the single tile (count 1, through Slurm) is measured.
# Prints Markdown.
# Usage: tests/bench/cluster.sh [BUILD_DIR] [RUNS] [SIZE] [COUNTS...]
#   e.g. tests/bench/cluster.sh build 3 16384 1 4 16   (TILE_FLAGS=--samples 1)
set -euo pipefail
build=${1:-build}
runs=${2:-3}
size=${3:-16384}
shift 3 2>/dev/null || shift $#
counts=${*:-1 4 16}
bin=$(cd "$build/bin" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
data=${MESHTEX_SHARED_DATA:-$source_dir/../shared/data}
mesh=$data/meshes/spot_triangulated.obj
if [[ ! -f $mesh ]]; then
  echo "$mesh not found: baking samples/cube.obj instead."
  mesh=$source_dir/samples/cube.obj
fi
command -v /usr/bin/time >/dev/null || { echo "GNU time (package time) is needed" >&2; exit 2; }
work=$(mktemp -d)
trap '"$source_dir/scripts/cluster-local" stop "$work/cluster" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
flags=${TILE_FLAGS:-}

# The programs behind wrappers that record each run's wall seconds and peak
# memory (KiB) in logs/time-JOB-TASK.txt of the shared directory; the job
# scripts run them unchanged through MESHTEX_BIN.
mkdir -p "$work/bin"
for p in meshtex-bake meshtex-assemble; do
  cat >"$work/bin/$p" <<EOF
#!/usr/bin/env bash
exec /usr/bin/time -f "%e %M" -o "\$MESHTEX_SHARED/logs/time-\${SLURM_JOB_ID:-0}-\${SLURM_ARRAY_TASK_ID:-x}-$p.txt" "$bin/$p" "\$@"
EOF
  chmod +x "$work/bin/$p"
done

cp "$mesh" "$work/atlas.obj"
"$source_dir/scripts/cluster-local" start "$work/cluster" >/dev/null
export SLURM_CONF=$work/cluster/slurm.conf

tiled=1
[[ -x $bin/meshtex-assemble ]] || { tiled=0; echo "no meshtex-assemble in $bin: only 1 tile is measured."; }

echo "mesh $(basename "$mesh"), ${size}x$size, flags '${flags}', $(nproc) CPUs, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo
results=$work/results.txt
: >"$results"
for ((run = 0; run < runs; run++)); do
  /usr/bin/time -f "%e %M" -o "$work/single.time" "$bin/meshtex-bake" -q "$work/atlas.obj" --texture marble \
    --size "$size" $flags -o "$work/single.png"
  echo "single $(cat "$work/single.time")" >>"$results"
  for count in $counts; do
    [[ $count -eq 1 || $tiled -eq 1 ]] || continue
    shared=$work/run-$run-$count
    start=$(date +%s.%N)
    ids=$(MESHTEX_BIN=$work/bin TILE_SIZE=$size TILE_COUNT=$count TILE_FLAGS=$flags \
      "$source_dir/samples/cluster/submit-tiled-bake" "$shared" "$work/atlas.obj" --exclusive)
    last=$(tail -n 1 <<<"$ids")
    while [[ -n $(squeue -h -j "$last" -t PD,R,CG,CF -o %i) ]]; do sleep 0.2; done
    end=$(date +%s.%N)
    scontrol show job -o "$last" | grep -q 'JobState=COMPLETED' || { echo "job $last failed" >&2; exit 1; }
    final=$shared/marble.png
    cmp -s "$final" "$work/single.png" || { echo "$count tiles: not the single-process bytes" >&2; exit 1; }
    # The first task's start, as slurmd saw it, for the latency L.
    first=$(scontrol show job -o "$(head -n 1 <<<"$ids")" | grep -o 'StartTime=[^ ]*' | sort | head -n 1 | cut -d= -f2)
    latency=$(python3 -c 'import sys,datetime; print(max(0.0, datetime.datetime.fromisoformat(sys.argv[1]).timestamp() - float(sys.argv[2])))' "$first" "$start")
    tiles=$(cat "$shared"/logs/time-*-meshtex-bake.txt | tr '\n' ' ')
    assemble=$(cat "$shared"/logs/time-*-meshtex-assemble.txt 2>/dev/null || echo "0 0")
    echo "tiled $count $(python3 -c "print(float('$end') - float('$start'))") $latency $assemble $tiles" >>"$results"
  done
done

python3 - "$results" "$counts" <<'PYTHON'
import math, statistics, sys
lines = [l.split() for l in open(sys.argv[1])]
single = [l for l in lines if l[0] == "single"]
t_single = statistics.median(float(l[1]) for l in single)
m_single = statistics.median(int(l[2]) for l in single) / 1024
print("| tiles | total s | latency s | tile s (median / max) | tile peak MiB (max) | assemble s | assemble MiB | overhead | model T(2) s | T(4) | T(16) |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
print(f"| single process | {t_single:.1f} | - | - | {m_single:.0f} | - | - | - | - | - | - |")
for count in map(int, sys.argv[2].split()):
    rows = [l for l in lines if l[0] == "tiled" and int(l[1]) == count]
    if not rows:
        continue
    total = statistics.median(float(l[2]) for l in rows)
    latency = statistics.median(float(l[3]) for l in rows)
    t_asm = statistics.median(float(l[4]) for l in rows) if count > 1 else 0.0
    m_asm = statistics.median(int(l[5]) for l in rows) / 1024 if count > 1 else 0.0
    tile_times = [[float(v) for v in l[6::2]] for l in rows]
    tile_mems = [[int(v) for v in l[7::2]] for l in rows]
    t_med = statistics.median(statistics.median(t) for t in tile_times)
    t_max = statistics.median(max(t) for t in tile_times)
    m_max = statistics.median(max(m) for m in tile_mems) / 1024
    overhead = (statistics.median(sum(t) for t in tile_times) + t_asm) / t_single
    model = [latency + math.ceil(count / n) * t_max + t_asm for n in (2, 4, 16)]
    print(f"| {count} | {total:.1f} | {latency:.1f} | {t_med:.1f} / {t_max:.1f} | {m_max:.0f} | "
          f"{t_asm:.1f} | {m_asm:.0f} | {overhead:.2f} | " + " | ".join(f"{m:.1f}" for m in model) + " |")
PYTHON
