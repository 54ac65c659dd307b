#!/usr/bin/env bash
# Regenerates bench/RESULTS.md: times every operation in one process (Google Benchmark, medians
# of 5 repetitions), counts instructions per operation under callgrind, times the whole frame
# (bench/frame_bench.cpp), measures memory (bench/memory.sh) and batch solves
# (bench/batch_solve.sh), and writes the tables.
# Usage: bench/run_all.sh BUILD_DIR [--quick]   (./dev bench calls it; --quick: 1 repetition)
set -euo pipefail
build=${1:?usage: bench/run_all.sh BUILD_DIR [--quick]}
quick=${2:-}
root=$(cd "$(dirname "$0")/.." && pwd)
bench="$build/marionette_bench"
out="$build/bench-results"
mkdir -p "$out"

reps=5
[ "$quick" = "--quick" ] && reps=1

echo "marionette: cross-checking the peers, then timing ($reps repetitions; a few minutes)"
"$bench" --benchmark_repetitions="$reps" --benchmark_min_time=0.2 \
  --benchmark_out="$out/timings.json" --benchmark_out_format=json | tee "$out/timings.txt" | grep -E '^check|_median|^(fk|jacobian|dls_step|solve)/' || true

echo "marionette: counting instructions under callgrind"
: >"$out/counts.tsv"
ops="fk jacobian dls_step solve"
chains="planar2 planar10 arm7 chain100 hand humanoid"
libs="ours KDL Pinocchio"
for op in $ops; do
  for chain in $chains; do
    for lib in $libs; do
      case "$op" in solve) n=3 ;; *) n=200 ;; esac
      file="$out/callgrind.$op.$chain.$lib"
      if valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$file" \
        "$bench" --count "$op" "$chain" "$lib" "$n" >/dev/null 2>"$file.log"; then
        ir=$(grep -E '^totals:' "$file" | tail -1 | awk '{print $2}')
        printf '%s\t%s\t%s\t%s\t%s\n' "$op" "$chain" "$lib" "$n" "$ir" >>"$out/counts.tsv"
      fi
      rm -f "$file"
    done
  done
  echo "  $op done"
done

if [ -x "$build/marionette_frame_bench" ]; then
  echo "marionette: the whole frame (IK + draw) per character"
  "$build/marionette_frame_bench" --benchmark_repetitions="$reps" \
    --benchmark_out="$out/frame.json" --benchmark_out_format=json | grep -E '_median' || true
else
  echo "marionette: no marionette_frame_bench (built without OSMesa): the frame table is skipped"
  rm -f "$out/frame.json"
fi
if [ "$quick" = "--quick" ]; then
  drag=30
else
  drag=600
fi
echo "marionette: memory (window under Xvfb; the drag session takes ${drag} s)"
"$root/bench/memory.sh" "$build" "$out/memory.md" "$drag" || echo "marionette: memory not measured"

echo "marionette: batch solves, 10000 TRAC-IK problems with 1 and 2 threads"
"$root/bench/batch_solve.sh" "$build" "$out/batch.md" || echo "marionette: batch solves not measured"

python3 "$root/bench/write_results.py" "$out" "$root/bench/RESULTS.md"
echo "marionette: wrote $root/bench/RESULTS.md"
