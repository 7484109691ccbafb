#!/bin/sh
# The encoding table of docs/benchmarks.md ("Detection on compressed video"):
# renders swarms, encodes both cameras' frames, then runs swarmtrack detect,
# reconstruct and evaluate on each encoding. One line per seed and encoding:
#   seed encoding blobs_per_frame(left+right)/2 CT CP IDF1 tracks threshold(left)
# Usage: bench/encodings_table.sh BUILD_DIR WORK_DIR SEED...
set -eu
build=$1
work=$2
shift 2
swarmtrack=$build/app/swarmtrack
encode=$build/bench/encode_frames
mkdir -p "$work"
for seed in "$@"; do
  sim=$work/s$seed
  [ -d "$sim/left" ] || "$swarmtrack" simulate --objects 150 --frames 100 --seed "$seed" \
    --render --out "$sim" > /dev/null 2>&1
  for encoding in png ffv1 mjpg ocv75 ocv50 ocv30 h264; do
    left=$sim/left
    right=$sim/right
    case $encoding in
      png) ;;
      ffv1) codec=ffv1 quality= ext=avi ;;
      mjpg) codec=mjpg quality= ext=avi ;;
      ocv75) codec=mjpg-opencv quality=75 ext=avi ;;
      ocv50) codec=mjpg-opencv quality=50 ext=avi ;;
      ocv30) codec=mjpg-opencv quality=30 ext=avi ;;
      h264) codec=avc1 quality= ext=mp4 ;;
    esac
    if [ "$encoding" != png ]; then
      left=$work/s${seed}_$encoding.left.$ext
      right=$work/s${seed}_$encoding.right.$ext
      "$encode" "$sim/left" "$left" $codec $quality > /dev/null 2>&1
      "$encode" "$sim/right" "$right" $codec $quality > /dev/null 2>&1
    fi
    out=$work/s${seed}_$encoding
    detect=$("$swarmtrack" detect --left "$left" --right "$right" --out "$out.det" 2> /dev/null)
    blobs=$(echo "$detect" | awk '{ s += $2 } END { printf "%.1f", s / 2 / 100 }')
    threshold=$(echo "$detect" | head -1 | sed -E 's/.* ([0-9.]+) grey levels.*/\1/')
    "$swarmtrack" reconstruct --rig "$sim/rig.yml" --left "$out.det/left.csv" \
      --right "$out.det/right.csv" --out "$out.tracks.csv" > /dev/null 2>&1
    "$swarmtrack" evaluate --truth "$sim/truth.csv" --tracks "$out.tracks.csv" 2> /dev/null |
      head -1 | awk -v s="$seed" -v e="$encoding" -v b="$blobs" -v t="$threshold" '
        { for (i = 1; i < NF; ++i) { v[$i] = $(i + 1); if ($(i + 1) == "tracks,") n = $i } }
        { printf "%s %s %s %s %s %s %s %s\n", s, e, b, v["CT"], v["CP"], v["IDF1"], n, t }'
    [ "$encoding" = png ] || rm -f "$left" "$right"
  done
done
