#include "render/splat_renderer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <cstring>

#include "render/brush_textures.h"
#include "render/gl_error.h"
#include "util/error.h"

namespace overcoat {

const char* splatPrimitiveName(SplatPrimitive primitive) {
  switch (primitive) {
    case SplatPrimitive::InstancedQuads: return "instanced_quads";
    case SplatPrimitive::PointSprites: return "point_sprites";
    case SplatPrimitive::TileCompositor: return "tile_compositor";
    default: return "auto";
  }
}

SplatPrimitive parseSplatPrimitive(const std::string& text, const std::string& where) {
  for (SplatPrimitive p : {SplatPrimitive::Auto, SplatPrimitive::InstancedQuads, SplatPrimitive::PointSprites,
                           SplatPrimitive::TileCompositor})
    if (text == splatPrimitiveName(p)) return p;
  throw ArgumentError(where, "unknown splat primitive '" + text +
                                 "' (expected auto, instanced_quads, point_sprites or tile_compositor)");
}

const char* brushMaskSourceName(BrushMaskSource source) {
  switch (source) {
    case BrushMaskSource::Textured: return "textured";
    case BrushMaskSource::Analytic: return "analytic";
    default: return "auto";
  }
}

namespace {

// The per-splat attributes of SplatInstance (32-byte stride); divisor 1 for instanced quads,
// 0 for points (one vertex per splat).
void bindSplatAttributes(const GlFunctions& gl, GLuint divisor) {
  constexpr GLsizei stride = sizeof(SplatInstance);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(SplatInstance, xPixels)));
  gl.VertexAttribDivisor(0, divisor);
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 4, GL_UNSIGNED_SHORT, GL_TRUE, stride,
                         reinterpret_cast<void*>(offsetof(SplatInstance, rgbaPremultiplied)));
  gl.VertexAttribDivisor(1, divisor);
  gl.EnableVertexAttribArray(2);
  gl.VertexAttribIPointer(2, 1, GL_UNSIGNED_INT, stride, reinterpret_cast<void*>(offsetof(SplatInstance, brushLayer)));
  gl.VertexAttribDivisor(2, divisor);
}

// How far the splat's quad reaches from its centre, pixels (with the anti-aliasing margin),
// for an axis-aligned point holding it.
float pointHalfSize(const SplatInstance& s) {
  // The square and the tip images fill their whole box; the other shapes the unit disc.
  const float reach = s.brushLayer >= static_cast<std::uint32_t>(BrushShape::Square)
                          ? std::abs(std::cos(s.angleRadians)) + std::abs(std::sin(s.angleRadians))
                          : 1.0f;
  return s.radiusPixels * reach + 0.5f;
}

// Storage buffers in fragment shaders (the tile compositor) are OpenGL 4.3.
bool hasOpenGl43(const GlFunctions& gl) {
  GLint major = 0, minor = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  return major > 4 || (major == 4 && minor >= 3);
}

SplatPrimitive chosenPrimitive(const GlFunctions& gl, SplatPrimitive asked) {
  if (asked == SplatPrimitive::Auto)
    if (const char* env = std::getenv("OVERCOAT_SPLAT_PRIMITIVE"); env && *env)
      asked = parseSplatPrimitive(env, "OVERCOAT_SPLAT_PRIMITIVE");
  if (asked == SplatPrimitive::TileCompositor && !hasOpenGl43(gl))
    throw GlError("splat renderer", std::string("the tile compositor needs OpenGL 4.3; this context is ") +
                                        reinterpret_cast<const char*>(gl.GetString(GL_VERSION)));
  if (asked != SplatPrimitive::Auto) return asked;
  if (!isSoftwareRenderer(gl)) return SplatPrimitive::InstancedQuads;
  return hasOpenGl43(gl) ? SplatPrimitive::TileCompositor : SplatPrimitive::PointSprites;
}

constexpr int kTileSizePixels = 4;

