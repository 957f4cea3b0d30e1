#pragma once
// The text forms of render settings, as the command line and a settings box take them.
// Each parser throws ArgumentError naming the flag (`where`) and what is wrong.

#include <string>
#include <utility>

#include "render/orbit_camera.h"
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

}  // namespace overcoat
