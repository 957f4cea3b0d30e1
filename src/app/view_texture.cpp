#include "app/view_texture.h"

#include <GLFW/glfw3.h>

#include <cstring>

#include "render/gl_error.h"

namespace overcoat::app {

ViewTexture::ViewTexture(const GlContext& context) : gl_(context.gl()) {
  // glTexImage2D is not in the renderer's table (it never needs one); this window's
  // context has it.
  texImage2D_ = reinterpret_cast<PFNGLTEXIMAGE2DPROC>(glfwGetProcAddress("glTexImage2D"));
  if (!texImage2D_) throw GlError("view texture", "the window's GL context has no glTexImage2D");
  blitFramebuffer_ = reinterpret_cast<PFNGLBLITFRAMEBUFFERPROC>(glfwGetProcAddress("glBlitFramebuffer"));
  framebufferTexture2D_ = reinterpret_cast<PFNGLFRAMEBUFFERTEXTURE2DPROC>(glfwGetProcAddress("glFramebufferTexture2D"));
  if (!blitFramebuffer_ || !framebufferTexture2D_)
    throw GlError("view texture", "the window's GL context has no glBlitFramebuffer or glFramebufferTexture2D");
  gl_.GenTextures(1, &texture_);
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

ViewTexture::~ViewTexture() {
  if (framebuffer_) gl_.DeleteFramebuffers(1, &framebuffer_);
  gl_.DeleteTextures(1, &texture_);
}

void ViewTexture::copyFrom(const RenderTarget& target) {
  const int w = target.width(), h = target.height();
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  if (w != width_ || h != height_) {
    texImage2D_(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    width_ = w;
    height_ = h;
  }
  if (!framebuffer_) gl_.GenFramebuffers(1, &framebuffer_);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
  framebufferTexture2D_(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, target.framebufferId());
  // GL keeps the bottom row first; the UI draws v = 0 at the top: flip while copying.
  blitFramebuffer_(0, 0, w, h, 0, h, w, 0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  checkGlError(gl_, "copying the view into its texture");
}

void ViewTexture::upload(const RgbaImage& image) {
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Row 0 is the top: texture coordinate v = 0 is then the top, which is how the UI draws it.
  texImage2D_(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
              image.pixels.data());
  width_ = image.width;
  height_ = image.height;
}

RgbaImage readWindowFramebuffer(const GlContext& context) {
  const GlFunctions& gl = context.gl();
  const Eigen::Vector2i size = context.framebufferSizePixels();
  RgbaImage image(size.x(), size.y());
  if (size.x() <= 0 || size.y() <= 0) return image;
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.ReadBuffer(GL_BACK);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> bottomUp(image.pixels.size());
  gl.ReadPixels(0, 0, size.x(), size.y(), GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  checkGlError(gl, "reading the window framebuffer");
  const std::size_t row = static_cast<std::size_t>(size.x()) * 4;
  for (int y = 0; y < size.y(); ++y)
    std::memcpy(image.pixels.data() + static_cast<std::size_t>(y) * row,
                bottomUp.data() + static_cast<std::size_t>(size.y() - 1 - y) * row, row);
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  return image;
}

}  // namespace overcoat::app
