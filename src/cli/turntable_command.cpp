// `overcoat turntable PAINTING.json -o DIR [--frames N] [--range A:B] [--size WxH]
//  [--elevation DEG] [--video OUT.mp4] [-q|--quiet] ...`: frames evenly around the painting,
// written as DIR/frame_0000.png ... (the index of the frame in the full turn, whatever slice
// is rendered, so a farm can split the range across machines), with the progress bar of
// util/progress_bar.h on a terminal stderr; Ctrl+C stops it between frames (exit 130).

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <tuple>
#include <vector>

#include "cli/cli_command.h"
#include "util/durable_file.h"
#include "render/painting_renderer.h"
#include "render/png_writer.h"
#include "cli/command_interrupter.h"
#include "cli/render_flags.h"
#include "render/render_scene.h"
#include "render/turntable.h"
#include "util/error.h"

extern char** environ;

namespace overcoat::cli {
namespace {

// The full path of `program` on PATH, or empty.
std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::filesystem::path candidate = std::filesystem::path(dirs.substr(start, end - start)) / program;
    if (end > start && ::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate))
      return candidate.string();
    start = end + 1;
  }
  return {};
}

// Encodes DIR/frame_%04d.png (all `frames`) into `video` with ffmpeg (H.264, yuv420p),
// through a temporary file renamed into place. Throws IoError when ffmpeg fails.
void encodeVideo(const std::string& ffmpeg, const std::filesystem::path& dir, int frames, int fps,
                 const std::string& video) {
  namespace fs = std::filesystem;
  // ffmpeg picks the container by the extension, so the temporary file keeps it (MP4
  // for a name without one).
  DurableFile out(video, true);
  const fs::path temp = out.tempPath();
  const bool named = fs::path(video).has_extension();
  const std::string pattern = (dir / "frame_%04d.png").string();
  std::vector<std::string> args = {ffmpeg, "-y", "-loglevel", "error", "-framerate", std::to_string(fps),
                                   "-i", pattern, "-frames:v", std::to_string(frames), "-c:v", "libx264",
                                   "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"};
  if (!named) args.insert(args.end(), {"-f", "mp4"});
  args.push_back(temp.string());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
    throw IoError(video, "", "cannot start " + ffmpeg);
  int status = 0;
  waitpid(pid, &status, 0);
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(temp, ec))
    throw IoError(video, "", "ffmpeg failed to encode the frames (exit status " +
                                 std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  out.commit();
}

}  // namespace

