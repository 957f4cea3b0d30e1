#include "render/shader_program.h"

#include <string_view>
#include <vector>

#include "render/gl_error.h"
#include "render/shader_sources.h"  // generated from shaders/ by embed_shaders.cmake
#include "util/error.h"

namespace overcoat {

const char* shaderSource(const std::string& name) {
  for (const EmbeddedShader& s : kEmbeddedShaders)
    if (name == s.name) return s.text;
  throw ArgumentError("shaderSource", "no shader named '" + name + "' in shaders/");
}

namespace {

std::string expandIncludes(const std::string& name, int depth) {
  if (depth > 8) throw ArgumentError("shaders/" + name, "includes nest too deep (recursive?)");
  const std::string text = shaderSource(name);
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    if (line.rfind("#include \"", 0) == 0) {
      const std::size_t close = line.find('"', 10);
      if (close == std::string::npos) throw ArgumentError("shaders/" + name, "malformed #include");
      out += expandIncludes(line.substr(10, close - 10), depth + 1);
    } else {
      out += line;
      out += '\n';
    }
    start = end + 1;
  }
  return out;
}

}  // namespace

std::string preprocessedShader(const std::string& name, const std::vector<std::string>& defines) {
  std::string text = expandIncludes(name, 0);
  if (defines.empty()) return text;
  std::string block;
  for (const std::string& d : defines) block += "#define " + d + "\n";
  // After the #version line, which must come first.
  const std::size_t version = text.find("#version");
  const std::size_t lineEnd = version == std::string::npos ? std::string::npos : text.find('\n', version);
  if (lineEnd == std::string::npos) return block + text;
  return text.substr(0, lineEnd + 1) + block + text.substr(lineEnd + 1);
}

namespace {

GLuint compile(const GlFunctions& gl, GLenum stage, const std::string& name, const std::vector<std::string>& defines) {
  const std::string source = preprocessedShader(name, defines);
  const char* text = source.c_str();
  const GLuint shader = gl.CreateShader(stage);
  gl.ShaderSource(shader, 1, &text, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
    gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteShader(shader);
    throw GlError("shaders/" + name, std::string("does not compile: ") + log.data());
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const GlFunctions& gl, const std::string& vertexName, const std::string& fragmentName,
                             const std::vector<std::string>& defines)
    : gl_(gl) {
  const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertexName, defines);
  GLuint fs = 0;
  try {
    fs = compile(gl, GL_FRAGMENT_SHADER, fragmentName, defines);
  } catch (...) {
    gl.DeleteShader(vs);
    throw;
  }
  id_ = gl.CreateProgram();
  gl.AttachShader(id_, vs);
  gl.AttachShader(id_, fs);
  gl.LinkProgram(id_);
  gl.DeleteShader(vs);  // flagged for deletion; freed with the program
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl.GetProgramiv(id_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
    gl.GetProgramInfoLog(id_, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteProgram(id_);
    throw GlError("shaders/" + vertexName + " + " + fragmentName, std::string("do not link: ") + log.data());
  }
}

ShaderProgram::~ShaderProgram() {
  if (id_) gl_.DeleteProgram(id_);
}

GLint ShaderProgram::optionalUniform(const char* name) const { return gl_.GetUniformLocation(id_, name); }

GLint ShaderProgram::uniform(const char* name) const {
  const GLint location = gl_.GetUniformLocation(id_, name);
  if (location < 0) throw GlError("shader program", std::string("no active uniform '") + name + "'");
  return location;
}

}  // namespace overcoat
