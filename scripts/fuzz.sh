#!/usr/bin/env bash
# The sanitizer configuration: clang 14, AddressSanitizer + UndefinedBehaviorSanitizer (with
# float-cast-overflow, which GCC's -fsanitize=undefined leaves out) and libFuzzer coverage, in
# build-fuzz/ (-O1, no benchmarks). Usage:
#   scripts/fuzz.sh build                  configure and build build-fuzz/ (tests, tools, harnesses)
#   scripts/fuzz.sh test                   the whole CTest suite under ASan + UBSan
#   scripts/fuzz.sh smoke [SECONDS]        every harness for SECONDS (default 3) from its seeds
#   scripts/fuzz.sh run NAME [SECONDS] [libFuzzer flags...]
#                                          one harness (e.g. images_text) for SECONDS (default: until
#                                          stopped), keeping its corpus in build-fuzz/corpus/NAME and
#                                          crashes in build-fuzz/artifacts/NAME
#   scripts/fuzz.sh all [SECONDS]          build, test, smoke (what .ci/run does)
# Harnesses: tests/fuzz/*_fuzzer.cc; seeds (made by plucker, checked by CTest): tests/fuzz/corpus/.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-fuzz
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

configure_and_build() {
  scripts/setup.sh
  local sanitizers="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all"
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
    basename "$source" .cc
  done
}

# run_harness NAME SECONDS WORK_DIR [flags...]: the harness on WORK_DIR (new inputs go there) and its
# seeds (read only).
run_harness() {
  local name=$1 seconds=$2 work=$3
  shift 3
  local seeds="tests/fuzz/corpus/${name%_fuzzer}"
  local artifacts="$build/artifacts/${name%_fuzzer}"
  mkdir -p "$work" "$artifacts"
  local time_flag=()
  if [ "$seconds" != "0" ]; then time_flag=(-max_total_time="$seconds"); fi
  "$build/bin/$name" "${time_flag[@]}" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$@" "$work" "$seeds"
}

command=${1:-all}
case "$command" in
  build) configure_and_build ;;
  test) ctest --test-dir "$build" --output-on-failure -j2 ;;
  smoke)
    seconds=${2:-3}
    scratch=$(mktemp -d)
    trap 'rm -rf "$scratch"' EXIT
    for name in $(harnesses); do
      echo "fuzz: $name for ${seconds} s" >&2
      run_harness "$name" "$seconds" "$scratch/$name" 2>"$scratch/$name.log" || {
        tail -n 60 "$scratch/$name.log" >&2
        echo "fuzz: $name failed (the input that did it is in $build/artifacts/)" >&2
        exit 1
      }
      grep -E "stat::number_of_executed_runs" "$scratch/$name.log" >&2 || true
    done
    ;;
  run)
    name=${2:?usage: scripts/fuzz.sh run NAME [SECONDS] [libFuzzer flags...]}
    name=${name%_fuzzer}_fuzzer
    seconds=${3:-0}
    shift $(( $# >= 3 ? 3 : 2 ))
    run_harness "$name" "$seconds" "$build/corpus/${name%_fuzzer}" "$@"
    ;;
  all)
    configure_and_build
    ctest --test-dir "$build" --output-on-failure -j2
    "$0" smoke "${2:-3}"
    ;;
  *)
    sed -n '2,14p' "$0" >&2
    exit 2
    ;;
esac
