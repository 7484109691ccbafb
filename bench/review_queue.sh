#!/bin/bash
# The review queue against the known errors (docs/benchmarks.md, "Review
# queue"): simulated recordings with the demo's parameters (150 objects, 200
# frames), reconstructed with the default joint method, and the demo itself
# (rendered, detected, reconstructed). For each: `swarmtrack review --truth`
# gives the queue's precision and recall in the top K places; the training
# seeds' per-bin counts give the score's table (core/tracks/review_queue.cc).
#
#   bench/review_queue.sh BUILD_DIR OUT_DIR [--demo DEMO_DIR]
#
# TRAIN_SEEDS and TEST_SEEDS (environment) override the seeds; the defaults
# are the ones docs/benchmarks.md reports: training 2 3 4, held out 5..16.
# The demo is seed 1, rendered and detected; it is held out too.
set -euo pipefail
build=${1:?usage: bench/review_queue.sh BUILD_DIR OUT_DIR [--demo DEMO_DIR]}
out=${2:?usage: bench/review_queue.sh BUILD_DIR OUT_DIR [--demo DEMO_DIR]}
demo=""
if [[ ${3:-} == --demo ]]; then demo=${4:?--demo needs a folder}; fi
train=${TRAIN_SEEDS:-"2 3 4"}
test=${TEST_SEEDS:-"5 6 7 8 9 10 11 12 13 14 15 16"}
st="$build/app/swarmtrack"
mkdir -p "$out"

run_seed() {  # seed
  local dir="$out/seed$1"
  if [[ ! -f $dir/tracks.csv ]]; then
    "$st" simulate --objects 150 --frames 200 --seed "$1" --out "$dir" >/dev/null
    "$st" reconstruct --rig "$dir/rig.yml" --left "$dir/left.csv" --right "$dir/right.csv" \
      --out "$dir/tracks.csv" >/dev/null
  fi
  "$st" review --tracks "$dir/tracks.csv" --rig "$dir/rig.yml" --truth "$dir/truth.csv" \
    --list 0 --calibration-csv "$dir/calibration.csv" >"$dir/review.txt"
}

for seed in $train $test; do run_seed "$seed"; done
if [[ -n $demo ]]; then
  # A copy, so that the user's demo folder keeps its own tracks.
  if [[ ! -f $out/demo/tracks.csv ]]; then
    mkdir -p "$out/demo"
    cp -r "$demo"/. "$out/demo/"
    "$st" demo --dir "$out/demo" >/dev/null
  fi
  "$st" review --tracks "$out/demo/tracks.csv" --rig "$out/demo/rig.yml" \
    --truth "$out/demo/truth.csv" --list 0 --calibration-csv "$out/demo/calibration.csv" \
    >"$out/demo/review.txt"
fi

python3 - "$out" "$train" "$test" "$demo" <<'PY'
import re, sys, csv, os
out, train, test, demo = sys.argv[1], sys.argv[2].split(), sys.argv[3].split(), sys.argv[4]

def read(folder):
    text = open(os.path.join(out, folder, "review.txt")).read()
    q = re.search(r"queue: (\d+) places; truth: (\d+) tracks, (\d+) with an error \((\d+) findable", text)
    t = re.search(r"top (\d+): precision ([\d.]+) \((\d+) at an error\), recall ([\d.]+) \((\d+) of", text)
    w = re.search(r"whole queue: recall ([\d.]+) \((\d+)\); the last place needed is number (\d+)", text)
    return dict(places=int(q[1]), errors=int(q[3]), findable=int(q[4]), precision=float(t[2]),
                recall=float(t[4]), covered=int(t[5]), recall_all=float(w[1]), needed=int(w[3]))

def table(name, folders):
    rows = [(f, read(f)) for f in folders]
    print(f"\n{name}")
    print("| recording | places | truth tracks with an error | findable | precision@100 | recall@100 | recall (whole queue) | places to look at |")
    print("|---|---|---|---|---|---|---|---|")
    for f, r in rows:
        print(f"| {f} | {r['places']} | {r['errors']} | {r['findable']} | {r['precision']:.3f} | {r['recall']:.3f} | {r['recall_all']:.3f} | {r['needed']} |")
    if len(rows) > 1:
        mean = lambda k: sum(r[k] for _, r in rows) / len(rows)
        worst_p = min(r['precision'] for _, r in rows)
        worst_r = min(r['recall'] for _, r in rows)
        print(f"| mean | {mean('places'):.1f} | {mean('errors'):.1f} | {mean('findable'):.1f} | {mean('precision'):.3f} | {mean('recall'):.3f} | {mean('recall_all'):.3f} | {mean('needed'):.1f} |")
        print(f"| worst | {max(r['places'] for _, r in rows)} | {max(r['errors'] for _, r in rows)} | | {worst_p:.3f} | {worst_r:.3f} | {min(r['recall_all'] for _, r in rows):.3f} | {max(r['needed'] for _, r in rows)} |")

table("training seeds " + " ".join(train), [f"seed{s}" for s in train])
table("held-out seeds " + " ".join(test), [f"seed{s}" for s in test])
if demo:
    table("the demo (seed 1, rendered and detected)", ["demo"])

# The score's table: places and places at an error per bin over the training seeds.
bins = {}
for s in train:
    for row in csv.DictReader(open(os.path.join(out, f"seed{s}", "calibration.csv"))):
        key = (row["kind"], row["upper"])
        p, e = bins.get(key, (0, 0))
        bins[key] = (p + int(row["places"]), e + int(row["at_error"]))
print("\ncalibration over the training seeds: kind, bin up to, places, at an error, probability")
print("(probability = (at_error + 1) / (places + 2) of the bin; a bin with fewer than 5 places")
print(" is pooled with the bins below it, or with its whole kind when there are none)")
by_kind = {}
for (kind, upper), (p, e) in bins.items():
    by_kind.setdefault(kind, []).append((upper, p, e))
for kind, rows in by_kind.items():
    P = sum(p for _, p, _ in rows)
    E = sum(e for _, _, e in rows)
    for i, (upper, p, e) in enumerate(rows):
        pp, ee, j = p, e, i
        while pp < 5 and j > 0:
            j -= 1
            pp += rows[j][1]
            ee += rows[j][2]
        if pp < 5:
            pp, ee = P, E
        print(f"{kind:20s} {upper:>6s} {p:6d} {e:6d} {(ee + 1) / (pp + 2):.3f}")
PY
