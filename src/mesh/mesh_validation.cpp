#include "mesh/mesh_validation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace overcoat {
namespace {

struct DirectedEdge {
  std::uint32_t lo, hi;  // sorted endpoints: the undirected edge
  bool forward;          // true when the triangle walks lo -> hi
};

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

}  // namespace

bool isDegenerateTriangle(const TriangleMesh& mesh, std::size_t t, double lengthScale) {
  const auto& tri = mesh.triangles[t];
  if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) return true;
  const Vec3 n = (mesh.corner(t, 1) - mesh.corner(t, 0)).cross(mesh.corner(t, 2) - mesh.corner(t, 0));
  return n.norm() <= 1e-14 * lengthScale * lengthScale;
}

MeshReport validateMesh(const TriangleMesh& mesh) {
  MeshReport r;
  r.vertices = mesh.vertices.size();
  r.triangles = mesh.triangles.size();
  r.bbox = mesh.bounds();
  const double scale = std::max(r.bbox.diagonal(), 1e-300);

  std::vector<DirectedEdge> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (isDegenerateTriangle(mesh, t, scale)) ++r.degenerate;
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
      if (a == b) continue;
      edges.push_back({std::min(a, b), std::max(a, b), a < b});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const DirectedEdge& x, const DirectedEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi;
  });
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    int forward = 0;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi)
      forward += edges[j++].forward ? 1 : 0;
    const std::size_t count = j - i;
    if (count == 1) ++r.boundaryEdges;
    if (count > 2) ++r.nonManifoldEdges;
    if (count == 2 && forward != 1) ++r.misorientedEdges;
    i = j;
  }
  r.closed = !mesh.triangles.empty() && r.boundaryEdges == 0 && r.nonManifoldEdges == 0;
  r.manifold = r.nonManifoldEdges == 0;
  r.oriented = r.misorientedEdges == 0;
  r.signedVolume = signedVolume(mesh);
  r.outward = r.closed && r.signedVolume > 0.0;

  std::vector<std::uint32_t> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const auto& tri : mesh.triangles) {
    for (int k = 0; k < 3; ++k) used[tri[k]] = 1;
    const std::uint32_t r0 = findRoot(parent, tri[0]);
    parent[findRoot(parent, tri[1])] = r0;
    parent[findRoot(parent, tri[2])] = r0;
  }
  for (std::uint32_t v = 0; v < parent.size(); ++v)
    if (used[v] && findRoot(parent, v) == v) ++r.components;

  if (!r.closed)
    r.warnings.push_back("mesh is open: " + std::to_string(r.boundaryEdges) +
                         " boundary edges; the field is signed by the winding number, which closes the holes");
  if (!r.manifold)
    r.warnings.push_back("mesh is not edge-manifold: " + std::to_string(r.nonManifoldEdges) +
                         " edges shared by three or more triangles; the field is signed by the winding number");
  if (!r.oriented)
    r.warnings.push_back("mesh is not consistently oriented: " + std::to_string(r.misorientedEdges) +
                         " edges used twice in the same direction; the field is signed by the winding number");
  if (r.degenerate > 0)
    r.warnings.push_back(std::to_string(r.degenerate) +
                         " degenerate triangles (zero area or repeated corner) are ignored by the field");
  if (r.degenerate == r.triangles)
    r.warnings.push_back("every triangle is degenerate: the mesh has no surface");
  return r;
}

std::vector<std::uint32_t> triangleComponents(const TriangleMesh& mesh, std::uint32_t& count) {
  std::vector<std::uint32_t> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& tri : mesh.triangles) {
    const std::uint32_t r0 = findRoot(parent, tri[0]);
    parent[findRoot(parent, tri[1])] = r0;
    parent[findRoot(parent, tri[2])] = r0;
  }
  std::vector<std::uint32_t> id(mesh.vertices.size(), ~0u), out(mesh.triangles.size());
  count = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    std::uint32_t& c = id[findRoot(parent, mesh.triangles[t][0])];
    if (c == ~0u) c = count++;
    out[t] = c;
  }
  return out;
}

std::vector<ComponentExtent> componentExtents(const TriangleMesh& mesh, const std::vector<std::uint32_t>& component,
                                              std::uint32_t count) {
  std::vector<ComponentExtent> out(count);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    ComponentExtent& e = out[component[t]];
    const Vec3 a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    e.signedVolume += a.dot(b.cross(c)) / 6.0;
    for (const Vec3& v : {a, b, c}) e.box.extend(v);
    ++e.triangles;
  }
  return out;
}

