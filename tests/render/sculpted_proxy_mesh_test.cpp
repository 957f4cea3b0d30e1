#include <catch2/catch.hpp>

#include "render/sculpted_proxy_mesh.h"
#include "test_meshes.h"

using namespace overcoat;

TEST_CASE("The sculpted preview lies on the sculpted zero level set, refined where stretched", "[render][preview]") {
  const TriangleMesh sphere = test::loadTestMesh("sphere.obj");
  ProxyField field(sphere);
  // A bump of about 0.25 on the unit sphere, narrower than a few of its triangles.
  const std::vector<Vec3> line = {Vec3(0, 0, 1), Vec3(0.25, 0.1, 0.96)};
  SculptStroke bump{line, 0.35, 0.0};
  bump.amplitude = field.amplitudeForHeight(line, 0.25);
  field.addSculpt(bump);

  SculptedPreviewStats stats;
  const PreviewMesh preview = sculptedPreviewMesh(sphere, field, {}, &stats);
  CHECK(stats.movedVertices > 10);
  CHECK(stats.splitEdges > 0);
  CHECK(preview.triangles.size() > sphere.triangles.size());
  CHECK(preview.positionsWorld.size() == preview.normalsWorld.size());
  CHECK(stats.maxResidual < 1e-4);
  CHECK(stats.maxStretch < 2.0);

  double highest = 0.0;
  for (std::size_t i = 0; i < preview.positionsWorld.size(); ++i) {
    const Vec3& p = preview.positionsWorld[i];
    // Every vertex is on the sculpted surface f = 0 (the unsculpted ones were already).
    CHECK(std::abs(field.sample(p).value) < 2e-3);
    CHECK(preview.normalsWorld[i].norm() == Approx(1.0));
    highest = std::max(highest, p.norm());
  }
  // The bump's top: along the first centerline point's normal, where the field is zero
  // (below the 0.25 asked for, since the top is itself inside the kernel's fall-off).
  double lo = 0.0, hi = 0.5;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (field.sample(Vec3(0, 0, 1.0 + mid)).value < 0.0 ? lo : hi) = mid;
  }
  INFO("bump top at height " << lo << ", highest preview vertex at " << highest - 1.0);
  CHECK(lo > 0.1);
  CHECK(highest == Approx(1.0 + lo).margin(0.02));
  for (const auto& t : preview.triangles)
    for (std::uint32_t v : t) REQUIRE(v < preview.positionsWorld.size());
}

TEST_CASE("Without sculpts the preview is the proxy itself", "[render][preview]") {
  const TriangleMesh box = test::loadTestMesh("box.obj");
  const ProxyField field(box);
  SculptedPreviewStats stats;
  const PreviewMesh preview = sculptedPreviewMesh(box, field, {}, &stats);
  CHECK(preview.positionsWorld == box.vertices);
  CHECK(preview.triangles == box.triangles);
  CHECK(stats.movedVertices == 0);
}

TEST_CASE("The level preview at level 0.2 of the unit sphere lies at radius 1.2", "[render][preview]") {
  const TriangleMesh sphere = test::loadTestMesh("sphere.obj");
  const ProxyField field(sphere);
  for (double level : {0.2, -0.3}) {
    INFO("level " << level);
    SculptedPreviewOptions options;
    options.level = level;
    SculptedPreviewStats stats;
    const PreviewMesh preview = sculptedPreviewMesh(sphere, field, options, &stats);
    CHECK(stats.movedVertices == sphere.vertices.size());
    CHECK(stats.maxResidual < 1e-4);
    CHECK(preview.triangles == sphere.triangles);  // a uniform offset stretches nothing
    REQUIRE(preview.positionsWorld.size() == sphere.vertices.size());
    for (std::size_t i = 0; i < preview.positionsWorld.size(); ++i) {
      const Vec3& p = preview.positionsWorld[i];
      CHECK(p.norm() == Approx(1.0 + level).margin(2e-3));
      CHECK(std::abs(field.sample(p).value - level) < 1e-3);
      CHECK((p.normalized() - sphere.vertices[i].normalized()).norm() < 1e-2);  // moved along its (vertex) normal
    }
  }
}

