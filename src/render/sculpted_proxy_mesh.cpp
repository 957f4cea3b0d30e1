#include "render/sculpted_proxy_mesh.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <Eigen/Geometry>

#include "field/sculpt_index.h"

namespace overcoat {

std::vector<Vec3> vertexNormals(const std::vector<Vec3>& positions,
                                const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  std::vector<Vec3> normals(positions.size(), Vec3::Zero());
  for (const auto& t : triangles) {
    const Vec3 n = (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]);
    const double len = n.norm();
    if (!(len > 0.0)) continue;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e1 = positions[t[(k + 1) % 3]] - positions[t[k]];
      const Vec3 e2 = positions[t[(k + 2) % 3]] - positions[t[k]];
      const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      normals[t[k]] += angle * n / len;
    }
  }
  for (Vec3& n : normals) {
    const double len = n.norm();
    n = len > 0.0 ? Vec3(n / len) : Vec3::UnitZ();
  }
  return normals;
}

namespace {

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

// Moves p along unit n onto f = level, from s = level (a distance field's level-l set lies
// about l along the normal); returns the point and |f - level| there. The root is searched
// on the side the sign of f - level points to (outward from inside, inward from outside),
// in steps of at most maxStep so a vertex cannot jump through the canvas: Newton's step where
// f grows along n, as a distance does, a full step where it falls (sculpts stacked on
// earlier ones raise f's crest above the base surface), until f - level changes sign; then
// the bracket is closed by regula falsi (Illinois), which cannot leave it.
Vec3 rootAlongNormal(const ProxyField& field, const Vec3& p, const Vec3& n, double level, int steps, double maxStep,
                     double& residual) {
  constexpr double kTolerance = 1e-12;
  double a = level;
  FieldSample fa = field.sample(p + a * n);
  double ga = fa.value - level;
  const double side = ga < 0.0 ? 1.0 : -1.0;  // inside the level: out along n; outside: in
  double b = a, gb = ga;
  double best = a, bestResidual = std::abs(ga);  // returned when no sign change is found
  bool bracketed = false;
  for (int k = 0; k < steps && std::abs(ga) > kTolerance; ++k) {
    const double slope = fa.gradient.dot(n);
    double step = side * maxStep;
    if (slope > 0.0) step = std::clamp(-ga / slope, -maxStep, maxStep);  // towards `side`
    b = a + step;
    const FieldSample fb = field.sample(p + b * n);
    gb = fb.value - level;
    if ((gb < 0.0) != (ga < 0.0) || gb == 0.0) {
      bracketed = true;
      break;
    }
    a = b;
    fa = fb;
    ga = gb;
    if (std::abs(ga) < bestResidual) {
      best = a;
      bestResidual = std::abs(ga);
    }
  }
  if (!bracketed) {
    residual = bestResidual;
    return p + best * n;
  }
  // Illinois: an end kept twice in a row has its value halved, so the bracket closes from
  // both sides; the answer is the last point tried, whose value is not scaled.
  int lastKept = 0;
  double s = std::abs(ga) < std::abs(gb) ? a : b;
  double gs = std::min(std::abs(ga), std::abs(gb));
  for (int k = 0; k < 60 && gs > kTolerance && std::abs(b - a) > 1e-14 * (1.0 + std::abs(a)); ++k) {
    s = (a * gb - b * ga) / (gb - ga);
    const double gc = field.sample(p + s * n).value - level;
    gs = std::abs(gc);
    if ((gc < 0.0) == (gb < 0.0)) {
      b = s;
      gb = gc;
      if (lastKept == -1) ga *= 0.5;
      lastKept = -1;
    } else {
      a = s;
      ga = gc;
      if (lastKept == 1) gb *= 0.5;
      lastKept = 1;
    }
  }
  residual = gs;
  return p + s * n;
}

}  // namespace

