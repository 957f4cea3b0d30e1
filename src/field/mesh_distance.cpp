#include "field/mesh_distance.h"

#include <embree3/rtcore.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "mesh/mesh_validation.h"
#include "util/error.h"

namespace overcoat {
namespace {

// Winding numbers within this of 0 or 1 count as clearly outside or inside: the hierarchical
// evaluation's error stays below it, so closed parts keep their exact distance.
constexpr double kWindingSnap = 0.02;

}  // namespace

struct MeshDistance::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

// Per-query state handed to Embree's callback through userPtr.
struct MeshDistanceQuery {
  const MeshDistance* self;
  Vec3 p;
  double slack;  // how far Embree's float query point may sit from p, world units
  double bestD2 = std::numeric_limits<double>::infinity();
  std::uint32_t bestTri = 0;
  TriangleClosestPoint best{Vec3::Zero(), TriangleFeature::Face};
  bool found = false;

  void consider(std::uint32_t tri) {
    // Most candidates are rejected by their bounding sphere, without the exact test.
    const MeshDistance::BoundingSphere& bs = self->spheres_[tri];
    const double toSphere = (p - bs.centre).norm() - bs.radius;
    if (toSphere > 0.0 && toSphere * toSphere >= bestD2) return;
    const auto& t = self->mesh_.triangles[tri];
    const auto& v = self->mesh_.vertices;
    const TriangleClosestPoint cp = closestPointOnTriangle(p, v[t[0]], v[t[1]], v[t[2]]);
    const double d2 = (p - cp.point).squaredNorm();
    if (d2 < bestD2) {
      bestD2 = d2;
      bestTri = tri;
      best = cp;
      found = true;
    }
  }
  void considerPrimitive(unsigned primID) { consider(self->live_[primID]); }
  // Radius Embree may cull with (float, rounded up) so no closer triangle is missed.
  float cullRadius(double r) const {
    return std::nextafter(static_cast<float>(r * (1.0 + 1e-6) + slack), std::numeric_limits<float>::infinity());
  }
};

namespace {

// Float bounds that contain the double-precision triangle.
struct BoundsData {
  const TriangleMesh* mesh;
  const std::vector<std::uint32_t>* live;
};

void triangleBounds(const RTCBoundsFunctionArguments* args) {
  const auto* data = static_cast<const BoundsData*>(args->geometryUserPtr);
  const auto& t = data->mesh->triangles[(*data->live)[args->primID]];
  Aabb b;
  for (int k = 0; k < 3; ++k) b.extend(data->mesh->vertices[t[k]]);
  constexpr float inf = std::numeric_limits<float>::infinity();
  RTCBounds* o = args->bounds_o;
  o->lower_x = std::nextafter(static_cast<float>(b.lo.x()), -inf);
  o->lower_y = std::nextafter(static_cast<float>(b.lo.y()), -inf);
  o->lower_z = std::nextafter(static_cast<float>(b.lo.z()), -inf);
  o->upper_x = std::nextafter(static_cast<float>(b.hi.x()), inf);
  o->upper_y = std::nextafter(static_cast<float>(b.hi.y()), inf);
  o->upper_z = std::nextafter(static_cast<float>(b.hi.z()), inf);
}

bool pointQueryCallback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<MeshDistanceQuery*>(args->userPtr);
  const double before = q->bestD2;
  q->considerPrimitive(args->primID);
  if (q->bestD2 < before) {
    args->query->radius = std::min(args->query->radius, q->cullRadius(std::sqrt(q->bestD2)));
    return true;
  }
  return false;
}

}  // namespace

