#!/usr/bin/env bash
# Set up and build, then run every test (C++, Python, image tests) under
# ctest. Rendering tests get a virtual X display from xvfb-run.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${VTKBTF_BUILD_DIR:-$ROOT/build}"
"$ROOT/scripts/setup.sh"
cd "$BUILD"
xvfb-run -a -s "-screen 0 1280x1024x24" \
  ctest --output-on-failure --timeout 600 -j "$(nproc)" "$@"
