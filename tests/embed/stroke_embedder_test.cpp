#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "embed/stroke_embedder.h"
#include "embed_fixtures.h"
#include "util/error.h"

using namespace overcoat;

namespace {

double degrees(double radians) { return radians * 180.0 / M_PI; }

double maxOf(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

// Every embedded point projects onto its 2D position, and every input point is kept.
void checkProjectsBack(const Camera& camera, const ScreenStroke& input, const StrokeEmbedding& e) {
  std::vector<bool> seen(input.sPixels.size(), false);
  for (const EmbeddedStroke& piece : e.pieces) {
    REQUIRE(piece.pointsWorld.size() == piece.sPixels.size());
    for (std::size_t i = 0; i < piece.size(); ++i) {
      const Vec2 back = camera.project(piece.pointsWorld[i]);
      CHECK((back - piece.sPixels[i]).norm() < 1e-6);
      if (piece.inputIndex[i] >= 0) {
        const auto k = static_cast<std::size_t>(piece.inputIndex[i]);
        CHECK((piece.sPixels[i] - input.sPixels[k]).norm() == 0.0);
        seen[k] = true;
      }
    }
  }
  for (std::size_t k = 0; k < seen.size(); ++k) CHECK(seen[k]);
}

}  // namespace

TEST_CASE("embedded points project back to the input", "[embed][embedder]") {
  const ProxyField field(test::loadTestMesh("sphere.obj"));
  const StrokeEmbedder embedder(field);
  const ScreenStroke arc = test::arcStroke(Vec2(320.0, 240.0), 90.0, 0.2, 2.6, 30);
  for (const Camera& camera : {test::frontCamera(), test::orthoCamera()}) {
    for (const EmbedTool tool : {EmbedTool::LevelSet, EmbedTool::Hair, EmbedTool::Feather}) {
      ToolSettings settings;
      settings.tool = tool;
      settings.level = 0.0;
      settings.endLevel = 0.3;
      INFO(toolName(tool) << " " << projectionName(camera.projection));
      const StrokeEmbedding e = embedder.embed(camera, arc, settings);
      checkProjectsBack(camera, arc, e);
      for (const EmbeddedStroke& piece : e.pieces)
        for (std::size_t i = 0; i < piece.size(); ++i) {
          CHECK(piece.widthWorld[i] == Approx(arc.widthPixels * piece.pressure[i] *
                                              camera.worldPerPixel(piece.pointsWorld[i])));
          CHECK(piece.problem.rays[i].direction.norm() == Approx(1.0));
        }
    }
  }
}

TEST_CASE("level-set points lie on their level", "[embed][embedder]") {
  const ProxyField field(test::loadTestMesh("sphere.obj"));
  const StrokeEmbedder embedder(field);
  const Camera camera = test::frontCamera();
  for (const double level : {0.0, 0.2, -0.3}) {
    ToolSettings settings;
    settings.level = level;
    const StrokeEmbedding e = embedder.embed(camera, test::arcStroke(Vec2(330.0, 230.0), 70.0, -0.5, 3.0, 40), settings);
    REQUIRE(e.pieces.size() == 1);
    REQUIRE(e.anyHit);
    CHECK(e.pieces[0].fallbacks.empty());
    double worst = 0.0;
    for (const Vec3& p : e.pieces[0].pointsWorld) worst = std::max(worst, std::abs(field.sample(p).value - level));
    INFO("level " << level << ": worst |f - l| " << worst << ", " << e.pieces[0].optimization.iterations
                  << " iterations");
    CHECK(worst < 2e-3);
    // On the front of the sphere: the frontmost crossing.
    for (const Vec3& p : e.pieces[0].pointsWorld) CHECK(p.z() > 0.0);
  }
}

TEST_CASE("a stroke past a sphere's silhouette turns smoothly where direct projection makes a corner",
          "[embed][embedder][silhouette]") {
  const ProxyField field(test::loadTestMesh("sphere.obj"));
  const Camera camera = test::frontCamera();
  // From inside the sphere's image (radius about 135 px) well past its silhouette.
  const ScreenStroke stroke = test::lineStroke(Vec2(320.0, 240.0), Vec2(600.0, 240.0), 40);
  ToolSettings settings;

  StrokeEmbedderOptions directOptions;
  directOptions.optimizer.maxIterations = 0;  // no optimisation: the initial (direct) projection
  StrokeEmbedderOptions smoothOptions;
  const StrokeEmbedding direct = StrokeEmbedder(field, directOptions).embed(camera, stroke, settings);
  const StrokeEmbedding smooth = StrokeEmbedder(field, smoothOptions).embed(camera, stroke, settings);
  REQUIRE(direct.pieces.size() == 1);
  REQUIRE(smooth.pieces.size() == 1);
  CHECK(!smooth.pieces[0].fallbacks.empty());  // the rays past the silhouette miss level 0
  const double directCorner = degrees(maxOf(test::turningAngles(direct.pieces[0].pointsWorld)));
  const double smoothCorner = degrees(maxOf(test::turningAngles(smooth.pieces[0].pointsWorld)));
  INFO("largest turn: direct " << directCorner << " deg, embedded " << smoothCorner << " deg");
  CHECK(directCorner > 45.0);
  CHECK(smoothCorner < 20.0);
  CHECK(smoothCorner < 0.4 * directCorner);
  // Inside the silhouette it still sits on the sphere.
  CHECK(std::abs(field.sample(smooth.pieces[0].pointsWorld.front()).value) < 1e-3);
}

TEST_CASE("a stroke across a near sphere onto a far sphere splits in two", "[embed][embedder][contour]") {
  const ProxyField field(test::nearAndFarSpheres());
  const Camera camera = test::frontCamera(6.0);
  const Vec2 centre = camera.project(Vec3(0.0, 0.0, 1.5));
  // From the near sphere's centre, rightwards across its silhouette (about 74 px out) onto
  // the far sphere (whose image radius is about 134 px).
  const ScreenStroke stroke = test::lineStroke(centre, centre + Vec2(120.0, 0.0), 25);
  const StrokeEmbedding e = StrokeEmbedder(field).embed(camera, stroke, ToolSettings{});
  REQUIRE(e.pieces.size() == 2);
  CHECK(e.splits == 1);
  checkProjectsBack(camera, stroke, e);
  for (const Vec3& p : e.pieces[0].pointsWorld) CHECK((p - Vec3(0.0, 0.0, 1.5)).norm() == Approx(0.5).margin(0.01));
  for (const Vec3& p : e.pieces[1].pointsWorld) CHECK((p - Vec3(0.0, 0.0, -1.5)).norm() == Approx(1.5).margin(0.015));
  for (const EmbeddedStroke& piece : e.pieces) CHECK(piece.fallbacks.empty());
  // The cut is at the contour: both sides end within a pixel of each other on the image.
  const Vec2 gap = e.pieces[1].sPixels.front() - e.pieces[0].sPixels.back();
  CHECK(gap.norm() < 1.0);
}

TEST_CASE("hair leaves the surface within 15 degrees of the normal and ends on its end level", "[embed][embedder][hair]") {
  const ProxyField field(test::loadTestMesh("sphere.obj"));
  const Camera camera = test::frontCamera();
  ToolSettings settings;
  settings.tool = EmbedTool::Hair;
  settings.level = 0.0;
  settings.endLevel = 0.3;
  const Vec2 centre(320.0, 240.0);
  for (const double angle : {0.0, 1.0, 2.5}) {
    // From inside the silhouette (0.8 of the sphere's image radius) outwards.
    const Vec2 dir(std::cos(angle), std::sin(angle));
    // The sphere's image has a radius of about 135 px, level 0.3's about 177 px.
    const ScreenStroke hair = test::lineStroke(centre + 110.0 * dir, centre + 165.0 * dir, 16);
    const StrokeEmbedding e = StrokeEmbedder(field).embed(camera, hair, settings);
    REQUIRE(e.pieces.size() == 1);
    const EmbeddedStroke& s = e.pieces[0];
    const FieldSample start = field.sample(s.pointsWorld[0]);
    const Vec3 leave = (s.pointsWorld[1] - s.pointsWorld[0]).normalized();
    const double offNormal = degrees(std::acos(std::clamp(leave.dot(start.gradient.normalized()), -1.0, 1.0)));
    const double endGap = std::abs(field.sample(s.pointsWorld.back()).value - 0.3);
    INFO("angle " << angle << ": leaves " << offNormal << " deg off the normal, end |f - 0.3| = " << endGap
                  << ", start |f| = " << std::abs(start.value));
    CHECK(offNormal < 15.0);
    CHECK(std::abs(start.value) < 1.2e-2);  // the length term pulls the end points slightly (paper weights)
    CHECK(endGap < 5e-3);
  }
}

TEST_CASE("feather leaves the surface tangentially", "[embed][embedder][feather]") {
  const ProxyField field(test::loadTestMesh("sphere.obj"));
  const Camera camera = test::frontCamera();
  ToolSettings settings;
  settings.tool = EmbedTool::Feather;
  settings.level = 0.0;
  settings.endLevel = 0.3;
  const Vec2 centre(320.0, 240.0);
  for (const double angle : {0.0, 1.0, 2.5}) {
    const Vec2 dir(std::cos(angle), std::sin(angle));
    const ScreenStroke feather = test::lineStroke(centre + 60.0 * dir, centre + 165.0 * dir, 16);
    const StrokeEmbedding e = StrokeEmbedder(field).embed(camera, feather, settings);
    REQUIRE(e.pieces.size() == 1);
    const EmbeddedStroke& s = e.pieces[0];
    const Vec3 n = field.sample(s.pointsWorld[0]).gradient.normalized();
    const Vec3 leave = (s.pointsWorld[1] - s.pointsWorld[0]).normalized();
    const double fromTangent = degrees(std::asin(std::abs(leave.dot(n))));
    const double endGap = std::abs(field.sample(s.pointsWorld.back()).value - 0.3);
    INFO("angle " << angle << ": leaves " << fromTangent << " deg off the tangent plane, end |f - 0.3| = " << endGap);
    CHECK(fromTangent < 15.0);
    CHECK(endGap < 5e-3);
  }
}

TEST_CASE("level jitter is reproducible from its seed", "[embed][embedder][jitter]") {
  const ProxyField field(test::loadTestMesh("sphere.obj"));
  const StrokeEmbedder embedder(field);
  const Camera camera = test::frontCamera();
  const ScreenStroke stroke = test::arcStroke(Vec2(320.0, 240.0), 80.0, 0.0, 2.0, 20);
  for (const JitterPer per : {JitterPer::Stroke, JitterPer::Point}) {
    ToolSettings a;
    a.level = 0.1;
    a.jitter = {0.05, per, 1234};
    ToolSettings b = a;
    b.jitter.seed = 99;
    const StrokeEmbedding e1 = embedder.embed(camera, stroke, a);
    const StrokeEmbedding e2 = embedder.embed(camera, stroke, a);
    const StrokeEmbedding e3 = embedder.embed(camera, stroke, b);
    REQUIRE(e1.pieces.size() == 1);
    CHECK(e1.pieces[0].pointsWorld == e2.pieces[0].pointsWorld);
    CHECK(e1.pieces[0].problem.targetLevels == e2.pieces[0].problem.targetLevels);
    CHECK(e1.pieces[0].problem.targetLevels != e3.pieces[0].problem.targetLevels);
    const std::vector<double>& levels = e1.pieces[0].problem.targetLevels;
    for (const double l : levels) CHECK(std::abs(l - 0.1) <= 0.05);
    const bool allEqual = std::all_of(levels.begin(), levels.end(), [&](double l) { return l == levels[0]; });
    CHECK(allEqual == (per == JitterPer::Stroke));
  }
  // The offsets themselves: fixed by the standard's mt19937_64 sequence.
  const std::vector<double> o = levelOffsets({1.0, JitterPer::Point, 5489}, 2);
  CHECK(o[0] == Approx(2.0 * (static_cast<double>(14514284786278117030ull >> 11) * 0x1.0p-53) - 1.0));
}

TEST_CASE("jittered points sit on their jittered levels, points refinement inserts too", "[embed][embedder][jitter]") {
  const ProxyField field(test::nearAndFarSpheres());
  const StrokeEmbedder embedder(field);
  const Camera camera = test::frontCamera(6.0);
  const Vec2 centre = camera.project(Vec3(0.0, 0.0, 1.5));
  // Across the near sphere's silhouette onto the far sphere (as the contour test above):
  // refinement inserts points where the depth jumps, to cut the stroke at the contour.
  const ScreenStroke stroke = test::lineStroke(centre, centre + Vec2(120.0, 0.0), 25);
  for (const JitterPer per : {JitterPer::Stroke, JitterPer::Point}) {
    INFO("per " << jitterPerName(per));
    ToolSettings tool;
    tool.level = 0.1;
    tool.jitter = {0.05, per, 1234};
    const std::vector<double> offsets = levelOffsets(tool.jitter, stroke.sPixels.size());
    const StrokeEmbedding e = embedder.embed(camera, stroke, tool);
    std::vector<Vec2> sPixels;
    std::vector<double> targets, fields;
    std::vector<long> inputs;
    std::size_t inserted = 0;
    for (const EmbeddedStroke& piece : e.pieces) {
      CHECK(piece.fallbacks.empty());
      inserted += piece.insertedPoints;
      for (std::size_t i = 0; i < piece.size(); ++i) {
        sPixels.push_back(piece.sPixels[i]);
        targets.push_back(piece.problem.targetLevels[i]);
        fields.push_back(field.sample(piece.pointsWorld[i]).value);
        inputs.push_back(piece.inputIndex[i]);
      }
    }
    REQUIRE(inserted >= 5);  // measured: 12 (stroke), 35 (point)
    REQUIRE(inputs.front() == 0);
    REQUIRE(inputs.back() == static_cast<long>(stroke.sPixels.size()) - 1);
    double worstOnLevel = 0.0, furthestFromBase = 0.0;
    long previousInput = -1;
    std::size_t previousAt = 0;
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      INFO("point " << k << " (input " << inputs[k] << ") at " << sPixels[k].transpose() << ": level " << targets[k]
                    << ", f " << fields[k]);
      // Each point's level: an input point's is its own offset; an inserted point's
      // (bisected in 2D along with its offset) is the offsets of the input points around it,
      // interpolated by where it lies on the 2D segment between them.
      double expected = 0.0;
      if (inputs[k] >= 0) {
        expected = tool.level + offsets[static_cast<std::size_t>(inputs[k])];
        previousInput = inputs[k];
        previousAt = k;
      } else {
        std::size_t next = k;
        while (inputs[next] < 0) ++next;
        REQUIRE(inputs[next] == previousInput + 1);
        const Vec2 a = sPixels[previousAt], b = sPixels[next];
        const double u = (sPixels[k] - a).norm() / (b - a).norm();
        expected = tool.level + (1.0 - u) * offsets[static_cast<std::size_t>(previousInput)] +
                   u * offsets[static_cast<std::size_t>(inputs[next])];
      }
      CHECK(targets[k] == Approx(expected).margin(1e-12));  // measured: 3e-17
      worstOnLevel = std::max(worstOnLevel, std::abs(fields[k] - targets[k]));
      furthestFromBase = std::max(furthestFromBase, std::abs(fields[k] - tool.level));
      if (per == JitterPer::Stroke) {
        // One level for the whole stroke: every point on it, as without jitter
        // (measured: 1.6e-3 at worst, beside the contour).
        CHECK(std::abs(fields[k] - targets[k]) < 3e-3);
      } else {
        // A level per point: the angle and length terms do not let neighbours 5 px apart
        // sit 0.1 apart in depth, so the points follow the jittered levels' local mean
        // (measured: up to 0.053 off their own level, all of the amount) and stay within
        // the band the jitter spans.
        CHECK(std::abs(fields[k] - tool.level) <= tool.jitter.amount + 3e-3);
      }
    }
    INFO("worst |f - level| " << worstOnLevel << ", furthest from 0.1: " << furthestFromBase);
    CHECK(furthestFromBase > 0.01);  // the jitter moved the points off level 0.1 (measured 0.045, 0.047)
    // The stroke's last point is held by nothing but its level: it is on it.
    CHECK(std::abs(fields.back() - targets.back()) < 2e-5);  // measured: 1.5e-7, 6.1e-6
  }
}

