#!/usr/bin/env bash
# Measures Marionette's memory and writes it as Markdown (bench/run_all.sh puts it in RESULTS.md):
#   - `marionette solve` peak resident memory (humanoid, 5 pins), GNU time's %M
#   - the posing window's peak resident memory with every bundled character loaded in turn
#     (number keys 1..9 under Xvfb, xdotool)
#   - the window's resident memory over a drag session of DRAG_SECONDS (default 600): the left
#     button held on the ten-link chain and the cursor circling, VmRSS sampled every 10 s
# Usage: bench/memory.sh BUILD_DIR OUT.md [DRAG_SECONDS]
set -euo pipefail
build=${1:?usage: bench/memory.sh BUILD_DIR OUT.md [DRAG_SECONDS]}
out=${2:?usage: bench/memory.sh BUILD_DIR OUT.md [DRAG_SECONDS]}
drag_seconds=${3:-600}
exe="$build/marionette"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for tool in xvfb-run xdotool /usr/bin/time; do
  command -v "$tool" >/dev/null || { echo "bench/memory.sh: $tool is missing (apt-get install xvfb xdotool time)" >&2; exit 1; }
done

echo "marionette: memory of 'marionette solve'"
/usr/bin/time -f %M -o "$tmp/solve.kb" "$exe" solve --model humanoid \
  --pin left_hand:0,0,0=0.3,0.35,1.1 --pin right_hand:0,0,0=-0.3,0.3,1.0 \
  --pin left_foot:0,0,0=0.1,0,0.05 --pin right_foot:0,0,0=-0.1,0,0.05 --pin head:0,0,0=0,0.05,1.6 \
  >/dev/null 2>"$tmp/solve.err" || { cat "$tmp/solve.err" >&2; exit 1; }
solve_kb=$(tail -1 "$tmp/solve.kb")

# where to press on the chain: the highest coloured pixel of its rest pose as the window shows it
"$exe" render --model chain10 --q 0,0,0,0,0,0,0,0,0,0 --size 800x600 --out "$tmp/rest.png" >/dev/null
read -r px py < <(python3 - "$tmp/rest.png" <<'EOF'
import sys, zlib, struct
data = open(sys.argv[1], "rb").read()
pos, idat, w, h = 8, b"", 0, 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8]); body = data[pos + 8:pos + 8 + n]; pos += 12 + n
    if kind == b"IHDR": w, h = struct.unpack(">II", body[:8]); bpp = {2: 3, 6: 4}[body[9]]
    if kind == b"IDAT": idat += body
raw, rows, prev = zlib.decompress(idat), [], bytearray(w * bpp)
for y in range(h):
    f, line = raw[y * (w * bpp + 1)], bytearray(raw[y * (w * bpp + 1) + 1:(y + 1) * (w * bpp + 1)])
    for i in range(len(line)):
        a = line[i - bpp] if i >= bpp else 0; b = prev[i]; c = prev[i - bpp] if i >= bpp else 0
        if f == 1: line[i] = (line[i] + a) & 255
        elif f == 2: line[i] = (line[i] + b) & 255
        elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    rows.append(line); prev = line
