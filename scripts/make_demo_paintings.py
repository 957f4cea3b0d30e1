#!/usr/bin/env python3
"""Writes the bundled demo paintings: proxies and input scripts (format "overcoat-input" v1)
in data/demos/<painting>/, in the spirit of the paper's Figures 1, 6, 7 and 8.

Each painting has thousands of strokes painted from several cameras, as an artist would:
short strokes placed where the proxy is seen frontally, following the form, with colours
that vary over it. Deterministic (fixed seeds). Run: python3 scripts/make_demo_paintings.py
"""
import json
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_meshes import icosphere, write_obj  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "demos")
WIDTH, HEIGHT, FOV = 1280, 720, 40.0


# --- small vector helpers -------------------------------------------------------------
def add(a, b): return tuple(x + y for x, y in zip(a, b))
def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def mul(a, s): return tuple(x * s for x in a)
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def norm(a): return math.sqrt(dot(a, a))
def unit(a): return mul(a, 1.0 / norm(a))


class Camera:
    """Same convention as src/embed/camera.h: pixels from the top-left, y down, vertical fov."""

    def __init__(self, name, eye, target, up=(0, 1, 0)):
        self.name, self.eye, self.target, self.up = name, eye, target, up
        self.f = unit(sub(target, eye))
        self.r = unit(cross(self.f, up))
        self.u = cross(self.r, self.f)
        self.h = math.tan(math.radians(FOV) / 2)
        self.aspect = WIDTH / HEIGHT

    def project(self, p):
        v = sub(p, self.eye)
        z = dot(v, self.f)
        if z <= 1e-6:
            return None
        x = dot(v, self.r) / (z * self.h * self.aspect)
        y = dot(v, self.u) / (z * self.h)
        return ((x + 1) * 0.5 * WIDTH, (1 - y) * 0.5 * HEIGHT)

    def json(self):
        return {"name": self.name, "eye": list(self.eye), "target": list(self.target), "up": list(self.up),
                "projection": "perspective", "fov_y_deg": FOV, "width": WIDTH, "height": HEIGHT}


def orbit_cameras(target, distance, elevations_azimuths):
    cams = []
    for i, (el, az) in enumerate(elevations_azimuths):
        e, a = math.radians(el), math.radians(az)
        eye = add(target, (distance * math.cos(e) * math.sin(a), distance * math.sin(e), distance * math.cos(e) * math.cos(a)))
        cams.append(Camera(f"view{i}", eye, target))
    return cams


# --- meshes ---------------------------------------------------------------------------
def blob(subdiv, center, radii, rng, noise=0.06):
    """A rough ellipsoid: an icosphere scaled per axis with low-frequency bumps."""
    v, f = icosphere(subdiv)
    phase = [rng.uniform(0, 6.28) for _ in range(3)]
    out = []
    for p in v:
        bump = 1 + noise * (math.sin(3 * p[0] + phase[0]) * math.sin(3 * p[1] + phase[1]) + math.sin(4 * p[2] + phase[2]))
        out.append(tuple(center[k] + radii[k] * p[k] * bump for k in range(3)))
    return out, f


def tapered_cylinder(base, height, r0, r1, segments=24, rings=8):
    v, f = [], []
    for i in range(rings + 1):
        t = i / rings
        r = r0 + (r1 - r0) * t
        for j in range(segments):
            a = 2 * math.pi * j / segments
            v.append((base[0] + r * math.cos(a), base[1] + height * t, base[2] + r * math.sin(a)))
    for i in range(rings):
        for j in range(segments):
            a, b = i * segments + j, i * segments + (j + 1) % segments
            c, d = a + segments, b + segments
            f += [(a, c, b), (b, c, d)]
    bottom, top = len(v), len(v) + 1
    v += [base, (base[0], base[1] + height, base[2])]
    for j in range(segments):
        f.append((bottom, j, (j + 1) % segments))
        f.append((top, rings * segments + (j + 1) % segments, rings * segments + j))
    return v, f


def surface_samples(v, f, count, rng):
    """Area-weighted random points on the mesh with their (face) normals."""
    areas, cum = [], 0.0
    for a, b, c in f:
        n = cross(sub(v[b], v[a]), sub(v[c], v[a]))
        cum += norm(n) / 2
        areas.append(cum)
    out = []
    for _ in range(count):
        x = rng.uniform(0, cum)
        lo, hi = 0, len(areas) - 1
        while lo < hi:
            mid = (lo + hi) // 2
            if areas[mid] < x:
                lo = mid + 1
            else:
                hi = mid
        a, b, c = f[lo]
        s, t = rng.random(), rng.random()
        if s + t > 1:
            s, t = 1 - s, 1 - t
        p = add(v[a], add(mul(sub(v[b], v[a]), s), mul(sub(v[c], v[a]), t)))
        out.append((p, unit(cross(sub(v[b], v[a]), sub(v[c], v[a])))))
    return out


