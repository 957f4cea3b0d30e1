#!/usr/bin/env python3
"""How close level-set strokes lie to their level, on closed and on open or multi-part
proxies: the held-out-style check of issue 17 ("paint on Wuson and on a two-part
overlapping proxy").

For each proxy, 240 level-set strokes (12-30 points, 60-220 px, levels 0 or up to 3% of
the bounding-box diagonal) are painted from six cameras around it with `overcoat paint`,
then the exact field is sampled at every stroke point that hit the surface (not a
fallback) with `overcoat field`, and |f - level| is summarised, for strokes wholly on the
surface and for strokes that ran past a silhouette. Proxies: a smooth sphere (5,120
triangles), a faceted one (80), a box, a box with an overlapping ball (one mesh of two
closed parts: the union's field), and assimp's `OBJ/WusonOBJ.obj` (open, 51 parts, signed
by the winding number).

  /usr/bin/python3 bench/level_set_fidelity.py [--build build]
"""
import argparse
import json
import math
import random
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from make_meshes import box, icosphere, write_obj  # noqa: E402

WUSON = Path("/usr/share/assimp/models/OBJ/WusonOBJ.obj")
W, H = 960, 540


def input_script(mesh, centre, distance, diagonal, seed):
    """240 level-set strokes across the middle of six views around `centre`."""
    rng = random.Random(seed)
    cameras, actions = [], []
    for i, (el, az) in enumerate([(10, 0), (20, 72), (-15, 144), (30, 216), (0, 288), (60, 30)]):
        e, a = math.radians(el), math.radians(az)
        eye = [centre[0] + distance * math.cos(e) * math.sin(a), centre[1] + distance * math.sin(e),
               centre[2] + distance * math.cos(e) * math.cos(a)]
        cameras.append({"name": f"c{i}", "eye": eye, "target": list(centre), "up": [0, 1, 0],
                        "projection": "perspective", "fov_y_deg": 40.0, "width": W, "height": H})
    for cam in cameras:
        for _ in range(40):
            x0, y0 = rng.uniform(0.2 * W, 0.7 * W), rng.uniform(0.2 * H, 0.8 * H)
            angle, length, n = rng.uniform(0, math.pi), rng.uniform(60, 220), rng.randint(12, 30)
            points = [[round(x0 + length * t * math.cos(angle), 2), round(y0 + length * t * math.sin(angle), 2), 1.0]
                      for t in (j / (n - 1) for j in range(n))]
            level = round(rng.choice([0.0, 0.0, rng.uniform(0, 0.03 * diagonal)]), 4)
            actions.append({"type": "stroke", "camera": cam["name"], "proxy": "p", "tool": "level_set", "level": level,
                            "brush": {"color": [0.5, 0.5, 0.5, 1], "width_px": 6, "shape": "round"}, "points": points})
    return {"format": "overcoat-input", "version": 1, "proxies": [{"name": "p", "file": str(mesh)}],
            "cameras": cameras, "actions": actions}


def measure(cli, folder, name, mesh, centre, distance, diagonal, seed):
    script, painting, report, points = (folder / f"{name}{s}" for s in (".input.json", ".json", ".report.json", ".txt"))
    script.write_text(json.dumps(input_script(mesh, centre, distance, diagonal, seed)))
    subprocess.run([cli, "paint", script, "-o", painting, "--report", report, "-q"], check=True, stdout=subprocess.DEVNULL)
    strokes = json.loads(painting.read_text())["strokes"]
    entries = [e for e in json.loads(report.read_text())["strokes"] if e["kind"] == "stroke"]
    xyz, levels, past_silhouette, fallbacks = [], [], [], 0
    for e in entries:
        s = strokes[e["index"]]
        missed = {f["point"] for f in e.get("fallbacks", [])}
        fallbacks += len(missed)
        for i, p in enumerate(s["points"]):
            if i not in missed:
                xyz.append(p)
                levels.append(s["level"])
                past_silhouette.append(bool(missed))
    np.savetxt(points, np.array(xyz))
    sampled = subprocess.run([cli, "field", painting, "--points", points, "--json", "-q"], check=True,
                             capture_output=True, text=True).stdout
    f = np.array([s["value"] for s in json.loads(sampled)["samples"]])
    off = np.abs(f - np.array(levels))
    past = np.array(past_silhouette)
    split = sum(1 for s in strokes if s["piece"] == 1)
    row = [name, len({s["action"] for s in strokes}), split, len(off), fallbacks]
    for part in (~past, past):
        d = off[part]
        row += ([f"{100 * (d < 1e-3).mean():.1f}%", f"{np.percentile(d, 99):.4f}", f"{d.max():.4f}"] if d.size
                else ["-", "-", "-"])
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=str(ROOT / "build"), help="build folder holding src/cli/overcoat")
    args = parser.parse_args()
    cli = str(Path(args.build) / "src/cli/overcoat")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        bv, bf = box((-1, -1, -1), (1, 1, 1))
        sv, sf = icosphere(4, 0.8, (1.0, 0.6, 0.5))
        write_obj(folder / "box.obj", bv, bf, "box")
        write_obj(folder / "box_and_ball.obj", list(bv) + list(sv), list(bf) + [tuple(k + len(bv) for k in t) for t in sf],
                  "a box and an overlapping ball")
        v1, f1 = icosphere(1)
        write_obj(folder / "faceted_sphere.obj", v1, f1, "faceted sphere")
        cases = [("sphere", ROOT / "data/meshes/sphere.obj", (0, 0, 0), 4.5, 3.46, 3),
                 ("faceted_sphere", folder / "faceted_sphere.obj", (0, 0, 0), 4.5, 3.46, 3),
                 ("box", folder / "box.obj", (0, 0, 0), 6.0, 3.46, 1),
                 ("box_and_ball", folder / "box_and_ball.obj", (0.3, 0.2, 0.2), 7.0, 4.5, 1)]
        if WUSON.exists():
            cases.append(("wuson", WUSON, (0, 0.75, 0), 6.5, 3.7, 2))
        else:
            print(f"{WUSON} is missing (Debian's assimp-testmodels): Wuson left out", file=sys.stderr)
        print("| proxy | strokes | split | points on the surface | fallbacks | on-surface strokes: within 1e-3 | p99 | max "
              "| strokes past a silhouette: within 1e-3 | p99 | max |")
        print("|---" * 11 + "|")
        for case in cases:
            print("| " + " | ".join(str(x) for x in measure(cli, folder, *case)) + " |", flush=True)


if __name__ == "__main__":
    main()
