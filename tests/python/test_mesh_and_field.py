"""overcoat.Mesh, Field and CachedField against the CLI's answers on the same inputs."""
import numpy as np
import pytest

import overcoat


@pytest.mark.parametrize("name", ["sphere.obj", "sphere_inward.obj", "sphere_open.obj", "two_spheres.obj", "box.obj"])
def test_mesh_info_is_the_cli_info(cli, data_dir, name):
    path = str(data_dir / "meshes" / name)
    mesh = overcoat.Mesh.load(path)
    assert mesh.info() == cli.json("info", "--json", path)
    assert mesh.name == name.rsplit(".", 1)[0]


def test_mesh_arrays_are_the_mesh(data_dir):
    mesh = overcoat.Mesh.load(data_dir / "meshes" / "torus.obj")
    info = mesh.info()
    v, t = mesh.vertices, mesh.triangles
    assert v.shape == (info["vertices"], 3) and v.dtype == np.float64
    assert t.shape == (info["triangles"], 3) and t.dtype == np.uint32
    assert t.max() < len(v)
    np.testing.assert_array_equal(v.min(axis=0), info["bbox"][0])
    np.testing.assert_array_equal(v.max(axis=0), info["bbox"][1])


def random_points(seed, n, scale=1.5):
    return np.random.default_rng(seed).uniform(-scale, scale, size=(n, 3))


def cli_samples(cli, source, points_path, *flags):
    samples = cli.json("field", source, "--points", points_path, "--json", *flags)["samples"]
    return np.array([s["value"] for s in samples]), np.array([s["gradient"] for s in samples])


@pytest.mark.parametrize("cached", [False, True])
def test_sample_is_the_cli_field(cli, data_dir, points_file, cached):
    path = str(data_dir / "meshes" / "torus.obj")
    points = random_points(1, 3000)
    # Half of them near the surface, where the cache serves them from its grid.
    field = overcoat.Field(overcoat.Mesh.load(path))
    values, _ = field.sample(points)
    points[::2] -= 0.9 * values[::2, None] * field.sample(points[::2])[1]
    sampled = overcoat.CachedField(field) if cached else field
    values, gradients = sampled.sample(points)
    expected_values, expected_gradients = cli_samples(cli, path, points_file(points), *(["--cached"] if cached else []))
    np.testing.assert_allclose(values, expected_values, rtol=0, atol=1e-12)
    np.testing.assert_allclose(gradients, expected_gradients, rtol=0, atol=1e-12)
    if cached:
        assert sampled.stats()["voxels_filled"] > 0  # the grid served some: not the exact path twice


def test_sample_reads_strided_arrays_in_place(data_dir):
    field = overcoat.Field(overcoat.Mesh.load(data_dir / "meshes" / "sphere.obj"))
    wide = random_points(2, 400).reshape(200, 6)  # every other triple is a point
    strided = wide[:, ::2]
    assert not strided.flags["C_CONTIGUOUS"]
    np.testing.assert_array_equal(field.sample(strided)[0], field.sample(np.ascontiguousarray(strided))[0])


def test_sculpts_replayed_from_a_painting_give_the_cli_field(cli, data_dir, tmp_path, points_file):
    painting_path = tmp_path / "p.json"
    cli("paint", data_dir / "scripts" / "sphere_tools.json", "-o", painting_path)
    painting = overcoat.Painting.load(painting_path)
    assert painting.sculpts, "the script has a sculpt stroke"
    field = overcoat.Field(overcoat.Mesh.load(data_dir / "meshes" / "sphere.obj"))
    for s in painting.sculpts:
        k = field.add_sculpt(s["points"], s["radius"], s["height"])
        assert k == pytest.approx(s["amplitude"], rel=1e-12)
    assert len(field.sculpts) == len(painting.sculpts)
    # Probe along the sculpt's centreline, where it acts.
    centre = painting.sculpts[0]["points"]
    points = np.concatenate([centre, centre * 1.02, random_points(3, 500)])
    values, gradients = field.sample(points)
    expected_values, expected_gradients = cli_samples(cli, painting_path, points_file(points))
    np.testing.assert_allclose(values, expected_values, rtol=0, atol=1e-12)
    np.testing.assert_allclose(gradients, expected_gradients, rtol=0, atol=1e-11)


