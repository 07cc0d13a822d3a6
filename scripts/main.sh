#!/usr/bin/env bash
# The main job: set up and build, then generate the built-in BTF samples and
# write their figures and report into build/main (or the folder given).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${VTKBTF_BUILD_DIR:-$ROOT/build}"
"$ROOT/scripts/setup.sh"
OUTPUT="${1:-$BUILD/main}"
shift $(($# > 0 ? 1 : 0))
export PYTHONPATH="$BUILD/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
# The renderings need a display: a virtual one unless there is one.
DISPLAY_WRAPPER=()
if [ -z "${DISPLAY:-}" ]; then
  DISPLAY_WRAPPER=(xvfb-run -a -s "-screen 0 1280x1024x24")
fi
"${DISPLAY_WRAPPER[@]}" /usr/bin/python3 -m vtkbtf main --output "$OUTPUT" "$@"
