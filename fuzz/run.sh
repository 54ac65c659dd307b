#!/usr/bin/env bash
# Runs one libFuzzer target for a while, keeping its corpus between runs.
#
#   fuzz/run.sh TARGET SECONDS     e.g. fuzz/run.sh model_file 600
#   fuzz/run.sh                    lists the targets (fuzz/targets.def)
#
# Builds the target in $MARIONETTE_FUZZ_BUILD (default build-fuzz/, configured with
# CC=clang CXX=clang++ -DMARIONETTE_FUZZ=ON when it does not exist), seeds the corpus
# BUILD/fuzz/corpus/TARGET/ from the files under models/ and tests/data/ with the target's
# extensions, fuzz/seeds/TARGET/ and the regression inputs tests/data/fuzz/TARGET/, and runs with
# the dictionary fuzz/dict/TARGET.dict when there is one. Findings (crash-*, leak-*, timeout-*,
# oom-*) land in BUILD/fuzz/findings/TARGET/; the whole log in BUILD/fuzz/logs/TARGET.log. It
# ends with libFuzzer's final numbers (executions, coverage) and exits 0 if nothing was found.
#
# A finding becomes a regression test: minimise it
#   BUILD/fuzz/fuzz_TARGET -minimize_crash=1 -runs=20000 -exact_artifact_path=MIN FINDING
# (for a timeout or leak, libFuzzer's -minimize_crash works too), copy MIN to
# tests/data/fuzz/TARGET/<what-it-is>, fix the parser, and the CTest replay checks it from then on.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${MARIONETTE_FUZZ_BUILD:-$ROOT/build-fuzz}
DEFS=$ROOT/fuzz/targets.def

# TARGET "extensions" pairs from targets.def
targets() { sed -n 's/^MARIONETTE_FUZZ_TARGET(\([A-Za-z0-9_]*\), *"\([^"]*\)".*/\1 \2/p' "$DEFS"; }

if [ $# -eq 0 ]; then
  echo "usage: fuzz/run.sh TARGET SECONDS; targets:"
  targets | sed 's/^/  /'
  exit 0
fi
[ $# -eq 2 ] || { echo "usage: fuzz/run.sh TARGET SECONDS" >&2; exit 2; }
TARGET=$1
SECONDS_TO_RUN=$2
line=$(targets | awk -v t="$TARGET" '$1 == t')
[ -n "$line" ] || { echo "fuzz/run.sh: unknown target '$TARGET' (run fuzz/run.sh for the list)" >&2; exit 2; }
read -r -a extensions <<<"$(echo "$line" | cut -s -d' ' -f2-)"
[[ "$SECONDS_TO_RUN" =~ ^[0-9]+$ ]] || { echo "fuzz/run.sh: SECONDS must be a whole number, got '$SECONDS_TO_RUN'" >&2; exit 2; }

# build (clang, its own directory)
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  mkdir -p "$BUILD"
  CC=clang CXX=clang++ cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMARIONETTE_FUZZ=ON -DMARIONETTE_TESTS=OFF >"$BUILD/configure.log" 2>&1 ||
    { cat "$BUILD/configure.log" >&2; exit 1; }
fi
# one build at a time when two targets are started together
flock "$BUILD/.fuzz-build.lock" cmake --build "$BUILD" --target "fuzz_$TARGET" -- -j2 >/dev/null

# the corpus: kept across runs, topped up with the seeds
corpus=$BUILD/fuzz/corpus/$TARGET
findings=$BUILD/fuzz/findings/$TARGET
logs=$BUILD/fuzz/logs
mkdir -p "$corpus" "$findings" "$logs"
for ext in "${extensions[@]}"; do
  find "$ROOT/models" "$ROOT/tests/data" -path "$ROOT/tests/data/fuzz" -prune -o \
    -type f -name "*.$ext" -exec cp -n {} "$corpus/" \;
done
for dir in "$ROOT/fuzz/seeds/$TARGET" "$ROOT/tests/data/fuzz/$TARGET"; do
  [ -d "$dir" ] && find "$dir" -type f -exec cp -n {} "$corpus/" \;
done

args=(-max_total_time="$SECONDS_TO_RUN" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
  -artifact_prefix="$findings/")
[ -f "$ROOT/fuzz/dict/$TARGET.dict" ] && args+=(-dict="$ROOT/fuzz/dict/$TARGET.dict")
log=$logs/$TARGET.log
echo "fuzz/run.sh: fuzz_$TARGET for ${SECONDS_TO_RUN}s, corpus $corpus ($(ls "$corpus" | wc -l) files)"
before=$(ls "$findings" | wc -l)
set +e
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  "$BUILD/fuzz/fuzz_$TARGET" "${args[@]}" "$corpus" >"$log" 2>&1
status=$?
set -e

# the numbers: the last status line (cov, ft, corpus) and the final stats
grep -E '^#[0-9]+' "$log" | tail -1 || true
grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$log" || true
after=$(ls "$findings" | wc -l)
if [ "$status" -ne 0 ] || [ "$after" -gt "$before" ]; then
  echo "fuzz/run.sh: fuzz_$TARGET found something (exit $status): see $log and $findings/"
  grep -E 'ERROR|contract broken|SUMMARY' "$log" | head -5 || true
  exit 1
fi
echo "fuzz/run.sh: fuzz_$TARGET found nothing new"
