#!/usr/bin/env bash
# Fuzz one reader with libFuzzer: scripts/fuzz.sh TARGET SECONDS [JSON]
#                            or: scripts/fuzz.sh --build
#   TARGET   ubo2014 (vtkBTFUBO2014Reader), ubo2014_model
#            (vtkBTFUBO2014ModelReader), sample (vtkBTFSampleReader), model
#            (vtkBTFModelReader) or image_folder (vtkBTFImageFolderReader);
#            the targets are Testing/Fuzzing/fuzz_TARGET.cxx
#   SECONDS  how long to run
#   JSON     where the counts go (default build/benchmarks/fuzz_TARGET.json)
#   --build  only installs clang, builds every target and takes the seeds
#            (ctest's fixture before its short runs)
#
# Builds (and, the first time, configures) a clang build in build-fuzz/ with
# -fsanitize=fuzzer-no-link,address,undefined and VTKBTF_FUZZING on, only
# the target and what it needs (Core and IO), niced. The corpus
# (build-fuzz/corpus/TARGET, kept between runs) starts from seeds: the small
# valid files the IO tests write, which the tests of build/ copy into
# build-fuzz/seeds/ once (delete that folder to take them again). Leaks are
# detected (scripts/lsan.supp lists the libraries' own, with the reason);
# an input over 10 s is a timeout, one over 2 GiB of memory an OOM.
#
# The JSON has the inputs run, the crashes, OOMs, leaks and timeouts (each an
# artifact under build-fuzz/artifacts/TARGET/, which libFuzzer can replay:
# build-fuzz/bin/vtkbtf_fuzz_TARGET ARTIFACT) and the slowest input (seconds,
# kept as build-fuzz/logs/TARGET.slowest.input), by wall clock and by CPU
# time (TARGET.slowest.cpu.input), and the two run again alone. The exit
# status is 1 when the run found anything, 0 when it found nothing, 77 when
# clang cannot be installed. Needs clang and its libFuzzer runtime (installed
# when missing) and scripts/setup.sh's packages.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
MAIN="${VTKBTF_BUILD_DIR:-$ROOT/build}"
FUZZ="${VTKBTF_FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"
USAGE="usage: scripts/fuzz.sh TARGET SECONDS [JSON] | --build"
TARGET="${1:?$USAGE}"
TARGETS="$(sed -n 's/^set(vtkbtf_fuzz_targets \(.*\))$/\1/p' \
  "$ROOT/Testing/Fuzzing/vtkbtfFuzzTargets.cmake")"
BUILD_TARGETS=()
if [ "$TARGET" = --build ]; then
  for name in $TARGETS; do
    BUILD_TARGETS+=("vtkbtf_fuzz_$name")
  done
else
  RUN_SECONDS="${2:?$USAGE}"
  JSON="${3:-$MAIN/benchmarks/fuzz_$TARGET.json}"
  if [[ " $TARGETS " != *" $TARGET "* ]]; then
    echo "fuzz: unknown target '$TARGET' (one of: $TARGETS)" >&2
    exit 2
  fi
  if ! [[ "$RUN_SECONDS" =~ ^[1-9][0-9]*$ ]]; then
    echo "fuzz: SECONDS must be a positive whole number, not '$RUN_SECONDS'" >&2
    exit 2
  fi
  BUILD_TARGETS=("vtkbtf_fuzz_$TARGET")
fi

# clang and its libFuzzer runtime (Debian ships it apart, libclang-rt-N-dev).
probe="$(mktemp -d)"
trap 'rm -rf "$probe"' EXIT
echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' \
  > "$probe/probe.cxx"
if ! clang++ -fsanitize=fuzzer,address,undefined "$probe/probe.cxx" -o "$probe/probe" \
  2>/dev/null; then
  major="$( (clang++ --version 2>/dev/null || true) |
    sed -n 's/.*clang version \([0-9]*\).*/\1/p' | head -1)"
  packages=(clang)
  if [ -n "$major" ]; then
    packages+=("libclang-rt-$major-dev")
  fi
  # Never a password prompt (ctest runs this): without root or
  # password-less sudo, exit status 77, which ctest counts as skipped.
  install() {
    echo "fuzz: installing $*"
    SUDO=()
    if [ "$(id -u)" -ne 0 ]; then
      SUDO=(sudo -n)
    fi
    "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive \
      apt-get install -y --no-install-recommends "$@" ||
      { echo "fuzz: cannot install $* (root or sudo without a password): skipped" >&2; exit 77; }
  }
  install "${packages[@]}"
  if [ -z "$major" ]; then # clang was missing: its runtime now
    major="$(clang++ --version | sed -n 's/.*clang version \([0-9]*\).*/\1/p' | head -1)"
    install "libclang-rt-$major-dev"
  fi
