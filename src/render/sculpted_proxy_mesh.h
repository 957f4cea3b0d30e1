#pragma once
// The sculpted proxy preview (display only, DESIGN.md §6): a copy of the proxy mesh whose
// vertices inside sculpt supports are moved along their normals onto the sculpted zero
// level set, with edges split (midpoint, on the unmoved mesh) where the move stretches
// them, so bumps smaller than the proxy's triangles still show. The field is never changed.
// With options.level = l the whole copy is moved onto the level-l set instead: the app's
// level preview (docs/app.md).

#include <array>
#include <cstdint>
#include <vector>

#include "field/proxy_field.h"
#include "mesh/triangle_mesh.h"

namespace overcoat {

struct PreviewMesh {
  std::vector<Vec3> positionsWorld;
  std::vector<Vec3> normalsWorld;                       // unit, per vertex
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
};

struct SculptedPreviewOptions {
  // The level set the mesh is moved onto, field units (0: the sculpted surface; > 0 outside).
  // At a level l != 0 every vertex moves: from l along its normal to f = l (sculpted_proxy_mesh.cpp).
  double level = 0.0;
  int newtonSteps = 12;               // per vertex, along its normal to f = level, before the bracket is closed
  double stretchLimit = 1.5;          // split an edge whose moved length exceeds this times its unmoved length
  double maxEdgeOverRadius = 0.5;     // and, inside supports, any edge longer than this times the smallest radius holding it
  int maxRounds = 8;                  // refinement rounds
  std::size_t maxTriangles = 2'000'000;  // stop refining beyond this
};

struct SculptedPreviewStats {
  std::size_t movedVertices = 0;
  std::size_t splitEdges = 0;
  int rounds = 0;
  double maxResidual = 0.0;    // largest |f - level| at a moved vertex after its search along the normal, field units
  double maxStretch = 1.0;     // largest moved / unmoved edge length left in the sculpted region
};

// Per-vertex unit normals, angle-weighted over the incident triangles.
std::vector<Vec3> vertexNormals(const std::vector<Vec3>& positions,
                                const std::vector<std::array<std::uint32_t, 3>>& triangles);

// The preview of `base` (world units) on `field`, which holds the sculpt strokes, at
// options.level. With no sculpts and level 0 this is base with its normals.
PreviewMesh sculptedPreviewMesh(const TriangleMesh& base, const ProxyField& field,
                                const SculptedPreviewOptions& options = {}, SculptedPreviewStats* stats = nullptr);

}  // namespace overcoat
