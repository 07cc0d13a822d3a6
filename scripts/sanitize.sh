#!/usr/bin/env bash
# Everything built with AddressSanitizer and UndefinedBehaviorSanitizer in
# build-asan/, then the whole ctest run under them:
#   scripts/sanitize.sh [CTEST ARGS...]     (e.g. -R IO)
#
# scripts/setup.sh installs the packages, configures build-asan/ (the first
# time, with the sanitizer flags from the environment) and builds it, niced.
# Any undefined behaviour stops the program (-fno-sanitize-recover). The C++
# test executables run with leak detection on (scripts/lsan.supp lists the
# system libraries' own leaks, with the reason); the other tests run
# /usr/bin/python3 or cmake, which are not instrumented, so the sanitizer
# runtime is preloaded into every test and leaks are checked only in the
# C++ executables (through a per-executable options file: the interpreter's
# own allocations would be reported). libstdc++ is preloaded with the
# runtime: Python does not link it, and ASan's __cxa_throw interceptor, set up
# before libstdc++ is loaded, would otherwise abort at the first C++ exception
# that an instrumented module throws (CHECK failed: real___cxa_throw != 0).
# The fuzz tests (label fuzz) are left out:
# scripts/fuzz.sh runs them sanitized in their own build. The exit status is
# ctest's.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ASAN="${VTKBTF_ASAN_BUILD_DIR:-$ROOT/build-asan}"
FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1"

# -O1 rather than Release's -O3: the sanitizers' usual level, and the CGAL
# and Eigen sources compile several times faster instrumented (an -O3 ASan
# build took over an hour on two cores).
configure() {
  cmake -S "$ROOT" -B "$ASAN" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_C_FLAGS="$FLAGS" -DCMAKE_CXX_FLAGS="$FLAGS" \
    -DCMAKE_C_FLAGS_RELEASE="-O1 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_MODULE_LINKER_FLAGS="-fsanitize=address,undefined" > /dev/null
}
# setup.sh installs the packages that are missing and builds build-asan/;
# it configures only a folder that has no build.ninja, so build-asan/ is
# configured here first wherever cmake already runs (and again after
# setup.sh where it did not).
configured=0
if command -v cmake > /dev/null && configure; then
  configured=1
fi
CFLAGS="$FLAGS" CXXFLAGS="$FLAGS" LDFLAGS="-fsanitize=address,undefined" \
  VTKBTF_BUILD_DIR="$ASAN" nice -n 10 "$ROOT/scripts/setup.sh"
if [ "$configured" = 0 ]; then
  configure
  nice -n 10 cmake --build "$ASAN" -j "$(nproc)"
fi

# ASAN_OPTIONS reads OPTIONS/<executable name>.options where there is one.
OPTIONS="$ASAN/sanitizer-options"
rm -rf "$OPTIONS"
mkdir -p "$OPTIONS"
for test in "$ASAN"/bin/*CxxTests; do
  echo "detect_leaks=1" > "$OPTIONS/$(basename "$test").options"
done
export ASAN_OPTIONS="detect_leaks=0:include_if_exists=$OPTIONS/%b.options"
export LSAN_OPTIONS="suppressions=$ROOT/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$ASAN"
# The fixtures' set-up (cmake -E tar extracting the CGAL meshes) hangs with
# the runtime preloaded: it runs first, without it, and not again.
ctest --output-on-failure -R ExtractCGALMeshes
PRELOAD="$(g++ -print-file-name=libasan.so) $(g++ -print-file-name=libstdc++.so)"
xvfb-run -a -s "-screen 0 1280x1024x24" env LD_PRELOAD="$PRELOAD" \
  nice -n 10 ctest --output-on-failure --timeout 1800 -j "$(nproc)" -LE fuzz -FS ".*" -E ExtractCGALMeshes "$@"
