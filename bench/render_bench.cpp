// Splat renderer benchmark (issue 6, render.table1 / render.fill_baseline of issue 8):
// synthetic paintings with the splat counts of the paper's Table 1 at 1280x720, headless.
// Per scene: splat generation, back-to-front sort (std::sort, tbb::parallel_sort and the
// parallel radix sort side by side) and draw (gather + upload + instanced draw, until
// glFinish returns), next to the paper's GPU times; and a full-screen blended-quad fill
// baseline through the same shader and blending, measured in the same run and scaled to
// the same fragment count. Prints figures; asserts nothing.
//
//   render_bench [--quick] [--backend auto|osmesa|egl] [--diameter PX] [--reps N] [--json OUT.json] [--only SCENE]

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "bench_timer.h"
#include "render/gl_context.h"
#include "render/render_target.h"
#include "render/splat_generator.h"
#include "render/splat_renderer.h"
#include "render/splat_sorter.h"

using namespace overcoat;
using namespace overcoat::bench;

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
std::vector<RenderStroke> syntheticPainting(const RenderCamera& camera, int strokes, double lengthPx,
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
    const Eigen::Vector2d c = camera.project(s.center);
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
      const Vec3 o = camera.rayOrigin(px), d = camera.rayDirection(px);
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
// splat, masks from the texture array) and what profiling led to on llvmpipe.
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
  };
  return all;
}

