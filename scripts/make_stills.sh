#!/usr/bin/env bash
# Regenerates the stills in media/ that report.md and README.md show:
#   - rigid and skinned versions of the same pose of the hand and the humanoid (their
#     forward-kinematics animations at a fixed time), drawn by `marionette render`
#   - the highlight video's first, middle and last frames (ffmpeg from media/highlight.mp4)
# Usage: scripts/make_stills.sh [MARIONETTE]   (default: build/marionette)
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/marionette}
[ -x "$exe" ] || { echo "scripts/make_stills.sh: $exe is missing (run ./dev run first)" >&2; exit 1; }
still() {  # NAME MODEL TIME [--skin]
  local name=$1 model=$2 time=$3
  shift 3
  "$exe" render --model "$model" --time "$time" --size 800x600 "$@" --out "media/$name.png"
}
still skin_hand_rigid hand 1.3
still skin_hand_skinned hand 1.3 --skin
still skin_humanoid_rigid humanoid 1.0
still skin_humanoid_skinned humanoid 1.0 --skin

command -v ffmpeg >/dev/null || { echo "scripts/make_stills.sh: ffmpeg is missing: the highlight stills are not made" >&2; exit 1; }
duration=$(ffprobe -v error -show_entries format=duration -of default=nw=1:nk=1 media/highlight.mp4)
frame() {  # NAME SECONDS
  ffmpeg -v error -y -ss "$2" -i media/highlight.mp4 -frames:v 1 "media/.$1.png"
  mv "media/.$1.png" "media/$1.png"
  echo "wrote media/$1.png (the video at $2 s)"
}
frame highlight_start 0
frame highlight_middle "$(awk -v d="$duration" 'BEGIN { printf "%.2f", d / 2 }')"
frame highlight_end "$(awk -v d="$duration" 'BEGIN { printf "%.2f", d - 0.1 }')"
