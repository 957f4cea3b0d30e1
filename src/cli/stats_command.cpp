// `overcoat stats PAINTING.json [--json] [--size WxH] [--camera NAME]`: counts of proxies,
// actions, strokes, sculpts and points, the splats the renderer stamps from a camera at a
// size, and the bounding box of the strokes.

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/cli_command.h"
#include "cli/render_flags.h"
#include "render/render_scene.h"
#include "render/splat_generator.h"

namespace overcoat::cli {

CommandRegistration registerStatsCommand(CLI::App& parent) {
  struct Options {
    std::string painting, size, camera;
    bool json = false, quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand("stats", "Count a painting's proxies, strokes, sculpts, points and splats");
  app->add_option("PAINTING", opt->painting, "Painting (JSON, format overcoat-painting)")->required();
  app->add_flag("--json", opt->json, "Print one JSON object");
  app->add_option("--size", opt->size, "Image size WxH the splats are counted at (default: the camera's own)");
  app->add_option("--camera", opt->camera, "Camera the splats are counted from (default: the painting's first)");
  addQuietFlag(*app, opt->quiet);
  return {app, [opt]() {
            RenderFlagText text;
            text.size = opt->size;
            text.camera = opt->camera;
            const RenderFlags flags = parseRenderFlags(text);
            const Painting painting = loadPainting(opt->painting);
            // Counts only: a tip image that cannot be read is not this command's business.
            const RenderScene scene = renderSceneFromPainting(painting, opt->painting, true);
            // A new painting may have no view yet: then there is nothing to count splats from.
            const bool hasView = !painting.input.cameras.empty() || !opt->camera.empty();
            const Camera camera = hasView ? chooseCamera(scene, flags) : Camera{};
            SplatGeneratorOptions splatOptions;
            splatOptions.depthOffset = scene.depthOffsetWorld;
            splatOptions.order = scene.splatOrder;
            const std::size_t splats = hasView ? generateSplats(scene.strokes, camera, splatOptions).size() : 0;

            std::size_t points = 0, sculptPoints = 0, missing = 0;
            Aabb box;
            for (const PaintingStroke& s : painting.strokes) {
              points += s.pointsWorld.size();
              for (const Vec3& p : s.pointsWorld) box.extend(p);
            }
            for (const PaintingSculpt& s : painting.sculpts) sculptPoints += s.pointsWorld.size();
            for (const ScriptProxy& p : painting.input.proxies) missing += p.missing ? 1 : 0;
            const std::string cameraName =
                !opt->camera.empty() ? opt->camera : hasView ? painting.input.cameras.front().name : "none";
            const bool empty = painting.strokes.empty();
            if (opt->json) {
              nlohmann::json bbox = nullptr;
              if (!empty) bbox = {{box.lo.x(), box.lo.y(), box.lo.z()}, {box.hi.x(), box.hi.y(), box.hi.z()}};
              std::cout << nlohmann::json{{"painting", opt->painting},
                                          {"version", painting.loadedVersion},
                                          {"proxies", painting.input.proxies.size()},
                                          {"missing_proxies", missing},
                                          {"cameras", painting.input.cameras.size()},
                                          {"actions", painting.input.actions.size()},
                                          {"strokes", painting.strokes.size()},
                                          {"sculpts", painting.sculpts.size()},
                                          {"points", points},
                                          {"sculpt_points", sculptPoints},
                                          {"splats", splats},
                                          {"splat_camera", cameraName},
                                          {"splat_size", {camera.widthPixels, camera.heightPixels}},
                                          {"bbox", bbox}}
                               .dump(1)
                        << "\n";
              return 0;
            }
            std::printf("%s (version %d)\n", opt->painting.c_str(), painting.loadedVersion);
            std::printf("  proxies   %zu%s\n", painting.input.proxies.size(),
                        missing ? (" (" + std::to_string(missing) + " missing)").c_str() : "");
            std::printf("  cameras   %zu\n", painting.input.cameras.size());
            std::printf("  actions   %zu\n", painting.input.actions.size());
            std::printf("  strokes   %zu (%zu points)\n", painting.strokes.size(), points);
            std::printf("  sculpts   %zu (%zu points)\n", painting.sculpts.size(), sculptPoints);
            std::printf("  splats    %zu from '%s' at %dx%d\n", splats, cameraName.c_str(), camera.widthPixels,
                        camera.heightPixels);
            if (!empty)
              std::printf("  bbox      [%g %g %g] .. [%g %g %g]\n", box.lo.x(), box.lo.y(), box.lo.z(), box.hi.x(),
                          box.hi.y(), box.hi.z());
            return 0;
          }};
}

}  // namespace overcoat::cli