MeshDistance::MeshDistance(TriangleMesh mesh) : mesh_(std::move(mesh)) {
  bounds_ = mesh_.bounds();
  lengthScale_ = std::max(bounds_.diagonal(), 1e-300);
  for (std::size_t t = 0; t < mesh_.triangles.size(); ++t)
    if (!isDegenerateTriangle(mesh_, t, lengthScale_)) live_.push_back(static_cast<std::uint32_t>(t));
  if (live_.empty()) throw ArgumentError("MeshDistance", "the mesh has no non-degenerate triangle");
  normals_ = computePseudonormals(mesh_);
  sign_ = chooseSignMethod(validateMesh(mesh_));
  if (sign_.method == SignMethod::WindingNumber) winding_ = std::make_unique<FastWindingNumber>(mesh_, live_);
  else buildParts();
  buildBoundingSpheres();

  embree_ = std::make_unique<Embree>();
  embree_->device = rtcNewDevice(nullptr);
  if (!embree_->device) throw ArgumentError("MeshDistance", "cannot create an Embree device");
  embree_->scene = rtcNewScene(embree_->device);
  rtcSetSceneBuildQuality(embree_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(live_.size()));
  BoundsData data{&mesh_, &live_};
  rtcSetGeometryUserData(geom, &data);
  rtcSetGeometryBoundsFunction(geom, triangleBounds, nullptr);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(embree_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(embree_->scene);  // bounds are read here, while `data` lives
  buildBoundGrid();
}

MeshDistance::~MeshDistance() = default;

void MeshDistance::buildParts() {
  std::uint32_t count = 0;
  const std::vector<std::uint32_t> component = triangleComponents(mesh_, count);
  constexpr std::uint32_t kMaxParts = 64;   // past this, parts are taken as they come
  if (count < 2 || count > kMaxParts) return;
  const std::vector<ComponentExtent> extent = componentExtents(mesh_, component, count);
  // A cavity's wall (negative volume after prepareProxyMesh) would be cut from a union, not
  // joined to it: such meshes keep the plain closest-feature sign.
  if (std::any_of(extent.begin(), extent.end(), [](const ComponentExtent& e) { return e.signedVolume <= 0.0; })) return;
  std::vector<bool> overlaps(count, false);
  for (std::uint32_t c = 0; c < count; ++c)
    for (std::uint32_t d = c + 1; d < count; ++d)
      if (extent[c].box.intersects(extent[d].box)) overlaps[c] = overlaps[d] = true;
  std::vector<std::uint32_t> partOfComponent(count, kNoPart);
  for (std::uint32_t c = 0; c < count; ++c)
    if (overlaps[c]) {
      partOfComponent[c] = static_cast<std::uint32_t>(parts_.size());
      parts_.push_back(Part{nullptr, {}, extent[c].box});
    }
  if (parts_.empty()) return;
  std::vector<TriangleMesh> partMesh(parts_.size());
  std::vector<std::uint32_t> vertexIn(mesh_.vertices.size(), kNoPart);
  for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
    const std::uint32_t k = partOfComponent[component[t]];
    if (k == kNoPart) continue;
    std::array<std::uint32_t, 3> local;
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t v = mesh_.triangles[t][j];
      if (vertexIn[v] == kNoPart) {  // components share no vertex, so one index per vertex
        vertexIn[v] = static_cast<std::uint32_t>(partMesh[k].vertices.size());
        partMesh[k].vertices.push_back(mesh_.vertices[v]);
      }
      local[j] = vertexIn[v];
    }
    partMesh[k].triangles.push_back(local);
    parts_[k].meshTriangle.push_back(static_cast<std::uint32_t>(t));
  }
  for (std::size_t k = 0; k < parts_.size(); ++k) parts_[k].distance = std::make_unique<MeshDistance>(std::move(partMesh[k]));
  partOfTriangle_.assign(mesh_.triangles.size(), kNoPart);
  for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) partOfTriangle_[t] = partOfComponent[component[t]];
  sign_.reason += "; " + std::to_string(parts_.size()) + " closed parts whose boxes overlap give their union's distance";
}

// The union's signed distance is the least of the parts'. A part whose box does not hold p
// is at least as far as the closest triangle, from outside, so only the closest triangle's
// own part and the parts whose boxes hold p can give less.
MeshDistanceResult MeshDistance::unite(const Vec3& p, MeshDistanceResult nearest, bool bruteForce) const {
  if (parts_.empty()) return nearest;
  const std::uint32_t own = partOfTriangle_[nearest.triangle];
  MeshDistanceResult best = nearest;
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    if (k == own || !parts_[k].box.contains(p)) continue;
    const MeshDistance& part = *parts_[k].distance;
    MeshDistanceResult r = bruteForce ? part.queryBruteForce(p) : part.query(p);
    if (r.signedDistance < best.signedDistance) {
      r.triangle = parts_[k].meshTriangle[r.triangle];
      best = r;
    }
  }
  return best;
}

