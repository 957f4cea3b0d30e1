#pragma once
// Headless OpenGL through OSMesa (llvmpipe here: OpenGL 4.5 core, software, all cores).

#include <memory>

#include "render/gl_context.h"

namespace overcoat {

// An OSMesa OpenGL 3.3+ core-profile context, current on the calling thread.
// Throws GlError when OSMesa cannot create one.
std::unique_ptr<GlContext> createOsMesaContext();

}  // namespace overcoat
