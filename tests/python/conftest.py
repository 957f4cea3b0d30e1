"""Fixtures of the Python module's tests: the CLI they compare with, the bundled data, and
a helper that runs the CLI. CTest sets OVERCOAT_CLI, OVERCOAT_DATA_DIR and PYTHONPATH."""
import json
import os
import subprocess
from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def data_dir() -> Path:
    return Path(os.environ["OVERCOAT_DATA_DIR"])


@pytest.fixture(scope="session")
def cli():
    """cli(*args) runs `overcoat` and returns its stdout; cli.fails(*args) returns its stderr
    and checks it exited non-zero."""
    exe = os.environ["OVERCOAT_CLI"]

    class Cli:
        def __call__(self, *args):
            r = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
            assert r.returncode == 0, f"overcoat {' '.join(map(str, args))} failed: {r.stderr}"
            return r.stdout

        def json(self, *args):
            return json.loads(self(*args))

        def fails(self, *args):
            r = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
            assert r.returncode != 0, f"overcoat {' '.join(map(str, args))} succeeded"
            return r.stderr

    return Cli()


def write_points(path: Path, points) -> Path:
    path.write_text("".join(f"{x!r} {y!r} {z!r}\n" for x, y, z in points))
    return path


@pytest.fixture
def points_file(tmp_path):
    """points_file(points) writes an `overcoat field --points` file and returns its path."""
    counter = iter(range(1000))
    return lambda points: write_points(tmp_path / f"points_{next(counter)}.txt", points)