// IEEE half bits of f, rounded to nearest, subnormals kept (an axis component near zero
// is what sets the brush's angle).
std::uint16_t halfBits(float f) {
  std::uint32_t b = 0;
  std::memcpy(&b, &f, sizeof b);
  const std::uint32_t sign = (b >> 16) & 0x8000u;
  const int exponent = static_cast<int>((b >> 23) & 0xffu) - 127 + 15;
  const std::uint32_t mantissa = b & 0x7fffffu;
  if (exponent < -10) return static_cast<std::uint16_t>(sign);  // below the smallest subnormal half
  if (exponent <= 0) {
    // A subnormal half: the mantissa with its implicit bit, shifted down, rounded.
    const std::uint32_t full = mantissa | 0x800000u;
    const int shift = 14 - exponent;
    std::uint32_t h = full >> shift;
    if ((full >> (shift - 1)) & 1u) ++h;
    return static_cast<std::uint16_t>(sign | h);
  }
  if (exponent >= 31) return static_cast<std::uint16_t>(sign | 0x7bffu);  // the largest half
  std::uint32_t h = sign | (static_cast<std::uint32_t>(exponent) << 10) | (mantissa >> 13);
  if (mantissa & 0x1000u) ++h;  // round to nearest (a carry into the exponent is right)
  return static_cast<std::uint16_t>(h);
}

std::uint32_t unorm8(std::uint16_t v16) { return (static_cast<std::uint32_t>(v16) * 255u + 32767u) / 65535u; }

std::vector<std::string> maskDefines(BrushMaskSource source, bool brushTips) {
  if (source == BrushMaskSource::Textured) return {"OVERCOAT_TEXTURED_MASKS"};  // tips are layers like the rest
  if (brushTips) return {"OVERCOAT_BRUSH_TIPS"};
  return {};
}

// The uniforms of brush_masks.glsl: the texture unit, and the same bristle streaks the
// texture layers were made with.
void setBrushMaskUniforms(const GlFunctions& gl, const ShaderProgram& program) {
  float waves[9];
  const std::array<BristleWave, 3> bristle = bristleWaves(kDefaultBrushSeed);
  for (int k = 0; k < 3; ++k) {
    waves[3 * k] = static_cast<float>(bristle[k].frequency);
    waves[3 * k + 1] = static_cast<float>(bristle[k].phase);
    waves[3 * k + 2] = static_cast<float>(bristle[k].amplitude);
  }
  program.use();
  gl.Uniform1i(program.optionalUniform("brushes"), 0);
  gl.Uniform3fv(program.optionalUniform("bristleWaves"), 3, waves);
}

}  // namespace

SplatRenderer::Programs::Programs(const GlFunctions& gl, const std::vector<std::string>& defines)
    : quad(gl, "splat.vert", "splat.frag", defines), point(gl, "splat_point.vert", "splat_point.frag", defines) {
  setBrushMaskUniforms(gl, quad);
  setBrushMaskUniforms(gl, point);
  quadImageSize = quad.uniform("imageSizePixels");
  point.use();
  pointViewport = point.uniform("viewportPixels");
  gl.Uniform1i(point.uniform("squareLayer"), static_cast<GLint>(BrushShape::Square));
}

SplatRenderer::TileProgram::TileProgram(const GlFunctions& gl, const std::vector<std::string>& defines,
                                        float opaqueAlpha)
    : program(gl, "splat_tile.vert", "splat_tile.frag", defines) {
  setBrushMaskUniforms(gl, program);
  gl.Uniform1f(program.uniform("opaqueAlpha"), opaqueAlpha);
  viewport = program.uniform("viewportPixels");
  tileSize = program.uniform("tileSizePixels");
  imageHeight = program.uniform("imageHeightPixels");
}

