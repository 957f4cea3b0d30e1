#include "render/osmesa_context.h"

#include <GL/osmesa.h>

#include <vector>

#include "render/gl_error.h"

namespace overcoat {
namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    // Core profile, 3.3 or newer; no depth or stencil in the default framebuffer since
    // everything is drawn into RenderTargets.
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_) throw GlError("OSMesa context", "OSMesaCreateContextAttribs failed to create an OpenGL 3.3 core context");
    try {
      makeCurrent();
      initializeFunctions([](const char* name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); });
    } catch (...) {
      OSMesaDestroyContext(context_);
      throw;
    }
  }
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }

  void makeCurrent() override {
    // OSMesa needs a colour buffer to make a context current; a 1x1 one is enough.
    if (!OSMesaMakeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1))
      throw GlError("OSMesa context", "OSMesaMakeCurrent failed");
  }
  Eigen::Vector2i framebufferSizePixels() const override { return {0, 0}; }
  std::string backendName() const override { return "osmesa"; }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> pixel_ = std::vector<unsigned char>(4, 0);
};

}  // namespace

std::unique_ptr<GlContext> createOsMesaContext() { return std::make_unique<OsMesaContext>(); }

}  // namespace overcoat
