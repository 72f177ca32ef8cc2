#!/usr/bin/env python3
"""Markdown table of bench/implementations_bench's JSON (ci/bench-implementations.sh):
per implementation, the AS4 frame's median at 512x512 and 3840x2160 with the default
launch, as tuned (lanes and work-group shape) and with the fastest count, and what --tune
cost."""
import json
import sys


def medians(benchmarks):
    found = {}
    for b in benchmarks:
        if b.get("aggregate_name", "median") != "median":
            continue
        name = b["run_name"].removesuffix("/real_time").removesuffix("/iterations:1")
        found[name] = (b["real_time"], int(b.get("lanes", 0)),
                       b.get("label", "").removeprefix("group "))
    return found


def main(path):
    with open(path) as f:
        runs = medians(json.load(f)["benchmarks"])
    implementations = sorted({n.split("/")[1] for n in runs if n.startswith("frame/")})
    print("| implementation | size | default (lanes) | tuned (lanes, group) | default / tuned"
          " | fastest count (lanes) | default / fastest | 1 lane (the old default on Intel and"
          " rusticl) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for impl in implementations:
        for size in ("512x512", "3840x2160"):
            default = runs.get(f"frame/{impl}/default/{size}")
            tuned = runs.get(f"frame/{impl}/tuned/{size}")
            counts = [runs[n] for n in runs if n.startswith(f"frame/{impl}/") and
                      n.endswith(size) and "/default/" not in n and "/tuned/" not in n]
            if not default or not tuned or not counts:
                continue
            best = min(counts)
            scalar = runs.get(f"frame/{impl}/1/{size}", (float("nan"), 1, ""))
            print(f"| {impl} | {size} | {default[0]:.2f} ms ({default[1]}) | "
                  f"{tuned[0]:.2f} ms ({tuned[1]}, {tuned[2]}) | {default[0] / tuned[0]:.2f} | "
                  f"{best[0]:.2f} ms ({best[1]}) | {default[0] / best[0]:.2f} | "
                  f"{scalar[0]:.2f} ms |")
    print()
    print("| implementation | --tune at 3840x2160 (empty program cache) | chosen (lanes, group) |")
    print("| --- | --- | --- |")
    for impl in implementations:
        tune = runs.get(f"tune/{impl}/3840x2160")
        if tune:
            # Google Benchmark drops a label that differs between repetitions
            group = tune[2] or "group varied between the runs"
            print(f"| {impl} | {tune[0] / 1000:.1f} s | {tune[1]}, {group} |")


if __name__ == "__main__":
    main(sys.argv[1])
