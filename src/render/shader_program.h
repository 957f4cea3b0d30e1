#pragma once
// A linked GLSL program built from the shaders in shaders/ (embedded at build time, so an
// installed binary needs no source tree).

#include <string>
#include <vector>

#include "render/gl_functions.h"

namespace overcoat {

// The text of shaders/<name> (e.g. "splat.vert") as it was at build time.
// Throws ArgumentError for a name that is not in shaders/.
const char* shaderSource(const std::string& name);

// shaders/<name> ready to compile: each line `#include "other"` replaced by that shader's
// text (GLSL 3.30 has no includes), and `#define D` for every D in `defines` placed after
// the #version line. Throws ArgumentError for an unknown or recursive include.
std::string preprocessedShader(const std::string& name, const std::vector<std::string>& defines = {});

class ShaderProgram {
 public:
  // Compiles and links shaders/<vertexName> and shaders/<fragmentName>, both preprocessed
  // with `defines`. Throws GlError with the compiler's log, naming the shader file.
  ShaderProgram(const GlFunctions& gl, const std::string& vertexName, const std::string& fragmentName,
                const std::vector<std::string>& defines = {});
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { gl_.UseProgram(id_); }
  // Location of a uniform; throws GlError when the program has no active uniform by that
  // name (a typo must not silently draw nothing).
  GLint uniform(const char* name) const;
  // Location of a uniform the program may have optimised away; -1 then (GL ignores -1).
  GLint optionalUniform(const char* name) const;
  GLuint id() const { return id_; }

 private:
  const GlFunctions& gl_;
  GLuint id_ = 0;
};

}  // namespace overcoat