def best_camera(cams, p, n):
    """The camera that sees p most frontally, or None if none sees its front."""
    best, score = None, 0.35
    for cam in cams:
        s = dot(n, unit(sub(cam.eye, p)))
        if s > score:
            best, score = cam, s
    return best


def seen_samples(v, f, count, rng, cams, keep=lambda p: True):
    """The samples of surface_samples that `keep` accepts and some camera sees, each with the
    camera that sees it most frontally, in their order."""
    for p, n in surface_samples(v, f, count, rng):
        if keep(p):
            cam = best_camera(cams, p, n)
            if cam:
                yield p, n, cam


def screen_polyline(cam, points3d):
    pts = [cam.project(p) for p in points3d]
    if any(q is None or not (2 <= q[0] <= WIDTH - 2 and 2 <= q[1] <= HEIGHT - 2) for q in pts):
        return None
    return pts


def stroke_points(pts2d, pressure=(0.6, 1.0)):
    n = len(pts2d)
    out = []
    for i, (x, y) in enumerate(pts2d):
        t = i / max(n - 1, 1)
        out.append([round(x, 2), round(y, 2), round(pressure[0] + (pressure[1] - pressure[0]) * math.sin(math.pi * t), 3)])
    return out


def tangent_frame(n):
    helper = (0, 1, 0) if abs(n[1]) < 0.9 else (1, 0, 0)
    t = unit(cross(helper, n))
    return t, cross(n, t)


def colour(base, rng, spread=0.08, alpha=1.0):
    return [round(min(1, max(0, c + rng.uniform(-spread, spread))), 3) for c in base] + [alpha]


def add_stroke(actions, cam, proxy, tool, pts3, col, width, shape, pressure=(0.6, 1.0)):
    """Appends a stroke painted from `cam` along the screen projection of pts3 (none when it
    leaves the image); `tool` holds the tool and its level or levels."""
    pts2 = screen_polyline(cam, pts3)
    if pts2:
        actions.append(dict({"type": "stroke", "camera": cam.name, "proxy": proxy}, **tool,
                            brush={"color": col, "width_px": width, "shape": shape}, points=stroke_points(pts2, pressure)))


def write_painting(name, proxies, cams, actions, description):
    folder = os.path.join(ROOT, name)
    os.makedirs(folder, exist_ok=True)
    entries = []
    for pname, (v, f) in proxies:
        write_obj(os.path.join(folder, pname + ".obj"), v, f, f"{name} proxy '{pname}'")
        entries.append({"name": pname, "file": pname + ".obj"})
    # The description goes to a README beside the script: input scripts take no unknown keys.
    # Its counts section (scripts/make_gallery.sh replays the demo for it) is kept.
    readme = os.path.join(folder, "README.md")
    counts = ""
    if os.path.exists(readme):
        text = open(readme).read()
        if "\n## Counts\n" in text:
            counts = "\n## Counts\n" + text.split("\n## Counts\n", 1)[1]
    with open(readme, "w") as out:
        out.write(f"# {name}\n\n{description}\n\nWritten by scripts/make_demo_paintings.py.\n{counts}")
    doc = {"format": "overcoat-input", "version": 1,
           "proxies": entries, "cameras": [c.json() for c in cams], "actions": actions}
    with open(os.path.join(folder, "input.json"), "w") as out:
        json.dump(doc, out, separators=(",", ":"))
    strokes = sum(1 for a in actions if a["type"] == "stroke")
    sculpts = sum(1 for a in actions if a["type"] == "sculpt")
    print(f"{name}: {len(proxies)} proxies, {len(cams)} cameras, {strokes} strokes, {sculpts} sculpts")


