#!/usr/bin/env bash
# The batch-solve row of bench/RESULTS.md (issue 21, item 3): TRAC-IK's protocol problems on the
# Panda-like arm written by `marionette ik-protocol --write-batch`, solved by one
# `marionette solve --batch` process with 1 and with 2 threads; wall time of the whole process
# (load and parsing included) and CPU time, solves per second, the speed-up, and whether the
# answers are the same bytes for both thread counts. On a loaded machine the wall-time speed-up
# is bounded by the cores the process gets; the CPU time shows whether threading added work.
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
# the protocol's tolerance (1e-5 m); restarts bounded by the default 1000 steps per problem. Prints
# "wall cpu": seconds of wall time and of CPU time (user + system) of the solve process.
measure() {
  python3 - "$exe" "$model" "$work/problems.jsonl" "$1" "$work/answers.$1" <<'PY'
import resource, subprocess, sys, time
exe, model, problems, threads, answers = sys.argv[1:]
start = time.monotonic()
with open(answers, "w") as out:
    subprocess.run([exe, "solve", "--model", model, "--batch", problems, "--tol", "1e-5",
                    "--threads", threads], stdout=out, check=True)
wall = time.monotonic() - start
usage = resource.getrusage(resource.RUSAGE_CHILDREN)
print(wall, usage.ru_utime + usage.ru_stime)
PY
}
read -r w1 c1 < <(measure 1)
read -r w2 c2 < <(measure 2)
load=$(cut -d' ' -f1 /proc/loadavg)
same=no
cmp -s "$work/answers.1" "$work/answers.2" && same=yes
converged=$(grep -c '"converged":true' "$work/answers.1" || true)
{
  echo "## Batch solves (\`marionette solve --batch\`)"
  echo
  echo "$count TRAC-IK-protocol problems on panda_like (\`ik-protocol --write-batch\`, seed 1: the tip's"
  echo "full pose as three pins, from the middle of the limits, tolerance 1e-5 m, random restarts"
  echo "bounded by 1000 steps per problem), one \`solve --batch\` process per row, wall time including"
  echo "the model load and reading the file, and its CPU time (bench/batch_solve.sh). $converged of $count"
  echo "converged; the answers with 1 and 2 threads are the same bytes: $same."
  echo
  echo "| threads | wall time (s) | CPU time (s) | solves per second (wall) | speed-up (wall) | cores used (CPU / wall) |"
  echo "|---|---|---|---|---|---|"
  python3 -c "print('| 1 | %.2f | %.2f | %.0f | 1.00x | %.2f |' % ($w1, $c1, $count / $w1, $c1 / $w1))"
  python3 -c "print('| 2 | %.2f | %.2f | %.0f | %.2fx | %.2f |' % ($w2, $c2, $count / $w2, $w1 / $w2, $c2 / $w2))"
  echo
  echo "Load average when measured: $load (on $(nproc) cores). CPU time per solve with 1 thread:"
  python3 -c "print('%.0f us; with 2 threads the CPU time is %.2fx that of 1 (1.00x: no work added by threading).' % (1e6 * $c1 / $count, $c2 / $c1))"
} >"$out_md"
cat "$out_md"
