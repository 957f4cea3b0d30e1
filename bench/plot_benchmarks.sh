#!/usr/bin/env bash
# Turns an `overcoat-bench --json` file into the PNG plots and the markdown table that
# docs/benchmarks.md shows. Needs jq and gnuplot (gnuplot-nox from Debian; scripts/setup.sh).
#
#   bench/plot_benchmarks.sh RESULTS.json [OUT_DIR]      (OUT_DIR defaults to docs/img)
#
# Writes OUT_DIR/bench_*.png and OUT_DIR/benchmarks_table.md (also printed).
set -euo pipefail

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: $0 RESULTS.json [OUT_DIR]" >&2
  exit 2
fi
json=$1
out=${2:-"$(dirname "$0")/../docs/img"}
[ -r "$json" ] || { echo "$0: cannot read $json" >&2; exit 1; }
jq -e '.machine and (.results | type == "array")' "$json" >/dev/null ||
  { echo "$0: $json is not an overcoat-bench result file" >&2; exit 1; }
command -v gnuplot >/dev/null || { echo "$0: gnuplot not found (apt-get install gnuplot-nox)" >&2; exit 1; }
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# field of the result NAME ("value" by default); "nan" when absent or null.
get() { jq -r --arg n "$1" --arg k "${2:-value}" '[.results[] | select(.name == $n) | .[$k]][0] // "nan"' "$json"; }

machine=$(jq -r '.machine | "\(.cpu), \(.hardware_threads) hardware threads; load average \(.load_average_start) at start, \(.load_average_end) at end\(if .quick then "; --quick (smoke sizes, not representative)" else "" end)"' "$json")
common="set terminal pngcairo noenhanced size 900,520 font 'DejaVu Sans,10'
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.85 border -1
set boxwidth 0.9
set grid ytics
set key top left
set yrange [0:*]"

# 1. Exact query: ours against CGAL, one thread.
{
  echo "uniform $(get field.exact_query) $(get field.exact_query peer_value)"
  echo "near $(get field.exact_query.near) $(get field.exact_query.near peer_value)"
} >"$tmp/field.dat"
gnuplot <<GP
$common
set output '$out/bench_field_exact_query.png'
set title "field.exact_query: signed query, 102,400 triangles, 1 thread\n$machine"
set ylabel 'microseconds per query'
plot '$tmp/field.dat' using 2:xtic(1) title 'ours (Embree, seeded)', '' using 3 title 'CGAL AABB_tree (peer)'
GP

# 2. Sculpt scaling.
{
  echo "0 $(get field.sculpt_scaling peer_value)"
  for n in 100 1000; do echo "$n $(get field.sculpt_scaling.${n}_strokes)"; done
  echo "10000 $(get field.sculpt_scaling)"
} >"$tmp/sculpt.dat"
gnuplot <<GP
$common
set output '$out/bench_field_sculpt_scaling.png'
set title "field.sculpt_scaling: near-surface sample, 1 thread\n$machine"
set ylabel 'microseconds per sample'
set xlabel 'sculpt strokes'
plot '$tmp/sculpt.dat' using 2:xtic(1) title 'sculpted field' lc rgb '#4477aa'
GP

# 3. Cache against exact.
{
  echo "random $(get cache.sample peer_value) $(get cache.sample)"
  echo "coherent $(get cache.sample.coherent peer_value) $(get cache.sample.coherent)"
} >"$tmp/cache.dat"
gnuplot <<GP
$common
set output '$out/bench_cache_sample.png'
set title "cache.sample: warm cache against the exact field, 1 thread\n$machine"
set ylabel 'microseconds per sample'
set logscale y
set yrange [0.01:*]
plot '$tmp/cache.dat' using 2:xtic(1) title 'exact field', '' using 3 title 'cached (trilinear)'
GP

# 4. Embedding.
for t in level_set hair feather; do
  echo "$t $(get embed.$t.exact_0_sculpts) $(get embed.$t.exact_1000_sculpts) $(get embed.$t.cached_0_sculpts) $(get embed.$t)"
