#!/usr/bin/env bash
# `plucker run` at scale, against COLMAP's points-only bundle adjustment of the same model (issue 12).
#
#   tools/bench/run_scale.sh [BUILD_DIR] [WORK_DIR]        (defaults: build, /tmp/plucker_run_scale)
#
#  1. track12:  simulate --views 200 --points 50000 --lines 10000 --max-track-length 12 (binary), then
#               `plucker run` under /usr/bin/time -v (wall, peak RSS), then `colmap bundle_adjuster` (3.8) on
#               the same input model: points and poses refined, intrinsics fixed, lines ignored, the tolerances
#               of plucker_ba_bench (function 1e-6, gradient 1e-10, parameter 1e-8, 100 iterations; COLMAP's
#               CLI defaults of 0 would run all 100 iterations);
#  2. every:    the same scene with every view that sees a feature (~24 M residuals): `plucker run` wall and
#               peak RSS (COLMAP is not run on it: a points-only BA of 20 M residuals takes many minutes);
#  3. growth:   `plucker run` wall at 25 … 400 images, 250 points and 50 lines per image, track length 12,
#               and the fitted exponent of wall time in images.
# Prints one line per run; skips COLMAP with a message where it is absent. Set STAGES="track12 every
# growth" (default) to choose.
set -euo pipefail
build=${1:-build}
work=${2:-/tmp/plucker_run_scale}
plucker="$build/bin/plucker"
stages=${STAGES:-"track12 every growth"}
mkdir -p "$work"

# wall seconds, peak RSS (GiB) and CPU seconds (user + system) of a command, from GNU time.
measure() {
  local log="$1"
  shift
  /usr/bin/time -v "$@" > "$log.out" 2> "$log.err" || { echo "FAILED: $* (see $log.err)"; return 1; }
  local wall rss
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, t, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + t[i]; print s}' "$log.err")
  rss=$(awk -F': ' '/Maximum resident set size/ {printf "%.3f", $2 / 1048576}' "$log.err")
  cpu=$(awk -F': ' '/User time|System time/ {s += $2} END {printf "%.2f", s}' "$log.err")
  echo "$wall $rss $cpu"
}

simulate() {  # dir views points lines track
  rm -rf "$1"
  local track=()
  [ "$5" -gt 0 ] && track=(--max-track-length "$5")
  "$plucker" simulate --quiet --format bin --output "$1" --views "$2" --points "$3" --lines "$4" "${track[@]}"
}

run() {  # dir -> "wall rss cpu"
  rm -rf "$1/output"
  measure "$1/run" "$plucker" run --input "$1/input" --output "$1/output" --format bin
}

if [[ " $stages " == *" track12 "* ]]; then
  dir="$work/track12"
  simulate "$dir" 200 50000 10000 12
  read -r wall rss cpu < <(run "$dir")
  echo "track12: plucker run wall ${wall} s (CPU ${cpu} s), peak RSS ${rss} GiB"
  grep -E "refinement|points:|lines:" "$dir/run.err" | sed 's/^/  /'
  if command -v colmap > /dev/null; then
    rm -rf "$dir/colmap" && mkdir -p "$dir/colmap"
    read -r cwall crss ccpu < <(QT_QPA_PLATFORM=offscreen measure "$dir/colmap_ba" colmap bundle_adjuster \
      --input_path "$dir/input" --output_path "$dir/colmap" --BundleAdjustment.max_num_iterations 100 \
      --BundleAdjustment.function_tolerance 1e-6 --BundleAdjustment.gradient_tolerance 1e-10 \
      --BundleAdjustment.parameter_tolerance 1e-8 --BundleAdjustment.refine_focal_length 0 \
      --BundleAdjustment.refine_principal_point 0 --BundleAdjustment.refine_extra_params 0 \
      --BundleAdjustment.refine_extrinsics 1)
    echo "track12: colmap bundle_adjuster (points only) wall ${cwall} s (CPU ${ccpu} s), peak RSS ${crss} GiB"
    grep -E "Iterations|Time|Initial cost|Final cost" "$dir/colmap_ba.out" "$dir/colmap_ba.err" 2>/dev/null | sed 's/^/  /' || true
    awk -v a="$wall" -v b="$cwall" 'BEGIN {printf "track12: plucker run / colmap BA wall = %.3f\n", a / b}'
  else
    echo "track12: colmap: SKIPPED (not on PATH)"
  fi
fi

if [[ " $stages " == *" every "* ]]; then
  dir="$work/every"
  simulate "$dir" 200 50000 10000 0
  read -r wall rss cpu < <(run "$dir")
  echo "every view: plucker run wall ${wall} s (CPU ${cpu} s), peak RSS ${rss} GiB"
  grep -E "refinement|points:|lines:" "$dir/run.err" | sed 's/^/  /'
fi

if [[ " $stages " == *" growth "* ]]; then
  : > "$work/growth.txt"
  for views in 25 50 100 200 400; do
    dir="$work/growth_$views"
    simulate "$dir" "$views" $((250 * views)) $((50 * views)) 12
    read -r wall rss cpu < <(run "$dir")
    echo "growth: $views images, $((250 * views)) points, $((50 * views)) lines: wall ${wall} s, CPU ${cpu} s, peak RSS ${rss} GiB"
    echo "$views $wall $cpu" >> "$work/growth.txt"
    rm -rf "$dir"
  done
  for column in 2 3; do
    awk -v c="$column" '{x = log($1); y = log($c); n++; sx += x; sy += y; sxx += x * x; sxy += x * y}
         END {printf "growth: fitted exponent of %s time in images (25…400): %.3f\n", c == 2 ? "wall" : "CPU",
                     (n * sxy - sx * sy) / (n * sxx - sx * sx)}' "$work/growth.txt"
  done
fi
