#include <catch2/catch.hpp>

#include <algorithm>

#include "embed/cached_embedding.h"
#include "embed/patched_cache_field.h"
#include "embed_fixtures.h"

using namespace overcoat;

namespace {

// A bump across the front of the unit sphere, where the arc strokes below pass.
SculptStroke frontBump() {
  SculptStroke bump;
  bump.pointsWorld = {Vec3(-0.2, 0.1, 0.97), Vec3(0.2, 0.15, 0.96)};
  bump.radius = 0.3;
  bump.amplitude = 0.06;
  return bump;
}

}  // namespace

TEST_CASE("exact and cached embedding agree, strokes over tolerance are polished", "[embed][cache]") {
  ProxyField exact(test::loadTestMesh("sphere.obj"));
  exact.addSculpt(frontBump());
  const Camera camera = test::frontCamera();
  const ScreenStroke stroke = test::arcStroke(Vec2(320.0, 240.0), 70.0, -0.3, 3.4, 40);

  for (const double level : {0.0, 0.1}) {
    FieldCache cache(exact);
    cache.setActiveLevels({0.0, level});
    ToolSettings tool;
    tool.level = level;
    StrokeEmbedderOptions options;
    options.lengthScaleWorld = 1.0;
    const StrokeEmbedding onExact = StrokeEmbedder(exact, options).embed(camera, stroke, tool);
    const StrokeEmbedder cachedEmbedder(cache, options);
    StrokeEmbedding onCache = cachedEmbedder.embed(camera, stroke, tool);
    REQUIRE(onExact.pieces.size() == 1);
    REQUIRE(onCache.pieces.size() == 1);
    const CrossCheckResult check = crossCheckAndPolish(cache, cachedEmbedder, camera, onCache.pieces[0]);
    INFO("level " << level << ": cache error " << check.maxErrorVoxels << " voxels (voxel " << cache.voxelSize() << ")");
    // The cache meets its tolerance (0.05 voxel) on this stroke: measured 0.013 (level 0)
    // and 0.020 voxel (level 0.1), so nothing is polished.
    CHECK(check.maxErrorVoxels < cache.toleranceVoxels());
    CHECK(check.polished == (check.maxErrorVoxels > cache.toleranceVoxels()));
    CHECK(cache.stats().voxelsFilled > 0);
    const auto& a = onExact.pieces[0].pointsWorld;
    const auto& b = onCache.pieces[0].pointsWorld;
    REQUIRE(a.size() == b.size());
    // The two embeddings' points: measured 0.0125 and 0.0153 voxel apart at most.
    for (std::size_t i = 0; i < a.size(); ++i) CHECK((a[i] - b[i]).norm() < 0.04 * cache.voxelSize());
    // On the exact field, as the exact embedding's own points are (the level-set test's
    // 2e-3; measured here 9.6e-4 and 1.15e-3: under 2x already).
    for (const Vec3& p : b) CHECK(std::abs(exact.sample(p).value - level) < 2e-3);
  }

  // A tolerance no cache can meet: every stroke is polished, and ends on the exact level.
  FieldCacheOptions strict;
  strict.toleranceVoxels = 1e-9;
  FieldCache cache(exact, strict);
  const StrokeEmbedder embedder(cache);
  StrokeEmbedding e = embedder.embed(camera, stroke, ToolSettings{});
  const CrossCheckResult check = crossCheckAndPolish(cache, embedder, camera, e.pieces[0]);
  CHECK(check.polished);
  CHECK(check.polish.evaluations > 0);
  for (std::size_t i = 0; i < e.pieces[0].size(); ++i)
    CHECK((camera.project(e.pieces[0].pointsWorld[i]) - e.pieces[0].sPixels[i]).norm() < 1e-9);  // measured 5.7e-14 px
  for (const Vec3& p : e.pieces[0].pointsWorld) CHECK(std::abs(exact.sample(p).value) < 2e-3);  // measured 1.05e-3
}

