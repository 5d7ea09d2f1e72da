# The Slurm job scripts of samples/cluster/ on a one-node cluster started by
# scripts/cluster-local: the asset library built as a job array is the
# Makefile's, byte for byte; the tiled bake is the single process's; a task
# cancelled mid-way (scancel) leaves no partial output and its rerun
# completes; and all of it within LIMIT seconds. ctest label `cluster`
# (exclude with -LE cluster). Skipped when slurm-wlm or munge is not
# installed or the cluster cannot start on this machine.
source "$(dirname "$0")/lib/common.bash"
LIMIT=240
CLUSTER_LOCAL=$MESHTEX_SOURCE/scripts/cluster-local
CLUSTER_SAMPLES=$SAMPLES/cluster
for p in munged slurmctld slurmd sbatch make python3; do
  command -v "$p" >/dev/null || { echo "skipped: $p is not installed (scripts/install-deps)"; exit 77; }
done
# The cancelled bake: a few seconds at this size; the sanitizers make a
# quarter of it as long.
LONG_SIZE=2048
[ "${MESHTEX_SANITIZED:-0}" = 1 ] && LONG_SIZE=1024

trap '"$CLUSTER_LOCAL" stop "$SCRATCH/cluster" >/dev/null 2>&1; rm -rf "$SCRATCH"' EXIT
"$CLUSTER_LOCAL" start "$SCRATCH/cluster" >env.txt 2>start.txt
status=$?
if [ "$status" -ne 0 ]; then
  echo "skipped: the local cluster did not start (cluster-local exit $status):"
  cat start.txt
  exit 77
fi
export SLURM_CONF=$SCRATCH/cluster/slurm.conf
pass "local cluster up: $(sinfo -h -o '%P %D node(s) %c CPUs %T')"
export MESHTEX_BIN

# wait_jobs SECONDS JOBID...: until none of the jobs is pending or running.
wait_jobs() {
  local deadline=$((SECONDS + $1)) ids; shift
  ids=$(IFS=,; echo "$*")
  while [ -n "$(squeue -h -j "$ids" -t PD,R,CG,CF,S -o %i 2>/dev/null)" ]; do
    [ "$SECONDS" -lt "$deadline" ] || return 1
    sleep 0.2
  done
}

# job_states JOBID: the distinct states of the job's tasks, e.g. "COMPLETED".
job_states() {
  scontrol show job -o "$1" | grep -o 'JobState=[A-Z_]*' | sort -u | sed 's/JobState=//' | tr '\n' ' ' | sed 's/ $//'
}

# --- the asset library: a job array against make -C samples -------------
make -s -C "$SAMPLES" -j2 BIN="$MESHTEX_BIN" OUT="$SCRATCH/make" >make.txt 2>&1 || fail "make: $(tail -5 make.txt)"
started=$SECONDS
if job=$("$CLUSTER_SAMPLES/submit-library" "$SCRATCH/shared" 2>submit.txt); then
  assets=$(wc -l <shared/library.assets)
  pass "library submitted as job $job, $assets tasks"
  wait_jobs 150 "$job" || fail "library job $job still running after 150 s: $(squeue -h)"
  echo "library array: $((SECONDS - started)) s"
  states=$(job_states "$job")
  [ "$states" = COMPLETED ] && pass "every library task completed" || fail "library task states: $states"
  for ((i = 0; i < assets; i++)); do
    [ -f "shared/logs/library-${job}_$i.out" ] || fail "no log of task $i"
  done
else
  fail "submit-library: $(cat submit.txt)"
fi

# Every output, report and depfile there, and the outputs byte-identical;
# reports hold timings and are only checked to be there and readable;
# depfiles, and text outputs that name their input (meshtex-info's, given a
# path under OUT by the Makefile), must agree once the output directory is
# named the same.
(cd make && find . -type f | sort) >make-files.txt
(cd shared/library && find . -type f | sort) >cluster-files.txt
if diff make-files.txt cluster-files.txt >files.diff; then
  pass "the same $(wc -l <make-files.txt) files as make"
else
  fail "file sets differ (< make, > cluster): $(head -c 600 files.diff)"
fi
[ "$(grep -c '\.report\.json$' cluster-files.txt)" -ge 20 ] || fail "only $(grep -c '\.report\.json$' cluster-files.txt) reports kept"
[ "$(grep -c '\.d$' cluster-files.txt)" -ge 20 ] || fail "only $(grep -c '\.d$' cluster-files.txt) depfiles kept"
compared=0 renamed=0
while read -r f; do
  [ -f "shared/library/$f" ] || continue
  case $f in
    *.report.json)
      json_get "shared/library/$f" 'd["tool"]' >/dev/null 2>&1 || fail "$f: not a report" ;;
    *.d | *.txt)
      if cmp -s <(sed "s|$SCRATCH/make/|OUT/|g" "make/$f") <(sed "s|$SCRATCH/shared/library/|OUT/|g" "shared/library/$f")
      then renamed=$((renamed + 1)); else fail "$f differs from make's (output directory aside)"; fi ;;
    *)
      cmp -s "make/$f" "shared/library/$f" && compared=$((compared + 1)) || fail "$f differs from make's" ;;
  esac