fi

# One configure, build and seeding at a time (ctest may start several runs).
mkdir -p "$FUZZ"
exec 9> "$FUZZ/.fuzz.lock"
flock 9
FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
FLAGS+=" -fno-omit-frame-pointer -gline-tables-only"
if [ ! -f "$FUZZ/build.ninja" ]; then
  cmake -S "$ROOT" -B "$FUZZ" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    "-DCMAKE_C_FLAGS=$FLAGS" "-DCMAKE_CXX_FLAGS=$FLAGS" \
    -DBUILD_TESTING=OFF -DVTKBTF_FUZZING=ON > "$probe/configure.log" 2>&1 ||
    { cat "$probe/configure.log" >&2; exit 1; }
fi
nice -n 10 cmake --build "$FUZZ" -j "${VTKBTF_FUZZ_JOBS:-2}" --target "${BUILD_TARGETS[@]}" \
  > "$probe/build.log" 2>&1 || { tail -50 "$probe/build.log" >&2; exit 1; }

SEEDS="$FUZZ/seeds"
if [ ! -d "$SEEDS" ] && [ -x "$MAIN/bin/vtkBTFIOCxxTests" ]; then
  echo "fuzz: taking seeds from the IO tests of $MAIN"
  mkdir -p "$probe/tests" "$SEEDS.new"
  for test in TestBTFUBO2014Reader TestBTFSampleFile TestBTFModelFile TestBTFImageFolderReader; do
    (cd "$probe/tests" && VTKBTF_FUZZ_SEEDS="$SEEDS.new" \
      "$MAIN/bin/vtkBTFIOCxxTests" "$test" -T "$probe/tests" > /dev/null 2>&1) ||
      echo "fuzz: $test failed; its seeds may be incomplete" >&2
  done
  mv "$SEEDS.new" "$SEEDS"
fi
flock -u 9
if [ "$TARGET" = --build ]; then
  exit 0
fi
CORPUS="$FUZZ/corpus/$TARGET"
ARTIFACTS="$FUZZ/artifacts/$TARGET"
LOGS="$FUZZ/logs"
mkdir -p "$CORPUS" "$ARTIFACTS" "$LOGS" "$SEEDS/$TARGET" "$(dirname "$JSON")"
LOG="$LOGS/$TARGET.log"
SLOWEST="$LOGS/$TARGET.slowest"
rm -f "$SLOWEST" "$SLOWEST.input" "$SLOWEST.cpu" "$SLOWEST.cpu.input"
touch "$probe/start"

# The inputs are written to files: a memory file system when there is one.
if [ -d /dev/shm ] && [ -w /dev/shm ]; then
  export TMPDIR=/dev/shm
fi
export VTKBTF_FUZZ_SLOWEST="$SLOWEST"
# Fast (frame-pointer) stacks for every target: the image folder reader
# refuses a truncated PNG before libpng reads past its end, so OpenImageIO's
# leaking read-error path (scripts/lsan.supp, whose frame only full stacks
# show) is not reached; a leak there would be reported, not suppressed.
# (Full stacks, fast_unwind_on_malloc=0, took half the image folder's time.)
export ASAN_OPTIONS="detect_leaks=1"
export LSAN_OPTIONS="suppressions=$ROOT/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
COMMAND=("$FUZZ/bin/vtkbtf_fuzz_$TARGET" "-max_total_time=$RUN_SECONDS" -max_len=65536
  -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -print_final_stats=1
  "-artifact_prefix=$ARTIFACTS/" "$CORPUS" "$SEEDS/$TARGET")
status=0
nice -n 10 "${COMMAND[@]}" > "$LOG" 2>&1 || status=$?

# The slowest inputs by wall clock and by CPU time, run again alone (twice,
# the second counts: the first pays the process's one-time set-up): on a
# shared machine the wall clock of the run counts other processes' time.
replay=""
for kind in "" .cpu; do
  if [ -f "$SLOWEST$kind.input" ]; then
    # (Without VTKBTF_FUZZ_SLOWEST: the run's figures stay as they are.)
    ms="$(env -u VTKBTF_FUZZ_SLOWEST nice -n 10 "$FUZZ/bin/vtkbtf_fuzz_$TARGET" \
      "$SLOWEST$kind.input" "$SLOWEST$kind.input" 2>&1 |
      sed -n 's/^Executed .* in \([0-9]*\) ms$/\1/p' | tail -1)"
    replay+="${ms:-} "
  fi