TEST_CASE("orthographic views embed all three tools: on the level, off the normal, tangent", "[embed][embedder][ortho]") {
  const ProxyField field(test::loadTestMesh("sphere.obj"));
  const StrokeEmbedder embedder(field);
  const Camera camera = test::orthoCamera(3.0);  // 160 px per world unit: the sphere's image radius
  const Vec2 centre(320.0, 240.0);
  const double pxPerUnit = camera.heightPixels / camera.orthoHeight;

  // Level set: on the level, on the front (the frontmost crossing along parallel rays).
  for (const double level : {0.0, 0.2}) {
    ToolSettings settings;
    settings.level = level;
    const StrokeEmbedding e = embedder.embed(camera, test::arcStroke(centre, 110.0, -0.5, 3.0, 40), settings);
    REQUIRE(e.pieces.size() == 1);
    CHECK(e.pieces[0].fallbacks.empty());
    double worst = 0.0;
    for (const Vec3& p : e.pieces[0].pointsWorld) {
      worst = std::max(worst, std::abs(field.sample(p).value - level));
      CHECK(p.z() > 0.0);
    }
    INFO("level " << level << ": worst |f - l| " << worst);
    CHECK(worst < 2e-3);  // as in perspective (measured 7.8e-4, 6.0e-4)
  }

  // Hair and feather from inside the silhouette (0.8 of the radius) to past level 0.3's.
  for (const EmbedTool tool : {EmbedTool::Hair, EmbedTool::Feather}) {
    ToolSettings settings;
    settings.tool = tool;
    settings.level = 0.0;
    settings.endLevel = 0.3;
    for (const double angle : {0.0, 2.0}) {
      INFO(toolName(tool) << " at angle " << angle);
      const Vec2 dir(std::cos(angle), std::sin(angle));
      const double from = tool == EmbedTool::Hair ? 0.8 : 0.45;
      const ScreenStroke stroke =
          test::lineStroke(centre + from * pxPerUnit * dir, centre + 1.22 * pxPerUnit * dir, 16);
      const StrokeEmbedding e = embedder.embed(camera, stroke, settings);
      REQUIRE(e.pieces.size() == 1);
      const EmbeddedStroke& s = e.pieces[0];
      const Vec3 n = field.sample(s.pointsWorld[0]).gradient.normalized();
      const Vec3 leave = (s.pointsWorld[1] - s.pointsWorld[0]).normalized();
      const double offNormal = degrees(std::acos(std::clamp(leave.dot(n), -1.0, 1.0)));
      const double offTangent = degrees(std::asin(std::min(std::abs(leave.dot(n)), 1.0)));
      const double endGap = std::abs(field.sample(s.pointsWorld.back()).value - 0.3);
      INFO("leaves " << offNormal << " deg off the normal, end |f - 0.3| " << endGap);
      // The perspective tests' 15 degrees (measured: hair 8.8 to 8.9 off the normal,
      // feather 1.2 to 1.5 off the tangent plane).
      if (tool == EmbedTool::Hair)
        CHECK(offNormal < 15.0);
      else
        CHECK(offTangent < 15.0);
      // Measured 0.0042 to 0.0065: the end point sits a little further off its level than
      // in perspective (0.0019 to 0.0035 in the tests above), still within 1% of the radius.
      CHECK(endGap < 1e-2);
      checkProjectsBack(camera, stroke, e);
    }
  }
}