done >"$tmp/embed.dat"
gnuplot <<GP
$common
set output '$out/bench_embed.png'
set title "embed.*: ms per 100-point stroke, 102,400-triangle torus, 1 thread\n$machine"
set ylabel 'milliseconds per stroke'
set key top right
plot '$tmp/embed.dat' using 2:xtic(1) title 'exact, 0 sculpts', '' using 3 title 'exact, 1,000 sculpts', \
     '' using 4 title 'cached, 0 sculpts', '' using 5 title 'cached, 1,000 sculpts', \
     5 with lines dt 2 lc rgb 'black' title 'goal exact (5 ms)', 1 with lines dt 3 lc rgb 'black' title 'goal cached (1 ms)'
GP

# 5. Render: generate + sort + draw per scene, the paper's time, the fill baseline.
jq -r '.results[] | select(.name | startswith("render.table1.")) | select(.generate_ms != null)
       | "\(.name | sub("render.table1."; "")) \(.generate_ms) \(.sort_ms) \(.draw_ms) \(.peer_value)"' "$json" >"$tmp/render.dat"
while read -r scene _; do
  echo "$scene $(get render.fill_baseline.$scene)"
done <"$tmp/render.dat" >"$tmp/fill.dat"
paste -d' ' "$tmp/render.dat" <(cut -d' ' -f2 "$tmp/fill.dat") >"$tmp/render_all.dat"
gnuplot <<GP
$common
set output '$out/bench_render_table1.png'
set title "render.table1 and render.fill_baseline: headless, $(jq -r '[.results[] | select(.name | startswith("render.table1.")) | .image][0] // ""' "$json")\n$machine"
set ylabel 'milliseconds per frame'
set style histogram rowstacked
set boxwidth 0.6
set xtics rotate by -25
set key top left
plot '$tmp/render_all.dat' using 2:xtic(1) title 'generate', '' using 3 title 'sort', '' using 4 title 'draw', \
     '' using 0:5 with points pt 7 ps 1.5 lc rgb 'black' title "paper's time (GPU, 2011)", \
     '' using 0:6 with points pt 5 ps 1.2 lc rgb 'red' title 'fill baseline, same fragments'
GP

# 6. Quality across silhouettes.
{
  echo "\"largest turn (deg)\" $(get quality.silhouette) $(get quality.silhouette peer_value)"
  echo "\"points embedded (%)\" $(jq -r '[.results[] | select(.name == "quality.silhouette.embedded_fraction") | .value * 100][0]' "$json") $(jq -r '[.results[] | select(.name == "quality.silhouette.embedded_fraction") | .peer_value * 100][0]' "$json")"
} >"$tmp/quality.dat"
gnuplot <<GP
$common
set output '$out/bench_quality_silhouette.png'
set title "quality.silhouette: strokes crossing the torus's silhouettes\n$machine"
set key top right
plot '$tmp/quality.dat' using 2:xtic(1) title 'ours (level set tool)', '' using 3 title 'naive (ray hit + normal offset)'
GP

# The table: every result, its spread, peer, ratio, threads and the load during its case.
{
  echo "Machine: $machine."
  echo
  echo "| result | value | min..max (reps) | peer | peer value | ratio | threads | load |"
  echo "|---|---|---|---|---|---|---|---|"
  jq -r '
    def n: if . == null then "" elif (type == "number") then
      (if (. | fabs) >= 1000 then (. | round | tostring)
       elif (. | fabs) >= 10 then ((. * 10 | round) / 10 | tostring)
       elif (. | fabs) >= 0.1 then ((. * 1000 | round) / 1000 | tostring)
       else ((. * 100000 | round) / 100000 | tostring) end) else tostring end;
    .results[] |
    "| `\(.name)` | \(.value | n) \(.unit) | \(if .min != null then "\(.min | n)..\(.max | n) (\(.reps))" else "" end) | \(.peer // "") | \(.peer_value | n) | \(.ratio | n) | \(.threads) | \(.load_start | n) -> \(.load_end | n) |"' "$json"
  echo
  echo "ratio = value / peer value."
} >"$out/benchmarks_table.md"
cat "$out/benchmarks_table.md"
echo "wrote $out/bench_*.png and $out/benchmarks_table.md" >&2
