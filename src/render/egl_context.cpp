#include "render/egl_context.h"

#include "render/gl_error.h"

#ifdef OVERCOAT_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <vector>
#endif

namespace overcoat {

#ifdef OVERCOAT_HAVE_EGL
namespace {

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {
    makeCurrent();
    initializeFunctions([](const char* name) { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); });
  }
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  void makeCurrent() override {
    // Surfaceless (EGL_KHR_surfaceless_context): all drawing goes to RenderTargets.
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw GlError("EGL context", "eglMakeCurrent failed");
  }
  Eigen::Vector2i framebufferSizePixels() const override { return {0, 0}; }
  std::string backendName() const override { return "egl"; }

 private:
  EGLDisplay display_;
  EGLContext context_;
};

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// A 3.3 core context on `display`, or nullptr (and the display terminated).
std::unique_ptr<GlContext> tryDisplay(EGLDisplay display, bool requireHardware) {
  if (display == EGL_NO_DISPLAY) return nullptr;
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return nullptr;
  if (!hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context") ||
      !eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    return nullptr;
  }
  EGLConfig config = nullptr;
  const bool noConfig = hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
  if (!noConfig) {
    const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(display, want, &config, 1, &count) || count < 1) {
      eglTerminate(display);
      return nullptr;
    }
  }
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, noConfig ? EGL_NO_CONFIG_KHR : config, EGL_NO_CONTEXT, attribs);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    return nullptr;
  }
  std::unique_ptr<GlContext> made;
  try {
    made = std::make_unique<EglContext>(display, context);  // owns display and context now
  } catch (const GlError&) {
    // The constructor threw, so no destructor runs: release here.
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
    eglTerminate(display);
    return nullptr;
  }
  if (requireHardware && made->isSoftwareRenderer()) return nullptr;
  return made;
}

}  // namespace

bool eglBackendAvailable() { return true; }

std::unique_ptr<GlContext> createEglContext(bool requireHardware) {
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) throw GlError("EGL context", "eglGetPlatformDisplayEXT is not available");

  // Devices first: on a GPU machine without a display server this is the only way in.
  if (hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLint count = 0;
    if (queryDevices && queryDevices(0, nullptr, &count) && count > 0) {
      std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
      queryDevices(count, devices.data(), &count);
      for (EGLint i = 0; i < count; ++i)
        if (auto c = tryDisplay(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), requireHardware))
          return c;
    }
  }
  if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
    if (auto c = tryDisplay(getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                            requireHardware))
      return c;
  throw GlError("EGL context", requireHardware ? "no EGL device gives a hardware OpenGL 3.3 core context"
                                               : "no EGL display gives an OpenGL 3.3 core context");
}

#else

bool eglBackendAvailable() { return false; }

std::unique_ptr<GlContext> createEglContext(bool) {
  throw GlError("EGL context", "this build has no EGL backend (libEGL was not found)");
}

#endif

}  // namespace overcoat
