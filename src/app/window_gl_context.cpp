#include "app/window_gl_context.h"

#include <GLFW/glfw3.h>

namespace overcoat::app {

WindowGlContext::WindowGlContext(GLFWwindow* window) : window_(window) {
  initializeFunctions([](const char* name) { return reinterpret_cast<GlProc>(glfwGetProcAddress(name)); });
}

void WindowGlContext::makeCurrent() {
  if (glfwGetCurrentContext() != window_) glfwMakeContextCurrent(window_);
}

Eigen::Vector2i WindowGlContext::framebufferSizePixels() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {w, h};
}

void WindowGlContext::swapBuffers() { glfwSwapBuffers(window_); }

}  // namespace overcoat::app
