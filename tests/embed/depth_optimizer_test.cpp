#include <catch2/catch.hpp>

#include "embed/depth_optimizer.h"
#include "embed/stroke_embedder.h"
#include "embed_fixtures.h"

using namespace overcoat;

namespace {

// The unit sphere's field, counting the queries at points that are not finite.
class NonFiniteQueryCounter final : public CanvasField {
 public:
  explicit NonFiniteQueryCounter(const ProxyField& field) : field_(field) {}
  FieldSample sample(const Vec3& p, FieldQueryHint* hint) const override {
    if (!p.allFinite()) ++nonFinite;
    return field_.sample(p, hint);
  }
  double levelDistanceBound(const Vec3& p, double level, const FieldSample& s) const override {
    return field_.levelDistanceBound(p, level, s);
  }
  Aabb bounds() const override { return field_.bounds(); }
  mutable int nonFinite = 0;

 private:
  const ProxyField& field_;
};

// A 100-point hair from inside the unit sphere's silhouette outwards, embedded once with a
// plain optimisation (to get its problem and starting depths).
EmbeddedStroke longHair(const ProxyField& field, EmbedTool tool) {
  ToolSettings settings;
  settings.tool = tool;
  settings.endLevel = 0.3;
  const Vec2 centre(320.0, 240.0), dir(0.6, 0.8);
  const ScreenStroke hair = test::lineStroke(centre + 110.0 * dir, centre + 170.0 * dir, 100);
  StrokeEmbedderOptions options;
  options.optimizer.maxIterations = 0;  // keep the initial depths
  StrokeEmbedding e = StrokeEmbedder(field, options).embed(test::frontCamera(), hair, settings);
  REQUIRE(e.pieces.size() == 1);
  return e.pieces[0];
}

}  // namespace

TEST_CASE("coarse to fine reaches a lower energy than the plain solve at the same iteration cap", "[embed][optimizer]") {
  const ProxyField field(test::loadTestMesh("sphere.obj"));
  for (const EmbedTool tool : {EmbedTool::Hair, EmbedTool::Feather}) {
    const EmbeddedStroke hair = longHair(field, tool);
    DepthOptimizerOptions options;
    options.maxIterations = 100;
    std::vector<double> plainT = hair.tRay, coarseT = hair.tRay;
    const DepthOptimizerResult plain = optimizeDepths(field, hair.problem, plainT, options);
    const DepthOptimizerResult c2f = optimizeDepthsCoarseToFine(field, hair.problem, coarseT, options);
    INFO("tool " << static_cast<int>(tool) << ": plain E " << plain.final.total << " in " << plain.iterations
                 << " iterations, coarse to fine E " << c2f.final.total << " in " << c2f.iterations);
    CHECK(c2f.final.total <= plain.final.total);
    // Both start from the same depths, so the initial energy is the same (coarse to fine
    // reports the energy at the depths it was given, not at its fine level's start).
    CHECK(c2f.initial.total == plain.initial.total);
    CHECK(c2f.initial.level == plain.initial.level);
    // The coarse levels' iterations are counted too: more than the fine level's own. The
    // fine level alone stops at the cap, so a small cap shows it: 100 points are solved at
    // 14, 26 and 51 points first, each up to the cap.
    DepthOptimizerOptions capped = options;
    capped.maxIterations = 5;
    std::vector<double> cappedT = hair.tRay;
    const DepthOptimizerResult few = optimizeDepthsCoarseToFine(field, hair.problem, cappedT, capped);
    INFO("cap 5: " << few.iterations << " iterations in all");
    CHECK(few.iterations > capped.maxIterations);
    CHECK(few.iterations <= 4 * capped.maxIterations);
  }
}

TEST_CASE("short strokes and level-set strokes are optimised directly, bit for bit", "[embed][optimizer]") {
  const ProxyField field(test::loadTestMesh("sphere.obj"));
  EmbeddedStroke hair = longHair(field, EmbedTool::Hair);
  // A level-set problem: every point carries a level weight.
  StrokeProblem levelSet = hair.problem;
  for (double& w : levelSet.levelWeights) w = 1.0;
  std::vector<double> a = hair.tRay, b = hair.tRay;
  optimizeDepths(field, levelSet, a);
  optimizeDepthsCoarseToFine(field, levelSet, b);
  CHECK(a == b);
  // A 10-point hair (below the coarse threshold).
  StrokeProblem shortHair = hair.problem;
  shortHair.rays.resize(10);
  shortHair.targetLevels.resize(10);
  shortHair.levelWeights.resize(10);
  shortHair.levelWeights.back() = 1.0;
  std::vector<double> c(hair.tRay.begin(), hair.tRay.begin() + 10), d = c;
  optimizeDepths(field, shortHair, c);
  optimizeDepthsCoarseToFine(field, shortHair, d);
  CHECK(c == d);
}

