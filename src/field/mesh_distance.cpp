#include "field/mesh_distance.h"

#include <embree3/rtcore.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "mesh/mesh_validation.h"
#include "util/error.h"

namespace overcoat {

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
  const double sign = d.dot(normal) < 0.0 ? -1.0 : 1.0;
  r.signedDistance = sign * dist;
  // Close to the surface (x - c)/|x - c| loses its digits: use the feature's normal.
  r.gradient = dist > 1e-10 * lengthScale_ ? Vec3(sign * d / dist) : normal;
  return r;
}

MeshDistanceResult MeshDistance::query(const Vec3& p, double upperBound) const {
  MeshDistanceQuery q{this, p, 0.0};
  const Vec3f pf = p.cast<float>();
  q.slack = (p - pf.cast<double>()).norm() + 4.0 * std::numeric_limits<float>::epsilon() * p.cwiseAbs().maxCoeff();
  const double seed = std::min(upperBound, coarseUpperBound(p));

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
  return finish(p, q.bestTri, q.best);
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
  gridDistance_.assign(static_cast<std::size_t>(gridNodes_.prod()), std::numeric_limits<float>::infinity());
  std::vector<float> exact(gridDistance_.size());
  tbb::parallel_for(0, gridNodes_.z(), [&](int z) {
    double previous = std::numeric_limits<double>::infinity();
    Vec3 previousP = Vec3::Zero();
    for (int y = 0; y < gridNodes_.y(); ++y)
      for (int x = 0; x < gridNodes_.x(); ++x) {
        const Vec3 node = gridBox_.lo + Vec3(x, y, z).cwiseProduct(gridSpacing_);
        const double ub = previous + (node - previousP).norm();
        previous = std::abs(query(node, ub).signedDistance);
        previousP = node;
        // Round up so the stored float is still an upper bound.
        exact[(static_cast<std::size_t>(z) * gridNodes_.y() + y) * gridNodes_.x() + x] =
            std::nextafter(static_cast<float>(previous), std::numeric_limits<float>::infinity());
      }
  });
  gridDistance_ = std::move(exact);
}

double MeshDistance::coarseUpperBound(const Vec3& p) const {
  if (gridDistance_.empty()) return std::numeric_limits<double>::infinity();
  // Distance is 1-Lipschitz: d(p) <= d(node) + |p - node| for any node; take the best of the
  // eight corners of p's (clamped) cell.
  const Vec3 local = (p - gridBox_.lo).cwiseQuotient(gridSpacing_);
  int i0[3];
  for (int k = 0; k < 3; ++k)
    i0[k] = std::clamp(static_cast<int>(std::floor(local[k])), 0, gridNodes_[k] - 2);
  double best = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c) {
    const int x = i0[0] + (c & 1), y = i0[1] + ((c >> 1) & 1), z = i0[2] + ((c >> 2) & 1);
    const Vec3 node = gridBox_.lo + Vec3(x, y, z).cwiseProduct(gridSpacing_);
    const double d = gridDistance_[(static_cast<std::size_t>(z) * gridNodes_.y() + y) * gridNodes_.x() + x];
    best = std::min(best, d + (p - node).norm());
  }
  return best * (1.0 + 1e-9);
}

}  // namespace overcoat
