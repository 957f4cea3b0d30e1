#include "render/gl_context.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "render/egl_context.h"
#include "render/gl_error.h"
#include "render/osmesa_context.h"
#include "util/error.h"

namespace overcoat {

const char* glBackendName(GlBackend backend) {
  switch (backend) {
    case GlBackend::OsMesa: return "osmesa";
    case GlBackend::Egl: return "egl";
    default: return "auto";
  }
}

GlBackend parseGlBackend(const std::string& text, const std::string& where) {
  if (text == "auto") return GlBackend::Auto;
  if (text == "osmesa") return GlBackend::OsMesa;
  if (text == "egl") return GlBackend::Egl;
  throw ArgumentError(where, "unknown GL backend '" + text + "' (expected auto, osmesa or egl)");
}

void GlContext::initializeFunctions(const GlProcLoader& load) {
  gl_ = loadGlFunctions(load);
  GLint major = 0, minor = 0;
  gl_.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl_.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major < 3 || (major == 3 && minor < 3)) {
    char text[96];
    std::snprintf(text, sizeof text, "OpenGL %d.%d context; 3.3 core or newer is needed", major, minor);
    throw GlError(backendName() + " context", text);
  }
}

std::string GlContext::describe() const {
  const auto str = [this](GLenum e) {
    const GLubyte* s = gl_.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION) + " via " + backendName();
}

bool GlContext::isSoftwareRenderer() const { return overcoat::isSoftwareRenderer(gl_); }

std::unique_ptr<GlContext> createHeadlessContext(GlBackend backend) {
  if (backend == GlBackend::Auto) {
    if (const char* env = std::getenv("OVERCOAT_GL_BACKEND"); env && *env)
      backend = parseGlBackend(env, "OVERCOAT_GL_BACKEND");
  }
  if (backend == GlBackend::OsMesa) return createOsMesaContext();
  if (backend == GlBackend::Egl) {
    if (!eglBackendAvailable()) throw GlError("EGL context", "this build has no EGL backend (libEGL was not found)");
    return createEglContext(/*requireHardware=*/false);
  }
  // Auto: a GPU through EGL where there is one; Mesa's software EGL would only duplicate
  // OSMesa, which is the documented headless path.
  if (eglBackendAvailable()) {
    try {
      if (auto egl = createEglContext(/*requireHardware=*/true)) return egl;
    } catch (const GlError&) {
      // No usable hardware device: fall through to OSMesa.
    }
  }
  return createOsMesaContext();
}

}  // namespace overcoat
