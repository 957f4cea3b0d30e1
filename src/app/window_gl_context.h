#pragma once
// The renderer's GlContext (render/gl_context.h) for the app's GLFW window: the window's
// OpenGL 3.3 core context, its entry points through glfwGetProcAddress, and its default
// framebuffer (the client area) for presenting.

#include "render/gl_context.h"

struct GLFWwindow;

namespace overcoat::app {

class WindowGlContext final : public GlContext {
 public:
  // The window's context must be current. Throws GlError when it is older than 3.3.
  explicit WindowGlContext(GLFWwindow* window);

  void makeCurrent() override;
  Eigen::Vector2i framebufferSizePixels() const override;
  void swapBuffers() override;
  std::string backendName() const override { return "glfw"; }

 private:
  GLFWwindow* window_;
};

}  // namespace overcoat::app
