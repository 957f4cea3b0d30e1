#include "render/gl_functions.h"

#include <cstdio>
#include <cstring>

#include "render/gl_error.h"

namespace overcoat {

GlFunctions loadGlFunctions(const GlProcLoader& load) {
  GlFunctions gl;
  // reinterpret_cast between function pointer types is how every GL loader works; the
  // pointers are only ever called through their true type.
#define OVERCOAT_GL_LOAD(type, name)                                                       \
  gl.name = reinterpret_cast<type>(load("gl" #name));                                      \
  if (!gl.name) throw GlError("GL loader", "the context does not provide gl" #name " (OpenGL 3.3 core needed)");
  OVERCOAT_GL_FUNCTIONS(OVERCOAT_GL_LOAD)
#undef OVERCOAT_GL_LOAD
  return gl;
}

bool isSoftwareRenderer(const GlFunctions& gl) {
  const GLubyte* s = gl.GetString(GL_RENDERER);
  if (!s) return true;
  const char* r = reinterpret_cast<const char*>(s);
  return std::strstr(r, "llvmpipe") || std::strstr(r, "softpipe") || std::strstr(r, "swrast");
}

void checkGlError(const GlFunctions& gl, const std::string& where) {
  const GLenum e = gl.GetError();
  if (e == GL_NO_ERROR) return;
  // Drain the rest so the next check starts clean.
  while (gl.GetError() != GL_NO_ERROR) {
  }
  char code[32];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(e));
  const char* name = e == GL_INVALID_ENUM        ? "invalid enum"
                     : e == GL_INVALID_VALUE     ? "invalid value"
                     : e == GL_INVALID_OPERATION ? "invalid operation"
                     : e == GL_OUT_OF_MEMORY     ? "out of memory"
                     : e == GL_INVALID_FRAMEBUFFER_OPERATION ? "invalid framebuffer operation"
                                                 : "error";
  throw GlError(where, std::string("GL ") + name + " (" + code + ")");
}

}  // namespace overcoat