for y in range(h // 8, h):  # below the panel's top rows
    for x in range(w // 3, 2 * w // 3):
        r, g, b = rows[y][x * bpp:x * bpp + 3]
        if max(r, g, b) - min(r, g, b) > 90:  # saturated: a link, not the grey floor or sky
            print(x, y + 6); sys.exit(0)
sys.exit("no chain pixel found")
EOF
)

# runs the window under Xvfb with a script of xdotool actions ($WID is the window), sampling
# VmRSS every 10 s into $tmp/rss.tsv; prints the peak (VmHWM) in kB
run_window() {
  local actions=$1
  cat >"$tmp/session.sh" <<EOF
set -e
"$exe" window --size 800x600 --state-out "$tmp/state.json" >"$tmp/window.log" 2>&1 &
pid=\$!
for i in \$(seq 100); do WID=\$(xdotool search --pid \$pid 2>/dev/null | head -1) && [ -n "\$WID" ] && break; sleep 0.2; done
[ -n "\$WID" ] || { echo "no window" >&2; kill \$pid; exit 1; }
( start=\$(date +%s); while kill -0 \$pid 2>/dev/null; do
    echo "\$((\$(date +%s) - start)) \$(awk '/VmRSS/ {print \$2}' /proc/\$pid/status 2>/dev/null)" >>"$tmp/rss.tsv"
    awk '/VmHWM/ {print \$2}' /proc/\$pid/status >"$tmp/hwm" 2>/dev/null || true
    sleep 10; done ) &
xdotool mousemove --window \$WID 780 580; sleep 1
$actions
awk '/VmHWM/ {print \$2}' /proc/\$pid/status >"$tmp/hwm"
xdotool key --window \$WID Escape
wait \$pid
EOF
  : >"$tmp/rss.tsv"
  xvfb-run -a -s "-screen 0 1024x768x24 -noreset" bash "$tmp/session.sh" || echo "bench/memory.sh: the window session failed (log: see above)" >&2
  cat "$tmp/window.log" >&2 || true
  cat "$tmp/hwm"
}

echo "marionette: window memory with every bundled character loaded in turn"
keys=""
for k in 1 2 3 4 5 6 7 8 9; do keys+="xdotool key --window \$WID $k; sleep 2; xdotool key --window \$WID space; sleep 1; "; done
models_kb=$(run_window "$keys")

echo "marionette: window memory over a ${drag_seconds} s drag session (the chain's tip circling)"
drag="xdotool key --window \$WID 2; sleep 1; xdotool key --window \$WID space; sleep 0.5; xdotool key --window \$WID r; sleep 0.5
xdotool mousemove --window \$WID $px $py; sleep 0.5; xdotool mousedown 1
end=\$((\$(date +%s) + $drag_seconds)); i=0
while [ \$(date +%s) -lt \$end ]; do
  read -r x y < <(awk -v i=\$i -v px=$px -v py=$py 'BEGIN { a = i * 0.15; printf \"%d %d\\n\", px + 80 * sin(a), py + 40 + 40 * cos(a) }')
  xdotool mousemove --window \$WID \$x \$y; sleep 0.05; i=\$((i + 1))
done
xdotool mouseup 1; sleep 1"
drag_kb=$(run_window "$drag")
# what the drag did: the pins at the end and the frames drawn (the press must have hit the chain)
drag_state=$(python3 -c 'import json, sys; s = json.load(open(sys.argv[1]))
print("%d pin(s) at the end, %d frames drawn, model %s" % (len(s["pins"]), s["frames"], s["model"]))' "$tmp/state.json")
first=$(awk '$1 >= 60 && $2 != "" {print $2; exit}' "$tmp/rss.tsv")
last=$(awk '$2 != "" {v = $2} END {print v}' "$tmp/rss.tsv")
samples=$(awk '$2 != ""' "$tmp/rss.tsv" | wc -l)

mb() { awk -v k="$1" 'BEGIN { printf "%.1f", k / 1024 }'; }
{
  echo "## Memory"
  echo
  echo "Peak resident memory (VmHWM / GNU time %M), one run each (bench/memory.sh, Xvfb + llvmpipe)."
  echo
  echo "| what | peak resident (MB) | limit (MB) |"
  echo "|---|---|---|"
  echo "| \`marionette solve\`, humanoid, 5 pins | $(mb "$solve_kb") | 50 |"
  echo "| window, every bundled character loaded in turn (keys 1..9, FK and IK) | $(mb "$models_kb") | 300 |"
  echo "| window, ${drag_seconds} s drag session on the ten-link chain | $(mb "$drag_kb") | 300 |"
  echo
  echo "Growth over the drag session: resident memory $(mb "${first:-0}") MB after the first minute, $(mb "${last:-0}") MB at the end ($samples samples, every 10 s); $drag_state."
} >"$out"
cat "$out"