TEST_CASE("an open proxy: its hole is closed where the winding number crosses one half", "[embed][embedder][open]") {
  // sphere_open.obj: the icosphere without its first 10 triangles. Its sign comes from the
  // winding number, so the canvas closes the hole along the surface w = 1/2: a stroke drawn
  // across the hole stays on the front, in one piece, as on a closed sphere, and never drops
  // through to the far wall's inside.
  const TriangleMesh mesh = test::loadTestMesh("sphere_open.obj");
  const auto [rim, rimEdges] = test::boundaryEdgeCentre(mesh);
  REQUIRE(rimEdges > 0);
  const Vec3 holeDir = rim.normalized();
  const double rimDepth = rim.dot(holeDir);  // the rim's plane along holeDir
  const ProxyField field(mesh);
  REQUIRE(field.meshDistance().sign().method == SignMethod::WindingNumber);

  Camera camera = test::frontCamera();
  camera.eye = 5.0 * holeDir;
  camera.up = std::abs(holeDir.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  const Vec2 hole = camera.project(holeDir);
  // Across the hole (about 60 px wide here) and out past the silhouette on both sides.
  const ScreenStroke stroke = test::lineStroke(hole - Vec2(150.0, 0.0), hole + Vec2(150.0, 0.0), 30);
  const StrokeEmbedding e = StrokeEmbedder(field).embed(camera, stroke, ToolSettings{});
  checkProjectsBack(camera, stroke, e);

  // Which rays pass through the hole: their first hit on the mesh, brute force
  // (Moeller-Trumbore), is on the far wall.
  const auto firstHit = [&](const Ray& ray, Vec3& hit) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : mesh.triangles) {
      const Vec3 a = mesh.vertices[t[0]], e1 = mesh.vertices[t[1]] - a, e2 = mesh.vertices[t[2]] - a;
      const Vec3 q = ray.direction.cross(e2);
      const double det = e1.dot(q);
      if (std::abs(det) < 1e-14) continue;
      const Vec3 s = ray.origin - a;
      const double u = s.dot(q) / det, v = ray.direction.dot(s.cross(e1)) / det, tHit = e2.dot(s.cross(e1)) / det;
      if (u >= 0.0 && v >= 0.0 && u + v <= 1.0 && tHit > 0.0 && tHit < best) best = tHit;
    }
    if (!std::isfinite(best)) return false;
    hit = ray.at(best);
    return true;
  };
  std::size_t throughHole = 0, onFront = 0, misses = 0;
  std::set<std::size_t> piecesThroughHole;
  double worst = 0.0;
  for (const EmbeddedStroke& piece : e.pieces) {
    std::vector<bool> isFallback(piece.size(), false);
    for (const DepthFallback& f : piece.fallbacks) isFallback[f.point] = true;
    for (std::size_t i = 0; i < piece.size(); ++i) {
      const Vec3& p = piece.pointsWorld[i];
      REQUIRE(p.allFinite());
      Vec3 hit;
      const bool hits = firstHit(piece.problem.rays[i], hit);
      INFO("piece " << piece.piece << " point " << i << " at " << p.transpose() << ", fallback " << isFallback[i]);
      if (!hits) {
        ++misses;
        CHECK(isFallback[i]);  // past the silhouette: no level 0 on that ray
        continue;
      }
      CHECK(!isFallback[i]);
      worst = std::max(worst, std::abs(field.sample(p).value));
      CHECK(std::abs(field.sample(p).value) < 5e-3);
      // Every point stays on the front: through the hole, on the cap near the rim's plane.
      CHECK(p.dot(holeDir) > 0.0);
      if (hit.dot(holeDir) < 0.0) {
        ++throughHole;
        piecesThroughHole.insert(piece.piece);
        CHECK(p.dot(holeDir) > rimDepth - 0.1);
      } else {
        ++onFront;
      }
    }
  }
  INFO("through the hole " << throughHole << ", on the front " << onFront << ", misses " << misses << ", worst "
                           << worst << " |f|, " << e.pieces.size() << " pieces");
  CHECK(throughHole >= 3);
  CHECK(onFront >= 10);
  // The cap joins the rim: the points through the hole share a piece with front points.
  REQUIRE(piecesThroughHole.size() == 1);
  std::size_t frontInThatPiece = 0;
  for (const EmbeddedStroke& piece : e.pieces)
    if (piece.piece == *piecesThroughHole.begin())
      for (std::size_t i = 0; i < piece.size(); ++i) {
        Vec3 hit;
        if (firstHit(piece.problem.rays[i], hit) && hit.dot(holeDir) > 0.0) ++frontInThatPiece;
      }
  CHECK(frontInThatPiece >= 4);
}

