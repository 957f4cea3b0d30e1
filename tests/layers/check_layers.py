#!/usr/bin/env python3
"""The layer check (CTest `layers.includes`): every `#include "MODULE/..."` in src/ must go
down the module graph written in docs/design.md's "Modules" block, and OpenVDB, Embree and
assimp headers stay in the files design.md names.

  check_layers.py REPO_ROOT

Runs a self-test first: a planted upward include and a stray OpenVDB include must be caught.
Exits 1 naming each file, line and include that crosses the graph.
"""
import re
import sys
import tempfile
from pathlib import Path

# Third-party headers and the files that may include them (design.md's "Modules" section).
CONFINED = [
    (re.compile(r"#\s*include\s*[<\"]openvdb/"), "OpenVDB", lambda p: p.parts[0] == "cache" and p.suffix == ".cpp"),
    (re.compile(r"#\s*include\s*[<\"]embree3/"), "Embree", lambda p: p.as_posix() == "field/mesh_distance.cpp"),
    (re.compile(r"#\s*include\s*[<\"]assimp/"), "assimp", lambda p: p.as_posix() == "mesh/assimp_import.cpp"),
]
OUR_INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/')


def parse_graph(design_text):
    """The edges of the first code block under "## Modules": "a, b -> c (why), d -> e"."""
    section = design_text.split("## Modules", 1)[1]
    block = section.split("```", 2)[1]
    edges, modules, to_all = {}, set(), set()
    for line in block.strip().splitlines():
        line = re.sub(r"\([^)]*\)", "", line)  # comments in parentheses
        steps = [[name.strip().split()[0] for name in part.split(",") if name.strip()] for part in line.split("->")]
        for above, below in zip(steps, steps[1:]):
            for a in above:
                if a == "all":
                    to_all.update(below)
                    continue
                edges.setdefault(a, set()).update(below)
        modules.update(m for step in steps for m in step if m != "all")
    modules |= to_all
    for m in modules:
        edges.setdefault(m, set()).update(to_all - {m})
    return edges


def reachable(edges, start):
    seen, todo = set(), [start]
    while todo:
        for nxt in edges.get(todo.pop(), ()):
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    return seen


def violations(src, edges):
    problems = []
    for path in sorted(src.rglob("*")):
        if path.suffix not in (".h", ".cpp") or not path.is_file():
            continue
        rel = path.relative_to(src)
        module = rel.parts[0]
        if module not in edges:
            problems.append(f"src/{rel}: module '{module}' is not in docs/design.md's graph")
            continue
        allowed = reachable(edges, module)
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            m = OUR_INCLUDE.match(line)
            if m and m.group(1) != module and m.group(1) not in allowed:
                problems.append(f"src/{rel}:{number}: {module} includes {m.group(1)} ({line.strip()}), "
                                f"which is not below it in docs/design.md")
            for pattern, library, may in CONFINED:
                if pattern.search(line) and not may(rel):
                    problems.append(f"src/{rel}:{number}: includes {library} ({line.strip()}), "
                                    f"which docs/design.md keeps out of this file")
    return problems


def self_test(edges):
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp)
        (src / "geometry").mkdir()
        (src / "geometry" / "up.h").write_text('#include "field/proxy_field.h"\n')
        (src / "render").mkdir()
        (src / "render" / "vdb.cpp").write_text("#include <openvdb/openvdb.h>\n")
        (src / "field").mkdir()
        (src / "field" / "down.h").write_text('#include "mesh/triangle_mesh.h"\n#include "util/error.h"\n')
        found = violations(src, edges)
    assert any("geometry/up.h:1: geometry includes field" in p for p in found), found
    assert any("render/vdb.cpp:1: includes OpenVDB" in p for p in found), found
    assert not any("field/down.h" in p for p in found), found


def main():
    root = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parents[2])
    edges = parse_graph((root / "docs" / "design.md").read_text())
    self_test(edges)
    problems = violations(root / "src", edges)
    for p in problems:
        print(p, file=sys.stderr)
    modules = sorted(edges)
    print(f"layers: {len(modules)} modules ({', '.join(modules)}); {len(problems)} includes cross the graph")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
