#pragma once
// The one small interface that hides where GL comes from: a headless OSMesa context
// (llvmpipe), a headless EGL context (a GPU where one exists), or a GLFW window (the app).
// The renderer only needs the entry points (gl()) and a current context; it draws into its
// own RenderTarget, so a headless context needs no default framebuffer of any size.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "render/gl_functions.h"

namespace overcoat {

enum class GlBackend { Auto, OsMesa, Egl };

// "auto" / "osmesa" / "egl".
const char* glBackendName(GlBackend backend);
// Parses "auto", "osmesa" or "egl"; throws ArgumentError (naming `where`) otherwise.
GlBackend parseGlBackend(const std::string& text, const std::string& where);

class GlContext {
 public:
  GlContext() = default;
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes the context current on the calling thread. Throws GlError on failure.
  virtual void makeCurrent() = 0;
  // Size of the default framebuffer in pixels (a window's client area); {0, 0} for a
  // headless context, which renders only into RenderTargets.
  virtual Eigen::Vector2i framebufferSizePixels() const = 0;
  // Presents the default framebuffer (a window's swap); headless contexts do nothing.
  virtual void swapBuffers() {}
  // "osmesa", "egl", "glfw".
  virtual std::string backendName() const = 0;

  // The entry points, loaded once for this context.
  const GlFunctions& gl() const { return gl_; }
  // "llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6 via osmesa".
  std::string describe() const;
  // True for Mesa's software rasterisers (llvmpipe, softpipe, swrast).
  bool isSoftwareRenderer() const;

 protected:
  // Derived constructors call this once the context is current; it loads gl() and checks
  // that the context is OpenGL 3.3 or newer (throws GlError otherwise).
  void initializeFunctions(const GlProcLoader& load);

 private:
  GlFunctions gl_;
};

// A headless context. Auto: the environment variable OVERCOAT_GL_BACKEND (osmesa or egl)
// if set; else an EGL context on a hardware device if there is one; else OSMesa.
// Throws GlError when the requested backend cannot give an OpenGL 3.3 core context.
std::unique_ptr<GlContext> createHeadlessContext(GlBackend backend = GlBackend::Auto);

}  // namespace overcoat
