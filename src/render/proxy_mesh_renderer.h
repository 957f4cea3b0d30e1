#pragma once
// Draws a proxy preview mesh shaded and translucent (display only), over the painting:
// a depth-only pass first, then colour where the depth matches, so only the nearest
// layer of the mesh is blended in and the proxy reads as one clean translucent shell.

#include <Eigen/Core>

#include "render/gl_object.h"
#include "geometry/camera.h"
#include "render/sculpted_proxy_mesh.h"
#include "render/shader_program.h"

namespace overcoat {

class ProxyMeshRenderer {
 public:
  // Compiles shaders/proxy.*. The context must be current. Throws GlError.
  explicit ProxyMeshRenderer(const GlFunctions& gl);
  ProxyMeshRenderer(const ProxyMeshRenderer&) = delete;
  ProxyMeshRenderer& operator=(const ProxyMeshRenderer&) = delete;

  // Uploads a mesh; returns its handle for draw().
  std::size_t add(const PreviewMesh& mesh);
  // Draws every added mesh over the bound framebuffer (which must have a depth buffer).
  // colorStraight: RGB and opacity (alpha) of the proxy.
  void draw(const Camera& camera, const Eigen::Matrix4d& clipFromWorld, const Eigen::Vector4d& colorStraight);
  std::size_t size() const { return meshes_.size(); }
  // Frees every added mesh.
  void clear() { meshes_.clear(); }

 private:
  struct GpuMesh {
    GlVertexArray vertexArray;
    GlBuffer vertices, indices;
    GLsizei indexCount = 0;
  };
  const GlFunctions& gl_;
  ShaderProgram program_;
  std::vector<GpuMesh> meshes_;
};

}  // namespace overcoat