TEST_CASE("a polish goes exact near the points over tolerance only, and wholly when another point ends over it",
          "[embed][cache]") {
  ProxyField exact(test::loadTestMesh("sphere.obj"));
  exact.addSculpt(frontBump());
  const Camera camera = test::frontCamera();
  const ScreenStroke screen = test::arcStroke(Vec2(320.0, 240.0), 70.0, -0.3, 3.4, 40);
  StrokeEmbedderOptions options;
  options.lengthScaleWorld = 1.0;

  // The tolerance at the median of this stroke's own cache errors: about half its points over.
  double median = 0.0;
  {
    FieldCache probe(exact);
    EmbeddedStroke s = StrokeEmbedder(probe, options).embed(camera, screen, ToolSettings{}).pieces.at(0);
    std::vector<double> e = probe.crossCheck(s.pointsWorld);
    std::sort(e.begin(), e.end());
    median = e[e.size() / 2];
  }
  REQUIRE(median > 0.0);
  FieldCacheOptions halfOver;
  halfOver.toleranceVoxels = median;
  FieldCache cache(exact, halfOver);
  const StrokeEmbedder embedder(cache, options);
  EmbeddedStroke stroke = embedder.embed(camera, screen, ToolSettings{}).pieces.at(0);
  const std::vector<double> before = cache.crossCheck(stroke.pointsWorld);
  std::vector<Vec3> over;
  for (std::size_t i = 0; i < before.size(); ++i)
    if (before[i] > median) over.push_back(stroke.pointsWorld[i]);
  REQUIRE(!over.empty());
  REQUIRE(over.size() < stroke.size());
  const CrossCheckResult check = crossCheckAndPolish(cache, embedder, camera, stroke);
  CHECK(check.polished);
  CHECK(check.exactPoints >= over.size());
  REQUIRE(check.exactPoints < stroke.size());  // this stroke's polish stays partial (2 of 40 points exact)
  INFO(check.exactPoints << " of " << stroke.size() << " points exact, " << over.size() << " over the tolerance");
  {
    // Each point ends in a patch (its terms were exact) or within the tolerance.
    const PatchedCacheField patches(cache, over, kPolishPatchRadiusVoxels * cache.voxelSize());
    const std::vector<double> after = cache.crossCheck(stroke.pointsWorld);
    std::size_t inPatches = 0;
    for (std::size_t i = 0; i < stroke.size(); ++i) {
      const bool patched = patches.patched(stroke.pointsWorld[i]);
      inPatches += patched ? 1 : 0;
      CHECK((patched || after[i] <= median));
    }
    CHECK(inPatches == check.exactPoints);
  }
  for (const Vec3& p : stroke.pointsWorld) CHECK(std::abs(exact.sample(p).value) < 2e-3);

  // Patches of no width hold no point once it moves: every polish then goes whole.
  FieldCacheOptions strict;
  strict.toleranceVoxels = 1e-9;
  FieldCache strictCache(exact, strict);
  const StrokeEmbedder strictEmbedder(strictCache, options);
  EmbeddedStroke whole = strictEmbedder.embed(camera, screen, ToolSettings{}).pieces.at(0);
  const CrossCheckResult wholeCheck = crossCheckAndPolish(strictCache, strictEmbedder, camera, whole, 30, 0.0);
  CHECK(wholeCheck.polished);
  CHECK(wholeCheck.exactPoints == whole.size());
  // Its result is the exact polish's from the patched round's end: on the exact level.
  for (const Vec3& p : whole.pointsWorld) CHECK(std::abs(exact.sample(p).value) < 2e-3);
}

TEST_CASE("PatchedCacheField answers exactly within its patches and as the cache elsewhere", "[embed][cache]") {
  ProxyField exact(test::loadTestMesh("sphere.obj"));
  FieldCache cache(exact);
  const double h = cache.voxelSize();
  const Vec3 centre(0.0, 0.0, 1.0);
  const PatchedCacheField patched(cache, {centre}, 2.0 * h);
  for (const Vec3& offset : {Vec3(0, 0, 0), Vec3(1.9 * h, 0, 0), Vec3(0, -1.2 * h, 1.2 * h)}) {
    const Vec3 p = centre + offset;
    CHECK(patched.patched(p));
    CHECK(patched.sample(p).value == exact.sample(p).value);
    CHECK(patched.sample(p).gradient == exact.sample(p).gradient);
  }
  for (const Vec3& offset : {Vec3(2.1 * h, 0, 0), Vec3(0, 0, -3.0 * h)}) {
    const Vec3 p = centre + offset;
    CHECK_FALSE(patched.patched(p));
    CHECK(patched.sample(p).value == cache.sample(p).value);
    CHECK(patched.sample(p).value != exact.sample(p).value);
  }
}
