#!/usr/bin/env bash
# The sanitizer configuration and the fuzzers. One instrumented build, build-asan/: clang 14 with
# AddressSanitizer + UndefinedBehaviorSanitizer (-fsanitize=address,undefined,float-cast-overflow: GCC's
# -fsanitize=undefined leaves float-cast-overflow out; UBSan's object-size check is left out, see
# configure_and_build) and libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link), -O1, no
# benchmarks. It holds the whole test suite and the libFuzzer harnesses of tests/fuzz/ (one per reader;
# seeds in tests/fuzz/corpus/, made by plucker itself: make_fuzz_seeds, checked by CTest). Any sanitizer
# report aborts the process (halt_on_error).
#
# Usage:
#   scripts/fuzz.sh build                  configure and build build-asan/ (tests, tools, harnesses)
#   scripts/fuzz.sh test                   the CTest suite under ASan + UBSan, but for one long
#                                          arithmetic test (below); python_package_test,
#                                          downstream_package_test, downstream_version_check and
#                                          tutorial_test are not registered in this build (they build
#                                          outside projects with their own flags, or run colmap/Python)
#   scripts/fuzz.sh smoke [SECONDS]        every harness for SECONDS each (default 3) from its seeds
#   scripts/fuzz.sh run NAME [SECONDS] [libFuzzer flags...]
#                                          one harness (e.g. images_text) for SECONDS (default 0: until
#                                          stopped with Ctrl-C), growing its corpus in
#                                          build-asan/corpus/NAME; a crash is saved in
#                                          build-asan/artifacts/NAME/ and reproduced by
#                                          build-asan/bin/NAME_fuzzer FILE
#   scripts/fuzz.sh list                   the harness names
#   scripts/fuzz.sh all [SECONDS]          build, test, smoke (what .ci/run does)
# Long runs, e.g. every harness for an hour, two at a time (one per core):
#   scripts/fuzz.sh build
#   scripts/fuzz.sh list | xargs -P 2 -I{} scripts/fuzz.sh run {} 3600
# or one harness on both cores: scripts/fuzz.sh run lines2d_text 0 -jobs=2 -workers=2
set -euo pipefail
cd "$(dirname "$0")/.."
build=${PLUCKER_ASAN_BUILD:-build-asan}
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# Leaks inside system libraries (each one explained in the file).
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0}"
# Left out of the sanitizer run (they pass in the README's run): LineOptaTest.CertifiedOptimum... solves
# 10,000 random 6×6 problems twice (OPTa and the 18-point enumeration): 15 min under ASan at -O1, for
# arithmetic the other OPTa tests run through the same code in seconds.
sanitizer_excluded='^LineOptaTest\.CertifiedOptimumOnRandomAndNearDegenerateProblems$'

configure_and_build() {
  scripts/setup.sh
  # UBSan's object-size check is left out: ASan already catches the out-of-bounds accesses it looks for
  # (on the heap, the stack and globals, whatever the compiler knows of the object's size), and the
  # check keeps clang from inlining Eigen's small fixed-size operations, which made the image and
  # geometry tests 2.5x slower (an Eigen transform loop at -O1: 5.4 s with it, 2.1 s without, 0.24 s
  # under ASan alone). Every other UBSan check stays.
  local sanitizers="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize=object-size -fno-sanitize-recover=all"
  local shared=()
  if [ -n "${PLUCKER_SHARED_DIR:-}" ]; then shared=(-DPLUCKER_SHARED_DIR="$PLUCKER_SHARED_DIR"); fi
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS="$sanitizers -fsanitize=fuzzer-no-link -fno-omit-frame-pointer" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
    -DCMAKE_EXE_LINKER_FLAGS="$sanitizers" -DCMAKE_SHARED_LINKER_FLAGS="$sanitizers" \
    -DPLUCKER_BUILD_BENCHMARKS=OFF -DPLUCKER_BUILD_FUZZERS=ON -DPLUCKER_SANITIZE=ON "${shared[@]}" >/dev/null
  cmake --build "$build" -j2
}

harnesses() {
  for source in tests/fuzz/*_fuzzer.cc; do
    local name
    name=$(basename "$source" .cc)
    echo "${name%_fuzzer}"
  done
}

# run_harness NAME SECONDS WORK_DIR [flags...]: the harness on WORK_DIR (new inputs go there) and its
# seeds (read only).
run_harness() {
  local name=$1 seconds=$2 work=$3
  shift 3
  local seeds="tests/fuzz/corpus/$name"
  local artifacts="$build/artifacts/$name"
  mkdir -p "$work" "$artifacts"
  local time_flag=()
  if [ "$seconds" != "0" ]; then time_flag=(-max_total_time="$seconds"); fi
  "$build/bin/${name}_fuzzer" "${time_flag[@]}" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$@" "$work" "$seeds"
}

command=${1:-all}
case "$command" in
  build) configure_and_build ;;
  test) ctest --test-dir "$build" --output-on-failure -j2 -E "$sanitizer_excluded" ;;
  list) harnesses ;;
  smoke)
    seconds=${2:-3}
    scratch=$(mktemp -d)
    trap 'rm -rf "$scratch"' EXIT
    for name in $(harnesses); do
      run_harness "$name" "$seconds" "$scratch/$name" 2>"$scratch/$name.log" || {
        tail -n 60 "$scratch/$name.log" >&2
        echo "fuzz: $name failed (the input that did it is in $build/artifacts/$name/)" >&2
        exit 1
      }
      runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$scratch/$name.log")
      echo "fuzz: $name: ${runs:-?} inputs in ${seconds} s, no failure" >&2
    done
    ;;
  run)
    name=${2:?usage: scripts/fuzz.sh run NAME [SECONDS] [libFuzzer flags...]}
    name=${name%_fuzzer}
    seconds=${3:-0}
    shift $(( $# >= 3 ? 3 : 2 ))
    run_harness "$name" "$seconds" "$build/corpus/$name" "$@"
    ;;
  all)
    configure_and_build
    "$0" test
    "$0" smoke "${2:-3}"
    ;;
  *)
    sed -n '2,28p' "$0" >&2
    exit 2
    ;;
esac
