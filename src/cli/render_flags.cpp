#include "cli/render_flags.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "render/render_scene.h"
#include "util/error.h"

namespace overcoat {
namespace {

std::vector<std::string> splitOn(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t at = text.find(sep, start);
    parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

long parseInteger(const std::string& text, const std::string& where, const std::string& what) {
  if (text.empty()) throw ArgumentError(where, what + " is missing");
  for (char c : text)
    if (c < '0' || c > '9') throw ArgumentError(where, what + " '" + text + "' is not a whole number");
  errno = 0;
  const long v = std::strtol(text.c_str(), nullptr, 10);
  if (errno == ERANGE || v > 1'000'000'000) throw ArgumentError(where, what + " '" + text + "' is too large");
  return v;
}

}  // namespace

double parseNumber(const std::string& text, const std::string& where) {
  if (text.empty()) throw ArgumentError(where, "a number is missing");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
    throw ArgumentError(where, "'" + text + "' is not a finite number");
  return v;
}

std::vector<double> parseNumberList(const std::string& text, std::size_t count, const std::string& where) {
  const std::vector<std::string> parts = splitOn(text, ',');
  if (parts.size() != count)
    throw ArgumentError(where, "expected " + std::to_string(count) + " comma-separated numbers, found " +
                                   std::to_string(parts.size()));
  std::vector<double> out;
  for (const std::string& part : parts) out.push_back(parseNumber(part, where));
  return out;
}

std::pair<int, int> parseImageSize(const std::string& text, const std::string& where) {
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string::npos || text.find_first_of("xX", x + 1) != std::string::npos)
    throw ArgumentError(where, "expected WIDTHxHEIGHT in pixels (e.g. 1280x720), got '" + text + "'");
  const long w = parseInteger(text.substr(0, x), where, "the width");
  const long h = parseInteger(text.substr(x + 1), where, "the height");
  if (w < 1 || h < 1) throw ArgumentError(where, "the image must be at least 1x1 pixels, got '" + text + "'");
  if (w > kMaxImageSidePixels || h > kMaxImageSidePixels)
    throw ArgumentError(where, "'" + text + "' is too large: at most " + std::to_string(kMaxImageSidePixels) +
                                   " pixels a side");
  return {static_cast<int>(w), static_cast<int>(h)};
}

Vec4 parseBackground(const std::string& text, const std::string& where) {
  const std::vector<std::string> parts = splitOn(text, ',');
  if (parts.size() != 3 && parts.size() != 4)
    throw ArgumentError(where, "expected R,G,B or R,G,B,A with values 0..1, got '" + text + "'");
  Vec4 c(0, 0, 0, 1);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const double v = parseNumber(parts[k], where);
    if (v < 0.0 || v > 1.0) throw ArgumentError(where, "colour values must be in 0..1, got '" + parts[k] + "'");
    c[static_cast<int>(k)] = v;
  }
  return c;
}

OrbitSpec parseOrbit(const std::string& text, const std::string& where) {
  const std::vector<std::string> parts = splitOn(text, ',');
  if (parts.size() != 2 && parts.size() != 3)
    throw ArgumentError(where, "expected AZ_DEG,EL_DEG or AZ_DEG,EL_DEG,DIST, got '" + text + "'");
  OrbitSpec spec;
  spec.azimuthDeg = parseNumber(parts[0], where);
  spec.elevationDeg = parseNumber(parts[1], where);
  if (spec.elevationDeg < -90.0 || spec.elevationDeg > 90.0)
    throw ArgumentError(where, "the elevation must be in [-90, 90] degrees, got '" + parts[1] + "'");
  if (parts.size() == 3) {
    spec.distance = parseNumber(parts[2], where);
    if (!(*spec.distance > 0.0)) throw ArgumentError(where, "the distance must be positive, got '" + parts[2] + "'");
  }
  return spec;
}

std::pair<int, int> parseFrameRange(const std::string& text, int frames, const std::string& where) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos)
    throw ArgumentError(where, "expected A:B (frames A to B-1), got '" + text + "'");
  const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
  const long first = a.empty() ? 0 : parseInteger(a, where, "the first frame");
  const long last = b.empty() ? frames : parseInteger(b, where, "the end frame");
  if (first >= last)
    throw ArgumentError(where, "'" + text + "' is empty: A must be less than B (the range is A to B-1)");
  if (last > frames)
    throw ArgumentError(where, "'" + text + "' runs past the last frame: there are " + std::to_string(frames) +
                                   " frames (0 to " + std::to_string(frames - 1) + ")");
  return {static_cast<int>(first), static_cast<int>(last)};
}

double parseDepthOffset(const std::string& text, const std::string& where) {
  const double c = parseNumber(text, where);
  if (c < 0.0) throw ArgumentError(where, "C must be >= 0, got '" + text + "'");
  return c;
}

SplatOrder parseSplatOrderFlag(const std::string& text, const std::string& where) {
  SplatOrder order = kDefaultSplatOrder;
  if (!parseSplatOrder(text, order))
    throw ArgumentError(where, "'" + text + "' is not a splat order: painting_ray (eq. 10) or view_axis");
  return order;
}

RenderFlags parseRenderFlags(const RenderFlagText& text) {
  RenderFlags flags;
  if (!text.size.empty()) flags.sizePixels = parseImageSize(text.size, "--size");
  flags.camera = text.camera;
  if (!text.background.empty()) flags.options.background = parseBackground(text.background, "--background");
  if (!text.depthOffset.empty()) flags.options.depthOffset = parseDepthOffset(text.depthOffset, "--depth-offset");
  if (!text.splatOrder.empty()) flags.options.splatOrder = parseSplatOrderFlag(text.splatOrder, "--splat-order");
  flags.options.showProxies = text.showProxies;
  flags.options.showCenterlines = text.showCenterlines;
  flags.options.showStrokes = !text.hideStrokes;
  return flags;
}

Camera chooseCamera(const RenderScene& scene, const RenderFlags& flags, const std::string& cameraFlag) {
  const ScriptCamera* chosen = nullptr;
  if (!flags.camera.empty()) {
    chosen = scene.findCamera(flags.camera);
    if (!chosen)
      throw ArgumentError(cameraFlag, "the painting has no camera named '" + flags.camera + "' (it has: " +
                                          scene.cameraNames() + ")");
  } else if (!scene.cameras.empty()) {
    chosen = &scene.cameras.front();
  } else {
    throw FormatError(scene.sourcePath, "cameras", "the painting has no camera");
  }
  Camera camera = chosen->camera;
  if (flags.sizePixels) camera = camera.withSize(flags.sizePixels->first, flags.sizePixels->second);
  return camera;
}

}  // namespace overcoat