# --- the paintings --------------------------------------------------------------------
def tree(rng):
    """Autumn tree (paper Fig. 6): leaves on offset levels around rough canopies, jittered."""
    canopies = [("canopy_a", blob(3, (0.0, 2.3, 0.0), (1.0, 0.8, 0.9), rng)),
                ("canopy_b", blob(3, (-1.1, 1.7, 0.3), (0.7, 0.6, 0.6), rng)),
                ("canopy_c", blob(3, (1.0, 1.8, -0.2), (0.65, 0.55, 0.6), rng))]
    trunk = ("trunk", tapered_cylinder((0, -0.5, 0), 2.2, 0.22, 0.12))
    cams = orbit_cameras((0, 1.5, 0), 7.0, [(10, 0), (15, 90), (10, 180), (20, 270), (45, 45)])
    actions = []
    palette = [(0.85, 0.35, 0.1), (0.95, 0.6, 0.15), (0.7, 0.2, 0.08), (0.9, 0.75, 0.25), (0.55, 0.3, 0.1)]
    seed = 1
    centres = {"canopy_a": (0.0, 2.3, 0.0), "canopy_b": (-1.1, 1.7, 0.3), "canopy_c": (1.0, 1.8, -0.2)}
    # An underpainting on each canopy, darker, so the sky shows only at the canopies' rims.
    for pname, (v, f) in canopies:
        for p, n, cam in seen_samples(v, f, 500, rng, cams):
            t, b = tangent_frame(n)
            pts3 = [add(p, mul(t, 0.2 * (k / 4 - 0.5))) for k in range(5)]
            pts2 = screen_polyline(cam, pts3)
            if pts2:
                actions.append({"type": "stroke", "camera": cam.name, "proxy": pname, "tool": "level_set", "level": 0.0,
                                "brush": {"color": colour(mul(rng.choice(palette), 0.55), rng, 0.05), "width_px": 16,
                                          "shape": "round"},
                                "points": stroke_points(pts2)})
    for pname, (v, f) in canopies:
        c0 = centres[pname]
        for p, n, cam in seen_samples(v, f, 1100, rng, cams):
            level = rng.uniform(0.0, 0.12)
            # Leaves follow the canopy's form: around its vertical axis and drooping, a
            # little loose, in the surface's tangent plane.
            q = sub(p, c0)
            flow = add(unit((q[2], 0.0, -q[0])) if abs(q[0]) + abs(q[2]) > 1e-6 else (1, 0, 0),
                       (rng.uniform(-0.3, 0.3), -0.6 + rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)))
            d = unit(sub(flow, mul(n, dot(flow, n))))
            length = rng.uniform(0.12, 0.22)
            base = add(p, mul(n, level))
            pts3 = [add(add(base, mul(d, length * (k / 5 - 0.5))), mul(n, 0.02 * math.sin(math.pi * k / 5))) for k in range(6)]
            pts2 = screen_polyline(cam, pts3)
            if not pts2:
                continue
            seed += 1
            shade = 0.75 + 0.25 * max(0.0, n[1])
            c = rng.choice(palette)
            actions.append({"type": "stroke", "camera": cam.name, "proxy": pname, "tool": "level_set", "level": round(level, 4),
                            "jitter": {"amount": 0.03, "per": "stroke", "seed": seed},
                            "brush": {"color": colour(mul(c, shade), rng), "width_px": rng.choice([6, 8, 10]), "shape": "round"},
                            "points": stroke_points(pts2)})
    v, f = trunk[1]
    for p, n, cam in seen_samples(v, f, 500, rng, cams):
        pts3 = [add(p, (0, 0.08 * (k - 2), 0)) for k in range(5)]
        pts2 = screen_polyline(cam, pts3)
        if not pts2:
            continue
        actions.append({"type": "stroke", "camera": cam.name, "proxy": "trunk", "tool": "level_set", "level": 0.0,
                        "brush": {"color": colour((0.35, 0.22, 0.12), rng), "width_px": 7, "shape": "flat"},
                        "points": stroke_points(pts2)})
    write_painting("tree", canopies + [trunk], cams, actions,
                   "Autumn tree: leaves on offset levels around three canopy proxies, with jitter; bark on the trunk.")


