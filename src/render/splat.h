#pragma once
// One brush splat as the GPU draws it (one instance of a textured quad), and a list of
// them with their sort keys.

#include <cstdint>
#include <vector>

namespace overcoat {

// 32 bytes, laid out exactly as the vertex shader's per-instance attributes read it.
struct SplatInstance {
  float xPixels = 0.0f;                  // centre, image pixels, origin top-left, y down
  float yPixels = 0.0f;
  float radiusPixels = 0.0f;             // half the brush diameter on the image
  float angleRadians = 0.0f;             // brush x axis from image +x, towards +y (the stroke tangent)
  std::uint16_t rgbaPremultiplied[4] = {0, 0, 0, 0};  // 0..65535 for 0..1
  std::uint32_t brushLayer = 0;          // layer of the brush texture array: a BrushShape, or a tip image after them
  std::uint32_t strokeIndex = 0;         // its stroke's index in the generator's input (the GPU ignores it)
};
static_assert(sizeof(SplatInstance) == 32, "SplatInstance is read by the GPU with a 32-byte stride");

struct SplatList {
  std::vector<SplatInstance> splats;     // in stroke order, then along each stroke
  std::vector<float> depthKeys;          // per splat: view depth of q (eq. 10), world units; larger is farther

  std::size_t size() const { return splats.size(); }
  void clear() {
    splats.clear();
    depthKeys.clear();
  }
};

}  // namespace overcoat
