#!/usr/bin/env bash
# A long fuzzing campaign (issue 9): runs each libFuzzer target of build-fuzz/ for RUNS
# executions, one after another (one core), over a working copy of its seed corpus in
# build-fuzz/campaign/<target>/. Findings land in build-fuzz/campaign/<target>/artifacts/;
# add each, once fixed, to tests/fuzz/corpus/<corpus>/ as a regression input.
#   scripts/fuzz_campaign.sh [RUNS] [TARGET...]   (default 1000000, every target)
# OVERCOAT_FUZZ_MAX_SECONDS stops each target earlier (0, the default: no time limit).
set -uo pipefail
cd "$(dirname "$0")/.."
runs="${1:-1000000}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_input_script fuzz_painting_load fuzz_mesh_import fuzz_paint_replay fuzz_event_script
                                   fuzz_brush_tip fuzz_gltf_export)
declare -A corpus=([fuzz_mesh_import]=mesh [fuzz_input_script]=input_script [fuzz_painting_load]=painting
                   [fuzz_paint_replay]=paint_replay [fuzz_event_script]=event_script
                   [fuzz_brush_tip]=brush_tip [fuzz_gltf_export]=gltf_export)
status=0
for t in "${targets[@]}"; do
  dir="build-fuzz/campaign/$t"
  mkdir -p "$dir/corpus" "$dir/artifacts"
  cp -n "tests/fuzz/corpus/${corpus[$t]}/"* "$dir/corpus/" 2>/dev/null || true
  dict=()
  [ "$t" = fuzz_mesh_import ] || [ "$t" = fuzz_brush_tip ] || dict=(-dict=tests/fuzz/json.dict)
  echo "=== $t: $runs runs, log in $dir/log.txt"
  start=$SECONDS
  ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp" \
    "build-fuzz/tests/fuzz/$t" -runs="$runs" -max_total_time="${OVERCOAT_FUZZ_MAX_SECONDS:-0}" -timeout=10 -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 \
    "${dict[@]}" -artifact_prefix="$dir/artifacts/" "$dir/corpus" > "$dir/log.txt" 2>&1
  rc=$?
  echo "=== $t: exit $rc after $((SECONDS - start)) s" | tee -a "$dir/log.txt"
  [ $rc -eq 0 ] || status=1
done
exit $status
