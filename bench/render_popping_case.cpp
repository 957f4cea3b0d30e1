#include "render_popping_case.h"

#include <tbb/info.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "paint/input_script.h"
#include "paint/script_replay.h"
#include "render/front_stroke_map.h"
#include "render/gl_context.h"
#include "render/render_scene.h"
#include "render/render_target.h"
#include "render/splat_generator.h"
#include "render/splat_renderer.h"
#include "render/splat_sorter.h"
#include "render/turntable.h"

namespace overcoat::bench {

namespace {

const char* const kPoppingDemos[] = {"head", "creature", "tree"};

// The orders compared: the two eq. 10 shifts the renderer offers, and two references
// without the shift (depth alone; stroke order alone, which never pops but shows
// whatever is painted last, and whose changes are motion only).
enum class PoppingOrder { PaintingRay, ViewAxis, DepthOnly, StrokeOnly };
constexpr PoppingOrder kPoppingOrders[] = {PoppingOrder::PaintingRay, PoppingOrder::ViewAxis, PoppingOrder::DepthOnly,
                                           PoppingOrder::StrokeOnly};
const char* poppingOrderName(PoppingOrder o) {
  switch (o) {
    case PoppingOrder::PaintingRay: return "painting_ray";
    case PoppingOrder::ViewAxis: return "view_axis";
    case PoppingOrder::DepthOnly: return "depth_only";
    default: return "stroke_only";
  }
}

struct OrderTally {
  std::size_t painted = 0, moved = 0, popped = 0, wrong = 0, pixels = 0;
  std::vector<double> frameMs;  // per frame pair: the second frame's generate + sort + draw, median
};

// Splats of `strokes` seen by `view` in `order`, keys from `keyView` (null: `view`).
void generateFor(SplatGenerator& generator, const RenderScene& scene, const Camera& view, const Camera* keyView,
                 PoppingOrder order, SplatList& splats) {
  SplatGeneratorOptions options;
  options.depthOffset = order == PoppingOrder::PaintingRay || order == PoppingOrder::ViewAxis ? scene.depthOffsetWorld : 0.0;
  options.order = order == PoppingOrder::ViewAxis ? SplatOrder::ViewAxis : SplatOrder::PaintingRay;
  options.keyCamera = keyView;
  generator.generate(scene.strokes, view, options, splats);
  if (order == PoppingOrder::StrokeOnly)
    for (std::size_t i = 0; i < splats.size(); ++i)
      splats.depthKeys[i] = -static_cast<float>(scene.strokes[splats.splats[i].strokeIndex].seq);
}

}  // namespace

BenchResults renderPoppingCase(const BenchOptions& opts) {
  const int width = opts.quick ? 640 : 1280, height = opts.quick ? 360 : 720;
  const int pairs = opts.quick ? 4 : 12;
  const int reps = opts.quick ? 1 : 3;
  std::unique_ptr<GlContext> context = createHeadlessContext(parseGlBackend(opts.glBackend, "--backend"));
  RenderTarget target(context->gl(), width, height);
  SplatRenderer renderer(context->gl());
  std::printf("  GL: %s; image %dx%d; %d turntable frame pairs 1 degree apart per painting, %d degrees between pairs\n",
              context->describe().c_str(), width, height, pairs, 360 / pairs);

  BenchResults out;
  std::size_t poolPopped[2] = {0, 0}, poolPainted = 0;
  double worstFrameRatio = 0.0;
  for (const char* demo : kPoppingDemos) {
    const std::string input = std::string(OVERCOAT_DATA_DIR) + "/demos/" + demo + "/input.json";
    const Painting painting = replayInputScript(loadInputScript(input)).painting;
    const RenderScene scene = renderSceneFromPainting(painting, input);
    if (scene.cameras.empty() || scene.strokes.empty()) continue;
    Camera base = scene.cameras.front().camera;
    base.widthPixels = width;
    base.heightPixels = height;
    // A splat in front of the nearest one by more than this is wrongly on top: a hundredth
    // of the painting's size, well above the depth shifts of neighbouring strokes.
    const double wrongDepth = 0.01 * scene.contentBounds().diagonal();
    TurntableSpec spec;
    spec.frames = 360;
    SplatGenerator generator;
    SplatList splats, nearest;
    std::vector<OrderTally> tally(std::size(kPoppingOrders));
    for (int p = 0; p < pairs; ++p) {
      const Camera viewA = turntableCamera(scene, base, spec, p * (360 / pairs));
      const Camera viewB = turntableCamera(scene, base, spec, p * (360 / pairs) + 1);
      // The nearest splat at each pixel of B, by the depth of its centre.
      generateFor(generator, scene, viewB, nullptr, PoppingOrder::DepthOnly, nearest);
      const FrontStrokeMap nearestMap = frontStrokeMap(nearest.splats, backToFrontOrder(nearest.depthKeys), width, height);
      for (std::size_t o = 0; o < std::size(kPoppingOrders); ++o) {
        const PoppingOrder order = kPoppingOrders[o];
        generateFor(generator, scene, viewA, nullptr, order, splats);
        const FrontStrokeMap mapA = frontStrokeMap(splats.splats, backToFrontOrder(splats.depthKeys), width, height);
        generateFor(generator, scene, viewB, &viewA, order, splats);
        const FrontStrokeMap mapBWithKeysOfA =
            frontStrokeMap(splats.splats, backToFrontOrder(splats.depthKeys), width, height);
        generateFor(generator, scene, viewB, nullptr, order, splats);
        const FrontStrokeMap mapB = frontStrokeMap(splats.splats, backToFrontOrder(splats.depthKeys), width, height);
        OrderTally& t = tally[o];
        const FrontStrokeChange moved = frontStrokeChange(mapA, mapB);
        t.painted += moved.paintedPixels;
        t.moved += moved.changedPixels;
        t.popped += frontStrokeChange(mapBWithKeysOfA, mapB).changedPixels;
        for (std::size_t i = 0; i < mapB.splatAt.size(); ++i) {
          if (mapB.splatAt[i] < 0) continue;
          ++t.pixels;
          // The splats are the same in every order (only their keys differ).
          t.wrong += nearest.depthKeys[mapB.splatAt[i]] - nearest.depthKeys[nearestMap.splatAt[i]] > wrongDepth;
        }
      }
      // Frame times of the two eq. 10 orders on frame B, interleaved.
      std::vector<double> ms[2];
      for (int rep = -1; rep < reps; ++rep)
        for (int o = 0; o < 2; ++o) {
          target.bind();
          context->gl().Finish();
          const double t0 = nowSeconds();
          generateFor(generator, scene, viewB, nullptr, kPoppingOrders[o], splats);
          const std::vector<std::uint32_t> drawOrder = backToFrontOrder(splats.depthKeys);
          renderer.draw(splats, drawOrder, width, height);
          context->gl().Finish();
          if (rep >= 0) ms[o].push_back(1e3 * (nowSeconds() - t0));
        }
      for (int o = 0; o < 2; ++o) tally[o].frameMs.push_back(statsOf(ms[o]).median);
      worstFrameRatio = std::max(worstFrameRatio, tally[1].frameMs.back() / tally[0].frameMs.back());
    }
    for (std::size_t o = 0; o < std::size(kPoppingOrders); ++o) {
      const OrderTally& t = tally[o];
      const double popped = t.painted ? double(t.popped) / double(t.painted) : 0.0;
      const double moved = t.painted ? double(t.moved) / double(t.painted) : 0.0;
      const double wrong = t.pixels ? double(t.wrong) / double(t.pixels) : 0.0;
      std::printf("  %-9s %-13s popped %.5f  changed %.4f  wrongly in front %.5f  of %zu painted pixels\n", demo,
                  poppingOrderName(kPoppingOrders[o]), popped, moved, wrong, t.painted);
      BenchResult r = plainResult(std::string("render.popping.") + demo + "." + poppingOrderName(kPoppingOrders[o]),
                                  popped, "fraction");
      r.extra = {{"changed", moved}, {"wrongly_in_front", wrong}, {"painted_pixels", t.painted},
                 {"strokes", scene.strokes.size()}, {"pairs", pairs}};
      if (!t.frameMs.empty()) {
        r.extra["frame_ms"] = t.frameMs;
        r.extra["frame_ms_median"] = statsOf(t.frameMs).median;
      }
      if (o == 1) {
        r.peer = "painting_ray (eq. 10 as the paper has it), same frames";
        r.peerValue = tally[0].painted ? double(tally[0].popped) / double(tally[0].painted) : 0.0;
      }
      out.push_back(r);
    }
    poolPopped[0] += tally[0].popped;
    poolPopped[1] += tally[1].popped;
    poolPainted += tally[0].painted;
  }
  BenchResult top = plainResult("render.popping", poolPainted ? double(poolPopped[1]) / double(poolPainted) : 0.0,
                                "fraction");
  top.peer = "painting_ray (eq. 10 as the paper has it), same frames";
  top.peerValue = poolPainted ? double(poolPopped[0]) / double(poolPainted) : 0.0;
  top.threads = tbb::info::default_concurrency();
  top.extra = {{"measure", "share of painted pixels whose front-most stroke differs between a frame drawn in its own order "
                           "and the same splats in the order of the frame 1 degree before (motion excluded)"},
               {"order", "view_axis"}, {"image", std::to_string(width) + "x" + std::to_string(height)},
               {"worst_frame_ratio", worstFrameRatio}, {"gl", context->describe()}};
  out.insert(out.begin(), top);
  std::printf("  view_axis / painting_ray popping, pooled: %.3f; slowest frame ratio view_axis / painting_ray %.3f\n",
              top.ratio(), worstFrameRatio);
  return out;
}

}  // namespace overcoat::bench
