#include "render/centerline_renderer.h"

#include "render/gl_error.h"

namespace overcoat {

CenterlineRenderer::CenterlineRenderer(const GlFunctions& gl, const std::vector<RenderStroke>& strokes)
    : gl_(gl), program_(gl, "line.vert", "line.frag"), vertexArray_(gl), vertices_(gl) {
  // GL_LINES pairs (x, y, z, r, g, b, a): no restart index needed between strokes.
  std::vector<float> data;
  const auto push = [&](const Vec3& p, const Vec4& c) {
    for (int k = 0; k < 3; ++k) data.push_back(static_cast<float>(p[k]));
    // Opaque, so thin lines of faint strokes still read.
    data.insert(data.end(), {float(c[0]), float(c[1]), float(c[2]), 1.0f});
  };
  for (const RenderStroke& s : strokes)
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      push(s.pointsWorld[i], s.colorAt(i));
      push(s.pointsWorld[i + 1], s.colorAt(i + 1));
    }
  vertexCount_ = static_cast<GLsizei>(data.size() / 7);
  gl.BindVertexArray(vertexArray_.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, vertices_.id());
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), nullptr);
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  gl.BindVertexArray(0);
  checkGlError(gl, "uploading centerlines");
}

void CenterlineRenderer::draw(const Eigen::Matrix4d& clipFromWorld) {
  if (vertexCount_ == 0) return;
  program_.use();
  const Eigen::Matrix4f m = clipFromWorld.cast<float>();
  gl_.UniformMatrix4fv(program_.uniform("clipFromWorld"), 1, GL_FALSE, m.data());
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_BLEND);
  gl_.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_.BindVertexArray(vertexArray_.id());
  gl_.DrawArrays(GL_LINES, 0, vertexCount_);
  gl_.BindVertexArray(0);
  checkGlError(gl_, "drawing centerlines");
}

}  // namespace overcoat
