#!/usr/bin/env python3
"""Writes the bundled test and demo proxy meshes into data/meshes/.

Every mesh is procedural and closed, outward-oriented (counter-clockwise seen from outside)
unless its name says otherwise. Run from anywhere: python3 scripts/make_meshes.py
"""
import base64
import json
import math
import os
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "meshes")


def icosphere(subdiv, radius=1.0, center=(0.0, 0.0, 0.0)):
    t = (1.0 + 5 ** 0.5) / 2.0
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
         (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdiv):
        cache = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                p = [(v[a][k] + v[b][k]) / 2 for k in range(3)]
                n = math.sqrt(sum(x * x for x in p))
                v.append(tuple(x / n for x in p))
                cache[key] = len(v) - 1
            return cache[key]

        nf = []
        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    v = [tuple(center[k] + radius * p[k] for k in range(3)) for p in v]
    return v, f


def box(lo=(-1, -1, -1), hi=(1, 1, 1)):
    v = [(x, y, z) for z in (lo[2], hi[2]) for y in (lo[1], hi[1]) for x in (lo[0], hi[0])]
    # quads listed counter-clockwise from outside
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    f = []
    for a, b, c, d in quads:
        f += [(a, b, c), (a, c, d)]
    return v, f


def torus(major=1.0, minor=0.35, nu=48, nv=24):
    v, f = [], []
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            w = 2 * math.pi * j / nv
            r = major + minor * math.cos(w)
            v.append((r * math.cos(u), r * math.sin(u), minor * math.sin(w)))
    for i in range(nu):
        for j in range(nv):
            a = i * nv + j
            b = ((i + 1) % nu) * nv + j
            c = ((i + 1) % nu) * nv + (j + 1) % nv
            d = i * nv + (j + 1) % nv
            f += [(a, b, c), (a, c, d)]
    return v, f


def star_prism(points=5, r_out=1.0, r_in=0.4, half_height=0.3):
    """A concave solid: a five-pointed star extruded along z."""
    ring = []
    for i in range(2 * points):
        r = r_out if i % 2 == 0 else r_in
        a = math.pi * i / points
        ring.append((r * math.cos(a), r * math.sin(a)))
    n = len(ring)
    v = [(x, y, -half_height) for x, y in ring] + [(x, y, half_height) for x, y in ring]
    v += [(0, 0, -half_height), (0, 0, half_height)]
    cb, ct = 2 * n, 2 * n + 1
    f = []
    for i in range(n):
        j = (i + 1) % n
        f += [(i, j, j + n), (i, j + n, i + n)]  # sides
        f += [(cb, j, i)]                          # bottom faces -z
        f += [(ct, i + n, j + n)]                  # top faces +z
    return v, f


def write_obj(path, v, f, comment):
    with open(path, "w") as out:
        out.write(f"# {comment}\n")
        for p in v:
            out.write("v %.9g %.9g %.9g\n" % p)
        for t in f:
            out.write("f %d %d %d\n" % tuple(i + 1 for i in t))


def write_off(path, v, f):
    with open(path, "w") as out:
        out.write(f"OFF\n{len(v)} {len(f)} 0\n")
        for p in v:
            out.write("%.9g %.9g %.9g\n" % p)
        for t in f:
            out.write("3 %d %d %d\n" % t)


def write_ply_binary(path, v, f):
    with open(path, "wb") as out:
        out.write(b"ply\nformat binary_little_endian 1.0\n")
        out.write(f"element vertex {len(v)}\nproperty float x\nproperty float y\nproperty float z\n".encode())
        out.write(f"element face {len(f)}\nproperty list uchar int vertex_indices\nend_header\n".encode())
        for p in v:
            out.write(struct.pack("<3f", *p))
        for t in f:
            out.write(struct.pack("<B3i", 3, *t))


def write_stl_binary(path, v, f):
    with open(path, "wb") as out:
        out.write(b"OverCoat-VDB test mesh".ljust(80, b" "))
        out.write(struct.pack("<I", len(f)))
        for a, b, c in f:
            out.write(struct.pack("<3f", 0, 0, 0))
            for i in (a, b, c):
                out.write(struct.pack("<3f", *v[i]))
            out.write(struct.pack("<H", 0))


def write_gltf(path, v, f):
    pos = b"".join(struct.pack("<3f", *p) for p in v)
    idx = b"".join(struct.pack("<3I", *t) for t in f)
    lo = [min(p[k] for p in v) for k in range(3)]
    hi = [max(p[k] for p in v) for k in range(3)]
    buf = pos + idx
    doc = {
        "asset": {"version": "2.0", "generator": "OverCoat-VDB make_meshes.py"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
        "buffers": [{"byteLength": len(buf),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
                        {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx), "target": 34963}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(v), "type": "VEC3", "min": lo, "max": hi},
                      {"bufferView": 1, "componentType": 5125, "count": 3 * len(f), "type": "SCALAR"}],
    }
    with open(path, "w") as out:
        json.dump(doc, out)


def main():
    os.makedirs(OUT, exist_ok=True)
    sphere = icosphere(3)
    write_obj(os.path.join(OUT, "sphere.obj"), *sphere, "icosphere, radius 1, 1280 triangles")
    write_obj(os.path.join(OUT, "box.obj"), *box(), "cube [-1,1]^3, 12 triangles")
    write_obj(os.path.join(OUT, "torus.obj"), *torus(), "torus R=1 r=0.35, 2304 triangles")
    write_obj(os.path.join(OUT, "star.obj"), *star_prism(), "concave five-pointed star prism")
    v, f = sphere
    write_off(os.path.join(OUT, "sphere.off"), v, f)
    write_ply_binary(os.path.join(OUT, "sphere.ply"), v, f)
    write_stl_binary(os.path.join(OUT, "sphere.stl"), v, f)
    write_gltf(os.path.join(OUT, "sphere.gltf"), v, f)
    # Inward-oriented copy (every triangle reversed): the loader must flip it.
    write_obj(os.path.join(OUT, "sphere_inward.obj"), v, [(a, c, b) for a, b, c in f], "inward icosphere")
    # Open mesh: the sphere with its first 10 triangles removed.
    write_obj(os.path.join(OUT, "sphere_open.obj"), v, f[10:], "icosphere with a hole")
    # Two separate spheres in one file: two components.
    v2, f2 = icosphere(2, 0.5, (-1.5, 0, 0))
    v3, f3 = icosphere(2, 0.5, (1.5, 0, 0))
    write_obj(os.path.join(OUT, "two_spheres.obj"), v2 + v3, f2 + [(a + len(v2), b + len(v2), c + len(v2)) for a, b, c in f3],
              "two disjoint spheres")


if __name__ == "__main__":
    main()
