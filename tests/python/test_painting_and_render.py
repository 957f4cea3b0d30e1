"""overcoat.paint, Painting and render against `overcoat paint`, `reembed` and `render`."""
import json
import os
import signal
import threading

import numpy as np
import pytest

import overcoat


def assert_same_strokes(a, b):
    assert len(a) == len(b)
    for s, t in zip(a, b):
        assert s.keys() == t.keys()
        for key in s:
            if isinstance(s[key], np.ndarray):
                np.testing.assert_array_equal(s[key], t[key], err_msg=key)
            else:
                assert s[key] == t[key], key


@pytest.mark.parametrize("mode", ["exact", "cached"])
def test_paint_is_the_cli_paint(cli, data_dir, tmp_path, mode):
    script = data_dir / "scripts" / "sphere_tools.json"
    out, report = tmp_path / "p.json", tmp_path / "r.json"
    cli("paint", script, "-o", out, "--report", report, f"--{mode}")
    ours = overcoat.paint(script, mode=mode)
    theirs = overcoat.Painting.load(out)
    assert ours.embedding == theirs.embedding == mode
    assert len(ours) == len(theirs) > 0
    assert_same_strokes(ours.strokes, theirs.strokes)
    assert_same_strokes(ours.sculpts, theirs.sculpts)
    # Every kind of stroke the script paints comes through with its arrays.
    tools = {s["tool"] for s in ours.strokes}
    assert tools == {"level_set", "hair", "feather"}
    for s in ours.strokes:
        n = len(s["points"])
        assert s["points"].shape == (n, 3) and s["widths"].shape == (n,) and s["screen_pixels"].shape == (n, 2)
        assert s["color"].shape == (4,)
        assert (s["end_level"] is None) == (s["tool"] == "level_set")
    cli_report = json.loads(report.read_text())
    assert ours.report.keys() == cli_report.keys()
    assert ours.report["summary"] == cli_report["summary"] if mode == "exact" else True
    assert len(ours.report["strokes"]) == len(cli_report["strokes"])
    assert theirs.report is None


def test_save_writes_what_the_cli_reads(cli, data_dir, tmp_path):
    painting = overcoat.paint(data_dir / "scripts" / "sphere_tools.json")
    path = tmp_path / "sub" / "saved.json"
    path.parent.mkdir()
    painting.save(path)
    stats = cli.json("stats", path, "--json")
    assert stats["strokes"] == len(painting)
    assert_same_strokes(overcoat.Painting.load(path).strokes, painting.strokes)
    assert json.loads(path.read_text()) == painting.to_json()
    with pytest.raises(overcoat.IoError):
        painting.save(tmp_path / "no-such-folder" / "p.json")
    assert not (tmp_path / "no-such-folder").exists()


def test_reembed_is_the_cli_reembed(cli, data_dir, tmp_path):
    source = tmp_path / "p.json"
    cli("paint", data_dir / "scripts" / "sphere_tools.json", "-o", source)
    moved = tmp_path / "moved.json"
    theirs = cli.json("reembed", source, "-o", moved, "--translate", "0.1,0,0.05", "--json")
    painting = overcoat.Painting.load(source)
    ours = painting.reembed(translate=[0.1, 0.0, 0.05])
    theirs.pop("output")
    assert ours == theirs
    assert ours["moved"] > 0
    assert_same_strokes(painting.strokes, overcoat.Painting.load(moved).strokes)
    with pytest.raises(overcoat.ArgumentError, match="nothing to change"):
        painting.reembed()
    with pytest.raises(overcoat.ArgumentError, match="no proxy 'nose'"):
        painting.reembed(proxy="nose", translate=[0, 0, 1])
    with pytest.raises(ValueError, match="^transform"):
        painting.reembed(transform=[1.0, 0.0])


