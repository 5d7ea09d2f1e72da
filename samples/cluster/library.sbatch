#!/usr/bin/env bash
# One task of the sample asset library (samples/Makefile) on a Slurm
# cluster: task I builds line I+1 of $MESHTEX_SHARED/library.assets with the
# Makefile's own rules, so the cluster runs exactly the commands `make -C
# samples` runs. Submitted as a job array by samples/cluster/submit-library,
# which writes that list and exports the variables below.
#
#   MESHTEX_SAMPLES  the samples directory (on a filesystem every node mounts)
#   MESHTEX_BIN      the programs (build/bin, or /usr/bin where installed)
#   MESHTEX_SHARED   the shared directory: outputs go to library/, with each
#                    output's --report (.report.json) and --depfile (.d)
#
# The programs write every output to a temporary file and rename it into
# place, so a cancelled or failed task leaves no partial output, and a rerun
# (the same task, or `make` on any machine) builds only what is missing.
#SBATCH --job-name=meshtex-library
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${MESHTEX_SAMPLES:?}" "${MESHTEX_BIN:?}" "${MESHTEX_SHARED:?}" "${SLURM_ARRAY_TASK_ID:?not an array task}"

out=$MESHTEX_SHARED/library
goals=()
for name in $(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" "$MESHTEX_SHARED/library.assets"); do
  goals+=("$out/$name")
done
[ ${#goals[@]} -gt 0 ] || { echo "library.sbatch: error: no asset $SLURM_ARRAY_TASK_ID in $MESHTEX_SHARED/library.assets" >&2; exit 2; }
exec make -C "$MESHTEX_SAMPLES" -j "${SLURM_CPUS_PER_TASK:-1}" BIN="$MESHTEX_BIN" OUT="$out" "${goals[@]}"