struct SceneResult {
  std::string name;
  std::size_t strokes = 0, splats = 0;
  std::uint64_t fragments = 0;
  double generateMs = 0, sortStdMs = 0, sortTbbMs = 0, sortRadixMs = 0, paperMs = 0;
  std::vector<double> drawMs;      // per configuration
  std::vector<double> drawMinMs;   // per configuration, fastest repetition
  std::vector<double> baselineMs;  // fill baseline per configuration, for the same fragment count
  std::size_t autoConfig = 0;      // the configuration SplatPrimitive/BrushMaskSource Auto picks
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double ms(double seconds) { return 1e3 * seconds; }

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string backendName = "auto", jsonPath, only;
  double diameterPx = 8.0;
  int reps = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    else if (a == "--backend" && i + 1 < argc) backendName = argv[++i];
    else if (a == "--diameter" && i + 1 < argc) diameterPx = std::stod(argv[++i]);
    else if (a == "--reps" && i + 1 < argc) reps = std::stoi(argv[++i]);
    else if (a == "--json" && i + 1 < argc) jsonPath = argv[++i];
    else if (a == "--only" && i + 1 < argc) only = argv[++i];
    else {
      std::fprintf(stderr, "usage: render_bench [--quick] [--backend auto|osmesa|egl] [--diameter PX] [--reps N] [--json OUT] [--only SCENE]\n");
      return 2;
    }
  }
  if (quick) reps = 1;
  const int width = quick ? 640 : 1280, height = quick ? 360 : 720;
  // --quick shrinks the image by 2 a side, so the same scenes keep their splat counts but
  // with a quarter of the fragments: a smoke run, not a measurement.
  const double diameter = quick ? 0.5 * diameterPx : diameterPx;

  std::unique_ptr<GlContext> context = createHeadlessContext(parseGlBackend(backendName, "--backend"));
  const GlFunctions& gl = context->gl();
  std::printf("# render_bench: %s\n# GL: %s\n# TBB threads: %d; image %dx%d; brush diameter %.1f px at paint time "
              "(uniform 0.5x..1.5x), spacing 0.15 of the diameter; %d repetitions (median) after a warm-up\n",
              machineDescription().c_str(), context->describe().c_str(), tbb::info::default_concurrency(), width, height,
              diameter, reps);

  RenderCamera camera;
  camera.eye = Vec3(0.0, 0.2, 6.0);
  camera.target = Vec3::Zero();
  camera.widthPixels = width;
  camera.heightPixels = height;
  camera.fovYDeg = 40.0;

  RenderTarget target(gl, width, height);
  std::vector<std::unique_ptr<SplatRenderer>> renderers;
  for (const Config& c : configs()) renderers.push_back(std::make_unique<SplatRenderer>(gl, c.options));
  std::size_t autoConfig = 0;
  {
    const SplatRenderer automatic(gl);
    for (std::size_t k = 0; k < configs().size(); ++k)
      if (configs()[k].options.primitive == automatic.primitive() && configs()[k].options.masks == automatic.masks())
        autoConfig = k;
  }
  std::printf("# default (auto) splat renderer here: %s\n", configs()[autoConfig].name);
  std::vector<SceneResult> results;
  std::vector<Table1Row> rows(std::begin(kTable1), std::end(kTable1));
  if (quick) rows = {kTable1[0], kTable1[2]};
  if (!only.empty())
    rows.erase(std::remove_if(rows.begin(), rows.end(),
                              [&](const Table1Row& r) { return std::string(r.name).find(only) == std::string::npos; }),
               rows.end());

  for (const Table1Row& row : rows) {
    // Fit the stroke length so the scene has the row's splat count (within ~1%).
    double lengthPx = 0.15 * diameter * (static_cast<double>(row.splats) / row.strokes - 1.0);
    std::vector<RenderStroke> strokes;
    SplatGeneratorOptions options;
    for (int iteration = 0; iteration < 4; ++iteration) {
      strokes = syntheticPainting(camera, row.strokes, lengthPx, diameter, row.paintBrushesOnly, 1234);
      options.depthOffset = defaultDepthOffset(strokes);
      const double count = static_cast<double>(generateSplats(strokes, camera, options).size());
      if (std::abs(count / row.splats - 1.0) < 0.01) break;
      const double perStroke = count / row.strokes, want = static_cast<double>(row.splats) / row.strokes;
      lengthPx *= std::max(want - 1.0, 0.1) / std::max(perStroke - 1.0, 0.1);
    }
    SceneResult r;
    r.name = row.name;
    r.paperMs = row.paperMs;
    r.strokes = strokes.size();
    r.autoConfig = autoConfig;
    // Steady state: the generator and the list keep their storage from frame to frame, as in
    // the app and in turntables (the first frame also pays for fresh memory).
    SplatGenerator generator;
    SplatList splats;
    r.generateMs = ms(medianSeconds(reps, [&] { generator.generate(strokes, camera, options, splats); }));
    r.splats = splats.size();
    std::vector<std::uint32_t> order;
    r.sortStdMs = ms(medianSeconds(reps, [&] { order = backToFrontOrder(splats.depthKeys, SplatSortAlgorithm::StdSort); }));
    r.sortTbbMs =
        ms(medianSeconds(reps, [&] { order = backToFrontOrder(splats.depthKeys, SplatSortAlgorithm::TbbParallelSort); }));
    r.sortRadixMs =
        ms(medianSeconds(reps, [&] { order = backToFrontOrder(splats.depthKeys, SplatSortAlgorithm::ParallelRadix); }));

    // Fill baseline: full-screen quads through the same programs and blending, as many as
    // the splats' fragments fill, timed and scaled to exactly that fragment count.
    renderers[autoConfig]->setCountFragments(true);
    target.bind();
    renderers[autoConfig]->draw(splats, order, width, height);
    r.fragments = renderers[autoConfig]->lastFragmentCount();
    renderers[autoConfig]->setCountFragments(false);
    const std::uint64_t screen = static_cast<std::uint64_t>(width) * height;
    const int quads = static_cast<int>(std::max<std::uint64_t>(1, (r.fragments + screen / 2) / screen));
    SplatInstance full;
    full.xPixels = 0.5f * width;
    full.yPixels = 0.5f * height;
    full.radiusPixels = 0.5f * std::max(width, height);
    full.brushLayer = static_cast<std::uint32_t>(BrushShape::RoundSoft);  // same program, so same cost per fragment
    for (int k = 0; k < 4; ++k) full.rgbaPremultiplied[k] = 600;  // faint, so the picture does not saturate
    const std::vector<SplatInstance> fills(static_cast<std::size_t>(quads), full);

    // Every configuration in turn within each repetition, so that load from elsewhere on the
    // machine hits them alike.
    const std::size_t n = configs().size();
    std::vector<std::vector<double>> drawTimes(n), fillTimes(n);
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
        gl.Clear(GL_COLOR_BUFFER_BIT);
        gl.Finish();
        t0 = nowSeconds();
        renderers[k]->drawInstances(fills, width, height);
        gl.Finish();
        const double fillSeconds = nowSeconds() - t0;
        if (rep < 0) continue;
        drawTimes[k].push_back(drawSeconds);
        fillTimes[k].push_back(fillSeconds);
      }
    for (std::size_t k = 0; k < n; ++k) {
      r.drawMs.push_back(ms(median(drawTimes[k])));
      r.drawMinMs.push_back(ms(*std::min_element(drawTimes[k].begin(), drawTimes[k].end())));
      r.baselineMs.push_back(ms(median(fillTimes[k])) * static_cast<double>(r.fragments) /
                             static_cast<double>(quads * screen));
    }
    results.push_back(r);
  }

  std::printf("\nwith the default (%s) renderer:\n", configs()[autoConfig].name);
  std::printf("%-17s %7s %7s %9s %6s %8s %8s %8s %8s %8s %9s %9s %9s %9s\n", "scene", "strokes", "splats", "fragments",
              "layers", "gen_ms", "sort_ms", "draw_ms", "total", "paper", "total/pap", "fill_ms", "draw/fill",
              "gen+sort");
  for (const SceneResult& r : results) {
    const double draw = r.drawMs[r.autoConfig], total = r.generateMs + r.sortRadixMs + draw;
    std::printf("%-17s %7zu %7zu %8.1fM %6.1f %8.1f %8.1f %8.1f %8.1f %8.0f %9.2f %9.1f %9.2f %8.0f%%\n", r.name.c_str(),
                r.strokes, r.splats, r.fragments / 1e6, double(r.fragments) / (double(width) * height), r.generateMs,
                r.sortRadixMs, draw, total, r.paperMs, total / r.paperMs, r.baselineMs[r.autoConfig],
                draw / r.baselineMs[r.autoConfig], 100.0 * (r.generateMs + r.sortRadixMs) / total);
  }
  std::printf("\ndraw ms by splat renderer configuration, median / fastest of the repetitions (interleaved); in "
              "brackets: median draw / fill baseline\n%-17s",
              "scene");
  for (const Config& c : configs()) std::printf(" %26s", c.name);
  std::printf("\n");
  for (const SceneResult& r : results) {
    std::printf("%-17s", r.name.c_str());
    for (std::size_t k = 0; k < configs().size(); ++k)
      std::printf(" %8.1f / %6.1f (%5.2f)", r.drawMs[k], r.drawMinMs[k], r.drawMs[k] / r.baselineMs[k]);
    std::printf("\n");
  }
  std::printf("\nsort of the same keys, ms (median): std::sort | tbb::parallel_sort | parallel radix\n");
  for (const SceneResult& r : results)
    std::printf("%-17s %8.2f %8.2f %8.2f\n", r.name.c_str(), r.sortStdMs, r.sortTbbMs, r.sortRadixMs);

  if (!jsonPath.empty()) {
    nlohmann::json out = {{"machine", {{"cpu", machineDescription()}, {"gl", context->describe()}}},
                          {"results", nlohmann::json::array()}};
    for (const SceneResult& r : results) {
      const double draw = r.drawMs[r.autoConfig], fill = r.baselineMs[r.autoConfig];
      const double total = r.generateMs + r.sortRadixMs + draw;
      out["results"].push_back({{"name", "render.table1." + r.name}, {"value", total}, {"unit", "ms"},
                                {"peer", "paper (GPU, 2011)"}, {"peer_value", r.paperMs}, {"ratio", total / r.paperMs},
                                {"generate_ms", r.generateMs}, {"sort_ms", r.sortRadixMs}, {"draw_ms", draw},
                                {"splats", r.splats}, {"fragments", r.fragments},
                                {"renderer", configs()[r.autoConfig].name}});
      out["results"].push_back({{"name", "render.fill_baseline." + r.name}, {"value", fill}, {"unit", "ms"},
                                {"peer", "splat draw"}, {"peer_value", draw}, {"ratio", draw / fill}});
    }
    std::ofstream(jsonPath) << out.dump(2) << "\n";
  }
  return 0;
}
