// `overcoat render PAINTING.json -o OUT.png [--size WxH] [--camera NAME | --orbit AZ,EL[,DIST]] [--fit FILL]
//  [--background R,G,B[,A]] [--show-proxies] [--show-centerlines] [--hide-strokes] [--depth-offset C]
//  [-q|--quiet]`:
// one still of a painting, headless (paper 3.5). Flags are checked before any rendering,
// and the PNG appears only when complete.

#include <malloc.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/cli_command.h"
#include "render/orbit_camera.h"
#include "render/painting_renderer.h"
#include "render/png_writer.h"
#include "cli/render_flags.h"
#include "render/render_scene.h"
#include "util/error.h"

namespace overcoat::cli {

CommandRegistration registerRenderCommand(CLI::App& parent) {
  struct Options {
    std::string painting, output, orbit, fit;
    RenderFlagText flags;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand("render", "Render a still of a painting to PNG (headless)");
  app->add_option("PAINTING", opt->painting, "Painting file (overcoat-painting JSON)")->required();
  app->add_option("-o,--output", opt->output, "Output PNG")->required();
  app->add_option("--size", opt->flags.size, "Image size WIDTHxHEIGHT in pixels (default: the camera's own)");
  CLI::Option* camera = app->add_option("--camera", opt->flags.camera, "Painting camera by name (default: the first)");
  CLI::Option* orbit = app->add_option(
      "--orbit", opt->orbit,
      "AZ_DEG,EL_DEG[,DIST]: a camera orbiting the painting's centre (Y up; azimuth 0 on +Z; default distance frames it)");
  camera->excludes(orbit);
  app->add_option("--fit", opt->fit,
                  "FILL in (0, 1]: move the camera, looking the same way, so the strokes fill that much of the image "
                  "(its tighter side), centred");
  app->add_option("--background", opt->flags.background, "Background R,G,B[,A] in 0..1 (default 1,1,1,1)");
  app->add_flag("--show-proxies", opt->flags.showProxies, "Draw the (sculpted) visible proxies translucent over the painting");
  app->add_flag("--show-centerlines", opt->flags.showCenterlines, "Draw stroke centerlines over the painting");
  app->add_flag("--hide-strokes", opt->flags.hideStrokes, "Leave the strokes out (with --show-proxies/--show-centerlines)");
  app->add_option("--depth-offset", opt->flags.depthOffset,
                  "C of eq. 10, world units per sequence number (default: the painting's settings.depth_offset)");
  app->add_option("--splat-order", opt->flags.splatOrder,
                  "painting_ray (eq. 10: C shifts along the painting ray) or view_axis (along the view's axis: "
                  "pops less in motion; default: the painting's settings.splat_order)");
  app->add_flag("-q,--quiet", opt->quiet, "Print nothing on success");
  return {app, [opt]() {
            // Flags first: nothing is loaded or rendered for a bad command line.
            const RenderFlags flags = parseRenderFlags(opt->flags);
            std::optional<OrbitSpec> orbitSpec;
            if (!opt->orbit.empty()) orbitSpec = parseOrbit(opt->orbit, "--orbit");
            std::optional<double> fit;
            if (!opt->fit.empty()) {
              fit = parseNumber(opt->fit, "--fit");
              if (!(*fit > 0.0 && *fit <= 1.0)) throw ArgumentError("--fit", "the fill must be in (0, 1], got '" + opt->fit + "'");
            }
            const std::filesystem::path out(opt->output);
            const std::filesystem::path folder = out.has_parent_path() ? out.parent_path() : ".";
            if (!std::filesystem::is_directory(folder))
              throw IoError(opt->output, "", "the folder " + folder.string() + " does not exist");

            // The scene takes the strokes' arrays (attaching the proxies needs the rest of the
            // painting), and the painting goes before the splats are made.
            RenderScene scene = [&] {
              Painting painting = loadPainting(opt->painting);
              RenderScene s = renderSceneFromPainting(std::move(painting), opt->painting);
              if (flags.options.showProxies) attachPaintingProxies(s, painting);
              return s;
            }();
            // The painting's many small blocks go back to the system before the splats take
            // their place (glibc keeps freed heap otherwise).
            malloc_trim(0);
            // Size first (chooseCamera), so an orbit frames the painting for the image's own aspect.
            Camera view = chooseCamera(scene, flags);
            if (orbitSpec) view = orbitCamera(scene, view, *orbitSpec);
            if (fit) view = framedCamera(scene, view, *fit);

            std::unique_ptr<GlContext> context = createHeadlessContext();
            PaintingRenderer renderer(*context, scene);
            FrameTimings timings;
            RenderOptions options = flags.options;
            options.keepFrameMemory = false;  // one frame: each step's memory goes when it is done
            const std::size_t strokes = scene.strokes.size();
            if (!options.overlaysReadStrokes()) {
              // Nothing after the splats reads the strokes: their points go before the draw.
              options.onSplatsMade = [&scene] {
                std::vector<RenderStroke>().swap(scene.strokes);
                malloc_trim(0);
              };
            }
            const RgbaImage image = renderer.render(view, options, &timings);
            writePngAtomic(opt->output, image);
            if (!opt->quiet)
              std::printf("%s: %dx%d, %zu strokes, %zu splats (generate %.1f ms, sort %.1f ms, draw %.1f ms) on %s\n",
                          opt->output.c_str(), image.width, image.height, strokes, timings.splats,
                          1e3 * timings.generateSeconds, 1e3 * timings.sortSeconds, 1e3 * timings.drawSeconds,
                          context->describe().c_str());
            return 0;
          }};
}

}  // namespace overcoat::cli