// Each closed component faces out of the solid: a component inside an even number of others
// (a separate body) gets positive volume, one inside an odd number (a cavity's wall) negative.
// Flipping the whole mesh by its total volume left an inward component among outward ones
// inside out (two equal balls, one wound inward, sum to zero volume).
MeshReport prepareProxyMesh(TriangleMesh& mesh) {
  MeshReport r = validateMesh(mesh);
  if (!r.closed || !r.oriented) return r;
  std::uint32_t count = 0;
  const std::vector<std::uint32_t> component = triangleComponents(mesh, count);
  const std::vector<ComponentExtent> extent = componentExtents(mesh, component, count);
  std::vector<double> volume(count);
  for (std::uint32_t c = 0; c < count; ++c) volume[c] = extent[c].signedVolume;
  // Up to kSamples vertices spread over each component: it lies inside another only when
  // all of them do. One vertex inside is not enough: a nose that overlaps a head has some.
  constexpr std::size_t kSamples = 8;
  std::vector<std::vector<Vec3>> samples(count);
  {
    std::vector<std::size_t> seen(count, 0);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const std::uint32_t c = component[t];
      const std::size_t stride = std::max<std::size_t>(1, extent[c].triangles / kSamples);
      if (seen[c]++ % stride == 0 && samples[c].size() < kSamples) samples[c].push_back(mesh.corner(t, 0));
    }
  }
  // How many other components enclose each one: |generalised winding number| of their
  // triangles at its samples (Jacobson et al. 2013; either winding counts). The test costs
  // one atan2 per triangle of each candidate enclosure (a component whose box holds all the
  // samples) and sample; past kMaxComponents components or kMaxWindingTerms terms in all, the
  // whole mesh is oriented by its total volume, as a single component is.
  constexpr std::uint32_t kMaxComponents = 64;
  constexpr std::size_t kMaxWindingTerms = 20'000'000;  // well under a second
  std::vector<std::pair<std::uint32_t, std::uint32_t>> candidates;  // (inner c, enclosing d)
  std::size_t terms = 0;
  if (count <= kMaxComponents)
    for (std::uint32_t c = 0; c < count; ++c)
      for (std::uint32_t d = 0; d < count; ++d)
        if (c != d && std::all_of(samples[c].begin(), samples[c].end(), [&](const Vec3& v) { return extent[d].box.contains(v); })) {
          candidates.emplace_back(c, d);
          terms += extent[d].triangles * samples[c].size();
        }
  const bool perComponent = count <= kMaxComponents && terms <= kMaxWindingTerms;
  std::vector<int> depth(count, 0);
  if (perComponent && !candidates.empty()) {
    std::vector<std::vector<std::size_t>> trianglesOf(count);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) trianglesOf[component[t]].push_back(t);
    const auto inside = [&](const Vec3& p, std::uint32_t d) {
      double w = 0.0;
      for (const std::size_t t : trianglesOf[d]) {
        const Vec3 a = mesh.corner(t, 0) - p, b = mesh.corner(t, 1) - p, e = mesh.corner(t, 2) - p;
        const double la = a.norm(), lb = b.norm(), le = e.norm();
        w += 2.0 * std::atan2(a.dot(b.cross(e)), la * lb * le + a.dot(b) * le + b.dot(e) * la + e.dot(a) * lb);
      }
      return std::abs(w) / (4.0 * M_PI) > 0.5;
    };
    for (const auto& candidate : candidates) {
      const std::uint32_t c = candidate.first, d = candidate.second;  // a lambda cannot capture bindings in C++17
      if (std::all_of(samples[c].begin(), samples[c].end(), [&](const Vec3& v) { return inside(v, d); })) ++depth[c];
    }
  }
  if (!perComponent) volume.assign(count, r.signedVolume);  // every component follows the whole mesh
  std::vector<bool> flip(count, false);
  std::size_t flips = 0;
  for (std::uint32_t c = 0; c < count; ++c) {
    flip[c] = (volume[c] < 0.0) != (depth[c] % 2 == 1);
    flips += flip[c] ? 1 : 0;
  }
  if (flips == 0) return r;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (flip[component[t]]) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
  r = validateMesh(mesh);
  r.flipped = true;
  if (count == 1 || !perComponent)
    r.warnings.push_back("mesh was oriented inward; its winding was flipped to face outward");
  else
    r.warnings.push_back(std::to_string(flips) + " of " + std::to_string(count) +
                         " components were oriented inward; their winding was flipped to face out of the solid");
  return r;
}

}  // namespace overcoat