@pytest.mark.parametrize("cached", [False, True])
def test_add_and_undo_sculpt(data_dir, cached):
    field = overcoat.Field(overcoat.Mesh.load(data_dir / "meshes" / "sphere.obj"))
    target = overcoat.CachedField(field) if cached else field
    centreline = np.array([[0.0, 0.0, 1.0], [0.2, 0.0, 0.98]])
    probes = np.concatenate([centreline, random_points(4, 300, 1.2)])
    before = target.sample(probes)
    k = target.add_sculpt(centreline, 0.3, 0.1)
    assert k > 0
    during = target.sample(probes)
    # On the centreline the level-0 surface rose by the height: f there fell by about K.
    assert during[0][0] < before[0][0] - 0.05
    target.undo_sculpt()
    after = target.sample(probes)
    np.testing.assert_array_equal(after[0], before[0])  # undo restores the field bit for bit
    np.testing.assert_array_equal(after[1], before[1])
    with pytest.raises(overcoat.ArgumentError, match="no sculpt stroke"):
        target.undo_sculpt()
    with pytest.raises(overcoat.ArgumentError, match="height"):
        target.add_sculpt(centreline, 0.1, 0.2)


@pytest.mark.parametrize("cached", [False, True])
def test_trace_finds_the_level(cli, data_dir, points_file, cached):
    path = str(data_dir / "meshes" / "torus.obj")
    field = overcoat.Field(overcoat.Mesh.load(path))
    lo, hi = field.bounds
    rng = np.random.default_rng(5)
    n = 400
    origins = rng.uniform(lo, hi, size=(n, 3)) * 3.0
    targets = rng.uniform(lo, hi, size=(n, 3)) * 0.5
    directions = targets - origins  # not unit length: trace normalises
    level = 0.05
    traced = overcoat.CachedField(field, levels=[level]) if cached else field
    hit, t, at = traced.trace(origins, directions, level=level)
    assert hit.dtype == np.bool_ and 50 < hit.sum() < n
    unit = directions / np.linalg.norm(directions, axis=1, keepdims=True)
    np.testing.assert_allclose(at[hit], origins[hit] + t[hit, None] * unit[hit])
    assert np.isnan(t[~hit]).all() and np.isnan(at[~hit]).all()
    # The CLI's exact field at the hits: on the level, to 1e-6 for the exact field, and within
    # the cache's largest interpolation error (0.1 voxel, tests/cache) for the cache's roots.
    values, _ = cli_samples(cli, path, points_file(at[hit]))
    tolerance = 0.1 * traced.voxel_size if cached else 1e-6
    assert np.abs(values - level).max() < tolerance
    # Nothing in front of a hit: the exact field keeps its side of the level up to it.
    for i in np.flatnonzero(hit)[:40]:
        before = origins[i] + np.linspace(0.0, 0.98, 50)[:, None] * t[i] * unit[i]
        assert (field.sample(before)[0] > level - (tolerance if cached else 1e-9)).all()
    # A ray pointing away from everything misses.
    away = traced.trace(np.array([[0.0, 5.0, 0.0]]), np.array([[0.0, 1.0, 0.0]]))
    assert not away[0][0]


def test_cached_stats_and_cross_check(cli, data_dir, tmp_path):
    field = overcoat.Field(overcoat.Mesh.load(data_dir / "meshes" / "torus.obj"))
    cache = overcoat.CachedField(field)
    points = random_points(6, 2000, 1.2)
    values, gradients = field.sample(points)
    near = points - values[:, None] * gradients  # onto the surface
    errors = cache.cross_check(near)
    assert errors.shape == (len(near),)
    assert 0 < errors.max() < 0.1
    stats = cache.stats()
    assert stats["max_error_voxels"] == errors.max()
    # The keys of the paint report's cache entries (their proxy, voxel and tolerance aside).
    report = tmp_path / "r.json"
    cli("paint", data_dir / "scripts" / "sphere_tools.json", "-o", tmp_path / "p.json", "--cached", "--report", report)
    import json
    entry = json.loads(report.read_text())["caches"][0]
    assert set(stats) == set(entry) - {"proxy", "voxel_size", "tolerance_voxels"}


# Keys that are timings or depend on them: the rest must be the CLI's, value for value.
TIMED = {"exact_us", "cached_us", "speedup", "cached_batch_us", "lazy_fill_s", "lazy_cold_batch_s", "eager_build_s"}


