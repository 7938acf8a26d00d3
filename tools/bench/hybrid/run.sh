#!/usr/bin/env bash
# The hybrid bundle-adjustment benchmark: do plucker's lines make real cameras better?
#
#   tools/bench/hybrid/run.sh [--work DIR] [--scenes castle-P30,Herz-Jesus-P25,model_house]
#                             [--shared DIR] [--plucker BIN] [--python PY] [--repeats N]
#                             [--configs a,b,...] [--threads N] [--lock FILE]
#                             [--rebuild-models] [--models-only] [--limap-python PY]
#
# For each scene: a COLMAP 3.8 model built from the images (cached in WORK/<scene>/sparse_model and
# reused: the mapper is not deterministic, so every configuration starts from the same model), the
# ground-truth cameras as a COLMAP model, every configuration run from that model (timed, each
# `--repeats` times: the first run's cameras are judged, the time is the median), and every
# result compared with the truth by compare_cameras.py. The table is printed and written to
# WORK/results.md and WORK/results.csv; docs/ceres.md has the results. Configuration l, the peer,
# runs LIMAP 2.0's point + line adjuster (limap_hybrid_ba.py) on f's map with a Python that has
# pylimap (--limap-python, default WORK/limap-venv/bin/python; skipped, and said so, without one).
# The house's outputs are judged a second time, against VGG's corner tracks re-adjusted by COLMAP under
# one SIMPLE_RADIAL camera and 30 bootstrap samples of them (house_reference_bootstrap.py), in
# WORK/model_house/second_reference.txt.
set -euo pipefail
# The whole script is one brace group, so bash reads it all before running it: editing this file
# during a (long) run does not change what the run does.
{

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPO="$(cd "$HERE/../../.." && pwd)"
WORK="${BENCH_WORK:-$REPO/../bench-hybrid}"  # outside the repository: models and runs are data
SHARED="$REPO/../shared"
PLUCKER="$REPO/build/bin/plucker"
SCENES="castle-P30,Herz-Jesus-P25,model_house"
CONFIGS="a,b,c,d,k,e,f,g,h,m,i,j,l"
REPEATS=3
THREADS=2
LOCK="${BENCH_LOCK-/tmp/plucker-heavy.lock}"  # --lock "" runs without one
PY=""
LIMAP_PY=""
REBUILD=0
MODELS_ONLY=0

usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; }

while [[ $# -gt 0 ]]; do
  case "$1" in
    --work) WORK="$2"; shift 2 ;;
    --scenes) SCENES="$2"; shift 2 ;;
    --shared) SHARED="$2"; shift 2 ;;
    --plucker) PLUCKER="$2"; shift 2 ;;
    --python) PY="$2"; shift 2 ;;
    --repeats) REPEATS="$2"; shift 2 ;;
    --configs) CONFIGS="$2"; shift 2 ;;
    --threads) THREADS="$2"; shift 2 ;;
    --lock) LOCK="$2"; shift 2 ;;
    --rebuild-models) REBUILD=1; shift ;;
    --limap-python) LIMAP_PY="$2"; shift 2 ;;
    --models-only) MODELS_ONLY=1; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "run.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done

say() { echo "[hybrid-bench] $*"; }

# --- what is needed, or a clear skip ----------------------------------------------------------
if [[ ! -d "$SHARED/data" ]]; then
  say "SKIP: the shared data folder $SHARED/data is absent (pass --shared DIR)"; exit 0
fi
if ! command -v colmap > /dev/null 2>&1; then
  say "SKIP: colmap is not installed (the benchmark builds its models with COLMAP 3.8)"; exit 0
fi
if [[ $MODELS_ONLY -eq 0 && ! -x "$PLUCKER" ]]; then
  say "ERROR: no plucker binary at $PLUCKER (build first: scripts/build.sh, or pass --plucker BIN)" >&2
  exit 1
fi
export QT_QPA_PLATFORM=offscreen
mkdir -p "$WORK"
WORK="$(cd "$WORK" && pwd)"

# Heavy steps run under the lock file when one is given (shared machines); the lock wraps the
# timer, so waiting for it is not timed.
heavy() { if [[ -n "$LOCK" ]]; then flock "$LOCK" "$@"; else "$@"; fi; }

# A Python 3 with numpy: the one given, python3 when it has numpy, else a venv in WORK.
if [[ -z "$PY" ]]; then
  if python3 -c 'import numpy' > /dev/null 2>&1; then
    PY=python3
  else
    if [[ ! -x "$WORK/venv/bin/python" ]] || ! "$WORK/venv/bin/python" -c 'import numpy' > /dev/null 2>&1; then
      say "python3 has no numpy: making a venv with numpy in $WORK/venv"
      python3 -m venv "$WORK/venv"
      heavy "$WORK/venv/bin/pip" install --quiet numpy
    fi
    PY="$WORK/venv/bin/python"
  fi