PreviewMesh sculptedPreviewMesh(const TriangleMesh& base, const ProxyField& field, const SculptedPreviewOptions& options,
                                SculptedPreviewStats* stats) {
  SculptedPreviewStats local;
  PreviewMesh mesh;
  mesh.positionsWorld = base.vertices;
  mesh.triangles = base.triangles;
  const std::vector<SculptStroke>& sculpts = field.sculpts();
  const double level = options.level;
  if (sculpts.empty() && level == 0.0) {
    mesh.normalsWorld = vertexNormals(mesh.positionsWorld, mesh.triangles);
    if (stats) *stats = local;
    return mesh;
  }

  double meanRadius = 0.0;
  for (const SculptStroke& s : sculpts) meanRadius += s.radius / sculpts.size();
  // Which points the sculpts reach, through the same kind of index the field uses.
  SculptIndex index(std::max(2.0 * meanRadius, 1e-9));
  for (std::size_t j = 0; j < sculpts.size(); ++j) index.add(static_cast<std::uint32_t>(j), sculpts[j]);
  // The smallest radius of the sculpts whose support holds p (infinite outside them): a
  // bump is resolved by edges of about its own radius, so small sculpts refine only their
  // own neighbourhood, not every sculpted region.
  struct Reach {
    double minRadius = std::numeric_limits<double>::infinity();
    double amplitudeSum = 0.0;  // a bound on how far these sculpts move the surface here
  };
  const auto reachAt = [&](const Vec3& p) {
    Reach r;
    const SculptIndex::ContributionSink sink = [&](std::uint32_t id, double, const Vec3&) {
      r.minRadius = std::min(r.minRadius, sculpts[id].radius);
      r.amplitudeSum += std::abs(sculpts[id].amplitude);
    };
    if (!sculpts.empty()) index.evaluate(p, sculpts, &sink);
    return r;
  };
  const auto localMinRadius = [&](const Vec3& p) { return reachAt(p).minRadius; };
  // Unsculpted, the level-l set is about l along the normal (the start of the Newton steps),
  // so steps of |l| / 2 suffice there; the sculpts holding a vertex move the surface there by
  // up to the sum of their amplitudes, in steps of half their smallest radius.
  const double levelStep = std::max(0.5 * std::abs(level), 1e-9);
  const auto stepsFor = [&](const Reach& r, double& maxStep) {
    maxStep = std::isfinite(r.minRadius) ? std::max(0.5 * r.minRadius, 1e-9) : levelStep;
    // Capped: a painting's amplitudes are any finite numbers and its radii go down to
    // 1e-12, so the ratio can pass int's range; vertices that need more keep their residual.
    return options.newtonSteps + static_cast<int>(std::min(std::ceil(r.amplitudeSum / maxStep), 4096.0));
  };

  std::vector<Vec3> moved, offset;  // onto the level set; and offset by `level` along the normal
  // localMinRadius at each vertex: finite inside a sculpt's support, where edges are refined
  std::vector<double> radiusAt;
  const auto project = [&]() {
    const std::size_t n = mesh.positionsWorld.size();
    const std::vector<Vec3> normals = vertexNormals(mesh.positionsWorld, mesh.triangles);
    moved = mesh.positionsWorld;
    offset.resize(n);
    radiusAt.assign(n, std::numeric_limits<double>::infinity());
    std::vector<double> residual(n, 0.0);
    std::vector<char> isMoved(n, 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        offset[i] = mesh.positionsWorld[i] + level * normals[i];
        const Reach reach = reachAt(mesh.positionsWorld[i]);
        radiusAt[i] = reach.minRadius;
        if (!std::isfinite(radiusAt[i]) && level == 0.0) continue;  // on the zero level already
        isMoved[i] = 1;
        double maxStep = 0.0;
        const int steps = stepsFor(reach, maxStep);
        moved[i] = rootAlongNormal(field, mesh.positionsWorld[i], normals[i], level, steps, maxStep, residual[i]);
      }
    });
    local.movedVertices = static_cast<std::size_t>(std::count(isMoved.begin(), isMoved.end(), 1));
    local.maxResidual = residual.empty() ? 0.0 : *std::max_element(residual.begin(), residual.end());
  };

  for (int round = 0;; ++round) {
    project();
    // Mark edges to split: stretched by the move, or too long for the bump they lie in.
    std::unordered_map<std::uint64_t, std::uint32_t> split;
    local.maxStretch = 1.0;
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
        const Vec3 mid = 0.5 * (mesh.positionsWorld[a] + mesh.positionsWorld[b]);
        // Outside every support (all three radii infinite): nothing to refine.
        const double radius = std::min({radiusAt[a], radiusAt[b], localMinRadius(mid)});
        if (!std::isfinite(radius)) continue;
        const double maxEdge = options.maxEdgeOverRadius * radius;
        // Stretch against the edge offset to the level unsculpted, so a uniform offset is none.
        const double rest = (offset[b] - offset[a]).norm();
        const double now = (moved[b] - moved[a]).norm();
        if (rest > 0.0) local.maxStretch = std::max(local.maxStretch, now / rest);
        if ((now > options.stretchLimit * rest || now > maxEdge) && rest > 1e-9 * maxEdge)
          split.emplace(edgeKey(a, b), 0u);
      }
    if (split.empty() || round >= options.maxRounds || mesh.triangles.size() * 4 > options.maxTriangles) break;
    ++local.rounds;
    local.splitEdges += split.size();
    for (auto& [key, mid] : split) {
      const auto a = static_cast<std::uint32_t>(key >> 32), b = static_cast<std::uint32_t>(key & 0xFFFFFFFFu);
      mid = static_cast<std::uint32_t>(mesh.positionsWorld.size());
      mesh.positionsWorld.push_back(0.5 * (mesh.positionsWorld[a] + mesh.positionsWorld[b]));
    }
    // Red-green split: 1, 2 or 3 marked edges give 2, 3 or 4 triangles; shared edges are
    // split alike on both sides, so no T-junctions appear.
    std::vector<std::array<std::uint32_t, 3>> next;
    next.reserve(mesh.triangles.size() * 2);
    for (const auto& t : mesh.triangles) {
      std::array<std::int64_t, 3> m;  // midpoint of edge k = (t[k], t[k+1]), or -1
      int marked = 0;
      for (int k = 0; k < 3; ++k) {
        const auto it = split.find(edgeKey(t[k], t[(k + 1) % 3]));
        m[k] = it == split.end() ? std::int64_t{-1} : static_cast<std::int64_t>(it->second);
        marked += m[k] >= 0;
      }
      if (marked == 0) {
        next.push_back(t);
        continue;
      }
      if (marked == 3) {
        const auto m0 = static_cast<std::uint32_t>(m[0]), m1 = static_cast<std::uint32_t>(m[1]),
                   m2 = static_cast<std::uint32_t>(m[2]);
        next.push_back({t[0], m0, m2});
        next.push_back({m0, t[1], m1});
        next.push_back({m2, m1, t[2]});
        next.push_back({m0, m1, m2});
        continue;
      }
      // Rotate so that edge 0 is marked and, with two marked, edge 1 is the other one.
      int r = 0;
      if (marked == 1) {
        while (m[r] < 0) ++r;
      } else {
        while (!(m[r] >= 0 && m[(r + 1) % 3] >= 0)) ++r;
      }
      const std::uint32_t a = t[r], b = t[(r + 1) % 3], c = t[(r + 2) % 3];
      const auto mab = static_cast<std::uint32_t>(m[r]);
      if (marked == 1) {
        next.push_back({a, mab, c});
        next.push_back({mab, b, c});
      } else {
        const auto mbc = static_cast<std::uint32_t>(m[(r + 1) % 3]);
        next.push_back({mab, b, mbc});
        next.push_back({a, mab, mbc});
        next.push_back({a, mbc, c});
      }
    }
    mesh.triangles.swap(next);
  }
  mesh.positionsWorld = moved;
  mesh.normalsWorld = vertexNormals(mesh.positionsWorld, mesh.triangles);
  if (stats) *stats = local;
  return mesh;
}

}  // namespace overcoat
