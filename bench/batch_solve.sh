#!/usr/bin/env bash
# The batch-solve row of bench/RESULTS.md (issue 21, item 3): TRAC-IK's protocol problems on the
# Panda-like arm written by `marionette ik-protocol --write-batch`, solved by one
# `marionette solve --batch` process with 1 and with 2 threads; wall time of the whole process
# (load and parsing included), solves per second, the speed-up, and whether the answers are the
# same bytes for both thread counts.
# Usage: bench/batch_solve.sh BUILD_DIR OUT.md [PROBLEMS]   (PROBLEMS default 10000)
set -euo pipefail
build=${1:?usage: bench/batch_solve.sh BUILD_DIR OUT.md [PROBLEMS]}
out_md=${2:?usage: bench/batch_solve.sh BUILD_DIR OUT.md [PROBLEMS]}
count=${3:-10000}
root=$(cd "$(dirname "$0")/.." && pwd)
exe="$build/marionette"
model="$root/models/panda_like.urdf"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$exe" ik-protocol --model "$model" --samples "$count" --seed 1 --write-batch "$work/problems.jsonl" >/dev/null
# the protocol's tolerance (1e-5 m); restarts bounded by the default 1000 steps per problem
seconds() {
  local start end
  start=$(date +%s.%N)
  "$exe" solve --model "$model" --batch "$work/problems.jsonl" --tol 1e-5 --threads "$1" >"$work/answers.$1"
  end=$(date +%s.%N)
  python3 -c "print($end - $start)"
}
t1=$(seconds 1)
t2=$(seconds 2)
same=no
cmp -s "$work/answers.1" "$work/answers.2" && same=yes
converged=$(grep -c '"converged":true' "$work/answers.1" || true)
{
  echo "## Batch solves (\`marionette solve --batch\`)"
  echo
  echo "$count TRAC-IK-protocol problems on panda_like (\`ik-protocol --write-batch\`, seed 1: the tip's"
  echo "full pose as three pins, from the middle of the limits, tolerance 1e-5 m, random restarts"
  echo "bounded by 1000 steps per problem), one \`solve --batch\` process per row, wall time including"
  echo "the model load and reading the file (bench/batch_solve.sh). $converged of $count converged; the"
  echo "answers with 1 and 2 threads are the same bytes: $same."
  echo
  echo "| threads | wall time (s) | solves per second | speed-up |"
  echo "|---|---|---|---|"
  python3 -c "print('| 1 | %.2f | %.0f | 1.00x |' % ($t1, $count / $t1))"
  python3 -c "print('| 2 | %.2f | %.0f | %.2fx |' % ($t2, $count / $t2, $t1 / $t2))"
} >"$out_md"
cat "$out_md"
