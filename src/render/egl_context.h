#pragma once
// Headless OpenGL through EGL without a window: a device display (EGL_EXT_platform_device,
// how a GPU is reached on a machine without X or Wayland), else Mesa's surfaceless platform.

#include <memory>

#include "render/gl_context.h"

namespace overcoat {

// True when this build has the EGL backend (libEGL was found at configure time).
bool eglBackendAvailable();

// An EGL OpenGL 3.3+ core context with no surface, current on the calling thread. With
// requireHardware, software renderers are refused. Throws GlError when none can be made.
std::unique_ptr<GlContext> createEglContext(bool requireHardware);

}  // namespace overcoat
