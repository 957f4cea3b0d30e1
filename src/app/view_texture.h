#pragma once
// The rendered painting as a GL texture the UI draws behind its panels, and the window's
// framebuffer read back for --screenshot.

#include <GL/glcorearb.h>

#include "render/gl_context.h"
#include "render/render_target.h"
#include "render/rgba_image.h"

namespace overcoat::app {

class ViewTexture {
 public:
  // The context must be current. Throws GlError when glTexImage2D cannot be loaded.
  explicit ViewTexture(const GlContext& context);
  ~ViewTexture();
  ViewTexture(const ViewTexture&) = delete;
  ViewTexture& operator=(const ViewTexture&) = delete;

  // Uploads `image` (rows top first, as the renderer gives them; premultiplied).
  void upload(const RgbaImage& image);
  // Copies the target's colour on the GPU (flipped so row 0 is the top, as upload() leaves
  // it): no readback. Leaves the default framebuffer bound. Throws GlError on failure.
  void copyFrom(const RenderTarget& target);
  GLuint id() const { return texture_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  const GlFunctions& gl_;
  PFNGLTEXIMAGE2DPROC texImage2D_ = nullptr;
  PFNGLBLITFRAMEBUFFERPROC blitFramebuffer_ = nullptr;
  PFNGLFRAMEBUFFERTEXTURE2DPROC framebufferTexture2D_ = nullptr;
  GLuint texture_ = 0;
  GLuint framebuffer_ = 0;  // the texture as a draw target, for copyFrom()
  int width_ = 0, height_ = 0;
};

// Reads the default framebuffer's back buffer (what the next swap shows), top row first,
// alpha forced opaque. Throws GlError on failure.
RgbaImage readWindowFramebuffer(const GlContext& context);

}  // namespace overcoat::app