MeshDistanceResult MeshDistance::finish(const Vec3& p, std::uint32_t tri, const TriangleClosestPoint& cp) const {
  MeshDistanceResult r;
  r.triangle = tri;
  r.feature = cp.feature;
  r.closestPoint = cp.point;
  Vec3 normal;
  switch (cp.feature) {
    case TriangleFeature::Face: normal = normals_.face[tri]; break;
    case TriangleFeature::Edge0:
    case TriangleFeature::Edge1:
    case TriangleFeature::Edge2:
      normal = normals_.edge[3 * tri + (static_cast<int>(cp.feature) - 3)];
      break;
    default: normal = normals_.vertex[mesh_.triangles[tri][static_cast<int>(cp.feature)]]; break;
  }
  const Vec3 d = p - cp.point;
  const double dist = d.norm();
  const bool onSurface = dist <= 1e-10 * lengthScale_;
  if (winding_) {
    // f = g(w) |x - c| with g falling from 1 to -1 as w goes from kWindingSnap to
    // 1 - kWindingSnap: exactly the distance where the winding number is clear, and
    // continuous across the surface w = 1/2 that closes a hole, where g passes 0.
    // The winding number's gradient only matters inside the blend: the value alone first.
    constexpr double kSlope = 1.0 / (1.0 - 2.0 * kWindingSnap);
    const double w = winding_->value(p);
    const double raw = (1.0 - 2.0 * w) * kSlope;
    const double g = std::clamp(raw, -1.0, 1.0);
    r.signedDistance = g * dist;
    if (onSurface) {
      r.gradient = (g < 0.0 ? -1.0 : 1.0) * normal;
    } else {
      r.gradient = g * d / dist;
      if (raw > -1.0 && raw < 1.0) r.gradient += (-2.0 * kSlope * dist) * winding_->evaluate(p).gradient;
    }
    return r;
  }
  const double sign = d.dot(normal) < 0.0 ? -1.0 : 1.0;
  r.signedDistance = sign * dist;
  // Close to the surface (x - c)/|x - c| loses its digits: use the feature's normal.
  r.gradient = !onSurface ? Vec3(sign * d / dist) : normal;
  return r;
}

double MeshDistance::triangleDistance(const Vec3& p, std::uint32_t tri) const {
  const auto& t = mesh_.triangles[tri];
  return (p - closestPointOnTriangle(p, mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]]).point).norm();
}

MeshDistanceResult MeshDistance::query(const Vec3& p, std::uint32_t guessTriangle) const {
  double seed = coarseUpperBound(p);
  if (guessTriangle < mesh_.triangles.size()) seed = std::min(seed, triangleDistance(p, guessTriangle));
  // A tight starting radius lets Embree cull most nodes. (A greedy walk across edges to
  // tighten it further cost more than it saved: measured with callgrind.)
  return unite(p, search(p, seed), false);
}

void MeshDistance::buildBoundingSpheres() {
  const std::size_t nt = mesh_.triangles.size();
  spheres_.resize(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const Vec3 c = (mesh_.corner(t, 0) + mesh_.corner(t, 1) + mesh_.corner(t, 2)) / 3.0;
    double r = 0.0;
    for (int k = 0; k < 3; ++k) r = std::max(r, (mesh_.corner(t, k) - c).norm());
    spheres_[t] = {c, r * (1.0 + 1e-12)};
  }
}

MeshDistanceResult MeshDistance::queryUnseeded(const Vec3& p) const {
  return unite(p, search(p, std::numeric_limits<double>::infinity()), false);
}

