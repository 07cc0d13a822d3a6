#!/usr/bin/env bash
# The main job: set up and build, then generate the built-in BTF samples and
# write their figures and report into build/main (or the folder given).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${VTKBTF_BUILD_DIR:-$ROOT/build}"
"$ROOT/scripts/setup.sh"
OUTPUT="${1:-$BUILD/main}"
PYTHONPATH="$BUILD/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}" \
  /usr/bin/python3 -m vtkbtf main --output "$OUTPUT"
