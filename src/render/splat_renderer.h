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
//   TileCompositor: the splats are binned into 4x4-pixel tiles on the CPU
//                   (splat_tile_binner.h), and one point per tile composites its list in
//                   the fragment shader, front to back in registers, stopping where the
//                   pixel is opaque; one blend per pixel instead of one per splat layer.
//                   No per-splat primitive, so nothing of llvmpipe's per-primitive cost
//                   or 4x4-block waste per splat; needs OpenGL 4.3 (storage buffers), and
//                   always evaluates the masks (Analytic).
//                   On llvmpipe: faster than PointSprites on the bundled paintings, level in
//                   the app, slower on the shallower synthetic Table 1 scenes
//                   (docs/rendering.md).
// Auto picks what the environment variable OVERCOAT_SPLAT_PRIMITIVE names when it is set
// (auto, instanced_quads, point_sprites, tile_compositor); otherwise TileCompositor on
// software renderers with OpenGL 4.3, PointSprites on older ones, InstancedQuads on GPUs.
//
// Brush masks (brush_textures.h) are read from the texture array (Textured) or evaluated
// from their formulas per pixel (Analytic, shaders/brush_masks.glsl); Auto picks Analytic
// on software renderers, where it measured faster than a texture fetch, Textured otherwise.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "render/brush_textures.h"
#include "render/gl_object.h"
#include "render/shader_program.h"
#include "render/splat.h"
#include "render/splat_tile_binner.h"

namespace overcoat {

enum class SplatPrimitive { Auto, InstancedQuads, PointSprites, TileCompositor };

enum class BrushMaskSource { Auto, Textured, Analytic };

// "auto", "instanced_quads", "point_sprites", "tile_compositor".
const char* splatPrimitiveName(SplatPrimitive primitive);
// The primitive a name names; throws ArgumentError at `where` (a flag, a variable) otherwise.
SplatPrimitive parseSplatPrimitive(const std::string& text, const std::string& where);
// "auto", "textured", "analytic".
const char* brushMaskSourceName(BrushMaskSource source);

struct SplatRendererOptions {
  SplatPrimitive primitive = SplatPrimitive::Auto;
  BrushMaskSource masks = BrushMaskSource::Auto;
  int brushTexturePixels = kBrushTipTexturePixels;  // brush mask resolution, texels a side
  // TileCompositor: a pixel stops compositing at this alpha (half an 8-bit step short of
  // opaque: nothing behind can change its 8-bit value by more than one). Above 1: never.
  float compositorOpaqueAlpha = 1.0f - 0.5f / 255.0f;
};

class SplatRenderer {
 public:
  // Compiles shaders/splat*.{vert,frag}, uploads the brush textures (brush_textures.h).
  // The context must be current. Throws GlError.
  explicit SplatRenderer(const GlFunctions& gl, const SplatRendererOptions& options = {});
  SplatRenderer(const SplatRenderer&) = delete;
  SplatRenderer& operator=(const SplatRenderer&) = delete;

  // The brush tip images splats of layer kBrushShapeCount + k are stamped with (tip k),
  // each of the renderer's brush texture size (SplatRendererOptions::brushTexturePixels,
  // kBrushTipTexturePixels by default). Uploads only when they changed. Throws
  // ArgumentError for more than kMaxBrushTips or a tip of another size.
  void setBrushTips(std::vector<BrushTexture> tips);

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
  // Whether the tile compositor keeps its working storage (bins, records) from frame to frame
  // (the default: fresh memory costs a page fault per page) or frees each piece once the GL
  // holds what it is for (a single still of a huge painting peaks lower).
  void setKeepWorkingMemory(bool on) { keepWorkingMemory_ = on; }
  // Fragments the last draw rasterised; 0 unless counting is on.
  std::uint64_t lastFragmentCount() const { return lastFragments_; }
  // Draw calls the last draw took (more than one when big splats interrupt the points).
  std::size_t lastDrawCalls() const { return lastDrawCalls_; }
  // TileCompositor: wall seconds of the last draw's CPU binning (after the gather every
  // primitive does), and its (tile, splat) entries.
  double lastBinSeconds() const { return lastBinSeconds_; }
  std::size_t lastTileEntries() const { return lastTileEntries_; }

