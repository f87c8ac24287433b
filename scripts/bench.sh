#!/usr/bin/env bash
# make bench: every benchmark, lanevm's and (when installed) Mesa's llvmpipe
# and softpipe, in one run; then the report (bench/report.py): Google
# Benchmark JSON, a Markdown table and the divergence plot in OUT, the
# table printed; with DOC set (make bench: docs/speed.md), that file's results block too. Medians
# over REPETITIONS.
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-bench/results}
REPETITIONS=${REPETITIONS:-5}
mkdir -p "$OUT"
# Repetitions of different benchmarks interleave at random, so that a slow
# spell of a shared machine does not land on one benchmark alone.
common=(--benchmark_repetitions="$REPETITIONS" --benchmark_report_aggregates_only=true
        --benchmark_enable_random_interleaving=true
        --benchmark_context=repetitions="$REPETITIONS" --benchmark_out_format=json)

"$BUILD/bench/lanevm_bench" "${common[@]}" --benchmark_min_time=0.1 --benchmark_out="$OUT/lanevm.json"

reports=("$OUT/lanevm.json")
if [ -x "$BUILD/bench/lanevm_mesa_bench" ]; then
  for driver in llvmpipe softpipe; do
    rm -f "$OUT/mesa-$driver.json"
    # One thread, as lanevm's figures: no llvmpipe rasterizer threads (the
    # rasterizer is discarded anyway).
    GALLIUM_DRIVER=$driver LP_NUM_THREADS=0 "$BUILD/bench/lanevm_mesa_bench" "${common[@]}" \
      --benchmark_filter=-fragments/ --benchmark_min_time=0.5 --benchmark_out="$OUT/mesa-$driver.json"
    [ -s "$OUT/mesa-$driver.json" ] && reports+=("$OUT/mesa-$driver.json")
  done
  # Fragments on llvmpipe's one rasterizer thread, as its users draw them.
  rm -f "$OUT/mesa-fragments.json"
  GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=1 "$BUILD/bench/lanevm_mesa_bench" "${common[@]}" \
    --benchmark_filter=fragments/ --benchmark_min_time=0.2 --benchmark_out="$OUT/mesa-fragments.json"
  [ -s "$OUT/mesa-fragments.json" ] && reports+=("$OUT/mesa-fragments.json")
else
  echo "bench: the Mesa peers are not built (EGL or GLES headers absent at configure time); skipped"
  rm -f "$OUT"/mesa-*.json
fi

python3 bench/report.py "$OUT" "${reports[@]}" ${DOC:+--doc "$DOC"}
