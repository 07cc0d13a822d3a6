#!/usr/bin/env bash
# Run one benchmark after building: scripts/benchmark.sh NAME [ARGS...]
#   heightfield    the ray-traced height-field source (C++)
#   factorization  the factorization trade-off (Python)
#   mapper         the GPU mapper's frame rates (C++; rendering without X)
#   synthesis      textons, retiling, synthesis search and per-stage costs (Python)
#   splat          per-vertex G' splatted into atlas textures: error, seams, time (Python)
#   atlas          the automatic atlas on three CGAL meshes against xatlas in the same run
#                  (Python; without the xatlas package, bunny00 against xatlas's figures
#                  measured outside the project)
#   end-to-end     a pattern synthesized on the bunny through the atlas to the GPU mapper:
#                  PSNR against the per-vertex shading, frame time against a plain mapper (Python)
# Each writes its JSON (and plots) into build/benchmarks/. The Python ones run
# VTKBTF_PYTHON (default /usr/bin/python3, the interpreter VTK is built for;
# e.g. a virtual environment with the system site packages and scikit-learn
# for factorization --scikit-learn-only, or xatlas for atlas: made with
# /usr/bin/python3 -m venv --system-site-packages DIR && DIR/bin/pip install xatlas).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${VTKBTF_BUILD_DIR:-$ROOT/build}"
NAME="${1:?usage: scripts/benchmark.sh NAME [ARGS...]}"
shift
"$ROOT/scripts/setup.sh"
mkdir -p "$BUILD/benchmarks"
export PYTHONPATH="$BUILD/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
PYTHON="${VTKBTF_PYTHON:-/usr/bin/python3}"
case "$NAME" in
  heightfield)
    "$BUILD/bin/vtkBTFBenchmarkHeightFieldSource" "$BUILD/benchmarks" "$@" ;;
  factorization)
    xvfb-run -a -s "-screen 0 1280x1024x24" "$PYTHON" \
      "$ROOT/Testing/Benchmarks/benchmark_factorization.py" --output "$BUILD/benchmarks" "$@" ;;
  mapper)
    "$BUILD/bin/vtkBTFBenchmarkMapper" "$BUILD/benchmarks" "$@" ;;
  synthesis)
    # synthesis [PART] [ARGS...]: PART one of textons, retile, search, stages
    # (default all of them, which take only --quick).
    parts="textons retile search stages"
    case "${1:-}" in
      textons|retile|search|stages) parts="$1"; shift ;;
    esac
    for part in $parts; do
      "$PYTHON" "$ROOT/Testing/Benchmarks/benchmark_synthesis_$part.py" \
        --output "$BUILD/benchmarks" "$@"
    done ;;
  splat)
    "$PYTHON" "$ROOT/Testing/Benchmarks/benchmark_splat.py" --output "$BUILD/benchmarks" "$@" ;;
  atlas)
    "$PYTHON" "$ROOT/Testing/Benchmarks/benchmark_atlas.py" \
      --output "$BUILD/benchmarks" "$@" ;;
  end-to-end)
    "$PYTHON" "$ROOT/Testing/Benchmarks/benchmark_end_to_end.py" \
      --output "$BUILD/benchmarks" "$@" ;;
  *)
    echo "unknown benchmark: $NAME" >&2
    exit 2 ;;
esac
