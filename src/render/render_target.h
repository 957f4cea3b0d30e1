#pragma once
// An offscreen framebuffer the renderer draws into: RGBA8 colour (premultiplied alpha) and
// a 24-bit depth buffer for the proxy preview. The same on every backend, so OSMesa, EGL
// and a window (which blits or reads it) render identically.

#include "render/gl_object.h"
#include "render/rgba_image.h"

namespace overcoat {

class RenderTarget {
 public:
  // widthPixels x heightPixels. Throws GlError when the size exceeds the implementation's
  // renderbuffer limit or the framebuffer is incomplete.
  RenderTarget(const GlFunctions& gl, int widthPixels, int heightPixels);

  // Binds it for drawing and sets the viewport to the whole target.
  void bind() const;
  // Reads the colour buffer back (after the draw has finished), top row first.
  RgbaImage readPixels() const;

  int width() const { return width_; }
  int height() const { return height_; }
  GLuint framebufferId() const { return framebuffer_.id(); }

 private:
  const GlFunctions& gl_;
  int width_, height_;
  GlFramebuffer framebuffer_;
  GlRenderbuffer color_, depth_;
};

}  // namespace overcoat
