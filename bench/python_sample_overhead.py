#!/usr/bin/env python3
"""Bench line python.sample_overhead: what sampling a batch through Python costs against the
same batch through the C++ API, in the same run and process.

  PYTHONPATH=build/python /usr/bin/python3 bench/python_sample_overhead.py [--points N] [--json OUT]
      [--merge BENCH.json]

For the exact field and the warm cache of a bundled proxy (data/demos/creature/body.obj),
alternating Python and C++ runs: `Field.sample(points)` (numpy in and out, GIL released)
against `CanvasField::sampleBatch` over the same points already in a std::vector, timed in
C++ (overcoat._time_sample_batch). Prints one overcoat-bench result per line; --json writes
them, --merge appends them to an overcoat-bench --json file (replacing older python.* lines).
"""
import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

import overcoat

ROOT = Path(__file__).resolve().parent.parent


def load_average():
    """The 1-minute load average, as overcoat-bench records it per case."""
    return float(Path("/proc/loadavg").read_text().split()[0])


def measure(field, points, repeats):
    py_s, cpp_s = [], []
    field.sample(points)  # warm-up: fills the cache's voxels, pages in the arrays
    for _ in range(repeats):
        start = time.perf_counter()
        field.sample(points)
        py_s.append(time.perf_counter() - start)
        cpp_s.append(overcoat._time_sample_batch(field, points, 1)[0])
    return py_s, cpp_s


def result(name, points, py_s, cpp_s, load_start, what):
    n = len(points)
    value, peer = statistics.median(py_s) / n * 1e9, statistics.median(cpp_s) / n * 1e9
    return {
        "name": name,
        "value": value,
        "unit": "ns/sample",
        "median": value,
        "min": min(py_s) / n * 1e9,
        "max": max(py_s) / n * 1e9,
        "reps": len(py_s),
        "peer": f"CanvasField::sampleBatch in C++, same {what} points, same run",
        "peer_value": peer,
        "ratio": value / peer,
        "threads": os.cpu_count(),
        "load_start": load_start,
        "load_end": load_average(),
        "points": n,
        "goal_ratio": 1.2,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--points", type=int, default=1_000_000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--mesh", default=str(ROOT / "data/demos/creature/body.obj"))
    parser.add_argument("--json", help="write the results here")
    parser.add_argument("--merge", help="append the results to this overcoat-bench --json file")
    args = parser.parse_args()
    if args.points < 1 or args.repeats < 1:
        parser.error("--points and --repeats must be positive")

    mesh = overcoat.Mesh.load(args.mesh)
    field = overcoat.Field(mesh)
    lo, hi = field.bounds
    rng = np.random.default_rng(1)
    centre, half = (lo + hi) / 2, (hi - lo) / 2
    uniform = rng.uniform(centre - 1.5 * half, centre + 1.5 * half, size=(args.points, 3))
    cache = overcoat.CachedField(field)
    # Band points: uniform points pulled to within a voxel and a half of the surface.
    values, gradients = field.sample(uniform)
    band = uniform - (values - rng.uniform(-1.5, 1.5, len(values)) * cache.voxel_size)[:, None] * gradients

    results = []
    load = load_average()
    py_s, cpp_s = measure(field, uniform, args.repeats)
    results.append(result("python.sample_overhead.exact", uniform, py_s, cpp_s, load, "uniform (1.5x the box)"))
    load = load_average()
    py_s, cpp_s = measure(cache, band, args.repeats)
    results.append(result("python.sample_overhead", band, py_s, cpp_s, load, "band (warm cache)"))
    for r in results:
        print(f"{r['name']}: {r['value']:.1f} ns/sample through Python, {r['peer_value']:.1f} in C++ "
              f"(ratio {r['ratio']:.3f}, goal <= 1.2; {r['points']} points, median of {r['reps']}, "
              f"load {r['load_start']} -> {r['load_end']})")
    if args.json:
        Path(args.json).write_text(json.dumps({"results": results}, indent=1) + "\n")
    if args.merge:
        path = Path(args.merge)
        doc = json.loads(path.read_text())
        doc["results"] = [r for r in doc["results"] if not r["name"].startswith("python.")] + results
        tmp = path.with_suffix(path.suffix + ".tmp")
        tmp.write_text(json.dumps(doc, indent=1) + "\n")
        tmp.replace(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
