// `overcoat render PAINTING.json -o OUT.png [--size WxH] [--camera NAME | --orbit AZ,EL[,DIST]]
//  [--background R,G,B[,A]] [--show-proxies] [--show-centerlines] [--depth-offset C]`:
// one still of a painting, headless (paper 3.5). Flags are checked before any rendering,
// and the PNG appears only when complete.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/cli_command.h"
#include "render/orbit_camera.h"
#include "render/painting_renderer.h"
#include "render/png_writer.h"
#include "render/render_flags.h"
#include "render/render_scene.h"
#include "util/error.h"

namespace overcoat::cli {

CommandRegistration registerRenderCommand(CLI::App& parent) {
  struct Options {
    std::string painting, output, size, camera, orbit, background, depthOffset;
    bool showProxies = false, showCenterlines = false, hideStrokes = false, quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand("render", "Render a still of a painting to PNG (headless)");
  app->add_option("PAINTING", opt->painting, "Painting file (overcoat-painting JSON)")->required();
  app->add_option("-o,--output", opt->output, "Output PNG")->required();
  app->add_option("--size", opt->size, "Image size WIDTHxHEIGHT in pixels (default: the camera's own)");
  CLI::Option* camera = app->add_option("--camera", opt->camera, "Painting camera by name (default: the first)");
  CLI::Option* orbit = app->add_option(
      "--orbit", opt->orbit,
      "AZ_DEG,EL_DEG[,DIST]: a camera orbiting the painting's centre (Y up; azimuth 0 on +Z; default distance frames it)");
  camera->excludes(orbit);
  app->add_option("--background", opt->background, "Background R,G,B[,A] in 0..1 (default 1,1,1,1)");
  app->add_flag("--show-proxies", opt->showProxies, "Draw the (sculpted) proxies translucent over the painting");
  app->add_flag("--show-centerlines", opt->showCenterlines, "Draw stroke centerlines over the painting");
  app->add_flag("--hide-strokes", opt->hideStrokes, "Leave the strokes out (with --show-proxies/--show-centerlines)");
  app->add_option("--depth-offset", opt->depthOffset,
                  "C of eq. 10, world units per sequence number (default: 5% of the painting's size over its strokes)");
  app->add_flag("-q,--quiet", opt->quiet, "Print nothing on success");
  return {app, [opt]() {
            // Flags first: nothing is loaded or rendered for a bad command line.
            std::optional<std::pair<int, int>> size;
            if (!opt->size.empty()) size = parseImageSize(opt->size, "--size");
            std::optional<OrbitSpec> orbitSpec;
            if (!opt->orbit.empty()) orbitSpec = parseOrbit(opt->orbit, "--orbit");
            RenderOptions options;
            if (!opt->background.empty()) options.background = parseBackground(opt->background, "--background");
            if (!opt->depthOffset.empty()) {
              options.depthOffset = parseNumber(opt->depthOffset, "--depth-offset");
              if (*options.depthOffset < 0.0) throw ArgumentError("--depth-offset", "C must be >= 0");
            }
            options.showProxies = opt->showProxies;
            options.showCenterlines = opt->showCenterlines;
            options.showStrokes = !opt->hideStrokes;
            const std::filesystem::path out(opt->output);
            const std::filesystem::path folder = out.has_parent_path() ? out.parent_path() : ".";
            if (!std::filesystem::is_directory(folder))
              throw IoError(opt->output, "", "the folder " + folder.string() + " does not exist");

            const RenderScene scene = loadRenderScene(opt->painting);
            RenderCamera view;
            if (!opt->camera.empty()) {
              const RenderCamera* named = scene.findCamera(opt->camera);
              if (!named) {
                std::string names;
                for (const RenderCamera& c : scene.cameras) names += (names.empty() ? "" : ", ") + c.name;
                throw ArgumentError("--camera", "the painting has no camera named '" + opt->camera + "' (it has: " +
                                                    (names.empty() ? "none" : names) + ")");
              }
              view = *named;
            } else if (!scene.cameras.empty()) {
              view = scene.cameras.front();
            } else if (!orbitSpec) {
              throw FormatError(opt->painting, "cameras", "the painting has no camera; pass --orbit AZ,EL");
            }
            // Size first, so an orbit frames the painting for the image's own aspect.
            if (size) view = view.withSize(size->first, size->second);
            if (orbitSpec) view = orbitCamera(scene, view, *orbitSpec);

            std::unique_ptr<GlContext> context = createHeadlessContext();
            PaintingRenderer renderer(*context, scene);
            FrameTimings timings;
            const RgbaImage image = renderer.render(view, options, &timings);
            writePngAtomic(opt->output, image);
            if (!opt->quiet)
              std::printf("%s: %dx%d, %zu strokes, %zu splats (generate %.1f ms, sort %.1f ms, draw %.1f ms) on %s\n",
                          opt->output.c_str(), image.width, image.height, scene.strokes.size(), timings.splats,
                          1e3 * timings.generateSeconds, 1e3 * timings.sortSeconds, 1e3 * timings.drawSeconds,
                          context->describe().c_str());
            return 0;
          }};
}

}  // namespace overcoat::cli