TEST_CASE("The level preview of a sculpted proxy lies on that level of the sculpted field", "[render][preview]") {
  const TriangleMesh sphere = test::loadTestMesh("sphere.obj");
  ProxyField field(sphere);
  const std::vector<Vec3> line = {Vec3(0, 0, 1), Vec3(0.25, 0.1, 0.96)};
  SculptStroke bump{line, 0.35, 0.0};
  bump.amplitude = field.amplitudeForHeight(line, 0.25);
  field.addSculpt(bump);
  SculptedPreviewOptions options;
  options.level = 0.1;
  SculptedPreviewStats stats;
  const PreviewMesh preview = sculptedPreviewMesh(sphere, field, options, &stats);
  CHECK(stats.maxResidual < 1e-3);
  double highest = 0.0;
  for (const Vec3& p : preview.positionsWorld) {
    CHECK(std::abs(field.sample(p).value - 0.1) < 3e-3);
    highest = std::max(highest, p.norm());
  }
  // The bump shows at this level too: above the unsculpted level-0.1 sphere (radius 1.1),
  // if lower than at level 0, as the kernel falls off away from its centerline.
  CHECK(highest > 1.15);
  CHECK(stats.movedVertices == preview.positionsWorld.size());
}

namespace {

// Where the ray from the origin along dir crosses the field's zero level (bisection; the
// sculpted sphere is star-shaped about its centre).
Vec3 surfaceAlong(const ProxyField& field, const Vec3& dir) {
  const Vec3 d = dir.normalized();
  double lo = 0.0, hi = 3.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (field.sample(mid * d).value < 0.0 ? lo : hi) = mid;
  }
  return lo * d;
}

}  // namespace

TEST_CASE("The sculpted preview follows sculpts stacked on earlier sculpts, raised and dented", "[render][preview]") {
  const TriangleMesh sphere = test::loadTestMesh("sphere.obj");
  ProxyField field(sphere);
  // As an artist builds a ridge, a mass and a hollow: each stroke is embedded on the
  // surface that the strokes before it made, overlapping them, so the kernels' centres climb
  // and their sum moves the surface by several radii' worth of heights.
  for (int k = 0; k < 12; ++k) {  // a ridge: short strokes along it
    const std::vector<Vec3> line = {surfaceAlong(field, Vec3(-0.4 + 0.06 * k, 0.3, 1.0)),
                                    surfaceAlong(field, Vec3(-0.35 + 0.06 * k, 0.3, 1.0))};
    SculptStroke s{line, 0.12, 0.0};
    s.amplitude = field.amplitudeForHeight(line, 0.04);
    field.addSculpt(s);
  }
  for (int k = 0; k < 40; ++k) {  // a mass: strokes over the same cap, again and again
    const double a = 0.7 * k, r = 0.25 * std::sqrt((k % 10) / 10.0);
    const Vec3 d0(r * std::cos(a), 1.0, r * std::sin(a)), d1 = d0 + Vec3(0.0, -0.05, -0.12);
    const std::vector<Vec3> line = {surfaceAlong(field, d0), surfaceAlong(field, d1)};
    SculptStroke s{line, 0.25, 0.0};
    s.amplitude = field.amplitudeForHeight(line, 0.06);
    field.addSculpt(s);
  }
  for (int k = 0; k < 10; ++k) {  // a hollow with a bump inside it, as an eye in its socket
    const double a = 2.0 * 3.14159265358979 * k / 10;
    const std::vector<Vec3> line = {surfaceAlong(field, Vec3(1.0, 0.08 * std::cos(a), 0.08 * std::sin(a)))};
    SculptStroke s{line, 0.1, 0.0};
    s.amplitude = field.amplitudeForHeight(line, -0.03);
    field.addSculpt(s);
  }
  {
    const std::vector<Vec3> line = {surfaceAlong(field, Vec3(1, 0, 0))};
    SculptStroke s{line, 0.06, 0.0};
    s.amplitude = field.amplitudeForHeight(line, 0.015);
    field.addSculpt(s);
  }
  // The mass's top, over rays through the cap (its strokes lean back, so it is off the axis).
  double massTop = 0.0;
  for (double x = -0.6; x <= 0.6; x += 0.03)
    for (double z = -0.6; z <= 0.6; z += 0.03) massTop = std::max(massTop, surfaceAlong(field, Vec3(x, 1.0, z)).y());
  INFO("the mass rises to y = " << massTop);
  REQUIRE(massTop > 1.2);  // several strokes' heights, not one

  SculptedPreviewStats stats;
  const PreviewMesh preview = sculptedPreviewMesh(sphere, field, {}, &stats);
  CHECK(stats.maxResidual < 1e-4);
  std::size_t off = 0;
  double worst = 0.0, highest = 0.0;
  for (const Vec3& p : preview.positionsWorld) {
    const double f = std::abs(field.sample(p).value);
    off += f > 2e-3;
    worst = std::max(worst, f);
    highest = std::max(highest, p.y());
  }
  INFO(off << " of " << preview.positionsWorld.size() << " vertices off the surface, worst |f| " << worst);
  CHECK(off == 0);
  CHECK(highest == Approx(massTop).margin(0.02));
}
