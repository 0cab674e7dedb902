#!/usr/bin/python3
"""Benchmarks - the batch table of benchmarks/RESULTS.md ("Batch evaluation") from batch_benchmark_native.

Runs the binary `--runs` times, each row a median of `--repetitions` (7) of `--min-time` (0.2 s), and
prints one markdown row per function and scalar type: ns per state of the scalar call and of packets on
one thread, their ratio, and two threads against one (kept `Workers`, 16384 and 262144 states; started
per call). Every cell is the range over the runs. Each run's line gives the core-to-core round trip and the kept-`Workers` 2 / 1 ratios
on the smaller batch: on a VM the round trip tells whether the host has placed the two vCPUs close
together (about 100 ns) or far apart (several hundred), which moves those ratios (RESULTS.md, "Batch").

With `--workers-only`, only the `Workers` rows run, and the median (min-max) of their 2 / 1 ratios over
the runs is printed, the form in which RESULTS.md states the two-core goal.

Usage: benchmarks/batch_table.py BINARY [--runs N] [--workers-only] [--repetitions N] [--min-time S]
"""
import argparse
import datetime
import json
import statistics
import subprocess
import sys

FUNCTIONS = ["LegLengths", "InverseDynamics"]
TYPES = ["double", "float"]
SIZES = [16384, 262144]


def run_once(binary, only_workers, repetitions, min_time):
    """{run_name: median ns per state}, and the median core-to-core round trip in ns."""
    cmd = [binary, f"--benchmark_repetitions={repetitions}", f"--benchmark_min_time={min_time}",
           "--benchmark_report_aggregates_only=true", "--benchmark_format=json"]
    if only_workers:
        cmd.append("--benchmark_filter=packets_on_workers|core_to_core")
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError) as error:
        sys.exit(f"batch_table.py: could not run {binary}: {error}")
    report = json.loads(done.stdout)
    medians, round_trip = {}, None
    for row in report["benchmarks"]:
        if row.get("error_occurred"):
            sys.exit(f"batch_table.py: {row['run_name']}: {row.get('error_message', 'failed')}")
        if row.get("aggregate_name") != "median":
            continue
        if "ns_per_round_trip" in row:
            round_trip = row["ns_per_round_trip"]
        elif "ns_per_state" in row:
            medians[row["run_name"]] = row["ns_per_state"]
    if round_trip is None or not medians:
        sys.exit(f"batch_table.py: {binary} has no batch rows (is it batch_benchmark_native?)")
    return medians, round_trip


def name(kind, function, scalar, rest=""):
    return f"{kind}<{function}, {scalar}>{rest}/real_time"


def two_over_one(medians, kind, function, scalar, states):
    one = medians[name(kind, function, scalar, f"/threads:1/states:{states}")]
    two = medians[name(kind, function, scalar, f"/threads:2/states:{states}")]
    return one / two


def span(values, digits):
    return f"{min(values):.{digits}f}-{max(values):.{digits}f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary", help="build/bin/batch_benchmark_native")
    parser.add_argument("--runs", type=int, default=3, help="runs of the binary (default 3)")
    parser.add_argument("--workers-only", action="store_true", help="only the kept-Workers rows")
    parser.add_argument("--repetitions", type=int, default=7, help="repetitions per run, medians taken (default 7)")
    parser.add_argument("--min-time", type=float, default=0.2, help="seconds per repetition (default 0.2)")
    args = parser.parse_args()
    if args.runs < 1 or args.repetitions < 2 or args.min_time <= 0:
        parser.error("--runs must be at least 1, --repetitions at least 2 (a median) and --min-time positive")
    runs = []
    for r in range(args.runs):
        started = datetime.datetime.now(datetime.timezone.utc).strftime("%H:%M:%S")
        medians, round_trip = run_once(args.binary, args.workers_only, args.repetitions, args.min_time)
        runs.append(medians)
        ratios = ", ".join(f"{f} {t} {two_over_one(medians, 'packets_on_workers', f, t, SIZES[0]):.2f}"
                           for f in FUNCTIONS for t in TYPES)
        print(f"run {r + 1} at {started} UTC: core-to-core round trip {round_trip:.0f} ns; Workers 2 / 1 on "
              f"{SIZES[0]} states: {ratios}", flush=True)
    for function in FUNCTIONS:
        for scalar in TYPES:
            workers = {n: [two_over_one(m, "packets_on_workers", function, scalar, n) for m in runs] for n in SIZES}
            if args.workers_only:
                cells = [f"{n} states {statistics.median(v):.2f} ({span(v, 2)})" for n, v in workers.items()]
                print(f"{function} {scalar}: Workers 2 / 1, median (min-max) of {len(runs)}: " + ", ".join(cells))
                continue
            scalar_call = [m[name("scalar_calls", function, scalar)] for m in runs]
            lanes = [m[name("packets", function, scalar, f"/threads:1/states:{SIZES[0]}")] for m in runs]
            per_call = [span([two_over_one(m, "packets", function, scalar, n) for m in runs], 2) for n in SIZES]
            print(f"| {function} | {scalar} | {span(scalar_call, 1)} | {span(lanes, 2)} | "
                  f"{span([s / l for s, l in zip(scalar_call, lanes)], 2)} | {span(workers[SIZES[0]], 2)} | "
                  f"{span(workers[SIZES[1]], 2)} | {per_call[0]} / {per_call[1]} |")


if __name__ == "__main__":
    main()