 private:
  // Copies splat at(0), at(1), ... into the mapped instance buffer in parallel, marking
  // which are too big for a point, then draws them in order, in runs of one primitive.
  template <typename At>
  void upload(std::size_t count, At&& at, int widthPixels, int heightPixels);
  // The state every splat draw blends with (premultiplied over, the brush texture, no
  // depth), and the fragment count started; the end reads the count and restores the
  // viewport to the image.
  void beginBlendedDraw();
  void endBlendedDraw(int widthPixels, int heightPixels, const char* what);
  // TileCompositor: bins splats[order[0]], splats[order[1]], ... (an empty order: the splats
  // as they are) into tiles and composites them, reading them in place.
  void composite(std::span<const SplatInstance> splats, std::span<const std::uint32_t> order, int widthPixels,
                 int heightPixels);

  // The quad and point programs of one shader variant.
  struct Programs {
    Programs(const GlFunctions& gl, const std::vector<std::string>& defines);
    ShaderProgram quad, point;
    GLint quadImageSize = -1, pointViewport = -1;
  };
  // The tile compositor's program (compiled only when that primitive is in use).
  struct TileProgram {
    TileProgram(const GlFunctions& gl, const std::vector<std::string>& defines, float opaqueAlpha);
    ShaderProgram program;
    GLint viewport = -1, tileSize = -1, imageHeight = -1;
  };

  const GlFunctions& gl_;
  SplatPrimitive primitive_;
  BrushMaskSource masks_;
  float opaqueAlpha_;
  // Compiled again when the painting gains or loses brush tips (compilePrograms).
  std::unique_ptr<Programs> programs_;
  std::unique_ptr<TileProgram> tileProgram_;
  void compilePrograms();
  GlVertexArray quadVertexArray_, pointVertexArray_, tileVertexArray_;
  GlBuffer instances_, tileSplats_, tileEntries_, tiles_;
  GlTexture brushes_;
  int texturePixels_ = 0;
  std::vector<BrushTexture> tips_;  // the layers after the shapes
  // The tile record keeps the layer in x's lowest mantissa bits (splat_tile.frag).
  static constexpr std::uint32_t kTileLayerMask = 31u;
  static_assert(kBrushShapeCount + kMaxBrushTips <= static_cast<int>(kTileLayerMask) + 1);
  void uploadBrushLayers();
  GlQuery fragmentQuery_;
  std::size_t capacity_ = 0;      // splats the buffer holds
  float maxPointHalfPixels_ = 0;  // the largest point's half size, pixels
  std::vector<std::uint8_t> isQuad_;
  // One splat as splat_tile.frag reads it (std430, 16 bytes: each lane of every loop
  // iteration gathers it, so every word counts; 32 bytes with 16-bit colour measured 3-5%
  // slower). The colour is rounded to 8 bits, as each blend into the RGBA8 target rounds it
  // in the other primitives.
  struct TileSplatRecord {
    std::uint32_t xBitsAndLayer;  // x (image pixels) with its 5 lowest mantissa bits replaced by the layer
    float yPixels;
    std::uint32_t axisHalf2;      // the brush x axis over the radius, two halves
    std::uint32_t rgba8;          // premultiplied RGBA, unorm8 x 4
  };
  static_assert(sizeof(TileSplatRecord) == 16, "TileSplatRecord is read by splat_tile.frag with a 16-byte stride");
  std::vector<TileSplatRecord> tileRecords_;  // TileCompositor
  std::size_t tileBufferBytes_[3] = {0, 0, 0};  // capacity of tileSplats_, tileEntries_, tiles_
  SplatTileBins bins_;
  std::vector<std::uint32_t> tileList_;  // TileCompositor: (x, y, first entry, count) per non-empty tile
  double lastBinSeconds_ = 0;
  bool countFragments_ = false;
  bool keepWorkingMemory_ = true;
  std::size_t lastTileEntries_ = 0;
  std::uint64_t lastFragments_ = 0;
  std::size_t lastDrawCalls_ = 0;
};

}  // namespace overcoat
