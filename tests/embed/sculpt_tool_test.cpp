#include <catch2/catch.hpp>
#include <cmath>

#include "embed/sculpt_tool.h"
#include "embed/stroke_embedder.h"
#include "embed_fixtures.h"
#include "field/sphere_trace.h"
#include "util/error.h"

using namespace overcoat;

namespace {

// The zero level along the unit sphere's normal through the middle of the centerline, traced
// from 0.5 outside it: how far the surface moved there (world units).
SphereTraceResult traceThroughMiddle(const ProxyField& field, const std::vector<Vec3>& centerline, double& raised) {
  const Vec3 p = centerline[centerline.size() / 2];
  const Vec3 n = p.normalized();
  const SphereTraceResult hit = sphereTrace(field, p + 0.5 * n, -n, 0.0);
  raised = 0.5 - hit.t;
  return hit;
}

}  // namespace

TEST_CASE("sculpting raises the surface by about the chosen height", "[embed][sculpt]") {
  const Camera camera = test::frontCamera();
  for (const double height : {0.05, 0.12, -0.06}) {
    ProxyField field(test::loadTestMesh("sphere.obj"));
    const ScreenStroke stroke = test::lineStroke(Vec2(270.0, 240.0), Vec2(370.0, 240.0), 12);
    const StrokeEmbedding e = StrokeEmbedder(field).embed(camera, stroke, ToolSettings{});
    REQUIRE(e.pieces.size() == 1);
    const std::vector<Vec3> centerline = e.pieces[0].pointsWorld;
    const SculptStroke sculpt = makeSculptStroke(field, centerline, height, 0.3);
    CHECK((sculpt.amplitude > 0.0) == (height > 0.0));
    field.addSculpt(sculpt);
    // Along the normal through the middle of the centerline, the zero level moved by ~height.
    double raised = 0.0;
    const SphereTraceResult hit = traceThroughMiddle(field, centerline, raised);
    REQUIRE(hit.hit());
    INFO("height " << height << ": surface moved " << raised);
    CHECK(raised == Approx(height).epsilon(0.1).margin(0.003));
    // Far from the stroke the sphere is untouched.
    CHECK(std::abs(field.sample(Vec3(0.0, 0.0, -1.0)).value) < 1e-2);
  }
  ProxyField field(test::loadTestMesh("sphere.obj"));
  CHECK_THROWS_AS(makeSculptStroke(field, {}, 0.1, 0.3), ArgumentError);
  CHECK_THROWS_AS(makeSculptStroke(field, {Vec3::UnitZ()}, 0.1, 0.0), ArgumentError);
  CHECK_THROWS_AS(makeSculptStroke(field, {Vec3::UnitZ()}, std::nan(""), 0.3), ArgumentError);
  CHECK_THROWS_AS(makeSculptStroke(field, {Vec3::UnitZ()}, 0.3, 0.3), ArgumentError);
}

TEST_CASE("sculpt heights near the radius: the bump still reaches its height, 0.95 R is refused", "[embed][sculpt]") {
  // C(h, R) falls to 0 at h = R, so K = f-change / C(h, R) grows without bound there; up to
  // 0.95 R the bump must still reach its height, and the field stay traceable.
  const Camera camera = test::frontCamera();
  const double radius = 0.3;
  for (const double ratio : {0.5, 0.8, 0.9, 0.94, -0.9}) {
    const double height = ratio * radius;
    INFO("height " << ratio << " R");
    ProxyField field(test::loadTestMesh("sphere.obj"));
    const ScreenStroke stroke = test::lineStroke(Vec2(290.0, 240.0), Vec2(350.0, 240.0), 8);
    const StrokeEmbedding e = StrokeEmbedder(field).embed(camera, stroke, ToolSettings{});
    REQUIRE(e.pieces.size() == 1);
    const std::vector<Vec3> centerline = e.pieces[0].pointsWorld;
    const SculptStroke sculpt = makeSculptStroke(field, centerline, height, radius);
    REQUIRE(std::isfinite(sculpt.amplitude));
    field.addSculpt(sculpt);
    double raised = 0.0;
    const SphereTraceResult hit = traceThroughMiddle(field, centerline, raised);
    REQUIRE(hit.hit());
    INFO("K " << sculpt.amplitude << ", surface moved " << raised << " in " << hit.steps << " steps");
    // Measured: within 3.1e-4 of the height at every ratio (0.9 R: 5e-5).
    CHECK(raised == Approx(height).margin(6e-4));
    // Outside the support (R from every centerline point) the sphere is untouched.
    CHECK(std::abs(field.sample(Vec3(0.0, 0.0, -1.0)).value) < 1e-2);
  }
  ProxyField field(test::loadTestMesh("sphere.obj"));
  CHECK_NOTHROW(makeSculptStroke(field, {Vec3::UnitZ()}, 0.949 * radius, radius));
  CHECK_THROWS_WITH(makeSculptStroke(field, {Vec3::UnitZ()}, 0.95 * radius, radius), Catch::Contains("0.95"));
  CHECK_THROWS_AS(makeSculptStroke(field, {Vec3::UnitZ()}, -0.95 * radius, radius), ArgumentError);
}
