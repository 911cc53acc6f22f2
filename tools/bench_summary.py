#!/usr/bin/env python3
"""Merges the figures of `make bench` into one flat JSON object {"name": value}.

Inputs (a folder, one file per benchmark program, named <program>.json):
  - Google Benchmark's own --benchmark_out files ({"context": ..., "benchmarks": [...]}): each
    benchmark's real and CPU time per iteration in ns, and its user counters;
  - the flat {"name": value} files the programs write themselves (bench/summary_json.h: the
    ratios against the baseline measured in the same run, loop timing percentiles).
Names are "<program>.<benchmark>.<figure>", units in the figure's name. With --markdown, the
summary is also printed as a table (the README's benchmark figures come from it).

Usage: bench_summary.py RESULTS_DIR OUT_JSON [--markdown]
"""
import json
import pathlib
import sys

TO_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def google_benchmark_figures(program, data):
    figures = {}
    for b in data.get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration":
            continue  # repetitions' aggregates: the iterations are kept
        name = f"{program}.{b['name']}"
        scale = TO_NS.get(b.get("time_unit", "ns"), 1.0)
        figures[f"{name}.real_time_ns"] = b["real_time"] * scale
        figures[f"{name}.cpu_time_ns"] = b["cpu_time"] * scale
        skip = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads",
                "iterations", "real_time", "cpu_time", "time_unit", "family_index",
                "per_family_instance_index", "aggregate_name", "aggregate_unit", "label",
                "error_occurred", "error_message"}
        for key, value in b.items():
            if key not in skip and isinstance(value, (int, float)):
                figures[f"{name}.{key}"] = float(value)
    return figures


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    results, out = pathlib.Path(argv[1]), pathlib.Path(argv[2])
    summary = {}
    for path in sorted(results.glob("*.json")):
        program = path.stem.removesuffix(".figures")
        try:
            data = json.loads(path.read_text())
        except json.JSONDecodeError as e:
            print(f"bench_summary: {path}: not JSON ({e})", file=sys.stderr)
            return 1
        if isinstance(data, dict) and "benchmarks" in data:
            summary.update(google_benchmark_figures(program, data))
        elif isinstance(data, dict):
            for key, value in data.items():
                if isinstance(value, (int, float)):
                    summary[f"{program}.{key}"] = float(value)
        else:
            print(f"bench_summary: {path}: neither format", file=sys.stderr)
            return 1
    out.write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n")
    print(f"bench_summary: {len(summary)} figures in {out}")
    if "--markdown" in argv:
        print("\n| figure | value |\n| --- | --- |")
        for key, value in sorted(summary.items()):
            print(f"| {key} | {value:.6g} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