TEST_CASE("hair and feather solves converge under the default cap, to depths that do not depend on the start",
          "[embed][optimizer]") {
  // Unconverged solves end wherever the iteration cap finds them, so two fields that differ
  // by a hair's breadth (the cache and the exact field) gave strokes voxels apart.
  const ProxyField field(test::loadTestMesh("sphere.obj"));
  for (const EmbedTool tool : {EmbedTool::Hair, EmbedTool::Feather}) {
    const EmbeddedStroke hair = longHair(field, tool);
    std::vector<double> a = hair.tRay, b = hair.tRay;
    for (std::size_t i = 0; i < b.size(); ++i) b[i] += 1e-4 * std::sin(double(i));  // world units
    const DepthOptimizerResult ra = optimizeDepthsCoarseToFine(field, hair.problem, a);
    const DepthOptimizerResult rb = optimizeDepthsCoarseToFine(field, hair.problem, b);
    INFO("tool " << static_cast<int>(tool) << ": " << ra.iterations << " and " << rb.iterations << " iterations, "
                 << ra.note << " / " << rb.note);
    CHECK(ra.converged);
    CHECK(rb.converged);
    double apart = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
      apart = std::max(apart, (hair.problem.rays[i].at(a[i]) - hair.problem.rays[i].at(b[i])).norm());
    // The sphere's radius is 1: 1e-3 is a quarter of a voxel of its default cache.
    CHECK(apart < 1e-3);
    CHECK(ra.final.total <= ra.initial.total);
  }
}

TEST_CASE("depths stay inside their box where the energy's minimum lies beyond it", "[embed][optimizer]") {
  const ProxyField field(test::loadTestMesh("sphere.obj"));
  StrokeProblem problem;
  const Camera camera = test::frontCamera();
  // Rays through the unit sphere's middle from 5 units away: level 0 is crossed at depths
  // of about 4 and 6, and f is lowest near 5.
  for (int i = 0; i < 6; ++i) {
    problem.rays.push_back(camera.rayThrough(Vec2(300.0 + 8.0 * i, 240.0)));
    problem.targetLevels.push_back(0.0);
    problem.levelWeights.push_back(1.0);
  }
  problem.weights = toolWeights(EmbedTool::LevelSet);
  problem.lengthScaleWorld = 1.0;
  for (const bool nearSide : {true, false}) {
    // A box the level's crossing lies outside: the solve presses against its near or far end.
    problem.tMinRay = nearSide ? 4.3 : 0.5;
    problem.tMaxRay = nearSide ? 5.5 : 3.0;
    std::vector<double> t(problem.size(), nearSide ? 4.6 : 1.0);
    const DepthOptimizerResult r = optimizeDepths(field, problem, t);
    for (const double ti : t) {
      CHECK(ti >= problem.tMinRay);
      CHECK(ti <= problem.tMaxRay);
      // Within a hundredth of the bound the minimum presses against.
      CHECK(std::abs(ti - (nearSide ? problem.tMinRay : problem.tMaxRay)) < 1e-2);
    }
    CHECK(r.final.total <= r.initial.total);
  }
}

TEST_CASE("repeated points never send the field a point that is not finite", "[embed][optimizer]") {
  // Equal rays give a direction of zero curvature; L-BFGS's update then divides by zero and
  // its next step is NaN. Such a step must not reach the field (whose index would cast it).
  const ProxyField sphere(test::loadTestMesh("sphere.obj"));
  const NonFiniteQueryCounter field(sphere);
  const Camera camera = test::frontCamera();
  for (const EmbedTool tool : {EmbedTool::LevelSet, EmbedTool::Hair}) {
    ScreenStroke stroke;
    for (const Vec2& s : {Vec2(300, 240), Vec2(300, 240), Vec2(300, 240), Vec2(310, 244), Vec2(310, 244), Vec2(320, 248)}) {
      stroke.sPixels.push_back(s);
      stroke.pressure.push_back(1.0);
    }
    stroke.widthPixels = 4.0;
    ToolSettings settings;
    settings.tool = tool;
    settings.endLevel = tool == EmbedTool::Hair ? 0.3 : 0.0;
    const StrokeEmbedding e = StrokeEmbedder(field).embed(camera, stroke, settings);
    INFO("tool " << static_cast<int>(tool));
    CHECK(field.nonFinite == 0);
    for (const EmbeddedStroke& piece : e.pieces)
      for (const Vec3& p : piece.pointsWorld) CHECK(p.allFinite());
  }
}