fi

timed() { heavy "$PY" "$HERE/timed.py" "$@"; }
median_time() {  # median wall time of the given TIME.json files
  "$PY" - "$@" <<'EOF'
import json, statistics, sys
print(statistics.median(json.load(open(p))["wall_s"] for p in sys.argv[1:]))
EOF
}
want() { [[ ",$CONFIGS," == *",$1,"* ]]; }

say "work folder $WORK; plucker $("$PLUCKER" --version 2>&1 | head -1 || true); $(colmap -h 2>&1 | grep -m1 COLMAP)"
say "scenes $SCENES; configurations $CONFIGS; $REPEATS repeats; $THREADS threads${LOCK:+; heavy steps under $LOCK}"

scene_images() {
  case "$1" in
    castle-P30|Herz-Jesus-P25) echo "$SHARED/data/strecha/$1/images" ;;
    model_house) echo "$SHARED/data/vgg/model_house/images" ;;
    *) echo "" ;;
  esac
}

# --- 1. the COLMAP model, cached ----------------------------------------------------------------
build_model() {
  local scene="$1" images="$2" dir="$WORK/$1"
  local model="$dir/sparse_model"
  if [[ $REBUILD -eq 0 && -f "$model/cameras.bin" && -f "$dir/model_choice.json" ]]; then
    say "$scene: cached COLMAP model $model (--rebuild-models to make a new one)"
    return 0
  fi
  rm -rf "$dir/colmap" "$model"
  mkdir -p "$dir/colmap/sparse"
  local log="$dir/colmap/colmap.log"
  say "$scene: COLMAP feature extraction, exhaustive matching, mapper (log $log)"
  timed --out "$dir/colmap/time_features.json" --log "$log" -- colmap feature_extractor \
    --database_path "$dir/colmap/database.db" --image_path "$images" \
    --ImageReader.single_camera 1 --ImageReader.camera_model SIMPLE_RADIAL \
    --SiftExtraction.use_gpu 0 --SiftExtraction.num_threads "$THREADS"
  timed --out "$dir/colmap/time_matching.json" --log "$log" --append -- colmap exhaustive_matcher \
    --database_path "$dir/colmap/database.db" --SiftMatching.use_gpu 0 --SiftMatching.num_threads "$THREADS"
  timed --out "$dir/colmap/time_mapper.json" --log "$log" --append -- colmap mapper \
    --database_path "$dir/colmap/database.db" --image_path "$images" --output_path "$dir/colmap/sparse" \
    --Mapper.num_threads "$THREADS"
  "$PY" "$HERE/select_model.py" --sparse "$dir/colmap/sparse" --images "$images" --output "$model" \
    --report "$dir/model_choice.json" | sed "s/^/[hybrid-bench] $scene: /"
}

# --- 2. the reference (ground-truth cameras) ----------------------------------------------------
build_reference() {
  local scene="$1" dir="$WORK/$1"
  case "$scene" in
    castle-P30|Herz-Jesus-P25)
      "$PY" "$HERE/strecha_reference.py" --scene "$SHARED/data/strecha/$scene" --output "$dir/gt_reference" \
        > /dev/null
      echo "$dir/gt_reference" ;;
    model_house)
      "$PLUCKER" import-vgg --input "$SHARED/data/vgg/model_house" --output "$dir/vgg" --overwrite --quiet
      echo "$dir/vgg/reference" ;;
  esac
}