done

/usr/bin/python3 - "$TARGET" "$RUN_SECONDS" "$LOG" "$SLOWEST" "$ARTIFACTS" "$probe/start" \
  "$CORPUS" "$SEEDS/$TARGET" "$JSON" "$status" "${COMMAND[*]}" "$replay" <<'EOF'
import json, os, re, sys

(target, seconds, log, slowest, artifacts, start, corpus, seeds, out, status,
 command, replay) = sys.argv[1:]
readers = {"ubo2014": "vtkBTFUBO2014Reader", "ubo2014_model": "vtkBTFUBO2014ModelReader",
           "sample": "vtkBTFSampleReader", "model": "vtkBTFModelReader",
           "image_folder": "vtkBTFImageFolderReader"}
text = open(log, errors="replace").read()
stats = dict(re.findall(r"^stat::(\w+):\s*(\d+)", text, re.M))
# After a crash there are no final stats: the last status line counts.
lines = [int(n) for n in re.findall(r"^#(\d+)\s", text, re.M)]
inputs = int(stats.get("number_of_executed_units", max(lines, default=0)))
started = os.path.getmtime(start)
found = sorted(os.path.join(artifacts, f) for f in os.listdir(artifacts)
               if os.path.getmtime(os.path.join(artifacts, f)) >= started)
def count(kind):
    return sum(1 for f in found if os.path.basename(f).startswith(kind + "-"))
def seconds_in(path):
    return float(open(path).read()) if os.path.exists(path) else None
slow = seconds_in(slowest)
slow_cpu = seconds_in(slowest + ".cpu")
replayed = [int(ms) / 1000.0 for ms in replay.split()]
def figure(value, unit, goal=None):
    entry = {"value": value, "unit": unit}
    if goal is not None:
        entry["goal"] = goal
    return entry
result = {
    "target": target,
    "reader": readers[target],
    "run_seconds": figure(int(seconds), "s"),
    "inputs_run": figure(inputs, "inputs", ">= 1000000 per reader over the long runs"),
    "inputs_per_second": figure(round(inputs / int(seconds), 1), "inputs/s"),
    "crashes": figure(count("crash"), "inputs", 0),
    "ooms": figure(count("oom"), "inputs", 0),
    "leaks": figure(count("leak"), "inputs", 0),
    "timeouts": figure(count("timeout"), "inputs over 10 s", 0),
    "slowest_input": figure(slow, "s (wall clock, during the run)", "< 1"),
    "slowest_input_cpu": figure(slow_cpu, "s (this thread's CPU time, during the run)", "< 1"),
    "slowest_inputs_replayed": figure(max(replayed) if replayed else None,
                                      "s (the two slowest, wall clock, each run again alone)",
                                      "< 1"),
    # libFuzzer's own figure: whole seconds of its longest input (0: all
    # under 1 s, wall clock).
    "libfuzzer_slowest_unit": figure(
        int(stats["slowest_unit_time_sec"]) if "slowest_unit_time_sec" in stats else None,
        "whole s (wall clock)", 0),
    "peak_rss": figure(int(stats["peak_rss_mb"]) if "peak_rss_mb" in stats else None, "MB"),
    "corpus_inputs": figure(len(os.listdir(corpus)), "files"),
    "seed_inputs": figure(len(os.listdir(seeds)), "files"),
    "artifacts": found,
    "fuzzer_exit_status": int(status),
    "log": log,
    "command": command,
}
with open(out, "w") as f:
    json.dump(result, f, indent=2)
    f.write("\n")
print(f"fuzz {target}: {inputs} inputs in {seconds} s, {count('crash')} crashes, "
      f"{count('oom')} OOMs, {count('leak')} leaks, {count('timeout')} timeouts, slowest "
      f"{slow if slow is None else round(slow, 4)} s (CPU "
      f"{slow_cpu if slow_cpu is None else round(slow_cpu, 4)} s, replayed "
      f"{max(replayed) if replayed else None} s) -> {out}")
sys.exit(1 if found or int(status) != 0 else 0)
EOF
