#include "render_cases.h"

#include <tbb/info.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "geometry/camera.h"
#include "paint/input_script.h"
#include "paint/script_replay.h"
#include "render/gl_context.h"
#include "render/render_scene.h"
#include "render/render_target.h"
#include "render/splat_generator.h"
#include "render/splat_renderer.h"
#include "render/splat_sorter.h"

namespace overcoat::bench {

namespace {

struct Table1Row {
  const char* name;
  int strokes;
  int splats;
  double paperMs;          // the paper's rendering time (GPU, 2011) for a representative 720p view
  bool paintBrushesOnly = false;  // only the paint module's brushes (round, soft, square), no bristle
};

constexpr Table1Row kTable1[] = {
    {"captain_mattis", 5000, 40000, 70.0},   {"cat_and_mouse", 5000, 130000, 200.0},
    {"autumn_tree", 21000, 138000, 270.0},   {"angry_bumble_bee", 20000, 304000, 370.0},
    {"wizard_vs_genie", 24000, 452000, 610.0},
    // The largest scene again with only the brushes the paint module offers today.
    {"wizard_round_only", 24000, 452000, 610.0, true},
};

struct Sphere {
  Vec3 center;
  double radius;
};

// A painting-like scene: strokes on several overlapping spheres (so surfaces overlap in
// depth), short strokes following random directions, brush widths around `diameterPx` at
// paint time with pressure, in paint order. `lengthPx` is each stroke's length on the image.
std::vector<RenderStroke> syntheticPainting(const Camera& camera, int strokes, double lengthPx,
                                            double diameterPx, bool paintBrushesOnly, std::uint32_t seed) {
  const std::vector<Sphere> spheres = {{Vec3(0, 0, 0), 1.3},        {Vec3(-1.6, 0.4, -0.8), 0.9},
                                       {Vec3(1.7, -0.3, -0.5), 1.0}, {Vec3(0.3, 1.2, 0.4), 0.6},
                                       {Vec3(-0.6, -1.1, 0.7), 0.7}};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<RenderStroke> out;
  out.reserve(static_cast<std::size_t>(strokes));
  const auto hit = [](const Sphere& s, const Vec3& o, const Vec3& d, double& t) {
    const Vec3 oc = o - s.center;
    const double b = oc.dot(d), c = oc.squaredNorm() - s.radius * s.radius, disc = b * b - c;
    if (disc < 0.0) return false;
    t = -b - std::sqrt(disc);
    return t > 0.0;
  };
  while (static_cast<int>(out.size()) < strokes) {
    const Sphere& s = spheres[rng() % spheres.size()];
    // Start inside the sphere's image disc.
    const Vec2 c = camera.project(s.center);
    const double rPx = s.radius * camera.pixelsPerWorld(camera.viewDepth(s.center)) * 0.95;
    const double a = 2 * M_PI * u01(rng), r = rPx * std::sqrt(u01(rng)), dir = 2 * M_PI * u01(rng);
    const Eigen::Vector2d start = c + r * Eigen::Vector2d(std::cos(a), std::sin(a));
    const Eigen::Vector2d step = Eigen::Vector2d(std::cos(dir), std::sin(dir)) * (lengthPx / 4.0);
    const double widthPx = diameterPx * (0.5 + u01(rng));
    RenderStroke stroke;
    stroke.seq = static_cast<int>(out.size()) + 1;
    stroke.color = Vec4(u01(rng), u01(rng), u01(rng), 1.0);
    stroke.opacity = 0.6 + 0.4 * u01(rng);
    static constexpr BrushShape kPaintBrushes[3] = {BrushShape::RoundHard, BrushShape::RoundSoft, BrushShape::Square};
    stroke.brush.shape = paintBrushesOnly ? kPaintBrushes[rng() % 3] : static_cast<BrushShape>(rng() % kBrushShapeCount);
    bool ok = true;
    for (int i = 0; i < 5 && ok; ++i) {
      const Eigen::Vector2d px = start + i * step + Eigen::Vector2d(0, 0.15 * lengthPx * std::sin(1.3 * i));
      const Ray ray = camera.rayThrough(px);
      const Vec3 o = ray.origin, d = ray.direction;
      double t = 0.0;
      ok = hit(s, o, d, t);
      if (!ok) break;
      const Vec3 p = o + t * d;
      const double pressure = 0.6 + 0.4 * std::sin(M_PI * i / 4.0);
      stroke.pointsWorld.push_back(p);
      stroke.raysWorld.push_back(d);
      stroke.pressure.push_back(pressure);
      stroke.widthWorld.push_back(widthPx * pressure / camera.pixelsPerWorld(camera.viewDepth(p)));
    }
    if (ok) out.push_back(std::move(stroke));
  }
  return out;
}

// The splat renderer configurations compared: the classic one (one instanced quad per
// splat, masks from the texture array), what profiling led to on llvmpipe with one
// primitive per splat, and the tile compositor (one primitive per 4x4-pixel tile).
struct Config {
  const char* name;
  SplatRendererOptions options;
};

const std::vector<Config>& configs() {
  static const std::vector<Config> all = {
      {"quads+textured", {SplatPrimitive::InstancedQuads, BrushMaskSource::Textured, 128}},
      {"points+textured", {SplatPrimitive::PointSprites, BrushMaskSource::Textured, 128}},
      {"quads+analytic", {SplatPrimitive::InstancedQuads, BrushMaskSource::Analytic, 128}},
      {"points+analytic", {SplatPrimitive::PointSprites, BrushMaskSource::Analytic, 128}},
      {"tiles+analytic", {SplatPrimitive::TileCompositor, BrushMaskSource::Analytic, 128}},
  };
  return all;
}

// The fill baseline's reference: the splats' fragments counted, and full-screen fills timed,
// through the fastest one-primitive-per-splat configuration on llvmpipe (points + analytic
// masks), so that every configuration's draw is compared with the same fill cost of the same
// fragments, as in every earlier run.
constexpr std::size_t kFillReference = 3;

struct SceneResult {
  std::string name;
  std::size_t strokes = 0, splats = 0;
  std::uint64_t fragments = 0;
  bool paperScene = true;           // one of the paper's five rows (not the brush variant)
  RepeatStats generate, sortRadix;  // ms
  double sortStdMs = 0, sortTbbMs = 0, paperMs = 0;
  std::vector<RepeatStats> draw;      // ms, per configuration
  std::vector<RepeatStats> baseline;  // fill baseline ms per configuration, for the same fragment count
  std::vector<double> binMs;          // per configuration: the tile compositor's CPU binning, median ms (0: none)
  std::size_t tileEntries = 0;        // (tile, splat) pairs the tile compositor binned
  std::size_t autoConfig = 0;         // the configuration SplatPrimitive/BrushMaskSource Auto picks
  std::string kind = "synthetic";     // "synthetic" (Table 1's counts) or "demo" (a bundled painting, replayed)
  double meanDiameterPx = 0.0;        // splat diameter on this image, mean over the splats
  double meanSpacing = 0.0;           // splat spacing as a fraction of the diameter, mean over the strokes
  std::uint64_t fillFragments = 0;    // fragments the fill baseline's tiles rasterise
  std::size_t fillDrawCalls = 0;      // draw calls of the fill baseline (auto configuration; 1: one primitive)
  std::size_t drawCalls = 0;          // the same for the splats
};

// The bundled demo paintings (scripts/demo.sh): each input script replayed as `overcoat
// paint` does, drawn from its first camera.
const char* const kDemos[] = {"tree", "creature", "head"};

double ms(double seconds) { return 1e3 * seconds; }

}  // namespace

BenchResults renderCases(const BenchOptions& opts) {
  const int reps = opts.quick ? 1 : 5;
  const int width = opts.quick ? 640 : 1280, height = opts.quick ? 360 : 720;
  // --quick shrinks the image by 2 a side, so the same scenes keep their splat counts but
  // with a quarter of the fragments: a smoke run, not a measurement.
  const double diameter = opts.quick ? 0.5 * opts.brushDiameterPixels : opts.brushDiameterPixels;

  std::unique_ptr<GlContext> context = createHeadlessContext(parseGlBackend(opts.glBackend, "--backend"));
  const GlFunctions& gl = context->gl();
  std::printf("  GL: %s; image %dx%d; brush diameter %.1f px at paint time (uniform 0.5x..1.5x), spacing 0.15 of "
              "the diameter\n",
              context->describe().c_str(), width, height, diameter);

  Camera camera;
  camera.eye = Vec3(0.0, 0.2, 6.0);
  camera.target = Vec3::Zero();
  camera.widthPixels = width;
  camera.heightPixels = height;
  camera.fovYDeg = 40.0;

  RenderTarget target(gl, width, height);
  std::vector<std::unique_ptr<SplatRenderer>> renderers;
  for (const Config& c : configs()) renderers.push_back(std::make_unique<SplatRenderer>(gl, c.options));
  SplatRenderer& reference = *renderers[kFillReference];
  std::size_t autoConfig = 0;
  {
    const SplatRenderer automatic(gl);
    for (std::size_t k = 0; k < configs().size(); ++k)
      if (configs()[k].options.primitive == automatic.primitive() && configs()[k].options.masks == automatic.masks())
        autoConfig = k;
  }
  std::vector<SceneResult> results;
  std::vector<Table1Row> rows(std::begin(kTable1), std::end(kTable1));
  if (opts.quick) rows = {kTable1[0], kTable1[2]};

  // Measures one scene: generate, sort, draw in every configuration, and the fill baseline.
  const auto measure = [&](SceneResult r, const std::vector<RenderStroke>& strokes, const Camera& view,
                           const SplatGeneratorOptions& options) {
    r.strokes = strokes.size();
    r.autoConfig = autoConfig;
    for (const RenderStroke& st : strokes) r.meanSpacing += st.brush.spacing / static_cast<double>(strokes.size());
    // Steady state: the generator and the list keep their storage from frame to frame, as in
    // the app and in turntables (the first frame also pays for fresh memory).
    SplatGenerator generator;
    SplatList splats;
    r.generate = repeatSeconds(1, reps, [&] { generator.generate(strokes, view, options, splats); }).scaled(1e3);
    r.splats = splats.size();
    for (const SplatInstance& sp : splats.splats) r.meanDiameterPx += 2.0 * sp.radiusPixels / double(splats.size());
    std::vector<std::uint32_t> order;
    r.sortStdMs =
        ms(repeatSeconds(1, reps, [&] { order = backToFrontOrder(splats.depthKeys, SplatSortAlgorithm::StdSort); }).median);
    r.sortTbbMs = ms(repeatSeconds(1, reps, [&] {
                       order = backToFrontOrder(splats.depthKeys, SplatSortAlgorithm::TbbParallelSort);
                     }).median);
    r.sortRadix =
        repeatSeconds(1, reps, [&] { order = backToFrontOrder(splats.depthKeys, SplatSortAlgorithm::ParallelRadix); })
            .scaled(1e3);

    reference.setCountFragments(true);
    target.bind();
    reference.draw(splats, order, width, height);
    r.fragments = reference.lastFragmentCount();

    // Fill baseline: the image tiled with big splats, layer over layer, through the same
    // program, primitive and blending (per configuration; the reference's is the one the
    // goal is measured against), timed and scaled to the splats' fragment count. A
    // tile is 2 x kTileRadius pixels a side, within llvmpipe's 255-pixel point size, so
    // point sprites draw it as a point (one draw call), not as the quad that stands in for a
    // point too big (a full-screen splat would be).
    constexpr float kTileRadius = 100.0f;
    const int across = (width + 2 * int(kTileRadius) - 1) / (2 * int(kTileRadius));
    const int down = (height + 2 * int(kTileRadius) - 1) / (2 * int(kTileRadius));
    const std::uint64_t screen = static_cast<std::uint64_t>(width) * height;
    const int layers = static_cast<int>(std::max<std::uint64_t>(1, (r.fragments + screen / 2) / screen));
    std::vector<SplatInstance> fills;
    for (int layer = 0; layer < layers; ++layer)
      for (int j = 0; j < down; ++j)
        for (int i = 0; i < across; ++i) {
          SplatInstance tile;
          tile.xPixels = kTileRadius * float(2 * i + 1);
          tile.yPixels = kTileRadius * float(2 * j + 1);
          tile.radiusPixels = kTileRadius;
          tile.brushLayer = static_cast<std::uint32_t>(BrushShape::RoundSoft);  // as before: a common brush
          for (int k = 0; k < 4; ++k) tile.rgbaPremultiplied[k] = 600;  // faint, so the picture does not saturate
          fills.push_back(tile);
        }
    target.bind();
    reference.drawInstances(fills, width, height);
    r.fillFragments = reference.lastFragmentCount();
    r.fillDrawCalls = reference.lastDrawCalls();
    reference.setCountFragments(false);
    const double fillScale =
        r.fillFragments > 0 ? static_cast<double>(r.fragments) / static_cast<double>(r.fillFragments) : 0.0;

    // Every configuration in turn within each repetition, so that load from elsewhere on the
    // machine hits them alike.
    const std::size_t n = configs().size();
    std::vector<std::vector<double>> drawTimes(n), fillTimes(n), binTimes(n);
    for (int rep = -1; rep < reps; ++rep)  // rep -1: warm-up
      for (std::size_t k = 0; k < n; ++k) {
        target.bind();
        gl.ClearColor(1, 1, 1, 1);
        gl.Clear(GL_COLOR_BUFFER_BIT);
        gl.Finish();
        double t0 = nowSeconds();
        renderers[k]->draw(splats, order, width, height);
        gl.Finish();
        const double drawSeconds = nowSeconds() - t0;
        const double binSeconds = renderers[k]->lastBinSeconds();
        r.tileEntries = std::max(r.tileEntries, renderers[k]->lastTileEntries());
        if (k == autoConfig) r.drawCalls = renderers[k]->lastDrawCalls();
        gl.Clear(GL_COLOR_BUFFER_BIT);
        gl.Finish();
        t0 = nowSeconds();
        renderers[k]->drawInstances(fills, width, height);
        gl.Finish();
        const double fillSeconds = nowSeconds() - t0;
        if (rep < 0) continue;
        drawTimes[k].push_back(ms(drawSeconds));
        fillTimes[k].push_back(ms(fillSeconds) * fillScale);
        binTimes[k].push_back(ms(binSeconds));
      }
    for (std::size_t k = 0; k < n; ++k) {
      r.draw.push_back(statsOf(drawTimes[k]));
      r.baseline.push_back(statsOf(fillTimes[k]));
      r.binMs.push_back(statsOf(binTimes[k]).median);
    }
    results.push_back(r);
  };

  for (const Table1Row& row : rows) {
    // Fit the stroke length so the scene has the row's splat count (within ~1%).
    double lengthPx = 0.15 * diameter * (static_cast<double>(row.splats) / row.strokes - 1.0);
    std::vector<RenderStroke> strokes;
    SplatGeneratorOptions options;
    for (int iteration = 0; iteration < 4; ++iteration) {
      strokes = syntheticPainting(camera, row.strokes, lengthPx, diameter, row.paintBrushesOnly, 1234);
      options.depthOffset = kDefaultDepthOffsetWorld;
      const double count = static_cast<double>(generateSplats(strokes, camera, options).size());
      if (std::abs(count / row.splats - 1.0) < 0.01) break;
      const double perStroke = count / row.strokes, want = static_cast<double>(row.splats) / row.strokes;
      lengthPx *= std::max(want - 1.0, 0.1) / std::max(perStroke - 1.0, 0.1);
    }
    SceneResult r;
    r.name = row.name;
    r.paperMs = row.paperMs;
    r.paperScene = !row.paintBrushesOnly;
    measure(r, strokes, camera, options);
  }

  // The bundled demo paintings, replayed from their input scripts (as scripts/demo.sh does)
  // and drawn from their first camera at this image size, with the brushes they were
  // painted with. Not one of the paper's scenes: not in the sums.
  for (const char* demo : kDemos) {
    const std::string input = std::string(OVERCOAT_DATA_DIR) + "/demos/" + demo + "/input.json";
    const double replayStart = nowSeconds();
    const Painting painting = replayInputScript(loadInputScript(input)).painting;
    const double replaySeconds = nowSeconds() - replayStart;
    const RenderScene scene = renderSceneFromPainting(painting, input);
    if (scene.cameras.empty() || scene.strokes.empty()) continue;
    Camera view = scene.cameras.front().camera;
    view.widthPixels = width;
    view.heightPixels = height;
    SplatGeneratorOptions options;
    options.depthOffset = scene.depthOffsetWorld;
    SceneResult r;
    r.name = std::string("demo_") + demo;
    r.paperScene = false;
    r.kind = "demo";
    std::printf("  demo %s: %zu strokes replayed in %.1f s\n", demo, scene.strokes.size(), replaySeconds);
    measure(r, scene.strokes, view, options);
  }

  std::printf("  draw ms by splat renderer configuration, median / fastest (interleaved); in brackets: median draw "
              "/ the %s fill baseline\n  %-17s",
              configs()[kFillReference].name,
              "scene");
  for (const Config& c : configs()) std::printf(" %26s", c.name);
  std::printf("\n");
  for (const SceneResult& r : results) {
    std::printf("  %-17s", r.name.c_str());
    for (std::size_t k = 0; k < configs().size(); ++k)
      std::printf(" %8.1f / %6.1f (%5.2f)", r.draw[k].median, r.draw[k].min,
                  r.draw[k].median / r.baseline[kFillReference].median);
    std::printf("\n");
  }
  std::printf("  sort of the same keys, ms (median): std::sort | tbb::parallel_sort | parallel radix\n");
  for (const SceneResult& r : results)
    std::printf("  %-17s %8.2f %8.2f %8.2f\n", r.name.c_str(), r.sortStdMs, r.sortTbbMs, r.sortRadix.median);

  const int threads = tbb::info::default_concurrency();
  BenchResults out;
  double totalSum = 0.0, paperSum = 0.0, fillSum = 0.0, drawSum = 0.0, worstShare = 0.0;
  for (const SceneResult& r : results) {
    const RepeatStats& draw = r.draw[r.autoConfig];
    const RepeatStats& fill = r.baseline[kFillReference];
    const double total = r.generate.median + r.sortRadix.median + draw.median;
    // The CPU's part of the frame: generation, sort and (tile compositor) binning, which
    // the draw time includes.
    const double binMs = r.binMs[r.autoConfig];
    const double share = (r.generate.median + r.sortRadix.median + binMs) / total;
    // The frame's spread: generate and sort medians plus the draw's fastest / slowest.
    const RepeatStats frame{total, r.generate.median + r.sortRadix.median + draw.min,
                            r.generate.median + r.sortRadix.median + draw.max, draw.repetitions};
    BenchResult t = timedResult("render.table1." + r.name, frame, "ms", threads);
    if (r.kind == "synthetic") {
      t.peer = "paper's Table 1 time (GPU, 2011; quoted)";
      t.peerValue = r.paperMs;
    }
    nlohmann::json perConfig = nlohmann::json::object();
    for (std::size_t k = 0; k < configs().size(); ++k)
      perConfig[configs()[k].name] = {
          {"draw_ms", r.draw[k].median}, {"fill_ms", r.baseline[k].median}, {"bin_ms", r.binMs[k]}};
    t.extra = {{"strokes", r.strokes},         {"splats", r.splats},
               {"fragments", r.fragments},     {"layers", double(r.fragments) / (double(width) * height)},
               {"generate_ms", r.generate.median}, {"sort_ms", r.sortRadix.median},
               {"draw_ms", draw.median},       {"gen_sort_share", share},
               {"bin_ms", binMs},              {"tile_entries", r.tileEntries},
               {"renderer", configs()[r.autoConfig].name}, {"image", std::to_string(width) + "x" + std::to_string(height)},
               {"paper_scene", r.paperScene},  {"configurations", perConfig},
               {"sort_std_ms", r.sortStdMs},   {"sort_tbb_ms", r.sortTbbMs},
               {"scene", r.kind},              {"splat_diameter_px", r.meanDiameterPx},
               {"splat_spacing", r.meanSpacing}, {"splats_per_centre_point", r.meanSpacing > 0 ? 1.0 / r.meanSpacing : 0.0},
               {"draw_calls", r.drawCalls}};
    out.push_back(t);
    BenchResult f = timedResult("render.fill_baseline." + r.name, fill, "ms", threads);
    f.peer = "splat draw, same fragment count and run";
    f.peerValue = draw.median;
    f.extra = {{"draw_over_fill", draw.median / fill.median}, {"fragments", r.fragments},
               {"fill_fragments", r.fillFragments}, {"fill_draw_calls", r.fillDrawCalls},
               {"fill", "the image tiled with 200-pixel soft round splats, layer over layer, through the fill "
                        "reference's program and primitive"},
               {"fill_reference", configs()[kFillReference].name},
               {"own_fill_ms", r.baseline[r.autoConfig].median},
               {"renderer", configs()[r.autoConfig].name}};
    out.push_back(f);
    if (r.paperScene) {
      totalSum += total;
      paperSum += r.paperMs;
      fillSum += fill.median;
      drawSum += draw.median;
      worstShare = std::max(worstShare, share);
    }
  }
  BenchResult table = plainResult("render.table1", totalSum, "ms");
  table.peer = "paper's Table 1 times summed (GPU, 2011; quoted)";
  table.peerValue = paperSum;
  table.threads = threads;
  table.extra = {{"summed_over", "the paper's scenes measured (--quick: two, at 640x360)"},
                 {"worst_gen_sort_share", worstShare}, {"gl", context->describe()}};
  out.insert(out.begin(), table);
  BenchResult fill = plainResult("render.fill_baseline", fillSum, "ms");
  fill.peer = "splat draw summed over the same scenes";
  fill.peerValue = drawSum;
  fill.threads = threads;
  fill.extra = {{"draw_over_fill", drawSum / fillSum}};
  out.insert(out.begin() + 1, fill);
  return out;
}

}  // namespace overcoat::bench
