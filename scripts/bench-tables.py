#!/usr/bin/env python3
"""Markdown tables for docs/benchmarks.md from a `swarmtrack bench` summary.csv.

  scripts/bench-tables.py SUMMARY --metric ct [--variant v=0.01] [--label N]
      one row per series (method/kinetic model), one column per value
  scripts/bench-tables.py SUMMARY --at 150 [--metrics ct,cp,pr,mota,idf1]
      one row per series, one column per metric, at one value of the parameter
  scripts/bench-tables.py SUMMARY --per-value --series joint-sm [--metrics ...]
      one row per value, one column per metric, for one series
"""

import argparse
import csv
import sys

METRICS = ["ct", "cp", "pr", "mota", "idf1", "frames_per_second", "peak_memory_mib",
           "reconstruction_memory_mib"]
# Frames/s and memory are shown with one decimal, quality metrics with three.
ONE_DECIMAL = {"frames_per_second", "peak_memory_mib", "reconstruction_memory_mib"}


def Format(metric, text):
    return f"{float(text):.1f}" if metric in ONE_DECIMAL else f"{float(text):.3f}"


def Markdown(header, rows):
    lines = ["| " + " | ".join(header) + " |",
             "|---|" + "---:|" * (len(header) - 1)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("summary", help="summary.csv written by swarmtrack bench")
    parser.add_argument("--variant", default="", help="variant column to select (e.g. v=0.01)")
    parser.add_argument("--series", help="comma-separated series to keep, in file order")
    parser.add_argument("--metric", choices=METRICS, help="one metric across the values")
    parser.add_argument("--at", help="one parameter value, metrics as columns")
    parser.add_argument("--per-value", action="store_true",
                        help="one row per value for the single --series")
    parser.add_argument("--metrics", default="ct,cp,pr,mota,idf1",
                        help="columns for --at (default ct,cp,pr,mota,idf1)")
    parser.add_argument("--label", help="first header cell (default: the parameter name)")
    args = parser.parse_args()
    if sum([args.metric is not None, args.at is not None, args.per_value]) != 1:
        parser.error("give exactly one of --metric, --at and --per-value")

    with open(args.summary, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["variant"] == args.variant]
    if args.series:
        keep = args.series.split(",")
        rows = [r for r in rows if r["series"] in keep]
    if not rows:
        sys.exit(f"{args.summary}: no rows with variant '{args.variant}'")
    if any(r["failed"] != "0" for r in rows):
        print(f"warning: {args.summary} has failed runs", file=sys.stderr)
    series = list(dict.fromkeys(r["series"] for r in rows))
    label = args.label or rows[0]["parameter"]

    if args.metric:
        values = list(dict.fromkeys(r["value"] for r in rows))
        header = [f"{float(v):g}" for v in values]
        cell = {(r["series"], r["value"]): Format(args.metric, r[args.metric]) for r in rows}
        table = [[s] + [cell.get((s, v), "") for v in values] for s in series]
        print(Markdown([label] + header, table))
    else:
        metrics = args.metrics.split(",")
        for m in metrics:
            if m not in METRICS:
                parser.error(f"--metrics: unknown metric '{m}' (expected one of {METRICS})")
        names = {"ct": "CT", "cp": "CP", "pr": "PR", "mota": "MOTA", "idf1": "IDF1",
                 "frames_per_second": "frames/s", "peak_memory_mib": "peak MiB",
                 "reconstruction_memory_mib": "added MiB"}
        if args.per_value:
            if len(series) != 1:
                parser.error("--per-value needs exactly one --series")
            table = [[f"{float(r['value']):g}"] + [Format(m, r[m]) for m in metrics] for r in rows]
            print(Markdown([label] + [names[m] for m in metrics], table))
            return
        at = {r["series"]: r for r in rows if float(r["value"]) == float(args.at)}
        if not at:
            sys.exit(f"{args.summary}: no rows at {label} = {args.at}")
        table = [[s] + [Format(m, at[s][m]) for m in metrics] for s in series if s in at]
        print(Markdown(["method"] + [names[m] for m in metrics], table))


if __name__ == "__main__":
    main()
