#include <catch2/catch.hpp>
#include <cmath>

#include "embed/sculpt_tool.h"
#include "embed/stroke_embedder.h"
#include "embed_fixtures.h"
#include "field/sculpt_kernel.h"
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

TEST_CASE("tall sculpts: exact height where K allows it, then the bump stops rising, one sheet per level", "[embed][sculpt]") {
  // K = f-change / C(h, R) needs an unbounded K as h -> R (36 h at 0.9 R). The tool holds
  // |K| to 0.6 R: below about 0.39 R the surface moves by the height, above it rises no
  // further, and the kernel's slope (0.9) cannot fold the field into a second sheet.
  const Camera camera = test::frontCamera();
  const double radius = 0.3;
  double lastRaised = 0.0;
  for (const double ratio : {0.3, 0.6, 0.9, 0.95, -0.3, -0.6, -0.9, -0.95}) {
    const double height = ratio * radius;
    INFO("height " << ratio << " R");
    ProxyField field(test::loadTestMesh("sphere.obj"));
    const ScreenStroke stroke = test::lineStroke(Vec2(290.0, 240.0), Vec2(350.0, 240.0), 8);
    const StrokeEmbedding e = StrokeEmbedder(field).embed(camera, stroke, ToolSettings{});
    REQUIRE(e.pieces.size() == 1);
    const std::vector<Vec3> centerline = e.pieces[0].pointsWorld;
    const SculptStroke sculpt = makeSculptStroke(field, centerline, height, radius);
    CHECK(std::abs(sculpt.amplitude) <= kMaxSculptAmplitudePerRadius * radius);
    field.addSculpt(sculpt);

    // Brute force: f sampled every R/4000 along the normal through the middle of the
    // centerline, from 1.2 R inside to 1.2 R outside; every crossing of each level counted.
    const Vec3 mid = centerline[centerline.size() / 2], n = mid.normalized();
    const int samples = 9600;
    std::vector<double> t(samples + 1), f(samples + 1);
    for (int i = 0; i <= samples; ++i) {
      t[i] = -1.2 * radius + 2.4 * radius * i / samples;
      f[i] = field.sample(mid + t[i] * n).value;
    }
    double maxSlope = 0.0;
    for (int i = 0; i < samples; ++i) maxSlope = std::max(maxSlope, std::abs(f[i + 1] - f[i]) / (t[i + 1] - t[i]));
    CHECK(maxSlope <= 1.0 + 1.5 * kMaxSculptAmplitudePerRadius + 1e-3);  // finite and bounded, measured
    for (const double level : {0.0, -0.1 * radius, -0.3 * radius, 0.1 * radius}) {
      std::vector<double> crossings;
      for (int i = 0; i < samples; ++i)
        if ((f[i] - level) * (f[i + 1] - level) <= 0.0 && f[i] != f[i + 1])
          crossings.push_back(t[i] + (level - f[i]) / (f[i + 1] - f[i]) * (t[i + 1] - t[i]));
      INFO("level " << level << ": " << crossings.size() << " crossings");
      REQUIRE(crossings.size() == 1);  // no second sheet
      // The tracer finds the same crossing, from outside, within its step cap.
      const SphereTraceResult hit = sphereTrace(field, mid + 1.2 * radius * n, -n, level);
      REQUIRE(hit.hit());
      CHECK(1.2 * radius - hit.t == Approx(crossings[0]).margin(2e-4));
      CHECK(hit.steps < 200);
    }
    double raised = 0.0;
    REQUIRE(traceThroughMiddle(field, centerline, raised).hit());
    INFO("K " << sculpt.amplitude << ", surface moved " << raised);
    if (std::abs(ratio) <= 0.3) {
      CHECK(raised == Approx(height).margin(6e-4));  // K within the bound: the height exactly
    } else {
      // Held K: the bump rises as far as 0.6 R takes it (s = 0.6 C(s): s = 0.39 on a flat
      // field; a little more on the unit sphere, whose distance grows slower than flat).
      CHECK(std::abs(raised) == Approx(kMaxExactSculptHeightPerRadius * radius).epsilon(0.08));
      CHECK(std::abs(raised) < std::abs(height));
    }
    if (ratio > 0.0) {
      CHECK(raised >= lastRaised - 1e-9);  // taller asks never rise less
      lastRaised = raised;
    }
    // Outside the support (R from every centerline point) the sphere is untouched.
    CHECK(std::abs(field.sample(Vec3(0.0, 0.0, -1.0)).value) < 1e-2);
  }
  ProxyField field(test::loadTestMesh("sphere.obj"));
  CHECK_NOTHROW(makeSculptStroke(field, {Vec3::UnitZ()}, 0.99 * radius, radius));
  CHECK_THROWS_WITH(makeSculptStroke(field, {Vec3::UnitZ()}, radius, radius), Catch::Contains("smaller than the radius"));
  CHECK_THROWS_AS(makeSculptStroke(field, {Vec3::UnitZ()}, -radius, radius), ArgumentError);
}
