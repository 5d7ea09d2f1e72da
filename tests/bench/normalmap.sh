#!/usr/bin/env bash
# meshtex-normalmap (image-only mode): speed per filter at 1k, 4k and 8k on
# one and two threads, angular error against analytic plane waves per filter
# and output depth, and NVTT 2.0's conversion side by side (when the build
# found libnvtt-dev). Prints Markdown; takes about two minutes on 2 cores
# (NVTT alone needs ~15 s at 4k).
# Usage: tests/bench/normalmap.sh [BUILD_DIR] [SIZES...]
set -euo pipefail
build=${1:-build}
shift || true
"$build/bin/meshtex-bench-normalmap" "$@"