SplatRenderer::SplatRenderer(const GlFunctions& gl, const SplatRendererOptions& options)
    : gl_(gl),
      primitive_(chosenPrimitive(gl, options.primitive)),
      // The compositor evaluates the masks: a texture fetch inside its per-pixel loop would
      // need explicit derivatives, and texture rims reach past the masks' support it bins by.
      masks_(primitive_ == SplatPrimitive::TileCompositor ? BrushMaskSource::Analytic
             : options.masks != BrushMaskSource::Auto     ? options.masks
             : isSoftwareRenderer(gl)                     ? BrushMaskSource::Analytic
                                                          : BrushMaskSource::Textured),
      opaqueAlpha_(options.compositorOpaqueAlpha),
      quadVertexArray_(gl),
      pointVertexArray_(gl),
      tileVertexArray_(gl),
      instances_(gl),
      tileSplats_(gl),
      tileEntries_(gl),
      tiles_(gl),
      brushes_(gl),
      fragmentQuery_(gl) {
  gl.BindBuffer(GL_ARRAY_BUFFER, instances_.id());
  gl.BindVertexArray(quadVertexArray_.id());
  bindSplatAttributes(gl, 1);
  gl.BindVertexArray(pointVertexArray_.id());
  bindSplatAttributes(gl, 0);
  compilePrograms();
  if (primitive_ == SplatPrimitive::TileCompositor) {
    gl.BindVertexArray(tileVertexArray_.id());
    gl.BindBuffer(GL_ARRAY_BUFFER, tiles_.id());
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribIPointer(0, 4, GL_UNSIGNED_INT, 4 * sizeof(std::uint32_t), nullptr);
  }
  gl.BindVertexArray(0);

  GLfloat pointRange[2] = {1.0f, 1.0f};
  gl.GetFloatv(GL_POINT_SIZE_RANGE, pointRange);
  maxPointHalfPixels_ = 0.5f * std::max(pointRange[1], 1.0f);

  texturePixels_ = options.brushTexturePixels;
  uploadBrushLayers();
  checkGlError(gl, "splat renderer setup");
}

void SplatRenderer::setBrushTips(std::vector<BrushTexture> tips) {
  if (tips.size() > static_cast<std::size_t>(kMaxBrushTips))
    throw ArgumentError("setBrushTips", std::to_string(tips.size()) + " brush tips; at most " +
                                            std::to_string(kMaxBrushTips) + " are drawn");
  for (const BrushTexture& t : tips)
    if (t.sizePixels != texturePixels_ || t.coverage.size() != static_cast<std::size_t>(t.sizePixels) * t.sizePixels)
      throw ArgumentError("setBrushTips", "a brush tip of " + std::to_string(t.sizePixels) + " texels; the renderer's are " +
                                              std::to_string(texturePixels_));
  if (tips.size() == tips_.size() &&
      std::equal(tips.begin(), tips.end(), tips_.begin(), [](const BrushTexture& a, const BrushTexture& b) { return a.coverage == b.coverage; }))
    return;  // the same images: nothing to upload
  const bool recompile = tips.empty() != tips_.empty();
  tips_ = std::move(tips);
  uploadBrushLayers();
  if (recompile) compilePrograms();
  checkGlError(gl_, "brush tip upload");
}

void SplatRenderer::compilePrograms() {
  const std::vector<std::string> defines = maskDefines(masks_, !tips_.empty());
  programs_ = std::make_unique<Programs>(gl_, defines);
  if (primitive_ == SplatPrimitive::TileCompositor) tileProgram_ = std::make_unique<TileProgram>(gl_, defines, opaqueAlpha_);
}

void SplatRenderer::uploadBrushLayers() {
  // One layer per BrushShape, then the tips, mipmapped: splats range from 1 pixel to the
  // whole image.
  const int texels = texturePixels_;
  std::vector<BrushTexture> layers = makeBrushTextures(texels);
  layers.insert(layers.end(), tips_.begin(), tips_.end());
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D_ARRAY, brushes_.id());
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R8, texels, texels, static_cast<GLsizei>(layers.size()), 0, GL_RED,
                 GL_UNSIGNED_BYTE, nullptr);
  for (std::size_t layer = 0; layer < layers.size(); ++layer)
    gl_.TexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, static_cast<GLint>(layer), texels, texels, 1, GL_RED,
                      GL_UNSIGNED_BYTE, layers[layer].coverage.data());
  gl_.GenerateMipmap(GL_TEXTURE_2D_ARRAY);
  gl_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  // Outside the mask is zero coverage (the default border colour), for the quad's margin.
  gl_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  gl_.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
}

void SplatRenderer::beginBlendedDraw() {
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D_ARRAY, brushes_.id());
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_CULL_FACE);
  gl_.Enable(GL_BLEND);
  gl_.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // over, premultiplied
  if (countFragments_) gl_.BeginQuery(GL_SAMPLES_PASSED, fragmentQuery_.id());
}