MeshDistanceResult MeshDistance::search(const Vec3& p, double seed) const {
  MeshDistanceQuery q{this, p, 0.0};
  const Vec3f pf = p.cast<float>();
  q.slack = (p - pf.cast<double>()).norm() + 4.0 * std::numeric_limits<float>::epsilon() * p.cwiseAbs().maxCoeff();

  RTCPointQueryContext context;
  for (int attempt = 0; attempt < 2 && !q.found; ++attempt) {
    RTCPointQuery pq;
    pq.x = pf.x();
    pq.y = pf.y();
    pq.z = pf.z();
    pq.time = 0.0f;
    pq.radius = attempt == 0 && std::isfinite(seed) ? q.cullRadius(seed) : std::numeric_limits<float>::infinity();
    rtcInitPointQueryContext(&context);
    rtcPointQuery(embree_->scene, &pq, &context, pointQueryCallback, &q);
  }
  return finish(p, q.bestTri, q.best);
}

MeshDistanceResult MeshDistance::queryBruteForce(const Vec3& p) const {
  MeshDistanceQuery q{this, p, 0.0};
  for (const std::uint32_t tri : live_) q.consider(tri);
  return unite(p, finish(p, q.bestTri, q.best), true);
}

void MeshDistance::buildBoundGrid() {
  // Cover 1.5x the bounding box; about 2 nodes per cube-root of the triangle count along
  // the longest axis, 8..32, so building costs a small fraction of the BVH build.
  gridBox_ = bounds_.scaled(1.5).expanded(1e-6 * lengthScale_);
  const double cbrtTris = std::cbrt(static_cast<double>(live_.size()));
  const int longest = std::clamp(static_cast<int>(2.0 * cbrtTris), 8, 32);
  const Vec3 ext = gridBox_.extent();
  const double h = ext.maxCoeff() / (longest - 1);
  for (int k = 0; k < 3; ++k) {
    gridNodes_[k] = std::max(2, static_cast<int>(std::ceil(ext[k] / h)) + 1);
    gridSpacing_[k] = ext[k] / (gridNodes_[k] - 1);
  }
  std::vector<std::uint32_t> closest(static_cast<std::size_t>(gridNodes_.prod()));
  tbb::parallel_for(0, gridNodes_.z(), [&](int z) {
    std::uint32_t previous = kNoTriangle;  // neighbouring nodes seed each other
    for (int y = 0; y < gridNodes_.y(); ++y)
      for (int x = 0; x < gridNodes_.x(); ++x) {
        const Vec3 node = gridBox_.lo + Vec3(x, y, z).cwiseProduct(gridSpacing_);
        const double seed = previous == kNoTriangle ? std::numeric_limits<double>::infinity() : triangleDistance(node, previous);
        previous = search(node, seed).triangle;
        closest[(static_cast<std::size_t>(z) * gridNodes_.y() + y) * gridNodes_.x() + x] = previous;
      }
  });
  gridTriangle_ = std::move(closest);
}

double MeshDistance::coarseUpperBound(const Vec3& p) const {
  if (gridTriangle_.empty()) return std::numeric_limits<double>::infinity();
  // Any triangle's distance bounds the closest one's; the closest triangles of the eight
  // corners of p's (clamped) cell are usually at or next to p's own.
  const Vec3 local = (p - gridBox_.lo).cwiseQuotient(gridSpacing_);
  int i0[3];
  for (int k = 0; k < 3; ++k) {
    // Clamped as a double: far from a tiny mesh the cell index passes int's range (fuzz
    // finding 8); NaN goes to 0 too.
    const double cell = std::floor(local[k]);
    i0[k] = cell > 0.0 ? static_cast<int>(std::min(cell, static_cast<double>(gridNodes_[k] - 2))) : 0;
  }
  double best = std::numeric_limits<double>::infinity();
  std::uint32_t tried[8];
  int triedCount = 0;
  for (int c = 0; c < 8; ++c) {
    const int x = i0[0] + (c & 1), y = i0[1] + ((c >> 1) & 1), z = i0[2] + ((c >> 2) & 1);
    const std::uint32_t tri = gridTriangle_[(static_cast<std::size_t>(z) * gridNodes_.y() + y) * gridNodes_.x() + x];
    if (std::find(tried, tried + triedCount, tri) != tried + triedCount) continue;
    tried[triedCount++] = tri;
    best = std::min(best, triangleDistance(p, tri));
  }
  return best;
}

}  // namespace overcoat