def test_render_is_the_cli_png(cli, data_dir, tmp_path):
    import matplotlib.image
    source = tmp_path / "p.json"
    cli("paint", data_dir / "scripts" / "sphere_tools.json", "-o", source)
    painting = overcoat.Painting.load(source)
    for flags, kwargs in [
        (["--size", "160x120"], dict(size=(160, 120))),
        (["--camera", "side", "--size", "96x64", "--background", "0,0,0,0"],
         dict(camera="side", size=(96, 64), background=(0, 0, 0, 0))),
        (["--orbit", "30,20", "--size", "80x80", "--show-proxies"], dict(orbit=(30, 20), size=(80, 80), show_proxies=True)),
    ]:
        png = tmp_path / "still.png"
        cli("render", source, "-o", png, "-q", *flags)
        expected = np.rint(matplotlib.image.imread(png) * 255).astype(np.uint8)
        image = overcoat.render(painting, **kwargs)
        assert image.dtype == np.uint8 and image.shape == expected.shape
        np.testing.assert_array_equal(image, expected)
        assert (image[..., 3] > 0).any()
    with pytest.raises(overcoat.ArgumentError, match="^camera: .*no camera named 'top'"):
        overcoat.render(painting, camera="top")
    with pytest.raises(overcoat.ArgumentError, match="^size"):
        overcoat.render(painting, size=(0, 10))
    with pytest.raises(overcoat.ArgumentError, match="^background"):
        overcoat.render(painting, background=(2, 0, 0))


def test_bad_paintings_and_scripts(cli, data_dir, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "overcoat-painting", "version": 99}')
    with pytest.raises(overcoat.FormatError) as e:
        overcoat.Painting.load(bad)
    assert cli.fails("stats", bad).strip() == "overcoat: " + str(e.value)
    script = tmp_path / "script.json"
    script.write_text('{"format": "overcoat-input", "version": 1, "proxies": [], "cameras": [], "actions": [1]}')
    with pytest.raises(overcoat.FormatError) as e:
        overcoat.paint(script)
    assert cli.fails("paint", script, "-o", tmp_path / "out.json").strip() == "overcoat: " + str(e.value)
    assert not (tmp_path / "out.json").exists()
    with pytest.raises(ValueError, match="^mode: must be 'exact' or 'cached', got 'fast'"):
        overcoat.paint(data_dir / "scripts" / "sphere_tools.json", mode="fast")


def sculpted_sphere_script(data_dir, path):
    """The sphere with 120 overlapping sculpts and 250 strokes across its front: about a
    second to paint or re-embed in release (each stroke sees the kernels)."""
    actions = []
    for i in range(120):
        x, y = 260.0 + 10.0 * (i % 12), 180.0 + 12.0 * (i // 12)
        actions.append({"type": "sculpt", "camera": "front", "proxy": "ball", "level": 0.0, "height": 0.02,
                        "radius": 0.3, "points": [[x, y, 1.0], [x + 10.0, y + 4.0, 1.0]]})
    for i in range(250):
        actions.append({"type": "stroke", "camera": "front", "proxy": "ball", "tool": "level_set", "level": 0.0,
                        "brush": {"color": [0.8, 0.2, 0.1, 1.0], "width_px": 4, "shape": "round"},
                        "points": [[270.0 + 3.5 * k, 180.0 + 0.4 * i, 1.0] for k in range(30)]})
    path.write_text(json.dumps({
        "format": "overcoat-input", "version": 1,
        "proxies": [{"name": "ball", "file": str(data_dir / "meshes" / "sphere.obj")}],
        "cameras": [{"name": "front", "eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0],
                     "projection": "perspective", "fov_y_deg": 40, "width": 640, "height": 480}],
        "actions": actions}))
    return path


def test_ctrl_c_stops_paint_and_reembed_in_the_middle(data_dir, tmp_path):
    """SIGINT during a long call raises KeyboardInterrupt from inside it, between two of its
    strokes: an interrupted re-embed leaves the painting as it was. (Python would otherwise
    run the handler only once the call had returned, the re-embed applied.)"""
    script = sculpted_sphere_script(data_dir, tmp_path / "sculpted.json")

    def interrupted(call):
        timer = threading.Timer(0.2, os.kill, (os.getpid(), signal.SIGINT))
        timer.start()
        try:
            with pytest.raises(KeyboardInterrupt):
                call()
        finally:
            timer.cancel()

    interrupted(lambda: overcoat.paint(script))
    painting = overcoat.paint(script)
    before = painting.to_json()
    interrupted(lambda: painting.reembed(translate=[0.3, 0.0, 0.0]))
    assert painting.to_json() == before
    # Not interrupted, the same re-embed moves the strokes.
    assert painting.reembed(translate=[0.3, 0.0, 0.0])["moved"] > 0
    assert painting.to_json() != before