void SplatRenderer::endBlendedDraw(int widthPixels, int heightPixels, const char* what) {
  if (countFragments_) {
    gl_.EndQuery(GL_SAMPLES_PASSED);
    GLuint64 samples = 0;
    gl_.GetQueryObjectui64v(fragmentQuery_.id(), GL_QUERY_RESULT, &samples);
    lastFragments_ = samples;
  }
  gl_.BindVertexArray(0);
  gl_.Viewport(0, 0, widthPixels, heightPixels);
  checkGlError(gl_, what);
}

template <typename At>
void SplatRenderer::upload(std::size_t count, At&& at, int widthPixels, int heightPixels) {
  lastFragments_ = 0;
  lastDrawCalls_ = 0;
  if (count == 0) return;
  const bool points = primitive_ == SplatPrimitive::PointSprites;
  // Points are culled by their centre: the viewport grows by the largest point's half size
  // so that every point that can touch the image keeps its centre inside (rasterisation
  // stays within the framebuffer). Near the viewport size limit the margin is smaller, and
  // splats that do not fit it go as quads.
  GLint maxViewport[2] = {0, 0};
  gl_.GetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  const int margin = std::clamp(static_cast<int>(std::floor(maxPointHalfPixels_)), 0,
                                (std::min(maxViewport[0], maxViewport[1]) - std::max(widthPixels, heightPixels)) / 2);
  const float pointLimit = std::min(maxPointHalfPixels_, static_cast<float>(margin));

  gl_.BindBuffer(GL_ARRAY_BUFFER, instances_.id());
  // Orphan the old storage (no wait on a draw still reading it), then write in place.
  capacity_ = std::max(capacity_, count);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_ * sizeof(SplatInstance)), nullptr, GL_STREAM_DRAW);
  void* mapped = gl_.MapBufferRange(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(count * sizeof(SplatInstance)),
                                    GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
  if (!mapped) throw GlError("splat renderer", "cannot map the instance buffer (" + std::to_string(count) + " splats)");
  SplatInstance* out = static_cast<SplatInstance*>(mapped);
  isQuad_.assign(points ? count : 0, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1 << 13), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const SplatInstance& s = at(i);
      out[i] = s;
      if (points) isQuad_[i] = pointHalfSize(s) > pointLimit;
    }
  });
  const Programs& programs = *programs_;
  if (!gl_.UnmapBuffer(GL_ARRAY_BUFFER)) throw GlError("splat renderer", "the instance buffer was lost while mapped");

  const float w = static_cast<float>(widthPixels), h = static_cast<float>(heightPixels);
  beginBlendedDraw();

  const auto drawQuads = [&](std::size_t first, std::size_t n) {
    programs.quad.use();
    gl_.Uniform2f(programs.quadImageSize, w, h);
    gl_.Viewport(0, 0, widthPixels, heightPixels);
    gl_.BindVertexArray(quadVertexArray_.id());
    // Instanced attributes start at the base instance: rebind with an offset (no
    // glDrawArraysInstancedBaseInstance in 3.3).
    gl_.BindBuffer(GL_ARRAY_BUFFER, instances_.id());
    constexpr GLsizei stride = sizeof(SplatInstance);
    const std::size_t base = first * sizeof(SplatInstance);
    gl_.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(base + offsetof(SplatInstance, xPixels)));
    gl_.VertexAttribPointer(1, 4, GL_UNSIGNED_SHORT, GL_TRUE, stride,
                            reinterpret_cast<void*>(base + offsetof(SplatInstance, rgbaPremultiplied)));
    gl_.VertexAttribIPointer(2, 1, GL_UNSIGNED_INT, stride, reinterpret_cast<void*>(base + offsetof(SplatInstance, brushLayer)));
    gl_.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(n));
    ++lastDrawCalls_;
  };
  const auto drawPoints = [&](std::size_t first, std::size_t n) {
    programs.point.use();
    const float m = static_cast<float>(margin);
    gl_.Uniform4f(programs.pointViewport, -m, -m, w + 2 * m, h + 2 * m);
    gl_.Viewport(-margin, -margin, widthPixels + 2 * margin, heightPixels + 2 * margin);
    gl_.Enable(GL_PROGRAM_POINT_SIZE);
    gl_.BindVertexArray(pointVertexArray_.id());
    gl_.DrawArrays(GL_POINTS, static_cast<GLint>(first), static_cast<GLsizei>(n));
    ++lastDrawCalls_;
  };

  if (!points) {
    drawQuads(0, count);
  } else {
    // Runs of points and of quads, in order.
    std::size_t start = 0;
    for (std::size_t i = 1; i <= count; ++i) {
      if (i < count && isQuad_[i] == isQuad_[start]) continue;
      if (isQuad_[start]) drawQuads(start, i - start);
      else drawPoints(start, i - start);
      start = i;
    }
  }
  endBlendedDraw(widthPixels, heightPixels, "drawing splats");
}

