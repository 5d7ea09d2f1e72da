# A run ended by SIGINT, SIGTERM or SIGHUP leaves no temporary file and
# dies by that signal; one ended by SIGKILL leaves its temporary, which the
# next run writing the same output removes. Temporaries that another live
# run may still own are never touched.
source "$(dirname "$0")/lib/common.bash"
command -v oiiotool >/dev/null || { echo "skipped: oiiotool (openimageio-tools) is not installed"; exit 0; }
set -m   # background jobs keep SIGINT (without job control bash ignores it in them)

oiiotool --pattern noise:type=uniform 512x512 1 -d uint16 -o height.png || { fail "oiiotool made no height map"; finish; }

temporaries() { ls -A | grep '\.tmp-' ; }

# Starts meshtex-normalmap with its normal map going to a pipe nobody reads
# (several MB of float EXR, far beyond the pipe's buffer) and the tangent
# mesh staged as a temporary file: the run blocks while writing standard
# output, before renaming the mesh into place, so the temporary is there.
# Sets $held to the program's pid once the temporary exists.
start_held_run() {
  exec 3> >(sleep 60)
  sink=$!
  meshtex-normalmap height.png --mesh "$SAMPLES/cube.obj" --write-tangents tangents.glb \
    -o - --image-format exr --bits 32 -q >&3 &
  held=$!
  for _ in $(seq 200); do temporaries >/dev/null && return 0; sleep 0.1; done
  return 1
}

end_held_run() {  # end_held_run SIGNAL: sends it, waits, returns the status
  kill -s "$1" "$held"
  wait "$held"
  local status=$?
  exec 3>&-
  kill "$sink" 2>/dev/null
  return $status
}

for signal in INT TERM HUP; do
  rm -f tangents.glb
  if ! start_held_run; then
    fail "SIG$signal: no temporary appeared"; kill -KILL "$held" 2>/dev/null; continue
  fi
  end_held_run "$signal"
  status=$?
  want=$((128 + $(kill -l "$signal")))
  [ "$status" -eq "$want" ] && pass "SIG$signal ends the run with status $status" ||
    fail "SIG$signal: status $status, want $want"
  left=$(temporaries)
  [ -z "$left" ] && pass "SIG$signal leaves no temporary" || fail "SIG$signal left: $left"
  [ ! -e tangents.glb ] && pass "SIG$signal writes no output" || fail "SIG$signal wrote tangents.glb"
done

# SIGKILL cannot be caught: its temporary stays until the next run of the
# same output sweeps it up.
if start_held_run; then
  end_held_run KILL
  killed=$(temporaries)
  [ -n "$killed" ] && pass "SIGKILL leaves its temporary ($killed)" || fail "SIGKILL left no temporary"
  expect_status 0 "the next run of the same output" -- \
    meshtex-normalmap height.png --mesh "$SAMPLES/cube.obj" --write-tangents tangents.glb -o normals.png -q
  [ -z "$(temporaries)" ] && pass "the next run removed the killed run's temporary" ||
    fail "still there: $(temporaries)"
  validate_gltf "the tangent GLB after a killed run" tangents.glb
else
  fail "SIGKILL: no temporary appeared"; kill -KILL "$held" 2>/dev/null
fi

# What the sweep may remove: only a temporary of this output whose writer
# no longer runs, older than the sweeping run; not a live writer's, not one
# newer than the run, not another output's, not a name it did not make.
true & dead=$!; wait "$dead"
old='2000-01-01'
touch -d "$old" ".cube.ply.tmp-$dead-AbC123" ".cube.ply.tmp-XyZ789" ".cube.ply.tmp-$$-LiVe00" \
  ".other.ply.tmp-$dead-AbC123" ".cube.ply.tmp-notours"
touch -d '2099-01-01' ".cube.ply.tmp-$dead-NeWer0"
expect_status 0 "a run writing cube.ply" -- meshtex-convert "$SAMPLES/cube.obj" -o cube.ply
for gone in ".cube.ply.tmp-$dead-AbC123" ".cube.ply.tmp-XyZ789"; do
  [ ! -e "$gone" ] && pass "swept $gone" || fail "kept stale $gone"
done
for kept in ".cube.ply.tmp-$$-LiVe00" ".other.ply.tmp-$dead-AbC123" ".cube.ply.tmp-notours" \
  ".cube.ply.tmp-$dead-NeWer0"; do
  [ -e "$kept" ] && pass "kept $kept" || fail "swept $kept, which is not stale or not ours"
done
finish
