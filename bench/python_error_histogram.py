#!/usr/bin/env python3
"""The worked example of docs/python.md as a script: load a proxy, compare the exact field
and the cache over a grid of points in the band, and plot the error histogram.

  PYTHONPATH=build/python /usr/bin/python3 bench/python_error_histogram.py [MESH] [-o OUT.png]

Writes docs/img/python_error_histogram.png by default.
"""
import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import overcoat  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mesh", nargs="?", default=str(ROOT / "data/demos/creature/body.obj"))
    parser.add_argument("-o", "--output", default=str(ROOT / "docs/img/python_error_histogram.png"))
    parser.add_argument("--grid", type=int, default=96, help="grid points along each axis of the box")
    args = parser.parse_args()

    mesh = overcoat.Mesh.load(args.mesh)
    exact = overcoat.Field(mesh)
    cached = overcoat.CachedField(exact)
    h = cached.voxel_size

    # A regular grid over the box; keep the points within the cache's band (3 voxels).
    lo, hi = exact.bounds
    axes = [np.linspace(lo[k], hi[k], args.grid) for k in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    f_exact, _ = exact.sample(grid)
    band = grid[np.abs(f_exact) < 3 * h]
    f_exact = f_exact[np.abs(f_exact) < 3 * h]
    f_cached, _ = cached.sample(band)
    error_voxels = np.abs(f_cached - f_exact) / h

    summary = overcoat.compare(exact, samples=20000, seed=1)
    print(f"{mesh.path}: {len(band)} grid points in the band, voxel {h:.4g}")
    print(f"  grid error (voxels): p50 {np.median(error_voxels):.3g}, p99 {np.quantile(error_voxels, 0.99):.3g}, "
          f"max {error_voxels.max():.3g}")
    print(f"  overcoat.compare: p99 {summary['error_voxels']['p99']:.3g}, sign flips beyond tolerance "
          f"{summary['sign_flips_beyond_tolerance']}, {summary['speedup']:.1f}x faster warm")

    fig, ax = plt.subplots(figsize=(7, 4), dpi=110)
    floor = 1e-6  # errors below it (the exact answers at feature cells: 0) go in the first bin
    ax.hist(np.maximum(error_voxels, floor), bins=np.logspace(-6, 0, 61), color="#4c72b0",
            label=f"{np.count_nonzero(error_voxels < floor):,} points below 1e-6 voxel in the first bin")
    ax.set_xscale("log")
    ax.axvline(0.05, color="#c44e52", ls="--", label="cache tolerance (0.05 voxel)")
    ax.set_xlabel("|cached - exact| (voxels)")
    ax.set_ylabel("grid points")
    ax.set_title(f"{Path(mesh.path).name}: {len(band):,} grid points within 3 voxels of the surface")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output)
    print(f"  wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