void SplatRenderer::composite(std::span<const SplatInstance> splats, std::span<const std::uint32_t> order,
                              int widthPixels, int heightPixels) {
  const std::size_t count = order.empty() ? splats.size() : order.size();
  const auto at = [&](std::size_t i) -> const SplatInstance& { return order.empty() ? splats[i] : splats[order[i]]; };
  lastFragments_ = 0;
  lastDrawCalls_ = 0;
  lastBinSeconds_ = 0;
  lastTileEntries_ = 0;
  if (count == 0 || widthPixels <= 0 || heightPixels <= 0) return;
  tileRecords_.resize(count);
  TileSplatRecord* records = tileRecords_.data();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1 << 13), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const SplatInstance& s = at(i);
      const float perPixel = 1.0f / std::max(s.radiusPixels, 1e-6f);
      TileSplatRecord& c = records[i];
      std::uint32_t xBits = 0;
      std::memcpy(&xBits, &s.xPixels, sizeof xBits);
      c.xBitsAndLayer = (xBits & ~kTileLayerMask) | std::min(s.brushLayer, kTileLayerMask);
      c.yPixels = s.yPixels;
      c.axisHalf2 = std::uint32_t(halfBits(std::cos(s.angleRadians) * perPixel)) |
                    std::uint32_t(halfBits(std::sin(s.angleRadians) * perPixel)) << 16;
      c.rgba8 = unorm8(s.rgbaPremultiplied[0]) | unorm8(s.rgbaPremultiplied[1]) << 8 |
                unorm8(s.rgbaPremultiplied[2]) << 16 | unorm8(s.rgbaPremultiplied[3]) << 24;
    }
  });
  // Binning, timed apart: the gather above is what every primitive does (into its buffer).
  const auto binStart = std::chrono::steady_clock::now();
  bins_.tileSizePixels = kTileSizePixels;
  bins_.keepWorkingStorage = keepWorkingMemory_;
  binSplatsIntoTiles(splats, order, widthPixels, heightPixels, bins_);
  tileList_.clear();
  for (int ty = 0; ty < bins_.tilesDown; ++ty)
    for (int tx = 0; tx < bins_.tilesAcross; ++tx) {
      const std::size_t t = static_cast<std::size_t>(tx) + static_cast<std::size_t>(ty) * bins_.tilesAcross;
      const std::uint32_t first = bins_.tileStart[t], n = bins_.tileStart[t + 1] - first;
      if (n == 0) continue;
      tileList_.insert(tileList_.end(), {static_cast<std::uint32_t>(tx), static_cast<std::uint32_t>(ty), first, n});
    }
  lastBinSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - binStart).count();
  lastTileEntries_ = bins_.entries.size();
  const auto release = [](auto& v) { std::remove_reference_t<decltype(v)>().swap(v); };
  if (tileList_.empty()) {
    if (!keepWorkingMemory_) release(tileRecords_);
    return;
  }

  // Beyond what this context can hold (a storage block over its limit, or an image so near
  // the viewport limit that the tiles' margin does not fit): this frame as instanced quads.
  GLint maxViewport[2] = {0, 0}, maxBlockBytes = 0;
  gl_.GetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  gl_.GetIntegerv(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlockBytes);
  const std::size_t blockLimit = static_cast<std::size_t>(std::max(maxBlockBytes, 0));
  if (std::min(maxViewport[0], maxViewport[1]) - std::max(widthPixels, heightPixels) < 2 * kTileSizePixels ||
      count * sizeof(TileSplatRecord) > blockLimit || bins_.entries.size() * sizeof(std::uint32_t) > blockLimit) {
    if (!keepWorkingMemory_) {  // the quads are drawn from the splats
      release(tileRecords_);
      release(bins_.entries);
    }
    upload(count, at, widthPixels, heightPixels);
    return;
  }

  // Storage is grown, not orphaned, each frame: fresh buffer memory costs a page fault per
  // page on llvmpipe, where the buffer is plain memory.
  const auto uploadBuffer = [&](GLenum target, const GlBuffer& buffer, std::size_t& capacity, const void* data,
                                std::size_t bytes) {
    gl_.BindBuffer(target, buffer.id());
    if (bytes > capacity) {
      capacity = bytes + bytes / 4;
      gl_.BufferData(target, static_cast<GLsizeiptr>(capacity), nullptr, GL_DYNAMIC_DRAW);
    }
    gl_.BufferSubData(target, 0, static_cast<GLsizeiptr>(bytes), data);
  };
  uploadBuffer(GL_SHADER_STORAGE_BUFFER, tileSplats_, tileBufferBytes_[0], tileRecords_.data(),
               count * sizeof(TileSplatRecord));
  uploadBuffer(GL_SHADER_STORAGE_BUFFER, tileEntries_, tileBufferBytes_[1], bins_.entries.data(),
               bins_.entries.size() * sizeof(std::uint32_t));
  uploadBuffer(GL_ARRAY_BUFFER, tiles_, tileBufferBytes_[2], tileList_.data(), tileList_.size() * sizeof(std::uint32_t));
  gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, tileSplats_.id());
  gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, tileEntries_.id());
  if (!keepWorkingMemory_) {
    release(tileRecords_);
    release(bins_.entries);
  }

  // Points are culled by their centre, and the last tile's centre may lie past the image's
  // edge: the viewport grows by a tile on every side.
  const int margin = kTileSizePixels;
  const float w = static_cast<float>(widthPixels), h = static_cast<float>(heightPixels), m = static_cast<float>(margin);
  const TileProgram& tiles = *tileProgram_;
  tiles.program.use();
  gl_.Uniform4f(tiles.viewport, -m, -m, w + 2 * m, h + 2 * m);
  gl_.Uniform1f(tiles.tileSize, static_cast<float>(kTileSizePixels));
  gl_.Uniform1f(tiles.imageHeight, h);
  beginBlendedDraw();  // the tile's sum, over what is there
  gl_.Enable(GL_PROGRAM_POINT_SIZE);
  gl_.Viewport(-margin, -margin, widthPixels + 2 * margin, heightPixels + 2 * margin);
  gl_.BindVertexArray(tileVertexArray_.id());
  gl_.DrawArrays(GL_POINTS, 0, static_cast<GLsizei>(tileList_.size() / 4));
  ++lastDrawCalls_;
  endBlendedDraw(widthPixels, heightPixels, "compositing splat tiles");
}

void SplatRenderer::draw(const SplatList& splats, const std::vector<std::uint32_t>& order, int w, int h) {
  const auto at = [&](std::size_t i) -> const SplatInstance& { return splats.splats[order[i]]; };
  // An empty order draws nothing (composite reads an empty order as the splats as they are).
  if (primitive_ == SplatPrimitive::TileCompositor)
    composite(order.empty() ? std::span<const SplatInstance>() : std::span<const SplatInstance>(splats.splats), order, w, h);
  else upload(order.size(), at, w, h);
}

void SplatRenderer::drawInstances(std::span<const SplatInstance> instances, int w, int h) {
  const auto at = [&](std::size_t i) -> const SplatInstance& { return instances[i]; };
  if (primitive_ == SplatPrimitive::TileCompositor) composite(instances, {}, w, h);
  else upload(instances.size(), at, w, h);
}

}  // namespace overcoat
