#include "render/proxy_mesh_renderer.h"

#include "render/gl_error.h"

namespace overcoat {

ProxyMeshRenderer::ProxyMeshRenderer(const GlFunctions& gl) : gl_(gl), program_(gl, "proxy.vert", "proxy.frag") {}

std::size_t ProxyMeshRenderer::add(const PreviewMesh& mesh) {
  GpuMesh gpu{GlVertexArray(gl_), GlBuffer(gl_), GlBuffer(gl_), 0};
  std::vector<float> interleaved;
  interleaved.reserve(mesh.positionsWorld.size() * 6);
  for (std::size_t i = 0; i < mesh.positionsWorld.size(); ++i) {
    for (int k = 0; k < 3; ++k) interleaved.push_back(static_cast<float>(mesh.positionsWorld[i][k]));
    for (int k = 0; k < 3; ++k) interleaved.push_back(static_cast<float>(mesh.normalsWorld[i][k]));
  }
  gl_.BindVertexArray(gpu.vertexArray.id());
  gl_.BindBuffer(GL_ARRAY_BUFFER, gpu.vertices.id());
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
                 GL_STATIC_DRAW);
  gl_.EnableVertexAttribArray(0);
  gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  gl_.EnableVertexAttribArray(1);
  gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices.id());
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.triangles.size() * 3 * sizeof(std::uint32_t)),
                 mesh.triangles.data(), GL_STATIC_DRAW);
  gl_.BindVertexArray(0);
  gpu.indexCount = static_cast<GLsizei>(mesh.triangles.size() * 3);
  checkGlError(gl_, "uploading a proxy mesh");
  meshes_.push_back(std::move(gpu));
  return meshes_.size() - 1;
}

void ProxyMeshRenderer::draw(const Camera& camera, const Eigen::Matrix4d& clipFromWorld,
                             const Eigen::Vector4d& color) {
  if (meshes_.empty()) return;
  program_.use();
  const Eigen::Matrix4f m = clipFromWorld.cast<float>();
  gl_.UniformMatrix4fv(program_.uniform("clipFromWorld"), 1, GL_FALSE, m.data());  // Eigen is column-major, as GL
  gl_.Uniform3f(program_.uniform("eyeWorld"), float(camera.eye.x()), float(camera.eye.y()), float(camera.eye.z()));
  const Vec3 f = camera.forward();
  gl_.Uniform3f(program_.uniform("forwardWorld"), float(f.x()), float(f.y()), float(f.z()));
  gl_.Uniform1i(program_.uniform("orthographic"), camera.projection == Projection::Orthographic ? 1 : 0);
  gl_.Uniform4f(program_.uniform("baseColor"), float(color[0]), float(color[1]), float(color[2]), float(color[3]));

  gl_.Enable(GL_DEPTH_TEST);
  gl_.Disable(GL_CULL_FACE);  // open or inward meshes still show
  gl_.Clear(GL_DEPTH_BUFFER_BIT);
  // Pass 1: nearest depth only.
  gl_.DepthFunc(GL_LESS);
  gl_.DepthMask(GL_TRUE);
  gl_.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  for (const GpuMesh& mesh : meshes_) {
    gl_.BindVertexArray(mesh.vertexArray.id());
    gl_.DrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
  }
  // Pass 2: blend the nearest layer over the painting.
  gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl_.DepthFunc(GL_LEQUAL);
  gl_.DepthMask(GL_FALSE);
  gl_.Enable(GL_BLEND);
  gl_.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  for (const GpuMesh& mesh : meshes_) {
    gl_.BindVertexArray(mesh.vertexArray.id());
    gl_.DrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
  }
  gl_.BindVertexArray(0);
  gl_.DepthMask(GL_TRUE);
  gl_.DepthFunc(GL_LESS);
  gl_.Disable(GL_DEPTH_TEST);
  checkGlError(gl_, "drawing proxy meshes");
}

}  // namespace overcoat
