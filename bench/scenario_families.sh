#!/bin/bash
# The scenario families of docs/benchmarks.md ("Scenario families"): each
# family is a `swarmtrack simulate` command line; every seed of it is
# simulated, reconstructed with the defaults of `swarmtrack reconstruct
# --threads 1`, and evaluated. One CSV line per family and seed goes to
# OUT_DIR/runs.csv, and OUT_DIR/summary.md has one table row per family:
# mean over the training seeds, then mean and worst over the held-out seeds.
#
#   bench/scenario_families.sh BUILD_DIR OUT_DIR [FAMILY...]
#
# TRAIN_SEEDS and TEST_SEEDS (environment) override the seeds; the defaults
# are the ones docs/benchmarks.md reports: training 1 2 3, held out 4..15.
# Choose defaults on the training seeds only; the held-out ones are for
# reporting. EXTRA (environment) adds reconstruct options, for trials.
# fps_cpu is frames / (user + sys seconds) of the reconstruct process,
# reading included.
set -euo pipefail
build=${1:?usage: bench/scenario_families.sh BUILD_DIR OUT_DIR [FAMILY...]}
out=${2:?usage: bench/scenario_families.sh BUILD_DIR OUT_DIR [FAMILY...]}
shift 2
train=${TRAIN_SEEDS:-"1 2 3"}
test=${TEST_SEEDS:-"4 5 6 7 8 9 10 11 12 13 14 15"}
extra=${EXTRA:-}
st="$build/app/swarmtrack"

# name | simulate options (besides --seed and --out)
families="
protocol|--objects 150 --frames 100
miss5-clutter5|--objects 150 --frames 100 --miss 0.05 --clutter 7.5
hidden-spells|--objects 150 --frames 100 --hide-rate 0.01 --hide-min-frames 2 --hide-max-frames 8
image-border|--objects 150 --frames 100 --border-miss 20
saccade-5-frames|--objects 150 --frames 100 --saccade-rate 0.02 --saccade-min-deg 60 --saccade-max-deg 120 --saccade-min-frames 5 --saccade-max-frames 5 --saccade-min-speed 0.5 --saccade-max-speed 2 --miss 0.02 --clutter 1.5
saccade-1-frame|--objects 150 --frames 100 --saccade-rate 0.02 --saccade-min-deg 60 --saccade-max-deg 120 --saccade-min-frames 1 --saccade-max-frames 1 --saccade-min-speed 0.5 --saccade-max-speed 2 --miss 0.02 --clutter 1.5
saccade-wide|--objects 150 --frames 100 --saccade-rate 0.02 --saccade-min-deg 30 --saccade-max-deg 150 --saccade-min-frames 1 --saccade-max-frames 10 --saccade-min-speed 0.5 --saccade-max-speed 2
speed-spread|--objects 150 --frames 100 --speed-spread 0.5
merged-blobs|--objects 150 --frames 100 --blob-diameter 8
fast-v0.05|--objects 70 --frames 100 --speed 0.05
density-50|--objects 50 --frames 100
density-300|--objects 300 --frames 100
density-500|--objects 500 --frames 100
"

mkdir -p "$out"
runs="$out/runs.csv"
[[ -f $runs ]] || echo "family,seed,split,ct,cp,pr,idf1,mota,fps_cpu" > "$runs"

run_one() {  # family options seed split
  local family=$1 options=$2 seed=$3 split=$4
  local dir="$out/$family/seed$seed"
  mkdir -p "$dir"
  # shellcheck disable=SC2086
  "$st" simulate $options --seed "$seed" --out "$dir" > /dev/null
  # shellcheck disable=SC2086
  /usr/bin/time -o "$dir/time.txt" -f "%U %S" "$st" reconstruct --rig "$dir/rig.yml" \
    --left "$dir/left.csv" --right "$dir/right.csv" --out "$dir/tracks.csv" --threads 1 \
    $extra > /dev/null 2> "$dir/reconstruct.log"
  local seconds
  seconds=$(tail -1 "$dir/time.txt")
  "$st" evaluate --truth "$dir/truth.csv" --tracks "$dir/tracks.csv" --json "$dir/eval.json" \
    > /dev/null
  python3 - "$dir/eval.json" "$family" "$seed" "$split" "$seconds" "$dir/scenario.json" \
    >> "$runs" <<'EOF'
import json, sys
e = json.load(open(sys.argv[1]))
frames = json.load(open(sys.argv[6]))["parameters"]["frames"]
user, system = (float(x) for x in sys.argv[5].split())
fps = frames / max(user + system, 1e-3)
print(f"{sys.argv[2]},{sys.argv[3]},{sys.argv[4]},{e['ct']:.4f},{e['cp']:.4f},{e['pr']:.4f},"
      f"{e['idf1']:.4f},{e['mota']:.4f},{fps:.1f}")
EOF
  rm -f "$dir/left.csv" "$dir/right.csv"  # the command line makes them again
}

while IFS='|' read -r family options; do
  [[ -z $family ]] && continue
  if [[ $# -gt 0 ]] && ! printf '%s\n' "$@" | grep -qx "$family"; then continue; fi
  for seed in $train; do run_one "$family" "$options" "$seed" train; done
  for seed in $test; do run_one "$family" "$options" "$seed" test; done
  echo "done: $family" >&2
done <<< "$families"

python3 - "$runs" > "$out/summary.md" <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
metrics = ["ct", "cp", "pr", "idf1", "mota"]
print("| family | training mean CT / CP / IDF1 | held-out mean CT / CP / PR / IDF1 / MOTA "
      "| held-out worst CT / CP / PR / IDF1 / MOTA | fps_cpu median |")
print("|---|---|---|---|---|")
families = []
for row in rows:
    if row["family"] not in families:
        families.append(row["family"])
for family in families:
    train = [r for r in rows if r["family"] == family and r["split"] == "train"]
    test = [r for r in rows if r["family"] == family and r["split"] == "test"]
    def mean(rs, m):
        return sum(float(r[m]) for r in rs) / len(rs) if rs else float("nan")
    def worst(rs, m):
        return min(float(r[m]) for r in rs) if rs else float("nan")
    fps = sorted(float(r["fps_cpu"]) for r in train + test)
    median = fps[len(fps) // 2] if fps else float("nan")
    t = " / ".join(f"{mean(train, m):.3f}" for m in ["ct", "cp", "idf1"])
    h = " / ".join(f"{mean(test, m):.3f}" for m in metrics)
    w = " / ".join(f"{worst(test, m):.3f}" for m in metrics)
    print(f"| {family} ({len(train)} + {len(test)} seeds) | {t} | {h} | {w} | {median:.0f} |")
EOF
cat "$out/summary.md"
