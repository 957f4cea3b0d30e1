"""The GIL is released during long calls; the module's names, docstrings and type stubs."""
import ast
import threading
import time
from pathlib import Path

import numpy as np

import overcoat


def test_sample_releases_the_gil(data_dir):
    field = overcoat.Field(overcoat.Mesh.load(data_dir / "meshes" / "sphere.obj"))
    points = np.random.default_rng(7).uniform(-1.5, 1.5, size=(400_000, 3))
    result = {}
    worker = threading.Thread(target=lambda: result.setdefault("values", field.sample(points)[0]))
    spins = 0
    start = time.perf_counter()
    worker.start()
    while worker.is_alive():  # pure Python: runs only while the worker's call has let go of the GIL
        spins += 1
    seconds = time.perf_counter() - start
    assert seconds > 0.05, "the call must take long enough to tell"
    # Holding the GIL, the call leaves this loop about 6,000 turns a second (switch intervals
    # around it); released, about 800,000 here.
    assert spins > 100_000 * seconds
    np.testing.assert_array_equal(result["values"], field.sample(points)[0])


def test_threads_sample_while_another_sculpts(data_dir):
    field = overcoat.Field(overcoat.Mesh.load(data_dir / "meshes" / "sphere.obj"))
    cache = overcoat.CachedField(field)
    probes = np.random.default_rng(8).uniform(-1.2, 1.2, size=(20_000, 3))
    reference = cache.sample(probes)[0]
    stop = threading.Event()
    failures = []

    def sculpt():
        line = np.array([[0.0, 0.0, 1.0], [0.3, 0.0, 0.95]])
        while not stop.is_set():
            field.add_sculpt(line, 0.4, 0.1)
            field.undo_sculpt()

    def sample():
        try:
            for _ in range(20):
                values = cache.sample(probes)[0]
                assert np.isfinite(values).all()
        except Exception as e:  # noqa: BLE001 - reported below
            failures.append(e)

    sculptor = threading.Thread(target=sculpt)
    samplers = [threading.Thread(target=sample) for _ in range(3)]
    sculptor.start()
    for t in samplers:
        t.start()
    for t in samplers:
        t.join()
    stop.set()
    sculptor.join()
    assert not failures
    assert not field.sculpts
    np.testing.assert_array_equal(cache.sample(probes)[0], reference)  # every kernel taken back exactly


def public_names(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_every_public_name_has_a_docstring():
    for name in public_names(overcoat):
        item = getattr(overcoat, name)
        assert (item.__doc__ or "").strip(), name
        if isinstance(item, type) and not issubclass(item, BaseException):
            for member in public_names(item):
                assert (getattr(item, member).__doc__ or "").strip(), f"{name}.{member}"


def test_stubs_declare_the_module():
    stub = Path(overcoat.__file__).with_name("overcoat.pyi")
    assert stub.exists(), "the build copies the stubs beside the module"
    tree = ast.parse(stub.read_text())
    declared = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            declared[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)} | {
                n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
        elif isinstance(node, ast.FunctionDef):
            declared[node.name] = set()
        elif isinstance(node, ast.AnnAssign):
            declared[node.target.id] = set()
    assert {n for n in declared if not n.startswith("_")} == public_names(overcoat)
    for name, members in declared.items():
        item = getattr(overcoat, name, None)
        if isinstance(item, type) and not issubclass(item, BaseException):
            assert public_names(item) == {m for m in members if not m.startswith("_")}, name
