#pragma once
// Errors from the GL layer: no context, a missing entry point, a shader that does not
// compile, an incomplete framebuffer, a size the implementation cannot render.

#include "util/error.h"

namespace overcoat {

class GlError : public Error {
 public:
  GlError(const std::string& where, const std::string& problem) : Error("", where, problem) {}
};

}  // namespace overcoat
