#include <catch2/catch.hpp>
#include <random>

#include "analytic_sphere_field.h"
#include "embed/stroke_energy.h"
#include "embed_fixtures.h"

using namespace overcoat;

namespace {

// A problem over `count` rays of a curved 2D stroke across the sphere and beyond.
StrokeProblem curvedProblem(const Camera& camera, int count, EnergyWeights weights, bool fixedPoint, double L) {
  StrokeProblem p;
  for (int i = 0; i < count; ++i) {
    const double u = static_cast<double>(i) / (count - 1);
    p.rays.push_back(camera.rayThrough(Vec2(250.0 + 200.0 * u, 200.0 + 60.0 * std::sin(3.0 * u))));
    p.targetLevels.push_back(0.1 + 0.05 * u);
    p.levelWeights.push_back(i % 3 == 0 ? 1.0 : 0.5);
  }
  p.weights = weights;
  if (fixedPoint) p.fixedPointWorld = Vec3(-0.4, 0.3, 1.6);
  p.lengthScaleWorld = L;
  return p;
}

void checkGradient(const CanvasField& field, const StrokeProblem& problem, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> depth(3.6, 4.4);
  Eigen::VectorXd t(static_cast<Eigen::Index>(problem.size()));
  for (Eigen::Index i = 0; i < t.size(); ++i) t[i] = depth(rng);

  StrokeEnergy energy(field, problem);
  Eigen::VectorXd grad;
  energy.evaluate(t, &grad);
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    Eigen::VectorXd tp = t, tm = t;
    tp[i] += h;
    tm[i] -= h;
    const double fd = (energy.evaluate(tp, nullptr) - energy.evaluate(tm, nullptr)) / (2.0 * h);
    INFO("point " << i << " analytic " << grad[i] << " finite difference " << fd);
    CHECK(grad[i] == Approx(fd).epsilon(1e-5).margin(1e-8));
  }
}

}  // namespace

TEST_CASE("energy gradient matches finite differences (analytic sphere)", "[embed][energy]") {
  const test::AnalyticSphereField field(Vec3::Zero(), 1.0);
  const Camera camera = test::frontCamera();
  for (const double L : {1.0, 2.5}) {
    SECTION("level set weights, L = " + std::to_string(L)) {
      checkGradient(field, curvedProblem(camera, 12, {1.0, 0.1, 0.0}, false, L), 1);
    }
    SECTION("hair weights with a fixed point, L = " + std::to_string(L)) {
      checkGradient(field, curvedProblem(camera, 12, {1.0, 1.0, 0.05}, true, L), 2);
    }
    SECTION("all terms weighted, L = " + std::to_string(L)) {
      checkGradient(field, curvedProblem(camera, 7, {0.7, 2.0, 0.3}, true, L), 3);
    }
  }
}

TEST_CASE("energy gradient matches finite differences (sculpted proxy mesh)", "[embed][energy]") {
  ProxyField field(test::loadTestMesh("sphere.obj"));
  SculptStroke bump;
  bump.pointsWorld = {Vec3(0.0, 0.3, 0.95), Vec3(0.3, 0.3, 0.9)};
  bump.radius = 0.4;
  bump.amplitude = 0.1;
  field.addSculpt(bump);
  checkGradient(field, curvedProblem(test::frontCamera(), 10, {1.0, 0.1, 0.05}, true, 1.0), 4);
}

TEST_CASE("energy terms follow eqs. 1-3", "[embed][energy]") {
  const test::AnalyticSphereField field(Vec3::Zero(), 1.0);
  // Three collinear points along x at z = 2 seen by parallel rays: no bend, known lengths.
  StrokeProblem p;
  for (const double x : {0.0, 1.0, 3.0}) p.rays.push_back({Vec3(x, 0.0, 10.0), Vec3(0.0, 0.0, -1.0)});
  p.targetLevels = {0.0, 0.0, 0.0};
  p.levelWeights = {1.0, 1.0, 1.0};
  p.weights = {1.0, 0.1, 0.5};
  p.lengthScaleWorld = 2.0;
  StrokeEnergy energy(field, p);
  Eigen::VectorXd t(3);
  t << 8.0, 8.0, 8.0;
  EnergyTerms terms;
  const double e = energy.evaluate(t, nullptr, &terms);
  const double f0 = 2.0 - 1.0, f1 = std::sqrt(5.0) - 1.0, f2 = std::sqrt(13.0) - 1.0;
  CHECK(terms.level == Approx((f0 * f0 + f1 * f1 + f2 * f2) / 4.0));
  CHECK(terms.angle == Approx(0.0).margin(1e-15));
  CHECK(terms.length == Approx((1.0 + 4.0) / 4.0));
  CHECK(e == Approx(terms.level + 0.5 * terms.length));
  // A bend at the middle point costs (1 - cos)^2.
  t << 8.0, 8.0, 7.0;
  energy.evaluate(t, nullptr, &terms);
  CHECK(terms.angle == Approx(std::pow(1.0 - 2.0 / std::sqrt(5.0), 2)));
}
