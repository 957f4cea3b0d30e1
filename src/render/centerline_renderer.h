#pragma once
// Draws stroke centerlines as one-pixel lines in each stroke's colour over everything
// else (paper Fig. 6, bottom row: centerlines with the proxy geometry).

#include <vector>

#include "render/gl_object.h"
#include "render/render_stroke.h"
#include "render/shader_program.h"

namespace overcoat {

class CenterlineRenderer {
 public:
  // Compiles shaders/line.* and uploads the centerlines of `strokes`. Throws GlError.
  CenterlineRenderer(const GlFunctions& gl, const std::vector<RenderStroke>& strokes);
  CenterlineRenderer(const CenterlineRenderer&) = delete;
  CenterlineRenderer& operator=(const CenterlineRenderer&) = delete;

  // Draws over the bound framebuffer, no depth test.
  void draw(const Eigen::Matrix4d& clipFromWorld);

 private:
  const GlFunctions& gl_;
  ShaderProgram program_;
  GlVertexArray vertexArray_;
  GlBuffer vertices_;
  GLsizei vertexCount_ = 0;
};

}  // namespace overcoat
