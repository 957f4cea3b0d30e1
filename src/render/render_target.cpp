#include "render/render_target.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "render/gl_error.h"

namespace overcoat {

RenderTarget::RenderTarget(const GlFunctions& gl, int w, int h)
    : gl_(gl), width_(w), height_(h), framebuffer_(gl), color_(gl), depth_(gl) {
  GLint maxSize = 0, maxViewport[2] = {0, 0};
  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  const int limit = std::min({maxSize, maxViewport[0], maxViewport[1]});
  if (w < 1 || h < 1 || w > limit || h > limit)
    throw GlError("render target", std::to_string(w) + "x" + std::to_string(h) +
                                       " pixels is outside what this OpenGL can render (1 to " +
                                       std::to_string(limit) + " per side)");
  gl.BindRenderbuffer(GL_RENDERBUFFER, color_.id());
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  gl.BindRenderbuffer(GL_RENDERBUFFER, depth_.id());
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  checkGlError(gl, "render target " + std::to_string(w) + "x" + std::to_string(h));
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("render target", "framebuffer incomplete (status " + std::to_string(status) + ")");
}

void RenderTarget::bind() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  const GLenum attachment = GL_COLOR_ATTACHMENT0;
  gl_.DrawBuffers(1, &attachment);
  gl_.Viewport(0, 0, width_, height_);
}

RgbaImage RenderTarget::readPixels() const {
  RgbaImage image(width_, height_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
  checkGlError(gl_, "reading the rendered image");
  // GL rows run bottom to top; images here run top to bottom.
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < height_ / 2; ++y) {
    std::uint8_t* a = image.pixels.data() + y * row;
    std::uint8_t* b = image.pixels.data() + (height_ - 1 - y) * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
  return image;
}

}  // namespace overcoat