# The house's second reference (docs/ceres.md): VGG's corner tracks re-adjusted under one
# SIMPLE_RADIAL camera, and 30 bootstrap samples of them; every kept output judged against each, with
# g against h when both ran. Written to WORK/model_house/second_reference.txt.
second_reference() {
  local estimates=() run
  for run in "$RUNS"/*/; do
    [[ -d "$run/out" ]] && estimates+=(--estimate "$(basename "$run" | cut -d_ -f1)=$run/out")
  done
  [[ ${#estimates[@]} -eq 0 ]] && return 0
  local ratio=()
  [[ -d "$RUNS/g_run_images/out" && -d "$RUNS/h_run_no_images/out" ]] && ratio=(--ratio g/h)
  if "$PY" "$HERE/house_reference_bootstrap.py" --vgg "$SHARED/data/vgg/model_house" \
      --work "$SCENE_DIR/second_reference" --samples 30 "${estimates[@]}" "${ratio[@]}" \
      > "$SCENE_DIR/second_reference.txt" 2>&1; then
    say "$SCENE: judged by VGG's re-adjusted corner tracks too ($SCENE_DIR/second_reference.txt):"
    grep -E '^(all|g/h)' "$SCENE_DIR/second_reference.txt" | sed 's/^/    /'
  else
    say "$SCENE: the second reference failed (log $SCENE_DIR/second_reference.txt)"
  fi
}

# --- 3. the configurations ----------------------------------------------------------------------
# run_repeated NAME STEP COMMAND...: COMMAND with OUT standing for the output folder, REPEATS times;
# the first output is kept as runs/NAME/STEP, the later ones are removed after their time is taken.
run_repeated() {
  local name="$1" step="$2"; shift 2
  local dir="$RUNS/$name"
  mkdir -p "$dir"
  local k
  for ((k = 1; k <= REPEATS; k++)); do
    local out="$dir/$step"
    [[ $k -gt 1 ]] && out="$dir/$step.repeat$k"
    rm -rf "$out"
    local argv=()
    local a
    for a in "$@"; do argv+=("${a//@OUT@/$out}"); done
    [[ "${argv[0]}" == colmap ]] && mkdir -p "$out"  # colmap bundle_adjuster wants an existing folder
    if ! timed --out "$dir/time_$step.$k.json" --log "$dir/$step.$k.log" -- "${argv[@]}"; then
      say "$SCENE: $name: $step failed (log $dir/$step.$k.log):"
      tail -5 "$dir/$step.$k.log" | sed 's/^/    /'
      return 1
    fi
    if [[ $k -gt 1 ]]; then
      "$PY" "$HERE/compare_cameras.py" --reference "$REFERENCE" --estimate "$out" --scale "$SCALE" \
        --json "$dir/compare_$step.repeat$k.json" > /dev/null || true
      rm -rf "$out"
    fi
  done
}

refine_flags=(--refine-poses --refine-intrinsics)

run_config() {
  local c="$1" M="$SCENE_DIR/sparse_model" I="$IMAGES"
  case "$c" in
    a) mkdir -p "$RUNS/a_colmap"; rm -rf "$RUNS/a_colmap/out"; cp -r "$M" "$RUNS/a_colmap/out" ;;
    b) run_repeated b_points_pp_held out "$PLUCKER" refine --input "$M" --output @OUT@ "${refine_flags[@]}" \
         --loss none --threads "$THREADS" ;;
    c) run_repeated c_points_pp out "$PLUCKER" refine --input "$M" --output @OUT@ "${refine_flags[@]}" \
         --refine-principal-point --loss none --threads "$THREADS" ;;
    # The default loss (auto: Cauchy at max(1 px, 2 sigma) of each kind's residuals), points only.
    k) run_repeated k_points_pp_auto out "$PLUCKER" refine --input "$M" --output @OUT@ "${refine_flags[@]}" \
         --refine-principal-point --threads "$THREADS" ;;
    d) run_repeated d_points_pp_cauchy out "$PLUCKER" refine --input "$M" --output @OUT@ "${refine_flags[@]}" \
         --refine-principal-point --loss cauchy:1 --threads "$THREADS" ;;
    e) run_repeated e_colmap_ba_pp out colmap bundle_adjuster --input_path "$M" --output_path @OUT@ \
         --BundleAdjustment.refine_focal_length 1 --BundleAdjustment.refine_principal_point 1 \
         --BundleAdjustment.refine_extra_params 1 --BundleAdjustment.refine_extrinsics 1 ;;
    f) run_repeated f_map_lines lines "$PLUCKER" map-lines --input "$M" --images "$I" --output @OUT@ \
         --threads "$THREADS"
       local L="$RUNS/f_map_lines/lines"
       run_repeated f1_lines_pp out "$PLUCKER" refine --input "$L" --output @OUT@ "${refine_flags[@]}" \
         --refine-principal-point --loss none --threads "$THREADS"
       run_repeated f2_lines_pp_cauchy out "$PLUCKER" refine --input "$L" --output @OUT@ "${refine_flags[@]}" \
         --refine-principal-point --loss cauchy:1 --threads "$THREADS"
       # Each kind its own loss: the plain loss on COLMAP's filtered points, Cauchy on the lines.
       run_repeated f3_lines_pp_kind_losses out "$PLUCKER" refine --input "$L" --output @OUT@ "${refine_flags[@]}" \
         --refine-principal-point --point-loss none --line-loss cauchy:1 --threads "$THREADS"
       # The default loss (auto) on both kinds: what `run --images` solves after mapping.
       run_repeated f4_lines_pp_auto out "$PLUCKER" refine --input "$L" --output @OUT@ "${refine_flags[@]}" \
         --refine-principal-point --threads "$THREADS" ;;
    # Filtering between two passes (--filter-outliers) instead of a robust loss: points only, then the
    # lines of configuration f (run f first).
    i) run_repeated i_points_pp_filter out "$PLUCKER" refine --input "$M" --output @OUT@ "${refine_flags[@]}" \
         --refine-principal-point --filter-outliers --loss none --threads "$THREADS" ;;
    j) local L="$RUNS/f_map_lines/lines"
       [[ -d "$L" ]] || { say "$SCENE: configuration j needs f's map ($L)"; return 1; }
       run_repeated j_lines_pp_filter out "$PLUCKER" refine --input "$L" --output @OUT@ "${refine_flags[@]}" \
         --refine-principal-point --filter-outliers --loss none --threads "$THREADS"
       run_repeated j2_lines_pp_filter_line_cauchy out "$PLUCKER" refine --input "$L" --output @OUT@ \
         "${refine_flags[@]}" --refine-principal-point --filter-outliers --point-loss none --line-loss cauchy:1 \
         --threads "$THREADS" ;;
    g) run_repeated g_run_images out "$PLUCKER" run --input "$M" --images "$I" --output @OUT@ \
         "${refine_flags[@]}" --refine-principal-point --threads "$THREADS" ;;
    h) run_repeated h_run_no_images out "$PLUCKER" run --input "$M" --output @OUT@ \
         "${refine_flags[@]}" --refine-principal-point --threads "$THREADS" ;;
    # g with the two opt-in line options of 2026-12-24 (docs/ceres.md, "Edge samples from the detector").
    m) run_repeated m_run_images_polarity_samples out "$PLUCKER" run --input "$M" --images "$I" --output @OUT@ \
         "${refine_flags[@]}" --refine-principal-point --polarity --edge-samples 6 --threads "$THREADS" ;;
    # The peer: LIMAP 2.0's adjuster on the same map (run f first), points only and with the lines.
    l) local L="$RUNS/f_map_lines/lines" P="${LIMAP_PY:-$WORK/limap-venv/bin/python}"
       [[ -d "$L" ]] || { say "$SCENE: configuration l needs f's map ($L)"; return 1; }
       if ! "$P" -c 'import limap' > /dev/null 2>&1; then
         say "$SCENE: SKIP configuration l: no pylimap in $P (python3 -m venv DIR && DIR/bin/pip install pylimap," \
             "then --limap-python DIR/bin/python)"
         return 0
       fi
       run_repeated l1_limap_points out "$P" "$HERE/limap_hybrid_ba.py" --model "$L" --output @OUT@ --no-lines \
         --threads "$THREADS"
       run_repeated l2_limap_lines out "$P" "$HERE/limap_hybrid_ba.py" --model "$L" --output @OUT@ \
         --threads "$THREADS" ;;
    *) say "unknown configuration $c" >&2; return 1 ;;
  esac
}

# --- the scenes ---------------------------------------------------------------------------------
IFS=',' read -r -a scene_list <<< "$SCENES"
IFS=',' read -r -a config_list <<< "$CONFIGS"
done_scenes=()
for SCENE in "${scene_list[@]}"; do
  IMAGES="$(scene_images "$SCENE")"
  if [[ -z "$IMAGES" ]]; then say "unknown scene $SCENE (known: castle-P30, Herz-Jesus-P25, model_house)" >&2; exit 2; fi
  if [[ ! -d "$IMAGES" ]]; then say "SKIP $SCENE: its images are not at $IMAGES"; continue; fi
  SCENE_DIR="$WORK/$SCENE"
  RUNS="$SCENE_DIR/runs"
  mkdir -p "$SCENE_DIR"
  build_model "$SCENE" "$IMAGES"
  if [[ $MODELS_ONLY -eq 1 ]]; then continue; fi
  REFERENCE="$(build_reference "$SCENE")"
  case "$SCENE" in model_house) SCALE=1 ;; *) SCALE=1000 ;; esac  # strecha: metres -> mm
  for c in "${config_list[@]}"; do
    say "$SCENE: configuration $c"
    run_config "$c" || say "$SCENE: configuration $c failed; the table leaves it out"
  done
  # every kept output against the truth
  for run in "$RUNS"/*/; do
    for out in "$run"/out; do
      [[ -d "$out" ]] || continue
      "$PY" "$HERE/compare_cameras.py" --reference "$REFERENCE" --estimate "$out" --scale "$SCALE" \
        --json "$run/compare_out.json" > /dev/null || say "$SCENE: comparison of $out failed"
    done
  done
  echo "$REFERENCE" > "$SCENE_DIR/reference_path"
  if [[ "$SCENE" == model_house ]]; then second_reference; fi
  done_scenes+=("$SCENE")
done

if [[ $MODELS_ONLY -eq 1 ]]; then say "models built (--models-only)"; exit 0; fi
if [[ ${#done_scenes[@]} -eq 0 ]]; then say "no scene was run"; exit 0; fi
"$PY" "$HERE/table.py" --work "$WORK" --scenes "$(IFS=,; echo "${done_scenes[*]}")"
exit 0
}
