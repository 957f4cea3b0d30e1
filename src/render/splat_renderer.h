#pragma once
// Draws sorted splats as textured quads composited with the over operator on premultiplied
// alpha (glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)), OpenGL 3.3 core, in the given order.
//
// Two primitives draw the same splat to the same pixels:
//   InstancedQuads: one instance (four vertices of a strip) per splat; what GPUs like;
//   PointSprites:   one point per splat; llvmpipe sets a point up several times faster than
//                   two triangles, which is most of its cost for small splats. Points have a
//                   size limit (255 pixels on llvmpipe) and are culled by their centre, so the
//                   viewport is grown by the largest point's half size, and splats too big for
//                   a point are drawn as quads in their place in the order.
// Auto picks PointSprites on software renderers and InstancedQuads otherwise.
//
// Brush masks (brush_textures.h) are read from the texture array (Textured) or evaluated
// from their formulas per pixel (Analytic, shaders/brush_masks.glsl); Auto picks Analytic
// on software renderers, where it measured faster than a texture fetch, Textured otherwise.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "render/gl_object.h"
#include "render/shader_program.h"
#include "render/splat.h"

namespace overcoat {

enum class SplatPrimitive { Auto, InstancedQuads, PointSprites };

enum class BrushMaskSource { Auto, Textured, Analytic };

// "auto", "instanced_quads", "point_sprites".
const char* splatPrimitiveName(SplatPrimitive primitive);
// "auto", "textured", "analytic".
const char* brushMaskSourceName(BrushMaskSource source);

struct SplatRendererOptions {
  SplatPrimitive primitive = SplatPrimitive::Auto;
  BrushMaskSource masks = BrushMaskSource::Auto;
  int brushTexturePixels = 128;  // brush mask resolution, texels a side
};

class SplatRenderer {
 public:
  // Compiles shaders/splat*.{vert,frag}, uploads the brush textures (brush_textures.h).
  // The context must be current. Throws GlError.
  explicit SplatRenderer(const GlFunctions& gl, const SplatRendererOptions& options = {});
  SplatRenderer(const SplatRenderer&) = delete;
  SplatRenderer& operator=(const SplatRenderer&) = delete;

  // Draws splats.splats[order[0]], splats.splats[order[1]], ... in that order (back to
  // front) over whatever the bound framebuffer holds; the image is widthPixels x
  // heightPixels. The gather into the GPU buffer runs in parallel.
  void draw(const SplatList& splats, const std::vector<std::uint32_t>& order, int widthPixels, int heightPixels);
  // Draws the instances in the order given.
  void drawInstances(std::span<const SplatInstance> instances, int widthPixels, int heightPixels);

  // The primitive and mask source in use (never Auto).
  SplatPrimitive primitive() const { return primitive_; }
  BrushMaskSource masks() const { return masks_; }

  // When on, each draw counts the fragments it rasterises (an occlusion query; it waits
  // for the draw to finish). For the bench's fill-rate comparison.
  void setCountFragments(bool on) { countFragments_ = on; }
  // Fragments the last draw rasterised; 0 unless counting is on.
  std::uint64_t lastFragmentCount() const { return lastFragments_; }
  // Draw calls the last draw took (more than one when big splats interrupt the points).
  std::size_t lastDrawCalls() const { return lastDrawCalls_; }

 private:
  // Copies splat at(0), at(1), ... into the mapped instance buffer in parallel, marking
  // which are too big for a point, then draws them in order, in runs of one primitive.
  template <typename At>
  void upload(std::size_t count, At&& at, int widthPixels, int heightPixels);

  // The quad and point programs of one shader variant.
  struct Programs {
    Programs(const GlFunctions& gl, const std::vector<std::string>& defines);
    ShaderProgram quad, point;
    GLint quadImageSize = -1, pointViewport = -1;
  };

  const GlFunctions& gl_;
  SplatPrimitive primitive_;
  BrushMaskSource masks_;
  Programs programs_;
  GlVertexArray quadVertexArray_, pointVertexArray_;
  GlBuffer instances_;
  GlTexture brushes_;
  GlQuery fragmentQuery_;
  std::size_t capacity_ = 0;      // splats the buffer holds
  float maxPointHalfPixels_ = 0;  // the largest point's half size, pixels
  std::vector<std::uint8_t> isQuad_;
  bool countFragments_ = false;
  std::uint64_t lastFragments_ = 0;
  std::size_t lastDrawCalls_ = 0;
};

}  // namespace overcoat
