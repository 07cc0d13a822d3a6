#!/usr/bin/env bash
# Run one benchmark after building: scripts/benchmark.sh NAME [ARGS...]
#   heightfield    the ray-traced height-field source (C++)
#   factorization  the factorization trade-off (Python)
#   mapper         the GPU mapper's frame rates (C++; rendering without X)
#   synthesis      textons on geometry maps against the full sample (Python)
# Each writes its JSON (and plots) into build/benchmarks/.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${VTKBTF_BUILD_DIR:-$ROOT/build}"
NAME="${1:?usage: scripts/benchmark.sh NAME [ARGS...]}"
shift
"$ROOT/scripts/setup.sh"
mkdir -p "$BUILD/benchmarks"
export PYTHONPATH="$BUILD/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
case "$NAME" in
  heightfield)
    "$BUILD/bin/vtkBTFBenchmarkHeightFieldSource" "$BUILD/benchmarks" "$@" ;;
  factorization)
    xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/python3 \
      "$ROOT/Testing/Benchmarks/benchmark_factorization.py" --output "$BUILD/benchmarks" "$@" ;;
  mapper)
    "$BUILD/bin/vtkBTFBenchmarkMapper" "$BUILD/benchmarks" "$@" ;;
  synthesis)
    /usr/bin/python3 "$ROOT/Testing/Benchmarks/benchmark_synthesis_textons.py" \
      --output "$BUILD/benchmarks" "$@"
    /usr/bin/python3 "$ROOT/Testing/Benchmarks/benchmark_synthesis_retile.py" \
      --output "$BUILD/benchmarks" "$@" ;;
  *)
    echo "unknown benchmark: $NAME" >&2
    exit 2 ;;
esac