TEST_CASE("strokes whose rays miss every level get a reported fallback", "[embed][embedder][fallback]") {
  const ProxyField field(test::loadTestMesh("sphere.obj"));
  const Camera camera = test::frontCamera();
  // Far to the left of the sphere's image.
  // Left of the sphere's image (centre (320, 240), radius about 135 px), inside the field's box.
  const ScreenStroke stroke = test::lineStroke(Vec2(160.0, 150.0), Vec2(170.0, 330.0), 12);
  const StrokeEmbedding e = StrokeEmbedder(field).embed(camera, stroke, ToolSettings{});
  CHECK(!e.anyHit);
  REQUIRE(!e.pieces.empty());
  std::size_t points = 0, fallbacks = 0;
  for (const EmbeddedStroke& piece : e.pieces) {
    points += piece.size();
    fallbacks += piece.fallbacks.size();
    for (const DepthFallback& f : piece.fallbacks) CHECK(f.source == DepthSource::ClosestApproach);
    for (const Vec3& p : piece.pointsWorld) CHECK(p.allFinite());
  }
  CHECK(fallbacks == points);
  checkProjectsBack(camera, stroke, e);
  // A ray that misses the field's region entirely: the point goes level with its centre.
  const ScreenStroke away = test::lineStroke(Vec2(0.0, 0.0), Vec2(5.0, 0.0), 2);
  Camera wide = test::frontCamera(5.0, 150.0);
  const StrokeEmbedding a = StrokeEmbedder(field).embed(wide, away, ToolSettings{});
  REQUIRE(!a.pieces.empty());
  CHECK(a.pieces[0].fallbacks.size() == 2);
  CHECK(a.pieces[0].fallbacks[0].source == DepthSource::OutsideField);
}

