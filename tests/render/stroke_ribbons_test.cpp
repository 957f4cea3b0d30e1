#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>

#include "render/stroke_ribbons.h"

using namespace overcoat;

namespace {

// A stroke along a circle of latitude of the unit sphere, painted from +z, widths growing.
RenderStroke latitudeStroke(int points) {
  RenderStroke s;
  s.seq = 1;
  for (int i = 0; i < points; ++i) {
    const double a = 0.1 * i, lat = 0.3;
    const Vec3 p(std::cos(lat) * std::sin(a), std::sin(lat), std::cos(lat) * std::cos(a));
    s.pointsWorld.push_back(p);
    s.raysWorld.push_back((p - Vec3(0, 0, 5)).normalized());
    s.widthWorld.push_back(0.02 + 0.01 * i);
    s.pressure.push_back(i % 2 ? 1.0 : 0.5);
  }
  s.color = Vec4(0.2, 0.4, 0.6, 0.8);
  s.opacity = 0.5;
  s.brush.pressureToOpacity = 1.0;
  return s;
}

}  // namespace

TEST_CASE("A ribbon lies across its stroke on the canvas, as wide as the stroke", "[render][gltf]") {
  const RenderStroke s = latitudeStroke(9);
  std::vector<Vec3> gradients;
  for (const Vec3& p : s.pointsWorld) gradients.push_back(2.0 * p);  // |x|^2 - 1: radial, not unit
  RibbonMesh mesh;
  appendStrokeRibbon(s, gradients, mesh);
  REQUIRE(mesh.positionsWorld.size() == 18);
  REQUIRE(mesh.normalsWorld.size() == 18);
  REQUIRE(mesh.colors.size() == 18);
  REQUIRE(mesh.triangles.size() == 16);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 left = mesh.positionsWorld[2 * i], right = mesh.positionsWorld[2 * i + 1];
    INFO("point " << i);
    CHECK((0.5 * (left + right) - s.pointsWorld[i]).norm() < 1e-12);
    CHECK((left - right).norm() == Approx(s.widthWorld[i]).epsilon(1e-12));
    // Across is normal to the surface normal (on the canvas) and to the tangent, whose
    // brute-force estimate is the chord through the neighbours.
    const Vec3 across = (left - right).normalized(), radial = s.pointsWorld[i].normalized();
    const Vec3 chord = (s.pointsWorld[std::min<std::size_t>(i + 1, 8)] - s.pointsWorld[i ? i - 1 : 0]).normalized();
    CHECK(std::abs(across.dot(radial)) < 1e-9);
    CHECK(std::abs(across.dot(chord)) < 1e-9);
    // The normal is the surface normal's part normal to the tangent (all of it inside,
    // where the central chord is normal to the radius; nearly all at the ends).
    const Vec3 normalPart = (radial - chord * chord.dot(radial)).normalized();
    CHECK(mesh.normalsWorld[2 * i].dot(normalPart) == Approx(1.0).epsilon(1e-9));
    if (i > 0 && i < 8) CHECK(mesh.normalsWorld[2 * i].dot(radial) == Approx(1.0).epsilon(1e-9));
    CHECK(mesh.colors[2 * i][3] == Approx(0.8 * 0.5 * s.pressure[i]).epsilon(1e-12));
    CHECK(mesh.colors[2 * i][0] == 0.2);
  }
  // Counter-clockwise seen from outside: each triangle's normal points out.
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.positionsWorld[t[0]], b = mesh.positionsWorld[t[1]], c = mesh.positionsWorld[t[2]];
    CHECK((b - a).cross(c - a).dot(a) > 0.0);
  }
}

TEST_CASE("A stroke along the gradient faces its painting view, and a dab is a square", "[render][gltf]") {
  // A hair growing straight out of the sphere at +z, painted from the side (+x).
  RenderStroke hair;
  for (int i = 0; i < 4; ++i) {
    hair.pointsWorld.push_back(Vec3(0, 0, 1.0 + 0.1 * i));
    hair.raysWorld.push_back(Vec3(-1, 0, 0));
    hair.widthWorld.push_back(0.01);
    hair.pressure.push_back(1.0);
  }
  std::vector<Vec3> gradients(4, Vec3(0, 0, 1));
  RibbonMesh mesh;
  appendStrokeRibbon(hair, gradients, mesh);
  REQUIRE(mesh.positionsWorld.size() == 8);
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec3 across = (mesh.positionsWorld[2 * i] - mesh.positionsWorld[2 * i + 1]).normalized();
    CHECK(std::abs(across.dot(Vec3(1, 0, 0))) < 1e-12);  // across the painting ray
    CHECK(std::abs(across.dot(Vec3(0, 0, 1))) < 1e-12);  // and the hair
    CHECK(std::abs(mesh.normalsWorld[2 * i].dot(Vec3(1, 0, 0))) == Approx(1.0));
  }

  RenderStroke dab;
  dab.pointsWorld = {Vec3(0, 1, 0)};
  dab.raysWorld = {Vec3(0, -1, 0)};
  dab.widthWorld = {0.2};
  dab.pressure = {1.0};
  RibbonMesh square;
  appendStrokeRibbon(dab, {Vec3(0, 2, 0)}, square);
  REQUIRE(square.positionsWorld.size() == 4);
  REQUIRE(square.triangles.size() == 2);
  for (const Vec3& v : square.positionsWorld) {
    CHECK(v.y() == Approx(1.0));                                          // on the tangent plane
    CHECK((v - dab.pointsWorld[0]).norm() == Approx(0.1 * std::sqrt(2.0)));  // a corner of the 0.2 square
  }
  RibbonMesh none;
  appendStrokeRibbon(RenderStroke{}, {}, none);
  CHECK(none.positionsWorld.empty());
}
