#pragma once
// Owning handles for GL objects (buffers, vertex arrays, textures, renderbuffers,
// framebuffers, queries): created on construction, deleted on destruction, movable, never
// copied. The context must be current wherever they are created, used and destroyed.

#include <utility>

#include "render/gl_functions.h"

namespace overcoat {

enum class GlObjectKind { Buffer, VertexArray, Texture, Renderbuffer, Framebuffer, Query };

template <GlObjectKind Kind>
class GlObject {
 public:
  GlObject() = default;
  explicit GlObject(const GlFunctions& gl) : gl_(&gl) {
    if constexpr (Kind == GlObjectKind::Buffer) gl.GenBuffers(1, &id_);
    if constexpr (Kind == GlObjectKind::VertexArray) gl.GenVertexArrays(1, &id_);
    if constexpr (Kind == GlObjectKind::Texture) gl.GenTextures(1, &id_);
    if constexpr (Kind == GlObjectKind::Renderbuffer) gl.GenRenderbuffers(1, &id_);
    if constexpr (Kind == GlObjectKind::Framebuffer) gl.GenFramebuffers(1, &id_);
    if constexpr (Kind == GlObjectKind::Query) gl.GenQueries(1, &id_);
  }
  ~GlObject() { reset(); }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GlObject(GlObject&& o) noexcept : gl_(o.gl_), id_(std::exchange(o.id_, 0)) {}
  GlObject& operator=(GlObject&& o) noexcept {
    if (this != &o) {
      reset();
      gl_ = o.gl_;
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }

  GLuint id() const { return id_; }

  void reset() {
    if (!id_) return;
    if constexpr (Kind == GlObjectKind::Buffer) gl_->DeleteBuffers(1, &id_);
    if constexpr (Kind == GlObjectKind::VertexArray) gl_->DeleteVertexArrays(1, &id_);
    if constexpr (Kind == GlObjectKind::Texture) gl_->DeleteTextures(1, &id_);
    if constexpr (Kind == GlObjectKind::Renderbuffer) gl_->DeleteRenderbuffers(1, &id_);
    if constexpr (Kind == GlObjectKind::Framebuffer) gl_->DeleteFramebuffers(1, &id_);
    if constexpr (Kind == GlObjectKind::Query) gl_->DeleteQueries(1, &id_);
    id_ = 0;
  }

 private:
  const GlFunctions* gl_ = nullptr;
  GLuint id_ = 0;
};

using GlBuffer = GlObject<GlObjectKind::Buffer>;
using GlVertexArray = GlObject<GlObjectKind::VertexArray>;
using GlTexture = GlObject<GlObjectKind::Texture>;
using GlRenderbuffer = GlObject<GlObjectKind::Renderbuffer>;
using GlFramebuffer = GlObject<GlObjectKind::Framebuffer>;
using GlQuery = GlObject<GlObjectKind::Query>;

}  // namespace overcoat