CommandRegistration registerTurntableCommand(CLI::App& parent) {
  struct Options {
    std::string painting, output, range, elevation, video;
    RenderFlagText flags;
    int frames = 72, fps = 30;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand("turntable", "Render frames around a painting (and optionally a video)");
  app->add_option("PAINTING", opt->painting, "Painting file (overcoat-painting JSON)")->required();
  app->add_option("-o,--output", opt->output, "Folder for frame_0000.png ... (created if missing)")->required();
  app->add_option("--frames", opt->frames, "Frames in the full turn (default 72)");
  app->add_option("--range", opt->range, "A:B renders frames A to B-1 only (names stay frame_<index>.png)");
  app->add_option("--size", opt->flags.size, "Image size WIDTHxHEIGHT in pixels (default: the camera's own)");
  app->add_option("--elevation", opt->elevation, "Elevation in degrees, -90..90 (default: the painting camera's)");
  app->add_option("--camera", opt->flags.camera, "Painting camera the turn starts from (default: the first)");
  app->add_option("--background", opt->flags.background, "Background R,G,B[,A] in 0..1 (default 1,1,1,1)");
  app->add_flag("--show-proxies", opt->flags.showProxies, "Draw the (sculpted) visible proxies translucent over the painting");
  app->add_flag("--show-centerlines", opt->flags.showCenterlines, "Draw stroke centerlines over the painting");
  app->add_flag("--hide-strokes", opt->flags.hideStrokes, "Leave the strokes out (with --show-proxies/--show-centerlines)");
  app->add_option("--depth-offset", opt->flags.depthOffset, "C of eq. 10, world units per sequence number");
  app->add_option("--splat-order", opt->flags.splatOrder,
                  "painting_ray (eq. 10: C shifts along the painting ray) or view_axis (along the view's axis: "
                  "pops less in motion; default: the painting's settings.splat_order)");
  app->add_option("--video", opt->video, "Also encode the frames into this video with ffmpeg (needs every frame)");
  app->add_option("--fps", opt->fps, "Video frame rate (default 30)");
  app->add_flag("-q,--quiet", opt->quiet, "No progress bar, nothing printed on success");
  return {app, [opt]() {
            namespace fs = std::filesystem;
            if (opt->frames < 1 || opt->frames > 100000)
              throw ArgumentError("--frames", "must be 1 to 100000, got " + std::to_string(opt->frames));
            if (opt->fps < 1 || opt->fps > 240) throw ArgumentError("--fps", "must be 1 to 240");
            int first = 0, last = opt->frames;
            if (!opt->range.empty()) std::tie(first, last) = parseFrameRange(opt->range, opt->frames, "--range");
            const RenderFlags flags = parseRenderFlags(opt->flags);
            TurntableSpec spec;
            spec.frames = opt->frames;
            if (!opt->elevation.empty()) {
              spec.elevationDeg = parseNumber(opt->elevation, "--elevation");
              if (*spec.elevationDeg < -90.0 || *spec.elevationDeg > 90.0)
                throw ArgumentError("--elevation", "must be in [-90, 90] degrees");
            }
            std::string ffmpeg;
            if (!opt->video.empty()) {
              ffmpeg = findOnPath("ffmpeg");
              if (ffmpeg.empty())
                throw ArgumentError("--video", "ffmpeg is not installed (not found on PATH); install it (apt-get "
                                               "install ffmpeg) or leave out --video and encode the frames yourself");
              const fs::path v(opt->video);
              if (v.has_parent_path() && !fs::is_directory(v.parent_path()))
                throw IoError(opt->video, "", "the folder " + v.parent_path().string() + " does not exist");
            }

            CommandInterrupter interrupter(opt->quiet);  // from here Ctrl+C stops between frames
            const Painting painting = loadPainting(opt->painting);
            RenderScene scene = renderSceneFromPainting(painting, opt->painting);
            if (flags.options.showProxies) attachPaintingProxies(scene, painting);
            const Camera base = chooseCamera(scene, flags);
            // Check the elevation and the cameras before the first frame, not at frame 40.
            (void)turntableCamera(scene, base, spec, first);

            const fs::path dir(opt->output);
            std::error_code ec;
            fs::create_directories(dir, ec);
            if (!fs::is_directory(dir)) throw IoError(opt->output, "", "cannot create the output folder");

            std::unique_ptr<GlContext> context = createHeadlessContext();
            PaintingRenderer renderer(*context, scene);
            // The progress bar on a terminal stderr, not with --quiet; Ctrl+C stops between
            // frames: each frame written is whole (written durably), the rest keep what they
            // held, and no video is made.
            {
              const InterruptScope interrupt(&interrupter, "rendering frames");
              for (int frame = first; frame < last; ++frame) {
                const RgbaImage image = renderer.render(turntableCamera(scene, base, spec, frame), flags.options);
                writePngAtomic((dir / turntableFrameName(frame)).string(), image);
                interrupt.step(static_cast<std::size_t>(frame - first + 1), static_cast<std::size_t>(last - first));
              }
            }
            if (!opt->video.empty()) {
              for (int frame = 0; frame < opt->frames; ++frame)
                if (!fs::exists(dir / turntableFrameName(frame)))
                  throw IoError(opt->video, "", "the video needs all " + std::to_string(opt->frames) + " frames; " +
                                                    (dir / turntableFrameName(frame)).string() +
                                                    " is missing (render the other ranges first)");
              encodeVideo(ffmpeg, dir, opt->frames, opt->fps, opt->video);
            }
            if (!opt->quiet) {
              std::printf("%s: frames %d to %d of %d written", opt->output.c_str(), first, last - 1, opt->frames);
              if (!opt->video.empty()) std::printf(", video %s", opt->video.c_str());
              std::printf("\n");
            }
            return 0;
          }};
}

}  // namespace overcoat::cli
