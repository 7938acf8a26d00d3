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
#   scripts/fuzz.sh test                   the CTest suite under ASan + UBSan, but for a few long
#                                          arithmetic tests (below); python_package_test,
#                                          downstream_package_test, downstream_version_check and
#                                          tutorial_test are not registered in this build (they build
#                                          outside projects with their own flags, or run colmap/Python)
#   scripts/fuzz.sh smoke [SECONDS]        every harness for SECONDS each (default 3) from its seeds,
#                                          two at a time (one per core)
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
# Left out of the sanitizer run (they pass in the README's run): tests that repeat arithmetic many
# times over, mostly in their own brute-force references, whose library code other tests run under the
# sanitizers in seconds (the times are under ASan at -O1, 2026-12-23):
#   LineOptaTest.CertifiedOptimum...        10,000 random 6×6 problems, OPTa and the 18-point
#                                            enumeration (15 min); the other OPTa tests run both
#   ReferenceSurfaceTest.LengthWithin...    80 segments × 2,000 brute-force distances (64 s); the library's
#                                            LengthWithin / ParametersWithin / SamplesWithin run in
#                                            IntervalsMatchTheUnionOverEveryPrimitive and the surface
#                                            evaluation tests
#   GeometricVggTest.Coverage.../"corridor" dense sampling of the corridor's coverage (51 s); the
#                                            model_house instance runs the same code
#   LineMetricsTest.Quadrature...           20 trials of adaptive quadrature (24 s);
#                                            CoplanarClosedFormAgreesWithQuadrature runs it
#   IntrinsicsConstraintTest.SigmaAgrees... Monte Carlo over repeated solves (19 s and more); the other
#                                            IntrinsicsConstraint tests run the analysis
#   BundleAdjusterTest.IntrinsicsRefine...  several full solves with intrinsics freed (45 s);
#                                            FreeIntrinsicsWithDistortionNoiseFree and the hybrid tests
#                                            free them
sanitizer_excluded='^(LineOptaTest\.CertifiedOptimumOnRandomAndNearDegenerateProblems'
sanitizer_excluded+='|ReferenceSurfaceTest\.LengthWithinMatchesDenseSamplingAndSamplesWithinCountsLikeBruteForce'
sanitizer_excluded+='|Vgg/GeometricVggTest\.CoverageAgreesWithDenseSamplingWithinItsBound/"corridor"'
sanitizer_excluded+='|LineMetricsTest\.QuadratureMatchesTheArcLengthOfTheProjectedChord'
sanitizer_excluded+='|IntrinsicsConstraintTest\.SigmaAgreesWithTheMonteCarloSpread.*'
sanitizer_excluded+='|BundleAdjusterTest\.IntrinsicsRefineFocalPrincipalPointAndExtraSeparately)$'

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
  # libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link) is not in these flags: the harnesses'
  # CMakeLists.txt gives it to the libraries the harnesses exercise (the readers and the cluster tasks),
  # not to the core's arithmetic, the CLI or the tests, where its comparison hooks only cost time.
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS="$sanitizers -fno-omit-frame-pointer" \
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

# smoke_one NAME SECONDS SCRATCH: one harness's smoke run, its log in SCRATCH; its tail and the saved
# input's place on failure.
smoke_one() {
  local name=$1 seconds=$2 scratch=$3
  run_harness "$name" "$seconds" "$scratch/$name" 2>"$scratch/$name.log" || {
    tail -n 60 "$scratch/$name.log" >&2
    echo "fuzz: $name failed (the input that did it is in $build/artifacts/$name/)" >&2
    return 1
  }
  local runs
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$scratch/$name.log")
  echo "fuzz: $name: ${runs:-?} inputs in ${seconds} s, no failure" >&2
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
    # Two harnesses at a time, one per core (each is one process): half the wall time of one by one.
    mapfile -t names < <(harnesses)
    failed=0
    for ((i = 0; i < ${#names[@]}; i += 2)); do
      pids=()
      for name in "${names[@]:i:2}"; do
        smoke_one "$name" "$seconds" "$scratch" &
        pids+=($!)
      done
      for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
      [ "$failed" = 0 ] || exit 1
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
