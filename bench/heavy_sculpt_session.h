#pragma once
// A generated painting session that looks like heavy use: a closed proxy of 20,480
// triangles (bounding-box diagonal 4.0 world units), sculpted all over by overlapping
// strokes, then painted with all three tools from four orbit cameras. Fixed seed, so every
// run replays the same session; `overcoat-bench --write-session` writes it for `overcoat paint`.

#include <cstdint>
#include <string>
#include <vector>

#include "field/proxy_field.h"
#include "mesh/triangle_mesh.h"
#include "paint/input_script.h"

namespace overcoat::bench {

struct SessionShape {
  std::size_t sculpts = 100;  // sculpt strokes, painted first
  std::size_t strokes = 300;  // paint strokes after them: 60% level set, 25% hair, 15% feather
  std::uint64_t seed = 2011;
};

// The proxy: an icosphere (5 subdivisions: 20,480 triangles) with low-frequency bumps, closed
// and outward, scaled to a bounding-box diagonal of 4.0 and centred on the origin.
TriangleMesh sessionProxyMesh();

// Writes the proxy to folder/session_proxy.obj (the folder must exist) and returns a script
// whose proxy "body" is that file. Sculpts: radius 2-6% of the diagonal, height uniform in
// +-0.4 R, 8-20 input points along 1-3 R. Strokes: 12-30 input points; level-set levels
// uniform in 0-3% of the diagonal; hair and feathers from level 0 to 2-5% of the diagonal.
// Throws IoError when the mesh cannot be written.
InputScript makeHeavySculptSession(const SessionShape& shape, const std::string& folder);

// `count` sculpt strokes shaped as the session's, made in world space on `field` (whose mesh
// is `mesh`) and added to it one by one, so that each measures its height on the canvas the
// earlier ones left: centre area-weighted on the mesh, 8-20 points along an arc of 1-3 R
// tangent to the surface and pulled onto the field's zero level, height uniform in +-0.4 R,
// radius uniform in [radiusLoWorld, radiusHiWorld]. Returns the strokes as added.
std::vector<SculptStroke> addSurfaceSculpts(ProxyField& field, const TriangleMesh& mesh, std::size_t count,
                                            double radiusLoWorld, double radiusHiWorld, std::uint64_t seed);

}  // namespace overcoat::bench