TEST_CASE("hostile strokes are refused or bounded", "[embed][embedder]") {
  const ProxyField field(test::loadTestMesh("sphere.obj"));
  const StrokeEmbedder embedder(field);
  const Camera camera = test::frontCamera();
  ScreenStroke empty;
  CHECK_THROWS_AS(embedder.embed(camera, empty, ToolSettings{}), ArgumentError);
  ScreenStroke nan = test::lineStroke(Vec2(300.0, 200.0), Vec2(340.0, 200.0), 5);
  nan.sPixels[2].x() = std::nan("");
  CHECK_THROWS_AS(embedder.embed(camera, nan, ToolSettings{}), ArgumentError);
  ScreenStroke mismatched = test::lineStroke(Vec2(300.0, 200.0), Vec2(340.0, 200.0), 5);
  mismatched.pressure.pop_back();
  CHECK_THROWS_AS(embedder.embed(camera, mismatched, ToolSettings{}), ArgumentError);

  // One point; repeated points; a zig-zag over the silhouette that asks for endless refinement.
  for (const EmbedTool tool : {EmbedTool::LevelSet, EmbedTool::Hair, EmbedTool::Feather}) {
    ToolSettings settings;
    settings.tool = tool;
    settings.endLevel = 0.2;
    const StrokeEmbedding one = embedder.embed(camera, test::lineStroke(Vec2(320.0, 240.0), Vec2(0.0, 0.0), 1), settings);
    REQUIRE(one.pieces.size() == 1);
    CHECK(std::abs(field.sample(one.pieces[0].pointsWorld[0]).value) < 1e-3);
    ScreenStroke same = test::lineStroke(Vec2(320.0, 240.0), Vec2(320.0, 240.0), 6);
    const StrokeEmbedding repeated = embedder.embed(camera, same, settings);
    for (const EmbeddedStroke& piece : repeated.pieces)
      for (const Vec3& p : piece.pointsWorld) CHECK(p.allFinite());
  }
  ScreenStroke zigzag;
  zigzag.widthPixels = 3.0;
  for (int i = 0; i < 400; ++i) {
    zigzag.sPixels.push_back(Vec2(i % 2 == 0 ? 100.0 : 600.0, 40.0 + i));
    zigzag.pressure.push_back(1.0);
  }
  StrokeEmbedderOptions capped;
  capped.refinement.maxPoints = 2000;
  const StrokeEmbedding z = StrokeEmbedder(field, capped).embed(camera, zigzag, ToolSettings{});
  std::size_t total = 0;
  for (const EmbeddedStroke& piece : z.pieces) total += piece.size();
  CHECK(total <= 2000);
  CHECK(total >= 400);
}
