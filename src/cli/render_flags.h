#pragma once
// The text forms of render settings, as the command line and a settings box take them.
// Each parser throws ArgumentError naming the flag (`where`) and what is wrong.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/orbit_camera.h"
#include "render/painting_renderer.h"
#include "render/render_stroke.h"

namespace overcoat {

// "WxH" in pixels, each side 1..kMaxImageSidePixels (e.g. "1280x720").
std::pair<int, int> parseImageSize(const std::string& text, const std::string& where);

// "R,G,B" or "R,G,B,A", each 0..1, straight alpha (A defaults to 1).
Vec4 parseBackground(const std::string& text, const std::string& where);

// "AZ_DEG,EL_DEG" or "AZ_DEG,EL_DEG,DIST" (orbit_camera.h); elevation in [-90, 90],
// distance > 0 world units.
OrbitSpec parseOrbit(const std::string& text, const std::string& where);

// "A:B", the half-open frame range [A, B) of `frames`; "A:" runs to the end, ":B" from 0.
// Needs 0 <= A < B <= frames.
std::pair<int, int> parseFrameRange(const std::string& text, int frames, const std::string& where);

// A finite number, the whole text.
double parseNumber(const std::string& text, const std::string& where);

// Exactly `count` comma-separated finite numbers ("0,0.2,0").
std::vector<double> parseNumberList(const std::string& text, std::size_t count, const std::string& where);

// "C" of eq. 10, a finite number >= 0 (world units per sequence number).
double parseDepthOffset(const std::string& text, const std::string& where);

// A splat order name (painting_settings.h); ArgumentError naming `where` and the names.
SplatOrder parseSplatOrderFlag(const std::string& text, const std::string& where);

// The flags `render` and `turntable` share, as typed ("" or false: not given).
struct RenderFlagText {
  std::string size;          // --size WxH
  std::string camera;        // --camera NAME
  std::string background;    // --background R,G,B[,A]
  std::string depthOffset;   // --depth-offset C
  std::string splatOrder;    // --splat-order painting_ray|view_axis
  bool showProxies = false, showCenterlines = false, hideStrokes = false;
};

struct RenderFlags {
  std::optional<std::pair<int, int>> sizePixels;  // empty: the camera's own size
  std::string camera;                             // empty: the painting's first camera
  RenderOptions options;
};

// Checks and converts the shared flags; throws ArgumentError naming the flag. Nothing is
// loaded, so a bad command line fails before any work.
RenderFlags parseRenderFlags(const RenderFlagText& text);

// The camera the flags ask for: the named one (ArgumentError naming `cameraFlag` and
// listing the painting's cameras when there is none of that name), else the painting's
// first; resized to flags.sizePixels when given.
Camera chooseCamera(const RenderScene& scene, const RenderFlags& flags, const std::string& cameraFlag = "--camera");

}  // namespace overcoat