@pytest.mark.parametrize("flags", [dict(), dict(samples=1500, seed=3, band=2.0, level=0.1, voxel_size=0.02)])
def test_compare_is_the_cli_compare(cli, data_dir, flags):
    path = str(data_dir / "meshes" / "torus.obj")
    field = overcoat.Field(overcoat.Mesh.load(path))
    ours = overcoat.compare(field, **flags)
    names = {"samples": "--samples", "seed": "--seed", "band": "--band", "level": "--level", "voxel_size": "--voxel"}
    args = [a for k, v in flags.items() for a in (names[k], v)]
    theirs = cli.json("compare", path, "--json", *args)
    assert set(ours) == set(theirs)
    for key in set(ours) - TIMED:
        assert ours[key] == theirs[key], key
    for key in TIMED:
        assert ours[key] > 0, key


def test_errors_are_typed_with_the_cli_messages(cli, data_dir, tmp_path):
    missing = tmp_path / "missing.obj"
    with pytest.raises(overcoat.IoError) as e:
        overcoat.Mesh.load(missing)
    assert cli.fails("info", missing).strip() == "overcoat: " + str(e.value)
    assert e.value.file == str(missing) and e.value.problem
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nf 1 2 7\n")
    with pytest.raises(overcoat.FormatError) as e:
        overcoat.Mesh.load(bad)
    assert cli.fails("info", bad).strip() == "overcoat: " + str(e.value)
    assert isinstance(e.value, overcoat.Error) and isinstance(e.value, RuntimeError)
    field = overcoat.Field(overcoat.Mesh.load(data_dir / "meshes" / "sphere.obj"))
    with pytest.raises(overcoat.ArgumentError) as e:
        overcoat.compare(field, samples=0)
    assert cli.fails("compare", data_dir / "meshes" / "sphere.obj", "--samples", 0).strip() == "overcoat: " + str(e.value)
    with pytest.raises(overcoat.ArgumentError, match="band"):
        overcoat.CachedField(field, band=-1.0)


BAD_ARRAYS = [
    ([[0.0, 0.0, 0.0]], "numpy array"),                    # a list
    (np.zeros((4, 3), dtype=np.float32), "float64"),       # wrong dtype
    (np.zeros((4, 3), dtype=np.int64), "float64"),
    (np.zeros((4, 2)), r"shape \(N, 3\), got \(4, 2\)"),   # wrong shape
    (np.zeros(12), r"got \(12,\)"),
    (np.array([[0.0, 0.0, 0.0], [np.nan, 0.0, 0.0]]), "row 1 is not finite"),
    (np.array([[0.0, np.inf, 0.0]]), "row 0 is not finite"),
]


@pytest.mark.parametrize("array,message", BAD_ARRAYS)
def test_bad_arrays_raise_value_error_naming_the_argument(data_dir, array, message):
    field = overcoat.Field(overcoat.Mesh.load(data_dir / "meshes" / "sphere.obj"))
    cache = overcoat.CachedField(field)
    good = np.zeros((len(array) if hasattr(array, "__len__") else 1, 3)) + [0.0, 0.0, 3.0]
    calls = [
        ("points", lambda: field.sample(array)),
        ("points", lambda: cache.sample(array)),
        ("points", lambda: cache.cross_check(array)),
        ("points", lambda: field.add_sculpt(array, 0.3, 0.1)),
        ("origins", lambda: field.trace(array, good)),
        ("dirs", lambda: cache.trace(good, array)),
    ]
    for argument, call in calls:
        with pytest.raises(ValueError, match=f"^{argument}: .*{message}"):
            call()
    assert len(field.sculpts) == 0  # nothing half-done


def test_bad_values_raise_value_error(data_dir):
    field = overcoat.Field(overcoat.Mesh.load(data_dir / "meshes" / "sphere.obj"))
    o = np.array([[0.0, 0.0, 3.0]])
    with pytest.raises(ValueError, match="^dirs: row 0 has zero length"):
        field.trace(o, np.zeros((1, 3)))
    with pytest.raises(ValueError, match="^dirs: has 2 rows, origins 1"):
        field.trace(o, np.ones((2, 3)))
    with pytest.raises(ValueError, match="^t_max"):
        field.trace(o, -o, t_max=-1.0)
    with pytest.raises(ValueError, match="^voxel_size"):
        overcoat.CachedField(field, voxel_size=0.0)
    empty = field.sample(np.zeros((0, 3)))
    assert empty[0].shape == (0,) and empty[1].shape == (0, 3)