def creature(rng):
    """Bumble bee (paper Fig. 7): abdomen, thorax and head proxies under a base coat in the
    bee's bands, short fur combed back from the head, compound eyes, antennae and legs
    growing from the surface, and translucent wings of feathers from the thorax."""
    body = ("body", blob(3, (0, -0.05, -0.45), (0.72, 0.64, 1.0), rng, noise=0.03))
    thorax = ("thorax", blob(3, (0, 0.12, 0.72), (0.58, 0.55, 0.52), rng, noise=0.03))
    head = ("head", blob(3, (0, 0.02, 1.42), (0.44, 0.42, 0.36), rng, noise=0.03))
    centres = {"body": (0, -0.05, -0.45), "thorax": (0, 0.12, 0.72), "head": (0, 0.02, 1.42)}
    cams = orbit_cameras((0, 0, 0.3), 5.5, [(15, 30), (20, 120), (10, 210), (25, 300), (60, 0),
                                            (-25, 90), (-25, 270), (5, 0)])
    black, yellow, white = (0.07, 0.06, 0.05), (0.96, 0.74, 0.12), (0.95, 0.92, 0.84)
    actions = []

    def band(pname, p):
        """The bee's colour at p: a black head, a yellow thorax with a black saddle between
        the wings, and a yellow, black, yellow, black, white abdomen; ragged edges."""
        if pname == "head":
            return black
        if pname == "thorax":
            return black if 0.5 < p[2] + rng.uniform(-0.04, 0.04) < 0.86 and p[1] > -0.1 else yellow
        u = (0.55 - p[2]) / 2.0 + rng.uniform(-0.025, 0.025)  # 0 at the waist, 1 at the tail
        return yellow if u < 0.22 else black if u < 0.45 else yellow if u < 0.6 else black if u < 0.8 else white

    def around(p, n, pname, tilt):
        """The direction around the bee's long axis at p, in the tangent plane."""
        c = centres[pname]
        a = (p[1] - c[1], -(p[0] - c[0]), tilt)
        a = sub(a, mul(n, dot(a, n)))
        return unit(a) if norm(a) > 1e-6 else tangent_frame(n)[0]

    def backwards(p, n):
        """Towards the tail, in the tangent plane at p."""
        b = sub((0, -0.15, -1), mul(n, dot((0, -0.15, -1), n)))
        return unit(b) if norm(b) > 1e-6 else tangent_frame(n)[0]

    def level_of(pname, p):
        """p's distance to a proxy (to its nearest vertex: the meshes are fine enough), the
        level a stroke's far end lies on."""
        return round(min(norm(sub(p, q)) for q in dict(proxies)[pname][0]), 3)

    proxies = [body, thorax, head]
    # The base coat first, on the surface, so no bare proxy shows between the hairs.
    for (pname, (v, f)), count in zip(proxies, (2400, 900, 800)):
        for p, n, cam in seen_samples(v, f, count, rng, cams):
            d = around(p, n, pname, rng.uniform(-0.3, 0.3))
            length = rng.uniform(0.12, 0.2)
            pts3 = [add(p, mul(d, length * (k / 4 - 0.5))) for k in range(5)]
            add_stroke(actions, cam, pname, {"tool": "level_set", "level": 0.0}, pts3, colour(mul(band(pname, p), 0.8), rng, 0.04),
                   rng.choice([12, 14]), "round")
    # Fur, short and combed back, each hair in the colour of its band.
    for (pname, (v, f)), count in zip(proxies, (1400, 650, 330)):
        for p, n, cam in seen_samples(v, f, count, rng, cams):
            length = rng.uniform(0.07, 0.13) * (0.7 if pname == "head" else 1.0)
            d = unit(add(add(mul(n, 0.6), mul(backwards(p, n), 0.8)), (rng.uniform(-0.2, 0.2), 0, 0)))
            pts3 = [add(p, mul(d, length * k / 4)) for k in range(5)]
            add_stroke(actions, cam, pname, {"tool": "hair", "levels": [0.0, round(0.55 * length, 3)]}, pts3,
                   colour(band(pname, p), rng, 0.06), rng.choice([2, 3]), "bristle", (1.0, 0.4))
    # Compound eyes: dark, glossy ovals on the sides of the head, a highlight in each.
    hv, hf = head[1]
    for side in (-1, 1):
        axis = unit((side * 0.78, 0.25, 0.58))
        for p, n, cam in seen_samples(hv, hf, 1200, rng, cams, lambda p: dot(unit(sub(p, centres["head"])), axis) > 0.9):
            d = around(p, n, "head", 0.0)
            pts3 = [add(p, mul(d, 0.05 * (k / 3 - 0.5))) for k in range(4)]
            shine = max(0.0, dot(n, unit((0.2, 1.0, 0.4))))
            add_stroke(actions, cam, "head", {"tool": "level_set", "level": 0.012}, pts3,
                   colour(add((0.3, 0.2, 0.14), mul((0.6, 0.62, 0.68), shine ** 8)), rng, 0.02), 8, "round")
    # Antennae: a stalk up and forward from the brow, then the whip bending out and forward,
    # each part crossing levels of the head's field.
    for side in (-1, 1):
        root = add(centres["head"], mul(unit((side * 0.3, 0.75, 0.6)), 0.4))
        knee = add(root, (side * 0.1, 0.32, 0.12))
        tip = add(knee, (side * 0.22, 0.05, 0.42))
        for pts in ([root, knee], [knee, tip]):
            levels = [level_of("head", pts[0]) if pts[0] is knee else 0.0, level_of("head", pts[1])]
            pts3 = [add(pts[0], mul(sub(pts[1], pts[0]), k / 5)) for k in range(6)]
            cam = best_camera(cams, pts[1], unit(sub(pts[1], centres["head"])))
            if cam:
                add_stroke(actions, cam, "head", {"tool": "hair", "levels": levels}, pts3, colour(black, rng, 0.02), 5, "round", (0.9, 0.8))
    # Legs: three pairs from the thorax's underside, bent down and back.
    tv, tf = thorax[1]
    for side in (-1, 1):
        for k, z in enumerate((0.95, 0.72, 0.5)):
            root = add(centres["thorax"], (side * 0.38, -0.36, z - 0.72))
            foot = add(root, (side * (0.25 + 0.1 * k), -0.55, -0.15 * k))
            pts3 = [add(root, mul(sub(foot, root), j / 5)) for j in range(6)]
            cam = best_camera(cams, root, unit(sub(root, centres["thorax"])))
            if cam:
                add_stroke(actions, cam, "thorax", {"tool": "hair", "levels": [0.0, level_of("thorax", foot)]}, pts3, colour(black, rng, 0.03), 5, "bristle", (1.0, 0.7))
    # Wings: a fan of translucent feathers from each shoulder, out, back and up, their lengths
    # tracing the wing's outline; a darker vein along each leading edge.
    for side in (-1, 1):
        base = add(centres["thorax"], (side * 0.22, 0.5, 0.05))
        for k in range(70):
            t = k / 69
            ang = math.radians(15 + 50 * t)  # from the leading edge back
            d = unit((side * math.cos(ang), 0.25, -math.sin(ang)))
            length = 1.3 * (1 - 0.6 * t * t) + rng.uniform(-0.03, 0.03)  # longest at the leading edge
            p0 = add(base, (0, rng.uniform(-0.02, 0.02), -0.12 * t))
            end = add(p0, mul(d, length))
            pts3 = [add(add(p0, mul(d, length * j / 6)), (0, 0.06 * math.sin(math.pi * j / 6), 0)) for j in range(7)]
            # Seen from where the tip faces out of the thorax, the tip's ray meets its level there.
            cam = best_camera(cams, end, unit(sub(end, centres["thorax"])))
            if cam:
                vein = k < 3
                add_stroke(actions, cam, "thorax", {"tool": "feather", "levels": [0.0, level_of("thorax", end)]}, pts3,
                       colour((0.25, 0.2, 0.15) if vein else (0.72, 0.82, 0.94), rng, 0.03, 0.8 if vein else 0.45),
                       3 if vein else 9, "round", (0.9, 0.6))
    write_painting("creature", proxies, cams, actions,
                   "Bumble bee: a base coat in its bands on three proxies (abdomen, thorax, head), short fur "
                   "combed back (hair tool), compound eyes, antennae and legs growing from the surface (hair "
                   "tool), and translucent wings of feathers (feather tool).")


