"""Imports a glTF binary with Blender's own importer and checks what an artist gets: the
stroke objects with their colour attribute and an unlit blended material, and each proxy
marked hidden (its custom property). Run by tests/render/check_gltf_export.sh where Blender
is installed (Debian's blender package; scripts/setup.sh does not install it):
  blender -b --factory-startup --python scripts/check_gltf_blender.py -- FILE.glb
Exits 1 on a failed check."""
import sys

import bpy
import numpy

# Debian 12's Blender 3.4 importer still uses numpy.bool, which its numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
failures, strokes, proxies = [], 0, 0
for o in bpy.context.scene.objects:
    if o.type != "MESH":
        continue
    mesh = o.data
    print(f"{path}: Blender {bpy.app.version_string}: {o.name}: {len(mesh.vertices)} vertices, "
          f"{len(mesh.polygons)} faces, materials {[m.name for m in mesh.materials]}")
    if o.get("hidden"):
        proxies += 1
        continue
    strokes += 1
    if "Col" not in mesh.attributes and not getattr(mesh, "vertex_colors", None):
        failures.append(f"{o.name}: no colour attribute")
    for m in mesh.materials:
        kinds = [n.bl_idname for n in m.node_tree.nodes] if m.use_nodes else []
        if m.blend_method != "BLEND" or "ShaderNodeEmission" not in kinds or "ShaderNodeVertexColor" not in kinds:
            failures.append(f"{o.name}: material {m.name} is not blended, unlit and vertex-coloured ({m.blend_method}, {kinds})")
if strokes == 0:
    failures.append("no stroke object")
print(f"{path}: Blender import: {strokes} stroke objects, {proxies} hidden proxies")
for f in failures:
    print(f"{path}: {f}")
sys.exit(1 if failures else 0)