done <make-files.txt
[ "$compared" -ge 25 ] && pass "$compared outputs byte-identical to make's" || fail "only $compared outputs compared"
pass "$renamed depfiles and text outputs identical up to the output directory"
# The depfiles and timestamps the tasks left are consistent: make has
# nothing left to do over the cluster's results.
make -n -C "$SAMPLES" BIN="$MESHTEX_BIN" OUT="$SCRATCH/shared/library" >remake.txt 2>&1
grep -q 'meshtex-' remake.txt && fail "make would rebuild: $(grep 'meshtex-' remake.txt | head -3)" ||
  pass "make over the cluster's outputs is a no-op"

# --- the tiled bake against one process ----------------------------------
mesh=$SCRATCH/shared/library/cube-atlas.obj
meshtex-bake -q "$mesh" --texture marble --size 1024 -o single.png || fail "single-process bake"
# submit_bake DIR COUNT SIZE: submits the tiled bake, prints its last job id.
submit_bake() {
  TILE_COUNT=$2 TILE_SIZE=$3 "$CLUSTER_SAMPLES/submit-tiled-bake" "$1" "$mesh" 2>submit.txt | tail -n 1
}
bake_counts=(1)
if [ -x "$MESHTEX_BIN/meshtex-assemble" ] && "$MESHTEX_BIN/meshtex-bake" --help | grep -q -- '--tile'; then
  bake_counts+=(4 3)
else
  echo "skipped: tiled bake in 4 and 3 tiles: no meshtex-assemble or no meshtex-bake --tile in $MESHTEX_BIN"
fi
for count in "${bake_counts[@]}"; do
  dir=$SCRATCH/tiled-$count
  job=$(submit_bake "$dir" "$count" 1024)
  [ -n "$job" ] || { fail "$count tile(s): submit-tiled-bake: $(cat submit.txt)"; continue; }
  wait_jobs 120 "$job" || fail "$count tile(s): job $job still running after 120 s"
  states=$(job_states "$job")
  [ "$states" = COMPLETED ] || fail "$count tile(s): job $job: $states; $(cat "$dir"/logs/*.out 2>/dev/null | head -c 400)"
  cmp -s single.png "$dir/marble.png" && pass "$count tile(s): identical to the single-process bake" ||
    fail "$count tile(s): $dir/marble.png differs from the single-process bake"
  json_get "$dir/marble.json" 'd["tool"]' >/dev/null 2>&1 || fail "$count tile(s): no report marble.json"
  for ((i = 0; i < count && count > 1; i++)); do
    for f in "tiles/marble.tile-$i.json" "tiles/marble.tile-$i.png.d"; do
      [ -s "$dir/$f" ] || fail "$count tiles: $f not kept"
    done
  done
done

# --- a task cancelled mid-way, then rerun ---------------------------------
# A bake several seconds long, cancelled once it has run for a second (in
# its bake stage: it writes nothing before the end); its rerun must give
# the single process's bytes.
temporaries() { ls -A "$1" | grep '\.tmp-'; }
long=$SCRATCH/long
meshtex-bake -q "$mesh" --texture marble --size "$LONG_SIZE" -o long-single.png || fail "single-process long bake"
job=$(submit_bake "$long" 1 "$LONG_SIZE")
deadline=$((SECONDS + 60)) running=0
while [ -n "$job" ] && [ "$SECONDS" -lt "$deadline" ]; do
  [ "$(squeue -h -j "$job" -o %T)" = RUNNING ] && running=$((running + 1))
  [ "$running" -ge 10 ] && break
  sleep 0.1
done
if [ "$running" -ge 10 ] && [ ! -e "$long/marble.png" ]; then
  scancel "$job"
  wait_jobs 60 "$job" || fail "cancelled job $job still running after 60 s"
  states=$(job_states "$job")
  [ "$states" = CANCELLED ] && pass "job $job cancelled after a second of baking" || fail "cancelled job $job: $states"
  [ -z "$(temporaries "$long")" ] && pass "the cancelled task left no temporary" ||
    fail "the cancelled task left $(temporaries "$long")"
  [ ! -e "$long/marble.png" ] && [ ! -e "$long/marble.json" ] && [ ! -e "$long/marble.png.d" ] &&
    pass "the cancelled task wrote no output, report or depfile" || fail "the cancelled task left $(ls "$long")"
  job=$(submit_bake "$long" 1 "$LONG_SIZE")
  wait_jobs 120 "$job" || fail "rerun $job still running after 120 s"
  states=$(job_states "$job")
  [ "$states" = COMPLETED ] && pass "the rerun completed" || fail "rerun $job: $states"
  cmp -s long-single.png "$long/marble.png" && pass "the rerun's map is the single process's" ||
    fail "the rerun's map differs from the single process's"
  [ -z "$(temporaries "$long")" ] || fail "the rerun left $(temporaries "$long")"
else
  fail "the $LONG_SIZE bake (job ${job:-not submitted}) was not seen running for a second; $(cat submit.txt)"
fi

elapsed=$SECONDS
[ "$elapsed" -lt "$LIMIT" ] && pass "finished in $elapsed s (limit $LIMIT s)" || fail "took $elapsed s, limit $LIMIT s"
finish