def head(rng):
    """Sculpted head (paper Fig. 8): a face made mostly by sculpting (about 570 sculpt strokes:
    brows, eye sockets, nose, cheekbones, lips, chin, ears, a mass of hair, wrinkles and skin),
    then painted: skin strokes that wrap around the head, colour varied over the face, lips,
    brows and eyes, hair growing from the scalp and a short beard."""
    radii = (0.8, 1.0, 0.85)
    skull = ("head", blob(4, (0, 0, 0), radii, rng, noise=0.02))
    cams = orbit_cameras((0, 0, 0), 4.2, [(5, 0), (10, 40), (10, -40), (5, 90), (5, -90), (35, 0), (20, 180),
                                          (50, 135), (50, -135)])
    by_name = {c.name: c for c in cams}
    front, right, left = by_name["view0"], by_name["view3"], by_name["view4"]
    actions = []

    def on_head(d):
        """Where the ray from the centre along d meets the (noise-free) ellipsoid."""
        k = 1.0 / math.sqrt(sum((d[i] / radii[i]) ** 2 for i in range(3)))
        return mul(d, k)

    def face(x, y):
        """Front surface point at x, y (the ellipsoid seen from +z)."""
        z2 = 1 - (x / radii[0]) ** 2 - (y / radii[1]) ** 2
        return (x, y, radii[2] * math.sqrt(max(z2, 0.0)))

    def sculpt(cam, points3, height, radius):
        # Keep each bump well posed: the surface rises by the height up to about 0.39 R.
        radius = max(radius, abs(height) / 0.35)
        pts2 = screen_polyline(cam, points3)
        if pts2:
            actions.append({"type": "sculpt", "camera": cam.name, "proxy": "head", "level": 0.0,
                            "height": round(height, 4), "radius": round(radius, 4), "points": stroke_points(pts2, (1.0, 1.0))})

    def arc(cx, cy, rx, ry, a0, a1, n):
        return [face(cx + rx * math.cos(a0 + (a1 - a0) * k / (n - 1)), cy + ry * math.sin(a0 + (a1 - a0) * k / (n - 1)))
                for k in range(n)]

    # Each stroke is embedded on the surface the strokes before it made and adds its height
    # there, so overlapping strokes build up as a sculpt brush does: the heights below are each
    # feature's height divided by about how many strokes overlap in it.
    # Brow ridges: short overlapping strokes along each brow.
    for side in (-1, 1):
        for k in range(12):
            x = side * (0.08 + 0.03 * k)
            sculpt(front, [face(x, 0.3 + 0.02 * math.sin(k / 3)), face(x + side * 0.05, 0.3 + 0.02 * math.sin((k + 1) / 3))],
                   0.016, 0.09)
    # Eye sockets, inward, and the eyeballs' rounding inside them.
    for side in (-1, 1):
        for k in range(10):
            a = 2 * math.pi * k / 10
            sculpt(front, [face(side * 0.25 + 0.06 * math.cos(a), 0.14 + 0.035 * math.sin(a))], -0.008, 0.07)
        sculpt(front, [face(side * 0.25, 0.14)], 0.01, 0.04)
    # Nose: a bridge that rises towards the tip, the tip, and the wings of the nostrils.
    for k in range(15):
        y = 0.22 - 0.02 * k
        sculpt(front, [face(0.0, y), face(0.0, y - 0.04)], 0.004 + 0.0008 * k, 0.1)
    for k in range(10):
        a = 2 * math.pi * k / 10
        sculpt(front, [face(0.02 * math.cos(a), -0.1 + 0.02 * math.sin(a))], 0.006, 0.1)
    for side in (-1, 1):
        for k in range(8):
            a = math.pi * k / 7
            sculpt(front, [face(side * (0.07 + 0.02 * math.cos(a)), -0.12 + 0.02 * math.sin(a))], 0.004, 0.05)
    # Cheekbones.
    for side in (-1, 1):
        for k in range(15):
            sculpt(front, [face(side * (0.22 + 0.015 * k), 0.0 - 0.004 * k), face(side * (0.26 + 0.015 * k), -0.02 - 0.004 * k)],
                   0.007, 0.12)
    # Lips: the upper and the lower one, and the line between them, inward.
    for k in range(20):
        x = -0.15 + 0.3 * k / 19
        sculpt(front, [face(x, -0.27 + 0.02 * math.cos(math.pi * x / 0.3))], 0.004, 0.055)
        sculpt(front, [face(x, -0.35 - 0.015 * math.cos(math.pi * x / 0.3))], 0.005, 0.06)
    for k in range(10):
        x = -0.14 + 0.28 * k / 9
        sculpt(front, [face(x, -0.31), face(x + 0.03, -0.31)], -0.004, 0.03)
    # Chin.
    for k in range(20):
        a = 2 * math.pi * k / 20
        sculpt(front, [face(0.08 * math.cos(a), -0.58 + 0.05 * math.sin(a))], 0.004, 0.12)
    # Ears, from the side cameras: a rim of bumps and a hollow inside.
    for side, cam in ((1, right), (-1, left)):
        centre = on_head((side, 0.05, -0.05))
        for k in range(30):
            a = 2 * math.pi * k / 30
            d = (0.0, 0.16 * math.sin(a), 0.1 * math.cos(a))
            sculpt(cam, [on_head(add((side * 0.8, 0.05, -0.05), d))], 0.03, 0.09)
        for k in range(10):
            a = 2 * math.pi * k / 10
            sculpt(cam, [on_head(add((side * 0.8, 0.05, -0.05), (0.0, 0.06 * math.sin(a), 0.04 * math.cos(a))))], -0.006, 0.05)
        sculpt(cam, [centre], -0.01, 0.06)
    # A mass of hair over the scalp, from the cameras that see it, in lines running back.
    for k in range(150):
        az = rng.uniform(0, 2 * math.pi)
        el = rng.uniform(0.55, 1.45)
        d = (math.cos(el) * math.sin(az), math.sin(el), math.cos(el) * math.cos(az))
        if d[2] > 0.45 and d[1] < 0.75:
            continue  # the forehead stays bare
        p0 = on_head(d)
        p1 = on_head(add(d, (0, -0.05, -0.12)))
        n = unit(d)
        cam = best_camera(cams, p0, n)
        if cam:
            sculpt(cam, [p0, p1], 0.02, 0.16)
    # Forehead lines, crow's feet, the folds from the nose to the mouth, inward.
    for row in range(3):
        for k in range(10):
            x = -0.3 + 0.6 * k / 9
            sculpt(front, [face(x, 0.45 + 0.08 * row + 0.01 * math.cos(3 * x)), face(x + 0.06, 0.45 + 0.08 * row)], -0.006, 0.03)
    for side in (-1, 1):
        for line in range(3):
            for k in range(5):
                sculpt(front, [face(side * (0.4 + 0.015 * k), 0.16 + 0.04 * (line - 1) - 0.01 * k)], -0.006, 0.025)
        for k in range(8):
            sculpt(front, [face(side * (0.09 + 0.015 * k), -0.14 - 0.02 * k)], -0.008, 0.035)
    # Skin: small bumps over the cheeks and jaw.
    for k in range(60):
        x, y = rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.05)
        if abs(x) < 0.18:
            continue
        sculpt(front, [face(x, y)], 0.003, 0.035)
    sculpts = len(actions)

    def skin_colour(p, n):
        base = (0.92, 0.72, 0.6)
        cheek = math.exp(-((abs(p[0]) - 0.33) ** 2 + (p[1] + 0.05) ** 2) / 0.01) if p[2] > 0 else 0.0
        tip = math.exp(-(p[0] ** 2 + (p[1] + 0.1) ** 2) / 0.004) if p[2] > 0 else 0.0
        warm = min(1.0, 0.5 * cheek + 0.6 * tip)
        c = add(mul(base, 1 - warm), mul((0.9, 0.5, 0.45), warm))
        return colour(mul(c, 0.78 + 0.22 * max(0.0, n[1] + 0.3)), rng, 0.04)

    def paint(cam, pts3, tool, col, width, shape, pressure=(0.6, 1.0)):
        add_stroke(actions, cam, "head", tool, pts3, col, width, shape, pressure)

    def on_scalp(p):
        """Where hair grows: the crown, and the back of the head above the nape, not the ears."""
        return (p[1] > 0.55 or (p[2] < 0.2 and p[1] > 0.1)) and not (abs(p[0]) > 0.7 and p[1] < 0.3)

    def on_jaw(p):
        """Where the beard grows."""
        return p[1] < -0.42 and p[2] > 0.15 and abs(p[0]) > 0.1 or p[1] < -0.62 and p[2] > 0.1

    # Skin, in strokes that wrap around the head (along the circles about its vertical axis),
    # tilted a little at random, over all of it but the scalp.
    v, f = skull[1]
    # The scalp first, in the hair's colour, so no bare proxy shows between the hairs.
    for p, n, cam in seen_samples(v, f, 2600, rng, cams, on_scalp):
        t, b = tangent_frame(n)
        pts3 = [add(p, mul(t, 0.12 * (k / 4 - 0.5))) for k in range(5)]
        paint(cam, pts3, {"tool": "level_set", "level": 0.0}, colour((0.26, 0.16, 0.09), rng, 0.03), 12, "round")
    for p, n, cam in seen_samples(v, f, 7000, rng, cams, lambda p: not on_scalp(p)):
        around = unit((p[2], rng.uniform(-0.25, 0.25), -p[0])) if abs(p[0]) + abs(p[2]) > 1e-3 else (1, 0, 0)
        d = unit(sub(around, mul(n, dot(around, n))))
        length = rng.uniform(0.08, 0.14)
        pts3 = [add(p, mul(d, length * (k / 4 - 0.5))) for k in range(5)]
        paint(cam, pts3, {"tool": "level_set", "level": 0.0}, skin_colour(p, n), rng.choice([9, 10, 12]), "round")
    # The face again, from the front: the sculpted brows, sockets and nose hide parts of it
    # from the higher cameras, whose strokes then land on the ridges and leave bare skin.
    low = [c for c in cams if c.eye[1] < 1.0]
    for p, n, cam in seen_samples(v, f, 2500, rng, low, lambda p: p[2] > 0.3 and -0.6 < p[1] < 0.6 and not on_scalp(p)):
        around = unit((p[2], rng.uniform(-0.25, 0.25), -p[0]))
        d = unit(sub(around, mul(n, dot(around, n))))
        length = rng.uniform(0.06, 0.1)
        pts3 = [add(p, mul(d, length * (k / 4 - 0.5))) for k in range(5)]
        paint(cam, pts3, {"tool": "level_set", "level": 0.0}, skin_colour(p, n), rng.choice([8, 10]), "round")
    # The brows' ridges stand out over the sockets, and the lips over the line between them:
    # their skin in short rows from the front.
    for y0, rows, x0, columns in ((0.17, 9, -0.5, 26), (-0.42, 6, -0.26, 14)):
        for row, k in ((r, c) for r in range(rows) for c in range(columns)):
            x, y = x0 + k * 0.04 + rng.uniform(-0.01, 0.01), y0 + 0.035 * row + rng.uniform(-0.01, 0.01)
            pts3 = [face(x + 0.012 * (j - 2), y + 0.003 * (j - 2)) for j in range(5)]
            paint(front, pts3, {"tool": "level_set", "level": 0.0}, skin_colour(face(x, y), unit(face(x, y))), 9, "round")
    # Lips, along their arcs.
    for k in range(60):
        y0, ry = (-0.27, 0.02) if k % 2 else (-0.355, -0.015)
        x = rng.uniform(-0.15, 0.1)
        pts3 = [face(x + 0.012 * j, y0 + ry * math.cos(math.pi * (x + 0.012 * j) / 0.3)) for j in range(5)]
        paint(front, pts3, {"tool": "level_set", "level": 0.004}, colour((0.72, 0.3, 0.3), rng, 0.05), 6, "round")
    # Brows, along the ridges, a little above the skin.
    for side in (-1, 1):
        for k in range(40):
            x = side * rng.uniform(0.08, 0.42)
            pts3 = [face(x + side * 0.015 * j, 0.31 + 0.01 * j + 0.02 * math.sin(abs(x) * 4)) for j in range(4)]
            paint(front, pts3, {"tool": "level_set", "level": 0.01}, colour((0.25, 0.16, 0.1), rng, 0.04), 4, "bristle")
    # Eyes: the white, then the iris and a highlight, painted into the sockets from the front.
    for side in (-1, 1):
        for k in range(14):
            y = 0.14 + 0.028 * (k / 13 - 0.5)
            paint(front, [face(side * 0.25 - 0.055, y), face(side * 0.25, y + 0.004), face(side * 0.25 + 0.055, y)],
                  {"tool": "level_set", "level": 0.0}, colour((0.95, 0.94, 0.9), rng, 0.02), 5, "round")
        for k in range(8):
            a = 2 * math.pi * k / 8
            paint(front, [face(side * 0.25 + 0.012 * math.cos(a), 0.14 + 0.012 * math.sin(a))],
                  {"tool": "level_set", "level": 0.003}, colour((0.25, 0.35, 0.45), rng, 0.03), 7, "round")
        paint(front, [face(side * 0.25, 0.14)], {"tool": "level_set", "level": 0.005}, [0.05, 0.05, 0.06, 1.0], 5, "round")
    # Hair growing from the scalp, combed back and down.
    for p, n, cam in seen_samples(v, f, 4000, rng, cams, on_scalp):
        length = rng.uniform(0.1, 0.2)
        d = unit(add(mul(n, 0.6), (0.3 * p[0], -0.5, -1.2)))
        pts3 = [add(p, mul(d, length * k / 4)) for k in range(5)]
        paint(cam, pts3, {"tool": "hair", "levels": [0.0, round(0.35 * length, 3)]},
              colour((0.3, 0.18, 0.1), rng, 0.05), rng.choice([4, 5]), "bristle", (1.0, 0.4))
    # A short beard on the jaw.
    for p, n, cam in seen_samples(v, f, 3000, rng, cams, on_jaw):
        length = rng.uniform(0.06, 0.12)
        d = unit(add(n, (0, -1.0, 0.1)))
        pts3 = [add(p, mul(d, length * k / 4)) for k in range(5)]
        paint(cam, pts3, {"tool": "hair", "levels": [0.0, round(0.5 * length, 3)]},
              colour((0.42, 0.28, 0.18), rng, 0.05), 3, "bristle", (1.0, 0.5))
    write_painting("head", [skull], cams, actions,
                   f"Sculpted head: a face made by {sculpts} sculpt strokes (brows, eye sockets, nose, cheekbones, lips, "
                   "chin, ears, a mass of hair, wrinkles and skin), then painted: skin wrapping around the head with "
                   "warmer cheeks and nose, lips, brows, eyes, hair combed back and a short beard.")


def main():
    tree(random.Random(6))
    creature(random.Random(7))
    head(random.Random(8))


if __name__ == "__main__":
    main()
